//! Lowering: one kernel's matrix entries evaluated into exact polynomials over atoms (the
//! symbolic and integrate stages). The [`Lowerer`] evaluates formulas into quasi-polynomials;
//! its parts are the fields of trial functions ([`family`]), names and indexed names
//! ([`names`]) and built-in functions ([`calls`]).

mod calls;
mod family;
mod names;

use super::{KernelSpec, LoweredKernel, MATRICES, Model};
use crate::error::Diagnostic;
use crate::parse::{BinOp, EntryRule, Expr};
use crate::symbolic::{Atom, Atoms, Poly, Quasi, Rational};
use names::param_atom;
use proc_macro2::Span;
use std::collections::HashMap;

/// Lowers every entry of a kernel into exact polynomials (the symbolic and integrate stages).
pub fn lower_kernel(model: &Model, spec: &KernelSpec) -> Result<LoweredKernel, Diagnostic> {
    let mut lower = Lowerer::new(model);
    let n = spec.dim();
    let mut entries: [Vec<Vec<Poly>>; 4] = std::array::from_fn(|_| vec![vec![Poly::zero(); n]; n]);
    for rule in &model.description.entries {
        let mi = MATRICES.iter().position(|m| rule.matrix == m).unwrap_or(0);
        let rows = spec.positions_in(rule.row.1.map(|p| p.0));
        let cols = spec.positions_in(rule.col.1.map(|p| p.0));
        for &r in &rows {
            for &c in &cols {
                if rule.add && r != c {
                    continue;
                }
                let ctx = EntryCtx {
                    spec,
                    rule,
                    row: r,
                    col: c,
                    entries: &entries,
                };
                let value = lower.entry(&ctx)?;
                let slot = &mut entries[mi][r][c];
                *slot = if rule.add { slot.add(&value) } else { value };
            }
        }
    }
    let bound = entries.map(|m| {
        m.into_iter()
            .map(|row| {
                row.into_iter()
                    .map(|p| {
                        (!p.is_zero()).then(|| lower.atoms.intern(Atom::Let("entry".into(), p)))
                    })
                    .collect()
            })
            .collect()
    });
    Ok(LoweredKernel {
        spec: spec.clone(),
        atoms: lower.atoms,
        entries: bound,
        tangents: None,
    })
}

/// The entry being lowered: its rule, row and column, and the entries of the rules before.
struct EntryCtx<'a> {
    spec: &'a KernelSpec,
    rule: &'a EntryRule,
    row: usize,
    col: usize,
    entries: &'a [Vec<Vec<Poly>>; 4],
}

/// The evaluator of formulas into quasi-polynomials.
pub(super) struct Lowerer<'m> {
    model: &'m Model,
    atoms: Atoms,
    h: Poly,
    fields: HashMap<String, HashMap<String, Quasi>>,
}

/// The family index and the `let`s in scope, innermost last.
type Scope = Vec<(String, Quasi)>;

impl<'m> Lowerer<'m> {
    pub(super) fn new(model: &'m Model) -> Lowerer<'m> {
        let mut atoms = Atoms::new();
        let span = model
            .description
            .parameters
            .iter()
            .find(|p| p.name == model.span_param)
            .map(|p| param_atom(&mut atoms, p, None))
            .unwrap_or_else(Poly::zero);
        let h = span.scale(Rational::new(1, 2));
        Lowerer {
            model,
            atoms,
            h,
            fields: HashMap::new(),
        }
    }

    fn integer(&mut self, e: &Expr, scope: &Scope) -> Result<i128, Diagnostic> {
        let v = self.eval(e, scope, None)?;
        v.as_constant()
            .and_then(|p| p.as_constant())
            .filter(|r| r.is_integer())
            .map(|r| r.to_integer())
            .ok_or_else(|| Diagnostic::at(e.span(), "expected an integer known at generation time"))
    }

    fn entry(&mut self, ctx: &EntryCtx) -> Result<Poly, Diagnostic> {
        let v = self.eval(&ctx.rule.expr, &Vec::new(), Some(ctx))?;
        v.as_constant().ok_or_else(|| {
            Diagnostic::at(
                ctx.rule.expr.span(),
                "a matrix entry must not depend on the coordinate: integrate with `int(…)`",
            )
        })
    }

    fn eval(
        &mut self,
        e: &Expr,
        scope: &Scope,
        ctx: Option<&EntryCtx>,
    ) -> Result<Quasi, Diagnostic> {
        match e {
            Expr::Num(r, _) => Ok(Quasi::constant(Poly::constant(*r))),
            Expr::Name(id) => self.name(id, scope, ctx),
            Expr::Index(id, args) => self.index(id, args, scope, ctx),
            Expr::Call(id, args) => self.call(id, args, scope, ctx),
            Expr::Neg(a, _) => Ok(self.eval(a, scope, ctx)?.neg()),
            Expr::Binary(op, a, b, span) => {
                if *op == BinOp::Pow {
                    let base = self.eval(a, scope, ctx)?;
                    let n = self.integer(b, scope)?;
                    return self.power(base, n, *span);
                }
                let x = self.eval(a, scope, ctx)?;
                let y = self.eval(b, scope, ctx)?;
                match op {
                    BinOp::Add => Ok(x.add(&y)),
                    BinOp::Sub => Ok(x.add(&y.neg())),
                    BinOp::Mul => self.mul(&x, &y, *span),
                    BinOp::Div => {
                        let d = y.as_constant().ok_or_else(|| {
                            Diagnostic::at(
                                b.span(),
                                "division by an expression of the coordinate is not supported",
                            )
                        })?;
                        let inv = self
                            .atoms
                            .inv(&d)
                            .ok_or_else(|| Diagnostic::at(b.span(), "division by zero"))?;
                        Ok(x.scale(&mut self.atoms, &inv))
                    }
                    BinOp::Pow => unreachable!("handled above"),
                }
            }
        }
    }

    fn mul(&mut self, x: &Quasi, y: &Quasi, span: Span) -> Result<Quasi, Diagnostic> {
        x.mul(&mut self.atoms, &self.h, y)
            .map_err(|e| Diagnostic::at(span, e.to_string()))
    }

    fn power(&mut self, base: Quasi, n: i128, span: Span) -> Result<Quasi, Diagnostic> {
        if n < 0 {
            let c = base.as_constant().ok_or_else(|| {
                Diagnostic::at(span, "a negative power of a function of the coordinate")
            })?;
            let n = i32::try_from(n).map_err(|_| Diagnostic::at(span, "exponent too large"))?;
            let p = match self.atoms.pow(&c, n) {
                Some(p) => p,
                None => {
                    let inv = self
                        .atoms
                        .inv(&c)
                        .ok_or_else(|| Diagnostic::at(span, "zero to a negative power"))?;
                    self.atoms.pow(&inv, -n).unwrap_or_else(Poly::zero)
                }
            };
            return Ok(Quasi::constant(p));
        }
        if n > 16 {
            return Err(Diagnostic::at(span, "exponents above 16 are not supported"));
        }
        let mut out = Quasi::constant(Poly::int(1));
        for _ in 0..n {
            out = self.mul(&out, &base, span)?;
        }
        Ok(out)
    }
}
