//! The `ir` stage: a parsed [`Description`] resolved into a [`Model`] (parameters with units
//! and `KernelInputs` sources, families with parity, entry templates), a kernel request into a
//! [`KernelSpec`], and the lowering of one kernel's matrix entries into exact polynomials over
//! atoms ([`LoweredKernel`]) through the symbolic engine (SPEC §5–6).

use crate::error::Diagnostic;
use crate::parse::{
    BinOp, Description, EntryRule, Expr, Family, FunctionName, KernelRequest, ParamDecl, Parity,
    Plane, Stmt,
};
use crate::symbolic::{Atom, AtomId, Atoms, Func, Poly, Quasi, Rational, TermKey, integrate_span};
use gallop_kernels::KernelInputs;
use num_traits::{Signed, ToPrimitive, Zero};
use proc_macro2::{Ident, Span};
use std::collections::HashMap;

/// The matrices of SPEC §6, in the order of `KernelMatrices` fields.
pub const MATRICES: [&str; 4] = ["M", "C", "K", "H"];

/// Built-in functions of formulas.
const FUNCTIONS: &[&str] = &["sin", "cos", "exp", "expm1", "sqrt", "int", "d"];

/// A resolved description.
#[derive(Debug, Clone)]
pub struct Model {
    /// The parsed description.
    pub description: Description,
    /// Name of the coordinate (`s`).
    pub coordinate: String,
    /// Name of the span parameter (`l`).
    pub span_param: String,
}

/// One trial function of a kernel: a family and an index (`sym2`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TrialRef {
    /// Index of the family in the description.
    pub family: usize,
    /// The family's index value.
    pub index: i64,
    /// `sym2`.
    pub name: String,
    /// The family's plane.
    pub plane: Plane,
}

/// A kernel to generate: its function name and trial set (in-plane first, SPEC §5).
#[derive(Debug, Clone)]
pub struct KernelSpec {
    /// The Rust function name.
    pub name: String,
    /// Every function in matrix order.
    pub functions: Vec<TrialRef>,
    /// The number `m` of in-plane functions (the first rows).
    pub in_plane_count: usize,
}

impl KernelSpec {
    /// `N = m + n`.
    pub fn dim(&self) -> usize {
        self.functions.len()
    }

    /// In-plane names in order.
    pub fn in_plane_names(&self) -> Vec<String> {
        self.functions[..self.in_plane_count]
            .iter()
            .map(|f| f.name.clone())
            .collect()
    }

    /// Out-of-plane indices in order.
    pub fn out_of_plane_indices(&self) -> Vec<i64> {
        self.functions[self.in_plane_count..]
            .iter()
            .map(|f| f.index)
            .collect()
    }

    /// `{sym1, anti1; w1, w2}`.
    pub fn trial_set(&self) -> String {
        let outs: Vec<String> = self.functions[self.in_plane_count..]
            .iter()
            .map(|f| f.name.clone())
            .collect();
        format!(
            "{{{}; {}}}",
            self.in_plane_names().join(", "),
            outs.join(", ")
        )
    }
}

/// The exact matrices of one kernel: `entries[matrix][row][col]` is `None` for a structural
/// zero, else the `Let` atom bound to the entry.
#[derive(Debug, Clone)]
pub struct LoweredKernel {
    /// The kernel.
    pub spec: KernelSpec,
    /// Every atom the entries use (and possibly some they do not).
    pub atoms: Atoms,
    /// `M, C, K, H` entries.
    pub entries: [Vec<Vec<Option<AtomId>>>; 4],
}

