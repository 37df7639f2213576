//! The description reference: the Galerkin matrices of *any* description, computed by
//! evaluating the description itself at run time (docs/verification.md §1).
//!
//! It shares the parse and the resolved [`Model`] with the generator, never its symbolic
//! stages: every formula of a family and of an entry is evaluated numerically (the coordinate
//! as a third-order dual number from `num-dual`, so `d(…)` is exact differentiation of the
//! numbers, not a difference), and every `int(…)` by the adaptive quadrature of
//! `gallop-quadrature`. No closed form, no parity, no simplification: the exact zeros of the
//! generated kernels come out here as round-off, and a wrong `parity` declaration shows as a
//! disagreement. A family a user adds needs no code here.
//!
//! Invariants: the entries are computed in the order of the description's rules (within a
//! rule, rows then columns), so `X[i, i]` in a later rule reads what the earlier rules left,
//! as in the generator; a non-finite integrand or a panel that does not converge is an error
//! naming the entry, never a number.

mod compile;

use compile::{Func, KernelProgram, Node};
pub use compile::{MAX_DERIVATIVES, compile};

use crate::error::Diagnostic;
use crate::ir::{KernelSpec, MATRICES, Model, resolve_request};
use crate::parse::{BinOp, KernelRequest};
use gallop_kernels::KernelInputs;
use num_dual::{Dual3_64, DualNum};
use std::cell::RefCell;
use std::collections::HashMap;

/// Initial panels of every integral (equal parts of the span), before adaptive bisection.
pub const DEFAULT_PANELS: u32 = 16;

/// Relative tolerance of every integral (of `max |integrand| · l`, see `gallop-quadrature`).
pub const DEFAULT_TOLERANCE: f64 = 1e-13;

/// `M, C, K, H` of one kernel, each row-major `dim × dim`, in the order of [`MATRICES`].
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceMatrices {
    /// `N = m + n`.
    pub dim: usize,
    /// `entries[matrix][row * dim + col]`.
    pub entries: [Vec<f64>; 4],
}

/// A failure to evaluate an entry at given inputs.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{matrix}[{row}, {col}] of kernel `{kernel}`: {reason}")]
pub struct EvaluationError {
    /// The kernel.
    pub kernel: String,
    /// `M`, `C`, `K` or `H`.
    pub matrix: &'static str,
    /// Row.
    pub row: usize,
    /// Column.
    pub col: usize,
    /// What went wrong.
    pub reason: String,
}

/// The description reference of one kernel: its numeric programs and the quadrature settings.
#[derive(Debug, Clone)]
pub struct DescriptionReference {
    spec: KernelSpec,
    program: KernelProgram,
    panels: u32,
    tolerance: f64,
}

impl DescriptionReference {
    /// The reference of kernel `request` of `model` (the same resolution as the generator's).
    pub fn new(model: &Model, request: &KernelRequest) -> Result<Self, Diagnostic> {
        let spec = resolve_request(model, request)?;
        Self::of_spec(model, spec)
    }

