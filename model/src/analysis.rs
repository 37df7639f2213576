//! The stability analysis of a case (docs/model.md §7): trace the equilibrium path over the
//! case's wind grid, assemble the matrices once, and follow the path leg by leg, in path
//! order: sweep the spectrum and refine its crossings on each leg, and add the static changes
//! of stability at the folds between legs; with `H` kept or neglected. Also the first loss
//! of stability and the regain after it, which `critical`, `study` and the complete model ask
//! for.

use crate::assembler::{Assembler, Matrices};
use crate::case::Case;
use crate::continuation::{self, EquilibriumPath, Leg, ModelLimit, PointKind, land_on_leg};
use crate::error::ModelError;
use crate::path::{
    LegPoint, PathMatrices, RisingLeg, WindPoint, leg_grid, matrices_with_wind_rate,
    off_grid_point, used_sym_indices,
};
use crate::stability::{
    self, Bifurcation, Circulatory, Complex, CrossingKind, Evaluator, HopfPoint, StateRows,
    SweepPoint, SweepWorkspace, WindMatrices,
};
use crate::state;
use std::cell::Cell;
use std::collections::VecDeque;

/// One equilibrium of the sweep with its spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysedPoint {
    /// The leg of the path it lies on (an index of [`PathMatrices::legs`]).
    pub leg: usize,
    /// The equilibrium: reference state, coefficients, kernel inputs.
    pub point: WindPoint,
    /// Its spectrum, with branch ids unique over the whole analysis.
    pub spectrum: SweepPoint,
}

/// A fold of the equilibrium path within the wind grid (docs/model.md §3.1): where the path
/// turns back over `U`, and where a cable that reaches it jumps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fold {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing (rad).
    pub phi: f64,
    /// True when `U` rises along the path into the fold (a rising wind carries a cable to
    /// it), false when it falls (a falling wind does, from the leg after it).
    pub reached_rising: bool,
    /// The swing (rad) of the equilibrium at the same wind that a cable passing the fold
    /// jumps to: a rising wind carries a cable along the leg before a fold reached rising, and
    /// it lands on the nearest leg after the next one that reaches the wind; a falling wind
    /// carries it backwards along the leg after a fold reached falling, and it lands on the
    /// nearest leg before the fold's own leg.
    pub jump_to_phi: Option<f64>,
}

/// The whole stability analysis of one wind grid, `H` kept or neglected (docs/model.md §7).
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Whether the circulatory matrix `H` was kept.
    pub circulatory: Circulatory,
    /// The spectrum at every grid wind the path reaches, in path order: in increasing wind
    /// where the path does not fold, a wind once per leg that reaches it where it does.
    pub sweep: Vec<AnalysedPoint>,
    /// Changes of stability of the equilibrium, in path order: zeros of `max Re lambda` on a
    /// statically stable leg, and the folds where static stability changes while the spectrum
    /// is stable.
    pub critical: Vec<HopfPoint>,
    /// Every crossing of `Re lambda = 0` by a tracked complex pair, in path order.
    pub branches: Vec<HopfPoint>,
    /// Where the path leaves the model within the grid (the analysis stops there), if it does.
    pub model_limit: Option<ModelLimit>,
    /// The folds of the path within the grid, in path order.
    pub folds: Vec<Fold>,
    /// Whether the spectrum at the first point of the sweep (in path order) is stable
    /// (`max Re lambda < 0`); false where the sweep is empty.
    pub stable_at_start: bool,
}

impl Analysis {
    /// The first point, in path order, where the equilibrium loses stability, if any.
    pub fn first_loss(&self) -> Option<&HopfPoint> {
        self.critical.iter().find(|c| c.kind == CrossingKind::Loses)
    }

    /// The first point, in path order, where the equilibrium loses stability by a Hopf
    /// bifurcation (a complex pair: galloping starts), if any: what the complete model
    /// continues, since a static loss at a fold has no oscillation to follow.
    pub fn first_hopf_loss(&self) -> Option<&HopfPoint> {
        self.critical
            .iter()
            .find(|c| c.kind == CrossingKind::Loses && c.bifurcation == Bifurcation::Hopf)
    }

