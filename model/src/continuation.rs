//! The equilibrium path `phi(U)` (docs/model.md §3.1, paper §5): continuation from `phi = 0`, `U = 0`,
//! with pseudo-arclength steps in `(phi, U)` that go round folds and report every equilibrium
//! of the connected path at a given `U`.
//!
//! # Method
//! The path is traced in the scaled plane `(a, b) = (phi / 1 rad, U / U_s)`, `U_s = max(U_max,
//! 1 m/s)` with `U_max` the largest requested wind, on the residual `G = F / (m g)` of
//! [`crate::state::swing_residual_and_slopes`] (dimensionless). Each step predicts along the
//! unit tangent `t ⟂ ∇G`, oriented to continue the previous one, and corrects by Newton's
//! method on `G = 0`, `t · (x − x_pred) = 0` with the analytic Jacobian. A step is accepted
//! only when the corrector converges in a few iterations and the tangent turns by less than
//! [`MAX_TURN`]; otherwise it is halved. Where the `U`-component of the tangent changes sign
//! (a fold, `F = F_phi = 0`) or the `phi`-component does (`F = F_U = 0`), the turning point is
//! located by regula falsi on the step length and inserted as a path point, so every segment
//! between consecutive points is monotone in both `phi` and `U`.
//!
//! Requested winds are then landed on exactly: a wind strictly inside a segment's `U`-range is
//! the root of `F(phi, U_req)` with `phi` bracketed by the segment's end points (Newton with a
//! bisection safeguard), a wind equal to a path point's `U` is that point (polished). A wind
//! met by several segments, after folds, gets one equilibrium per segment, in path order.
//!
//! A property of `F` that the tests use and that makes the landing bracket sound: on the path
//! `q (c_d cos phi + c_l sin phi) = −m g sin phi`, so `F_U = −2 m g sin phi / U`, which
//! vanishes only at `phi = 0`. Unless `c_d(theta0) = 0`, `phi` is therefore strictly monotone
//! along the path, which is the graph `U(phi)` of `F = 0` solved for `U²`; each segment then
//! holds exactly one root of `F(·, U_req)` in its `phi`-range. Swing turning points are still
//! handled, for sections with no drag at no wind.
//!
//! # Stopping rule and its limit
//! The trace stops at the first accepted point with `U > U_stop = U_max + max(U_max/4, 2 m/s)`
//! whose tangent heads firmly to larger `U` (`t_U > 1/√2` in the scaled plane), or where the
//! swing reaches 90° beyond `U_max`, or where a tabulated section ends beyond `U_max`, or, as
//! a last guard, at `U > 4 U_max + 20 m/s`. A fold *beyond* the stopping point that bends the
//! path back below `U_max` is not seen: it would need the path, after climbing at least
//! `max(U_max/4, 2 m/s)` past `U_max` while heading mostly to larger `U`, to turn back over
//! that whole excursion. A swing of 90° or more at `U ≤ U_max` is
//! [`StateError::SwingTooLarge`], at the wind where the path reaches it.

use crate::arclength::{self, ArcPoint, Corrector, StepFailure, hides_turns};
use crate::case::Case;
use crate::extrapolate::Followed;
use crate::section::SectionJet;
use crate::solve::{self, Tolerance};
use crate::state::{
    StateError, check_wind, in_plane_load, swing_residual_and_jet, swing_residual_and_slopes,
    wind_of_swing,
};
use std::f64::consts::FRAC_PI_2;

/// The largest turn of the unit tangent accepted in one step (rad, in the scaled plane).
pub const MAX_TURN: f64 = 0.2;

/// Scale of `phi` in the scaled plane (rad).
const PHI_SCALE: f64 = 1.0;
/// First step length in the scaled plane.
const FIRST_STEP: f64 = 0.02;
/// Largest step length in the scaled plane.
const MAX_STEP: f64 = 0.1;
/// Smallest step length before the trace gives up.
const MIN_STEP: f64 = 1e-10;
/// Most steps (accepted or not) of one trace.
const MAX_STEPS: usize = 200_000;

/// Every equilibrium of the path at one wind speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibria {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing angles `phi` (rad) of the path at this wind, in the order the path reaches them
    /// from `U = 0`; the first is the one a slowly rising wind reaches.
    pub phi: Vec<f64>,
}