    /// The reference of a resolved kernel.
    pub fn of_spec(model: &Model, spec: KernelSpec) -> Result<Self, Diagnostic> {
        let program = compile(model, &spec)?;
        Ok(DescriptionReference {
            spec,
            program,
            panels: DEFAULT_PANELS,
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// The same reference with `panels` initial panels (at least 1) and relative tolerance
    /// `tolerance` for every integral.
    pub fn with_quadrature(mut self, panels: u32, tolerance: f64) -> Self {
        self.panels = panels.max(1);
        self.tolerance = tolerance;
        self
    }

    /// The kernel.
    pub fn spec(&self) -> &KernelSpec {
        &self.spec
    }

    /// The matrices at `inputs`.
    pub fn assemble(&self, inputs: &KernelInputs) -> Result<ReferenceMatrices, EvaluationError> {
        let n = self.spec.dim();
        let values = inputs.to_array();
        let mut out = ReferenceMatrices {
            dim: n,
            entries: std::array::from_fn(|_| vec![0.0; n * n]),
        };
        let eval = Evaluator {
            program: &self.program,
            inputs: &values,
            fields: RefCell::new(HashMap::new()),
            panels: self.panels,
            tolerance: self.tolerance,
        };
        for entry in &self.program.entries {
            let fail = |reason: String| EvaluationError {
                kernel: self.spec.name.clone(),
                matrix: MATRICES[entry.matrix],
                row: entry.row,
                col: entry.col,
                reason,
            };
            let value = eval
                .scalar(&entry.value, &out)
                .map_err(|e| fail(e.to_string()))?;
            if !value.is_finite() {
                return Err(fail(format!("the entry is {value}")));
            }
            let slot = &mut out.entries[entry.matrix][entry.row * n + entry.col];
            *slot = if entry.add { *slot + value } else { value };
        }
        Ok(out)
    }
}

/// One evaluation: the inputs as numbers, and the fields of the trial functions at the
/// quadrature nodes seen so far (every integral of a kernel starts from the same panels, so
/// their nodes repeat).
struct Evaluator<'a> {
    program: &'a KernelProgram,
    inputs: &'a [f64],
    fields: RefCell<HashMap<(usize, u64), Vec<Dual3_64>>>,
    panels: u32,
    tolerance: f64,
}

impl Evaluator<'_> {
    /// A formula of an entry (no coordinate outside `int`).
    fn scalar(
        &self,
        node: &Node,
        matrices: &ReferenceMatrices,
    ) -> Result<f64, gallop_quadrature::QuadratureError> {
        let mut failure = None;
        let v = self.jet(node, None, &[], matrices, &mut failure);
        match failure {
            Some(e) => Err(e),
            None => Ok(v.re),
        }
    }

    /// `∫_0^l body ds`.
    fn integral(
        &self,
        body: &Node,
        matrices: &ReferenceMatrices,
    ) -> Result<f64, gallop_quadrature::QuadratureError> {
        let span = self.inputs[0];
        let breaks: Vec<f64> = (0..=self.panels)
            .map(|i| span * f64::from(i) / f64::from(self.panels))
            .collect();
        let inner = RefCell::new(None);
        let f = |s: f64| {
            let mut failure = None;
            let v = self.jet(body, Some(s), &[], matrices, &mut failure);
            if let Some(e) = failure {
                inner.borrow_mut().get_or_insert(e);
                return f64::NAN;
            }
            v.re
        };
        let result = gallop_quadrature::integrate_on_panels(f, &breaks, self.tolerance);
        match inner.into_inner() {
            Some(e) => Err(e),
            None => result,
        }
    }

    /// Field `field` of trial `trial` at `s`.
    fn field(&self, trial: usize, field: usize, s: f64) -> Dual3_64 {
        let key = (trial, s.to_bits());
        if let Some(values) = self.fields.borrow().get(&key) {
            return values[field];
        }
        let program = &self.program.trials[trial];
        let mut locals: Vec<Dual3_64> = Vec::with_capacity(program.lets.len());
        let empty = ReferenceMatrices {
            dim: 0,
            entries: Default::default(),
        };
        let mut failure = None;
        for node in &program.lets {
            let v = self.jet(node, Some(s), &locals, &empty, &mut failure);
            locals.push(v);
        }
        let values: Vec<Dual3_64> = program
            .fields
            .iter()
            .map(|(_, node)| self.jet(node, Some(s), &locals, &empty, &mut failure))
            .collect();
        let v = values[field];
        self.fields.borrow_mut().insert(key, values);
        v
    }

    /// The value of `node` at coordinate `s` (`None` in an entry outside `int`), with its
    /// first three derivatives in `s`.
    fn jet(
        &self,
        node: &Node,
        s: Option<f64>,
        locals: &[Dual3_64],
        matrices: &ReferenceMatrices,
        failure: &mut Option<gallop_quadrature::QuadratureError>,
    ) -> Dual3_64 {
        let mut go = |n: &Node| self.jet(n, s, locals, matrices, failure);
        match node {
            Node::Const(v) => Dual3_64::from_re(*v),
            Node::Input(i) => Dual3_64::from_re(self.inputs[*i]),
            Node::Coordinate => Dual3_64::new(s.unwrap_or(f64::NAN), 1.0, 0.0, 0.0),
            Node::Local(i) => locals[*i],
            Node::Field { trial, field } => match s {
                Some(s) => self.field(*trial, *field, s),
                None => Dual3_64::from_re(f64::NAN),
            },
            Node::Entry { matrix, row, col } => {
                Dual3_64::from_re(matrices.entries[*matrix][row * matrices.dim + col])
            }
            Node::Int(body) => match self.integral(body, matrices) {
                Ok(v) => Dual3_64::from_re(v),
                Err(e) => {
                    failure.get_or_insert(e);
                    Dual3_64::from_re(f64::NAN)
                }
            },
            Node::Derivative(a) => {
                let v = go(a);
                Dual3_64::new(v.v1, v.v2, v.v3, f64::NAN)
            }
            Node::Call(f, a) => {
                let v = go(a);
                match f {
                    Func::Sin => v.sin(),
                    Func::Cos => v.cos(),
                    Func::Exp => v.exp(),
                    Func::Expm1 => v.exp_m1(),
                    Func::Sqrt => v.sqrt(),
                }
            }
            Node::Neg(a) => -go(a),
            Node::Binary(op, a, b) => {
                let (x, y) = (go(a), go(b));
                match op {
                    BinOp::Add => x + y,
                    BinOp::Sub => x - y,
                    BinOp::Mul => x * y,
                    BinOp::Div => x / y,
                    BinOp::Pow => Dual3_64::from_re(f64::NAN),
                }
            }
            Node::Powi(a, n) => go(a).powi(*n),
        }
    }
}
