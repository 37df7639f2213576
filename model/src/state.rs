//! The static reference state at a wind speed (docs/model.md §3, paper §5): swing `phi`, in-plane load
//! `p`, prestress `T` by elastic parabolic compatibility, curvature, sag and the
//! non-dimensional groups, with the validity warnings of paper §3.1.
//!
//!
//! The swing `phi` itself is found by [`crate::continuation`]; this module evaluates the
//! residual `F(phi, U)` of docs/model.md §3.1 and its slopes for it, and, at an equilibrium, builds the
//! rest of the state. The prestress solve is bracketed and safeguarded (never a guess that can
//! fail).
//!
//! A remark that shapes the error checks: with `A = m g + q c_l`, `B = q c_d`
//! (`q = ½ rho_a U² D`), `F = A sin phi + B cos phi` and `p = A cos phi − B sin phi`, so at an
//! equilibrium `p = A / cos phi`. Along the continuous path from `U = 0`, `p` can only change
//! sign where `A` does, and there `|phi|` reaches 90° first (unless `c_d = 0` at that angle):
//! [`StateError::SwingTooLarge`] usually pre-empts [`StateError::NotHanging`].

use crate::aero::{Curves, static_force_of};
use crate::case::Case;
use crate::numbers::CaseNumbers;
use crate::section::{SectionError, SectionJet, SectionValues};
use crate::solve::{self, Tolerance};
use crate::validate::number;
use num_dual::DualNum;
use thiserror::Error;

/// The reference configuration at one wind speed (docs/model.md §3).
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
    #[error(
        "wind speed {} m/s is invalid: it must be a finite number {}",
        number(*wind),
        crate::validate::WIND_RANGE
    )]
    BadWind {
        /// The wind speed asked for.
        wind: f64,
    },
    /// `p ≤ 0`: the wind lifts the cable.
    #[error(
        "at wind speed {} m/s the in-plane load p = {} N/m is not positive: the cable is no longer hanging", number(*wind), number(*load)
    )]
    NotHanging {
        /// Wind speed (m/s).
        wind: f64,
        /// The load `p` (N/m).
        load: f64,
    },
    /// `|phi| ≥ 90°`, outside the model.
    #[error(
        "at wind speed {} m/s the swing reaches {phi_deg:.2}°, outside the model (|phi| < 90°)", number(*wind)
    )]
    SwingTooLarge {
        /// Wind speed (m/s).
        wind: f64,
        /// The swing reached (degrees).
        phi_deg: f64,
    },
    /// A wind at or beyond the model's limit on the equilibrium path (docs/model.md §3.1).
    #[error(
        "wind speed {} m/s is beyond the model's limit: {what} at {} m/s on the equilibrium path",
        number(*wind),
        number(*limit)
    )]
    BeyondModelLimit {
        /// The wind speed asked for (m/s).
        wind: f64,
        /// The limit's wind speed (m/s).
        limit: f64,
        /// What happens there ("the swing reaches 90°", "the in-plane load reaches 0").
        what: &'static str,
    },
    /// The section could not be evaluated at the needed angle.
    #[error("at wind speed {} m/s: {error}", number(*wind))]
    Section {
        /// Wind speed (m/s).
        wind: f64,
        /// The section's error (in the message, so not also its source).
        error: SectionError,
    },
    /// A solver failed.
    #[error("at wind speed {} m/s the {what} did not converge", number(*wind))]
    NoConvergence {
        /// Wind speed (m/s).
        wind: f64,
        /// Which solve.
        what: &'static str,
    },
}

/// The no-wind tension `T0 = m g l² / (8 d0)` (N) of the parabolic cable (docs/model.md §3.3).
pub fn no_wind_tension(case: &Case) -> f64 {
    CaseNumbers::of(case).no_wind_tension()
}

/// The no-wind load `p0 = m g` (N/m) (docs/model.md §3.3).
fn no_wind_load(case: &Case) -> f64 {
    case.cable.mass * case.air.gravity
}

/// The unstretched length `L0 = l (1 + p0² l² / (24 T0²)) / (1 + T0/EA)` (m) of the cable,
/// fixed by the no-wind state (docs/model.md §3.3).
pub fn unstretched_length(case: &Case) -> f64 {
    let (e0, tau0) = CaseNumbers::of(case).no_wind_stretch_and_strain();
    case.cable.span * (1.0 + e0) / (1.0 + tau0)
}

