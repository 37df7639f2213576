//! The continuation of the curves of a map (see the module documentation of [`super`]): one
//! tracer for Hopf and fold curves, each supplying its residual through [`Problem`].

use super::fold::FoldProblem;
use super::hopf::HopfProblem;
use super::{Curve, CurveEnd, CurvePoint, MapRequest, SeedCrossing};
use crate::arclength::{self, ArcPoint, Corrector, Need, StepFailure, hides_turns};
use crate::assembler::Assembler;
use crate::case::Case;
use crate::error::ModelError;
use crate::stability::{Bifurcation, Circulatory};

/// The largest turn of the unit tangent accepted in one step (rad, in the scaled plane).
const MAX_TURN: f64 = 0.2;
/// The smallest step before a curve is given up (scaled plane).
const MIN_STEP: f64 = 1e-9;
/// Most steps (accepted or not) of one direction of one curve, per point asked for.
const STEPS_PER_POINT: usize = 200;
/// Newton iterations beyond which a step is refused and halved.
const MAX_ITERATIONS: usize = 6;
/// The corrector: Newton updates below 1e-12 of the scaled plane (`1e-12` of the range of
/// the parameter and of the wind grid).
const CORRECTOR: Corrector = Corrector {
    max_iterations: 10,
    step_tolerance: 1e-12,
    predict_last_update: true,
};
/// Two winds (m/s) of one crossing at one value agree to this, relative.
const SAME_CROSSING: f64 = 1e-7;

/// What a residual evaluation found at a point of the plane (on the curve once the corrector
/// has converged there).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Found {
    /// The curve point there.
    pub point: CurvePoint,
    /// Below 0 where the point is a change of stability of the case (every other eigenvalue
    /// stable, the leg statically stable); the largest other `Re lambda` (1/s) otherwise.
    pub margin: f64,
}

/// A curve's equations in the scaled plane.
pub(super) trait Problem {
    /// What one evaluation carries to the next (the equilibrium, the eigenvalue and their
    /// derivatives, for warm starts).
    type State: Copy;
    /// `(G, G_a, G_b)` at `(a, b)`, warm-started from the state last recorded; records what
    /// it found there ([`Problem::last`]).
    fn residual(&self, a: f64, b: f64, need: Need) -> Result<[f64; 3], ModelError>;
    /// What the last evaluation of the residual found, and its state.
    fn last(&self) -> (Found, Self::State);
    /// Makes `state` the start of the next evaluations.
    fn settle(&self, state: &Self::State);
    /// The scaled `b` of a seed crossing.
    fn b_of(&self, crossing: &SeedCrossing) -> f64;
    /// The scaled `b` of a wind where `b` is a function of the wind alone.
    fn b_of_wind(&self, wind: f64) -> Option<f64>;
    /// Starts the evaluations at a seed crossing at `value` (its equilibrium and eigenvalue).
    fn start_at(&self, crossing: &SeedCrossing, value: f64);
}

/// What every curve of one setting of `H` shares.
pub(super) struct Setting<'a> {
    pub case: &'a Case,
    pub assembler: &'a dyn Assembler,
    pub circulatory: Circulatory,
    pub request: &'a MapRequest,
    /// The wind grid `[U_lo, U_hi]` (m/s).
    pub winds: (f64, f64),
    /// The seed values.
    pub seed_values: &'a [f64],
}

impl Setting<'_> {
    /// The scaled `a` of a value.
    pub fn a_of(&self, value: f64) -> f64 {
        (value - self.request.from) / (self.request.to - self.request.from)
    }

    /// The value of a scaled `a` (`to` itself at `a = 1`).
    pub fn value_of(&self, a: f64) -> f64 {
        if a == 1.0 {
            self.request.to
        } else {
            self.request.from + a * (self.request.to - self.request.from)
        }
    }

    fn max_step(&self) -> f64 {
        1.0 / (self.request.points.max(2) - 1) as f64
    }
}

/// A point of a traced curve: where it is in the plane, what was found there and the state
/// the problem carries from it.
#[derive(Debug, Clone, Copy)]
struct Traced<S> {
    p: ArcPoint,
    found: Found,
    state: S,
}

