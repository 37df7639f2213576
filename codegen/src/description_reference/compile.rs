//! Compilation of a resolved description into numeric programs: names looked up once, family
//! bodies run at their index (the `if` branches and the indices of parameters decided), so
//! evaluation at a quadrature node is a walk over [`Node`]s with no name lookups. This is the
//! description read as numbers: nothing here integrates or simplifies symbolically.

use crate::error::Diagnostic;
use crate::ir::{KernelSpec, MATRICES, Model, TrialRef, field_path, rational_to_f64};
use crate::parse::{BinOp, EntryRule, Expr, Family, ParamDecl, Stmt};
use gallop_kernels::KernelInputs;
use proc_macro2::Ident;

/// Most nested `d(…)` a formula may take (the jets of the evaluator carry three derivatives).
pub const MAX_DERIVATIVES: usize = 3;

/// A built-in function of one argument, evaluated numerically.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    /// `sin`
    Sin,
    /// `cos`
    Cos,
    /// `exp`
    Exp,
    /// `expm1`
    Expm1,
    /// `sqrt`
    Sqrt,
}

/// A formula with its names resolved.
#[derive(Debug, Clone)]
pub enum Node {
    /// A number known at compilation (constants folded).
    Const(f64),
    /// Entry `index` of [`KernelInputs::to_array`].
    Input(usize),
    /// The coordinate `s`.
    Coordinate,
    /// The `let` of slot `index` of the trial function being evaluated.
    Local(usize),
    /// Field `field` of trial function `trial` (its position in the kernel) at the node.
    Field {
        /// Position of the trial function in the kernel.
        trial: usize,
        /// Position of the field in the trial's program.
        field: usize,
    },
    /// An entry of a matrix as the rules before left it.
    Entry {
        /// Position in [`MATRICES`].
        matrix: usize,
        /// Row.
        row: usize,
        /// Column.
        col: usize,
    },
    /// `int(…)` over the span.
    Int(Box<Node>),
    /// `d(…)` in the coordinate.
    Derivative(Box<Node>),
    /// A built-in function.
    Call(Func, Box<Node>),
    /// `-a`.
    Neg(Box<Node>),
    /// `a op b` (`op` not `^`).
    Binary(BinOp, Box<Node>, Box<Node>),
    /// `a ^ n`, `n` an integer.
    Powi(Box<Node>, i32),
}

impl Node {
    fn constant(&self) -> Option<f64> {
        match self {
            Node::Const(v) => Some(*v),
            _ => None,
        }
    }
}

/// One trial function as a program: its `let`s in order (each a slot) and its fields.
#[derive(Debug, Clone)]
pub struct TrialProgram {
    /// `sym2`.
    pub name: String,
    /// The `let`s that are not constants, in order; slot `i` is `lets[i]`.
    pub lets: Vec<Node>,
    /// The fields (`phi`, `theta`) and their formulas.
    pub fields: Vec<(String, Node)>,
}

/// One matrix entry to compute: `matrix[row, col] (+)= value`.
#[derive(Debug, Clone)]
pub struct EntryProgram {
    /// Position in [`MATRICES`].
    pub matrix: usize,
    /// Row.
    pub row: usize,
    /// Column.
    pub col: usize,
    /// `+=` rather than `=`.
    pub add: bool,
    /// The formula.
    pub value: Node,
}

/// A kernel's numeric programs: its trial functions and its entries in rule order.
#[derive(Debug, Clone)]
pub struct KernelProgram {
    /// The trial functions in matrix order.
    pub trials: Vec<TrialProgram>,
    /// The entries, in the order of the rules and, within a rule, rows then columns.
    pub entries: Vec<EntryProgram>,
}