/// Resolves a parsed description: names, fields, planes and rules are checked, and each
/// family is evaluated at its first two indices so formula mistakes surface at once.
pub fn resolve(description: Description) -> Result<Model, Diagnostic> {
    let coordinate = description
        .coordinate
        .as_ref()
        .ok_or_else(|| Diagnostic::plain("the description needs `coordinate s from 0 to l;`"))?;
    let model = Model {
        coordinate: coordinate.var.to_string(),
        span_param: coordinate.span_param.to_string(),
        description: description.clone(),
    };
    check_parameters(&model)?;
    check_families(&model)?;
    check_entries(&model)?;
    for (fi, fam) in model.description.families.iter().enumerate() {
        for index in fam.index.lo..=(fam.index.lo + 1).min(fam.index.hi) {
            let trial = TrialRef {
                family: fi,
                index,
                name: format!("{}{index}", fam.name),
                plane: fam.plane,
            };
            let mut lower = Lowerer::new(&model);
            lower.fields(&trial)?;
        }
    }
    Ok(model)
}

fn check_parameters(model: &Model) -> Result<(), Diagnostic> {
    let d = &model.description;
    let mut seen: HashMap<String, Span> = HashMap::new();
    for p in &d.parameters {
        let name = p.name.to_string();
        if seen.insert(name.clone(), p.name.span()).is_some() {
            return Err(Diagnostic::at(
                p.name.span(),
                format!("parameter `{name}` is declared twice"),
            ));
        }
        if is_reserved_binding(&name) {
            return Err(Diagnostic::at(
                p.name.span(),
                format!(
                    "parameter name `{name}` is reserved for the generated code (`inputs`, `out`, raw identifiers, and names ending in `_<digits>`)"
                ),
            ));
        }
        if name == model.coordinate || name == "pi" || FUNCTIONS.contains(&name.as_str()) {
            return Err(Diagnostic::at(
                p.name.span(),
                format!("parameter `{name}` hides the coordinate, `pi` or a built-in function"),
            ));
        }
        let field = field_path(p);
        let Some(len) = input_field_len(&field) else {
            let known: Vec<&str> = KernelInputs::FIELDS.iter().map(|f| f.path).collect();
            return Err(Diagnostic::at(
                p.field[0].span(),
                format!(
                    "parameter `{name}` reads `{field}`, which is not a KernelInputs field (known: {})",
                    known.join(", ")
                ),
            ));
        };
        if len.is_some() != p.index.is_some() {
            return Err(Diagnostic::at(
                p.field[0].span(),
                format!(
                    "parameter `{name}`: `{field}` is {}",
                    if len.is_some() {
                        "an array: index it as `b[j in 1..=8] = field[j - 1]`"
                    } else {
                        "not an array"
                    }
                ),
            ));
        }
    }
    let span = d
        .parameters
        .iter()
        .find(|p| p.name == model.span_param)
        .ok_or_else(|| {
            Diagnostic::at(
                d.coordinate
                    .as_ref()
                    .map(|c| c.span_param.span())
                    .unwrap_or_else(Span::call_site),
                format!(
                    "the span `{}` of the coordinate is not a declared parameter",
                    model.span_param
                ),
            )
        })?;
    if !span.positive || span.index.is_some() {
        return Err(Diagnostic::at(
            span.name.span(),
            "the span parameter must be a plain `positive` parameter",
        ));
    }
    Ok(())
}

/// Names the emitted code uses for its own bindings (`inputs`, `out`, `int_3`, `m_0_1`, …),
/// which a parameter must not take.
fn is_reserved_binding(name: &str) -> bool {
    let numbered = name
        .rsplit_once('_')
        .is_some_and(|(_, tail)| !tail.is_empty() && tail.bytes().all(|b| b.is_ascii_digit()));
    matches!(name, "inputs" | "out") || numbered || name.starts_with("r#")
}

/// `aero.c2th`.
pub fn field_path(p: &ParamDecl) -> String {
    p.field
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(".")
}

