//! The Irvine roots of the symmetric in-plane functions `sym<j>` (docs/model.md §5).

use super::{TrialError, checked_index};
use crate::solve::{self, Sample, Tolerance};
use crate::validate::{self, InvalidValue};
use gallop_kernels::MAX_SYM_INDEX;
use num_dual::DualNum;
use std::f64::consts::FRAC_PI_2;

/// Irvine's function of `x = b/2` and its first two derivatives (docs/model.md §5):
/// `g(x) = sin x − cos x u(x)`, `u = x − 4x³/lambda²`, the pole-free form of
/// `tan(b/2) = b/2 − (4/lambda²)(b/2)³`; `g'(x) = sin x u + 12 x² cos x / lambda²` and
/// `g''(x) = cos x (u + 24 x / lambda²) + sin x (1 − 24 x² / lambda²)`.
fn irvine_function(x: f64, lambda2: f64) -> (f64, f64, f64) {
    let (s, c) = x.sin_cos();
    let cubic = x - 4.0 * x * x * x / lambda2;
    (
        residual_from(s, c, x, lambda2),
        s * cubic + 12.0 * x * x * c / lambda2,
        c * (cubic + 24.0 * x / lambda2) + s * (1.0 - 24.0 * x * x / lambda2),
    )
}

/// Irvine's function `g(x) = sin x − cos x (x − 4x³/lambda²)` of any number type (for the
/// derivative of a root along `lambda²`, by the implicit function theorem).
pub fn irvine_residual<D: DualNum<Primitive = f64> + Copy>(x: D, lambda2: D) -> D {
    residual_from(x.sin(), x.cos(), x, lambda2)
}

/// `g(x)` from `sin x` and `cos x` already known: the one formula of Irvine's function.
fn residual_from<D: DualNum<Primitive = f64> + Copy>(sin: D, cos: D, x: D, lambda2: D) -> D {
    sin - cos * (x - x * x * x * 4.0 / lambda2)
}

/// `dg/dx` of [`irvine_residual`] at `x = b/2` (f64).
pub fn irvine_slope(x: f64, lambda2: f64) -> f64 {
    irvine_function(x, lambda2).1
}

/// The `j`-th root `b_j` (-) of Irvine's equation `tan(b/2) = b/2 − (4/lambda²)(b/2)³`
/// (docs/model.md §5), `b_j ∈ ((2j−1)pi, (2j+1)pi)`, for Irvine's parameter `lambda2` (-);
/// `warm`, the root at a nearby `lambda²` or a guess of it, starts Newton's method when
/// given, which also stops by the curvature ([`solve::newton_within_curved`]): from the root
/// at a sweep's previous wind it takes two or three evaluations while it stays in the
/// bracket, from an extrapolation along the sweep (docs/model.md §5) one.
///
/// Solved for `x = b/2` as `sin x − cos x (x − 4x³/lambda²) = 0` on the bracket
/// `[(2j−1)pi/2, (2j+1)pi/2]`, where `cos x` vanishes and `g = sin x = ±1` exactly (the values
/// at the ends are taken as those exact values, since the evaluated `cos x` there is a rounding
/// error that `4x³/lambda²` magnifies when `lambda²` is small), by the safeguarded Newton
/// method of [`crate::solve`] to full precision where no warm start converges. As
/// `lambda² → 0`, `b_j → (2j−1)pi` (from above, by about `lambda²/(2 ((2j−1)pi/2)³)`); as
/// `lambda² → ∞`, `tan x = x`. At `lambda² = 4pi²`, `b_1 = 2pi` (the first cross-over).
///
/// Errors: `j` outside `1..=MAX_SYM_INDEX`, or `lambda2` not a finite positive number.
pub fn irvine_root(j: u32, lambda2: f64, warm: Option<f64>) -> Result<f64, TrialError> {
    let j = checked_index(i64::from(j), "irvine_root j")?;
    let lambda2 = validate::positive("lambda²", lambda2)?;
    let lo = f64::from(2 * j - 1) * FRAC_PI_2;
    let hi = f64::from(2 * j + 1) * FRAC_PI_2;
    // sin((2j − 1) pi/2) = (−1)^(j−1), and the opposite sign at the upper end.
    let sign_lo = if j % 2 == 1 { 1.0 } else { -1.0 };
    // From a warm root the one root of the bracket is a few Newton steps away; the
    // safeguarded solver is the fallback should an iterate leave the bracket.
    let newton = |x: f64| Some(irvine_function(x, lambda2));
    if let Some(x) = warm.and_then(|b| solve::newton_within_curved(newton, 0.5 * b, (lo, hi), 8)) {
        return Ok(2.0 * x);
    }
    let sample = |x: f64| {
        let (value, slope, _) = irvine_function(x, lambda2);
        Sample::plain(x, value, Some(slope))
    };
    let root = solve::refine::<(), solve::SolveError>(
        Sample::plain(lo, sign_lo, None),
        Sample::plain(hi, -sign_lo, None),
        warm.map(|b| 0.5 * b),
        Tolerance::FULL,
        |x, _, _| Ok(sample(x)),
    )
    .map_err(|_| TrialError::Root { index: j, lambda2 })?;
    Ok(2.0 * root.x)
}

/// The Irvine roots `b_1..b_8` (-) for `lambda2` (docs/model.md §5), as
/// `KernelInputs::sym_roots` carries them.
pub fn irvine_roots(lambda2: f64) -> Result<[f64; MAX_SYM_INDEX], TrialError> {
    let mut roots = [0.0; MAX_SYM_INDEX];
    for (i, b) in roots.iter_mut().enumerate() {
        *b = irvine_root(i as u32 + 1, lambda2, None)?;
    }
    Ok(roots)
}

impl From<InvalidValue> for TrialError {
    fn from(e: InvalidValue) -> Self {
        TrialError::BadInput(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the derivatives that Newton's method and its curvature stop use: both match
    // central differences of the function (and of the slope) across the first brackets.
    #[test]
    fn derivatives_match_central_differences() {
        let h = 1e-5;
        for lambda2 in [0.3, 4.0, 39.5, 800.0] {
            for k in 1..=60 {
                let x = 0.1 * f64::from(k);
                let (_, slope, curvature) = irvine_function(x, lambda2);
                let (plus, slope_plus, _) = irvine_function(x + h, lambda2);
                let (minus, slope_minus, _) = irvine_function(x - h, lambda2);
                let scale = 1.0 + x * x * x / lambda2;
                let slope_diff = (plus - minus) / (2.0 * h);
                let curvature_diff = (slope_plus - slope_minus) / (2.0 * h);
                assert!(
                    (slope - slope_diff).abs() <= 1e-8 * scale,
                    "g' at x {x}, lambda² {lambda2}: {slope} vs {slope_diff}"
                );
                assert!(
                    (curvature - curvature_diff).abs() <= 1e-8 * scale,
                    "g'' at x {x}, lambda² {lambda2}: {curvature} vs {curvature_diff}"
                );
            }
        }
    }
}