    /// The first point after [`Self::first_loss`] (in path order) where stability is
    /// regained, if any.
    pub fn first_regain(&self) -> Option<&HopfPoint> {
        let loss = self
            .critical
            .iter()
            .position(|c| c.kind == CrossingKind::Loses)?;
        self.critical[loss + 1..]
            .iter()
            .find(|c| c.kind == CrossingKind::Regains)
    }
}

/// A case ready for analyses: its equilibrium path over the case's wind grid with the
/// Galerkin matrices assembled once ([`PathMatrices`]), for any number of analyses (with and
/// without `H`) on it. Its memory grows with the number of wind speeds; [`PathStream`]
/// computes the same analyses without keeping the grid's points.
pub struct CaseAnalysis<'a> {
    case: &'a Case,
    path: PathMatrices<'a>,
    winds: Vec<f64>,
}

impl<'a> CaseAnalysis<'a> {
    /// Traces the path of `case` over its wind grid and assembles it with `assembler`.
    pub fn new(case: &'a Case, assembler: &'a dyn Assembler) -> Result<Self, ModelError> {
        let winds = case.wind.speeds();
        let path = PathMatrices::new(case, assembler, &winds)?;
        Ok(Self { case, path, winds })
    }

    /// The path and its matrices.
    pub fn path(&self) -> &PathMatrices<'a> {
        &self.path
    }

    /// The wind grid (m/s).
    pub fn winds(&self) -> &[f64] {
        &self.winds
    }

    /// The sweep and its refined crossings, `H` kept or neglected; `progress` is called once
    /// per wind speed the analysis evaluates (grid and refinement), for a progress bar.
    pub fn analyse(
        &self,
        circulatory: Circulatory,
        progress: &dyn Fn(),
    ) -> Result<Analysis, ModelError> {
        let path = self.path.path();
        let legs: Vec<Leg> = self.path.legs().iter().map(|lg| lg.leg).collect();
        let mut analysis = Analysis {
            circulatory,
            sweep: Vec::new(),
            critical: Vec::new(),
            branches: Vec::new(),
            model_limit: self.path.limit(),
            folds: folds(self.case, path, &legs, &self.winds)?,
            stable_at_start: false,
        };
        let mut next_branch = 0;
        for (k, lg) in self.path.legs().iter().enumerate() {
            if lg.points.is_empty() {
                continue;
            }
            let mut source = self.path.leg_matrices(k, progress);
            let winds = lg.winds();
            let mut sweep = stability::sweep::<ModelError, _>(&winds, circulatory, |wind, out| {
                source.fill(wind, out)
            })?;
            let crossings = stability::critical_speeds(&sweep, circulatory, source)?;
            let offset = next_branch;
            for s in &mut sweep {
                next_branch = next_branch.max(offset_branches(s, offset));
            }
            for i in lg.path_order() {
                if lg.on_grid[i] {
                    analysis.sweep.push(AnalysedPoint {
                        leg: k,
                        point: lg.points[i].clone(),
                        spectrum: sweep[i].clone(),
                    });
                }
            }
            let fold_max_re = fold_max_re(path, &lg.leg, &winds, &sweep);
            let leg = LegCrossings {
                critical: crossings.critical,
                branches: crossings.branches,
                fold_max_re,
            };
            leg.add_to(&mut analysis, self.case, path, &legs, k, offset)?;
        }
        analysis.stable_at_start = analysis
            .sweep
            .first()
            .is_some_and(|p| p.spectrum.max_re < 0.0);
        Ok(analysis)
    }
}

/// Adds `offset` to the branch ids of `point`; the next free id after them.
fn offset_branches(point: &mut SweepPoint, offset: usize) -> usize {
    let mut next = offset;
    for t in &mut point.tracked {
        t.branch += offset;
        next = next.max(t.branch + 1);
    }
    next
}

