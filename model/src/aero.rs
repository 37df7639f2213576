//! Quasi-steady aerodynamic forces (paper §4, eq. (20)–(25)) and their linearised coefficients
//! of Appendix B (SPEC §4).
//!
//! OWNER: trial/aero helper. Signatures fixed; bodies to be written.

use crate::case::{Air, Cable};
use crate::section::{Section, SectionError};
pub use gallop_generated::AeroCoefficients;

/// Static wind force components `(bbar2, bbar3)` (N/m) on the swung plane at swing `phi`
/// (SPEC §3.1, Appendix B), coefficients at `gamma = −phi`.
pub fn static_force(
    section: &Section,
    air: &Air,
    cable: &Cable,
    wind: f64,
    phi: f64,
) -> Result<(f64, f64), SectionError> {
    todo!("{:?} {:?} {:?} {wind} {phi}", section.name, air, cable.span)
}

/// Appendix B coefficients at wind `wind` (m/s) and swing `phi` (rad) (SPEC §4).
pub fn coefficients(
    section: &Section,
    air: &Air,
    cable: &Cable,
    wind: f64,
    phi: f64,
) -> Result<AeroCoefficients, SectionError> {
    todo!("{:?} {:?} {:?} {wind} {phi}", section.name, air, cable.span)
}
