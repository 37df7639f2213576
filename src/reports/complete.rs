//! `gallop complete` and `analyse`'s `complete.json` (docs/cli.md, docs/model.md §8): the
//! complete model against the reduced one. Lengths are in m, angles in rad, frequencies in
//! rad/s, wind speeds in m/s.

use super::SectionReport;
use crate::assemblers::AssemblerKind;
use gallop_complete::study::{CompleteStudy, LoadSource, Run, Setting};
use gallop_complete::{
    Agreement, BoundaryLayer, CompleteCritical, CriticalModeShape, ModeShape, NormalModes, Profile,
    StaticConvergence,
};
use gallop_model::Case;
use gallop_model::stability::{Circulatory, CrossingKind};
use serde::Serialize;
use std::collections::BTreeMap;

/// Fields along the span (docs/model.md §8 `static` and mode shapes): `s` (m), `w` (m), `theta` (rad),
/// `kappa2 = −w'' + kappa theta` (1/m); mode shapes carry the same fields normalised.
#[derive(Debug, Serialize)]
pub struct ProfileReport {
    /// Abscissae (m): the complete model's mesh nodes, dense at the supports.
    pub s: Vec<f64>,
    /// Binormal displacement `w` (m).
    pub w: Vec<f64>,
    /// Twist `theta` (rad).
    pub theta: Vec<f64>,
    /// Out-of-plane bending `kappa2` (1/m).
    pub kappa2: Vec<f64>,
}

impl From<&Profile> for ProfileReport {
    fn from(p: &Profile) -> Self {
        Self {
            s: p.s.clone(),
            w: p.w.clone(),
            theta: p.theta.clone(),
            kappa2: p.kappa2.clone(),
        }
    }
}

/// How closely complete and reduced agree away from the supports (docs/model.md §8):
/// `max |complete − reduced| / max |reduced|` over `margin ≤ s ≤ l − margin` (-).
#[derive(Debug, Serialize)]
pub struct AgreementReport {
    /// Distance from each support left out (m).
    pub margin: f64,
    /// For `w` (-).
    pub w: f64,
    /// For `theta` (-).
    pub theta: f64,
    /// For `kappa2` (-).
    pub kappa2: f64,
}

impl From<&Agreement> for AgreementReport {
    fn from(a: &Agreement) -> Self {
        Self {
            margin: a.margin,
            w: a.w,
            theta: a.theta,
            kappa2: a.kappa2,
        }
    }
}

/// The bending boundary layer at the support (docs/model.md §8).
#[derive(Debug, Serialize)]
pub struct BoundaryLayerReport {
    /// Expected decay length `sqrt(EI/T)` (m).
    pub expected: f64,
    /// Measured decay length of `kappa2_complete − kappa2_reduced` (m).
    pub measured: Option<f64>,
    /// `|kappa2_complete(0)| / max |kappa2_reduced|` (-): zero in the limit (eq. (8)).
    pub complete_at_support: f64,
    /// `|kappa2_reduced(0)| / max |kappa2_reduced|` (-).
    pub reduced_at_support: f64,
}

impl From<&BoundaryLayer> for BoundaryLayerReport {
    fn from(b: &BoundaryLayer) -> Self {
        Self {
            expected: b.expected,
            measured: b.measured,
            complete_at_support: b.complete_at_support,
            reduced_at_support: b.reduced_at_support,
        }
    }
}

/// The static out-of-plane response to a uniform `b3` (docs/model.md §8, paper Fig. 3).
#[derive(Debug, Serialize)]
pub struct StaticReport {
    /// The uniform binormal load `b3` (N/m).
    pub load: f64,
    /// Where the load comes from: `drag` (the case's drag at the wind speed), `given`
    /// (`--load`) or `unit` (1 N/m, because the drag is zero at this wind speed).
    pub load_source: LoadSource,
    /// The complete model at its mesh nodes.
    pub complete: ProfileReport,
    /// The reduced model at the same abscissae.
    pub reduced: ProfileReport,
    /// Agreement away from the supports.
    pub agreement: AgreementReport,
    /// The boundary layer at `s = 0`.
    pub boundary_layer: BoundaryLayerReport,
}