fn check_families(model: &Model) -> Result<(), Diagnostic> {
    let mut seen: HashMap<String, Span> = HashMap::new();
    for f in &model.description.families {
        let name = f.name.to_string();
        if seen.insert(name.clone(), f.name.span()).is_some() {
            return Err(Diagnostic::at(
                f.name.span(),
                format!("family `{name}` is declared twice"),
            ));
        }
        if name.ends_with(|c: char| c.is_ascii_digit()) {
            return Err(Diagnostic::at(
                f.name.span(),
                format!("family name `{name}` must not end in a digit (the index is appended)"),
            ));
        }
        if f.index.lo < 1 {
            return Err(Diagnostic::at(
                f.index.var.span(),
                format!("family `{name}`: indices start at 1"),
            ));
        }
    }
    Ok(())
}

fn check_entries(model: &Model) -> Result<(), Diagnostic> {
    let mut blocks: Vec<(String, Option<Plane>, Option<Plane>)> = Vec::new();
    for rule in &model.description.entries {
        let name = rule.matrix.to_string();
        if !MATRICES.contains(&name.as_str()) {
            return Err(Diagnostic::at(
                rule.matrix.span(),
                format!("unknown matrix `{name}`: expected one of M, C, K, H (SPEC §6)"),
            ));
        }
        let (row_plane, col_plane) = (rule.row.1.map(|p| p.0), rule.col.1.map(|p| p.0));
        if rule.add {
            if rule.row.0 != rule.col.0 || row_plane.is_some() || col_plane.is_some() {
                return Err(Diagnostic::at(
                    rule.matrix.span(),
                    "a `+=` rule is a diagonal rule over every function: write it `X[i, i] += …`",
                ));
            }
        } else {
            if row_plane.is_none() || col_plane.is_none() {
                return Err(Diagnostic::at(
                    rule.row.0.span(),
                    "an `=` rule names the plane of each index: `X[i in in_plane, j in out_of_plane] = …`",
                ));
            }
            if rule.row.0 == rule.col.0 {
                return Err(Diagnostic::at(
                    rule.col.0.span(),
                    "the row and column of a block need different names",
                ));
            }
            let block = (name.clone(), row_plane, col_plane);
            if blocks.contains(&block) {
                return Err(Diagnostic::at(
                    rule.matrix.span(),
                    format!("the block of `{name}` for these planes is defined twice"),
                ));
            }
            blocks.push(block);
        }
    }
    Ok(())
}

/// Resolves a kernel request: every name a known family with an index in its range, in the
/// right plane, no function twice.
pub fn resolve_request(model: &Model, request: &KernelRequest) -> Result<KernelSpec, Diagnostic> {
    if request.name.to_string().starts_with("r#") {
        return Err(Diagnostic::at(
            request.name.span(),
            "a kernel name must be a plain identifier, not a raw one",
        ));
    }
    let mut functions = Vec::new();
    for (names, plane) in [
        (&request.in_plane, Plane::InPlane),
        (&request.out_of_plane, Plane::OutOfPlane),
    ] {
        if names.is_empty() {
            return Err(Diagnostic::at(
                request.span,
                format!(
                    "kernel `{}` needs at least one {} function",
                    request.name,
                    plane_word(plane)
                ),
            ));
        }
        for n in names {
            let trial = resolve_function(model, n, plane)?;
            if functions.contains(&trial) {
                return Err(Diagnostic::at(
                    n.ident.span(),
                    format!("trial function `{}` appears twice", trial.name),
                ));
            }
            functions.push(trial);
        }
    }
    Ok(KernelSpec {
        name: request.name.to_string(),
        functions,
        in_plane_count: request.in_plane.len(),
    })
}

fn plane_word(p: Plane) -> &'static str {
    match p {
        Plane::InPlane => "in-plane",
        Plane::OutOfPlane => "out-of-plane",
    }
}

