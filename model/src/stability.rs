//! Stability of the reference state (docs/model.md §7): state matrix, eigenvalues, branch
//! tracking along the wind sweep, Hopf crossings bracketed and refined.
//!
//! The engine is generic over where the matrices come from: every function that needs the
//! matrices at a wind speed takes a closure `fill(U, out)` that writes them into a buffer the
//! engine reuses, `FnMut(f64, &mut Matrices) -> Result<(), E>` (wind in m/s). Its error type
//! `E` is the caller's; it only has to accept this module's errors (`E: From<StabilityError>`),
//! so an error of the closure comes back unchanged and the caller sees one error type (e.g.
//! [`crate::ModelError`]). [`crate::analysis::CaseAnalysis`] runs it on a case.
//!
//! - [`state_matrix`], [`eigenvalues`]: `A = [[0, I], [−M⁻¹(K + H), −M⁻¹ C]]` and its spectrum.
//! - [`eigenpair`], [`eigenvalue_derivative`]: right and left eigenvectors by inverse
//!   iteration, and `dlambda/dU = y^H (dA/dU) x / (y^H x)`.
//! - [`sweep`]: eigenvalues, `max Re lambda` and tracked branches over a wind grid; its
//!   per-wind loop allocates only its output records.
//! - [`critical_speeds`]: the refined zeros of `max Re lambda(U)` and every branch crossing.

mod eigen;
pub mod hqr;
mod polish;
mod sweep;
mod tracking;

pub use eigen::{
    Eigenpair, Eigenvalues, STATIC_DIMENSIONS, SpectrumHistory, StateRows, eigenpair,
    eigenvalue_derivative, eigenvalues, eigenvalues_into, eigenvalues_of, spectrum_distance,
    spectrum_into, spectrum_of_rows_into, state_matrix,
};
pub use nalgebra::Complex;
pub(crate) use sweep::{
    EARLIER_POINTS, Evaluator, SweepWorkspace, reach_below, settled_above, window_branch_crossings,
    window_has_branch_bracket, window_has_stability_change, window_stability_change,
};
pub use sweep::{WindMatrices, critical_speeds, sweep};

use thiserror::Error;

/// Relative width below which a bracket of a critical wind speed counts as refined
/// (docs/model.md §7: the bracket below `1e-12 · U`, tighter than the `1e-8 U` promised, so
/// that differences of critical speeds resolve their derivatives).
pub const WIND_TOLERANCE: f64 = 1e-12;

/// Whether an analysis keeps the circulatory matrix `H` (docs/model.md §6–7), through which
/// the twist acts, or neglects it as the paper's Figs. 7, 9 and 10 do beside the full model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Circulatory {
    /// `M q̈ + C q̇ + (K + H) q = 0`.
    Kept,
    /// `M q̈ + C q̇ + K q = 0` ("circulatory matrix neglected").
    Neglected,
}

impl Circulatory {
    /// Both, the full model first.
    pub const BOTH: [Circulatory; 2] = [Circulatory::Kept, Circulatory::Neglected];

    /// True when `H` is kept.
    pub fn is_kept(self) -> bool {
        self == Circulatory::Kept
    }
}

/// Bound on `|Re lambda|` (1/s) at a refined crossing, for eigenvalues with `|lambda| ≤ 1` 1/s;
/// above that it is relative, `1e-13 |lambda|`, since an absolute bound then asks for more
/// digits than double precision carries (docs/model.md §7).
pub const GROWTH_RATE_TOLERANCE: f64 = 1e-13;

/// How the equilibrium (or one eigenvalue branch) changes at a crossing of `Re lambda = 0`
/// with increasing wind speed (docs/model.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CrossingKind {
    /// `Re lambda` goes from negative to positive: stability is lost (the paper's `B1`).
    Loses,
    /// `Re lambda` goes from positive to negative: stability is regained (the paper's `B2`).
    Regains,
}

impl CrossingKind {
    /// The name used in JSON and tables (docs/cli.md): `"loses"` or `"regains"`.
    pub fn as_str(self) -> &'static str {
        match self {
            CrossingKind::Loses => "loses",
            CrossingKind::Regains => "regains",
        }
    }
}