/// What a point of the traced path is (docs/model.md §3.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointKind {
    /// An ordinary accepted step.
    Regular,
    /// A fold: `F = F_phi = 0`, where the path turns back in `U`.
    Fold,
    /// A turning point in `phi`: `F = F_U = 0`, where the path turns back in `phi`.
    SwingTurn,
    /// The end of the path at the model's limit ([`ModelLimit`]): the swing at 90° or the
    /// in-plane load at 0. Not an equilibrium of the model; winds below it are.
    Limit,
}

/// One point of the equilibrium path (docs/model.md §3.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Swing `phi` (rad).
    pub phi: f64,
    /// Wind speed `U` (m/s).
    pub wind: f64,
    /// Unit tangent `(dphi/ds, dU/ds)` in the scaled plane (`phi` in rad, `U` in units of
    /// the trace's wind scale), oriented along the path.
    pub tangent: [f64; 2],
    /// Regular point, fold or swing turning point.
    pub kind: PointKind,
}

/// Why the path leaves the model (docs/model.md §3.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LimitReason {
    /// `|phi|` reaches 90°: the wind lays the cable plane flat.
    Swing,
    /// The in-plane load `p` reaches 0: the cable no longer hangs.
    Load,
}

impl LimitReason {
    /// Its name in reports: `swing` or `load`.
    pub fn name(self) -> &'static str {
        match self {
            LimitReason::Swing => "swing",
            LimitReason::Load => "load",
        }
    }
}

/// Where the equilibrium path leaves the model (docs/model.md §3.1): the wind and swing of the
/// limit point, each located by the limit's own equation (`|phi| = 90°` solved for `U` on
/// `F = 0`, or `p = 0` on the path).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelLimit {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing (rad).
    pub phi: f64,
    /// Why the model ends there.
    pub reason: LimitReason,
}

/// Why a trace ended (see the module's stopping rule).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathEnd {
    /// Past `U_stop` and heading to larger `U`.
    BeyondWinds,
    /// The path left the model; its last point is the limit.
    Limit(ModelLimit),
    /// The section could not be evaluated beyond this wind (m/s), beyond the largest
    /// requested wind (a table's end).
    SectionLimit(f64),
    /// The last-guard wind `4 U_max + 20 m/s` was passed.
    WindGuard,
}

/// The connected equilibrium path from `(phi, U) = (0, 0)` (docs/model.md §3.1).
#[derive(Debug, Clone, PartialEq)]
pub struct EquilibriumPath {
    /// Points in path order; `points[0]` is `(0, 0)`.
    pub points: Vec<PathPoint>,
    /// Wind scale `U_s` of the scaled plane (m/s).
    pub wind_scale: f64,
    /// Why the trace ended.
    pub end: PathEnd,
}

/// A stretch of the path over which `U` is monotone: from its start (or a fold) to the next
/// fold (or its end), in path order (docs/model.md §3.1, §7). The analyses follow the path
/// leg by leg, so that every equilibrium the path reaches is analysed once, in path order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Leg {
    /// Index of its first point in [`EquilibriumPath::points`].
    pub first: usize,
    /// Index of its last point (a fold, the model's limit, or the end of the trace).
    pub last: usize,
    /// True when `U` increases along the leg (in path order).
    pub rising: bool,
    /// True when its equilibria are statically stable (`F_phi > 0`): the first leg, and
    /// every second one after it, since `F_phi` changes sign at each fold.
    pub statically_stable: bool,
}

impl Leg {
    /// The leg's smallest and largest wind (m/s).
    pub fn wind_range(&self, path: &EquilibriumPath) -> (f64, f64) {
        let (a, b) = (path.points[self.first].wind, path.points[self.last].wind);
        (a.min(b), a.max(b))
    }
}

impl EquilibriumPath {
    /// Whether `U` strictly increases along `leg` of the path, point after point (then the
    /// swing is a smooth function of `U` along it, to be extrapolated from landing to landing).
    pub(crate) fn rises_along(&self, leg: &Leg) -> bool {
        leg.rising
            && self.points[leg.first..=leg.last]
                .windows(2)
                .all(|p| p[0].wind < p[1].wind)
    }

