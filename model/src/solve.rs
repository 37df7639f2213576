//! The scalar solvers of `gallop-model`: every root of one real variable the model finds goes
//! through this module (the prestress, the Irvine roots, the landing of a wind on the
//! equilibrium path, the turning points of the path, the critical wind speeds, the complete
//! model's crossings).
//!
//! One algorithm serves them all, [`refine`]: a root of a continuous `g` on a bracket whose
//! ends have values of opposite sign, by Newton's method from the better end where a slope is
//! known and the secant through both ends where it is not, safeguarded by bisection. Each step
//! keeps a bracket, so the method converges whenever `g` is continuous; it is as fast as
//! Newton's method (or the secant) near a simple root. [`bracket_increasing`] finds a bracket
//! of an increasing function from a guess, and [`newton`] is the plain, unsafeguarded Newton
//! iteration for the few places where no bracket exists (a point already on a root, to be
//! polished).
//!
//! Every evaluation is a [`Sample`]: the abscissa, the value, the slope if known, and the data
//! the caller wants back at the root (eigenvectors, a corrected path point), so that nothing is
//! evaluated twice.

use thiserror::Error;

/// One evaluation of `g` at `x`, with its slope `dg/dx` if known and the caller's data `P`.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample<P> {
    /// The abscissa.
    pub x: f64,
    /// `g(x)`.
    pub value: f64,
    /// `dg/dx` at `x`, if known (a Newton step is then taken from this sample).
    pub slope: Option<f64>,
    /// Largest `|g|` accepted at a root returned as this sample (`f64::INFINITY`: any value,
    /// the bracket width alone decides).
    pub value_tolerance: f64,
    /// What the caller computed along with `g`.
    pub data: P,
}

impl Sample<()> {
    /// A sample without data, any value accepted at a root.
    pub fn plain(x: f64, value: f64, slope: Option<f64>) -> Self {
        Sample {
            x,
            value,
            slope,
            value_tolerance: f64::INFINITY,
            data: (),
        }
    }
}

impl<P> Sample<P> {
    fn is_positive(&self) -> bool {
        self.value > 0.0
    }

    /// True when `|g|` is within [`Sample::value_tolerance`]: what [`refine`] asks of a root
    /// (it may return a sample that is not, at a jump of `g` where no double is left between
    /// the bracket's ends).
    pub fn is_small_enough(&self) -> bool {
        self.value.abs() <= self.value_tolerance
    }
}

/// When [`refine`] stops: the bracket narrower than `relative · max(|a|, |b|, floor)` and the
/// best end's `|g|` within its [`Sample::value_tolerance`], or an exact zero, or no double left
/// strictly inside the bracket.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Width of the final bracket relative to the larger `|x|` of its ends.
    pub relative: f64,
    /// Smallest `|x|` the relative width refers to (so a root at 0 is reached).
    pub floor: f64,
    /// Most evaluations of `g` before [`SolveError::NoConvergence`].
    pub max_evaluations: usize,
}

impl Tolerance {
    /// To full double precision: the bracket down to about 2 ulp of the root (or to adjacent
    /// doubles), at most 200 evaluations.
    pub const FULL: Tolerance = Tolerance {
        relative: 2.0 * f64::EPSILON,
        floor: f64::MIN_POSITIVE,
        max_evaluations: 200,
    };

    /// A bracket below `relative · max(|x|, floor)`, at most 100 evaluations (bisection alone
    /// needs about 30 to go from a grid step to `1e-8` of it).
    pub fn relative(relative: f64, floor: f64) -> Tolerance {
        Tolerance {
            relative,
            floor,
            max_evaluations: 100,
        }
    }

    fn width(&self, a: f64, b: f64) -> f64 {
        self.relative * a.abs().max(b.abs()).max(self.floor)
    }
}

/// Why a solver stopped without a root.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum SolveError {
    /// The ends given do not have values of opposite sign (or one is not finite).
    #[error(
        "the values at {} and {} do not bracket a root",
        crate::validate::number(*lo),
        crate::validate::number(*hi)
    )]
    NotBracketed {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// The evaluations ran out before the tolerance was met.
    #[error(
        "no convergence between {} and {} within {evaluations} evaluations",
        crate::validate::number(*lo),
        crate::validate::number(*hi)
    )]
    NoConvergence {
        /// Lower end of the last bracket.
        lo: f64,
        /// Upper end of the last bracket.
        hi: f64,
        /// Evaluations made.
        evaluations: usize,
    },
}

