//! The `ir` stage: a parsed [`Description`] resolved into a [`Model`] (parameters with units
//! and `KernelInputs` sources, families with parity, entry templates), a kernel request into a
//! [`KernelSpec`], and the lowering of one kernel's matrix entries into exact polynomials over
//! atoms ([`LoweredKernel`]) through the symbolic engine (docs/model.md §5–6).
//!
//! This module holds the types at the boundaries. Resolution ([`resolve()`],
//! [`resolve_request`]) checks names, fields, planes and rules; lowering ([`lower_kernel`])
//! evaluates the formulas.

mod lower;
mod resolve;

pub use lower::lower_kernel;
pub use resolve::{resolve, resolve_request};

use crate::parse::{Description, ParamDecl, Plane};
use crate::symbolic::{AtomId, Atoms, Rational};
use gallop_kernels::KernelInputs;
use num_traits::{Signed, ToPrimitive, Zero};

/// The matrices of docs/model.md §6, in the order of `KernelMatrices` fields.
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

/// A kernel to generate: its function name and trial set (in-plane first, docs/model.md §5).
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

    /// The positions (rows or columns) of the functions in `plane`; every one for `None`
    /// (an entry rule's index without a plane).
    pub fn positions_in(&self, plane: Option<Plane>) -> Vec<usize> {
        (0..self.dim())
            .filter(|&i| plane.is_none_or(|p| self.functions[i].plane == p))
            .collect()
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

/// The exact entries of the four matrices: `[matrix][row][col]`, `None` for a structural zero,
/// else the `Let` atom bound to the entry.
pub type MatrixEntries = [Vec<Vec<Option<AtomId>>>; 4];

/// The exact matrices of one kernel, and for a derivative kernel their directional
/// derivatives.
#[derive(Debug, Clone)]
pub struct LoweredKernel {
    /// The kernel.
    pub spec: KernelSpec,
    /// Every atom the entries use (and possibly some they do not).
    pub atoms: Atoms,
    /// `M, C, K, H` entries.
    pub entries: MatrixEntries,
    /// The derivatives of the entries along a tangent of the inputs
    /// ([`crate::differentiate`]), `None` for a plain kernel.
    pub tangents: Option<MatrixEntries>,
}

/// `aero.c2th`.
pub fn field_path(p: &ParamDecl) -> String {
    p.field
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(".")
}

/// `Some(len)` of a `KernelInputs` field (`Some(None)` for a scalar), `None` when `path` is
/// not a field.
fn input_field_len(path: &str) -> Option<Option<usize>> {
    KernelInputs::FIELDS
        .iter()
        .find(|f| f.path == path)
        .map(|f| f.len)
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
