//! Pseudo-arclength continuation of a curve `G(a, b) = 0` in a scaled plane: the predictor
//! along the unit tangent, the Newton corrector, the tangent's orientation and the root of a
//! function of the corrected point along a step. The equilibrium path (docs/model.md §3.1,
//! [`crate::continuation`]) and the curves of a map (docs/model.md §7, [`crate::map`]) are
//! both traced with these steps; each supplies its residual `(G, G_a, G_b)` at a point.
//!
//! A residual is called as `residual(a, b, need)`: with [`Need::Value`] (at a point the
//! corrector has converged to, where only what the residual records there is wanted) it may
//! return `NaN` for the gradient, and the tangent there is then taken from the gradient of
//! the corrector's last iteration, a Newton update away.

use crate::solve::{self, Sample, Tolerance};

/// A point of a curve in the scaled plane with its unit tangent, oriented along the curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcPoint {
    /// First coordinate.
    pub a: f64,
    /// Second coordinate.
    pub b: f64,
    /// Unit tangent `(da/ds, db/ds)`.
    pub t: [f64; 2],
}

impl ArcPoint {
    /// The distance to `other` in the scaled plane.
    pub fn distance(&self, other: &ArcPoint) -> f64 {
        (self.a - other.a).hypot(self.b - other.b)
    }

    /// The cosine of the angle between the tangents of `self` and `other`.
    pub fn turn_cosine(&self, other: &ArcPoint) -> f64 {
        (self.t[0] * other.t[0] + self.t[1] * other.t[1]).clamp(-1.0, 1.0)
    }
}

/// A step that failed: the corrector did not converge, or the residual failed with `E`.
#[derive(Debug)]
pub enum StepFailure<E> {
    /// No convergence (or a singular Jacobian).
    NoConvergence,
    /// The residual's own error.
    Failed(E),
}

impl<E> From<solve::SolveError> for StepFailure<E> {
    fn from(_: solve::SolveError) -> Self {
        StepFailure::NoConvergence
    }
}

/// What a call of the residual must return.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Need {
    /// `G` and its gradient.
    Gradient,
    /// `G`; the gradient may be `NaN`.
    Value,
}

/// When the Newton corrector stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corrector {
    /// Most Newton iterations of one step.
    pub max_iterations: usize,
    /// Converged when the Newton update is below `step_tolerance · (1 + max(|a|, |b|))`.
    pub step_tolerance: f64,
    /// Converged also when the next update that Newton's quadratic convergence predicts,
    /// `|Δ_k|² / |Δ_(k−1)|` (`|Δ_1|²` after the first), is below that and the residual at
    /// the point then confirms it: `|G| ≤ step_tolerance · |∇G|`, a distance to the curve
    /// below the tolerance to first order (saves the last iteration where a residual is
    /// costly and the predictor is good).
    pub predict_last_update: bool,
}

/// The unit tangent `(−G_b, G_a)/|·|` of the curve at a point where `∇G = (g_a, g_b)`,
/// oriented to have a positive product with `prev`; `None` where the gradient vanishes.
pub fn tangent(g_a: f64, g_b: f64, prev: [f64; 2]) -> Option<[f64; 2]> {
    let norm = g_a.hypot(g_b);
    if !(norm > 0.0 && norm.is_finite()) {
        return None;
    }
    let t = [-g_b / norm, g_a / norm];
    Some(if t[0] * prev[0] + t[1] * prev[1] < 0.0 {
        [-t[0], -t[1]]
    } else {
        t
    })
}

/// Pseudo-arclength step of length `h` from `from`: predictor along its tangent, Newton
/// corrector on `G = 0`, `t·(x − x_pred) = 0`, `residual(a, b, need) = (G, G_a, G_b)`. Returns the
/// corrected point with its tangent (oriented along `from`'s) and the iterations used.
pub fn correct<E>(
    residual: &mut impl FnMut(f64, f64, Need) -> Result<[f64; 3], E>,
    from: &ArcPoint,
    h: f64,
    corrector: Corrector,
) -> Result<(ArcPoint, usize), StepFailure<E>> {
    let predicted = [from.a + h * from.t[0], from.b + h * from.t[1]];
    correct_on_line(residual, predicted, from.t, from.t, corrector)
}