/// Every curve of one setting of `H` from its seed crossings (claimed as curves pass them).
pub(super) fn curves(
    setting: &Setting<'_>,
    crossings: &mut [SeedCrossing],
) -> Result<Vec<Curve>, ModelError> {
    let mut curves = Vec::new();
    for start in 0..crossings.len() {
        if crossings[start].claimed {
            continue;
        }
        crossings[start].claimed = true;
        let bifurcation = crossings[start].bifurcation;
        let found = match bifurcation {
            Bifurcation::Fold => {
                let problem = FoldProblem::new(setting);
                trace_curve(setting, &problem, crossings, start)?
                    .map(|(points, ends)| stretches(bifurcation, &points, ends))
            }
            _ => {
                let problem = HopfProblem::new(setting);
                trace_curve(setting, &problem, crossings, start)?
                    .map(|(points, ends)| stretches(bifurcation, &points, ends))
            }
        };
        curves.extend(found.unwrap_or_default());
    }
    curves.sort_by(|x, y| {
        let key = |c: &Curve| c.points.first().map_or((0.0, 0.0), |p| (p.value, p.wind));
        let (a, b) = (key(x), key(y));
        a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1))
    });
    Ok(curves)
}

/// The points of a traced curve, and why it ends (on each side, or on the one side traced).
type TracedCurve<S, E> = (Vec<Traced<S>>, E);

/// A curve traced both ways, or `None` where its seed cannot be evaluated.
type BothWays<S> = Result<Option<TracedCurve<S, [CurveEnd; 2]>>, ModelError>;

/// The curve through the seed crossing `start`, traced both ways: its points in
/// continuation order (increasing `a` at the seed) and why it ends on each side; `None`
/// where the seed itself cannot be evaluated (a crossing the continuation cannot hold).
fn trace_curve<P: Problem>(
    setting: &Setting<'_>,
    problem: &P,
    crossings: &mut [SeedCrossing],
    start: usize,
) -> BothWays<P::State> {
    let crossing = crossings[start];
    let a = setting.a_of(setting.seed_values[crossing.seed]);
    let b = problem.b_of(&crossing);
    problem.start_at(&crossing, setting.seed_values[crossing.seed]);
    let Ok([_, g_a, g_b]) = problem.residual(a, b, Need::Gradient) else {
        return Ok(None);
    };
    let Some(t) = arclength::tangent(g_a, g_b, [1.0, 0.0]) else {
        return Ok(None);
    };
    let (found, state) = problem.last();
    let first = Traced {
        p: ArcPoint { a, b, t },
        found,
        state,
    };
    let (forward, forward_end) = trace_one_way(setting, problem, crossings, start, first)?;
    if forward_end == CurveEnd::Closed {
        let mut points = vec![first];
        points.extend(forward);
        return Ok(Some((points, [CurveEnd::Closed; 2])));
    }
    let back = Traced {
        p: ArcPoint {
            t: [-t[0], -t[1]],
            ..first.p
        },
        ..first
    };
    let (backward, backward_end) = trace_one_way(setting, problem, crossings, start, back)?;
    let mut points: Vec<Traced<P::State>> = backward.into_iter().rev().collect();
    points.push(first);
    points.extend(forward);
    Ok(Some((points, [backward_end, forward_end])))
}

