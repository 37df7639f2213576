//! The model along the equilibrium path: from a case and a wind speed to the reference state,
//! the Appendix B coefficients and the kernel inputs there ([`WindPoint`]), and the Galerkin
//! matrices at the grid winds on every leg of the path, assembled once ([`PathMatrices`]).

use crate::aero::{self, AeroCoefficients};
use crate::assembler::{Assembler, Matrices};
use crate::case::Case;
use crate::continuation::{
    self, EquilibriumPath, LandedSwings, Leg, LimitReason, ModelLimit, PathPoint, PointKind,
    land_on_leg,
};
use crate::error::ModelError;
use crate::extrapolate::Followed;
use crate::inputs::{Roots, kernel_inputs};
use crate::section::SectionJet;
use crate::sensitivity::{Direction, InputTangents};
use crate::stability::WindMatrices;
use crate::state::{self, ReferenceState, StateError};
use crate::trial::{InPlane, TrialSet};
use gallop_kernels::{KernelInputs, MAX_SYM_INDEX};

/// Everything the model knows at one equilibrium of the path.
#[derive(Debug, Clone, PartialEq)]
pub struct WindPoint {
    /// The reference state (docs/model.md §3).
    pub state: ReferenceState,
    /// Appendix B coefficients there (docs/model.md §4).
    pub aero: AeroCoefficients,
    /// The kernel inputs there (docs/model.md §5–6).
    pub inputs: KernelInputs,
}

/// A point of a leg to compute, as a leg's stream lands it: its wind (m/s), its swing (rad),
/// whether the wind is a grid wind (else a fold at the leg's end), and the section's jet
/// from its landing ([`continuation::Landed`]), if any.
type LandedWind = (f64, f64, bool, Option<SectionJet>);

/// The model at wind `wind` on the swing `phi` (an equilibrium of the path), with the Irvine
/// roots `roots` asks for.
pub fn point_on(
    case: &Case,
    wind: f64,
    phi: f64,
    roots: Roots<'_>,
) -> Result<WindPoint, ModelError> {
    point_on_near(case, wind, phi, roots, None)
}

/// [`point_on`], the section values at `phi` taken from `jet` (the section's jet at a swing
/// close by, where the landing on `phi` evaluated it last) where it reaches `phi`
/// ([`crate::section::Section::at_gamma_near`]).
fn point_on_near(
    case: &Case,
    wind: f64,
    phi: f64,
    roots: Roots<'_>,
    jet: Option<&SectionJet>,
) -> Result<WindPoint, ModelError> {
    // Both inlined here, so that the sine and cosine of the swing are computed once for both.
    let (state, values) = state::state_and_section_near(case, wind, phi, jet)?;
    let aero = aero::coefficients_from(&values, &case.air, &case.cable, wind, phi);
    let inputs = kernel_inputs(case, &state, &aero, roots)?;
    Ok(WindPoint {
        state,
        aero,
        inputs,
    })
}

/// The error for `wind` (m/s), which the traced `path` does not reach: beyond the model's
/// limit when the path ends there, else a failure of the trace.
fn unreached(path: &EquilibriumPath, wind: f64) -> StateError {
    match path.limit() {
        Some(limit) if wind >= limit.wind => StateError::BeyondModelLimit {
            wind,
            limit: limit.wind,
            what: match limit.reason {
                LimitReason::Swing => "the swing reaches 90°",
                LimitReason::Load => "the in-plane load reaches 0",
            },
        },
        _ => StateError::NoConvergence {
            wind,
            what: "equilibrium path",
        },
    }
}

/// The model at one wind speed, on the first equilibrium of the path from `U = 0` there (the
/// one a slowly rising wind meets; docs/model.md §3.1); a wind at or beyond the model's limit
/// is an error naming it.
pub fn at_wind(case: &Case, wind: f64) -> Result<WindPoint, ModelError> {
    let wind = state::check_wind(wind)?;
    let path = continuation::trace_path(case, wind)?;
    let phi = continuation::first_equilibrium_on(case, &path, wind)?
        .ok_or_else(|| unreached(&path, wind))?;
    point_on(case, wind, phi, Roots::all())
}

/// One leg of the path with the equilibria at the grid winds it reaches (and at its fold
/// ends), their kernel inputs and Galerkin matrices.
#[derive(Debug, Clone)]
pub struct LegGrid {
    /// The leg.
    pub leg: Leg,
    /// The equilibria, in increasing wind (whatever the leg's direction).
    pub points: Vec<WindPoint>,
    /// For each point, whether its wind is a grid wind (else it is a fold at the leg's end,
    /// added so that the analysis sees the spectrum there).
    pub on_grid: Vec<bool>,
    /// The matrices at each point.
    pub matrices: Vec<Matrices>,
}

