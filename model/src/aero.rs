//! Quasi-steady aerodynamic forces (paper §4, eq. (20)–(25)) and their linearised coefficients
//! of Appendix B (docs/model.md §4).

use crate::case::{Air, Cable};
use crate::section::{Section, SectionError, SectionValues};
pub use gallop_kernels::AeroCoefficients;
use num_dual::DualNum;

/// `c_d, c_d', c_l, c_l'` at one angle, as numbers of type `D` (a plain `f64`, or a dual
/// number carrying their derivative along a direction of the model's inputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curves<D> {
    /// `c_d`.
    pub cd: D,
    /// `c_d'` (per rad).
    pub cd_prime: D,
    /// `c_l`.
    pub cl: D,
    /// `c_l'` (per rad).
    pub cl_prime: D,
}

impl Curves<f64> {
    /// The values of a section at one angle.
    pub fn of(c: &SectionValues) -> Self {
        Curves {
            cd: c.cd,
            cd_prime: c.cd_prime,
            cl: c.cl,
            cl_prime: c.cl_prime,
        }
    }
}

impl<D: DualNum<Primitive = f64> + Copy> Curves<D> {
    /// The section's curves at an angle of attack whose change along the direction is
    /// `d_alpha` (rad per unit of the direction): each curve `c(alpha)` as `c + c' d_alpha`,
    /// each slope as `c' + c'' d_alpha` (exact to first order, all a dual number carries).
    pub fn along(c: &SectionValues, d_alpha: D) -> Self {
        Curves {
            cd: d_alpha * c.cd_prime + c.cd,
            cd_prime: d_alpha * c.cd_second + c.cd_prime,
            cl: d_alpha * c.cl_prime + c.cl,
            cl_prime: d_alpha * c.cl_second + c.cl_prime,
        }
    }
}

/// `(bbar2, bbar3)` (N/m) from the curves `c` at `gamma = −phi`, `half = ½ rho_a U² D` (N/m)
/// and the swing `phi` (rad): docs/model.md §3.1, generic over the number type.
pub fn static_force_of<D: DualNum<Primitive = f64> + Copy>(
    c: &Curves<D>,
    half: D,
    phi: D,
) -> (D, D) {
    let (s, co) = (phi.sin(), phi.cos());
    (half * (c.cd * s - c.cl * co), half * (c.cd * co + c.cl * s))
}

/// The six coefficients of Appendix B (`[c2th, c2v, c2w, c3th, c3v, c3w]`, docs/model.md §4)
/// from the curves `c` at `gamma = −phi`, `half = ½ rho_a U² D`, `r = ¼ rho_a U D` and the
/// swing `phi` (rad), generic over the number type.
pub fn coefficients_of<D: DualNum<Primitive = f64> + Copy>(
    c: &Curves<D>,
    half: D,
    r: D,
    phi: D,
) -> [D; 6] {
    let Curves {
        cd,
        cd_prime: dd,
        cl,
        cl_prime: dl,
    } = *c;
    let (s, co) = (phi.sin(), phi.cos());
    // `sin 2phi`, `cos 2phi` by the double-angle formulas (to rounding, without two more
    // evaluations of the sine and cosine).
    let (s2, c2) = ((s * co) * 2.0, co * co - s * s);
    [
        half * (dl * co - dd * s),
        r * (-(cd * 3.0) - dl + (cd - dl) * c2 + (dd + cl) * s2),
        r * (-dd + cl * 3.0 + (dd + cl) * c2 - (cd - dl) * s2),
        -(half * (dd * co + dl * s)),
        -(r * (-dd + cl * 3.0 - (dd + cl) * c2 + (cd - dl) * s2)),
        -(r * (cd * 3.0 + dl + (cd - dl) * c2 + (dd + cl) * s2)),
    ]
}

/// Section values at the reference state's angle of attack `gamma = −phi` (docs/model.md §3.1).
fn at_reference(section: &Section, phi: f64) -> Result<SectionValues, SectionError> {
    section.at_gamma(-phi)
}

