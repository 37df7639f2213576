//! The static reference state at a wind speed (SPEC §3, paper §5): swing `phi`, in-plane load
//! `p`, prestress `T` by elastic parabolic compatibility, curvature, sag and the
//! non-dimensional groups, with the validity warnings of paper §3.1.
//!
//! OWNER: state helper. Types fixed; bodies to be written.

use crate::case::Case;
use crate::section::SectionError;
use thiserror::Error;

/// The reference configuration at one wind speed (SPEC §3).
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceState {
    /// Wind speed `U` (m/s).
    pub wind: f64,
    /// Swing `phi` of the cable plane about the chord (rad).
    pub phi: f64,
    /// In-plane load per unit length `p = m g cos phi − bbar2` (N/m).
    pub load: f64,
    /// Prestress `T` (N).
    pub tension: f64,
    /// Curvature `kappa = p / T` (1/m).
    pub kappa: f64,
    /// Midspan sag `d = p l² / (8 T)` (m).
    pub sag: f64,
    /// `delta = 8 d / l` (-).
    pub delta: f64,
    /// `tau = T / EA` (-).
    pub tau: f64,
    /// Irvine's parameter `lambda² = EA (kappa l)² / T` (-).
    pub lambda2: f64,
    /// Validity warnings (paper §3.1): `delta > 0.5`, `tau > 10 delta³`.
    pub warnings: Vec<String>,
}

/// Why a reference state does not exist or was not found.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum StateError {
    /// A negative or non-finite wind speed.
    #[error("wind speed {wind} m/s is invalid: it must be a finite number ≥ 0")]
    BadWind {
        /// The wind speed asked for.
        wind: f64,
    },
    /// `p ≤ 0`: the wind lifts the cable.
    #[error(
        "at wind speed {wind} m/s the in-plane load p = {load} N/m is not positive: the cable is no longer hanging"
    )]
    NotHanging {
        /// Wind speed (m/s).
        wind: f64,
        /// The load `p` (N/m).
        load: f64,
    },
    /// `|phi| ≥ 90°`, outside the model.
    #[error(
        "at wind speed {wind} m/s the swing reaches {phi_deg:.2}°, outside the model (|phi| < 90°)"
    )]
    SwingTooLarge {
        /// Wind speed (m/s).
        wind: f64,
        /// The swing reached (degrees).
        phi_deg: f64,
    },
    /// The section could not be evaluated at the needed angle.
    #[error("at wind speed {wind} m/s: {source}")]
    Section {
        /// Wind speed (m/s).
        wind: f64,
        /// The section's error.
        source: SectionError,
    },
    /// A solver failed.
    #[error("at wind speed {wind} m/s the {what} did not converge")]
    NoConvergence {
        /// Wind speed (m/s).
        wind: f64,
        /// Which solve.
        what: &'static str,
    },
}

/// The no-wind tension `T0 = m g l² / (8 d0)` (N).
pub fn no_wind_tension(case: &Case) -> f64 {
    todo!("{:?}", case.cable.span)
}

/// The reference state at wind `wind` (m/s) on the swing `phi` (rad), which must be an
/// equilibrium (found by [`crate::continuation`]).
pub fn state_at(case: &Case, wind: f64, phi: f64) -> Result<ReferenceState, StateError> {
    todo!("{:?} {wind} {phi}", case.cable.span)
}
