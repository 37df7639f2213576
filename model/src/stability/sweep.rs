//! The sweep over a wind grid and the refinement of its crossings (docs/model.md §7).

use super::eigen::{
    Eigenpair, Eigenvalues, SpectrumHistory, StateRows, eigenpair, eigenvalue_derivative,
    eigenvalues_held, spectrum_into, spectrum_of_rows_into,
};
use super::tracking::BranchTracker;
use super::{
    Bifurcation, Circulatory, Complex, CrossingKind, Crossings, GROWTH_RATE_TOLERANCE, HopfPoint,
    StabilityError, SweepPoint, TrackedEigenvalue, WIND_TOLERANCE, state_matrix,
};
use crate::assembler::Matrices;
use crate::sensitivity::EigenvalueChange;
use crate::solve::{self, Sample, SolveError, Tolerance};
use nalgebra::DMatrix;

/// Relative step of the central difference `dA/dU ≈ (A(U + h) − A(U − h)) / 2h`,
/// `h = DIFFERENCE_STEP · max(|U|, 1 m/s)`: its truncation error (`∝ h²`) and its round-off
/// (`∝ eps / h`) are then both near 1e-10 relative.
const DIFFERENCE_STEP: f64 = 1e-5;

/// The lowest wind (m/s) at which a refinement in a grid step starting at `before` (m/s)
/// evaluates the matrices: `dA/dU` reaches `2 h` below the refined wind, `h` at most
/// `DIFFERENCE_STEP · max(|U|, 1)` (with a margin for round-off).
pub(crate) fn reach_below(before: f64) -> f64 {
    before - 2.02 * DIFFERENCE_STEP * before.abs().max(1.0)
}

/// The wind (m/s) that the last wind of a sweep must have passed for a refinement in a grid
/// step ending at `after` (m/s) to be settled: every wind it evaluates lies below it, and its
/// differences in `U` are those of any sweep that ends there or later (`h` shrinks only
/// within ten steps `h` of the sweep's last wind).
pub(crate) fn settled_above(after: f64) -> f64 {
    after + 10.1 * DIFFERENCE_STEP * after.abs().max(1.0)
}

/// Checks that the wind grid (m/s) is non-empty, finite and strictly increasing.
fn check_winds(winds: &[f64]) -> Result<(), StabilityError> {
    if winds.is_empty() {
        return Err(StabilityError::EmptyWindGrid);
    }
    for (index, &value) in winds.iter().enumerate() {
        if !value.is_finite() {
            return Err(StabilityError::BadWindGrid {
                index,
                value,
                reason: "not finite",
            });
        }
        if index > 0 && value <= winds[index - 1] {
            return Err(StabilityError::BadWindGrid {
                index,
                value,
                reason: "not above the previous one",
            });
        }
    }
    Ok(())
}

/// The Galerkin matrices as functions of the wind speed, as the refinements of
/// [`critical_speeds`] evaluate them: every `FnMut(U, out)` writing the matrices at `U` is
/// one, and a source that also knows their exact rate of change along the equilibrium path
/// (the derivative kernels of a generated assembler, docs/model.md §7) says so through
/// [`Self::fill_with_rate`].
pub trait WindMatrices<E> {
    /// Writes the matrices at `wind` (m/s) into `out` (resized where its size differs).
    fn fill(&mut self, wind: f64, out: &mut Matrices) -> Result<(), E>;

    /// Writes the matrices at `wind` (m/s) into `out`, as [`Self::fill`] does, and their
    /// exact rate `d/dU` (per m/s) along the equilibrium path into `rate` (resized where its
    /// size differs); true where it wrote the rate, false where the source has no exact rate
    /// (`rate` untouched; the refinement then takes differences of [`Self::fill`] in `U`).
    /// The default has none.
    fn fill_with_rate(
        &mut self,
        wind: f64,
        out: &mut Matrices,
        rate: &mut Matrices,
    ) -> Result<bool, E> {
        let _ = rate;
        self.fill(wind, out)?;
        Ok(false)
    }
}

impl<E, F> WindMatrices<E> for F
where
    F: FnMut(f64, &mut Matrices) -> Result<(), E>,
{
    fn fill(&mut self, wind: f64, out: &mut Matrices) -> Result<(), E> {
        self(wind, out)
    }
}