    /// The legs of the path, in path order: split at every fold.
    pub fn legs(&self) -> Vec<Leg> {
        let mut legs = Vec::new();
        let mut first = 0;
        let mut statically_stable = true;
        for (i, p) in self.points.iter().enumerate().skip(1) {
            let end = i + 1 == self.points.len();
            if p.kind == PointKind::Fold || end {
                legs.push(Leg {
                    first,
                    last: i,
                    rising: p.wind >= self.points[first].wind,
                    statically_stable,
                });
                first = i;
                statically_stable = !statically_stable;
            }
        }
        legs
    }

    /// Where the path leaves the model, if the trace ended there.
    pub fn limit(&self) -> Option<ModelLimit> {
        match self.end {
            PathEnd::Limit(limit) => Some(limit),
            _ => None,
        }
    }

    /// The folds of the path (`F = F_phi = 0`), in path order.
    pub fn folds(&self) -> Vec<PathPoint> {
        self.points
            .iter()
            .copied()
            .filter(|p| p.kind == PointKind::Fold)
            .collect()
    }
}

/// The equilibria of the path at each wind speed of `winds` (each finite and ≥ 0, else
/// [`StateError::BadWind`]; any order, returned in the order given) (docs/model.md §3.1). See the
/// module documentation for the method and the stopping rule.
pub fn follow(case: &Case, winds: &[f64]) -> Result<Vec<Equilibria>, StateError> {
    for &w in winds {
        check_wind(w)?;
    }
    let Some(max_wind) = winds.iter().copied().reduce(f64::max) else {
        return Ok(Vec::new());
    };
    let path = trace_path(case, max_wind)?;
    follow_on(case, &path, winds)
}

/// The equilibria at each wind of `winds` (m/s, each finite and ≥ 0, any order, returned in
/// the order given) on an already traced `path` of `case` (docs/model.md §3.1), landed exactly as
/// [`follow`] lands them: the warm-start entry point for callers that trace the path once
/// and then ask for winds off their grid. Winds beyond the traced range get no equilibria.
pub fn follow_on(
    case: &Case,
    path: &EquilibriumPath,
    winds: &[f64],
) -> Result<Vec<Equilibria>, StateError> {
    for &w in winds {
        check_wind(w)?;
    }
    let mut order: Vec<usize> = (0..winds.len()).collect();
    order.sort_by(|&i, &j| winds[i].total_cmp(&winds[j]));
    let sorted: Vec<f64> = order.iter().map(|&i| winds[i]).collect();
    let mut found: Vec<Vec<Landed>> = vec![Vec::new(); winds.len()];
    for (i, point) in path.points.iter().enumerate() {
        if point.kind != PointKind::Limit {
            for k in winds_equal(&sorted, point.wind) {
                found[k].push(Landed::polished(case, point.wind, point.phi));
            }
        }
        if let Some(next) = path.points.get(i + 1) {
            land_all_on_segment(case, &sorted, point, next, &mut found, None)?;
        }
    }
    let mut out: Vec<Equilibria> = winds
        .iter()
        .map(|&wind| Equilibria {
            wind,
            phi: Vec::new(),
        })
        .collect();
    for (k, landed) in found.into_iter().enumerate() {
        out[order[k]].phi = landed.iter().map(|l| l.phi).collect();
    }
    Ok(out)
}

/// The first equilibrium (in path order) of the traced `path` of `case` at `wind` (m/s): the
/// one a slowly rising wind reaches (docs/model.md §3.1), the first entry [`follow_on`] would give, found
/// by landing only on the first segment (or point) of the path that holds `wind`. `None` when
/// the traced path never reaches `wind`.
pub fn first_equilibrium_on(
    case: &Case,
    path: &EquilibriumPath,
    wind: f64,
) -> Result<Option<f64>, StateError> {
    let wind = check_wind(wind)?;
    for (i, point) in path.points.iter().enumerate() {
        if point.wind == wind && point.kind != PointKind::Limit {
            return Ok(Some(polish(case, wind, point.phi)));
        }
        if let Some(next) = path.points.get(i + 1) {
            let (lo, hi) = if point.wind <= next.wind {
                (point.wind, next.wind)
            } else {
                (next.wind, point.wind)
            };
            if wind > lo && wind < hi {
                return land(case, wind, point, next).map(Some);
            }
        }
    }
    Ok(None)
}

