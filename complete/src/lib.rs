//! The complete-model validation harness (docs/model.md §8, paper §2 eq. (7)–(8) and §6.1).
//!
//! The reduced model of paper §3 (and every Galerkin result of `gallop`) is checked here
//! against the *complete* linear equations (7) with boundary conditions (8), constant `T` and
//! `kappa` of the reference state, all four fields `u, v, w, theta`, bending and torsion
//! included, solved by a C¹ Hermite-cubic Ritz finite-element method on a mesh graded towards
//! the supports ([`Grid`]), where the bending boundary layers (decay length `sqrt(EI/T)`)
//! live.
//!
//! # The energy whose Euler–Lagrange system is eq. (7)
//!
//! With the strains of paper eq. (2)–(3), `eps = u' − kappa v`, `kappa1 = theta' + kappa w'`,
//! `kappa2 = −w'' + kappa theta`, `kappa3 = v'' + (kappa u)'`, and the rotations
//! `theta3 = v' + kappa u`, `theta2 = −w'` on which the prestress `T` works, the
//! potential energy of an increment is
//!
//! ```text
//! Π = ½ ∫ [ EA eps² + EI3 kappa3² + T (v' + kappa u)²          (in plane)
//!         + GJ kappa1² + EI2 kappa2² + T w'² ] ds − ∫ (b1 u + b2 v + b3 w + c1 theta) ds.
//! ```
//!
//! Its first variation, integrated by parts, term by term (constant `T`, `kappa`):
//! - `EA eps (δu' − kappa δv)` gives `−(EA eps)'` in the `u` equation and `−kappa EA eps` in
//!   the `v` equation;
//! - `EI3 kappa3 (δv'' + kappa δu')` gives `(EI3 kappa3)''` (`v`) and `−kappa (EI3 kappa3)'`
//!   (`u`);
//! - `T (v' + kappa u)(δv' + kappa δu)` gives `−(T (v' + kappa u))'` (`v`) and
//!   `kappa T (v' + kappa u)` (`u`);
//! - `EI2 kappa2 (−δw'' + kappa δtheta)` gives `−(EI2 kappa2)''` (`w`) and
//!   `kappa EI2 kappa2` (`theta`);
//! - `GJ kappa1 (δtheta' + kappa δw')` gives `−(GJ kappa1)'` (`theta`) and
//!   `−(kappa GJ kappa1)'` (`w`);
//! - `T w' δw'` gives `−(T w')'` (`w`).
//!
//! Setting `δΠ = 0` for every variation and changing the overall sign:
//! ```text
//! u:      EA (u' − kappa v)' + EI3 kappa (v'' + (kappa u)')' − T kappa (v' + kappa u) + b1 = 0
//! v:      EA kappa (u' − kappa v) − EI3 (v'' + (kappa u)')'' + (T (v' + kappa u))' + b2 = 0
//! w:      EI2 (−w'' + kappa theta)'' + GJ (kappa (kappa w' + theta'))' + (T w')' + b3 = 0
//! theta:  GJ (kappa w' + theta')' − EI2 kappa (−w'' + kappa theta) + c1 = 0
//! ```
//! which is eq. (7) term by term once `b_i`, `c1` carry the aerodynamic, damping and inertia
//! forces. The boundary terms are `[EA eps δu + …]`: with the essential conditions
//! `u = v = w = 0` at `s = 0, l` (so `δu = δv = δw = 0` there), what remains is
//! `[EI3 kappa3 δv' − EI2 kappa2 δw' + GJ kappa1 δtheta]_0^l = 0` for free `δv'`, `δw'`,
//! `δtheta`: the natural conditions `kappa3 = kappa2 = kappa1 = 0` of eq. (8). A Ritz method
//! on this energy therefore imposes only `u = v = w = 0` and takes the moment conditions of
//! (8) weakly; at the supports the computed `kappa2` tends to zero as the mesh is refined
//! (docs/model.md §8: "at the supports the complete `kappa2` vanishes").
//!
//! # Discrete equations
//! In the positive convention of docs/model.md §6, `M ẍ + C ẋ + (K + H) x = f` with `K` the Hessian of
//! `Π`, `M` from `m (u² + v² + w²) + J1 theta²` (docs/model.md §8: inertia `m` on `u, v, w`, `J1` on
//! `theta`), `C` from the viscous damping `c_u u̇² + c_v v̇² + c_w ẇ² + c_theta thetȧ²` minus
//! the aerodynamic velocity terms of eq. (25), `b2 = c2th theta + c2v v̇ + c2w ẇ`,
//! `b3 = c3th theta + c3v v̇ + c3w ẇ` (no aerodynamic couple), and `H` minus the aerodynamic
//! twist terms: `C ∋ −∫ N_v (c2v N_v + c2w N_w) + N_w (c3v N_v + c3w N_w)`,
//! `H = −∫ (c2th N_v + c3th N_w) N_theta`.
//!
//! # What the harness computes (docs/model.md §8)
//! - [`CompleteModel::static_response`]: `w`, `theta`, `kappa2` under a uniform `b3`,
//!   complete vs reduced, with the agreement and boundary-layer figures.
//! - [`CompleteModel::normal_modes`]: the first two w-dominated out-of-plane modes (chosen by
//!   shape) and the near-uniform twist mode, against the reduced model's frequencies.
//! - [`self_adjointness`]: the reduced model with the neglected term put back, under an end
//!   torque: `w_max / (theta_max d)` and `w_max / (theta_max l)`.
//! - [`twist_inertia_ratios`]: `J1 omega² / (EI kappa²)` per out-of-plane function, with the
//!   warning above 0.1.
//! - [`critical_speed`]: the first critical wind speed of the complete model on the branch
//!   that continues a Galerkin critical mode.
//!
//! # Figures
//! Measured with the default [`Grid`] (tests in `verify/tests/complete_*.rs`; the independent
//! values in `tests/reference/`):
//! - sample cable, no wind: out-of-plane frequencies 1.3994089 and 2.7988827 rad/s (the
//!   independent values: 1.3994089, 2.7988827), `−1.2e-6` and `+2.2e-5` from the reduced
//!   model; twist mode 2.4450 rad/s; static agreement beyond 2 m `2.5e-8` (w), `6.3e-6`
//!   (theta), `2.2e-3` (kappa2); self-adjointness ratios `4.87e-7` (by d), `1.13e-8` (by l);
//!   `J1 omega²/(EI kappa²) = 0.327` for w1 (`J1 = 1.686e-4 kg m`).
//! - CS2-like, `d0 = 3 m`, {sym1; w1}, `J1 = 1.686e-4 kg m`: Galerkin 6.291088 m/s; complete
//!   6.438142 (`+2.34 %`; the independent value 6.43814); with `J1/1000` 6.289905
//!   (`−1.9e-4`); `H` neglected 6.400648 vs 6.400619 (`+4.5e-6`);
//!   `J1 omega²/(EI kappa²) = 2.858` for w1.