/// `max Re lambda` of the sweep of `leg` (at `winds`, increasing) at the fold that ends it,
/// if the leg ends at a fold and the sweep has a point there.
fn fold_max_re(
    path: &EquilibriumPath,
    leg: &Leg,
    winds: &[f64],
    sweep: &[SweepPoint],
) -> Option<f64> {
    let fold = &path.points[leg.last];
    let i = winds.iter().position(|&w| w == fold.wind)?;
    (fold.kind == PointKind::Fold).then(|| sweep[i].max_re)
}

/// What the analysis of one leg found, before it is placed on the path.
struct LegCrossings {
    /// Changes of stability of the leg's spectrum, in increasing wind.
    critical: Vec<HopfPoint>,
    /// Branch crossings, in increasing wind.
    branches: Vec<HopfPoint>,
    /// `max Re lambda` at the fold that ends the leg, if it has a point there.
    fold_max_re: Option<f64>,
}

impl LegCrossings {
    /// Adds the crossings of leg `k` (of `legs`, the legs of `path`) to `analysis`, in path
    /// order, their branch ids shifted by `offset`: the changes of stability where the leg
    /// is statically stable, every branch crossing, and the change at the fold that ends it.
    fn add_to(
        self,
        analysis: &mut Analysis,
        case: &Case,
        path: &EquilibriumPath,
        legs: &[Leg],
        k: usize,
        offset: usize,
    ) -> Result<(), ModelError> {
        let leg = &legs[k];
        let on_path = |mut crossings: Vec<HopfPoint>| -> Result<Vec<HopfPoint>, ModelError> {
            if !leg.rising {
                crossings.reverse();
            }
            for h in &mut crossings {
                if !leg.rising {
                    h.kind = h.kind.reversed();
                }
                h.branch = h.branch.map(|b| b + offset);
                h.leg = Some(k);
                h.phi = land_on_leg(case, path, leg, h.wind)?;
            }
            Ok(crossings)
        };
        let critical = on_path(self.critical)?;
        if leg.statically_stable {
            analysis.critical.extend(critical);
        }
        analysis.branches.extend(on_path(self.branches)?);
        if let Some(fold) = fold_crossing(case, path, legs, k, self.fold_max_re)? {
            analysis.critical.push(fold);
        }
        Ok(())
    }
}

/// The change of stability at the fold that ends leg `k` of `legs`, if the fold is within the
/// grid (`max_re` is `max Re lambda` there, `None` when the grid does not reach it) and the
/// spectrum there is stable: static stability is lost (leaving a statically stable leg) or
/// regained there (docs/model.md §7).
fn fold_crossing(
    case: &Case,
    path: &EquilibriumPath,
    legs: &[Leg],
    k: usize,
    max_re: Option<f64>,
) -> Result<Option<HopfPoint>, ModelError> {
    let leg = &legs[k];
    let fold = &path.points[leg.last];
    if fold.kind != PointKind::Fold || k + 1 >= legs.len() {
        return Ok(None);
    }
    let Some(max_re) = max_re else {
        return Ok(None);
    };
    if max_re >= 0.0 {
        return Ok(None);
    }
    let kind = if leg.statically_stable {
        CrossingKind::Loses
    } else {
        CrossingKind::Regains
    };
    let jump_to_phi = if kind == CrossingKind::Loses && leg.rising {
        jump_target(case, path, legs, k, fold.wind)?
    } else {
        None
    };
    Ok(Some(HopfPoint {
        wind: fold.wind,
        kind,
        frequency: 0.0,
        eigenvalue: Complex::new(0.0, 0.0),
        mode: Vec::new(),
        branch: None,
        max_re,
        re_slope: None,
        bifurcation: Bifurcation::Fold,
        phi: Some(fold.phi),
        jump_to_phi,
        leg: Some(k),
    }))
}