impl LegGrid {
    /// The winds of the points (m/s), increasing.
    pub fn winds(&self) -> Vec<f64> {
        self.points.iter().map(|p| p.state.wind).collect()
    }

    /// The indices of the points in path order: increasing wind on a rising leg, decreasing
    /// on a falling one.
    pub fn path_order(&self) -> Box<dyn Iterator<Item = usize>> {
        let n = self.points.len();
        if self.leg.rising {
            Box::new(0..n)
        } else {
            Box::new((0..n).rev())
        }
    }
}

/// The Galerkin matrices along the equilibrium path of a case, for the stability analysis
/// (docs/model.md §7), built for speed: the path is traced once
/// ([`continuation::trace_path`] up to the grid's largest wind); on each leg
/// ([`EquilibriumPath::legs`]) the grid winds it reaches are landed, and their kernel inputs
/// (with the Irvine roots of the functions the assembler uses only, each warm-started from the
/// previous wind's, [`Roots`]) and matrices computed once. A wind off the grid (a refinement)
/// is landed on the leg asked for, its roots warm-started from the nearest point's.
pub struct PathMatrices<'a> {
    case: &'a Case,
    assembler: &'a dyn Assembler,
    path: EquilibriumPath,
    sym_used: Vec<u32>,
    legs: Vec<LegGrid>,
    limit: Option<ModelLimit>,
}

impl<'a> PathMatrices<'a> {
    /// The path of `case` at `winds` (m/s, increasing), assembled by `assembler`. Winds at or
    /// beyond the model's limit are left out ([`Self::limit`] says where it is).
    pub fn new(
        case: &'a Case,
        assembler: &'a dyn Assembler,
        winds: &[f64],
    ) -> Result<Self, ModelError> {
        for &wind in winds {
            state::check_wind(wind)?;
        }
        let (lowest, highest) = match (winds.first(), winds.last()) {
            (Some(&a), Some(&b)) => (a, b),
            _ => (0.0, 0.0),
        };
        let path = continuation::trace_path(case, highest)?;
        let sym_used = used_sym_indices(assembler.trial());
        let mut legs = Vec::new();
        for leg in path.legs() {
            legs.push(leg_grid(
                case,
                assembler,
                &path,
                leg,
                winds,
                (lowest, highest),
                &sym_used,
            )?);
        }
        let limit = path.limit().filter(|l| l.wind <= highest);
        Ok(Self {
            case,
            assembler,
            path,
            sym_used,
            legs,
            limit,
        })
    }

    /// The traced path.
    pub fn path(&self) -> &EquilibriumPath {
        &self.path
    }

    /// The legs, in path order, each with its points and matrices.
    pub fn legs(&self) -> &[LegGrid] {
        &self.legs
    }

    /// Where the path leaves the model within the grid's range, if it does.
    pub fn limit(&self) -> Option<ModelLimit> {
        self.limit
    }

    /// Every grid point with its matrices, in path order (a wind the path meets on several
    /// legs comes once per leg).
    pub fn grid(&self) -> impl Iterator<Item = (&WindPoint, &Matrices)> {
        self.legs.iter().flat_map(|lg| {
            lg.path_order()
                .filter(|&i| lg.on_grid[i])
                .map(move |i| (&lg.points[i], &lg.matrices[i]))
        })
    }

    /// The equilibrium on leg `leg` (an index of [`Self::legs`]) at `wind` (m/s): the stored
    /// point when it is one, else landed on the leg, its roots warm-started from the nearest
    /// stored point's.
    pub fn point_on_leg(&self, leg: usize, wind: f64) -> Result<WindPoint, ModelError> {
        let lg = self.leg(leg)?;
        match lg
            .points
            .binary_search_by(|p| p.state.wind.total_cmp(&wind))
        {
            Ok(i) => Ok(lg.points[i].clone()),
            Err(i) => self.off_grid_point(lg, wind, i),
        }
    }