/// The eigenvalues and `max Re lambda` at each wind speed of `winds` (m/s, strictly
/// increasing), with branch ids (docs/model.md §7), `H` kept or neglected as `circulatory`
/// says.
///
/// `fill(U, out)` writes the Galerkin matrices at wind `U` into `out` (which holds the previous
/// wind's matrices, or is empty at the first call; resize it when its size differs, e.g. with
/// [`crate::Assembler::assemble_into`] or [`crate::path::PathMatrices::matrices_at`]); it is
/// called once per wind speed, in order. Its errors come back unchanged; this module's errors
/// (singular `M`, …) come back as `E::from(StabilityError)` naming the wind speed.
///
/// Branch tracking follows the members with `Im lambda ≥ 0` (one per complex pair, and the
/// real eigenvalues): between consecutive winds they are matched by the assignment that
/// minimises the total distance to each branch's linear prediction (Hungarian algorithm).
///
/// Every buffer of the per-wind work (the matrices, the state matrix and its Schur form on the
/// stack for `m + n` in [`super::STATIC_DIMENSIONS`], the previous spectrum, the branch
/// tracker) is sized at the first wind and reused, so each further wind allocates only its
/// output record: the two vectors of its [`SweepPoint`], into which the spectrum and the
/// branches are written (when `fill` allocates nothing either).
pub fn sweep<E, F>(
    winds: &[f64],
    circulatory: Circulatory,
    mut fill: F,
) -> Result<Vec<SweepPoint>, E>
where
    E: From<StabilityError>,
    F: FnMut(f64, &mut Matrices) -> Result<(), E>,
{
    check_winds(winds)?;
    let mut workspace = SweepWorkspace::default();
    let mut matrices = Matrices::zeros(0);
    let mut points = Vec::with_capacity(winds.len());
    for &wind in winds {
        fill(wind, &mut matrices)?;
        points.push(workspace.point(&matrices, wind, circulatory)?);
    }
    Ok(points)
}

/// The buffers of the per-wind work of [`sweep`], reused from one wind to the next.
#[derive(Debug, Default)]
pub(crate) struct SweepWorkspace {
    /// The previous wind's spectrum block by block, where the next one starts from.
    history: SpectrumHistory,
    /// The members of the spectrum with `Im lambda ≥ 0` (1/s).
    upper: Vec<Complex<f64>>,
    tracker: BranchTracker,
    /// A record handed back ([`Self::recycle`]) whose vectors the next one reuses.
    spare: Option<SweepPoint>,
}

impl SweepWorkspace {
    /// The spectrum of `matrices` at `wind` (m/s), tracked, as the record of the sweep,
    /// written straight into its two vectors: those of the record last handed back
    /// ([`Self::recycle`]), else allocated at exactly their length. The workspace's own
    /// buffers allocate only while they grow (at the first wind).
    pub(crate) fn point<E: From<StabilityError>>(
        &mut self,
        matrices: &Matrices,
        wind: f64,
        circulatory: Circulatory,
    ) -> Result<SweepPoint, E> {
        self.tracked_point(wind, 2 * matrices.dim(), |values, history| {
            spectrum_into(matrices, circulatory, values, history)
        })
    }

    /// [`Self::point`] for the setting `circulatory` of the state rows `rows` of the
    /// matrices at `wind` (m/s), filled once for every setting analysed.
    pub(crate) fn point_of_rows<E: From<StabilityError>>(
        &mut self,
        rows: &StateRows,
        wind: f64,
        circulatory: Circulatory,
    ) -> Result<SweepPoint, E> {
        self.tracked_point(wind, 2 * rows.coords(), |values, history| {
            spectrum_of_rows_into(rows, circulatory, values, history)
        })
    }