/// The folds of `path` (whose legs are `legs`) within the grid `winds`: every leg but the
/// last ends at one.
fn folds(
    case: &Case,
    path: &EquilibriumPath,
    legs: &[Leg],
    winds: &[f64],
) -> Result<Vec<Fold>, ModelError> {
    let (lowest, highest) = match (winds.first(), winds.last()) {
        (Some(&a), Some(&b)) => (a, b),
        _ => return Ok(Vec::new()),
    };
    let mut folds = Vec::new();
    for (k, leg) in legs.iter().enumerate() {
        let end = &path.points[leg.last];
        if end.kind != PointKind::Fold || end.wind < lowest || end.wind > highest {
            continue;
        }
        let beyond: Box<dyn Iterator<Item = &Leg>> = if leg.rising {
            Box::new(legs.iter().skip(k + 2))
        } else {
            Box::new(legs[..k].iter().rev())
        };
        let mut jump_to_phi = None;
        for other in beyond {
            if let Some(phi) = land_on_leg(case, path, other, end.wind)? {
                jump_to_phi = Some(phi);
                break;
            }
        }
        folds.push(Fold {
            wind: end.wind,
            phi: end.phi,
            reached_rising: leg.rising,
            jump_to_phi,
        });
    }
    Ok(folds)
}

/// The swing (rad) a cable at the fold ending leg `k` (wind `wind`, m/s) jumps to: the
/// equilibrium at the same wind on the first later leg that is statically stable.
fn jump_target(
    case: &Case,
    path: &EquilibriumPath,
    legs: &[Leg],
    k: usize,
    wind: f64,
) -> Result<Option<f64>, ModelError> {
    for leg in legs.iter().skip(k + 2) {
        if leg.statically_stable
            && let Some(phi) = land_on_leg(case, path, leg, wind)?
        {
            return Ok(Some(phi));
        }
    }
    Ok(None)
}

/// A case's equilibrium path, traced over its wind grid, for analyses that hand every point
/// of their sweep to the caller as it is computed instead of keeping it (`gallop sweep` and
/// `gallop critical`, docs/cli.md): the same [`Analysis`] as [`CaseAnalysis::analyse`], to
/// the last bit, with its `sweep` left empty.
///
/// Memory: the traced path and the wind grid, and, while a leg is analysed, the points
/// within the reach of a refinement of the current grid step (a few points, independent of
/// the number of wind speeds); along a leg where `U` falls (between two folds) the points
/// of that leg, whose rows come out in path order, decreasing wind.
pub struct PathStream<'a> {
    case: &'a Case,
    assembler: &'a dyn Assembler,
    path: EquilibriumPath,
    legs: Vec<Leg>,
    winds: Vec<f64>,
    sym_used: Vec<u32>,
    limit: Option<ModelLimit>,
    /// The most points of the path [`Self::analyse`] has held at once.
    held: Cell<usize>,
}

impl<'a> PathStream<'a> {
    /// Traces the path of `case` over its wind grid, for `assembler` (nothing is assembled
    /// yet).
    pub fn new(case: &'a Case, assembler: &'a dyn Assembler) -> Result<Self, ModelError> {
        let winds = case.wind.speeds();
        for &wind in &winds {
            state::check_wind(wind)?;
        }
        let highest = winds.last().copied().unwrap_or(0.0);
        let path = continuation::trace_path(case, highest)?;
        let limit = path.limit().filter(|l| l.wind <= highest);
        Ok(Self {
            case,
            assembler,
            legs: path.legs(),
            path,
            winds,
            sym_used: used_sym_indices(assembler.trial()),
            limit,
            held: Cell::new(0),
        })
    }

    /// The most points of the path (equilibria with their matrices) that an [`Self::analyse`]
    /// of this stream has held at once: on a leg along which `U` rises, the points within the
    /// reach of the refinements of the steps not yet refined (`1e-4 U` or so below and
    /// above them, whatever the number of wind speeds); on a leg along which it falls, the
    /// whole leg. Nothing else the analysis keeps grows with the grid.
    pub fn held_points(&self) -> usize {
        self.held.get()
    }

    /// The wind grid (m/s).
    pub fn winds(&self) -> &[f64] {
        &self.winds
    }

    /// Where the path leaves the model within the grid's range, if it does (known before
    /// any analysis: the analyses stop there).
    pub fn model_limit(&self) -> Option<ModelLimit> {
        self.limit
    }