/// A root of `g` between the samples `low` and `high`, whose values have opposite signs
/// ("positive" meaning `g > 0`; an end with `g = 0` is returned at once), as the best sample
/// once [`Tolerance`] is met.
///
/// `guess`, when strictly inside the bracket, is evaluated first (a warm start). Then each step
/// takes Newton from the end with the smaller `|g|` if it has a slope, else the secant through
/// both ends; when that point is closer than a quarter of the tolerance to the end it starts
/// from, it is pushed to that distance toward the other end (so the next bracket straddles the
/// root tightly, as in Brent's method); it bisects when the point is not strictly inside the
/// bracket or when the bracket did not halve over the last two steps (also once the bracket
/// is narrow enough but `|g|` is not yet small enough: a poor slope then costs bisections,
/// never the budget). `evaluate(x, a, b)` gets
/// the current bracket ends too (for interpolated starting values of the caller's own
/// iteration). Its errors come back unchanged; this module's as `E::from(SolveError)`.
pub fn refine<P, E>(
    low: Sample<P>,
    high: Sample<P>,
    guess: Option<f64>,
    tolerance: Tolerance,
    mut evaluate: impl FnMut(f64, &Sample<P>, &Sample<P>) -> Result<Sample<P>, E>,
) -> Result<Sample<P>, E>
where
    E: From<SolveError>,
{
    let (lo, hi) = (low.x.min(high.x), low.x.max(high.x));
    if low.value == 0.0 {
        return Ok(low);
    }
    if high.value == 0.0 {
        return Ok(high);
    }
    if !(low.value.is_finite() && high.value.is_finite()) || low.is_positive() == high.is_positive()
    {
        return Err(SolveError::NotBracketed { lo, hi }.into());
    }
    let (mut a, mut b) = (low, high);
    let mut evaluations = 0;
    if let Some(x) = guess.filter(|&x| x > lo && x < hi) {
        let sample = evaluate(x, &a, &b)?;
        evaluations += 1;
        replace_end(&mut a, &mut b, sample);
    }
    let mut widths = [f64::INFINITY; 2];
    while evaluations < tolerance.max_evaluations {
        let width = (b.x - a.x).abs();
        let wanted = tolerance.width(a.x, b.x);
        let a_is_best = a.value.abs() <= b.value.abs();
        let best = if a_is_best { &a } else { &b };
        if best.value == 0.0
            || (width <= wanted && best.is_small_enough())
            || no_double_between(a.x, b.x)
        {
            return Ok(if a_is_best { a } else { b });
        }
        let halving = width <= 0.5 * widths[0];
        widths = [widths[1], width];
        let x = next_point(&a, &b, a_is_best, wanted, width, halving);
        let sample = evaluate(x, &a, &b)?;
        evaluations += 1;
        replace_end(&mut a, &mut b, sample);
    }
    Err(SolveError::NoConvergence {
        lo: a.x.min(b.x),
        hi: a.x.max(b.x),
        evaluations,
    }
    .into())
}

/// [`refine`] for a plain function `f(x) = (g, dg/dx if known)` on `[lo, hi]`, to the given
/// tolerance, with an optional warm start: the root's abscissa.
pub fn root_in<E>(
    mut f: impl FnMut(f64) -> Result<(f64, Option<f64>), E>,
    lo: f64,
    hi: f64,
    guess: Option<f64>,
    tolerance: Tolerance,
) -> Result<f64, E>
where
    E: From<SolveError>,
{
    let mut sample = |x: f64| -> Result<Sample<()>, E> {
        let (value, slope) = f(x)?;
        Ok(Sample::plain(x, value, slope))
    };
    let low = sample(lo)?;
    let high = sample(hi)?;
    refine(low, high, guess, tolerance, |x, _, _| sample(x)).map(|s| s.x)
}

/// A bracket `(lo, hi)` with `g(lo) < 0 ≤ g(hi)` of an increasing `g` on `(0, ∞)`, found by
/// halving and doubling from the positive `guess`; `None` when the doubles run out first (the
/// root is not a finite positive number).
pub fn bracket_increasing(mut g: impl FnMut(f64) -> f64, guess: f64) -> Option<(f64, f64)> {
    if !(guess > 0.0 && guess.is_finite()) {
        return None;
    }
    let (mut lo, mut hi) = (guess, guess);
    loop {
        let below = g(lo) < 0.0;
        let above = g(hi) >= 0.0;
        if below && above {
            return Some((lo, hi));
        }
        if !below {
            hi = lo;
            lo *= 0.5;
        } else {
            lo = hi;
            hi *= 2.0;
        }
        if !(lo > 0.0 && hi.is_finite()) {
            return None;
        }
    }
}