fn resolve_function(model: &Model, n: &FunctionName, plane: Plane) -> Result<TrialRef, Diagnostic> {
    let families = &model.description.families;
    let Some((fi, fam)) = families
        .iter()
        .enumerate()
        .find(|(_, f)| f.name == n.family)
    else {
        let known: Vec<String> = families
            .iter()
            .map(|f| format!("{}<{}>", f.name, f.index.var))
            .collect();
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "unknown trial function `{}`: the families are {}",
                n.ident,
                known.join(", ")
            ),
        ));
    };
    let Some(index) = n.index else {
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "trial function `{}` needs an index, e.g. `{}1`",
                n.ident, fam.name
            ),
        ));
    };
    if index < fam.index.lo || index > fam.index.hi {
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "trial function `{}`: index {index} is outside {}..={} of family `{}`",
                n.ident, fam.index.lo, fam.index.hi, fam.name
            ),
        ));
    }
    if fam.plane != plane {
        return Err(Diagnostic::at(
            n.ident.span(),
            format!(
                "trial function `{}` is {}, but it is listed with the {} functions",
                n.ident,
                plane_word(fam.plane),
                plane_word(plane)
            ),
        ));
    }
    Ok(TrialRef {
        family: fi,
        index,
        name: format!("{}{index}", fam.name),
        plane,
    })
}

/// Lowers every entry of a kernel into exact polynomials (the symbolic and integrate stages).
pub fn lower_kernel(model: &Model, spec: &KernelSpec) -> Result<LoweredKernel, Diagnostic> {
    let mut lower = Lowerer::new(model);
    let n = spec.dim();
    let mut entries: [Vec<Vec<Poly>>; 4] = std::array::from_fn(|_| vec![vec![Poly::zero(); n]; n]);
    for rule in &model.description.entries {
        let mi = MATRICES.iter().position(|m| rule.matrix == m).unwrap_or(0);
        let rows = select(spec, rule.row.1.map(|p| p.0));
        let cols = select(spec, rule.col.1.map(|p| p.0));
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
    })
}

fn select(spec: &KernelSpec, plane: Option<Plane>) -> Vec<usize> {
    (0..spec.dim())
        .filter(|&i| plane.is_none_or(|p| spec.functions[i].plane == p))
        .collect()
}

struct EntryCtx<'a> {
    spec: &'a KernelSpec,
    rule: &'a EntryRule,
    row: usize,
    col: usize,
    entries: &'a [Vec<Vec<Poly>>; 4],
}

/// The evaluator of formulas into quasi-polynomials.
struct Lowerer<'m> {
    model: &'m Model,
    atoms: Atoms,
    h: Poly,
    fields: HashMap<String, HashMap<String, Quasi>>,
}

type Scope = Vec<(String, Quasi)>;