    /// The analyses with each of `settings` (`H` kept or neglected), run side by side over
    /// one pass of the path: each point of the path is computed once for all of them.
    /// `visit(s, point)`, when given, receives every point of the sweep of `settings[s]` in
    /// path order (as [`Analysis::sweep`] would hold them), as soon as it is known; an error
    /// of `visit` stops the analyses and comes back unchanged. Without it no point of the
    /// sweep is copied out at all (the crossings alone). `progress` is called once per wind
    /// speed each analysis evaluates (grid and refinement).
    pub fn analyse<E: From<ModelError>>(
        &self,
        settings: &[Circulatory],
        progress: &dyn Fn(),
        mut visit: Option<PointVisitor<'_, E>>,
    ) -> Result<Vec<Analysis>, E> {
        let folds = folds(self.case, &self.path, &self.legs, &self.winds)?;
        let mut analyses: Vec<Analysis> = settings
            .iter()
            .map(|&circulatory| Analysis {
                circulatory,
                sweep: Vec::new(),
                critical: Vec::new(),
                branches: Vec::new(),
                model_limit: self.limit,
                folds: folds.clone(),
                stable_at_start: false,
            })
            .collect();
        let mut visited = vec![false; settings.len()];
        let mut next_branch = vec![0; settings.len()];
        let range = match (self.winds.first(), self.winds.last()) {
            (Some(&a), Some(&b)) => (a, b),
            _ => (0.0, 0.0),
        };
        let mut rows = StateRows::default();
        for (k, &leg) in self.legs.iter().enumerate() {
            let mut source = match RisingLeg::new(
                self.case,
                self.assembler,
                &self.path,
                leg,
                &self.winds,
                range,
                &self.sym_used,
            ) {
                Some(rising) => Source::Rising(Box::new(rising)),
                None => {
                    let grid = leg_grid(
                        self.case,
                        self.assembler,
                        &self.path,
                        leg,
                        &self.winds,
                        range,
                        &self.sym_used,
                    )?;
                    self.held.set(self.held.get().max(grid.points.len()));
                    Source::Stored(Box::new(grid.into_points()))
                }
            };
            let keep_points = visit.is_some();
            let mut runs: Vec<LegRun> = settings
                .iter()
                .zip(&next_branch)
                .map(|(&circulatory, &offset)| LegRun::new(circulatory, offset, keep_points))
                .collect();
            let mut window = VecDeque::new();
            let context = LegContext {
                stream: self,
                leg: k,
                progress,
            };
            let mut hand_out = |s: usize, p: &Handed| -> Result<(), E> {
                if !visited[s] {
                    visited[s] = true;
                    analyses[s].stable_at_start = p.max_re() < 0.0;
                }
                match (p, visit.as_mut()) {
                    (Handed::Point(p), Some(visit)) => visit(s, p),
                    _ => Ok(()),
                }
            };
            while let Some(point) = source.next_point() {
                let point = point?;
                // The state rows of every setting from one check, split and solve.
                rows.fill(&point.matrices, settings)
                    .map_err(|e| ModelError::from(e.at_wind(point.point.state.wind)))?;
                window.push_back(point);
                self.held.set(self.held.get().max(window.len()));
                for (s, run) in runs.iter_mut().enumerate() {
                    if let Some(p) = run.push(&context, &window, &rows)? {
                        if leg.rising {
                            hand_out(s, &p)?;
                        } else {
                            run.held.push(p);
                        }
                    }
                    run.settle(&context, &window, false)?;
                }
                let keep_from = runs
                    .iter()
                    .map(LegRun::keep_from)
                    .fold(f64::INFINITY, f64::min);
                while window.len() >= 2 && window[1].point.state.wind <= keep_from {
                    if let Some(dropped) = window.pop_front() {
                        source.recycle(dropped);
                    }
                }
            }
            let mut finished = Vec::with_capacity(runs.len());
            for (s, mut run) in runs.into_iter().enumerate() {
                if run.previous.is_none() {
                    continue;
                }
                run.finish(&context, &window)?;
                for p in run.held.iter().rev() {
                    hand_out(s, p)?;
                }
                finished.push((s, run));
            }
            for (s, run) in finished {
                next_branch[s] = run.next_branch;
                let leg_crossings = LegCrossings {
                    critical: run.critical,
                    branches: run.branches,
                    fold_max_re: run.fold_max_re,
                };
                leg_crossings.add_to(
                    &mut analyses[s],
                    self.case,
                    &self.path,
                    &self.legs,
                    k,
                    run.offset,
                )?;
            }
        }
        Ok(analyses)
    }
}