impl serde::Serialize for CrossingKind {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

impl std::fmt::Display for CrossingKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What kind of change of stability a crossing is (docs/model.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Bifurcation {
    /// A complex pair crosses `Re lambda = 0` (galloping starts or stops).
    Hopf,
    /// The equilibrium path folds (`F = F_phi = 0`) and its static stability changes there,
    /// the dynamic spectrum being stable: a static loss or regain of stability, frequency 0.
    Fold,
    /// A real eigenvalue of the Galerkin model crosses 0 away from a fold of the path.
    Divergence,
}

impl Bifurcation {
    /// Its name in reports: `hopf`, `fold` or `divergence`.
    pub fn name(self) -> &'static str {
        match self {
            Bifurcation::Hopf => "hopf",
            Bifurcation::Fold => "fold",
            Bifurcation::Divergence => "divergence",
        }
    }
}

impl serde::Serialize for Bifurcation {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl CrossingKind {
    /// The other direction (a crossing seen along decreasing wind).
    pub fn reversed(self) -> Self {
        match self {
            CrossingKind::Loses => CrossingKind::Regains,
            CrossingKind::Regains => CrossingKind::Loses,
        }
    }
}

/// One member of the spectrum followed along the sweep (docs/model.md §7): an eigenvalue with
/// `Im lambda ≥ 0` (one per complex-conjugate pair, and every real eigenvalue) and the id of
/// the branch it belongs to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackedEigenvalue {
    /// Branch id, stable along the sweep; ids are handed out in order of first appearance.
    pub branch: usize,
    /// The eigenvalue (1/s).
    pub value: Complex<f64>,
}

/// The spectrum at one wind speed of the sweep (docs/model.md §7, docs/cli.md `gallop sweep`).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// Wind speed `U` (m/s).
    pub wind: f64,
    /// `max Re lambda` over all eigenvalues (1/s); the equilibrium is stable when negative.
    pub max_re: f64,
    /// All `2(m + n)` eigenvalues of the state matrix (1/s), sorted by decreasing real part
    /// (ties: larger imaginary part first).
    pub eigenvalues: Vec<Complex<f64>>,
    /// The members with `Im lambda ≥ 0`, each with its branch id (same order as they appear
    /// in `eigenvalues`).
    pub tracked: Vec<TrackedEigenvalue>,
}

/// A refined crossing of `Re lambda = 0` (docs/model.md §7): a change of stability of the equilibrium
/// (in [`Analysis::critical`](crate::analysis::Analysis::critical)) or a crossing of one branch (in [`Analysis::branches`](crate::analysis::Analysis::branches)).
#[derive(Debug, Clone, PartialEq)]
pub struct HopfPoint {
    /// Refined wind speed `U` (m/s), bracketed to below `1e-12 U`.
    pub wind: f64,
    /// Direction of the crossing with increasing wind.
    pub kind: CrossingKind,
    /// `|Im lambda|` (rad/s): for a critical point, of the eigenvalue with the largest real
    /// part there; for a branch crossing, of that branch.
    pub frequency: f64,
    /// The crossing eigenvalue `lambda` (1/s), the member with `Im lambda ≥ 0`.
    pub eigenvalue: Complex<f64>,
    /// The critical mode: the `q` part (first `m + n` components) of the right eigenvector,
    /// normalised so that its component of largest modulus is `1 + 0i` (docs/model.md §7).
    pub mode: Vec<Complex<f64>>,
    /// The branch id of [`SweepPoint::tracked`] that crosses; `None` when a critical point was
    /// refined on `max Re lambda` itself (no tracked complex pair crosses in its bracket, e.g.
    /// a real eigenvalue: a divergence, with `frequency` 0).
    pub branch: Option<usize>,
    /// `max Re lambda` over the whole spectrum at `wind` (1/s): about zero at a critical
    /// point, positive at a branch crossing while another branch is already unstable.
    pub max_re: f64,
    /// `d Re lambda / dU` of the crossing eigenvalue at `wind` (1/s per m/s), from left and
    /// right eigenvectors; `None` where they are (nearly) orthogonal (a defective eigenvalue).
    pub re_slope: Option<f64>,
    /// Hopf (a complex pair), divergence (a real eigenvalue) or fold of the path.
    pub bifurcation: Bifurcation,
    /// The swing `phi` (rad) of the equilibrium where it happens (set by the analysis of a
    /// case, which knows the path; `None` from the engine alone).
    pub phi: Option<f64>,
    /// Where stability is lost at a fold as `U` grows: the swing (rad) of the equilibrium of
    /// the path at the same `U` that the cable jumps to, if there is one.
    pub jump_to_phi: Option<f64>,
    /// The leg of the path (an index of `PathMatrices::legs`) it lies on, when known.
    pub leg: Option<usize>,
}