    /// The matrices at `wind` (m/s) on leg `leg` written into `out` (resized when its size
    /// differs), the form [`crate::stability::sweep`] asks for: at a stored point a copy of its
    /// matrices, which allocates nothing once `out` has their size; elsewhere a new point of
    /// the leg is computed and assembled into `out`.
    pub fn matrices_at(&self, leg: usize, wind: f64, out: &mut Matrices) -> Result<(), ModelError> {
        let lg = self.leg(leg)?;
        match lg
            .points
            .binary_search_by(|p| p.state.wind.total_cmp(&wind))
        {
            Ok(i) => {
                out.copy_from(&lg.matrices[i]);
                Ok(())
            }
            Err(i) => {
                let point = self.off_grid_point(lg, wind, i)?;
                Ok(self.assembler.assemble_into(&point.inputs, out)?)
            }
        }
    }

    /// [`Self::matrices_at`] with their exact rate `d/dU` (per m/s) along the leg into `rate`
    /// (then true): the assembler's derivative kernels along the rate of the kernel inputs
    /// that the implicit function theorem gives at the equilibrium
    /// ([`crate::sensitivity::InputTangents`]); false (`rate` untouched, the matrices
    /// assembled alone) where the assembler has no derivative kernels.
    pub fn matrices_and_rate_at(
        &self,
        leg: usize,
        wind: f64,
        out: &mut Matrices,
        rate: &mut Matrices,
    ) -> Result<bool, ModelError> {
        let lg = self.leg(leg)?;
        let computed;
        let point = match lg
            .points
            .binary_search_by(|p| p.state.wind.total_cmp(&wind))
        {
            Ok(i) => &lg.points[i],
            Err(i) => {
                computed = self.off_grid_point(lg, wind, i)?;
                &computed
            }
        };
        matrices_with_wind_rate(self.case, self.assembler, &self.sym_used, point, out, rate)
    }

    /// The matrices along leg `leg` as a sweep and its refinements ask for them
    /// ([`crate::stability::critical_speeds`]): [`Self::matrices_at`], and the exact rate of
    /// [`Self::matrices_and_rate_at`] where the assembler has derivative kernels; `progress`
    /// is called once per wind evaluated.
    pub fn leg_matrices<'p>(&'p self, leg: usize, progress: &'p dyn Fn()) -> LegMatrices<'p, 'a> {
        LegMatrices {
            path: self,
            leg,
            progress,
        }
    }

    /// Leg `leg`, or an error for an index out of range.
    fn leg(&self, leg: usize) -> Result<&LegGrid, ModelError> {
        self.legs.get(leg).ok_or_else(|| {
            StateError::NoConvergence {
                wind: f64::NAN,
                what: "look-up of a leg of the equilibrium path",
            }
            .into()
        })
    }

    /// A point of `lg` off its stored winds, `insert_at` being where `wind` would sit among
    /// them: landed on the leg, roots warm-started from the nearer stored neighbour.
    fn off_grid_point(
        &self,
        lg: &LegGrid,
        wind: f64,
        insert_at: usize,
    ) -> Result<WindPoint, ModelError> {
        let below = insert_at.checked_sub(1).and_then(|i| lg.points.get(i));
        let above = lg.points.get(insert_at);
        off_grid_point(
            self.case,
            &self.path,
            &self.sym_used,
            &lg.leg,
            wind,
            (below, above),
        )
    }
}

/// The model at `wind` (m/s) on `leg` of `path`, between the stored points `below` and
/// `above` of the leg (its neighbours in wind; either may be absent at an end): landed on the
/// leg, the Irvine roots of `sym_used` warm-started from the nearer neighbour's (the lower
/// one on a tie).
pub(crate) fn off_grid_point(
    case: &Case,
    path: &EquilibriumPath,
    sym_used: &[u32],
    leg: &Leg,
    wind: f64,
    (below, above): (Option<&WindPoint>, Option<&WindPoint>),
) -> Result<WindPoint, ModelError> {
    let phi = land_on_leg(case, path, leg, wind)?.ok_or_else(|| unreached(path, wind))?;
    let nearest = match (below, above) {
        (Some(b), Some(a)) if (a.state.wind - wind) < (wind - b.state.wind) => Some(a),
        (Some(b), _) => Some(b),
        (None, a) => a,
    };
    let warm = nearest.map(|p| p.inputs.sym_roots);
    let roots = Roots::only(sym_used).warm_from(warm.as_ref());
    point_on(case, wind, phi, roots)
}

/// One leg of a [`PathMatrices`] as the source of the matrices of a sweep and its refinements
/// ([`PathMatrices::leg_matrices`]).
pub struct LegMatrices<'p, 'a> {
    path: &'p PathMatrices<'a>,
    leg: usize,
    progress: &'p dyn Fn(),
}