/// Where the points of one leg come from: computed one by one, or all computed at once.
enum Source<'a> {
    /// A leg along which `U` rises: computed one at a time.
    Rising(Box<RisingLeg<'a>>),
    /// Any other leg: computed all at once, handed out in increasing wind.
    Stored(Box<dyn Iterator<Item = LegPoint>>),
}

impl Source<'_> {
    /// The next point, in increasing wind.
    fn next_point(&mut self) -> Option<Result<Box<LegPoint>, ModelError>> {
        match self {
            Source::Rising(rising) => rising.next_point(),
            Source::Stored(points) => points.next().map(|p| Ok(Box::new(p))),
        }
    }

    /// Hands back a point no longer needed: a leg computed one point at a time makes its next
    /// point in its storage.
    fn recycle(&mut self, point: Box<LegPoint>) {
        if let Source::Rising(rising) = self {
            rising.recycle(point);
        }
    }
}

/// What a refinement of a leg needs besides its window of points.
struct LegContext<'s, 'a> {
    stream: &'s PathStream<'a>,
    leg: usize,
    progress: &'s dyn Fn(),
}

/// The matrices along one leg of a [`PathStream`] for the refinements of a [`LegRun`], as
/// [`PathMatrices::matrices_at`] and [`PathMatrices::matrices_and_rate_at`] compute them from
/// the whole leg: `window` (consecutive points of the leg, increasing wind) holds the stored
/// points on both sides of every wind asked for.
struct LegWindow<'c, 's, 'a> {
    context: &'c LegContext<'s, 'a>,
    window: &'c VecDeque<Box<LegPoint>>,
}

impl LegWindow<'_, '_, '_> {
    /// The stored point at `wind` (m/s), or the equilibrium landed there.
    fn point(&self, wind: f64) -> Result<Result<&LegPoint, WindPoint>, ModelError> {
        (self.context.progress)();
        let window = self.window;
        match window.binary_search_by(|p| p.point.state.wind.total_cmp(&wind)) {
            Ok(i) => Ok(Ok(&window[i])),
            Err(i) => {
                let below = i.checked_sub(1).map(|i| &window[i].point);
                let above = window.get(i).map(|p| &p.point);
                let stream = self.context.stream;
                off_grid_point(
                    stream.case,
                    &stream.path,
                    &stream.sym_used,
                    &stream.legs[self.context.leg],
                    wind,
                    (below, above),
                )
                .map(Err)
            }
        }
    }
}

impl WindMatrices<ModelError> for LegWindow<'_, '_, '_> {
    fn fill(&mut self, wind: f64, out: &mut Matrices) -> Result<(), ModelError> {
        match self.point(wind)? {
            Ok(stored) => {
                out.copy_from(&stored.matrices);
                Ok(())
            }
            Err(point) => Ok(self
                .context
                .stream
                .assembler
                .assemble_into(&point.inputs, out)?),
        }
    }

    fn fill_with_rate(
        &mut self,
        wind: f64,
        out: &mut Matrices,
        rate: &mut Matrices,
    ) -> Result<bool, ModelError> {
        let stream = self.context.stream;
        let landed;
        let point = match self.point(wind)? {
            Ok(stored) => &stored.point,
            Err(point) => {
                landed = point;
                &landed
            }
        };
        matrices_with_wind_rate(
            stream.case,
            stream.assembler,
            &stream.sym_used,
            point,
            out,
            rate,
        )
    }
}

