//! Safeguarded root refinement on a bracket (SPEC §7): Newton where a slope is known, secant
//! otherwise, bisection whenever the step leaves the bracket or the bracket stops halving.

use super::{GROWTH_RATE_TOLERANCE, StabilityError, WIND_TOLERANCE};

/// Most function evaluations of one refinement; bisection alone needs ~30 from a grid step.
const MAX_EVALUATIONS: usize = 100;

/// A value `g(U)` (1/s) at a wind speed `U` (m/s), with its slope `dg/dU` if known and the
/// evaluation's data `P`.
#[derive(Debug, Clone)]
pub(crate) struct Sample<P> {
    pub(crate) wind: f64,
    pub(crate) g: f64,
    pub(crate) slope: Option<f64>,
    /// Scale (1/s) of the eigenvalue behind `g`, for the tolerance on `|g|`.
    pub(crate) scale: f64,
    pub(crate) data: P,
}

impl<P> Sample<P> {
    fn is_positive(&self) -> bool {
        self.g > 0.0
    }

    fn is_small_enough(&self) -> bool {
        self.g.abs() <= GROWTH_RATE_TOLERANCE * self.scale.max(1.0)
    }
}

/// Refines a zero of `g` between `low` and `high` (which must have `g` of opposite signs,
/// "positive" meaning `g > 0`) until the bracket is below `WIND_TOLERANCE · U` and `|g|` at
/// the returned sample is below `GROWTH_RATE_TOLERANCE · max(1, |lambda|)`.
///
/// Each step takes Newton from the end with the smaller `|g|` if it has a slope, else the
/// secant through both ends. When that point is closer than a quarter of the tolerance to the
/// end it starts from (also when it *is* that end, a zero on a grid point), it is pushed to
/// that distance toward the other end, so the next bracket straddles the zero tightly (as
/// Brent's method does). Otherwise it bisects when the point is not strictly inside the
/// bracket or when the bracket did not halve over the last two steps.
pub(crate) fn refine_zero<P, E>(
    low: Sample<P>,
    high: Sample<P>,
    mut evaluate: impl FnMut(f64, &Sample<P>, &Sample<P>) -> Result<Sample<P>, E>,
) -> Result<Sample<P>, E>
where
    E: From<StabilityError>,
{
    let (mut a, mut b) = (low, high);
    let mut widths = [f64::INFINITY; 2];
    for _ in 0..MAX_EVALUATIONS {
        let width = (b.wind - a.wind).abs();
        let tolerance = WIND_TOLERANCE * a.wind.abs().max(b.wind.abs()).max(1e-6);
        let a_is_best = a.g.abs() <= b.g.abs();
        let best = if a_is_best { &a } else { &b };
        if best.g == 0.0 || (width < tolerance && best.is_small_enough()) {
            return Ok(if a_is_best { a } else { b });
        }
        let halving = width <= 0.5 * widths[0];
        widths = [widths[1], width];
        let candidate = next_point(&a, &b, a_is_best, tolerance, width, halving);
        let sample = evaluate(candidate, &a, &b)?;
        if sample.is_positive() == a.is_positive() {
            a = sample;
        } else {
            b = sample;
        }
    }
    Err(StabilityError::RefinementFailed {
        wind_low: a.wind.min(b.wind),
        wind_high: a.wind.max(b.wind),
        reason: "no convergence within 100 evaluations (is Re lambda continuous there?)",
    }
    .into())
}

/// The next wind speed to evaluate in the bracket `[a, b]` (either order).
fn next_point<P>(
    a: &Sample<P>,
    b: &Sample<P>,
    a_is_best: bool,
    tolerance: f64,
    width: f64,
    halving: bool,
) -> f64 {
    let (best, other) = if a_is_best { (a, b) } else { (b, a) };
    let midpoint = 0.5 * (a.wind + b.wind);
    let guess = match best.slope {
        Some(slope) if slope != 0.0 && slope.is_finite() => best.wind - best.g / slope,
        _ => secant(a, b),
    };
    let step = guess - best.wind;
    let min_step = 0.25 * tolerance;
    if width >= tolerance && step.abs() < min_step {
        // The zero is (nearly) at `best`, possibly a grid point: step just past it.
        let toward_other = (other.wind - best.wind).signum();
        return best.wind + toward_other * min_step.min(0.5 * width);
    }
    let (lo, hi) = (a.wind.min(b.wind), a.wind.max(b.wind));
    let inside = guess.is_finite() && guess > lo && guess < hi;
    if !inside || (!halving && width >= tolerance) {
        return midpoint;
    }
    guess
}

fn secant<P>(a: &Sample<P>, b: &Sample<P>) -> f64 {
    let denominator = b.g - a.g;
    if denominator == 0.0 {
        return f64::NAN;
    }
    a.wind - a.g * (b.wind - a.wind) / denominator
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(wind: f64, g: f64, slope: Option<f64>) -> Sample<()> {
        Sample {
            wind,
            g,
            slope,
            scale: 1.0,
            data: (),
        }
    }

    // Protects the stopping rule: the refined zero of a smooth function meets both tolerances.
    #[test]
    fn newton_refines_a_cubic_to_tolerance() {
        let g = |u: f64| (u - 3.3) * (1.0 + 0.2 * u * u);
        let dg = |u: f64| (1.0 + 0.2 * u * u) + (u - 3.3) * 0.4 * u;
        let mut calls = 0;
        let root = refine_zero::<(), StabilityError>(
            sample(3.2, g(3.2), None),
            sample(3.4, g(3.4), None),
            |u, _, _| {
                calls += 1;
                Ok(sample(u, g(u), Some(dg(u))))
            },
        )
        .expect("refinement converges");
        assert!((root.wind - 3.3).abs() < 1e-8 * 3.3, "root {}", root.wind);
        assert!(root.g.abs() < 1e-10);
        assert!(calls < 10, "{calls} evaluations");
    }

    // Protects the bisection safeguard: a kink (no slope) still converges by secant/bisection.
    #[test]
    fn secant_and_bisection_handle_a_kink() {
        let g = |u: f64| {
            if u < 1.7 {
                (u - 1.7) * 5.0
            } else {
                (u - 1.7) * 0.01
            }
        };
        let root = refine_zero::<(), StabilityError>(
            sample(1.0, g(1.0), None),
            sample(2.0, g(2.0), None),
            |u, _, _| Ok(sample(u, g(u), None)),
        )
        .expect("refinement converges");
        assert!((root.wind - 1.7).abs() < 1e-8 * 1.7, "root {}", root.wind);
    }
}
