//! The quadrature reference assembler: the Galerkin matrices of docs/model.md §6 (positive
//! convention) from trial functions evaluated from their definitions ([`crate::basis`]), a
//! numerical twist ([`crate::twist`]) and adaptive quadrature ([`gallop_quadrature`]).
//!
//! It shares *inputs* with the generated kernels (`KernelInputs`, the trial set), never
//! formulas. Products of functions of different parity about mid-span are not integrated:
//! they are set to exactly 0 (the parity of each function is the model's,
//! `TrialFunction::parity`).

use crate::basis::Shape;
use crate::twist::{TwistSolution, twist_bvp};
use gallop_kernels::KernelInputs;
use gallop_kernels::Parity;
use gallop_model::assembler::{AssembleError, Assembler, Matrices};
use gallop_model::trial::{InPlane, MAX_INDEX, TrialFunction, TrialSet};
use gallop_model::validate::{self, InvalidValue};
use gallop_quadrature::{QuadratureError, integrate_on_panels};
use nalgebra::DMatrix;

/// Default relative tolerance of every integral (see [`gallop_quadrature`] for its meaning:
/// relative to `max |integrand| · l`). Measured: tightening it 100× moves no entry by more
/// than about 1e-15 of its matrix's largest entry.
pub const DEFAULT_TOLERANCE: f64 = 1e-13;

/// Largest number of functions per plane (`m, n ≤ 8`), the case files' rule.
pub use gallop_model::trial::MAX_PER_PLANE;

/// The name this assembler reports.
const NAME: &str = "reference";

/// The quadrature reference assembler of docs/model.md §6 for one [`TrialSet`] (`m, n ≤ 8`, indices
/// `1..=8`).
#[derive(Debug, Clone)]
pub struct ReferenceAssembler {
    trial: TrialSet,
    tolerance: f64,
}

impl ReferenceAssembler {
    /// An assembler for `trial` with [`DEFAULT_TOLERANCE`].
    pub fn new(trial: TrialSet) -> Self {
        Self::with_tolerance(trial, DEFAULT_TOLERANCE)
    }

    /// An assembler for `trial` whose integrals use the relative tolerance `tol`
    /// (values below 4 eps act as 4 eps; a negative or non-finite `tol` makes every
    /// assembly fail with `BadInput`).
    pub fn with_tolerance(trial: TrialSet, tol: f64) -> Self {
        Self {
            trial,
            tolerance: tol,
        }
    }

    /// The relative tolerance of the integrals.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// The out-of-plane stiffness block in its second form, `−T ∫ phi_wi phi_wk''` (N/m),
    /// which docs/model.md §6 requires to agree with `T ∫ phi_wi' phi_wk'` (the form `K` uses).
    pub fn stiffness_ww_second_derivative_form(
        &self,
        inputs: &KernelInputs,
    ) -> Result<DMatrix<f64>, AssembleError> {
        let basis = self.prepare(inputs)?;
        let outs = basis.out_of_plane();
        let mut k = DMatrix::zeros(outs.len(), outs.len());
        for (r, fi) in outs.iter().enumerate() {
            for (c, fk) in outs.iter().enumerate() {
                let g = basis.product(fi, fk, |s| fi.shape.value(s) * fk.shape.eval(s)[2])?;
                k[(r, c)] = scaled(-inputs.tension, g);
            }
        }
        Ok(k)
    }

    /// Checks the trial set and the inputs, and builds the functions and twists.
    fn prepare(&self, inputs: &KernelInputs) -> Result<Basis, AssembleError> {
        self.check_trial()?;
        validate::kernel_inputs(inputs)?;
        validate::non_negative("tolerance of the reference assembler", self.tolerance)?;
        Basis::new(&self.trial, inputs, self.tolerance)
    }

    /// `Unsupported` unless `m, n ∈ 1..=8`, every index in `1..=8`, no function twice.
    fn check_trial(&self) -> Result<(), AssembleError> {
        let unsupported = |reason: String| AssembleError::Unsupported {
            assembler: NAME.into(),
            trial: self.trial.to_string(),
            reason,
        };
        let (m, n) = (self.trial.in_plane.len(), self.trial.out_of_plane.len());
        if !(1..=MAX_PER_PLANE).contains(&m) || !(1..=MAX_PER_PLANE).contains(&n) {
            return Err(unsupported(format!(
                "it needs 1..={MAX_PER_PLANE} functions in each plane, not m = {m}, n = {n}"
            )));
        }
        let functions = self.trial.functions();
        for (i, f) in functions.iter().enumerate() {
            let index = match *f {
                TrialFunction::InPlane(InPlane::Sym(j) | InPlane::Anti(j)) => j,
                TrialFunction::OutOfPlane(k) => k,
            };
            if !(1..=MAX_INDEX).contains(&index) {
                return Err(unsupported(format!(
                    "{f} has index {index}; indices must be in 1..={MAX_INDEX}"
                )));
            }
            if functions[..i].contains(f) {
                return Err(unsupported(format!("{f} appears twice")));
            }
        }
        Ok(())
    }
}