    /// The record at `wind` of the spectrum (`states` eigenvalues) that `spectrum` writes,
    /// from the previous wind's in the history, tracked.
    fn tracked_point<E: From<StabilityError>>(
        &mut self,
        wind: f64,
        states: usize,
        spectrum: impl FnOnce(
            &mut Vec<Complex<f64>>,
            &mut SpectrumHistory,
        ) -> Result<(), StabilityError>,
    ) -> Result<SweepPoint, E> {
        let (mut eigenvalues, mut tracked) = match self.spare.take() {
            Some(spare) => (spare.eigenvalues, spare.tracked),
            None => (Vec::with_capacity(states), Vec::new()),
        };
        spectrum(&mut eigenvalues, &mut self.history).map_err(|e| E::from(e.at_wind(wind)))?;
        self.upper.clear();
        self.upper
            .extend(eigenvalues.iter().copied().filter(|l| l.im >= 0.0));
        self.tracker.reserve(states);
        tracked.clear();
        tracked.reserve_exact(self.upper.len());
        self.tracker.track_into(wind, &self.upper, &mut tracked);
        Ok(SweepPoint {
            wind,
            max_re: eigenvalues.first().map_or(f64::NEG_INFINITY, |l| l.re),
            eigenvalues,
            tracked,
        })
    }

    /// Hands back a record no longer needed, whose vectors the next [`Self::point`] reuses.
    pub(crate) fn recycle(&mut self, point: SweepPoint) {
        self.spare = Some(point);
    }
}

/// What one evaluation during a refinement found at its wind speed.
#[derive(Debug, Clone)]
struct Detail {
    /// The followed eigenvalue (1/s).
    lambda: Complex<f64>,
    /// `max Re lambda` of the whole spectrum (1/s).
    max_re: f64,
    /// Eigenvectors of `lambda` and `dlambda/dU`, once computed (not at sweep ends).
    pair: Option<(Eigenpair, Option<Complex<f64>>)>,
}

/// Everything needed to evaluate the spectrum away from the grid: a pure function of the
/// wind, whatever refinements were made before (`matrices` is only a buffer that `fill`
/// overwrites; within one refinement each spectrum is polished from the one before,
/// certified to the accuracy of the QR iteration, [`eigenvalues_held`]).
pub(crate) struct Evaluator<'a, F> {
    circulatory: Circulatory,
    /// The winds `fill` may be called at (m/s): the sweep's first and last.
    range: (f64, f64),
    fill: &'a mut F,
    /// The matrices of the last evaluation, reused as the buffer `fill` writes into.
    matrices: Matrices,
    /// Their rate `d/dU` along the path, where the last evaluation asked for it and `fill`
    /// has it exactly.
    rate: Matrices,
    /// The last evaluation's spectrum, the estimates of the next.
    held: SpectrumHistory,
}

impl<'a, F> Evaluator<'a, F> {
    /// An evaluator of the matrices that `fill` writes, for refinements inside `range`
    /// (m/s: the first and last wind of the sweep, which `fill` may be called up to; the
    /// differences in `U` shrink near its ends).
    pub(crate) fn new(circulatory: Circulatory, range: (f64, f64), fill: &'a mut F) -> Self {
        Self {
            circulatory,
            range,
            fill,
            matrices: Matrices::zeros(0),
            rate: Matrices::zeros(0),
            held: SpectrumHistory::default(),
        }
    }

    /// Starts a refinement: the next spectrum is computed afresh, so that a refinement's
    /// numbers never depend on what was evaluated before it.
    fn begin_refinement(&mut self) {
        self.held = SpectrumHistory::default();
    }

    /// The spectrum of `a`, the state matrix at `wind` (m/s), from the last one's of the
    /// same refinement ([`eigenvalues_held`]); errors tagged with the wind.
    fn spectrum_at<E: From<StabilityError>>(
        &mut self,
        a: &DMatrix<f64>,
        wind: f64,
    ) -> Result<Eigenvalues, E> {
        eigenvalues_held(a, &mut self.held).map_err(|e| E::from(e.at_wind(wind)))
    }

    /// The state matrix at `wind` (m/s) from the caller's matrices, errors tagged with the
    /// wind.
    fn state_matrix_at<E>(&mut self, wind: f64) -> Result<DMatrix<f64>, E>
    where
        E: From<StabilityError>,
        F: WindMatrices<E>,
    {
        self.fill.fill(wind, &mut self.matrices)?;
        state_matrix(&self.matrices, self.circulatory).map_err(|e| E::from(e.at_wind(wind)))
    }