/// One out-of-plane normal mode, complete vs reduced (docs/model.md §8, paper Fig. 4).
#[derive(Debug, Serialize)]
pub struct ModeReport {
    /// Frequency of the complete model's mode (rad/s).
    pub omega: f64,
    /// Share of the kinetic energy carried by `w` (-).
    pub w_share: f64,
    /// Half-waves of `w` (-).
    pub half_waves: usize,
    /// The complete mode at the mesh nodes (scaled to best fit the reduced `w`; the twist mode
    /// to max |theta| = 1).
    pub complete: ProfileReport,
    /// The reduced mode `sin(k pi s/l)` with its slave twist; `null` for the twist mode.
    pub reduced: Option<ProfileReport>,
    /// Agreement of the shapes away from the supports; `null` for the twist mode.
    pub agreement: Option<AgreementReport>,
}

impl From<&ModeShape> for ModeReport {
    fn from(m: &ModeShape) -> Self {
        Self {
            omega: m.omega,
            w_share: m.w_share,
            half_waves: m.half_waves,
            complete: ProfileReport::from(&m.complete),
            reduced: m.reduced.as_ref().map(ProfileReport::from),
            agreement: m.agreement.as_ref().map(AgreementReport::from),
        }
    }
}

/// The out-of-plane normal modes (docs/model.md §8).
#[derive(Debug, Serialize)]
pub struct ModesReport {
    /// The first two w-dominated frequencies of the complete model (rad/s).
    pub omega_complete: [f64; 2],
    /// The reduced model's `(k pi/l) sqrt(T/m)`, `k = 1, 2` (rad/s).
    pub omega_reduced: [f64; 2],
    /// `omega_complete / omega_reduced − 1` (-).
    pub relative_difference: [f64; 2],
    /// The complete model's near-uniform twist mode (rad/s).
    pub omega_twist: Option<f64>,
    /// Its estimate `kappa sqrt(EI/J1)` (rad/s).
    pub omega_twist_estimate: f64,
    /// The two w-dominated modes.
    pub shapes: Vec<ModeReport>,
    /// The twist mode.
    pub twist: Option<ModeReport>,
}

impl From<&NormalModes> for ModesReport {
    fn from(m: &NormalModes) -> Self {
        Self {
            omega_complete: m.omega_complete,
            omega_reduced: m.omega_reduced,
            relative_difference: m.relative_difference,
            omega_twist: m.omega_twist.as_ref().ok().copied(),
            omega_twist_estimate: m.omega_twist_estimate,
            shapes: m.shapes.iter().map(ModeReport::from).collect(),
            twist: m.twist.as_ref().ok().map(ModeReport::from),
        }
    }
}

