//! Quasi-steady aerodynamic forces (paper §4, eq. (20)–(25)) and their linearised coefficients
//! of Appendix B (SPEC §4).

use crate::case::{Air, Cable};
use crate::section::{Section, SectionError, SectionValues};
pub use gallop_generated::AeroCoefficients;

/// Section values at the reference state's angle of attack `gamma = −phi` (SPEC §3.1).
fn at_reference(section: &Section, phi: f64) -> Result<SectionValues, SectionError> {
    section.at_gamma(-phi)
}

/// Static wind force components `(bbar2, bbar3)` (N/m) along the swung plane's normal and
/// binormal at swing `phi` (rad), wind `wind` (m/s) (SPEC §3.1, Appendix B):
/// `bbar2 = ½ rho_a U² D (−c_l cos phi + c_d sin phi)`,
/// `bbar3 = ½ rho_a U² D ( c_d cos phi + c_l sin phi)`, coefficients at `gamma = −phi`.
pub fn static_force(
    section: &Section,
    air: &Air,
    cable: &Cable,
    wind: f64,
    phi: f64,
) -> Result<(f64, f64), SectionError> {
    let c = at_reference(section, phi)?;
    let q = 0.5 * air.density * wind * wind * cable.diameter;
    let (s, co) = phi.sin_cos();
    Ok((q * (-c.cl * co + c.cd * s), q * (c.cd * co + c.cl * s)))
}

/// Appendix B coefficients at wind `wind` (m/s) and swing `phi` (rad) (SPEC §4), with
/// `R = ¼ rho_a U D` and `c_d, c_l, c_d', c_l'` at `gamma = −phi`.
pub fn coefficients(
    section: &Section,
    air: &Air,
    cable: &Cable,
    wind: f64,
    phi: f64,
) -> Result<AeroCoefficients, SectionError> {
    let SectionValues {
        cd,
        cd_prime: dd,
        cl,
        cl_prime: dl,
    } = at_reference(section, phi)?;
    let half = 0.5 * air.density * wind * wind * cable.diameter;
    let r = 0.25 * air.density * wind * cable.diameter;
    let (s, c) = phi.sin_cos();
    let (s2, c2) = (2.0 * phi).sin_cos();
    Ok(AeroCoefficients {
        c2th: half * (dl * c - dd * s),
        c2v: r * (-3.0 * cd - dl + (cd - dl) * c2 + (dd + cl) * s2),
        c2w: r * (-dd + 3.0 * cl + (dd + cl) * c2 - (cd - dl) * s2),
        c3th: -half * (dd * c + dl * s),
        c3v: -r * (-dd + 3.0 * cl - (dd + cl) * c2 + (cd - dl) * s2),
        c3w: -r * (3.0 * cd + dl + (cd - dl) * c2 + (dd + cl) * s2),
    })
}