/// Compiles the programs of kernel `spec` of `model`.
pub fn compile(model: &Model, spec: &KernelSpec) -> Result<KernelProgram, Diagnostic> {
    let trials = spec
        .functions
        .iter()
        .map(|t| compile_trial(model, t))
        .collect::<Result<Vec<_>, _>>()?;
    let mut entries = Vec::new();
    for rule in &model.description.entries {
        let matrix = MATRICES
            .iter()
            .position(|m| rule.matrix == m)
            .ok_or_else(|| Diagnostic::at(rule.matrix.span(), "unknown matrix"))?;
        let rows = spec.positions_in(rule.row.1.map(|p| p.0));
        let cols = spec.positions_in(rule.col.1.map(|p| p.0));
        for &row in &rows {
            for &col in &cols {
                if rule.add && row != col {
                    continue;
                }
                let entry = EntryScope {
                    rule,
                    row,
                    col,
                    trials: &trials,
                };
                let mut c = Compiler::new(model, Vec::new(), Some(entry));
                let value = c.expr(&rule.expr)?;
                entries.push(EntryProgram {
                    matrix,
                    row,
                    col,
                    add: rule.add,
                    value,
                });
            }
        }
    }
    Ok(KernelProgram { trials, entries })
}

fn compile_trial(model: &Model, trial: &TrialRef) -> Result<TrialProgram, Diagnostic> {
    let fam: &Family = &model.description.families[trial.family];
    let index = (fam.index.var.to_string(), Node::Const(trial.index as f64));
    let mut c = Compiler::new(model, vec![index], None);
    let mut fields = Vec::new();
    c.body(&fam.body, &mut fields)?;
    Ok(TrialProgram {
        name: trial.name.clone(),
        lets: c.lets,
        fields,
    })
}

/// The entry being compiled and the trial programs its fields come from.
struct EntryScope<'a> {
    rule: &'a EntryRule,
    row: usize,
    col: usize,
    trials: &'a [TrialProgram],
}

struct Compiler<'a> {
    model: &'a Model,
    /// Names in scope, innermost last: the family index and the `let`s.
    scope: Vec<(String, Node)>,
    /// The non-constant `let`s so far; `Node::Local(i)` is `lets[i]`.
    lets: Vec<Node>,
    entry: Option<EntryScope<'a>>,
    in_int: bool,
    derivatives: usize,
}

impl<'a> Compiler<'a> {
    /// A compiler with `scope` in scope, inside the entry `entry` (`None` in a family body).
    fn new(model: &'a Model, scope: Vec<(String, Node)>, entry: Option<EntryScope<'a>>) -> Self {
        Compiler {
            model,
            scope,
            lets: Vec::new(),
            entry,
            in_int: false,
            derivatives: 0,
        }
    }

    fn body(&mut self, body: &[Stmt], fields: &mut Vec<(String, Node)>) -> Result<(), Diagnostic> {
        for stmt in body {
            match stmt {
                Stmt::Let(name, e) => {
                    let v = self.expr(e)?;
                    let bound = match v {
                        Node::Const(_) => v,
                        other => {
                            self.lets.push(other);
                            Node::Local(self.lets.len() - 1)
                        }
                    };
                    self.scope.push((name.to_string(), bound));
                }
                Stmt::Field(name, e) => {
                    let v = self.expr(e)?;
                    fields.push((name.to_string(), v));
                }
                Stmt::Parity(..) => {}
                Stmt::If {
                    odd,
                    test,
                    then,
                    otherwise,
                } => {
                    let n = self.integer(test)?;
                    let holds = (n.rem_euclid(2) == 1) == *odd;
                    self.body(if holds { then } else { otherwise }, fields)?;
                }
            }
        }
        Ok(())
    }

    fn integer(&mut self, e: &Expr) -> Result<i64, Diagnostic> {
        match self.expr(e)?.constant() {
            Some(v) if v.fract() == 0.0 && v.abs() < 2f64.powi(53) => Ok(v as i64),
            _ => Err(Diagnostic::at(
                e.span(),
                "expected an integer known at generation time",
            )),
        }
    }