impl Assembler for ReferenceAssembler {
    fn name(&self) -> &str {
        NAME
    }

    fn trial(&self) -> &TrialSet {
        &self.trial
    }

    /// docs/model.md §6: `M`, `K` (with `T ∫ phi' phi'` for `K_ww`), `C` (aerodynamic terms plus modal
    /// damping `2 xi sqrt(M_ii K_ii)`), `H`; `out` is resized if it has the wrong size.
    fn assemble_into(
        &self,
        inputs: &KernelInputs,
        out: &mut Matrices,
    ) -> Result<(), AssembleError> {
        let basis = self.prepare(inputs)?;
        let n = self.trial.len();
        out.ensure_size(n);
        let integrals = Integrals::compute(&basis)?;
        fill_matrices(&basis, &integrals, inputs, out);
        check_finite(out)
    }
}

/// One trial function with its shape, and its twist when it is out-of-plane.
struct Member {
    function: TrialFunction,
    shape: Shape,
    twist: Option<TwistSolution>,
}

/// The trial functions of one assembly, in matrix order, with what integration needs.
struct Basis {
    members: Vec<Member>,
    in_plane: usize,
    span: f64,
    tolerance: f64,
}

impl Basis {
    /// Evaluates the Irvine roots used and solves one twist BVP per `w<k>`.
    fn new(
        trial: &TrialSet,
        inputs: &KernelInputs,
        tolerance: f64,
    ) -> Result<Basis, AssembleError> {
        let span = inputs.span;
        let mut members = Vec::with_capacity(trial.len());
        for f in trial.functions() {
            let (shape, twist) = match f {
                TrialFunction::InPlane(InPlane::Sym(j)) => (
                    Shape::Sym {
                        b: validate::sym_root(inputs, j)?,
                        span,
                    },
                    None,
                ),
                TrialFunction::InPlane(InPlane::Anti(j)) => (
                    Shape::Sine {
                        half_waves: 2 * j,
                        span,
                    },
                    None,
                ),
                TrialFunction::OutOfPlane(k) => (
                    Shape::Sine {
                        half_waves: k,
                        span,
                    },
                    Some(twist_bvp(k, inputs)?),
                ),
            };
            members.push(Member {
                function: f,
                shape,
                twist,
            });
        }
        Ok(Basis {
            members,
            in_plane: trial.in_plane.len(),
            span,
            tolerance,
        })
    }

    /// The out-of-plane members, in order.
    fn out_of_plane(&self) -> &[Member] {
        &self.members[self.in_plane..]
    }

    /// `∫_0^l integrand` for a product of `a` and `b` (or of their derivatives or twists),
    /// exactly 0 when their parities differ; panels: one per half wave of the faster.
    fn product<F: Fn(f64) -> f64>(
        &self,
        a: &Member,
        b: &Member,
        integrand: F,
    ) -> Result<f64, AssembleError> {
        if a.function.parity() != b.function.parity() {
            return Ok(0.0);
        }
        let panels = a.shape.half_waves().max(b.shape.half_waves());
        self.integral(panels, integrand)
    }

    /// `∫_0^l integrand` on `panels` equal panels.
    fn integral<F: Fn(f64) -> f64>(&self, panels: u32, integrand: F) -> Result<f64, AssembleError> {
        let breaks: Vec<f64> = (0..=panels)
            .map(|i| self.span * f64::from(i) / f64::from(panels))
            .collect();
        integrate_on_panels(integrand, &breaks, self.tolerance).map_err(assemble_error)
    }
}

/// The integrals of docs/model.md §6, indexed in matrix order.
struct Integrals {
    /// `∫ phi_i phi_j` for every pair (both planes; `C` needs the cross terms).
    gram: DMatrix<f64>,
    /// `∫ phi_i' phi_j'` within each plane (0 across planes, unused).
    slopes: DMatrix<f64>,
    /// `∫ phi_i` for in-plane functions (0 for out-of-plane, unused).
    means: Vec<f64>,
    /// `∫ phi_i phi_th_k`, column `c` for the `c`-th out-of-plane function.
    twists: DMatrix<f64>,
}