/// Newton's method `x ← x − g/g'` from `x0`, at most `steps` steps, stopping when a step is
/// within `4 eps |x|`; `None` when a step is not finite or the steps run out. For points that
/// are already (nearly) roots, where no bracket is known (polishing: every step is taken until
/// the last is at rounding); everything else uses [`refine`] or [`newton_within`].
pub fn newton(mut f: impl FnMut(f64) -> Option<(f64, f64)>, x0: f64, steps: usize) -> Option<f64> {
    let f = move |x| f(x).map(|(g, slope)| (g, slope, None));
    iterate(f, x0, (f64::NEG_INFINITY, f64::INFINITY), steps, false)
}

/// Newton's method kept inside `[lo, hi]`: `None` as soon as an iterate leaves it, when a step
/// is not finite or when `steps` steps run out. It stops when a step is within `4 eps |x|`,
/// or one evaluation earlier when the last two steps `d₁`, `d₂` show quadratic convergence
/// (`|d₂| ≤ 1e-3 |d₁|`) and predict the next, `|d₂|³ / d₁²`, within `eps |x|` (the root is then
/// the point after `d₂`, to rounding, without evaluating `g` there). Where `g` has exactly one
/// root in the interval (a monotone piece of a curve), a converged iteration that never left
/// it has found that root, in the few evaluations of Newton's method from a close guess; on
/// `None` the caller falls back to [`root_in`] on the bracket.
pub fn newton_within(
    mut f: impl FnMut(f64) -> Option<(f64, f64)>,
    x0: f64,
    range: (f64, f64),
    steps: usize,
) -> Option<f64> {
    let f = move |x| f(x).map(|(g, slope)| (g, slope, None));
    iterate(f, x0, range, steps, true)
}

/// [`newton_within`] for a `g` whose curvature is known too (`f(x)` gives `(g, g', g'')`): it
/// also stops after a step `d` from `x` whose successor, predicted by the curvature there,
/// `|g''| d² / (2 |g'|)`, is within half of `eps |x|`, while the third-order term cannot matter
/// (`|d|³ ≤ 1e-6 eps |x|`, enough for a third derivative up to `6e6 |g'|`). From a guess that
/// close (a high-order extrapolation along a curve of roots) that is a single evaluation.
pub fn newton_within_curved(
    mut f: impl FnMut(f64) -> Option<(f64, f64, f64)>,
    x0: f64,
    range: (f64, f64),
    steps: usize,
) -> Option<f64> {
    let f = move |x| f(x).map(|(g, slope, curvature)| (g, slope, Some(curvature)));
    iterate(f, x0, range, steps, true)
}

/// The iteration of [`newton`] (`by_rate` false), [`newton_within`] and
/// [`newton_within_curved`] (true; the curvature, where `f` gives it, only there).
fn iterate(
    mut f: impl FnMut(f64) -> Option<(f64, f64, Option<f64>)>,
    x0: f64,
    (lo, hi): (f64, f64),
    steps: usize,
    by_rate: bool,
) -> Option<f64> {
    let mut x = x0;
    let mut last_step = f64::INFINITY;
    for _ in 0..steps {
        if !(x >= lo && x <= hi) {
            return None;
        }
        let (g, slope, curvature) = f(x)?;
        if g == 0.0 {
            return Some(x);
        }
        let next = x - g / slope;
        if !next.is_finite() {
            return None;
        }
        let step = (next - x).abs();
        let unit = f64::EPSILON * next.abs().max(f64::MIN_POSITIVE);
        let by_curvature = curvature.is_some_and(|c| {
            step.powi(3) <= 1e-6 * unit && c.abs() * step * step <= unit * slope.abs()
        });
        let predicted_converged = by_curvature
            || by_rate
                && last_step.is_finite()
                && step <= 1e-3 * last_step
                && step * (step / last_step).powi(2) <= unit;
        x = next;
        last_step = step;
        if step <= 4.0 * unit || predicted_converged {
            return (x >= lo && x <= hi).then_some(x);
        }
    }
    None
}