impl<'m> Lowerer<'m> {
    fn new(model: &'m Model) -> Lowerer<'m> {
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

    /// The fields (`phi`, `theta`) of one trial function, checked against its declared parity.
    fn fields(&mut self, trial: &TrialRef) -> Result<HashMap<String, Quasi>, Diagnostic> {
        if let Some(f) = self.fields.get(&trial.name) {
            return Ok(f.clone());
        }
        let fam: &Family = &self.model.description.families[trial.family];
        let mut scope: Scope = vec![(
            fam.index.var.to_string(),
            Quasi::constant(Poly::int(trial.index.into())),
        )];
        let mut fields = HashMap::new();
        let mut parity = None;
        self.run(&fam.body, &trial.name, &mut scope, &mut fields, &mut parity)?;
        if !fields.contains_key("phi") {
            return Err(Diagnostic::at(
                fam.name.span(),
                format!("family `{}` defines no `phi`", fam.name),
            ));
        }
        if fam.plane == Plane::OutOfPlane && !fields.contains_key("theta") {
            return Err(Diagnostic::at(
                fam.name.span(),
                format!(
                    "out-of-plane family `{}` defines no twist `theta`",
                    fam.name
                ),
            ));
        }
        let Some((parity, parity_span)) = parity else {
            return Err(Diagnostic::at(
                fam.name.span(),
                format!(
                    "family `{}` declares no parity for {}",
                    fam.name, trial.name
                ),
            ));
        };
        for (name, f) in &fields {
            let mirrored = f.mirror();
            let holds = match parity {
                Parity::Even => mirrored == *f,
                Parity::Odd => mirrored == f.neg(),
            };
            if !holds {
                return Err(Diagnostic::at(
                    parity_span,
                    format!(
                        "{}: `{name}` is not {} about mid-span, as declared",
                        trial.name,
                        parity_word(parity)
                    ),
                ));
            }
        }
        self.fields.insert(trial.name.clone(), fields.clone());
        Ok(fields)
    }

    fn run(
        &mut self,
        body: &[Stmt],
        owner: &str,
        scope: &mut Scope,
        fields: &mut HashMap<String, Quasi>,
        parity: &mut Option<(Parity, Span)>,
    ) -> Result<(), Diagnostic> {
        for stmt in body {
            match stmt {
                Stmt::Let(name, e) => {
                    let v = self.eval(e, scope, None)?;
                    let plain = name.to_string();
                    let v =
                        self.bind_let(&format!("{}_{owner}", plain.trim_start_matches("r#")), v);
                    scope.push((name.to_string(), v));
                }
                Stmt::Field(name, e) => {
                    let v = self.eval(e, scope, None)?;
                    if fields.insert(name.to_string(), v).is_some() {
                        return Err(Diagnostic::at(
                            name.span(),
                            format!("field `{name}` is defined twice"),
                        ));
                    }
                }
                Stmt::Parity(p, span) => {
                    if parity.is_some() {
                        return Err(Diagnostic::at(*span, "the parity is declared twice"));
                    }
                    *parity = Some((*p, *span));
                }
                Stmt::If {
                    odd,
                    test,
                    then,
                    otherwise,
                } => {
                    let n = self.integer(test, scope)?;
                    let holds = (n.rem_euclid(2) == 1) == *odd;
                    self.run(
                        if holds { then } else { otherwise },
                        owner,
                        scope,
                        fields,
                        parity,
                    )?;
                }
            }
        }
        Ok(())
    }

    /// A multi-term constant `let` (`P`, `G` of the twist) becomes one binding of the kernel,
    /// so the description's structure shows in the code and products stay short; monomials
    /// and functions of the coordinate stay inline (they are exact algebra).
    fn bind_let(&mut self, name: &str, v: Quasi) -> Quasi {
        match v.as_constant() {
            Some(p) if p.0.len() >= 2 => Quasi::constant(Poly::atom(
                self.atoms.intern(Atom::Let(name.to_string(), p)),
            )),
            _ => v,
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

    fn name(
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

    fn index(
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
        let which = if *var == ctx.rule.row.0 {
            ctx.row
        } else if *var == ctx.rule.col.0 {
            ctx.col
        } else {
            return Err(Diagnostic::at(
                var.span(),
                format!("`{var}` is not an index of this entry"),
            ));
        };
        let trial = ctx.spec.functions[which].clone();
        let fields = self.fields(&trial)?;
        fields.get(&name).cloned().ok_or_else(|| {
            Diagnostic::at(
                id.span(),
                format!("trial function {} has no field `{name}`", trial.name),
            )
        })
    }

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
            *slot = if *var == ctx.rule.row.0 {
                ctx.row
            } else if *var == ctx.rule.col.0 {
                ctx.col
            } else {
                return Err(Diagnostic::at(
                    var.span(),
                    format!("`{var}` is not an index of this entry"),
                ));
            };
        }
        let p = &ctx.entries[mi][idx[0]][idx[1]];
        if p.is_zero() {
            return Ok(Quasi::zero());
        }
        Ok(Quasi::constant(Poly::atom(
            self.atoms.intern(Atom::Let("entry".into(), p.clone())),
        )))
    }

    fn call(
        &mut self,
        id: &Ident,
        args: &[Expr],
        scope: &Scope,
        ctx: Option<&EntryCtx>,
    ) -> Result<Quasi, Diagnostic> {
        let name = id.to_string();
        let [arg] = args else {
            return Err(Diagnostic::at(
                id.span(),
                format!("`{name}` takes exactly one argument"),
            ));
        };
        let v = self.eval(arg, scope, ctx)?;
        match name.as_str() {
            "int" => {
                if ctx.is_none() {
                    return Err(Diagnostic::at(id.span(), "`int` is for matrix entries"));
                }
                let p = integrate_span(&mut self.atoms, &self.h, &v)
                    .map_err(|e| Diagnostic::at(id.span(), e.to_string()))?;
                if p.is_zero() {
                    return Ok(Quasi::zero());
                }
                Ok(Quasi::constant(Poly::atom(
                    self.atoms.intern(Atom::Let("int".into(), p)),
                )))
            }
            "d" => Ok(v.derivative(&mut self.atoms)),
            "sin" | "cos" | "exp" => self.transcendental(&name, &v, id.span()),
            "expm1" | "sqrt" => {
                let c = v.as_constant().ok_or_else(|| {
                    Diagnostic::at(
                        arg.span(),
                        format!("`{name}` of a function of the coordinate is not supported"),
                    )
                })?;
                let f = if name == "sqrt" {
                    Func::Sqrt
                } else {
                    Func::Expm1
                };
                Ok(Quasi::constant(self.atoms.func(f, &c)))
            }
            _ => Err(Diagnostic::at(
                id.span(),
                format!(
                    "unknown function `{name}`: expected one of {}",
                    FUNCTIONS.join(", ")
                ),
            )),
        }
    }

    /// `sin`, `cos`, `exp` of a constant or of an affine function `A x + B` of the coordinate.
    fn transcendental(&mut self, name: &str, v: &Quasi, span: Span) -> Result<Quasi, Diagnostic> {
        let (a, b) = v.as_affine().ok_or_else(|| {
            Diagnostic::at(
                span,
                format!("`{name}` needs an argument linear in the coordinate"),
            )
        })?;
        if name == "exp" {
            let (exp, factor) =
                crate::symbolic::quasi::anchored_exp(&mut self.atoms, &self.h, &a, &b)
                    .map_err(|e| Diagnostic::at(span, e.to_string()))?;
            let key = TermKey {
                exp,
                ..TermKey::one()
            };
            return Ok(Quasi::zero().plus_term(key, factor));
        }
        // cos(A x + B) = cos(A x) cos B − sin(A x) sin B; sin(A x + B) = sin(A x) cos B + cos(A x) sin B
        let (cb, sb) = self.atoms.cos_sin(&b);
        let (c_coef, s_coef) = if name == "cos" {
            (cb, sb.neg())
        } else {
            (sb, cb)
        };
        let mut out = Quasi::zero();
        for (cos, coef) in [(true, c_coef), (false, s_coef)] {
            if let Some((trig, sign)) = crate::symbolic::quasi::canonical_trig(cos, &a) {
                let key = TermKey {
                    trig,
                    ..TermKey::one()
                };
                out = out.plus_term(key, coef.scale(sign.into()));
            }
        }
        Ok(out)
    }
}

fn parity_word(p: Parity) -> &'static str {
    p.as_str()
}

/// `Some(len)` of a `KernelInputs` field (`Some(None)` for a scalar), `None` when `path` is
/// not a field.
fn input_field_len(path: &str) -> Option<Option<usize>> {
    KernelInputs::FIELDS
        .iter()
        .find(|f| f.path == path)
        .map(|f| f.len)
}

/// The atom of a parameter (`index = (j, field index)` for indexed ones).
fn param_atom(atoms: &mut Atoms, p: &ParamDecl, index: Option<(i128, i128)>) -> Poly {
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

/// A rational as `f64` (correctly rounded for numerator and denominator below 2^53).
pub fn rational_to_f64(r: &Rational) -> f64 {
    let n = r.numer().to_f64().unwrap_or(f64::NAN);
    let d = r.denom().to_f64().unwrap_or(f64::NAN);
    let v = n / d;
    if r.is_negative() && v > 0.0 {
        -v
    } else if r.is_zero() {
        0.0
    } else {
        v
    }
}