impl Integrals {
    /// Every integral the matrices need, each pair once.
    fn compute(basis: &Basis) -> Result<Integrals, AssembleError> {
        let n = basis.members.len();
        let outs = basis.out_of_plane();
        let mut gram = DMatrix::zeros(n, n);
        let mut slopes = DMatrix::zeros(n, n);
        let mut means = vec![0.0; n];
        let mut twists = DMatrix::zeros(n, outs.len());
        for (i, a) in basis.members.iter().enumerate() {
            for (j, b) in basis.members.iter().enumerate().skip(i) {
                let g = basis.product(a, b, |s| a.shape.value(s) * b.shape.value(s))?;
                gram[(i, j)] = g;
                gram[(j, i)] = g;
                if (i < basis.in_plane) == (j < basis.in_plane) {
                    let d = basis.product(a, b, |s| a.shape.slope(s) * b.shape.slope(s))?;
                    slopes[(i, j)] = d;
                    slopes[(j, i)] = d;
                }
            }
            if i < basis.in_plane && a.function.parity() == Parity::Even {
                means[i] = basis.integral(a.shape.half_waves(), |s| a.shape.value(s))?;
            }
            for (c, w) in outs.iter().enumerate() {
                if let Some(th) = &w.twist {
                    twists[(i, c)] = basis.product(a, w, |s| a.shape.value(s) * th.value(s))?;
                }
            }
        }
        Ok(Integrals {
            gram,
            slopes,
            means,
            twists,
        })
    }
}

/// `c · g`, exactly `+0.0` when `g` is an exact (parity) zero.
fn scaled(c: f64, g: f64) -> f64 {
    if g == 0.0 { 0.0 } else { c * g }
}

/// Writes `M, K, C, H` of docs/model.md §6 from the integrals.
fn fill_matrices(basis: &Basis, ints: &Integrals, inputs: &KernelInputs, out: &mut Matrices) {
    let n = basis.members.len();
    let m_in = basis.in_plane;
    let axial = inputs.ea * inputs.kappa * inputs.kappa / inputs.span;
    let a = &inputs.aero;
    for i in 0..n {
        for j in 0..n {
            let (vi, vj) = (i < m_in, j < m_in);
            let g = ints.gram[(i, j)];
            let same_plane = vi == vj;
            out.m[(i, j)] = if same_plane {
                scaled(inputs.mass, g)
            } else {
                0.0
            };
            out.k[(i, j)] = match (vi, vj) {
                (true, true) => {
                    scaled(inputs.tension, ints.slopes[(i, j)])
                        + scaled(axial, ints.means[i] * ints.means[j])
                }
                (false, false) => scaled(inputs.tension, ints.slopes[(i, j)]),
                _ => 0.0,
            };
            let c_aero = match (vi, vj) {
                (true, true) => -a.c2v,
                (true, false) => -a.c2w,
                (false, true) => -a.c3v,
                (false, false) => -a.c3w,
            };
            out.c[(i, j)] = scaled(c_aero, g);
            out.h[(i, j)] = if vj {
                0.0
            } else {
                let c_twist = if vi { -a.c2th } else { -a.c3th };
                scaled(c_twist, ints.twists[(i, j - m_in)])
            };
        }
    }
    for i in 0..n {
        out.c[(i, i)] += 2.0 * inputs.damping * (out.m[(i, i)] * out.k[(i, i)]).sqrt();
    }
}

/// `NoConvergence` if any entry overflowed (finite inputs whose products are not).
fn check_finite(out: &Matrices) -> Result<(), AssembleError> {
    let named = [("M", &out.m), ("C", &out.c), ("K", &out.k), ("H", &out.h)];
    for (name, mat) in named {
        if let Some(v) = mat.iter().find(|v| !v.is_finite()) {
            return Err(AssembleError::NoConvergence {
                assembler: NAME.into(),
                what: format!("an entry of {name} is {v}: the inputs are too large to combine"),
            });
        }
    }
    Ok(())
}

/// A failed integral as the error of this assembler: a bad breakpoint or tolerance is a bad
/// input, anything else did not converge.
fn assemble_error(e: QuadratureError) -> AssembleError {
    match e {
        QuadratureError::BadInput {
            what,
            value,
            reason,
        } => InvalidValue::new(what, value, reason).into(),
        other => AssembleError::NoConvergence {
            assembler: "reference".into(),
            what: other.to_string(),
        },
    }
}