    /// [`Self::state_matrix_at`], with the rate of the matrices in `U` kept in `self.rate`
    /// where `fill` has it exactly (then true).
    fn state_matrix_and_rate_at<E>(&mut self, wind: f64) -> Result<(DMatrix<f64>, bool), E>
    where
        E: From<StabilityError>,
        F: WindMatrices<E>,
    {
        let exact = self
            .fill
            .fill_with_rate(wind, &mut self.matrices, &mut self.rate)?;
        let a =
            state_matrix(&self.matrices, self.circulatory).map_err(|e| E::from(e.at_wind(wind)))?;
        Ok((a, exact))
    }

    /// The eigenvalue nearest `estimate` at `wind`, with eigenvectors and `dlambda/dU`.
    fn near<E>(&mut self, wind: f64, estimate: Complex<f64>) -> Result<Sample<Detail>, E>
    where
        E: From<StabilityError>,
        F: WindMatrices<E>,
    {
        let (a, exact) = self.state_matrix_and_rate_at(wind)?;
        let spectrum = self.spectrum_at::<E>(&a, wind)?;
        let nearest = spectrum
            .upper_half()
            .min_by(|x, y| (x - estimate).norm().total_cmp(&(y - estimate).norm()))
            .unwrap_or(estimate);
        self.sample_at(wind, &a, exact, nearest, spectrum.max_re())
    }

    /// The eigenvalue with the largest real part at `wind`, with eigenvectors.
    fn leading<E>(&mut self, wind: f64) -> Result<Sample<Detail>, E>
    where
        E: From<StabilityError>,
        F: WindMatrices<E>,
    {
        let (a, exact) = self.state_matrix_and_rate_at(wind)?;
        let spectrum = self.spectrum_at::<E>(&a, wind)?;
        let leading = spectrum.leading().unwrap_or_default();
        let mut sample = self.sample_at(wind, &a, exact, leading, spectrum.max_re())?;
        sample.value = spectrum.max_re();
        sample.slope = None;
        Ok(sample)
    }

    /// `max Re lambda` at `wind`, without eigenvectors (for the secant on `max Re lambda`).
    fn max_re<E>(&mut self, wind: f64) -> Result<Sample<Detail>, E>
    where
        E: From<StabilityError>,
        F: WindMatrices<E>,
    {
        let a = self.state_matrix_at(wind)?;
        let spectrum = self.spectrum_at::<E>(&a, wind)?;
        let leading = spectrum.leading().unwrap_or_default();
        Ok(Sample {
            x: wind,
            value: spectrum.max_re(),
            slope: None,
            value_tolerance: growth_rate_tolerance(leading.norm()),
            data: Detail {
                lambda: leading,
                max_re: spectrum.max_re(),
                pair: None,
            },
        })
    }

    /// Eigenvectors, `dlambda/dU` and the polished value of `estimate`, an eigenvalue of `a`
    /// (the state matrix of `self.matrices`) taken from its Schur form; `exact` where
    /// `self.rate` holds the exact rate of the matrices at `wind`.
    fn sample_at<E>(
        &mut self,
        wind: f64,
        a: &DMatrix<f64>,
        exact: bool,
        estimate: Complex<f64>,
        max_re: f64,
    ) -> Result<Sample<Detail>, E>
    where
        E: From<StabilityError>,
        F: WindMatrices<E>,
    {
        let mut pair = eigenpair(a, estimate).map_err(|e| E::from(e.at_wind(wind)))?;
        if estimate.im == 0.0 {
            // `estimate` is a real eigenvalue of the Schur form: keep it real (frequency 0),
            // not with the round-off imaginary part of the complex Rayleigh quotient.
            pair.value.im = 0.0;
        }
        let dlambda = if exact {
            EigenvalueChange::new(&pair, &self.matrices.m)
                .map(|change| change.along(&self.rate, self.circulatory))
                .filter(|d| d.re.is_finite() && d.im.is_finite())
        } else {
            let da = self.derivative_of_state_matrix(wind)?;
            eigenvalue_derivative(&pair, &da)
        };
        Ok(Sample {
            x: wind,
            value: pair.value.re,
            slope: dlambda.map(|d| d.re),
            value_tolerance: growth_rate_tolerance(pair.value.norm()),
            data: Detail {
                lambda: pair.value,
                max_re,
                pair: Some((pair, dlambda)),
            },
        })
    }

