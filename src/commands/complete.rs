//! `gallop complete CASE [--wind U] [--load B3]` (SPEC §8, issue 6) and the complete-model
//! section of `analyse`: the complete equations (7)–(8) against the reduced model — static
//! response, out-of-plane normal modes, the self-adjointness check, the quasi-static-twist
//! ratios, and the complete model's critical speeds beside the Galerkin ones (the Galerkin
//! side from the case's stability analysis on its wind grid).

use super::analysis::CaseAnalysis;
use super::{checked_wind, print_json};
use crate::assemblers;
use crate::cli::Format;
use crate::complete_report::{
    AgreementReport, BoundaryLayerReport, CompleteReport, CompleteRunReport, ConvergenceReport,
    CriticalComparison, CriticalModeReport, GridReport, ModesReport, ProfileReport, StaticReport,
};
use crate::output_dir::OutputDir;
use crate::plot::{Plot, Series, Stroke};
use crate::report::SectionReport;
use anyhow::{Result, bail};
use gallop_complete::band::C64;
use gallop_complete::{
    CompleteCritical, CompleteModel, CriticalOptions, Grid, NormalModes, Profile, SelfAdjointness,
    StaticConvergence, StaticResponse, TwistInertiaRatios, boundary_layer_length, critical_speed,
    drag_load, polar_inertia, self_adjointness, static_convergence, twist_inertia_ratios,
};
use gallop_model::Case;
use gallop_model::analysis::at_wind;
use gallop_model::stability::{Analysis, CrossingKind, HopfPoint};
use std::sync::{Mutex, PoisonError};

/// `J1` of the quasi-static-twist limit, as a fraction of the case's (SPEC §8: "`J1` a
/// thousand times smaller").
const QUASI_STATIC_FACTOR: f64 = 1e-3;

/// The static load (N/m) used where the drag is zero (no wind) and no `--load` is given: the
/// response is linear in `b3`, so a unit load shows its shape.
const UNIT_LOAD: f64 = 1.0;

/// `J1` factors of `analyse`'s critical speed against `J1` (from `J1/1000` to `2 J1`).
const POLAR_INERTIA_FACTORS: [f64; 6] = [QUASI_STATIC_FACTOR, 0.25, 0.5, 1.0, 1.5, 2.0];

/// Prints the complete-model check of `case` at wind `wind` (m/s), static load `load` (N/m;
/// default the drag there).
pub fn run(case: &Case, wind: f64, load: Option<f64>, format: Format) -> Result<()> {
    if format == Format::Csv {
        bail!("--format csv is not available for `complete`; use table or json");
    }
    let wind = checked_wind(wind)?;
    let load = load.map(checked_load).transpose()?;
    let assembler = assemblers::choose(&case.trial, None)?;
    let analysis = CaseAnalysis::new(case, assembler.as_ref())?;
    let with = analysis.analyse(true)?;
    let without = analysis.analyse(false)?;
    let study = CompleteStudy::new(case, wind, load, &with, &without)?;
    let report = study.report(case, assembler.name());
    match format {
        Format::Json => print_json(&report),
        Format::Table | Format::Csv => {
            print!("{}", report.table());
            Ok(())
        }
    }
}

/// A `--load` given on the command line: finite and non-zero (N/m).
fn checked_load(load: f64) -> Result<f64> {
    if load.is_finite() && load != 0.0 {
        Ok(load)
    } else {
        bail!("--load {load} is invalid: the static load b3 must be a finite non-zero number (N/m)")
    }
}

/// One complete-model critical-speed computation (SPEC §8) and the Galerkin point it continues.
struct Run {
    /// `default`, `quasi_static` or `no_circulatory` (see [`CompleteRunReport::setting`]).
    setting: &'static str,
    /// Polar inertia used (kg m).
    polar_inertia: f64,
    /// `H` kept.
    with_circulatory: bool,
    /// The first Galerkin point where stability is lost, if any.
    galerkin: Option<HopfPoint>,
    /// The outcome; `None` when there is no Galerkin point to continue.
    outcome: Option<Result<CompleteCritical, String>>,
}