/// One complete-model critical-speed computation beside the Galerkin point it continues
/// (docs/model.md §8).
#[derive(Debug, Serialize)]
pub struct CompleteRunReport {
    /// `default` (the case's `J1`), `quasi_static` (`J1/1000`) or `no_circulatory` (`H`
    /// neglected in both models, the case's `J1`).
    pub setting: Setting,
    /// Polar inertia `J1` used (kg m).
    pub polar_inertia: f64,
    /// Whether the twist terms `c2th`, `c3th` (`H`) are kept.
    pub with_circulatory: bool,
    /// The first Galerkin speed where stability is lost (m/s); `null` if never on the grid.
    pub galerkin_wind: Option<f64>,
    /// The Galerkin frequency there (rad/s).
    pub galerkin_frequency: Option<f64>,
    /// The complete model's critical speed on the continued branch (m/s); `null` if not
    /// computed (no Galerkin point) or the computation failed (`error`).
    pub wind: Option<f64>,
    /// `loses` or `regains`.
    pub kind: Option<CrossingKind>,
    /// `|Im lambda|` there (rad/s).
    pub frequency: Option<f64>,
    /// `wind / galerkin_wind − 1` (-).
    pub relative_difference: Option<f64>,
    /// Mass-weighted MAC of the complete and Galerkin modes at the Galerkin speed (-).
    pub galerkin_mac: Option<f64>,
    /// Mesh nodes of the four-field model.
    pub nodes: Option<usize>,
    /// Free dofs of the four-field model.
    pub dofs: Option<usize>,
    /// Wind speeds at which the complete eigenvalue was computed.
    pub evaluations: Option<usize>,
    /// Why `wind` is `null`, in one sentence; absent where it is not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

impl CompleteRunReport {
    /// The report of one computation.
    pub fn new(run: &Run) -> Self {
        let ok = run.ok();
        let error = run_failure(run);
        Self {
            setting: run.setting,
            polar_inertia: run.polar_inertia,
            with_circulatory: run.circulatory == Circulatory::Kept,
            galerkin_wind: run.galerkin.as_ref().map(|g| g.wind),
            galerkin_frequency: run.galerkin.as_ref().map(|g| g.frequency),
            wind: ok.map(|c| c.wind),
            kind: ok.map(|c| c.kind),
            frequency: ok.map(|c| c.frequency),
            relative_difference: ok.map(|c| c.relative_difference),
            galerkin_mac: ok.map(|c| c.galerkin_mac),
            nodes: ok.map(|c| c.nodes),
            dofs: ok.map(|c| c.dofs),
            evaluations: ok.map(|c| c.evaluations),
            error,
        }
    }
}

/// The complete critical mode next to the fitted Galerkin mode (docs/model.md §7's normalisation:
/// largest modulus of `v, w, theta` is `1 + 0i`; paper Fig. 5), at the mesh nodes.
#[derive(Debug, Serialize)]
pub struct CriticalModeReport {
    /// The complete critical wind speed (m/s).
    pub wind: f64,
    /// Abscissae (m).
    pub s: Vec<f64>,
    /// `Re v`, complete.
    pub v_re: Vec<f64>,
    /// `Im v`, complete.
    pub v_im: Vec<f64>,
    /// `Re w`, complete.
    pub w_re: Vec<f64>,
    /// `Im w`, complete.
    pub w_im: Vec<f64>,
    /// `Re theta`, complete.
    pub theta_re: Vec<f64>,
    /// `Im theta`, complete.
    pub theta_im: Vec<f64>,
    /// `Re v`, Galerkin (at the Galerkin critical speed, fitted).
    pub v_galerkin_re: Vec<f64>,
    /// `Im v`, Galerkin.
    pub v_galerkin_im: Vec<f64>,
    /// `Re w`, Galerkin.
    pub w_galerkin_re: Vec<f64>,
    /// `Im w`, Galerkin.
    pub w_galerkin_im: Vec<f64>,
    /// `Re theta`, Galerkin.
    pub theta_galerkin_re: Vec<f64>,
    /// `Im theta`, Galerkin.
    pub theta_galerkin_im: Vec<f64>,
}

impl CriticalModeReport {
    /// The mode of a complete critical-speed computation.
    pub fn new(c: &CompleteCritical) -> Self {
        let m: &CriticalModeShape = &c.mode;
        let re = |z: &[gallop_complete::band::C64]| z.iter().map(|z| z.re).collect();
        let im = |z: &[gallop_complete::band::C64]| z.iter().map(|z| z.im).collect();
        Self {
            wind: c.wind,
            s: m.s.clone(),
            v_re: re(&m.v),
            v_im: im(&m.v),
            w_re: re(&m.w),
            w_im: im(&m.w),
            theta_re: re(&m.theta),
            theta_im: im(&m.theta),
            v_galerkin_re: re(&m.v_galerkin),
            v_galerkin_im: im(&m.v_galerkin),
            w_galerkin_re: re(&m.w_galerkin),
            w_galerkin_im: im(&m.w_galerkin),
            theta_galerkin_re: re(&m.theta_galerkin),
            theta_galerkin_im: im(&m.theta_galerkin),
        }
    }
}

/// The critical speeds of the complete model beside the Galerkin ones (docs/model.md §8). Every value
/// is `null` when the Galerkin analysis never loses stability on the case's wind grid (or,
/// for a complete value, when its computation failed: see `runs` and `warnings`).
#[derive(Debug, Serialize)]
pub struct CriticalComparison {
    /// Galerkin critical speed, `H` kept (m/s).
    pub wind_galerkin: Option<f64>,
    /// Complete model, the case's `J1` (m/s).
    pub wind_complete: Option<f64>,
    /// Complete model, `J1/1000`: the reduced model's quasi-static twist (m/s).
    pub wind_complete_quasi_static: Option<f64>,
    /// Galerkin critical speed, `H` neglected (m/s).
    pub wind_galerkin_no_circulatory: Option<f64>,
    /// Complete model, `H` neglected, the case's `J1` (m/s).
    pub wind_complete_no_circulatory: Option<f64>,
    /// `wind_complete / wind_galerkin − 1` (-).
    pub relative_difference: Option<f64>,
    /// `wind_complete_quasi_static / wind_galerkin − 1` (-).
    pub relative_difference_quasi_static: Option<f64>,
    /// `wind_complete_no_circulatory / wind_galerkin_no_circulatory − 1` (-).
    pub relative_difference_no_circulatory: Option<f64>,
    /// The case's `J1` (kg m).
    pub polar_inertia: f64,
    /// True when the case file gives no `polar_inertia` and `J1 = m D² / 8` (a solid
    /// circular section) was assumed.
    pub polar_inertia_assumed: bool,
    /// `J1/1000` (kg m).
    pub polar_inertia_quasi_static: f64,
    /// The three computations in detail.
    pub runs: Vec<CompleteRunReport>,
    /// The complete critical mode with the case's `J1`, beside the Galerkin one.
    pub mode: Option<CriticalModeReport>,
}

impl CriticalComparison {
    /// The comparison of the study's three runs.
    fn new(study: &CompleteStudy) -> Self {
        let [default, quasi, no_h] = &study.runs;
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
            polar_inertia: study.polar_inertia.value,
            polar_inertia_assumed: study.polar_inertia.assumed,
            polar_inertia_quasi_static: quasi.polar_inertia,
            runs: study.runs.iter().map(CompleteRunReport::new).collect(),
            mode: default.ok().map(CriticalModeReport::new),
        }
    }
}