impl WindMatrices<ModelError> for LegMatrices<'_, '_> {
    fn fill(&mut self, wind: f64, out: &mut Matrices) -> Result<(), ModelError> {
        (self.progress)();
        self.path.matrices_at(self.leg, wind, out)
    }

    fn fill_with_rate(
        &mut self,
        wind: f64,
        out: &mut Matrices,
        rate: &mut Matrices,
    ) -> Result<bool, ModelError> {
        (self.progress)();
        self.path.matrices_and_rate_at(self.leg, wind, out, rate)
    }
}

/// The matrices at the equilibrium `point` of `case` into `out` and, where `assembler` has
/// derivative kernels, their exact rate `d/dU` (per m/s) along the equilibrium path into
/// `rate` (then true): the kernels differentiate along the rate of the kernel inputs that the
/// implicit function theorem gives ([`InputTangents`], Irvine roots of `sym_used`), so the
/// rate is that of the matrices of the path's equilibria, not a difference of them. Without
/// derivative kernels the matrices alone are assembled, `rate` untouched (false).
pub(crate) fn matrices_with_wind_rate(
    case: &Case,
    assembler: &dyn Assembler,
    sym_used: &[u32],
    point: &WindPoint,
    out: &mut Matrices,
    rate: &mut Matrices,
) -> Result<bool, ModelError> {
    let along = InputTangents::at(case, point, sym_used)?.along(Direction::Wind);
    match assembler.assemble_tangent_into(&point.inputs, &along.inputs, out, rate) {
        Some(assembled) => {
            assembled?;
            Ok(true)
        }
        None => {
            assembler.assemble_into(&point.inputs, out)?;
            Ok(false)
        }
    }
}

/// A point of a leg with its matrices, as [`LegGrid`] stores them.
#[derive(Debug, Clone)]
pub(crate) struct LegPoint {
    /// The equilibrium.
    pub point: WindPoint,
    /// Its matrices.
    pub matrices: Matrices,
    /// Whether its wind is a grid wind (else a fold at the leg's end).
    pub on_grid: bool,
}

impl LegGrid {
    /// Its points with their matrices, in increasing wind.
    pub(crate) fn into_points(self) -> impl Iterator<Item = LegPoint> {
        self.points
            .into_iter()
            .zip(self.matrices)
            .zip(self.on_grid)
            .map(|((point, matrices), on_grid)| LegPoint {
                point,
                matrices,
                on_grid,
            })
    }
}

/// Where the Irvine roots of the next point of a leg (in increasing wind) start: at a grid
/// wind, the roots at the grid winds before it extrapolated ([`Followed`]) once five are
/// known, so that Newton's method ends after one evaluation; else the last point's roots.
#[derive(Debug, Clone, Default)]
struct RootStarts {
    last: Option<[f64; MAX_SYM_INDEX]>,
    followed: [Followed<f64>; MAX_SYM_INDEX],
}

impl RootStarts {
    /// The starts of the next point's roots of `sym_used` (its `sym<j>`), at a grid wind or
    /// not; `None` before the first point.
    fn next(&self, sym_used: &[u32], on_grid: bool) -> Option<[f64; MAX_SYM_INDEX]> {
        let mut starts = self.last?;
        if on_grid {
            for index in root_indices(sym_used) {
                if let Some(guess) = self.followed[index].guess() {
                    starts[index] = guess;
                }
            }
        }
        Some(starts)
    }

    /// Records the roots found at the next point.
    fn record(&mut self, sym_used: &[u32], roots: &[f64; MAX_SYM_INDEX], on_grid: bool) {
        self.last = Some(*roots);
        if on_grid {
            for index in root_indices(sym_used) {
                self.followed[index].push(roots[index]);
            }
        }
    }
}

/// The indices into [`KernelInputs::sym_roots`] of the roots of `sym_used` (`sym<j>`; a `j`
/// outside `1..=8` has none, and [`kernel_inputs`] names it).
fn root_indices(sym_used: &[u32]) -> impl Iterator<Item = usize> + '_ {
    (sym_used.iter()).filter_map(|&j| (j as usize).checked_sub(1).filter(|&i| i < MAX_SYM_INDEX))
}