    /// `dA/dU` (1/s per m/s) by a central difference of the state matrix in `U`, or by the
    /// one-sided second-order difference (`(∓3 A(U) ± 4 A(U ± h) ∓ A(U ± 2h)) / 2h`) where the
    /// central one would leave the sweep's range (never below its first wind, so never a
    /// negative wind).
    fn derivative_of_state_matrix<E>(&mut self, wind: f64) -> Result<DMatrix<f64>, E>
    where
        E: From<StabilityError>,
        F: WindMatrices<E>,
    {
        let (lo, hi) = self.range;
        // At most a tenth of the distance to the nearer end of the range (where the leg of
        // the path may end at a fold: its equilibria then vary like the square root of that
        // distance, and a wider difference would miss the slope), but no less than a
        // thousandth of the usual step (round-off).
        let usual = DIFFERENCE_STEP * wind.abs().max(1.0);
        let room = (wind - lo).min(hi - wind);
        let h = (0.1 * room).clamp(1e-3 * usual, usual);
        if wind - h >= lo && wind + h <= hi {
            let above = self.state_matrix_at(wind + h)?;
            let below = self.state_matrix_at(wind - h)?;
            return Ok((above - below) / (2.0 * h));
        }
        let direction = if wind - h < lo { 1.0 } else { -1.0 };
        let step = direction * h;
        let here = self.state_matrix_at(wind)?;
        let one = self.state_matrix_at(wind + step)?;
        let two = self.state_matrix_at(wind + 2.0 * step)?;
        Ok((one * 4.0 - here * 3.0 - two) / (2.0 * step))
    }
}

/// A grid sample of one branch (no eigenvectors yet).
fn grid_sample(wind: f64, lambda: Complex<f64>, max_re: f64) -> Sample<Detail> {
    Sample {
        x: wind,
        value: lambda.re,
        slope: None,
        value_tolerance: growth_rate_tolerance(lambda.norm()),
        data: Detail {
            lambda,
            max_re,
            pair: None,
        },
    }
}

/// The branch's value at `wind`, linearly interpolated between the bracket ends.
fn interpolate(wind: f64, a: &Sample<Detail>, b: &Sample<Detail>) -> Complex<f64> {
    if a.x == b.x {
        return a.data.lambda;
    }
    let t = (wind - a.x) / (b.x - a.x);
    a.data.lambda + (b.data.lambda - a.data.lambda) * t
}

/// Turns a refined sample into a [`HopfPoint`], computing eigenvectors if still missing.
fn hopf_point<E, F>(
    sample: Sample<Detail>,
    kind: CrossingKind,
    branch: Option<usize>,
    evaluator: &mut Evaluator<'_, F>,
) -> Result<HopfPoint, E>
where
    E: From<StabilityError>,
    F: WindMatrices<E>,
{
    let sample = match sample.data.pair {
        Some(_) => sample,
        None => evaluator.near(sample.x, sample.data.lambda)?,
    };
    let Detail {
        lambda,
        max_re,
        pair,
    } = sample.data;
    let Some((pair, dlambda)) = pair else {
        return Err(StabilityError::NoConvergence {
            what: "eigenvector computation at a refined crossing",
        }
        .at_wind(sample.x)
        .into());
    };
    let dofs = pair.right.len() / 2;
    Ok(HopfPoint {
        wind: sample.x,
        kind,
        frequency: lambda.im.abs(),
        eigenvalue: lambda,
        mode: pair.mode(dofs),
        branch,
        max_re,
        re_slope: dlambda.map(|d| d.re),
        bifurcation: if lambda.im == 0.0 {
            Bifurcation::Divergence
        } else {
            Bifurcation::Hopf
        },
        phi: None,
        jump_to_phi: None,
        leg: None,
    })
}

/// The direction of a change from `before` to `after` (1/s), if the sign (`> 0`) changes.
fn crossing(before: f64, after: f64) -> Option<CrossingKind> {
    match (before > 0.0, after > 0.0) {
        (false, true) => Some(CrossingKind::Loses),
        (true, false) => Some(CrossingKind::Regains),
        _ => None,
    }
}