/// The root in `(lo, hi)` of the polynomial through `points` (`(x, g)` at distinct `x`, at
/// most [`INTERPOLATION_POINTS`]; the first two the bracket's ends `lo`, `hi` in either order,
/// with values of opposite sign), by [`newton_within`] on it from the secant through the
/// first two: a first guess for [`refine`] of a smooth `g` sampled on a grid, whose error is
/// that of the interpolation (of the order `h⁴` for four points `h` apart, where the secant's
/// is of the order `h²`). `None` where there are fewer than two points or Newton's method
/// leaves the interval; no evaluation of `g` is made.
pub fn interpolated_root(points: &[(f64, f64)], lo: f64, hi: f64) -> Option<f64> {
    let n = points.len();
    if !(2..=INTERPOLATION_POINTS).contains(&n) {
        return None;
    }
    // Newton's divided differences, `c[k] = g[x_0, …, x_k]`.
    let mut c = [0.0; INTERPOLATION_POINTS];
    for (k, &(_, g)) in points.iter().enumerate() {
        c[k] = g;
    }
    for order in 1..n {
        for k in (order..n).rev() {
            c[k] = (c[k] - c[k - 1]) / (points[k].0 - points[k - order].0);
        }
    }
    let polynomial = |x: f64| {
        let (mut value, mut slope) = (c[n - 1], 0.0);
        for k in (0..n - 1).rev() {
            slope = slope * (x - points[k].0) + value;
            value = value * (x - points[k].0) + c[k];
        }
        (value.is_finite() && slope.is_finite() && slope != 0.0).then_some((value, slope))
    };
    let start = secant_through(points[0], points[1]);
    newton_within(polynomial, start, (lo, hi), 8).filter(|&x| x > lo && x < hi)
}

/// Most points [`interpolated_root`] interpolates through: a cubic.
pub const INTERPOLATION_POINTS: usize = 4;

/// Puts `sample` in place of the end of the bracket `[a, b]` whose value has its sign.
fn replace_end<P>(a: &mut Sample<P>, b: &mut Sample<P>, sample: Sample<P>) {
    if sample.is_positive() == a.is_positive() {
        *a = sample;
    } else {
        *b = sample;
    }
}

/// True when no double lies strictly between `a` and `b`.
fn no_double_between(a: f64, b: f64) -> bool {
    let mid = 0.5 * (a + b);
    mid == a || mid == b
}

/// The next abscissa to evaluate in the bracket `[a, b]` (either order).
fn next_point<P>(
    a: &Sample<P>,
    b: &Sample<P>,
    a_is_best: bool,
    wanted: f64,
    width: f64,
    halving: bool,
) -> f64 {
    let (best, other) = if a_is_best { (a, b) } else { (b, a) };
    let midpoint = 0.5 * (a.x + b.x);
    let guess = match best.slope {
        Some(slope) if slope != 0.0 && slope.is_finite() => best.x - best.value / slope,
        _ => secant(a, b),
    };
    let step = guess - best.x;
    let min_step = 0.25 * wanted;
    if width >= wanted && step.abs() < min_step {
        // The root is (nearly) at `best`: step just past it.
        let toward_other = (other.x - best.x).signum();
        return best.x + toward_other * min_step.min(0.5 * width);
    }
    let (lo, hi) = (a.x.min(b.x), a.x.max(b.x));
    let inside = guess.is_finite() && guess > lo && guess < hi;
    if !inside || !halving {
        return midpoint;
    }
    guess
}

/// The zero of the secant through `a` and `b` (NaN when their values are equal).
fn secant<P>(a: &Sample<P>, b: &Sample<P>) -> f64 {
    secant_through((a.x, a.value), (b.x, b.value))
}

