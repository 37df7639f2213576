//! The equilibrium path `phi(U)` (SPEC §3.1, paper §5): continuation from `phi = 0`, `U = 0`,
//! with pseudo-arclength steps in `(phi, U)` that go round folds and report every equilibrium
//! of the connected path at a given `U`.
//!
//! OWNER: state helper. Types fixed; bodies to be written.

use crate::case::Case;
use crate::state::StateError;

/// Every equilibrium of the path at one wind speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibria {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing angles `phi` (rad) of the path at this wind, in the order the path reaches them
    /// from `U = 0`; the first is the one a slowly rising wind reaches.
    pub phi: Vec<f64>,
}

/// The equilibria of the path at each wind speed of `winds` (increasing, ≥ 0).
pub fn follow(case: &Case, winds: &[f64]) -> Result<Vec<Equilibria>, StateError> {
    todo!("{:?} {}", case.cable.span, winds.len())
}

/// The equilibria of the path at one wind speed.
pub fn equilibria_at(case: &Case, wind: f64) -> Result<Equilibria, StateError> {
    follow(case, &[wind]).map(|mut v| v.remove(0))
}