/// The refined crossings found from a sweep (docs/model.md §7), as returned by [`critical_speeds`].
#[derive(Debug, Clone, PartialEq)]
pub struct Crossings {
    /// Changes of stability of the equilibrium, in increasing wind.
    pub critical: Vec<HopfPoint>,
    /// Every crossing of `Re lambda = 0` by a tracked complex pair, in increasing wind.
    pub branches: Vec<HopfPoint>,
}

/// A failure of the stability analysis.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum StabilityError {
    /// The mass matrix is singular.
    #[error(
        "the mass matrix is singular at wind speed {} m/s",
        crate::validate::number(*wind)
    )]
    SingularMass {
        /// Wind speed (m/s).
        wind: f64,
    },
    /// The mass matrix is singular (no wind speed known where it was found; [`sweep`] and
    /// [`critical_speeds`] report [`StabilityError::SingularMass`] instead).
    #[error("the mass matrix M is singular, so the state matrix cannot be formed")]
    SingularMassMatrix,
    /// A matrix has an entry that is NaN or infinite.
    #[error(
        "entry ({row}, {col}) of the matrix {matrix} is {}, not a finite number",
        crate::validate::number(*value)
    )]
    NotFinite {
        /// `"M"`, `"C"`, `"K"` or `"H"`.
        matrix: &'static str,
        /// Row index (from 0).
        row: usize,
        /// Column index (from 0).
        col: usize,
        /// The offending value.
        value: f64,
    },
    /// The matrices do not all have the same square size.
    #[error("the matrix {matrix} is {rows}×{cols}, but M is {expected}×{expected}")]
    DimensionMismatch {
        /// `"M"`, `"C"`, `"K"` or `"H"`.
        matrix: &'static str,
        /// Its number of rows.
        rows: usize,
        /// Its number of columns.
        cols: usize,
        /// The size of `M`.
        expected: usize,
    },
    /// The matrices are empty (no generalised coordinates).
    #[error("the matrices are empty: the trial set has no functions")]
    Empty,
    /// A numerical procedure did not converge.
    #[error("the {what} did not converge")]
    NoConvergence {
        /// What did not converge.
        what: &'static str,
    },
    /// The wind grid is empty.
    #[error("the wind grid has no wind speeds")]
    EmptyWindGrid,
    /// A wind speed of the grid is not finite or not above the previous one.
    #[error("wind speed #{index} of the grid is {value} m/s, which is {reason}")]
    BadWindGrid {
        /// Position in the grid (from 0).
        index: usize,
        /// Its value (m/s).
        value: f64,
        /// `"not finite"` or `"not above the previous one"`.
        reason: &'static str,
    },
    /// A crossing could not be refined to the tolerances of docs/model.md §7.
    #[error(
        "the crossing of Re lambda = 0 between {wind_low} and {wind_high} m/s could not be \
         refined: {reason}"
    )]
    RefinementFailed {
        /// Lower end of the last bracket (m/s).
        wind_low: f64,
        /// Upper end of the last bracket (m/s).
        wind_high: f64,
        /// What went wrong.
        reason: &'static str,
    },
    /// Another failure, at a known wind speed.
    #[error("at wind speed {} m/s: {error}", crate::validate::number(*wind))]
    AtWind {
        /// Wind speed (m/s).
        wind: f64,
        /// The failure (in the message, so not also its source).
        error: Box<StabilityError>,
    },
}

impl StabilityError {
    /// The error of a refinement whose solver stopped without a root.
    pub fn refinement(e: crate::solve::SolveError) -> Self {
        match e {
            crate::solve::SolveError::NotBracketed { lo, hi } => StabilityError::RefinementFailed {
                wind_low: lo,
                wind_high: hi,
                reason: "Re lambda has the same sign at both ends",
            },
            crate::solve::SolveError::NoConvergence { lo, hi, .. } => {
                StabilityError::RefinementFailed {
                    wind_low: lo,
                    wind_high: hi,
                    reason: "no convergence within 100 evaluations (is Re lambda continuous there?)",
                }
            }
        }
    }

    /// The same error, tagged with the wind speed (m/s) where it happened, so that every
    /// error of a sweep names its wind speed (docs/cli.md: one sentence naming the value at fault).
    pub fn at_wind(self, wind: f64) -> Self {
        match self {
            StabilityError::SingularMassMatrix => StabilityError::SingularMass { wind },
            already @ (StabilityError::SingularMass { .. } | StabilityError::AtWind { .. }) => {
                already
            }
            other => StabilityError::AtWind {
                wind,
                error: Box::new(other),
            },
        }
    }
}
