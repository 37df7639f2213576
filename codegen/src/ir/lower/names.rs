//! Names in formulas: a `let`, the coordinate, `pi`, a parameter (plain or indexed), a field
//! of the entry's row or column function, or an entry of a matrix already lowered.

use super::{EntryCtx, Lowerer, Scope};
use crate::error::Diagnostic;
use crate::ir::{MATRICES, field_path, input_field_len};
use crate::parse::{Expr, ParamDecl};
use crate::symbolic::{Atom, Atoms, Poly, Quasi};
use proc_macro2::Ident;

impl Lowerer<'_> {
    /// A plain name: a `let`, the coordinate (`x + h`), `pi` or a plain parameter.
    pub(super) fn name(
        &mut self,
        id: &Ident,
        scope: &Scope,
        ctx: Option<&EntryCtx>,
    ) -> Result<Quasi, Diagnostic> {
        let name = id.to_string();
        if let Some((_, v)) = scope.iter().rev().find(|(n, _)| *n == name) {
            return Ok(v.clone());
        }
        if name == self.model.coordinate {
            if ctx.is_some() {
                return Err(Diagnostic::at(
                    id.span(),
                    "matrix entries see the coordinate only through the trial functions",
                ));
            }
            return Ok(Quasi::x().add(&Quasi::constant(self.h.clone())));
        }
        if name == "pi" {
            return Ok(Quasi::constant(Poly::atom(self.atoms.pi())));
        }
        if let Some(p) = self
            .model
            .description
            .parameters
            .iter()
            .find(|p| p.name == name)
        {
            if p.index.is_some() {
                return Err(Diagnostic::at(
                    id.span(),
                    format!("parameter `{name}` is indexed: write `{name}[…]`"),
                ));
            }
            return Ok(Quasi::constant(param_atom(&mut self.atoms, p, None)));
        }
        Err(Diagnostic::at(
            id.span(),
            format!(
                "undefined name `{name}`: not a parameter, a `let` of this family, the coordinate `{}`, or `pi`",
                self.model.coordinate
            ),
        ))
    }

    /// `name[…]`: an indexed parameter, a field of the entry's row or column function, or a
    /// matrix entry.
    pub(super) fn index(
        &mut self,
        id: &Ident,
        args: &[Expr],
        scope: &Scope,
        ctx: Option<&EntryCtx>,
    ) -> Result<Quasi, Diagnostic> {
        let name = id.to_string();
        if let Some(p) = self
            .model
            .description
            .parameters
            .iter()
            .find(|p| p.name == name)
        {
            let (Some(range), [arg]) = (&p.index, args) else {
                return Err(Diagnostic::at(
                    id.span(),
                    format!("parameter `{name}` takes exactly one index"),
                ));
            };
            let j = self.integer(arg, scope)?;
            if j < range.lo.into() || j > range.hi.into() {
                return Err(Diagnostic::at(
                    arg.span(),
                    format!(
                        "index {j} of `{name}` is outside {}..={}",
                        range.lo, range.hi
                    ),
                ));
            }
            let field_scope: Scope = vec![(range.var.to_string(), Quasi::constant(Poly::int(j)))];
            let fi = p
                .field_index
                .as_ref()
                .map(|e| self.integer(e, &field_scope))
                .transpose()?;
            let len = input_field_len(&field_path(p)).flatten().unwrap_or(0);
            if let Some(fi) = fi
                && (fi < 0 || fi >= len as i128)
            {
                return Err(Diagnostic::at(
                    arg.span(),
                    format!(
                        "`{name}[{j}]` reads `{}[{fi}]`, outside its {len} entries",
                        field_path(p)
                    ),
                ));
            }
            let atom = param_atom(&mut self.atoms, p, Some((j, fi.unwrap_or(0))));
            return Ok(Quasi::constant(atom));
        }
        let Some(ctx) = ctx else {
            return Err(Diagnostic::at(
                id.span(),
                format!("undefined indexed name `{name}`"),
            ));
        };
        if MATRICES.contains(&name.as_str()) {
            return self.matrix_ref(id, args, ctx);
        }
        let [Expr::Name(var)] = args else {
            return Err(Diagnostic::at(
                id.span(),
                format!("`{name}[…]` takes one entry index (`i` or `j`)"),
            ));
        };
        let which = entry_index(ctx, var)?;
        let trial = ctx.spec.functions[which].clone();
        let fields = self.fields(&trial)?;
        fields.get(&name).cloned().ok_or_else(|| {
            Diagnostic::at(
                id.span(),
                format!("trial function {} has no field `{name}`", trial.name),
            )
        })
    }

    /// `X[i, j]`: an entry of a matrix as the rules before this one left it.
    fn matrix_ref(
        &mut self,
        id: &Ident,
        args: &[Expr],
        ctx: &EntryCtx,
    ) -> Result<Quasi, Diagnostic> {
        let mi = MATRICES.iter().position(|m| id == m).unwrap_or(0);
        let mut idx = [0; 2];
        if args.len() != 2 {
            return Err(Diagnostic::at(
                id.span(),
                "a matrix entry takes two indices",
            ));
        }
        for (slot, a) in idx.iter_mut().zip(args) {
            let Expr::Name(var) = a else {
                return Err(Diagnostic::at(
                    a.span(),
                    "a matrix index must be an entry variable",
                ));
            };
            *slot = entry_index(ctx, var)?;
        }
        let p = &ctx.entries[mi][idx[0]][idx[1]];
        if p.is_zero() {
            return Ok(Quasi::zero());
        }
        Ok(Quasi::constant(Poly::atom(
            self.atoms.intern(Atom::Let("entry".into(), p.clone())),
        )))
    }
}

/// The atom of a parameter (`index = (j, field index)` for indexed ones).
pub(super) fn param_atom(atoms: &mut Atoms, p: &ParamDecl, index: Option<(i128, i128)>) -> Poly {
    let (name, source) = match index {
        Some((j, fi)) => (
            format!("{}{j}", p.name),
            format!("inputs.{}[{fi}]", field_path(p)),
        ),
        None => (p.name.to_string(), format!("inputs.{}", field_path(p))),
    };
    Poly::atom(atoms.intern(Atom::Param {
        name,
        source,
        positive: p.positive,
    }))
}

/// The trial-function index that the entry variable `var` (the rule's row or column
/// variable) stands for in the entry `ctx` is lowering.
fn entry_index(ctx: &EntryCtx, var: &Ident) -> Result<usize, Diagnostic> {
    if *var == ctx.rule.row.0 {
        Ok(ctx.row)
    } else if *var == ctx.rule.col.0 {
        Ok(ctx.col)
    } else {
        Err(Diagnostic::at(
            var.span(),
            format!("`{var}` is not an index of this entry"),
        ))
    }
}