/// Lands every sorted wind strictly inside the `U`-range of the segment `point`–`next`, in
/// increasing wind, pushing each swing to `found[k]`. The segment is monotone in `phi` and `U`,
/// so each landed equilibrium replaces the segment's lower-wind end for the next wind: a
/// tighter bracket and a closer chord guess (the warm start of a sweep's grid). Where
/// `landed` is given (a leg along which `U` rises), the guess is its extrapolation instead,
/// and each swing is added to it.
fn land_all_on_segment(
    case: &Case,
    sorted: &[f64],
    point: &PathPoint,
    next: &PathPoint,
    found: &mut [Vec<Landed>],
    mut landed: Option<&mut LandedSwings>,
) -> Result<(), StateError> {
    let (mut low_end, high_end) = if point.wind <= next.wind {
        (*point, *next)
    } else {
        (*next, *point)
    };
    for k in winds_strictly_between(sorted, point.wind, next.wind) {
        let guess = landed.as_deref().and_then(LandedSwings::guess);
        let landing = land_from(case, sorted[k], &low_end, &high_end, guess)?;
        let phi = landing.phi;
        if let Some(landed) = landed.as_deref_mut() {
            landed.push(phi);
        }
        found[k].push(landing);
        low_end = PathPoint {
            phi,
            wind: sorted[k],
            ..low_end
        };
    }
    Ok(())
}

/// The swing (rad) on `leg` of the traced `path` at `wind` (m/s), or `None` when the leg
/// does not reach `wind` (the model's limit point itself is not an equilibrium).
pub fn land_on_leg(
    case: &Case,
    path: &EquilibriumPath,
    leg: &Leg,
    wind: f64,
) -> Result<Option<f64>, StateError> {
    let wind = check_wind(wind)?;
    for i in leg.first..=leg.last {
        let point = &path.points[i];
        if point.wind == wind && point.kind != PointKind::Limit {
            return Ok(Some(polish(case, wind, point.phi)));
        }
        if i < leg.last {
            let next = &path.points[i + 1];
            let (lo, hi) = (point.wind.min(next.wind), point.wind.max(next.wind));
            if wind > lo && wind < hi {
                return land(case, wind, point, next).map(Some);
            }
        }
    }
    Ok(None)
}

/// Every wind of `sorted` (m/s, increasing) that `leg` of `path` reaches, with its swing
/// (rad), in increasing wind; each landing warm-starts from the previous one on the same
/// segment of the path.
pub fn land_winds_on_leg(
    case: &Case,
    path: &EquilibriumPath,
    leg: &Leg,
    sorted: &[f64],
) -> Result<Vec<(f64, f64)>, StateError> {
    let landed = landings_on_leg(case, path, leg, sorted)?;
    Ok(landed.into_iter().map(|(wind, l)| (wind, l.phi)).collect())
}

/// [`land_winds_on_leg`], each swing with the section's jet from its landing
/// ([`Landed`]).
pub(crate) fn landings_on_leg(
    case: &Case,
    path: &EquilibriumPath,
    leg: &Leg,
    sorted: &[f64],
) -> Result<Vec<(f64, Landed)>, StateError> {
    let mut found: Vec<Vec<Landed>> = vec![Vec::new(); sorted.len()];
    let mut landed = path.rises_along(leg).then(LandedSwings::default);
    for i in leg.first..=leg.last {
        let point = &path.points[i];
        if point.kind != PointKind::Limit {
            for k in winds_equal(sorted, point.wind) {
                if found[k].is_empty() {
                    let polished = Landed::polished(case, point.wind, point.phi);
                    if let Some(landed) = landed.as_mut() {
                        landed.push(polished.phi);
                    }
                    found[k].push(polished);
                }
            }
        }
        if i < leg.last {
            let next = &path.points[i + 1];
            land_all_on_segment(case, sorted, point, next, &mut found, landed.as_mut())?;
        }
    }
    Ok(sorted
        .iter()
        .zip(found)
        .filter_map(|(&wind, landed)| landed.first().map(|&landed| (wind, landed)))
        .collect())
}