/// The grid of the complete model and its convergence figures (docs/model.md §8).
#[derive(Debug, Serialize)]
pub struct GridReport {
    /// First element at each support, in boundary-layer lengths `sqrt(EI/T)` (-).
    pub first_element: f64,
    /// Growth ratio of consecutive elements near the supports (-).
    pub growth: f64,
    /// Largest element, as a fraction of the span (-).
    pub max_element: f64,
    /// `sqrt(EI/T)` at the wind speed (m).
    pub boundary_layer_length: f64,
    /// Mesh nodes of the out-of-plane model (static and modes).
    pub points: Option<usize>,
    /// Its free dofs (`w`, `w'`, `theta`, `theta'`).
    pub dofs: Option<usize>,
    /// Mesh nodes of the four-field model of the critical speed (case's `J1`).
    pub critical_points: Option<usize>,
    /// Its free dofs.
    pub critical_dofs: Option<usize>,
    /// The static response's change under one refinement of the grid.
    pub convergence: Option<ConvergenceReport>,
}

/// `max |fine − coarse| / max |fine|` of the static response over the coarse nodes (-).
#[derive(Debug, Serialize)]
pub struct ConvergenceReport {
    /// Nodes of the coarse and the refined mesh.
    pub points: [usize; 2],
    /// Relative change of `w` (-).
    pub w: f64,
    /// Relative change of `theta` (-).
    pub theta: f64,
    /// Relative change of `kappa2` (-).
    pub kappa2: f64,
}

impl From<&StaticConvergence> for ConvergenceReport {
    fn from(c: &StaticConvergence) -> Self {
        Self {
            points: c.points,
            w: c.w,
            theta: c.theta,
            kappa2: c.kappa2,
        }
    }
}

/// `gallop complete` (docs/model.md §8): the complete model against the reduced one.
#[derive(Debug, Serialize)]
pub struct CompleteReport {
    /// Wind speed of the reference state of the static, modal and ratio checks (m/s).
    pub wind: f64,
    /// The static response (paper Fig. 3).
    #[serde(rename = "static")]
    pub statics: Option<StaticReport>,
    /// The out-of-plane normal modes (paper Fig. 4).
    pub modes: Option<ModesReport>,
    /// Critical speeds, complete vs Galerkin (paper Fig. 5).
    pub critical: CriticalComparison,
    /// `w_max / (theta_max d)` of the non-self-adjointness check (-).
    pub self_adjointness_ratio: Option<f64>,
    /// `w_max / (theta_max l)` (-), the paper's normalisation.
    pub self_adjointness_ratio_span: Option<f64>,
    /// `J1 omega² / (EI kappa²)` per out-of-plane function of the trial set (-).
    pub twist_inertia_ratio: Option<Vec<f64>>,
    /// The functions of `twist_inertia_ratio`, in order (`w<k>`).
    pub twist_inertia_functions: Vec<String>,
    /// docs/model.md §8's twist-inertia warnings, the state's validity warnings and any complete-model
    /// computation that failed.
    pub warnings: Vec<String>,
    /// The grid and its convergence.
    pub grid: GridReport,
    /// Why each `null` of this document is `null`, keyed by its path (`static`,
    /// `modes.twist`, `critical.wind_complete`, `critical.runs[1]`, …): every item is computed
    /// on its own, and one that cannot be, or does not apply, says why here.
    pub why: BTreeMap<String, String>,
    /// The trial set, in matrix order.
    pub trial: Vec<String>,
    /// The Galerkin assembler used.
    pub assembler: AssemblerKind,
    /// The section.
    pub section: SectionReport,
}