impl Run {
    /// Computes the complete critical speed continuing `galerkin` with `J1 = polar_inertia`.
    fn compute(
        case: &Case,
        setting: &'static str,
        polar_inertia: f64,
        with_circulatory: bool,
        galerkin: Option<&HopfPoint>,
    ) -> Result<Self> {
        let mut options = CriticalOptions::for_case(case)?;
        options.polar_inertia = polar_inertia;
        options.with_circulatory = with_circulatory;
        let outcome =
            galerkin.map(|g| critical_speed(case, g, &options).map_err(|e| e.to_string()));
        Ok(Run {
            setting,
            polar_inertia,
            with_circulatory,
            galerkin: galerkin.cloned(),
            outcome,
        })
    }

    /// The complete result, if it succeeded.
    fn ok(&self) -> Option<&CompleteCritical> {
        self.outcome.as_ref().and_then(|o| o.as_ref().ok())
    }

    /// The warning of a failed computation.
    fn warning(&self) -> Option<String> {
        match &self.outcome {
            Some(Err(e)) => Some(format!(
                "the complete model's critical speed ({}, J1 = {:.4e} kg m) could not be \
                 computed: {e}",
                self.setting, self.polar_inertia
            )),
            _ => None,
        }
    }

    /// Its JSON report.
    fn report(&self) -> CompleteRunReport {
        let outcome = match &self.outcome {
            Some(Ok(c)) => Ok(c),
            Some(Err(e)) => Err(e.clone()),
            None => Err(
                "the Galerkin analysis never loses stability on the case's wind grid".to_string(),
            ),
        };
        CompleteRunReport::new(
            self.setting,
            self.polar_inertia,
            self.with_circulatory,
            self.galerkin.as_ref().map(|g| (g.wind, g.frequency)),
            outcome,
        )
    }
}

/// `f` of each job, in order, on up to as many threads as the machine has cores (the
/// complete-model computations are independent and each takes a fraction of a second).
fn in_parallel<T: Send, R: Send>(jobs: Vec<T>, f: impl Fn(T) -> R + Sync) -> Vec<R> {
    let count = jobs.len();
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, count.max(1));
    let queue = Mutex::new(jobs.into_iter().enumerate());
    let done = Mutex::new(Vec::with_capacity(count));
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                loop {
                    let next = queue.lock().unwrap_or_else(PoisonError::into_inner).next();
                    let Some((i, job)) = next else { break };
                    let result = f(job);
                    done.lock()
                        .unwrap_or_else(PoisonError::into_inner)
                        .push((i, result));
                }
            });
        }
    });
    let mut done = done.into_inner().unwrap_or_else(PoisonError::into_inner);
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, r)| r).collect()
}

/// The first point where the Galerkin analysis loses stability.
fn first_loss(analysis: &Analysis) -> Option<&HopfPoint> {
    analysis
        .critical
        .iter()
        .find(|c| c.kind == CrossingKind::Loses)
}

/// Everything the complete-model check computes for one case (SPEC §8).
pub struct CompleteStudy {
    /// Wind speed of the static, modal and ratio checks (m/s).
    wind: f64,
    /// The case's `J1` (kg m).
    polar_inertia: f64,
    /// See [`StaticReport::load_source`].
    load_source: &'static str,
    statics: StaticResponse,
    modes: NormalModes,
    adjoint: SelfAdjointness,
    ratios: TwistInertiaRatios,
    convergence: StaticConvergence,
    grid: Grid,
    layer: f64,
    points: usize,
    dofs: usize,
    state_warnings: Vec<String>,
    /// `default`, `quasi_static`, `no_circulatory`, in that order.
    runs: [Run; 3],
}