/// Static wind force components `(bbar2, bbar3)` (N/m) along the swung plane's normal and
/// binormal at swing `phi` (rad), wind `wind` (m/s) (docs/model.md §3.1, Appendix B):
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
    let half = 0.5 * air.density * wind * wind * cable.diameter;
    Ok(static_force_of(&Curves::of(&c), half, phi))
}

/// Appendix B coefficients at wind `wind` (m/s) and swing `phi` (rad) (docs/model.md §4), with
/// `R = ¼ rho_a U D` and `c_d, c_l, c_d', c_l'` at `gamma = −phi`.
pub fn coefficients(
    section: &Section,
    air: &Air,
    cable: &Cable,
    wind: f64,
    phi: f64,
) -> Result<AeroCoefficients, SectionError> {
    let c = at_reference(section, phi)?;
    Ok(coefficients_from(&c, air, cable, wind, phi))
}

/// [`coefficients`] from the section values `c` at `gamma = −phi`, already known.
#[inline]
pub fn coefficients_from(
    c: &SectionValues,
    air: &Air,
    cable: &Cable,
    wind: f64,
    phi: f64,
) -> AeroCoefficients {
    let half = 0.5 * air.density * wind * wind * cable.diameter;
    let r = 0.25 * air.density * wind * cable.diameter;
    let [c2th, c2v, c2w, c3th, c3v, c3w] = coefficients_of(&Curves::of(c), half, r, phi);
    AeroCoefficients {
        c2th,
        c2v,
        c2w,
        c3th,
        c3v,
        c3w,
    }
}

/// The exact quasi-steady wind force of paper eq. (20)–(21) (N/m), projected on the reference
/// frame `(abar2, abar3)` of docs/model.md §2, at swing `phi` (rad), twist `theta` (rad) and section
/// velocities `vdot`, `wdot` (m/s) along `abar2`, `abar3`, for wind `wind` (m/s) along `a_z`:
/// `b = ½ rho_a V D (c_d(gamma) V + c_l(gamma) a1 × V)`, `V = U a_z − vdot abar2 − wdot abar3`,
/// `gamma = −asin(V̂ · a2)`.
///
/// Choices (docs/model.md §2, §4): `a1 = abar2 × abar3 = a_x` (so `(a_x, a_y, a_z)` is right-handed);
/// with it the zero-perturbation force is exactly [`static_force`]'s `bbar2`, `bbar3`.
/// The twisted section axis is the exact rotation `a2 = cos(theta) abar2 + sin(theta) abar3`
/// about `a1` (unit, and `abar2 + theta abar3` to first order), so that at rest
/// `gamma = −phi − theta` exactly. Writing `V = V2 abar2 + V3 abar3`, `a1 × V =
/// V2 abar3 − V3 abar2`, so `b2 = ½ rho_a D |V| (c_d V2 − c_l V3)`,
/// `b3 = ½ rho_a D |V| (c_d V3 + c_l V2)`.
#[allow(clippy::too_many_arguments)] // the signature names the physical state one by one
pub fn exact_force(
    section: &Section,
    air: &Air,
    cable: &Cable,
    wind: f64,
    phi: f64,
    theta: f64,
    vdot: f64,
    wdot: f64,
) -> Result<(f64, f64), SectionError> {
    let (s, c) = phi.sin_cos();
    // U a_z = U (sin phi abar2 + cos phi abar3).
    let v2 = wind * s - vdot;
    let v3 = wind * c - wdot;
    let speed = v2.hypot(v3);
    if speed == 0.0 {
        return Ok((0.0, 0.0));
    }
    let (st, ct) = theta.sin_cos();
    let along_a2 = ((v2 * ct + v3 * st) / speed).clamp(-1.0, 1.0);
    let gamma = -along_a2.asin();
    let coefficients = section.at_gamma(gamma)?;
    let half = 0.5 * air.density * cable.diameter * speed;
    Ok((
        half * (coefficients.cd * v2 - coefficients.cl * v3),
        half * (coefficients.cd * v3 + coefficients.cl * v2),
    ))
}