/// Why a run has no complete critical speed, if it has none.
fn run_failure(run: &Run) -> Option<String> {
    match &run.outcome {
        Some(Ok(_)) => None,
        Some(Err(e)) => Some(e.clone()),
        None => Some(format!(
            "the Galerkin analysis with H {} loses no stability by a Hopf bifurcation on the \
             case's wind grid, so there is no branch to continue",
            if run.circulatory == Circulatory::Kept {
                "kept"
            } else {
                "neglected"
            }
        )),
    }
}

/// The reason of every item that may be `null`, by the path of the document it explains
/// (and everything below it).
fn reasons(study: &CompleteStudy) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut add = |path: &str, why: Option<&String>| {
        if let Some(why) = why {
            out.push((path.to_string(), why.clone()));
        }
    };
    add("static", study.statics.as_ref().err());
    if let Ok(s) = &study.statics
        && s.layer.measured.is_none()
    {
        let why = "the gap between the models' kappa2 does not decay monotonically over 0.5 to \
                   2.5 sqrt(EI/T) from the support, so no decay length can be measured there"
            .to_string();
        add("static.boundary_layer.measured", Some(&why));
    }
    add("modes", study.modes.as_ref().err());
    if let Ok(m) = &study.modes {
        add("modes.omega_twist", m.omega_twist.as_ref().err());
        add("modes.twist", m.twist.as_ref().err());
    }
    let slaved = "the reduced model has no twist mode of its own: its twist is slaved to w \
                  (eq. (19))"
        .to_string();
    add("modes.twist.reduced", Some(&slaved));
    add("modes.twist.agreement", Some(&slaved));
    add("self_adjointness_ratio", study.adjoint.as_ref().err());
    add("self_adjointness_ratio_span", study.adjoint.as_ref().err());
    add("twist_inertia_ratio", study.ratios.as_ref().err());
    add("grid.points", study.size.as_ref().err());
    add("grid.dofs", study.size.as_ref().err());
    add("grid.convergence", study.convergence.as_ref().err());
    let runs: Vec<Option<String>> = study.runs.iter().map(run_failure).collect();
    for (i, why) in runs.iter().enumerate() {
        add(&format!("critical.runs[{i}]"), why.as_ref());
    }
    for key in [
        "critical.wind_galerkin",
        "critical.wind_complete",
        "critical.relative_difference",
        "critical.mode",
        "grid.critical_points",
        "grid.critical_dofs",
    ] {
        add(key, runs[0].as_ref());
    }
    for key in [
        "critical.wind_complete_quasi_static",
        "critical.relative_difference_quasi_static",
    ] {
        add(key, runs[1].as_ref());
    }
    for key in [
        "critical.wind_galerkin_no_circulatory",
        "critical.wind_complete_no_circulatory",
        "critical.relative_difference_no_circulatory",
    ] {
        add(key, runs[2].as_ref());
    }
    out
}

/// Every `null` of `report` (serialised) with its reason: the reason registered at the
/// longest prefix of its path in `reasons`.
fn reasons_of_nulls(
    report: &CompleteReport,
    reasons: &[(String, String)],
) -> BTreeMap<String, String> {
    fn walk(value: &serde_json::Value, path: String, out: &mut Vec<String>) {
        match value {
            serde_json::Value::Null => out.push(path),
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    let p = if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    };
                    walk(v, p, out);
                }
            }
            serde_json::Value::Array(items) => {
                for (i, v) in items.iter().enumerate() {
                    walk(v, format!("{path}[{i}]"), out);
                }
            }
            _ => {}
        }
    }
    let mut nulls = Vec::new();
    if let Ok(value) = serde_json::to_value(report) {
        walk(&value, String::new(), &mut nulls);
    }
    let mut out = BTreeMap::new();
    for path in nulls {
        let covers = |prefix: &str| {
            path == prefix
                || path.starts_with(&format!("{prefix}."))
                || path.starts_with(&format!("{prefix}["))
        };
        if let Some((_, why)) = reasons
            .iter()
            .filter(|(prefix, _)| covers(prefix))
            .max_by_key(|(prefix, _)| prefix.len())
        {
            out.insert(path, why.clone());
        }
    }
    out
}