impl CompleteStudy {
    /// The complete-model check of `case` at `wind` (m/s) with the static load `load` (N/m;
    /// default the drag at `wind`, or 1 N/m where it is zero), the critical speeds continuing
    /// the first losses of stability of the Galerkin analyses `with` and `without` `H`.
    pub fn new(
        case: &Case,
        wind: f64,
        load: Option<f64>,
        with: &Analysis,
        without: &Analysis,
    ) -> Result<Self> {
        let point = at_wind(case, wind)?;
        let state = &point.state;
        let grid = Grid::default();
        let model = CompleteModel::new(case, state, grid)?;
        let (load, load_source) = match load {
            Some(b3) => (b3, "given"),
            None => match drag_load(case, state)? {
                b3 if b3 != 0.0 => (b3, "drag"),
                _ => (UNIT_LOAD, "unit"),
            },
        };
        let j1 = polar_inertia(case)?;
        let jobs = vec![
            ("default", j1, true, first_loss(with)),
            (
                "quasi_static",
                QUASI_STATIC_FACTOR * j1,
                true,
                first_loss(with),
            ),
            ("no_circulatory", j1, false, first_loss(without)),
        ];
        let runs = in_parallel(jobs, |(setting, j1, h, g)| {
            Run::compute(case, setting, j1, h, g)
        })
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
        let Ok(runs) = <[Run; 3]>::try_from(runs) else {
            bail!("the complete-model critical speeds were not all computed");
        };
        Ok(CompleteStudy {
            wind,
            polar_inertia: j1,
            load_source,
            statics: model.static_response(load)?,
            modes: model.normal_modes()?,
            adjoint: self_adjointness(case, state)?,
            ratios: twist_inertia_ratios(case, state)?,
            convergence: static_convergence(case, &model, load)?,
            grid,
            layer: boundary_layer_length(case, state.tension),
            points: model.nodes().len(),
            dofs: model.dof_count(),
            state_warnings: state.warnings.clone(),
            runs,
        })
    }

    /// The JSON document (SPEC §8 keys), the Galerkin side from `assembler`.
    pub fn report(&self, case: &Case, assembler: &str) -> CompleteReport {
        let mut warnings = self.ratios.warnings.clone();
        warnings.extend(self.state_warnings.iter().cloned());
        warnings.extend(self.runs.iter().filter_map(Run::warning));
        let s = &self.statics;
        CompleteReport {
            wind: self.wind,
            statics: StaticReport {
                load: s.load,
                load_source: self.load_source,
                complete: ProfileReport::from(&s.complete),
                reduced: ProfileReport::from(&s.reduced),
                agreement: AgreementReport::from(&s.agreement),
                boundary_layer: BoundaryLayerReport::from(&s.layer),
            },
            modes: ModesReport::from(&self.modes),
            critical: self.critical(),
            self_adjointness_ratio: self.adjoint.ratio_sag,
            self_adjointness_ratio_span: self.adjoint.ratio_span,
            twist_inertia_ratio: self.ratios.ratio.clone(),
            twist_inertia_functions: self.ratios.names.clone(),
            warnings,
            grid: GridReport {
                first_element: self.grid.first_element,
                growth: self.grid.growth,
                max_element: self.grid.max_element,
                boundary_layer_length: self.layer,
                points: self.points,
                dofs: self.dofs,
                critical_points: self.runs[0].ok().map(|c| c.nodes),
                critical_dofs: self.runs[0].ok().map(|c| c.dofs),
                convergence: ConvergenceReport::from(&self.convergence),
            },
            trial: case.trial.names(),
            assembler: assembler.to_string(),
            section: SectionReport::of(case),
        }
    }

    /// The `critical` part of the report.
    fn critical(&self) -> CriticalComparison {
        let [default, quasi, no_h] = &self.runs;
        let galerkin = |r: &Run| r.galerkin.as_ref().map(|g| g.wind);
        let wind = |r: &Run| r.ok().map(|c| c.wind);
        let difference = |r: &Run| r.ok().map(|c| c.relative_difference);
        CriticalComparison {
            wind_galerkin: galerkin(default),
            wind_complete: wind(default),
            wind_complete_quasi_static: wind(quasi),
            wind_galerkin_no_circulatory: galerkin(no_h),
            wind_complete_no_circulatory: wind(no_h),
            relative_difference: difference(default),
            relative_difference_quasi_static: difference(quasi),
            relative_difference_no_circulatory: difference(no_h),
            polar_inertia: self.polar_inertia,
            polar_inertia_quasi_static: quasi.polar_inertia,
            runs: self.runs.iter().map(Run::report).collect(),
            mode: default.ok().map(CriticalModeReport::new),
        }
    }
}