/// Every crossing of `Re lambda = 0` by a complex pair tracked in `sweep`, refined by Newton
/// on `Re lambda` of that branch (slope from eigenvectors) safeguarded by bisection, in
/// increasing wind.
fn branch_crossings<E, F>(
    sweep: &[SweepPoint],
    evaluator: &mut Evaluator<'_, F>,
) -> Result<Vec<HopfPoint>, E>
where
    E: From<StabilityError>,
    F: WindMatrices<E>,
{
    let mut found = Vec::new();
    for (k, pair) in sweep.windows(2).enumerate() {
        let earlier = &sweep[k.saturating_sub(EARLIER_POINTS)..k];
        found.extend(window_branch_crossings(
            earlier, &pair[0], &pair[1], evaluator,
        )?);
    }
    Ok(found)
}

/// How many sweep points before a step [`window_branch_crossings`] takes, besides the step's
/// own two: a crossing branch's values at all of them give the cubic whose root is the first
/// refinement point.
pub(crate) const EARLIER_POINTS: usize = solve::INTERPOLATION_POINTS - 2;

/// The first point at which the crossing of `Re lambda = 0` by the branch of `member` (at
/// `after`; `previous` at `before`) is evaluated: the root of the polynomial through the
/// branch's `Re lambda` at both and at the `earlier` points (in increasing wind) where it is
/// followed without a break, by [`solve::interpolated_root`]; `None` (the secant then) where
/// that is not inside the step.
fn first_refinement_point(
    earlier: &[SweepPoint],
    (before, previous): (&SweepPoint, &TrackedEigenvalue),
    (after, member): (&SweepPoint, &TrackedEigenvalue),
) -> Option<f64> {
    let mut points = [(0.0, 0.0); solve::INTERPOLATION_POINTS];
    points[0] = (after.wind, member.value.re);
    points[1] = (before.wind, previous.value.re);
    let mut count = 2;
    for point in earlier.iter().rev().take(EARLIER_POINTS) {
        let Some(t) = point.tracked.iter().find(|t| t.branch == member.branch) else {
            break;
        };
        if t.value.im <= 0.0 {
            break;
        }
        points[count] = (point.wind, t.value.re);
        count += 1;
    }
    solve::interpolated_root(&points[..count], before.wind, after.wind)
}

/// The tracked complex pairs whose `Re lambda` changes sign between the consecutive sweep
/// points `before` and `after`: each as its value at both ends, its branch id and the
/// direction of the change. Evaluates nothing.
fn window_candidates<'s>(
    before: &'s SweepPoint,
    after: &'s SweepPoint,
) -> impl Iterator<Item = (&'s TrackedEigenvalue, &'s TrackedEigenvalue, CrossingKind)> {
    after.tracked.iter().filter_map(move |member| {
        let previous = before.tracked.iter().find(|t| t.branch == member.branch)?;
        if previous.value.im <= 0.0 || member.value.im <= 0.0 {
            return None;
        }
        if is_marginal_at_rest(before.wind, previous.value) {
            return None;
        }
        let kind = crossing(previous.value.re, member.value.re)?;
        Some((previous, member, kind))
    })
}

/// True when [`window_branch_crossings`] of `before`–`after` has a bracket to refine, i.e.
/// it evaluates the matrices somewhere between them (and up to the reach of [`Evaluator`]'s
/// differences beyond).
pub(crate) fn window_has_branch_bracket(before: &SweepPoint, after: &SweepPoint) -> bool {
    window_candidates(before, after).next().is_some()
}

/// True when `max Re lambda` changes sign between the consecutive sweep points `before` and
/// `after`, so that [`window_stability_change`] finds a change of stability there.
pub(crate) fn window_has_stability_change(before: &SweepPoint, after: &SweepPoint) -> bool {
    let marginal = before
        .eigenvalues
        .first()
        .is_some_and(|&leading| is_marginal_at_rest(before.wind, leading));
    !marginal && crossing(before.max_re, after.max_re).is_some()
}