/// `x` with 6 significant figures, or `—` for `null`.
fn or_dash(x: Option<f64>, unit: &str) -> String {
    x.map_or_else(|| "—".to_string(), |x| format!("{x:.6} {unit}"))
}

/// A relative difference in percent, or nothing.
fn percent(x: Option<f64>) -> String {
    x.map_or_else(String::new, |x| format!("  ({:+.4} %)", 100.0 * x))
}

impl CompleteReport {
    /// The report of `study` on `case`, the Galerkin side from `assembler`.
    pub fn new(study: &CompleteStudy, case: &Case, assembler: AssemblerKind) -> Self {
        let mut warnings = Vec::new();
        if study.polar_inertia.assumed {
            warnings.push(format!(
                "the case gives no cable.polar_inertia, so J1 = m D² / 8 = {:.4e} kg m (a solid \
                 circular section) was assumed; ice off the axis makes the real value larger",
                study.polar_inertia.value
            ));
        }
        if let Ok(ratios) = &study.ratios {
            warnings.extend(ratios.warnings.iter().cloned());
        }
        warnings.extend(study.state_warnings.iter().cloned());
        warnings.extend(study.runs.iter().filter_map(|r| {
            r.failure().map(|e| {
                format!(
                    "the complete model's critical speed ({}, J1 = {:.4e} kg m) could not be \
                     computed: {e}",
                    r.setting.name(),
                    r.polar_inertia
                )
            })
        }));
        let statics = study.statics.as_ref().ok().map(|s| StaticReport {
            load: s.load,
            load_source: study.load_source,
            complete: ProfileReport::from(&s.complete),
            reduced: ProfileReport::from(&s.reduced),
            agreement: AgreementReport::from(&s.agreement),
            boundary_layer: BoundaryLayerReport::from(&s.layer),
        });
        let adjoint = study.adjoint.as_ref().ok();
        let size = study.size.as_ref().ok();
        let mut report = CompleteReport {
            wind: study.wind,
            statics,
            modes: study.modes.as_ref().ok().map(ModesReport::from),
            critical: CriticalComparison::new(study),
            self_adjointness_ratio: adjoint.map(|a| a.ratio_sag),
            self_adjointness_ratio_span: adjoint.map(|a| a.ratio_span),
            twist_inertia_ratio: study.ratios.as_ref().ok().map(|r| r.ratio.clone()),
            twist_inertia_functions: case
                .trial
                .out_of_plane
                .iter()
                .map(|k| format!("w{k}"))
                .collect(),
            warnings,
            grid: GridReport {
                first_element: study.grid.first_element,
                growth: study.grid.growth,
                max_element: study.grid.max_element,
                boundary_layer_length: study.layer,
                points: size.map(|s| s.0),
                dofs: size.map(|s| s.1),
                critical_points: study.runs[0].ok().map(|c| c.nodes),
                critical_dofs: study.runs[0].ok().map(|c| c.dofs),
                convergence: study.convergence.as_ref().ok().map(ConvergenceReport::from),
            },
            why: BTreeMap::new(),
            trial: case.trial.names(),
            assembler,
            section: SectionReport::of(case),
        };
        report.why = reasons_of_nulls(&report, &reasons(study));
        report
    }