/// The equilibria of the path at one wind speed (docs/model.md §3.1); see [`follow`].
pub fn equilibria_at(case: &Case, wind: f64) -> Result<Equilibria, StateError> {
    follow(case, &[wind]).map(|mut v| v.remove(0))
}

/// Indices of the sorted winds equal to `wind`.
pub(crate) fn winds_equal(sorted: &[f64], wind: f64) -> std::ops::Range<usize> {
    sorted.partition_point(|&w| w < wind)..sorted.partition_point(|&w| w <= wind)
}

/// Indices of the sorted winds strictly between `a` and `b` (either order).
pub(crate) fn winds_strictly_between(sorted: &[f64], a: f64, b: f64) -> std::ops::Range<usize> {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    sorted.partition_point(|&w| w <= lo)..sorted.partition_point(|&w| w < hi)
}

/// A point of the scaled plane with its residual data.
/// A point of the trace: `(a, b) = (phi / PHI_SCALE, U / U_s)` with its unit tangent.
type Scaled = ArcPoint;

/// The tracer: the case, its scales and the requested range.
struct Tracer<'a> {
    case: &'a Case,
    wind_scale: f64,
    weight: f64,
}

/// The corrector of the trace: converged to round-off within 12 iterations.
const CORRECTOR: Corrector = Corrector {
    max_iterations: 12,
    step_tolerance: 1e-15,
    predict_last_update: false,
};

impl Tracer<'_> {
    /// `(G, G_a, G_b)` at a scaled point.
    fn residual(&self, a: f64, b: f64) -> Result<[f64; 3], StateError> {
        let r = swing_residual_and_slopes(self.case, b * self.wind_scale, a * PHI_SCALE)?;
        Ok([
            r.value / self.weight,
            r.d_phi * PHI_SCALE / self.weight,
            r.d_wind * self.wind_scale / self.weight,
        ])
    }

    /// Pseudo-arclength step of length `h` from `from` ([`arclength::correct`]).
    fn correct(&self, from: &Scaled, h: f64) -> Result<(Scaled, usize), StepFailure<StateError>> {
        arclength::correct(&mut |a, b, _| self.residual(a, b), from, h, CORRECTOR)
    }

    /// The point of the step of length `h` from `from` at which `value` vanishes
    /// ([`arclength::root_along_step`]).
    fn root_along_step(
        &self,
        from: &Scaled,
        h: f64,
        value: impl Fn(&Scaled) -> f64,
        value_tolerance: f64,
    ) -> Result<Scaled, StepFailure<StateError>> {
        arclength::root_along_step(
            &mut |a, b, _| self.residual(a, b),
            from,
            value(from),
            h,
            CORRECTOR,
            &value,
            value_tolerance,
        )
    }

    /// The point of the step of length `h` from `from` at which tangent component
    /// `component` (0: `phi`, 1: `U`) vanishes: a fold or a swing turning point.
    fn locate_turn(
        &self,
        from: &Scaled,
        h: f64,
        component: usize,
    ) -> Result<Scaled, StepFailure<StateError>> {
        self.root_along_step(from, h, |p| p.t[component], 1e-14)
    }

    /// The model's limit within the accepted step from `from` to `to` (of length `h`), if
    /// the path leaves the model there (docs/model.md §3.1): the swing reaching `±90°`, at the
    /// wind given by `F(±90°, U) = 0` ([`crate::state::wind_of_swing`]; by the root of
    /// `|phi| − 90°` along the step where that has no solution), or the in-plane load reaching
    /// 0, at the root of `p` along the step.
    fn limit_within(
        &self,
        from: &Scaled,
        to: &Scaled,
        h: f64,
    ) -> Result<Option<ModelLimit>, StateError> {
        let failure = |wind: f64| {
            move |f: StepFailure<StateError>| match f {
                StepFailure::Failed(e) => e,
                StepFailure::NoConvergence => StateError::NoConvergence {
                    wind,
                    what: "location of the model's limit on the equilibrium path",
                },
            }
        };
        let from_wind = from.b * self.wind_scale;
        if (to.a * PHI_SCALE).abs() >= FRAC_PI_2 {
            let phi = FRAC_PI_2.copysign(to.a);
            let to_wind = to.b * self.wind_scale;
            let slack = 1e-9 * (1.0 + from_wind.abs().max(to_wind.abs()));
            let on_step = |w: &f64| {
                *w >= from_wind.min(to_wind) - slack && *w <= from_wind.max(to_wind) + slack
            };
            let explicit = wind_of_swing(self.case, phi)
                .map_err(|error| StateError::Section {
                    wind: to_wind,
                    error,
                })?
                .filter(on_step);
            let wind = match explicit {
                Some(wind) => wind,
                None => {
                    let p = self
                        .root_along_step(
                            from,
                            h,
                            |p| (p.a * PHI_SCALE).abs() - FRAC_PI_2,
                            f64::INFINITY,
                        )
                        .map_err(failure(from_wind))?;
                    p.b * self.wind_scale
                }
            };
            return Ok(Some(ModelLimit {
                wind,
                phi,
                reason: LimitReason::Swing,
            }));
        }
        let load_at = |p: &Scaled| in_plane_load(self.case, p.b * self.wind_scale, p.a * PHI_SCALE);
        if load_at(to)? <= 0.0 {
            let p = self
                .root_along_step(from, h, |p| load_at(p).unwrap_or(f64::NAN), f64::INFINITY)
                .map_err(failure(from_wind))?;
            return Ok(Some(ModelLimit {
                wind: p.b * self.wind_scale,
                phi: p.a * PHI_SCALE,
                reason: LimitReason::Load,
            }));
        }
        Ok(None)
    }

    /// The scaled point as a [`PathPoint`].
    fn point(&self, p: &Scaled, kind: PointKind) -> PathPoint {
        PathPoint {
            phi: p.a * PHI_SCALE,
            wind: p.b * self.wind_scale,
            tangent: p.t,
            kind,
        }
    }
}