/// `(1 + T0/EA) / l` times the compatibility residual `L0 (1 + T/EA) − l (1 + p² l² / (24 T²))`
/// of docs/model.md §3.3 and its derivative with respect to `T` (1/N), written without the cancellation
/// of `L0 − l`: `g(T) = (e0 − tau0) + (1 + e0) T/EA − (1 + tau0) p² l² / (24 T²)`. It increases
/// with `T` and is concave, so its root is unique.
fn compatibility(case: &Case, load: f64, tension: f64) -> (f64, f64) {
    let n = CaseNumbers::of(case);
    let (e0, tau0) = n.no_wind_stretch_and_strain();
    let x = load * n.span / tension;
    let slope = (1.0 + e0) / n.ea + (1.0 + tau0) * x * x / (12.0 * tension);
    (compatibility_of(&n, load, tension), slope)
}

/// The compatibility residual `g` (docs/model.md §3) for the numbers `n`, the load `load`
/// (N/m) and the tension `tension` (N), of any number type: the one formula, for values and
/// for its derivatives along the inputs (the implicit function theorem gives the tension's).
pub fn compatibility_of<D: DualNum<Primitive = f64> + Copy>(
    n: &CaseNumbers<D>,
    load: D,
    tension: D,
) -> D {
    let (e0, tau0) = n.no_wind_stretch_and_strain();
    let x = load * n.span / tension;
    (e0 - tau0) + (e0 + 1.0) * tension / n.ea - (tau0 + 1.0) * x * x / 24.0
}

/// The prestress `T` (N) of the elastic parabolic cable under the in-plane load `load` = `p`
/// (N/m, positive): the root of `L0 (1 + T/EA) = l (1 + p² l² / (24 T²))` (docs/model.md
/// §3.3), to full double precision: by Newton's method from the inextensible guess
/// `T0 p / p0` (the residual is increasing and concave in `T`), else bracketed by halving and
/// doubling from that guess and found by the safeguarded Newton method of [`crate::solve`].
/// `wind` (m/s) only labels errors.
pub fn prestress(case: &Case, load: f64, wind: f64) -> Result<f64, StateError> {
    if !(load > 0.0 && load.is_finite()) {
        return Err(StateError::NotHanging { wind, load });
    }
    let no_convergence = |_| StateError::NoConvergence {
        wind,
        what: "prestress (elastic parabolic compatibility) solve",
    };
    let guess = no_wind_tension(case) * load / no_wind_load(case);
    // `g(T)` is increasing and concave for `T > 0`, so Newton's iterates are below the root
    // after the first step and rise to it: a few steps from the inextensible guess, the
    // bracket and the safeguarded solver only should an iterate leave `T > 0`.
    let newton = |t: f64| Some(compatibility(case, load, t));
    if let Some(t) = solve::newton_within(newton, guess, (f64::MIN_POSITIVE, f64::MAX), 16) {
        return Ok(t);
    }
    let residual = |t: f64| compatibility(case, load, t).0;
    let (lo, hi) = solve::bracket_increasing(residual, guess)
        .ok_or(solve::SolveError::NotBracketed { lo: 0.0, hi: guess })
        .map_err(no_convergence)?;
    solve::root_in(
        |t| {
            let (g, dg) = compatibility(case, load, t);
            Ok::<_, solve::SolveError>((g, Some(dg)))
        },
        lo,
        hi,
        None,
        Tolerance::FULL,
    )
    .map_err(no_convergence)
}

/// The swing residual `F(phi, U) = m g sin phi + bbar3(phi, U)` (N/m) of docs/model.md §3.1 and its
/// partial derivatives, coefficients at `gamma = −phi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwingResidual {
    /// `F` (N/m).
    pub value: f64,
    /// `dF/dphi` (N/m per rad), analytic from the section slopes.
    pub d_phi: f64,
    /// `dF/dU` (N/m per m/s).
    pub d_wind: f64,
    /// `d²F/dphi²` (N/m per rad²), analytic from the section's curvatures.
    pub d_phi_phi: f64,
}

/// `F(phi, U)` and its slopes at swing `phi` (rad) and wind `wind` (m/s) (docs/model.md §3.1):
/// with `q = ½ rho_a U² D` and `c_d, c_l, c_d', c_l'` at `gamma = −phi`,
/// `F = m g sin phi + q (c_d cos phi + c_l sin phi)`,
/// `dF/dphi = m g cos phi + q ((c_l − c_d') cos phi − (c_d + c_l') sin phi)` (the chain rule
/// through `gamma = −phi` gives the minus signs on the slopes),
/// `d²F/dphi² = −m g sin phi + q ((c_d'' − c_d − 2 c_l') cos phi + (2 c_d' + c_l'' − c_l) sin phi)`,
/// `dF/dU = rho_a U D (c_d cos phi + c_l sin phi)`.
pub fn swing_residual_and_slopes(
    case: &Case,
    wind: f64,
    phi: f64,
) -> Result<SwingResidual, StateError> {
    let c = case
        .section
        .at_gamma(-phi)
        .map_err(|error| StateError::Section { wind, error })?;
    Ok(swing_residual_from(case, wind, phi, &c))
}