/// The zero of the line through the points `(x, g)` `a` and `b` (NaN when their `g` are
/// equal).
fn secant_through((xa, ga): (f64, f64), (xb, gb): (f64, f64)) -> f64 {
    let denominator = gb - ga;
    if denominator == 0.0 {
        return f64::NAN;
    }
    xa - ga * (xb - xa) / denominator
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the first refinement point: through four samples 0.1 apart of a smooth function
    // the cubic's root is within 1e-6 of the function's (the secant through the bracket's ends
    // misses by 7e-5), two samples give the secant's root, and nothing is claimed from one
    // sample or where the polynomial's root is not inside the interval.
    #[test]
    fn interpolated_root_is_far_closer_than_the_secant() {
        let g = |x: f64| x.sin() - 0.3;
        let root = 0.3f64.asin();
        let samples = [0.4, 0.3, 0.2, 0.1].map(|x| (x, g(x)));
        let cubic = interpolated_root(&samples, 0.3, 0.4).expect("a root inside");
        let secant = interpolated_root(&samples[..2], 0.3, 0.4).expect("a root inside");
        let (a, b) = (samples[0], samples[1]);
        assert_eq!(secant, a.0 - a.1 * (b.0 - a.0) / (b.1 - a.1));
        assert!((cubic - root).abs() <= 1e-6, "cubic {cubic} vs {root}");
        assert!((secant - root).abs() >= 5e-5, "secant {secant} vs {root}");
        assert!((cubic - root).abs() <= 1e-2 * (secant - root).abs());
        assert_eq!(interpolated_root(&samples[..1], 0.3, 0.4), None);
        assert_eq!(interpolated_root(&samples, 0.35, 0.4), None);
    }

    #[test]
    fn newton_within_an_interval_finds_its_one_root_or_gives_up() {
        // x³ − 2 on [1, 2]: its root 2^(1/3), in a few evaluations from a close guess.
        let mut evaluations = 0;
        let cube = |x: f64| {
            evaluations += 1;
            Some((x * x * x - 2.0, 3.0 * x * x))
        };
        let root = newton_within(cube, 1.25, (1.0, 2.0), 8).expect("converges");
        assert!((root - 2f64.cbrt()).abs() <= 2.0 * f64::EPSILON * root);
        assert!(evaluations <= 5, "{evaluations} evaluations");
        // From 0.1 the first step leaves [0, 2] (x = 0.1 + 66.5): no root is claimed.
        let leaves = newton_within(|x| Some((x * x * x - 2.0, 3.0 * x * x)), 0.1, (0.0, 2.0), 8);
        assert_eq!(leaves, None);
        // Too few steps: no root is claimed either.
        let short = newton_within(|x| Some((x * x * x - 2.0, 3.0 * x * x)), 1.9, (1.0, 2.0), 2);
        assert_eq!(short, None);
    }

    // Protects the early stop of `newton_within`: where the steps show quadratic convergence
    // it saves the evaluation that only confirms the root, and the root is the same to
    // rounding; where convergence is only linear (a double root) it never stops early.
    #[test]
    fn newton_within_stops_one_evaluation_early_only_on_quadratic_convergence() {
        let counted = |count: &std::cell::Cell<usize>, x: f64| {
            count.set(count.get() + 1);
            Some((x * x * x - 2.0, 3.0 * x * x))
        };
        let (within, plain) = (std::cell::Cell::new(0), std::cell::Cell::new(0));
        let early = newton_within(|x| counted(&within, x), 1.25, (1.0, 2.0), 8).expect("root");
        let full = newton(|x| counted(&plain, x), 1.25, 8).expect("root");
        assert!((early - 2f64.cbrt()).abs() <= 2.0 * f64::EPSILON * early);
        assert!((early - full).abs() <= 2.0 * f64::EPSILON * full);
        assert_eq!(
            within.get() + 1,
            plain.get(),
            "{} vs {}",
            within.get(),
            plain.get()
        );
        // (x − 1)²: every step halves the error, so only the `4 eps |x|` test ends it.
        let square = |x: f64| Some(((x - 1.0) * (x - 1.0), 2.0 * (x - 1.0)));
        assert_eq!(
            newton_within(square, 1.5, (0.5, 2.0), 80),
            newton(square, 1.5, 80)
        );
    }

    // Protects the curvature stop of `newton_within_curved`: from a guess within 1e-9 of the
    // root one evaluation gives it to rounding (`newton_within` needs two); from a far guess the
    // root is the same; a curvature that is wrongly zero never stops a long step (the guard on
    // the cube of the step), so the root still comes out to rounding.
    #[test]
    fn newton_within_curved_stops_after_one_evaluation_from_a_close_guess() {
        let root = 2f64.sqrt();
        let count = std::cell::Cell::new(0);
        let square = |x: f64| {
            count.set(count.get() + 1);
            Some((x * x - 2.0, 2.0 * x, 2.0))
        };
        let close = root * (1.0 + 1e-9);
        let found = newton_within_curved(square, close, (1.0, 2.0), 8).expect("root");
        assert!((found - root).abs() <= f64::EPSILON * root, "{found}");
        assert_eq!(count.get(), 1);
        count.set(0);
        let plain = newton_within(|x| square(x).map(|(g, s, _)| (g, s)), close, (1.0, 2.0), 8);
        assert_eq!(count.get(), 2, "{plain:?}");
        let far = newton_within_curved(square, 1.9, (1.0, 2.0), 8).expect("root");
        assert!((far - root).abs() <= 2.0 * f64::EPSILON * root, "{far}");
        let flat = |x: f64| Some((x * x * x - 2.0, 3.0 * x * x, 0.0));
        let cube_root = newton_within_curved(flat, 1.25, (1.0, 2.0), 8).expect("root");
        assert!((cube_root - 2f64.cbrt()).abs() <= 2.0 * f64::EPSILON * cube_root);
    }

    fn at(tolerance: f64) -> impl Fn(f64, f64, Option<f64>) -> Sample<()> {
        move |x, value, slope| Sample {
            value_tolerance: tolerance,
            ..Sample::plain(x, value, slope)
        }
    }

    // Protects the stopping rule: the refined zero of a smooth function meets both tolerances,
    // in a few Newton steps.
    #[test]
    fn newton_refines_a_cubic_to_tolerance() {
        let g = |u: f64| (u - 3.3) * (1.0 + 0.2 * u * u);
        let dg = |u: f64| (1.0 + 0.2 * u * u) + (u - 3.3) * 0.4 * u;
        let sample = at(1e-10);
        let mut calls = 0;
        let root = refine::<(), SolveError>(
            sample(3.2, g(3.2), None),
            sample(3.4, g(3.4), None),
            None,
            Tolerance::relative(1e-8, 1e-6),
            |u, _, _| {
                calls += 1;
                Ok(sample(u, g(u), Some(dg(u))))
            },
        )
        .expect("refinement converges");
        assert!((root.x - 3.3).abs() < 1e-8 * 3.3, "root {}", root.x);
        assert!(root.value.abs() < 1e-10);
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
        let root = root_in::<SolveError>(
            |u| Ok((g(u), None)),
            1.0,
            2.0,
            None,
            Tolerance::relative(1e-8, 1e-6),
        )
        .expect("refinement converges");
        assert!((root - 1.7).abs() < 1e-8 * 1.7, "root {root}");
    }

    // Protects full precision: a root to within 2 ulp, and the warm start that makes a nearby
    // root cost the two end values and a few Newton steps.
    #[test]
    fn full_precision_and_warm_start() {
        let mut calls = 0;
        let mut f = |x: f64| -> Result<(f64, Option<f64>), SolveError> {
            calls += 1;
            Ok((x * x - 2.0, Some(2.0 * x)))
        };
        let root =
            root_in(&mut f, 1.0, 2.0, Some(2.0001f64.sqrt()), Tolerance::FULL).expect("root");
        assert!(
            (root - 2f64.sqrt()).abs() <= 2.0 * f64::EPSILON * root,
            "{root}"
        );
        assert!(calls <= 7, "{calls} evaluations with a warm start");
    }

    // Protects the refusals: ends of one sign are not a bracket, and a budget that runs out is
    // an error naming the last bracket.
    #[test]
    fn refusals_are_errors() {
        let err = root_in::<SolveError>(|x| Ok((x + 1.0, None)), 0.0, 1.0, None, Tolerance::FULL);
        assert_eq!(err, Err(SolveError::NotBracketed { lo: 0.0, hi: 1.0 }));
        let tight = Tolerance {
            max_evaluations: 3,
            ..Tolerance::FULL
        };
        let err = root_in::<SolveError>(|x| Ok((x.powi(3) - 0.3, None)), 0.0, 1.0, None, tight);
        assert!(
            matches!(err, Err(SolveError::NoConvergence { .. })),
            "{err:?}"
        );
    }

    // Protects the bracket search of an increasing function, both directions, and its refusal.
    #[test]
    fn brackets_by_doubling_and_halving() {
        let (lo, hi) = bracket_increasing(|t| t - 1000.0, 3.0).expect("bracket");
        assert!(lo < 1000.0 && hi >= 1000.0);
        let (lo, hi) = bracket_increasing(|t| t - 1e-3, 3.0).expect("bracket");
        assert!(lo < 1e-3 && hi >= 1e-3);
        assert!(bracket_increasing(|_| -1.0, 3.0).is_none());
    }

    // Protects the plain Newton iteration and its refusal of a non-finite step.
    #[test]
    fn plain_newton() {
        let r = newton(|x| Some((x * x - 9.0, 2.0 * x)), 2.5, 20).expect("root");
        assert!((r - 3.0).abs() < 1e-15);
        assert!(newton(|_| Some((1.0, 0.0)), 1.0, 5).is_none());
    }
}