/// The last-guard wind of the trace (m/s): `4 U_max + 20 m/s`.
fn guard_wind(max_wind: f64) -> f64 {
    4.0 * max_wind + 20.0
}

/// The wind past which the trace may stop (m/s): `U_max + max(U_max/4, 2 m/s)`.
fn stop_wind(max_wind: f64) -> f64 {
    max_wind + (0.25 * max_wind).max(2.0)
}

/// Traces the connected equilibrium path from `(0, 0)` until the stopping rule of the module
/// documentation, for requested winds up to `max_wind` (m/s) (docs/model.md §3.1).
pub fn trace_path(case: &Case, max_wind: f64) -> Result<EquilibriumPath, StateError> {
    let max_wind = check_wind(max_wind)?;
    let tracer = Tracer {
        case,
        wind_scale: max_wind.max(1.0),
        weight: case.cable.mass * case.air.gravity,
    };
    let mut current = Scaled {
        a: 0.0,
        b: 0.0,
        t: [0.0, 1.0],
    };
    let mut points = vec![tracer.point(&current, PointKind::Regular)];
    let mut h = FIRST_STEP;
    let mut last_failure: Option<StateError> = None;
    for _ in 0..MAX_STEPS {
        let wind = current.b * tracer.wind_scale;
        if wind > stop_wind(max_wind) && current.t[1] > std::f64::consts::FRAC_1_SQRT_2 {
            return Ok(finish(&tracer, points, PathEnd::BeyondWinds));
        }
        if wind > guard_wind(max_wind) {
            return Ok(finish(&tracer, points, PathEnd::WindGuard));
        }
        if h < MIN_STEP {
            return match last_failure {
                Some(_) if wind > max_wind => {
                    Ok(finish(&tracer, points, PathEnd::SectionLimit(wind)))
                }
                Some(e) => Err(e),
                None => Err(StateError::NoConvergence {
                    wind,
                    what: "equilibrium-path continuation",
                }),
            };
        }
        let (next, iterations) = match tracer.correct(&current, h) {
            Ok(ok) => ok,
            Err(failure) => {
                if let StepFailure::Failed(e) = failure {
                    last_failure = Some(e);
                }
                h *= 0.5;
                continue;
            }
        };
        let turn = (current.t[0] * next.t[0] + current.t[1] * next.t[1]).clamp(-1.0, 1.0);
        if iterations > 6 || turn.acos() > MAX_TURN || hides_turns(&current, &next) {
            h *= 0.5;
            continue;
        }
        if let Some(limit) = tracer.limit_within(&current, &next, h)? {
            points.push(PathPoint {
                phi: limit.phi,
                wind: limit.wind,
                tangent: next.t,
                kind: PointKind::Limit,
            });
            return Ok(finish(&tracer, points, PathEnd::Limit(limit)));
        }
        let turns = match turning_points(&tracer, &current, &next, h) {
            Ok(turns) => turns,
            // A turning point the corrector cannot reach from this step's start: a shorter
            // step brings it closer.
            Err(_) if h > 2.0 * MIN_STEP => {
                h *= 0.5;
                continue;
            }
            Err(e) => return Err(e),
        };
        points.extend(turns);
        points.push(tracer.point(&next, PointKind::Regular));
        current = next;
        last_failure = None;
        if iterations <= 3 {
            h = (h * 1.6).min(MAX_STEP);
        }
    }
    Err(StateError::NoConvergence {
        wind: current.b * tracer.wind_scale,
        what: "equilibrium-path continuation (too many steps)",
    })
}