/// Adds the complete-model files of `case` to `files` (`complete.json`, the plots of the
/// paper's Figs. 3–5 and the critical speed against `J1`, SPEC §8) and returns the lines of
/// `summary.txt` about them. A failure of the check is reported in those lines, not as an
/// error, so that the rest of the analysis is still written.
pub fn add_files(
    files: &mut OutputDir,
    case: &Case,
    assembler: &str,
    with: &Analysis,
    without: &Analysis,
) -> Result<String> {
    let study = match CompleteStudy::new(case, 0.0, None, with, without) {
        Ok(study) => study,
        Err(e) => {
            let line = format!("complete model (SPEC §8): the check failed: {e:#}\n");
            eprintln!("gallop: warning: {}", line.trim_end());
            return Ok(line);
        }
    };
    let report = study.report(case, assembler);
    files.add("complete.json", serde_json::to_string_pretty(&report)?);
    add_static_plots(files, &study.statics)?;
    add_mode_plots(files, &study.modes)?;
    if let Some(c) = study.runs[0].ok() {
        add_critical_mode_plots(files, c)?;
    }
    let sweep = PolarInertiaSweep::compute(case, &study, first_loss(with))?;
    files.add("complete_polar_inertia.csv", sweep.csv());
    files.add("complete_critical_vs_j1.svg", sweep.plot().to_svg()?);
    Ok(summary(&report, &sweep))
}

/// `summary.txt`'s complete-model section.
fn summary(report: &CompleteReport, sweep: &PolarInertiaSweep) -> String {
    let mut out = String::from("\ncomplete model (SPEC §8; details in complete.json):\n");
    for line in report.table().lines().skip(1) {
        out += &format!("  {line}\n");
    }
    out += &format!("  {}\n", sweep.description());
    out
}

/// Dots for the complete model, a line for the reduced one (paper Figs. 3–5), `y` scaled by
/// [`readable`].
fn compared_plot(title: String, name: &str, unit: &str, complete: Series, reduced: Series) -> Plot {
    readable(
        Plot {
            title,
            x_label: "s (m)".into(),
            y_label: String::new(),
            series: vec![complete, reduced],
            zero_line: true,
        },
        name,
        unit,
    )
}

/// Largest `|y|` below which [`readable`] rescales a plot.
const SMALL_VALUES: f64 = 1e-2;

/// `plot` with its `y` values multiplied by `10^-k` when they are all below
/// [`SMALL_VALUES`] (`10^k` the power of ten of the largest), so the axis labels show digits,
/// and the y-axis label `name (×1e{k} unit)` or `name (unit)`.
fn readable(mut plot: Plot, name: &str, unit: &str) -> Plot {
    let largest = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .map(|p| p.1.abs())
        .filter(|y| y.is_finite())
        .fold(0.0_f64, f64::max);
    if largest == 0.0 || largest >= SMALL_VALUES {
        plot.y_label = format!("{name} ({unit})");
        return plot;
    }
    let k = largest.log10().floor() as i32;
    let factor = 10f64.powi(-k);
    for p in plot.series.iter_mut().flat_map(|s| s.points.iter_mut()) {
        p.1 *= factor;
    }
    plot.y_label = format!("{name} (×1e{k} {unit})");
    plot
}

/// `(s, field)` pairs of a profile.
fn along(p: &Profile, field: impl Fn(&Profile) -> &[f64]) -> Vec<(f64, f64)> {
    p.s.iter().copied().zip(field(p).iter().copied()).collect()
}

/// The three fields of a profile with their names and units.
type FieldOf = fn(&Profile) -> &[f64];
const FIELDS: [(&str, &str, FieldOf); 3] = [
    ("w", "m", |p| &p.w),
    ("theta", "rad", |p| &p.theta),
    ("kappa2", "1/m", |p| &p.kappa2),
];

/// Paper Fig. 3: `complete_static_{w,theta,kappa2}.svg`.
fn add_static_plots(files: &mut OutputDir, s: &StaticResponse) -> Result<()> {
    for (name, unit, field) in FIELDS {
        let plot = compared_plot(
            format!("Static response to b3 = {:.4} N/m: {name}", s.load),
            name,
            unit,
            Series::new("complete model", along(&s.complete, field), Stroke::Dots),
            Series::new("reduced model", along(&s.reduced, field), Stroke::Solid),
        );
        files.add(&format!("complete_static_{name}.svg"), plot.to_svg()?);
    }
    Ok(())
}