mod adjoint;
mod arnoldi;
pub mod band;
mod critical;
pub mod fem;
mod mesh;
mod modes;
mod ratios;
mod shift_invert;
mod statics;
pub mod study;

pub use adjoint::{SelfAdjointness, self_adjointness};
pub use critical::{
    CompleteCritical, CriticalModeShape, CriticalOptions, complete_matrices, critical_speed,
    galerkin_critical,
};
pub use mesh::{Grid, MAX_ELEMENTS};
pub use modes::{ModeShape, NormalModes};
pub use ratios::{TWIST_INERTIA_WARNING, TwistInertiaRatios, twist_inertia_ratios};
pub use statics::{
    AGREEMENT_MARGIN, Agreement, BoundaryLayer, Profile, StaticConvergence, StaticResponse,
    drag_load, reduced_static, static_convergence,
};

use fem::{Dofs, FeMatrices, Fields, Physics};
use gallop_model::inputs::Roots;
use gallop_model::section::SectionError;
use gallop_model::stability::StabilityError;
use gallop_model::state::StateError;
use gallop_model::trial::TrialError;
use gallop_model::validate::{self, InvalidValue};
use gallop_model::{AeroCoefficients, Case, KernelInputs, ReferenceState};
use thiserror::Error;

/// An error of the complete-model harness: one sentence naming the value at fault.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum CompleteError {
    /// A grid parameter is out of range.
    #[error("grid parameter `{field}` is {value}, but it must be {reason}")]
    BadGrid {
        /// The [`Grid`] field.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// The grid would have too many elements.
    #[error("the grid would need more than {limit} elements; use a coarser grid")]
    TooManyElements {
        /// The limit, [`MAX_ELEMENTS`].
        limit: usize,
    },
    /// An input value is out of range.
    #[error(transparent)]
    BadInput(#[from] InvalidValue),
    /// The reference state could not be built.
    #[error(transparent)]
    State(#[from] StateError),
    /// The trial functions could not be built.
    #[error(transparent)]
    Trial(#[from] TrialError),
    /// The section could not be evaluated.
    #[error(transparent)]
    Section(#[from] SectionError),
    /// The Galerkin analysis failed.
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// The reduced model failed (the path, the state, the Galerkin analysis).
    #[error(transparent)]
    Model(#[from] gallop_model::ModelError),
    /// A solver of `gallop_model::solve` found no root.
    #[error("the complete-model crossing could not be refined: {0}")]
    Solve(#[from] gallop_model::solve::SolveError),
    /// A matrix that must be invertible is singular.
    #[error("the {what} is singular")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },
    /// An iteration did not converge.
    #[error("the {what} did not converge")]
    NoConvergence {
        /// What did not converge.
        what: String,
    },
    /// A mode asked for was not found.
    #[error("{what}")]
    ModeNotFound {
        /// Which mode, and why.
        what: String,
    },
}

/// The boundary-layer length `sqrt(EI/T)` (m) of the bending terms at tension `tension` (N)
/// (docs/model.md §8).
pub fn boundary_layer_length(case: &Case, tension: f64) -> f64 {
    (case.cable.ei / tension).sqrt()
}

/// The complete model's out-of-plane problem at one reference state, without wind forces
/// (docs/model.md §8): `w` and `theta` on the graded mesh, with `K` and `M` assembled. (Without wind
/// the in-plane block decouples and plays no part in the static and modal comparisons.)
#[derive(Debug, Clone)]
pub struct CompleteModel {
    /// The reference state (its `T` and `kappa` are used, constant along the span).
    pub state: ReferenceState,
    /// The grid.
    pub grid: Grid,
    /// Polar inertia `J1` (kg m).
    pub polar_inertia: f64,
    /// The kernel inputs of the reduced model at the same state (no wind forces).
    pub(crate) inputs: KernelInputs,
    /// The out-of-plane dofs.
    pub(crate) dofs: Dofs,
    /// Their matrices.
    pub(crate) matrices: FeMatrices,
    /// Span `l` (m).
    pub(crate) span: f64,
}

impl CompleteModel {
    /// Builds the out-of-plane complete model of `case` at `state` on `grid` (docs/model.md
    /// §8), with the cable's polar inertia ([`gallop_model::Cable::polar_inertia`]).
    pub fn new(case: &Case, state: &ReferenceState, grid: Grid) -> Result<Self, CompleteError> {
        let j1 = case.cable.polar_inertia().value;
        Self::with_polar_inertia(case, state, grid, j1)
    }

    /// As [`CompleteModel::new`] with the polar inertia `j1` (kg m, positive) given.
    pub fn with_polar_inertia(
        case: &Case,
        state: &ReferenceState,
        grid: Grid,
        j1: f64,
    ) -> Result<Self, CompleteError> {
        validate::positive("polar inertia J1", j1)?;
        let inputs = gallop_model::inputs::kernel_inputs(
            case,
            state,
            &AeroCoefficients::default(),
            Roots::all(),
        )?;
        let layer = boundary_layer_length(case, state.tension);
        let nodes = grid.nodes(case.cable.span, layer)?;
        let dofs = Dofs::new(nodes, Fields::OutOfPlane);
        let physics = physics_at(case, state, j1, [0.0; 4], AeroCoefficients::default());
        let matrices = dofs.assemble(&physics);
        Ok(CompleteModel {
            state: state.clone(),
            grid,
            polar_inertia: j1,
            inputs,
            dofs,
            matrices,
            span: case.cable.span,
        })
    }

    /// The node abscissae of the mesh (m).
    pub fn nodes(&self) -> &[f64] {
        &self.dofs.nodes
    }

    /// The number of free out-of-plane dofs.
    pub fn dof_count(&self) -> usize {
        self.dofs.len()
    }
}

/// The coefficients of eq. (7) for `case` at `state`, with polar inertia `j1` (kg m), viscous
/// damping `damping` = `[c_u, c_v, c_w, c_theta]` and aerodynamic coefficients `aero`.
pub(crate) fn physics_at(
    case: &Case,
    state: &ReferenceState,
    j1: f64,
    damping: [f64; 4],
    aero: AeroCoefficients,
) -> Physics {
    let c = &case.cable;
    Physics {
        tension: state.tension,
        kappa: state.kappa,
        ea: c.ea,
        ei: c.ei,
        gj: c.gj,
        mass: c.mass,
        polar_inertia: j1,
        damping,
        aero,
    }
}