/// The curve from `first` along its tangent until it ends: the points after `first`, in
/// order, and why it ended.
fn trace_one_way<P: Problem>(
    setting: &Setting<'_>,
    problem: &P,
    crossings: &mut [SeedCrossing],
    start: usize,
    first: Traced<P::State>,
) -> Result<TracedCurve<P::State, CurveEnd>, ModelError> {
    let max_step = setting.max_step();
    let mut h = max_step;
    let mut current = first;
    let mut bend: Option<[f64; 2]> = None;
    let mut points = Vec::new();
    let mut residual = |a: f64, b: f64, need: Need| problem.residual(a, b, need);
    for _ in 0..STEPS_PER_POINT * setting.request.points.max(2) {
        if h < MIN_STEP {
            return Ok((points, CurveEnd::Lost));
        }
        problem.settle(&current.state);
        // The predictor along the tangent, bent by the curvature of the last step
        // (`x + h t + ½ h² dt/ds`): its error is then of third order in the step, so that one
        // Newton iteration usually reaches the curve.
        let [ka, kb] = bend.unwrap_or([0.0; 2]);
        let guess = [
            current.p.a + h * current.p.t[0] + 0.5 * h * h * ka,
            current.p.b + h * current.p.t[1] + 0.5 * h * h * kb,
        ];
        let corrected =
            arclength::correct_on_line(&mut residual, guess, current.p.t, current.p.t, CORRECTOR);
        let (next, iterations) = match corrected {
            Ok(ok) => ok,
            Err(_) => {
                h *= 0.5;
                continue;
            }
        };
        let (found, state) = problem.last();
        let turn = current.p.turn_cosine(&next).acos();
        if iterations > MAX_ITERATIONS || turn > MAX_TURN || hides_turns(&current.p, &next) {
            h *= 0.5;
            continue;
        }
        let next = Traced {
            p: next,
            found,
            state,
        };
        // Events inside the step, each located on the curve: leaving the range of the
        // parameter or the wind grid (the curve ends there), passing a seed value (the
        // seed's crossing is claimed, or the curve has closed), and a change of whether the
        // curve is a change of stability (the cut between two stretches).
        let mut events: Vec<(Traced<P::State>, Event)> = Vec::new();
        let mut failed = false;
        if let Some((what, measure, target)) = boundary_crossed(setting, &current, &next) {
            let line = match what {
                Event::Leaves(CurveEnd::Range) => Some((0, target)),
                _ => problem.b_of_wind(target).map(|b| (1, b)),
            };
            let located = match line {
                Some((coordinate, at)) => locate_on_line(problem, &current, &next, coordinate, at),
                None => locate(problem, &current, h, |t| measure(t) - target),
            };
            match located {
                Ok(p) => events.push((p, what)),
                Err(_) => failed = true,
            }
        }
        for (k, &value) in setting.seed_values.iter().enumerate() {
            let target = setting.a_of(value);
            if !strictly_after(current.p.a, next.p.a, target) {
                continue;
            }
            match locate_on_line(problem, &current, &next, 0, target) {
                Ok(p) => events.push((p, Event::Seed(k))),
                Err(_) => failed = true,
            }
        }
        if (current.p.t[0] > 0.0) != (next.p.t[0] > 0.0) && current.p.t[0] != 0.0 {
            // A turn of the curve in the parameter: where a loss and a regain meet, the
            // largest or smallest value at which the cable gallops.
            match locate(problem, &current, h, |t| t.p.t[0]) {
                Ok(p) => events.push((p, Event::Turn)),
                Err(_) => failed = true,
            }
        }
        if (current.found.margin < 0.0) != (next.found.margin < 0.0) {
            match locate(problem, &current, h, |t| t.found.margin) {
                Ok(p) => events.push((p, Event::Cut)),
                Err(_) => failed = true,
            }
        }
        if failed {
            h *= 0.5;
            continue;
        }
        let along = |t: &Traced<P::State>| (t.p.a - current.p.a).hypot(t.p.b - current.p.b);
        events.sort_by(|x, y| along(&x.0).total_cmp(&along(&y.0)));
        for (point, event) in events {
            match event {
                Event::Leaves(end) => {
                    // A curve that starts on a boundary and heads out of it ends at once: its
                    // exit, located to round-off of its start, is its start (a point within
                    // the smallest step of the last one is that point).
                    if along(&point) > MIN_STEP {
                        points.push(point);
                    }
                    // The ends of the range are seed values: the crossing there is this one.
                    for (k, &value) in setting.seed_values.iter().enumerate() {
                        if end == CurveEnd::Range && setting.a_of(value) == point.p.a.round() {
                            claim(crossings, start, k, &point);
                        }
                    }
                    return Ok((points, end));
                }
                Event::Seed(k) => {
                    if claim(crossings, start, k, &point) {
                        return Ok((points, CurveEnd::Closed));
                    }
                    points.push(point);
                }
                Event::Cut => {
                    let mut cut = point;
                    cut.found.margin = 0.0;
                    points.push(cut);
                }
                Event::Turn => points.push(point),
            }
        }
        points.push(next);
        let length = current.p.distance(&next.p);
        bend = (length > 0.0).then(|| {
            [
                (next.p.t[0] - current.p.t[0]) / length,
                (next.p.t[1] - current.p.t[1]) / length,
            ]
        });
        current = next;
        if iterations <= 3 {
            h = (h * 1.5).min(max_step);
        }
    }
    Ok((points, CurveEnd::Lost))
}

/// Something that happens inside a step.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Event {
    /// The curve leaves the range of the parameter or the wind grid.
    Leaves(CurveEnd),
    /// The curve passes seed value `k`.
    Seed(usize),
    /// Another eigenvalue changes stability on the curve.
    Cut,
    /// The curve turns back in the parameter.
    Turn,
}

/// A function of a traced point.
type Measure<S> = fn(&Traced<S>) -> f64;

/// The first boundary the step from `current` to `next` leaves by, if any: the event, the
/// measure and its value on the boundary (`a = 0`, `a = 1`, `U = U_lo`, `U = U_hi`).
fn boundary_crossed<S>(
    setting: &Setting<'_>,
    current: &Traced<S>,
    next: &Traced<S>,
) -> Option<(Event, Measure<S>, f64)> {
    let a: Measure<S> = |t| t.p.a;
    let wind: Measure<S> = |t| t.found.point.wind;
    let (lo, hi) = setting.winds;
    let candidates = [
        (CurveEnd::Range, a, 0.0, true),
        (CurveEnd::Range, a, 1.0, false),
        (CurveEnd::Winds, wind, lo, true),
        (CurveEnd::Winds, wind, hi, false),
    ];
    let mut first: Option<(Event, Measure<S>, f64, f64)> = None;
    for (end, measure, target, lower) in candidates {
        let (x0, x1) = (measure(current) - target, measure(next) - target);
        let outside = if lower { x1 < 0.0 } else { x1 > 0.0 };
        if !outside || x0 == x1 {
            continue;
        }
        let fraction = x0 / (x0 - x1);
        if first.is_none_or(|f| fraction < f.3) {
            first = Some((Event::Leaves(end), measure, target, fraction));
        }
    }
    first.map(|(e, m, t, _)| (e, m, t))
}