/// Paper Fig. 4: `complete_mode_{1,2}_{w,theta,kappa2}.svg`.
fn add_mode_plots(files: &mut OutputDir, modes: &NormalModes) -> Result<()> {
    for (k, shape) in modes.shapes.iter().enumerate() {
        let Some(reduced) = &shape.reduced else {
            continue;
        };
        for (name, _, field) in FIELDS {
            let plot = compared_plot(
                format!(
                    "Out-of-plane mode {}: {name}; complete {:.5} rad/s, reduced {:.5} rad/s",
                    k + 1,
                    modes.omega_complete[k],
                    modes.omega_reduced[k]
                ),
                name,
                "normalised",
                Series::new(
                    "complete model",
                    along(&shape.complete, field),
                    Stroke::Dots,
                ),
                Series::new("reduced model", along(reduced, field), Stroke::Solid),
            );
            files.add(
                &format!("complete_mode_{}_{name}.svg", k + 1),
                plot.to_svg()?,
            );
        }
    }
    Ok(())
}

/// Paper Fig. 5: `complete_critical_mode_{v,w,theta}.svg`, real and imaginary parts.
fn add_critical_mode_plots(files: &mut OutputDir, c: &CompleteCritical) -> Result<()> {
    let m = &c.mode;
    let fields: [(&str, &[C64], &[C64]); 3] = [
        ("v", &m.v, &m.v_galerkin),
        ("w", &m.w, &m.w_galerkin),
        ("theta", &m.theta, &m.theta_galerkin),
    ];
    for (name, complete, galerkin) in fields {
        let part = |z: &[C64], f: fn(&C64) -> f64| {
            m.s.iter().copied().zip(z.iter().map(f)).collect::<Vec<_>>()
        };
        let plot = Plot {
            title: format!(
                "Critical mode, {name}: complete at {:.4} m/s, Galerkin at {:.4} m/s",
                c.wind, c.galerkin_wind
            ),
            x_label: "s (m)".into(),
            y_label: String::new(),
            series: vec![
                Series::new("Re, complete", part(complete, |z| z.re), Stroke::Dots),
                Series::new("Re, Galerkin", part(galerkin, |z| z.re), Stroke::Solid),
                Series::new("Im, complete", part(complete, |z| z.im), Stroke::Dots),
                Series::new("Im, Galerkin", part(galerkin, |z| z.im), Stroke::Dashed),
            ],
            zero_line: true,
        };
        let plot = readable(plot, name, "normalised");
        files.add(
            &format!("complete_critical_mode_{name}.svg"),
            plot.to_svg()?,
        );
    }
    Ok(())
}

/// The complete model's critical speed against `J1` (issue 6; not in the paper): one point per
/// factor of [`POLAR_INERTIA_FACTORS`], `H` kept, continuing the Galerkin critical point.
struct PolarInertiaSweep {
    /// The Galerkin critical speed (m/s), if stability is lost on the grid.
    galerkin: Option<f64>,
    /// `EI kappa² / omega_G²` (kg m), `kappa` at the Galerkin critical speed: the `J1` at
    /// which the twist mode's estimate `kappa sqrt(EI/J1)` (SPEC §8) equals the Galerkin
    /// critical frequency `omega_G`, where the followed branch is ill-defined.
    twist_crossing: Option<f64>,
    /// `(factor, J1 (kg m), outcome)` per point.
    points: Vec<(f64, f64, Result<CompleteCritical, String>)>,
}