/// Where [`RisingLeg`] is in its leg.
#[derive(Debug, Clone, Copy)]
enum Stage {
    /// Before everything: the fold the leg may start at.
    FirstFold,
    /// At path point `i`: the grid winds `k..end` equal to its wind.
    Equal { i: usize, k: usize, end: usize },
    /// On the segment from path point `i` to `i + 1`: the grid winds `k..end` strictly inside
    /// it, `low_end` the last equilibrium landed on it (or its lower end).
    Segment {
        i: usize,
        k: usize,
        end: usize,
        low_end: PathPoint,
    },
    /// After everything: the fold the leg may end at.
    LastFold,
    /// No more points.
    Done,
}

/// The points of a leg along which `U` strictly increases, computed one at a time in
/// increasing wind: the same equilibria, Irvine roots and matrices, in the same order, as the
/// [`LegGrid`] of [`PathMatrices`] stores, without storing them.
pub(crate) struct RisingLeg<'a> {
    case: &'a Case,
    assembler: &'a dyn Assembler,
    path: &'a EquilibriumPath,
    leg: Leg,
    winds: &'a [f64],
    range: (f64, f64),
    sym_used: &'a [u32],
    stage: Stage,
    /// The swings landed last, whose extrapolation is the next landing's guess.
    landed: LandedSwings,
    /// Where the next point's Irvine roots start.
    roots: RootStarts,
    /// A point no longer needed ([`Self::recycle`]), whose storage the next point takes.
    spare: Option<Box<LegPoint>>,
}

impl<'a> RisingLeg<'a> {
    /// The points of `leg` of `path` at the grid winds `winds` (m/s, increasing) and at its
    /// fold ends inside `range` (the grid's first and last wind), or `None` when `U` does not
    /// strictly increase along the leg (then only a [`LegGrid`] holds its points).
    pub(crate) fn new(
        case: &'a Case,
        assembler: &'a dyn Assembler,
        path: &'a EquilibriumPath,
        leg: Leg,
        winds: &'a [f64],
        range: (f64, f64),
        sym_used: &'a [u32],
    ) -> Option<Self> {
        path.rises_along(&leg).then_some(Self {
            case,
            assembler,
            path,
            leg,
            winds,
            range,
            sym_used,
            stage: Stage::FirstFold,
            landed: LandedSwings::default(),
            roots: RootStarts::default(),
            spare: None,
        })
    }

    /// Hands back a point no longer needed, whose storage (the box and its matrices) the
    /// next point reuses: no allocation per point once one is handed back, and a point moves
    /// as a pointer, not as the half kilobyte it holds.
    pub(crate) fn recycle(&mut self, point: Box<LegPoint>) {
        self.spare = Some(point);
    }

    /// The next point of the leg, in increasing wind.
    pub(crate) fn next_point(&mut self) -> Option<Result<Box<LegPoint>, ModelError>> {
        let (wind, phi, on_grid, jet) = match self.next_landed() {
            Ok(Some(landed)) => landed,
            Ok(None) => return None,
            Err(e) => {
                self.stage = Stage::Done;
                return Some(Err(e.into()));
            }
        };
        let warm = self.roots.next(self.sym_used, on_grid);
        let roots = Roots::only(self.sym_used).warm_from(warm.as_ref());
        let point = match point_on_near(self.case, wind, phi, roots, jet.as_ref()) {
            Ok(point) => point,
            Err(e) => {
                self.stage = Stage::Done;
                return Some(Err(e));
            }
        };
        self.roots
            .record(self.sym_used, &point.inputs.sym_roots, on_grid);
        let mut next = match self.spare.take() {
            Some(mut spare) => {
                spare.point = point;
                spare.on_grid = on_grid;
                spare
            }
            None => Box::new(LegPoint {
                point,
                matrices: Matrices::zeros(self.assembler.trial().len()),
                on_grid,
            }),
        };
        let LegPoint {
            point, matrices, ..
        } = &mut *next;
        Some(
            self.assembler
                .assemble_into(&point.inputs, matrices)
                .map(|()| next)
                .map_err(ModelError::from),
        )
    }

    /// A fold end of the leg (path point `index`) inside the grid's range and on no grid wind:
    /// an extra point, as [`leg_grid`] adds it.
    fn fold_end(&self, index: usize) -> Option<LandedWind> {
        let p = &self.path.points[index];
        let inside = p.wind >= self.range.0 && p.wind <= self.range.1;
        let on_grid = !continuation::winds_equal(self.winds, p.wind).is_empty();
        (p.kind == PointKind::Fold && inside && !on_grid).then_some((p.wind, p.phi, false, None))
    }

