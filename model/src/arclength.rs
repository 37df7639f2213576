//! Pseudo-arclength continuation of a curve `G(a, b) = 0` in a scaled plane: the predictor
//! along the unit tangent, the Newton corrector, the tangent's orientation and the root of a
//! function of the corrected point along a step. The equilibrium path (docs/model.md §3.1,
//! [`crate::continuation`]) and the curves of a map (docs/model.md §7, [`crate::map`]) are
//! both traced with these steps; each supplies its residual `(G, G_a, G_b)` at a point.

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

/// When the Newton corrector stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corrector {
    /// Most Newton iterations of one step.
    pub max_iterations: usize,
    /// Converged when the Newton update is below `step_tolerance · (1 + max(|a|, |b|))`.
    pub step_tolerance: f64,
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
/// corrector on `G = 0`, `t·(x − x_pred) = 0`, `residual(a, b) = (G, G_a, G_b)`. Returns the
/// corrected point with its tangent and the iterations used.
pub fn correct<E>(
    residual: &mut impl FnMut(f64, f64) -> Result<[f64; 3], E>,
    from: &ArcPoint,
    h: f64,
    corrector: Corrector,
) -> Result<(ArcPoint, usize), StepFailure<E>> {
    let t0 = from.t;
    let (pa, pb) = (from.a + h * t0[0], from.b + h * t0[1]);
    let (mut a, mut b) = (pa, pb);
    for iteration in 1..=corrector.max_iterations {
        let [g, g_a, g_b] = residual(a, b).map_err(StepFailure::Failed)?;
        let arc = t0[0] * (a - pa) + t0[1] * (b - pb);
        let det = g_a * t0[1] - g_b * t0[0];
        if det.abs() <= 1e-300 || det.is_nan() || !g.is_finite() {
            return Err(StepFailure::NoConvergence);
        }
        let da = (-g * t0[1] + g_b * arc) / det;
        let db = (-g_a * arc + g * t0[0]) / det;
        a += da;
        b += db;
        if da.abs().max(db.abs()) <= corrector.step_tolerance * (1.0 + a.abs().max(b.abs())) {
            let [_, g_a, g_b] = residual(a, b).map_err(StepFailure::Failed)?;
            let t = tangent(g_a, g_b, t0).ok_or(StepFailure::NoConvergence)?;
            return Ok((ArcPoint { a, b, t }, iteration));
        }
    }
    Err(StepFailure::NoConvergence)
}

/// The point of the step of length `h` from `from` at which `value` of the corrected point
/// vanishes (its values at the two ends of the step having opposite signs), by the secant
/// method safeguarded by bisection of [`crate::solve`] on the step length, to `4 eps h`;
/// `value_tolerance` bounds `|value|` there.
pub fn root_along_step<E>(
    residual: &mut impl FnMut(f64, f64) -> Result<[f64; 3], E>,
    from: &ArcPoint,
    h: f64,
    corrector: Corrector,
    value: impl Fn(&ArcPoint) -> f64,
    value_tolerance: f64,
) -> Result<ArcPoint, StepFailure<E>> {
    let (end, _) = correct(residual, from, h, corrector)?;
    let sample = |s: f64, p: ArcPoint| Sample {
        x: s,
        value: value(&p),
        slope: None,
        value_tolerance,
        data: p,
    };
    let tolerance = Tolerance {
        relative: 4.0 * f64::EPSILON,
        floor: h,
        max_evaluations: 200,
    };
    let root = solve::refine(
        sample(0.0, *from),
        sample(h, end),
        None,
        tolerance,
        |s, _, _| Ok::<_, StepFailure<E>>(sample(s, correct(residual, from, s, corrector)?.0)),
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