/// The folds and swing turning points inside an accepted step from `from` to `to` of length
/// `h`, in path order (at most one of each kind per step, which the turn limit ensures).
fn turning_points(
    tracer: &Tracer,
    from: &Scaled,
    to: &Scaled,
    h: f64,
) -> Result<Vec<PathPoint>, StateError> {
    let mut found = Vec::new();
    for (component, kind) in [(1, PointKind::Fold), (0, PointKind::SwingTurn)] {
        if (from.t[component] > 0.0) != (to.t[component] > 0.0) && from.t[component] != 0.0 {
            let p = tracer
                .locate_turn(from, h, component)
                .map_err(|failure| match failure {
                    StepFailure::Failed(e) => e,
                    StepFailure::NoConvergence => StateError::NoConvergence {
                        wind: from.b * tracer.wind_scale,
                        what: "location of a fold of the equilibrium path",
                    },
                })?;
            found.push((p, kind));
        }
    }
    let distance = |p: &Scaled| (p.a - from.a).hypot(p.b - from.b);
    found.sort_by(|(p, _), (q, _)| distance(p).total_cmp(&distance(q)));
    Ok(found
        .iter()
        .map(|(p, kind)| tracer.point(p, *kind))
        .collect())
}

/// The path with its end reason.
fn finish(tracer: &Tracer, points: Vec<PathPoint>, end: PathEnd) -> EquilibriumPath {
    EquilibriumPath {
        points,
        wind_scale: tracer.wind_scale,
        end,
    }
}

/// A path point's swing polished by Newton steps in `phi` at its own wind (rad); the point
/// as it was when a step is not finite or moves it by more than 1e-8 rad.
pub(crate) fn polish(case: &Case, wind: f64, phi: f64) -> f64 {
    let residual = |p: f64| {
        swing_residual_and_slopes(case, wind, p)
            .ok()
            .filter(|r| r.d_phi.abs() > 0.0)
            .map(|r| (r.value, r.d_phi))
    };
    match solve::newton(residual, phi, 3) {
        Some(polished) if (polished - phi).abs() <= 1e-8 => polished,
        _ => phi,
    }
}

/// The swings landed along a leg on which `U` rises, at consecutive winds of the grid: their
/// extrapolation is the guess of the next landing.
pub(crate) type LandedSwings = Followed<f64>;

/// Most Newton steps of a landing before the bracketed solver takes over (from the chord of a
/// segment Newton's method stops after two or three evaluations, from an extrapolated guess
/// after one).
const NEWTON_LANDING_STEPS: usize = 8;

/// The swing (rad) at wind `wind` (m/s) on the segment from `a` to `b` of the path, whose
/// `U`-range contains `wind` strictly: the root of `F(phi, wind)` bracketed by the segment's
/// swings, by Newton's method from the chord while it stays on the segment, else by the
/// safeguarded bracketed Newton method of [`crate::solve`]; see [`land_from`].
pub(crate) fn land(
    case: &Case,
    wind: f64,
    a: &PathPoint,
    b: &PathPoint,
) -> Result<f64, StateError> {
    land_from(case, wind, a, b, None).map(|landed| landed.phi)
}