/// What [`PathStream::analyse`] calls with each point of the sweep: `(setting, point)`.
pub type PointVisitor<'v, E> = &'v mut dyn FnMut(usize, &AnalysedPoint) -> Result<(), E>;

/// A grid point of the sweep as a [`LegRun`] hands it out: the whole point when the caller
/// visits the points, else only its `max Re lambda` (1/s), which decides
/// [`Analysis::stable_at_start`].
#[derive(Debug)]
enum Handed {
    Point(Box<AnalysedPoint>),
    MaxRe(f64),
}

impl Handed {
    fn max_re(&self) -> f64 {
        match self {
            Handed::Point(p) => p.spectrum.max_re,
            Handed::MaxRe(max_re) => *max_re,
        }
    }
}

/// A refinement waiting until the sweep has gone far enough past its grid step.
#[derive(Debug)]
enum Task {
    /// The branch crossings of the step, with the sweep points before it.
    Branches {
        earlier: Vec<SweepPoint>,
        before: SweepPoint,
        after: SweepPoint,
    },
    /// The change of stability of the step (after the branch crossings of the next step).
    Change(SweepPoint, SweepPoint),
}

impl Task {
    /// The step's two sweep points.
    fn step(&self) -> (&SweepPoint, &SweepPoint) {
        match self {
            Task::Branches { before, after, .. } => (before, after),
            Task::Change(a, b) => (a, b),
        }
    }
}

/// The analysis of one leg with one setting of `H`, as its points arrive in increasing wind:
/// the sweep's last point, and the refinements of the steps where something crosses, each
/// run once the sweep has passed the step's reach, in the order [`stability::critical_speeds`]
/// defines: what it finds is what `critical_speeds` finds on the whole leg.
struct LegRun {
    circulatory: Circulatory,
    /// The offset of the leg's branch ids in the analysis.
    offset: usize,
    /// The next free branch id after the leg's points so far (offset included).
    next_branch: usize,
    workspace: SweepWorkspace,
    /// The first wind of the leg (m/s).
    first_wind: Option<f64>,
    /// The sweep's last point (branch ids of the leg, no offset).
    previous: Option<SweepPoint>,
    /// The [`stability::EARLIER_POINTS`] points before it at most, in increasing wind.
    earlier: VecDeque<SweepPoint>,
    /// The step before the last one, when `max Re lambda` changes sign across it.
    change: Option<(SweepPoint, SweepPoint)>,
    tasks: VecDeque<Task>,
    /// Branch crossings found so far, in increasing wind.
    branches: Vec<HopfPoint>,
    /// Changes of stability found so far, in increasing wind.
    critical: Vec<HopfPoint>,
    /// `max Re lambda` at the fold that ends the leg.
    fold_max_re: Option<f64>,
    /// The points of a leg along which `U` falls, handed out at its end in path order.
    held: Vec<Handed>,
    /// Whether the points are handed out whole (else only their `max Re lambda`).
    keep_points: bool,
}

impl LegRun {
    fn new(circulatory: Circulatory, offset: usize, keep_points: bool) -> Self {
        Self {
            circulatory,
            offset,
            next_branch: offset,
            workspace: SweepWorkspace::default(),
            first_wind: None,
            previous: None,
            earlier: VecDeque::new(),
            change: None,
            tasks: VecDeque::new(),
            branches: Vec::new(),
            critical: Vec::new(),
            fold_max_re: None,
            held: Vec::new(),
            keep_points,
        }
    }