    /// The next point of the leg, landed as [`continuation::land_winds_on_leg`] lands it.
    fn next_landed(&mut self) -> Result<Option<LandedWind>, StateError> {
        let points = &self.path.points;
        loop {
            match self.stage {
                Stage::FirstFold => {
                    self.stage = self.at_point(self.leg.first);
                    if let Some(fold) = self.fold_end(self.leg.first) {
                        return Ok(Some(fold));
                    }
                }
                Stage::Equal { i, k, end } => {
                    if k < end {
                        self.stage = Stage::Equal { i, k: k + 1, end };
                        let p = &points[i];
                        let phi = continuation::polish(self.case, p.wind, p.phi);
                        self.landed.push(phi);
                        return Ok(Some((self.winds[k], phi, true, None)));
                    }
                    self.stage = if i < self.leg.last {
                        let inside = continuation::winds_strictly_between(
                            self.winds,
                            points[i].wind,
                            points[i + 1].wind,
                        );
                        Stage::Segment {
                            i,
                            k: inside.start,
                            end: inside.end,
                            low_end: points[i],
                        }
                    } else {
                        Stage::LastFold
                    };
                }
                Stage::Segment { i, k, end, low_end } => {
                    if k < end {
                        let wind = self.winds[k];
                        let guess = self.landed.guess();
                        let continuation::Landed { phi, jet } = continuation::land_from(
                            self.case,
                            wind,
                            &low_end,
                            &points[i + 1],
                            guess,
                        )?;
                        self.landed.push(phi);
                        self.stage = Stage::Segment {
                            i,
                            k: k + 1,
                            end,
                            low_end: PathPoint {
                                phi,
                                wind,
                                ..low_end
                            },
                        };
                        return Ok(Some((wind, phi, true, jet)));
                    }
                    self.stage = self.at_point(i + 1);
                }
                Stage::LastFold => {
                    self.stage = Stage::Done;
                    if let Some(fold) = self.fold_end(self.leg.last) {
                        return Ok(Some(fold));
                    }
                }
                Stage::Done => return Ok(None),
            }
        }
    }

    /// The stage at path point `i`: its grid winds, none at the model's limit.
    fn at_point(&self, i: usize) -> Stage {
        let p = &self.path.points[i];
        let equal = if p.kind == PointKind::Limit {
            0..0
        } else {
            continuation::winds_equal(self.winds, p.wind)
        };
        Stage::Equal {
            i,
            k: equal.start,
            end: equal.end,
        }
    }
}

/// The grid winds (within `[lowest, highest]`) that `leg` reaches, and its fold ends within
/// that range, as points with their matrices, in increasing wind.
pub(crate) fn leg_grid(
    case: &Case,
    assembler: &dyn Assembler,
    path: &EquilibriumPath,
    leg: Leg,
    winds: &[f64],
    (lowest, highest): (f64, f64),
    sym_used: &[u32],
) -> Result<LegGrid, ModelError> {
    let mut landed: Vec<LandedWind> = continuation::landings_on_leg(case, path, &leg, winds)?
        .into_iter()
        .map(|(wind, l)| (wind, l.phi, true, l.jet))
        .collect();
    for end in [leg.first, leg.last] {
        let p = &path.points[end];
        let inside = p.wind >= lowest && p.wind <= highest;
        if p.kind == PointKind::Fold && inside && !landed.iter().any(|l| l.0 == p.wind) {
            landed.push((p.wind, p.phi, false, None));
        }
    }
    landed.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut points = Vec::with_capacity(landed.len());
    let mut starts = RootStarts::default();
    for &(wind, phi, on_grid, jet) in &landed {
        let warm = starts.next(sym_used, on_grid);
        let roots = Roots::only(sym_used).warm_from(warm.as_ref());
        let point = point_on_near(case, wind, phi, roots, jet.as_ref())?;
        starts.record(sym_used, &point.inputs.sym_roots, on_grid);
        points.push(point);
    }
    let matrices = points
        .iter()
        .map(|p| assembler.assemble(&p.inputs))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(LegGrid {
        leg,
        points,
        on_grid: landed.iter().map(|l| l.2).collect(),
        matrices,
    })
}

/// The indices `j` of the `sym<j>` of a trial set (docs/model.md §5), in its order.
pub fn used_sym_indices(trial: &TrialSet) -> Vec<u32> {
    trial
        .in_plane
        .iter()
        .filter_map(|p| match p {
            InPlane::Sym(j) => Some(*j),
            InPlane::Anti(_) => None,
        })
        .collect()
}