/// A swing landed on a segment of the path ([`land_from`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Landed {
    /// The swing (rad).
    pub(crate) phi: f64,
    /// The section's jet at Newton's last evaluation, a step of about `1e-9` rad before `phi`
    /// (where Newton's method found it and the section has one): the values at `phi` follow
    /// from it ([`crate::section::Section::at_gamma_near`]).
    pub(crate) jet: Option<SectionJet>,
}

impl Landed {
    /// The swing of a point of the path at `wind`, polished ([`polish`]), without a jet.
    fn polished(case: &Case, wind: f64, phi: f64) -> Self {
        Landed {
            phi: polish(case, wind, phi),
            jet: None,
        }
    }
}

/// [`land`] with Newton's method from `guess` instead of the chord where it lies on the
/// segment (an extrapolation of the swings landed before along the path). Newton's method also
/// stops by the curvature `d²F/dphi²` ([`solve::newton_within_curved`]), so that from a guess
/// within about `1e-9` rad it takes one evaluation of `F`.
pub(crate) fn land_from(
    case: &Case,
    wind: f64,
    a: &PathPoint,
    b: &PathPoint,
    guess: Option<f64>,
) -> Result<Landed, StateError> {
    let no_landing = || StateError::NoConvergence {
        wind,
        what: "landing on a requested wind between two points of the equilibrium path",
    };
    let (lo, hi) = if a.phi <= b.phi {
        (a.phi, b.phi)
    } else {
        (b.phi, a.phi)
    };
    let fraction = (wind - a.wind) / (b.wind - a.wind);
    let chord = a.phi + fraction * (b.phi - a.phi);
    let guess = guess.filter(|g| *g > lo && *g < hi).unwrap_or(chord);
    // The segment is monotone in `phi` and `U`, and `U²(phi)` is explicit (docs/model.md
    // §3.1), so `F(·, U)` has one root on it: Newton's method from the guess finds it in one
    // to three evaluations where it stays on the segment; the bracketed solver is the
    // fallback.
    let mut last_jet = None;
    let curved = |phi: f64| {
        let (r, jet) = swing_residual_and_jet(case, wind, phi).ok()?;
        last_jet = jet;
        Some((r.value, r.d_phi, r.d_phi_phi))
    };
    if let Some(phi) = solve::newton_within_curved(curved, guess, (lo, hi), NEWTON_LANDING_STEPS) {
        return Ok(Landed { phi, jet: last_jet });
    }
    let newton = |phi: f64| {
        swing_residual_and_slopes(case, wind, phi)
            .ok()
            .map(|r| (r.value, r.d_phi))
    };
    let bracketed = |phi| Landed { phi, jet: None };
    let residual = |phi: f64| -> Result<(f64, Option<f64>), Landing> {
        let r = swing_residual_and_slopes(case, wind, phi).map_err(Landing::State)?;
        Ok((r.value, Some(r.d_phi)))
    };
    match solve::root_in(residual, lo, hi, Some(chord), Tolerance::FULL) {
        Ok(phi) => Ok(bracketed(phi)),
        Err(Landing::State(e)) => Err(e),
        // Only when `wind` is within round-off of an end point's wind, whose swing then
        // carries the corrector's last-digit error: plain Newton from the chord, kept only if
        // it stays on the segment (widened by `1e-9 (1 + |phi|)` rad).
        Err(Landing::Solve(solve::SolveError::NotBracketed { .. })) => {
            let phi = solve::newton(newton, chord, 20).ok_or_else(no_landing)?;
            let slack = 1e-9 * (1.0 + phi.abs());
            (phi >= lo - slack && phi <= hi + slack)
                .then_some(bracketed(phi))
                .ok_or_else(no_landing)
        }
        Err(Landing::Solve(_)) => Err(no_landing()),
    }
}

/// Why a landing did not find its root: the state failed, or the solver did.
enum Landing {
    State(StateError),
    Solve(solve::SolveError),
}

impl From<solve::SolveError> for Landing {
    fn from(e: solve::SolveError) -> Self {
        Landing::Solve(e)
    }
}