impl PolarInertiaSweep {
    /// Computes the sweep, reusing the study's `default` and `quasi_static` results.
    fn compute(case: &Case, study: &CompleteStudy, galerkin: Option<&HopfPoint>) -> Result<Self> {
        let Some(g) = galerkin else {
            return Ok(PolarInertiaSweep {
                galerkin: None,
                twist_crossing: None,
                points: Vec::new(),
            });
        };
        let kappa = at_wind(case, g.wind)?.state.kappa;
        let twist_crossing = case.cable.ei * kappa * kappa / (g.frequency * g.frequency);
        let outcomes = in_parallel(POLAR_INERTIA_FACTORS.to_vec(), |factor| {
            let j1 = factor * study.polar_inertia;
            let reused = study.runs[..2]
                .iter()
                .find(|r| r.polar_inertia == j1)
                .and_then(|r| r.outcome.clone());
            let outcome = match reused {
                Some(o) => o,
                None => Run::compute(case, "sweep", j1, true, Some(g))?
                    .outcome
                    .unwrap_or_else(|| Err("no Galerkin point".into())),
            };
            Ok((factor, j1, outcome))
        });
        let points = outcomes.into_iter().collect::<Result<Vec<_>>>()?;
        Ok(PolarInertiaSweep {
            galerkin: Some(g.wind),
            twist_crossing: twist_crossing.is_finite().then_some(twist_crossing),
            points,
        })
    }

    /// The `J1` values whose computation failed.
    fn failed(&self) -> Vec<f64> {
        self.points
            .iter()
            .filter(|p| p.2.is_err())
            .map(|p| p.1)
            .collect()
    }

    /// `complete_polar_inertia.csv`: `j1_factor,polar_inertia,wind,relative_difference,
    /// frequency,error`.
    fn csv(&self) -> String {
        let mut out =
            String::from("j1_factor,polar_inertia,wind,relative_difference,frequency,error\n");
        for (factor, j1, outcome) in &self.points {
            match outcome {
                Ok(c) => {
                    out += &format!(
                        "{factor},{j1},{},{},{},\n",
                        c.wind, c.relative_difference, c.frequency
                    )
                }
                Err(e) => out += &format!("{factor},{j1},,,,\"{}\"\n", e.replace('"', "'")),
            }
        }
        out
    }

    /// One sentence for `summary.txt`.
    fn description(&self) -> String {
        let Some(g) = self.galerkin else {
            return "critical speed against J1: not computed (the Galerkin analysis never \
                    loses stability on the case's wind grid)"
                .into();
        };
        let done: Vec<String> = self
            .points
            .iter()
            .filter_map(|(f, _, o)| o.as_ref().ok().map(|c| format!("{f} J1: {:.4}", c.wind)))
            .collect();
        let mut text = format!(
            "critical speed against J1 (Galerkin {g:.4} m/s): {}",
            done.join(", ")
        );
        if let Some(j) = self.twist_crossing {
            text += &format!(
                "; kappa sqrt(EI/J1) equals the Galerkin critical frequency at J1 = {j:.3e} kg m, \
                 where the followed branch is ill-defined"
            );
        }
        let failed = self.failed();
        if !failed.is_empty() {
            text += &format!(
                "; skipped (computation failed) at J1 = {}",
                failed
                    .iter()
                    .map(|j| format!("{j:.3e}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        text
    }

    /// `complete_critical_vs_j1.svg`: complete as dots, the Galerkin value as a dashed line.
    fn plot(&self) -> Plot {
        let done: Vec<(f64, f64)> = self
            .points
            .iter()
            .filter_map(|(_, j1, o)| o.as_ref().ok().map(|c| (*j1, c.wind)))
            .collect();
        let (low, high) = done
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        let mut series = vec![Series::new("complete model", done, Stroke::Dots)];
        if let (Some(g), Some(first), Some(last)) =
            (self.galerkin, self.points.first(), self.points.last())
        {
            series.push(Series::new(
                "Galerkin (quasi-static twist)",
                vec![(first.1, g), (last.1, g)],
                Stroke::Dashed,
            ));
        }
        if let (Some(j), true) = (self.twist_crossing, low < high) {
            series.push(Series::new(
                "J1 where kappa sqrt(EI/J1) = Galerkin frequency",
                vec![(j, low), (j, high)],
                Stroke::Solid,
            ));
        }
        let failed = self.failed();
        let title = if failed.is_empty() {
            "Complete model's critical speed against J1 (H kept)".to_string()
        } else {
            format!(
                "Critical speed against J1; {} point(s) skipped (computation failed)",
                failed.len()
            )
        };
        Plot {
            title,
            x_label: "polar inertia J1 (kg m)".into(),
            y_label: "critical wind speed (m/s)".into(),
            series,
            zero_line: false,
        }
    }
}