/// [`swing_residual_and_slopes`] (the same numbers) with the section's jet at `gamma = −phi`
/// where it has one ([`crate::section::Section::jet_at_gamma`]), from which the values at a swing close by
/// follow without summing the curves again.
pub(crate) fn swing_residual_and_jet(
    case: &Case,
    wind: f64,
    phi: f64,
) -> Result<(SwingResidual, Option<SectionJet>), StateError> {
    let (c, jet) = case
        .section
        .jet_at_gamma(-phi)
        .map_err(|error| StateError::Section { wind, error })?;
    Ok((swing_residual_from(case, wind, phi, &c), jet))
}

/// The residual and slopes of [`swing_residual_and_slopes`] from the section values `c` at
/// `gamma = −phi`.
fn swing_residual_from(case: &Case, wind: f64, phi: f64, c: &SectionValues) -> SwingResidual {
    let n = CaseNumbers::of(case);
    let weight = no_wind_load(case);
    let rho_d = n.density * n.diameter;
    let q = n.dynamic_load(wind);
    let (s, co) = phi.sin_cos();
    let drag_plane = c.cd * co + c.cl * s;
    SwingResidual {
        value: swing_residual_of(&n, &Curves::of(c), wind, phi),
        d_phi: weight * co + q * ((c.cl - c.cd_prime) * co - (c.cd + c.cl_prime) * s),
        d_wind: rho_d * wind * drag_plane,
        d_phi_phi: -weight * s
            + q * ((c.cd_second - c.cd - 2.0 * c.cl_prime) * co
                + (2.0 * c.cd_prime + c.cl_second - c.cl) * s),
    }
}

/// `F(phi, U) = m g sin phi + bbar3` (N/m) of docs/model.md §3.1 for the numbers `n` and the
/// curves `c` at `gamma = −phi`, of any number type (the one formula of `F`, for values and
/// for its derivatives along the inputs).
pub fn swing_residual_of<D: DualNum<Primitive = f64> + Copy>(
    n: &CaseNumbers<D>,
    c: &Curves<D>,
    wind: D,
    phi: D,
) -> D {
    let (_, bbar3) = static_force_of(c, n.dynamic_load(wind), phi);
    n.mass * n.gravity * phi.sin() + bbar3
}

/// The in-plane load `p = m g cos phi − bbar2` (N/m) of docs/model.md §3.2 for the numbers
/// `n` and the curves `c` at `gamma = −phi`, of any number type.
pub fn in_plane_load_of<D: DualNum<Primitive = f64> + Copy>(
    n: &CaseNumbers<D>,
    c: &Curves<D>,
    wind: D,
    phi: D,
) -> D {
    let (bbar2, _) = static_force_of(c, n.dynamic_load(wind), phi);
    n.mass * n.gravity * phi.cos() - bbar2
}

/// `(F, dF/dphi)` of docs/model.md §3.1 at swing `phi` (rad) and wind `wind` (m/s), in N/m and N/m per
/// rad; see [`swing_residual_and_slopes`].
pub fn swing_residual(case: &Case, wind: f64, phi: f64) -> Result<(f64, f64), StateError> {
    swing_residual_and_slopes(case, wind, phi).map(|r| (r.value, r.d_phi))
}

/// The in-plane load `p = m g cos phi − bbar2` (N/m) at swing `phi` (rad) and wind `wind`
/// (m/s) (docs/model.md §3.2); positive while the cable hangs.
pub fn in_plane_load(case: &Case, wind: f64, phi: f64) -> Result<f64, StateError> {
    let c = case
        .section
        .at_gamma(-phi)
        .map_err(|error| StateError::Section { wind, error })?;
    Ok(in_plane_load_of(
        &CaseNumbers::of(case),
        &Curves::of(&c),
        wind,
        phi,
    ))
}