    fn expr(&mut self, e: &Expr) -> Result<Node, Diagnostic> {
        Ok(match e {
            Expr::Num(r, _) => Node::Const(rational_to_f64(r)),
            Expr::Name(id) => self.name(id)?,
            Expr::Index(id, args) => self.index(id, args)?,
            Expr::Call(id, args) => self.call(id, args)?,
            Expr::Neg(a, _) => match self.expr(a)? {
                Node::Const(v) => Node::Const(-v),
                other => Node::Neg(Box::new(other)),
            },
            Expr::Binary(BinOp::Pow, a, b, span) => {
                let base = self.expr(a)?;
                let n = self.integer(b)?;
                let n =
                    i32::try_from(n).map_err(|_| Diagnostic::at(*span, "exponent too large"))?;
                match base {
                    Node::Const(v) => Node::Const(v.powi(n)),
                    other => Node::Powi(Box::new(other), n),
                }
            }
            Expr::Binary(op, a, b, _) => {
                let (x, y) = (self.expr(a)?, self.expr(b)?);
                match (x.constant(), y.constant()) {
                    (Some(x), Some(y)) => Node::Const(match op {
                        BinOp::Add => x + y,
                        BinOp::Sub => x - y,
                        BinOp::Mul => x * y,
                        BinOp::Div => x / y,
                        BinOp::Pow => unreachable!("handled above"),
                    }),
                    _ => Node::Binary(*op, Box::new(x), Box::new(y)),
                }
            }
        })
    }

    fn name(&mut self, id: &Ident) -> Result<Node, Diagnostic> {
        let name = id.to_string();
        if let Some((_, v)) = self.scope.iter().rev().find(|(n, _)| *n == name) {
            return Ok(v.clone());
        }
        if name == self.model.coordinate {
            if self.entry.is_some() {
                return Err(Diagnostic::at(
                    id.span(),
                    "matrix entries see the coordinate only through the trial functions",
                ));
            }
            return Ok(Node::Coordinate);
        }
        if name == "pi" {
            return Ok(Node::Const(std::f64::consts::PI));
        }
        if let Some(p) = self.parameter(&name) {
            if p.index.is_some() {
                return Err(Diagnostic::at(
                    id.span(),
                    format!("parameter `{name}` is indexed: write `{name}[…]`"),
                ));
            }
            return input(p, 0, id);
        }
        Err(Diagnostic::at(
            id.span(),
            format!("undefined name `{name}`"),
        ))
    }

    fn parameter(&self, name: &str) -> Option<&ParamDecl> {
        self.model
            .description
            .parameters
            .iter()
            .find(|p| p.name == name)
    }

    fn index(&mut self, id: &Ident, args: &[Expr]) -> Result<Node, Diagnostic> {
        let name = id.to_string();
        if let Some(p) = self.parameter(&name).cloned() {
            let (Some(range), [arg]) = (&p.index, args) else {
                return Err(Diagnostic::at(
                    id.span(),
                    format!("parameter `{name}` takes exactly one index"),
                ));
            };
            let j = self.integer(arg)?;
            if j < range.lo || j > range.hi {
                return Err(Diagnostic::at(
                    arg.span(),
                    format!(
                        "index {j} of `{name}` is outside {}..={}",
                        range.lo, range.hi
                    ),
                ));
            }
            let field_index = match &p.field_index {
                Some(e) => {
                    let index = (range.var.to_string(), Node::Const(j as f64));
                    let mut inner = Compiler::new(self.model, vec![index], None);
                    inner.integer(e)?
                }
                None => 0,
            };
            let fi = usize::try_from(field_index).map_err(|_| {
                Diagnostic::at(arg.span(), format!("`{name}[{j}]` reads a negative index"))
            })?;
            return input(&p, fi, id);
        }
        let Some(entry) = &self.entry else {
            return Err(Diagnostic::at(
                id.span(),
                format!("undefined indexed name `{name}`"),
            ));
        };
        let position = |var: &Ident| {
            if *var == entry.rule.row.0 {
                Ok(entry.row)
            } else if *var == entry.rule.col.0 {
                Ok(entry.col)
            } else {
                Err(Diagnostic::at(
                    var.span(),
                    format!("`{var}` is not an index of this entry"),
                ))
            }
        };
        if let Some(matrix) = MATRICES.iter().position(|m| *m == name) {
            let [Expr::Name(r), Expr::Name(c)] = args else {
                return Err(Diagnostic::at(
                    id.span(),
                    "a matrix entry takes two entry variables",
                ));
            };
            return Ok(Node::Entry {
                matrix,
                row: position(r)?,
                col: position(c)?,
            });
        }
        let [Expr::Name(var)] = args else {
            return Err(Diagnostic::at(
                id.span(),
                format!("`{name}[…]` takes one entry index"),
            ));
        };
        let trial = position(var)?;
        if !self.in_int {
            return Err(Diagnostic::at(
                id.span(),
                "a matrix entry must not depend on the coordinate: integrate with `int(…)`",
            ));
        }
        let program = &entry.trials[trial];
        let field = program
            .fields
            .iter()
            .position(|(n, _)| *n == name)
            .ok_or_else(|| {
                Diagnostic::at(
                    id.span(),
                    format!("trial function {} has no field `{name}`", program.name),
                )
            })?;
        Ok(Node::Field { trial, field })
    }