    /// The sweep at the last point of `window`: its spectrum, the steps it closes queued for
    /// refinement; the point of the analysis's sweep, if it is a grid point.
    fn push(
        &mut self,
        context: &LegContext<'_, '_>,
        window: &VecDeque<Box<LegPoint>>,
        rows: &StateRows,
    ) -> Result<Option<Handed>, ModelError> {
        let Some(last) = window.back() else {
            return Ok(None);
        };
        let wind = last.point.state.wind;
        (context.progress)();
        let spectrum = self
            .workspace
            .point_of_rows::<ModelError>(rows, wind, self.circulatory)?;
        self.first_wind.get_or_insert(wind);
        let stream = context.stream;
        let fold = &stream.path.points[stream.legs[context.leg].last];
        if fold.kind == PointKind::Fold && fold.wind == wind && self.fold_max_re.is_none() {
            self.fold_max_re = Some(spectrum.max_re);
        }
        for t in &spectrum.tracked {
            self.next_branch = self.next_branch.max(t.branch + self.offset + 1);
        }
        let emitted = last.on_grid.then(|| {
            if !self.keep_points {
                return Handed::MaxRe(spectrum.max_re);
            }
            let mut shown = spectrum.clone();
            offset_branches(&mut shown, self.offset);
            Handed::Point(Box::new(AnalysedPoint {
                leg: context.leg,
                point: last.point.clone(),
                spectrum: shown,
            }))
        });
        if let Some(before) = self.previous.take() {
            if stability::window_has_branch_bracket(&before, &spectrum) {
                self.tasks.push_back(Task::Branches {
                    earlier: self.earlier.iter().cloned().collect(),
                    before: before.clone(),
                    after: spectrum.clone(),
                });
            }
            if let Some((a, b)) = self.change.take() {
                self.tasks.push_back(Task::Change(a, b));
            }
            if stability::window_has_stability_change(&before, &spectrum) {
                self.change = Some((before.clone(), spectrum.clone()));
            }
            if self.earlier.len() == stability::EARLIER_POINTS
                && let Some(oldest) = self.earlier.pop_front()
            {
                self.workspace.recycle(oldest);
            }
            self.earlier.push_back(before);
        }
        self.previous = Some(spectrum);
        Ok(emitted)
    }

    /// Runs the queued refinements that are settled: all of them when the leg has `ended`,
    /// else those whose step the sweep has passed by the reach of a refinement.
    fn settle(
        &mut self,
        context: &LegContext<'_, '_>,
        window: &VecDeque<Box<LegPoint>>,
        ended: bool,
    ) -> Result<(), ModelError> {
        let Some(last_wind) = window.back().map(|p| p.point.state.wind) else {
            return Ok(());
        };
        while let Some(task) = self.tasks.front() {
            let (_, after) = task.step();
            if !ended && last_wind <= stability::settled_above(after.wind) {
                break;
            }
            let Some(task) = self.tasks.pop_front() else {
                break;
            };
            let range = (self.first_wind.unwrap_or(last_wind), last_wind);
            let mut source = LegWindow { context, window };
            let mut evaluator = Evaluator::new(self.circulatory, range, &mut source);
            match task {
                Task::Branches {
                    earlier,
                    before,
                    after,
                } => {
                    let found = stability::window_branch_crossings::<ModelError, _>(
                        &earlier,
                        &before,
                        &after,
                        &mut evaluator,
                    )?;
                    self.branches.extend(found);
                }
                Task::Change(before, after) => {
                    if let Some(h) = stability::window_stability_change::<ModelError, _>(
                        &before,
                        &after,
                        &self.branches,
                        &mut evaluator,
                    )? {
                        self.critical.push(h);
                    }
                }
            }
        }
        Ok(())
    }

    /// Queues the last step's change of stability and runs every refinement left: the leg
    /// has no more points.
    fn finish(
        &mut self,
        context: &LegContext<'_, '_>,
        window: &VecDeque<Box<LegPoint>>,
    ) -> Result<(), ModelError> {
        if let Some((a, b)) = self.change.take() {
            self.tasks.push_back(Task::Change(a, b));
        }
        self.settle(context, window, true)
    }

    /// The lowest wind (m/s) a refinement still to come may evaluate the matrices at: the
    /// points of the leg below the last one at or below it are no longer needed.
    fn keep_from(&self) -> f64 {
        let lowest = self
            .tasks
            .front()
            .map(|t| t.step().0.wind)
            .into_iter()
            .chain(self.change.as_ref().map(|(a, _)| a.wind))
            .chain(self.previous.as_ref().map(|p| p.wind))
            .fold(f64::INFINITY, f64::min);
        stability::reach_below(lowest)
    }
}