/// The point of the curve on the line through `guess` normal to `normal`: Newton's method on
/// `G = 0`, `normal·(x − guess) = 0` from `guess` (with `normal` the tangent of a step, the
/// corrector of [`correct`]; with `(1, 0)`, the point of the curve at `a = guess[0]`). Returns
/// the point with its tangent oriented along `orientation`, and the iterations used.
pub fn correct_on_line<E>(
    residual: &mut impl FnMut(f64, f64, Need) -> Result<[f64; 3], E>,
    guess: [f64; 2],
    normal: [f64; 2],
    orientation: [f64; 2],
    corrector: Corrector,
) -> Result<(ArcPoint, usize), StepFailure<E>> {
    let [pa, pb] = guess;
    let n = normal;
    let (mut a, mut b) = (pa, pb);
    let mut previous_update = f64::INFINITY;
    for iteration in 1..=corrector.max_iterations {
        let [g, g_a, g_b] = residual(a, b, Need::Gradient).map_err(StepFailure::Failed)?;
        let arc = n[0] * (a - pa) + n[1] * (b - pb);
        let det = g_a * n[1] - g_b * n[0];
        if det.abs() <= 1e-300 || det.is_nan() || !g.is_finite() {
            return Err(StepFailure::NoConvergence);
        }
        let da = (-g * n[1] + g_b * arc) / det;
        let db = (-g_a * arc + g * n[0]) / det;
        a += da;
        b += db;
        let update = da.abs().max(db.abs());
        let tolerance = corrector.step_tolerance * (1.0 + a.abs().max(b.abs()));
        let predicted = update * update / previous_update.min(1.0);
        previous_update = update;
        let predicted_done = corrector.predict_last_update && predicted <= tolerance;
        if update <= tolerance || predicted_done {
            let [end, end_a, end_b] = residual(a, b, Need::Value).map_err(StepFailure::Failed)?;
            if update > tolerance && end.abs() > tolerance * g_a.hypot(g_b) {
                // The prediction was too hopeful: iterate on from here.
                continue;
            }
            let (g_a, g_b) = if end_a.is_finite() && end_b.is_finite() {
                (end_a, end_b)
            } else {
                (g_a, g_b)
            };
            let t = tangent(g_a, g_b, orientation).ok_or(StepFailure::NoConvergence)?;
            return Ok((ArcPoint { a, b, t }, iteration));
        }
    }
    Err(StepFailure::NoConvergence)
}

/// The point of the step of length `h` from `from` at which `value` of the corrected point
/// vanishes (`from_value` at `from` and its value at the end of the step having opposite
/// signs), by the secant method safeguarded by bisection of [`crate::solve`] on the step
/// length, to `4 eps h`; `value_tolerance` bounds `|value|` there. `value(p)` is called on
/// each corrected point right after the corrector's last evaluation of `residual` there, so
/// it may read what the residual recorded at `p`.
pub fn root_along_step<E>(
    residual: &mut impl FnMut(f64, f64, Need) -> Result<[f64; 3], E>,
    from: &ArcPoint,
    from_value: f64,
    h: f64,
    corrector: Corrector,
    mut value: impl FnMut(&ArcPoint) -> f64,
    value_tolerance: f64,
) -> Result<ArcPoint, StepFailure<E>> {
    let (end, _) = correct(residual, from, h, corrector)?;
    let sample = |s: f64, p: ArcPoint, value: f64| Sample {
        x: s,
        value,
        slope: None,
        value_tolerance,
        data: p,
    };
    let tolerance = Tolerance {
        relative: 4.0 * f64::EPSILON,
        floor: h,
        max_evaluations: 200,
    };
    let end_value = value(&end);
    let root = solve::refine(
        sample(0.0, *from, from_value),
        sample(h, end, end_value),
        None,
        tolerance,
        |s, _, _| {
            let (p, _) = correct(residual, from, s, corrector)?;
            Ok::<_, StepFailure<E>>(sample(s, p, value(&p)))
        },
    )?;
    Ok(root.data)
}

/// True when the step from `from` to `to` moves against the tangent at both of its ends in
/// `a` or in `b`: it then holds two turning points of that coordinate (a turn and the turn
/// back, close together), which the sign of the tangents cannot see, so a tracer refuses
/// such a step and halves it until they fall in steps of their own.
pub fn hides_turns(from: &ArcPoint, to: &ArcPoint) -> bool {
    let moved = [to.a - from.a, to.b - from.b];
    (0..2).any(|c| {
        moved[c] != 0.0
            && from.t[c].signum() == to.t[c].signum()
            && moved[c].signum() != from.t[c].signum()
    })
}