    fn call(&mut self, id: &Ident, args: &[Expr]) -> Result<Node, Diagnostic> {
        let name = id.to_string();
        let [arg] = args else {
            return Err(Diagnostic::at(
                id.span(),
                format!("`{name}` takes exactly one argument"),
            ));
        };
        match name.as_str() {
            "int" => {
                if self.entry.is_none() {
                    return Err(Diagnostic::at(id.span(), "`int` is for matrix entries"));
                }
                let outer = std::mem::replace(&mut self.in_int, true);
                let v = self.expr(arg);
                self.in_int = outer;
                Ok(Node::Int(Box::new(v?)))
            }
            "d" => {
                self.derivatives += 1;
                if self.derivatives > MAX_DERIVATIVES {
                    return Err(Diagnostic::at(
                        id.span(),
                        format!("at most {MAX_DERIVATIVES} nested `d(…)` are supported"),
                    ));
                }
                let v = self.expr(arg);
                self.derivatives -= 1;
                Ok(match v? {
                    Node::Const(_) => Node::Const(0.0),
                    other => Node::Derivative(Box::new(other)),
                })
            }
            "sin" | "cos" | "exp" | "expm1" | "sqrt" => {
                let f = match name.as_str() {
                    "sin" => Func::Sin,
                    "cos" => Func::Cos,
                    "exp" => Func::Exp,
                    "expm1" => Func::Expm1,
                    _ => Func::Sqrt,
                };
                Ok(match self.expr(arg)? {
                    Node::Const(v) => Node::Const(match f {
                        Func::Sin => v.sin(),
                        Func::Cos => v.cos(),
                        Func::Exp => v.exp(),
                        Func::Expm1 => v.exp_m1(),
                        Func::Sqrt => v.sqrt(),
                    }),
                    other => Node::Call(f, Box::new(other)),
                })
            }
            _ => Err(Diagnostic::at(
                id.span(),
                format!("unknown function `{name}`"),
            )),
        }
    }
}

/// The input node of parameter `p`, entry `index` of an array field.
fn input(p: &ParamDecl, index: usize, at: &Ident) -> Result<Node, Diagnostic> {
    let path = field_path(p);
    let mut offset = 0;
    for f in KernelInputs::FIELDS {
        let len = f.len.unwrap_or(1);
        if f.path == path {
            if index >= len {
                return Err(Diagnostic::at(
                    at.span(),
                    format!(
                        "`{}` reads `{path}[{index}]`, outside its {len} entries",
                        p.name
                    ),
                ));
            }
            return Ok(Node::Input(offset + index));
        }
        offset += len;
    }
    Err(Diagnostic::at(
        at.span(),
        format!("`{path}` is not a KernelInputs field"),
    ))
}