/// True when `target` lies after `from` up to and including `to` (in either direction).
fn strictly_after(from: f64, to: f64, target: f64) -> bool {
    if to > from {
        target > from && target <= to
    } else {
        target < from && target >= to
    }
}

/// The point of the step of length `h` from `current` where `measure` vanishes, located on
/// the curve ([`arclength::root_along_step`]) and evaluated there.
fn locate<P: Problem>(
    problem: &P,
    current: &Traced<P::State>,
    h: f64,
    measure: impl Fn(&Traced<P::State>) -> f64,
) -> Result<Traced<P::State>, StepFailure<ModelError>> {
    problem.settle(&current.state);
    let mut residual = |a: f64, b: f64, need: Need| problem.residual(a, b, need);
    let traced = |p: ArcPoint| {
        let (found, state) = problem.last();
        Traced { p, found, state }
    };
    let p = arclength::root_along_step(
        &mut residual,
        &current.p,
        measure(current),
        h,
        CORRECTOR,
        |p| measure(&traced(*p)),
        f64::INFINITY,
    )?;
    problem
        .residual(p.a, p.b, Need::Value)
        .map_err(StepFailure::Failed)?;
    Ok(traced(p))
}

/// The point of the curve between `current` and `next` where coordinate `coordinate` (0:
/// `a`, 1: `b`) is `target` ([`arclength::correct_on_line`] from the chord), evaluated there.
fn locate_on_line<P: Problem>(
    problem: &P,
    current: &Traced<P::State>,
    next: &Traced<P::State>,
    coordinate: usize,
    target: f64,
) -> Result<Traced<P::State>, StepFailure<ModelError>> {
    let (x0, x1) = if coordinate == 0 {
        ([current.p.a, current.p.b], [next.p.a, next.p.b])
    } else {
        ([current.p.b, current.p.a], [next.p.b, next.p.a])
    };
    let fraction = if x1[0] != x0[0] {
        (target - x0[0]) / (x1[0] - x0[0])
    } else {
        0.0
    };
    let other = x0[1] + fraction * (x1[1] - x0[1]);
    let (guess, normal) = if coordinate == 0 {
        ([target, other], [1.0, 0.0])
    } else {
        ([other, target], [0.0, 1.0])
    };
    problem.settle(&current.state);
    let mut residual = |a: f64, b: f64, need: Need| problem.residual(a, b, need);
    let (p, _) = arclength::correct_on_line(&mut residual, guess, normal, current.p.t, CORRECTOR)?;
    let (found, state) = problem.last();
    Ok(Traced { p, found, state })
}

/// Claims the crossing of seed `k` that `point` is (same bifurcation, same wind); true when
/// that crossing is the curve's own start (the curve has closed).
fn claim<S>(crossings: &mut [SeedCrossing], start: usize, k: usize, point: &Traced<S>) -> bool {
    let bifurcation = crossings[start].bifurcation;
    let wind = point.found.point.wind;
    for (i, c) in crossings.iter_mut().enumerate() {
        if c.seed == k
            && c.bifurcation == bifurcation
            && (c.wind - wind).abs() <= SAME_CROSSING * wind.abs().max(1.0)
        {
            if i == start {
                return true;
            }
            c.claimed = true;
        }
    }
    false
}

/// The stretches of a traced curve where it is a change of stability (margin ≤ 0: a cut,
/// with margin 0, ends one stretch or begins the next), each a [`Curve`]; a stretch ends
/// as the traced curve does on that side, or [`CurveEnd::Masked`] at a cut.
fn stretches<S>(bifurcation: Bifurcation, points: &[Traced<S>], ends: [CurveEnd; 2]) -> Vec<Curve> {
    let mut curves = Vec::new();
    let mut i = 0;
    while i < points.len() {
        if points[i].found.margin > 0.0 {
            i += 1;
            continue;
        }
        let first = i;
        while i < points.len() && points[i].found.margin <= 0.0 {
            i += 1;
        }
        curves.push(Curve {
            bifurcation,
            points: points[first..i].iter().map(|t| t.found.point).collect(),
            ends: [
                if first == 0 {
                    ends[0]
                } else {
                    CurveEnd::Masked
                },
                if i == points.len() {
                    ends[1]
                } else {
                    CurveEnd::Masked
                },
            ],
        });
    }
    curves
}