    /// A readable table.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let ill = self.section.illustrative_label();
        out += &format!(
            "complete model vs reduced model (docs/model.md §8); section {}{ill}; trial set {}\n",
            self.section.name,
            self.trial.join(", ")
        );
        out += &self.out_of_plane_table();
        out += &self.critical_table();
        if !self.warnings.is_empty() {
            out += "warnings:\n";
            for w in &self.warnings {
                out += &format!("  {w}\n");
            }
        }
        out
    }

    /// The static, modal, self-adjointness and ratio part of the table; an item that was not
    /// computed is a line saying why.
    fn out_of_plane_table(&self) -> String {
        let g = &self.grid;
        let why = |key: &str| {
            self.why
                .get(key)
                .cloned()
                .unwrap_or_else(|| "not computed".into())
        };
        let mut out = match (g.points, g.dofs) {
            (Some(points), Some(dofs)) => {
                format!("at U = {} m/s; grid {points} nodes, {dofs} dofs", self.wind)
            }
            _ => format!("at U = {} m/s; grid: {}", self.wind, why("grid.points")),
        };
        out += &match &g.convergence {
            Some(c) => format!(
                " (refined: {} nodes, changes w {:.1e}, theta {:.1e}, kappa2 {:.1e})\n",
                c.points[1], c.w, c.theta, c.kappa2
            ),
            None => "\n".into(),
        };
        out += &match &self.statics {
            Some(s) => format!(
                "static, b3 = {} N/m ({}): agreement beyond {} m: w {:.2e}, theta {:.2e}, \
                 kappa2 {:.2e}; boundary layer {} (sqrt(EI/T) {:.4} m)\n",
                gallop_model::validate::number(s.load),
                s.load_source.name(),
                s.agreement.margin,
                s.agreement.w,
                s.agreement.theta,
                s.agreement.kappa2,
                s.boundary_layer
                    .measured
                    .map_or_else(|| "not measurable".to_string(), |m| format!("{m:.4} m")),
                s.boundary_layer.expected
            ),
            None => format!("static response: not computed: {}\n", why("static")),
        };
        match &self.modes {
            Some(m) => {
                for i in 0..2 {
                    out += &format!(
                        "out-of-plane mode {}: complete {:.7} rad/s, reduced {:.7} rad/s ({:+.2e})\n",
                        i + 1,
                        m.omega_complete[i],
                        m.omega_reduced[i],
                        m.relative_difference[i]
                    );
                }
                out += &match m.omega_twist {
                    Some(omega) => format!(
                        "twist mode: {omega:.4} rad/s (kappa sqrt(EI/J1) = {:.4} rad/s)\n",
                        m.omega_twist_estimate
                    ),
                    None => format!("twist mode: not found: {}\n", why("modes.twist")),
                };
            }
            None => out += &format!("out-of-plane modes: not computed: {}\n", why("modes")),
        }
        out += &match (
            self.self_adjointness_ratio,
            self.self_adjointness_ratio_span,
        ) {
            (Some(d), Some(l)) => format!(
                "self-adjointness: w_max/(theta_max d) = {d:.3e}, w_max/(theta_max l) = {l:.3e}\n"
            ),
            _ => format!(
                "self-adjointness: not computed: {}\n",
                why("self_adjointness_ratio")
            ),
        };
        match &self.twist_inertia_ratio {
            Some(ratios) => {
                for (name, r) in self.twist_inertia_functions.iter().zip(ratios) {
                    out += &format!("J1 omega²/(EI kappa²) for {name}: {r:.4}\n");
                }
            }
            None => {
                out += &format!(
                    "J1 omega²/(EI kappa²): not computed: {}\n",
                    why("twist_inertia_ratio")
                )
            }
        }
        out
    }

    /// The critical-speed part of the table.
    fn critical_table(&self) -> String {
        let c = &self.critical;
        let mut out = format!(
            "critical speeds ({} assembler for Galerkin):\n",
            self.assembler
        );
        out += &format!(
            "  Galerkin                       {}\n",
            or_dash(c.wind_galerkin, "m/s")
        );
        out += &format!(
            "  complete, J1 = {:.4e} kg m   {}{}\n",
            c.polar_inertia,
            or_dash(c.wind_complete, "m/s"),
            percent(c.relative_difference)
        );
        out += &format!(
            "  complete, J1 = {:.4e} kg m   {}{}\n",
            c.polar_inertia_quasi_static,
            or_dash(c.wind_complete_quasi_static, "m/s"),
            percent(c.relative_difference_quasi_static)
        );
        out += &format!(
            "  Galerkin, H neglected          {}\n",
            or_dash(c.wind_galerkin_no_circulatory, "m/s")
        );
        out += &format!(
            "  complete, H neglected          {}{}\n",
            or_dash(c.wind_complete_no_circulatory, "m/s"),
            percent(c.relative_difference_no_circulatory)
        );
        out
    }
}
