//! Stability of the reference state (SPEC §7): state matrix, eigenvalues, branch tracking
//! along the wind sweep, Hopf crossings bracketed and refined.
//!
//! OWNER: stability helper.

use thiserror::Error;

/// A failure of the stability analysis.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum StabilityError {
    /// The mass matrix is singular.
    #[error("the mass matrix is singular at wind speed {wind} m/s")]
    SingularMass {
        /// Wind speed (m/s).
        wind: f64,
    },
}