/// The branch crossings refined between the consecutive sweep points `before` and `after`
/// (one grid step), in increasing wind: what [`critical_speeds`] finds in that step. `earlier`
/// holds the sweep points before it (the last [`EARLIER_POINTS`] at most, in increasing
/// wind), which place the first refinement point ([`first_refinement_point`]).
pub(crate) fn window_branch_crossings<E, F>(
    earlier: &[SweepPoint],
    before: &SweepPoint,
    after: &SweepPoint,
    evaluator: &mut Evaluator<'_, F>,
) -> Result<Vec<HopfPoint>, E>
where
    E: From<StabilityError>,
    F: WindMatrices<E>,
{
    let mut found = Vec::new();
    for (previous, member, kind) in window_candidates(before, after) {
        let low = grid_sample(before.wind, previous.value, before.max_re);
        let high = grid_sample(after.wind, member.value, after.max_re);
        let first = first_refinement_point(earlier, (before, previous), (after, member));
        evaluator.begin_refinement();
        let refined = refine_crossing(low, high, first, |wind, a, b| {
            evaluator.near(wind, interpolate(wind, a, b))
        })?;
        if !refined.is_small_enough() {
            // The eigenvalue nearest the branch's estimate jumped to another branch inside
            // the bracket (two branches close together): no crossing of this branch lies
            // there to refine, only the jump.
            continue;
        }
        found.push(hopf_point(refined, kind, Some(member.branch), evaluator)?);
    }
    found.sort_by(|x, y| x.wind.total_cmp(&y.wind));
    Ok(found)
}

/// The branch crossing in `[low, high]` (m/s) of the given kind where `max Re lambda` itself
/// vanishes, if any.
fn matching_branch(
    branches: &[HopfPoint],
    low: f64,
    high: f64,
    kind: CrossingKind,
) -> Option<&HopfPoint> {
    branches
        .iter()
        .filter(|h| h.kind == kind && h.wind >= low && h.wind <= high)
        .filter(|h| h.max_re.abs() <= GROWTH_RATE_TOLERANCE * h.eigenvalue.norm().max(1.0))
        .min_by(|x, y| x.max_re.abs().total_cmp(&y.max_re.abs()))
}

/// The changes of stability of the equilibrium: each sign change of `max Re lambda` between
/// consecutive grid winds, refined to the branch crossing found there or, if none, by the
/// secant/bisection on `max Re lambda` itself.
fn stability_changes<E, F>(
    sweep: &[SweepPoint],
    branches: &[HopfPoint],
    evaluator: &mut Evaluator<'_, F>,
) -> Result<Vec<HopfPoint>, E>
where
    E: From<StabilityError>,
    F: WindMatrices<E>,
{
    let mut critical = Vec::new();
    for pair in sweep.windows(2) {
        critical.extend(window_stability_change(
            &pair[0], &pair[1], branches, evaluator,
        )?);
    }
    Ok(critical)
}

/// The change of stability between the consecutive sweep points `before` and `after`, if
/// `max Re lambda` changes sign there ([`window_has_stability_change`]): the branch crossing
/// of `branches` (in increasing wind; those of the step and of its neighbours suffice) in the
/// step where `max Re lambda` vanishes or, if none, the zero of `max Re lambda` itself.
pub(crate) fn window_stability_change<E, F>(
    before: &SweepPoint,
    after: &SweepPoint,
    branches: &[HopfPoint],
    evaluator: &mut Evaluator<'_, F>,
) -> Result<Option<HopfPoint>, E>
where
    E: From<StabilityError>,
    F: WindMatrices<E>,
{
    if !window_has_stability_change(before, after) {
        return Ok(None);
    }
    let Some(kind) = crossing(before.max_re, after.max_re) else {
        return Ok(None);
    };
    if let Some(found) = matching_branch(branches, before.wind, after.wind, kind) {
        return Ok(Some(found.clone()));
    }
    evaluator.begin_refinement();
    let low = evaluator.max_re(before.wind)?;
    let high = evaluator.max_re(after.wind)?;
    let refined = refine_crossing(low, high, None, |wind, _, _| evaluator.max_re(wind))?;
    let leading = evaluator.leading(refined.x)?;
    Ok(Some(hopf_point(leading, kind, None, evaluator)?))
}