/// The wind speed (m/s) at which the swing `phi` (rad) is an equilibrium, the root of
/// `F(phi, U) = 0` in `U` (docs/model.md §3.1): `U² = −m g sin phi / (½ rho_a D (c_d cos phi +
/// c_l sin phi))`, coefficients at `gamma = −phi`; `None` where that is not a finite
/// positive number (no wind holds the cable at `phi`). The equilibrium path is the graph of
/// this function wherever `c_d(theta0) ≠ 0`.
pub fn wind_of_swing(case: &Case, phi: f64) -> Result<Option<f64>, SectionError> {
    let c = case.section.at_gamma(-phi)?;
    let (s, co) = phi.sin_cos();
    let drag_plane = 0.5 * case.air.density * case.cable.diameter * (c.cd * co + c.cl * s);
    let squared = -no_wind_load(case) * s / drag_plane;
    Ok((squared.is_finite() && squared > 0.0).then(|| squared.sqrt()))
}

/// A finite wind speed from 0 to [`crate::validate::MAX_WIND`] (m/s), or
/// [`StateError::BadWind`].
pub fn check_wind(wind: f64) -> Result<f64, StateError> {
    if wind.is_finite() && (0.0..=crate::validate::MAX_WIND).contains(&wind) {
        Ok(wind)
    } else {
        Err(StateError::BadWind { wind })
    }
}

/// The reference state at wind `wind` (m/s) on the swing `phi` (rad), which must be an
/// equilibrium (found by [`crate::continuation`]) (docs/model.md §3): load `p = m g cos phi − bbar2`,
/// prestress by [`prestress`], `kappa = p/T`, `d = p l²/(8T)`, `delta = 8d/l`, `tau = T/EA`,
/// `lambda² = EA (kappa l)²/T`, and the warnings of paper §3.1.
pub fn state_at(case: &Case, wind: f64, phi: f64) -> Result<ReferenceState, StateError> {
    state_and_section_at(case, wind, phi).map(|(state, _)| state)
}

/// [`state_at`] and the section values at the reference state's angle of attack
/// `gamma = −phi` that it was computed from (which the Appendix B coefficients there take
/// too: [`crate::aero::coefficients_from`]).
#[inline]
pub fn state_and_section_at(
    case: &Case,
    wind: f64,
    phi: f64,
) -> Result<(ReferenceState, SectionValues), StateError> {
    state_and_section_near(case, wind, phi, None)
}

/// [`state_and_section_at`], the section values taken from `jet` (the section's jet at a
/// swing close by, [`swing_residual_and_jet`]) where it reaches `phi`
/// ([`crate::section::Section::at_gamma_near`]).
#[inline]
pub(crate) fn state_and_section_near(
    case: &Case,
    wind: f64,
    phi: f64,
    jet: Option<&SectionJet>,
) -> Result<(ReferenceState, SectionValues), StateError> {
    let wind = check_wind(wind)?;
    if phi.is_nan() || phi.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(StateError::SwingTooLarge {
            wind,
            phi_deg: phi.to_degrees(),
        });
    }
    let values = case
        .section
        .at_gamma_near(-phi, jet)
        .map_err(|error| StateError::Section { wind, error })?;
    let load = in_plane_load_of(&CaseNumbers::of(case), &Curves::of(&values), wind, phi);
    let tension = prestress(case, load, wind)?;
    let c = &case.cable;
    let kappa = load / tension;
    let sag = load * c.span * c.span / (8.0 * tension);
    let delta = 8.0 * sag / c.span;
    let tau = tension / c.ea;
    let kappa_l = kappa * c.span;
    let lambda2 = c.ea * kappa_l * kappa_l / tension;
    let state = ReferenceState {
        wind,
        phi,
        load,
        tension,
        kappa,
        sag,
        delta,
        tau,
        lambda2,
        warnings: validity_warnings(wind, delta, tau),
    };
    Ok((state, values))
}

/// The validity checks of paper §3.1 (docs/model.md §3.4): one sentence for each of `delta > 0.5`
/// (not a shallow cable) and `tau > 10 delta³` (prestress too large for the ordering
/// `tau ≤ O(delta³)`). Warnings, not errors.
pub fn validity_warnings(wind: f64, delta: f64, tau: f64) -> Vec<String> {
    let mut warnings = Vec::new();
    if delta > 0.5 {
        warnings.push(format!(
            "at wind speed {wind} m/s the sag ratio delta = 8d/l = {delta:.4} exceeds 0.5, so the shallow-cable ordering of paper §3.1 may not hold."
        ));
    }
    let limit = 10.0 * delta * delta * delta;
    if tau > limit {
        warnings.push(format!(
            "at wind speed {wind} m/s the strain tau = T/EA = {tau:.4e} exceeds 10 delta³ = {limit:.4e}, so the ordering tau ≤ O(delta³) of paper §3.1 may not hold."
        ));
    }
    warnings
}