/// The refined crossings of a sweep made by [`sweep`] with the same `circulatory` and `fill`
/// (docs/model.md §7): `critical`, the zeros of `max Re lambda(U)` (kind `loses` − to +,
/// `regains` + to −), and `branches`, every crossing of `Re lambda = 0` by a tracked complex
/// pair, even while another branch is unstable.
///
/// Each is bracketed by consecutive grid winds and refined until the bracket is below
/// `1e-12 U` and `|Re lambda| ≤ 1e-13 max(1, |lambda|)` (1/s) at the returned wind: Newton on
/// `Re lambda` of the tracked branch with `dlambda/dU = y^H (dA/dU) x / (y^H x)` (left and
/// right eigenvectors by inverse iteration; `dA/dU` exact where `fill` gives the rate
/// ([`WindMatrices::fill_with_rate`]: one evaluation per step), else by a central difference
/// in `U`, three calls of `fill` per step), safeguarded by bisection. A critical point is the branch crossing
/// in its bracket where `max Re lambda` vanishes; where there is none (e.g. a real eigenvalue
/// crosses zero, a divergence), `max Re lambda` itself is refined by secant and bisection.
/// The sweep is not repeated: only refinement points are evaluated.
///
/// Two crossings hidden inside one grid step (e.g. stability lost and regained between two
/// grid winds) are not seen by `critical`; refine the grid to find them.
pub fn critical_speeds<E, F>(
    sweep: &[SweepPoint],
    circulatory: Circulatory,
    mut fill: F,
) -> Result<Crossings, E>
where
    E: From<StabilityError>,
    F: WindMatrices<E>,
{
    let range = match (sweep.first(), sweep.last()) {
        (Some(a), Some(b)) => (a.wind, b.wind),
        _ => (0.0, 0.0),
    };
    let mut evaluator = Evaluator::new(circulatory, range, &mut fill);
    let branches = branch_crossings(sweep, &mut evaluator)?;
    let critical = stability_changes(sweep, &branches, &mut evaluator)?;
    Ok(Crossings { critical, branches })
}

/// True at `U = 0` for an eigenvalue whose real part is zero to the tolerance of a refined
/// crossing: without damping (`xi = 0`) the equilibrium at rest is marginally stable, and a
/// crossing at `U = 0` itself is not reported (docs/model.md §7).
fn is_marginal_at_rest(wind: f64, lambda: Complex<f64>) -> bool {
    wind == 0.0 && lambda.re.abs() <= growth_rate_tolerance(lambda.norm())
}

/// `|Re lambda|` (1/s) accepted at a refined crossing of an eigenvalue of modulus `modulus`
/// (1/s): [`GROWTH_RATE_TOLERANCE`] below 1/s, relative above (docs/model.md §7).
fn growth_rate_tolerance(modulus: f64) -> f64 {
    GROWTH_RATE_TOLERANCE * modulus.max(1.0)
}

/// A failure inside a refinement: the caller's `fill`, or the solver.
enum Failure<E> {
    Caller(E),
    Solve(SolveError),
}

impl<E> From<SolveError> for Failure<E> {
    fn from(e: SolveError) -> Self {
        Failure::Solve(e)
    }
}

/// The zero of `Re lambda` (or `max Re lambda`) between two samples of opposite sign, to the
/// tolerances of docs/model.md §7: the bracket below `1e-12 U`, `|Re lambda|` below
/// [`growth_rate_tolerance`], by [`crate::solve::refine`] from `first` where given (inside
/// the bracket).
fn refine_crossing<E, F>(
    low: Sample<Detail>,
    high: Sample<Detail>,
    first: Option<f64>,
    mut evaluate: F,
) -> Result<Sample<Detail>, E>
where
    E: From<StabilityError>,
    F: FnMut(f64, &Sample<Detail>, &Sample<Detail>) -> Result<Sample<Detail>, E>,
{
    let tolerance = Tolerance::relative(WIND_TOLERANCE, 1e-6);
    solve::refine(low, high, first, tolerance, |x, a, b| {
        evaluate(x, a, b).map_err(Failure::Caller)
    })
    .map_err(|failure| match failure {
        Failure::Caller(e) => e,
        Failure::Solve(e) => E::from(StabilityError::refinement(e)),
    })
}
