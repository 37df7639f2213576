//! `gallop critical` (docs/cli.md): the wind speeds where the equilibrium loses or regains
//! stability, with and without the circulatory matrix `H`.

use super::SectionReport;
use crate::assemblers::AssemblerKind;
use gallop_model::analysis::{Analysis, Fold};
use gallop_model::continuation::ModelLimit;
use gallop_model::sensitivity::crossing_sensitivities;
use gallop_model::stability::{Bifurcation, Circulatory, CrossingKind, HopfPoint};
use gallop_model::{Assembler, Case, ModelError, Parameter};
use serde::ser::{Serialize, SerializeMap, Serializer};

/// One critical speed (docs/cli.md `critical`).
#[derive(Debug, serde::Serialize)]
pub struct CriticalPoint {
    /// Wind speed (m/s), refined to `1e-12 U`.
    pub wind: f64,
    /// `loses` or `regains`, along the path (increasing wind where it does not fold).
    pub kind: CrossingKind,
    /// `|Im lambda|` of the crossing eigenvalue (rad/s); 0 at a fold.
    pub frequency: f64,
    /// `hopf` (a complex pair crosses), `fold` (static stability changes where the path
    /// folds) or `divergence` (a real eigenvalue crosses).
    pub bifurcation: Bifurcation,
    /// Swing of the equilibrium where it happens (degrees).
    pub phi_deg: f64,
    /// Where stability is lost at a fold as `U` grows: the swing of the equilibrium the cable
    /// jumps to (degrees).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_to_phi_deg: Option<f64>,
    /// `d Re lambda / dU` there (1/s per m/s), where defined.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub growth_rate_slope: Option<f64>,
    /// Id of the eigenvalue branch that crosses (consistent within one analysis).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub branch: Option<usize>,
    /// `dU/dp` for every parameter `p` of a map (docs/cli.md `critical --sensitivities`),
    /// when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensitivities: Option<Sensitivities>,
}

/// The derivatives `dU/dp` of one crossing's wind speed (m/s per unit of `p`, the units of
/// the case file) for every parameter of a map, in the order of [`Parameter::ALL`]; a JSON
/// object keyed by the parameters' names.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivities(pub Vec<(Parameter, f64)>);

impl Serialize for Sensitivities {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (p, d) in &self.0 {
            map.serialize_entry(p.name(), d)?;
        }
        map.end()
    }
}

impl Sensitivities {
    /// The change of `p` the ranking compares: 1 % of its value in `case`; for `theta0_deg`,
    /// which may be 0, 1 % of a right angle (0.9°).
    pub fn one_percent(p: Parameter, case: &Case) -> f64 {
        match p {
            Parameter::Theta0Deg => 0.9,
            _ => 0.01 * p.value(case).abs(),
        }
    }
}

impl From<&HopfPoint> for CriticalPoint {
    fn from(h: &HopfPoint) -> Self {
        Self {
            wind: h.wind,
            kind: h.kind,
            frequency: h.frequency,
            bifurcation: h.bifurcation,
            phi_deg: h.phi.map_or(f64::NAN, f64::to_degrees),
            jump_to_phi_deg: h.jump_to_phi.map(f64::to_degrees),
            growth_rate_slope: h.re_slope,
            branch: h.branch,
            sensitivities: None,
        }
    }
}

/// Where the path leaves the model (docs/model.md §3.1): the analyses stop there.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct ModelLimitReport {
    /// Wind speed (m/s), located to `1e-8 U` by the limit's own equation.
    pub wind: f64,
    /// Swing there (degrees): ±90 for the swing limit.
    pub phi_deg: f64,
    /// `swing` (the wind lays the cable plane flat) or `load` (the cable no longer hangs).
    pub reason: &'static str,
}

impl From<&ModelLimit> for ModelLimitReport {
    fn from(l: &ModelLimit) -> Self {
        Self {
            wind: l.wind,
            phi_deg: l.phi.to_degrees(),
            reason: l.reason.name(),
        }
    }
}

impl ModelLimitReport {
    /// One line for tables and summaries.
    pub fn sentence(&self) -> String {
        let what = if self.reason == "swing" {
            "the swing reaches 90°, the wind lays the cable plane flat"
        } else {
            "the in-plane load reaches 0, the cable no longer hangs"
        };
        format!(
            "the analysis stops at U = {:.6} m/s, where {what} (the model's limit)",
            self.wind
        )
    }
}

/// A fold of the equilibrium path within the wind grid (docs/model.md §3.1).
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct FoldReport {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing there (degrees).
    pub phi_deg: f64,
    /// `rising` when a rising wind carries a cable to the fold, `falling` when a falling wind
    /// does.
    pub reached_by: &'static str,
    /// The swing the cable jumps to there (degrees), when the path has an equilibrium to jump
    /// to at that wind.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_to_phi_deg: Option<f64>,
}

impl From<&Fold> for FoldReport {
    fn from(f: &Fold) -> Self {
        Self {
            wind: f.wind,
            phi_deg: f.phi.to_degrees(),
            reached_by: if f.reached_rising {
                "rising"
            } else {
                "falling"
            },
            jump_to_phi_deg: f.jump_to_phi.map(f64::to_degrees),
        }
    }
}

/// Per-branch crossings, with and without `H`.
#[derive(Debug, serde::Serialize)]
pub struct BranchCrossings {
    /// Every crossing of `Re lambda = 0` by an eigenvalue pair, `H` kept.
    pub with_circulatory: Vec<CriticalPoint>,
    /// The same with `H` neglected.
    pub without_circulatory: Vec<CriticalPoint>,
}

/// `gallop critical` (docs/cli.md).
#[derive(Debug, serde::Serialize)]
pub struct CriticalReport {
    /// Changes of stability with the circulatory matrix `H`.
    pub with_circulatory: Vec<CriticalPoint>,
    /// Changes of stability with `H` neglected.
    pub without_circulatory: Vec<CriticalPoint>,
    /// Crossings of each eigenvalue branch.
    pub branches: BranchCrossings,
    /// Where the path leaves the model within the wind grid (the analyses stop there), or
    /// `null` where the whole grid is inside the model.
    pub model_limit: Option<ModelLimitReport>,
    /// The folds of the equilibrium path within the wind grid, in path order (empty where it
    /// does not fold).
    pub folds: Vec<FoldReport>,
    /// The trial set, in matrix order.
    pub trial: Vec<String>,
    /// The assembler used.
    pub assembler: AssemblerKind,
    /// The section.
    pub section: SectionReport,
    /// Whether the equilibrium is stable at the first wind of the path, with and without
    /// `H` (for the table's sentence where stability never changes).
    #[serde(skip)]
    stable_at_start: [bool; 2],
    /// The case's parameter values, for the ranking of the sensitivities in the table.
    #[serde(skip)]
    one_percent: Vec<(Parameter, f64)>,
}

impl CriticalReport {
    /// The report of two analyses of one case.
    pub fn new(case: &Case, assembler: AssemblerKind, with: &Analysis, without: &Analysis) -> Self {
        let points = |v: &[HopfPoint]| v.iter().map(CriticalPoint::from).collect::<Vec<_>>();
        Self {
            with_circulatory: points(&with.critical),
            without_circulatory: points(&without.critical),
            branches: BranchCrossings {
                with_circulatory: points(&with.branches),
                without_circulatory: points(&without.branches),
            },
            model_limit: with.model_limit.as_ref().map(ModelLimitReport::from),
            folds: with.folds.iter().map(FoldReport::from).collect(),
            trial: case.trial.names(),
            assembler,
            section: SectionReport::of(case),
            stable_at_start: [with.stable_at_start, without.stable_at_start],
            one_percent: Parameter::ALL
                .map(|p| (p, Sensitivities::one_percent(p, case)))
                .to_vec(),
        }
    }

    /// Adds `dU/dp` to every crossing (the changes of stability and the branch crossings),
    /// from the derivatives of the analyses `with` and `without` that made the report
    /// ([`crossing_sensitivities`], docs/model.md §7).
    pub fn add_sensitivities(
        &mut self,
        case: &Case,
        assembler: &dyn Assembler,
        with: &Analysis,
        without: &Analysis,
    ) -> Result<(), ModelError> {
        let lists = [
            (
                &mut self.with_circulatory,
                &with.critical,
                Circulatory::Kept,
            ),
            (
                &mut self.without_circulatory,
                &without.critical,
                Circulatory::Neglected,
            ),
            (
                &mut self.branches.with_circulatory,
                &with.branches,
                Circulatory::Kept,
            ),
            (
                &mut self.branches.without_circulatory,
                &without.branches,
                Circulatory::Neglected,
            ),
        ];
        for (points, crossings, circulatory) in lists {
            for (point, crossing) in points.iter_mut().zip(crossings) {
                let d = crossing_sensitivities(case, assembler, crossing, circulatory)?;
                point.sensitivities = Some(Sensitivities(d));
            }
        }
        Ok(())
    }

    /// Whether the equilibrium is stable at the first wind of the path, with and without `H`.
    pub fn stable_at_start(&self) -> [bool; 2] {
        self.stable_at_start
    }

    /// A readable table.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let ill = self.section.illustrative_label();
        out += &format!(
            "section {}{ill}; trial set {}; {} assembler\n",
            self.section.name,
            self.trial.join(", "),
            self.assembler
        );
        for (title, pts, stable) in [
            (
                "with circulatory matrix H",
                &self.with_circulatory,
                self.stable_at_start[0],
            ),
            (
                "H neglected",
                &self.without_circulatory,
                self.stable_at_start[1],
            ),
        ] {
            out += &format!("{title}:\n");
            match (pts.is_empty(), stable) {
                (true, true) => out += "  stable over the whole wind grid\n",
                (true, false) => out += "  unstable over the whole wind grid\n",
                _ => {}
            }
            for p in pts {
                let verb = match p.kind {
                    CrossingKind::Loses => "loses stability",
                    CrossingKind::Regains => "regains stability",
                };
                out += &format!(
                    "  U = {:>10.6} m/s  {verb:<18} {:<5} phi {:>9.4}°  frequency {:.6} rad/s",
                    p.wind,
                    p.bifurcation.name(),
                    p.phi_deg,
                    p.frequency
                );
                if let Some(jump) = p.jump_to_phi_deg {
                    out += &format!("  (jumps to phi {jump:.4}°)");
                }
                out.push('\n');
                if let Some(s) = &p.sensitivities {
                    out += &self.sensitivity_lines(s);
                }
            }
        }
        for f in &self.folds {
            out += &format!(
                "the path folds at U = {:.6} m/s, phi {:.4}°; a {} wind carries the cable there",
                f.wind, f.phi_deg, f.reached_by
            );
            match f.jump_to_phi_deg {
                Some(jump) => out += &format!(" and it jumps to phi {jump:.4}°\n"),
                None => out.push('\n'),
            }
        }
        if let Some(limit) = &self.model_limit {
            out += &format!("{}\n", limit.sentence());
        }
        out
    }

    /// The sensitivities of one crossing, ranked by the change of `U` that a 1 % change of
    /// each parameter makes (`theta0_deg`: 0.9°).
    fn sensitivity_lines(&self, s: &Sensitivities) -> String {
        let mut rows: Vec<(Parameter, f64, f64)> =
            s.0.iter()
                .map(|&(p, d)| {
                    let step = self
                        .one_percent
                        .iter()
                        .find(|(q, _)| *q == p)
                        .map_or(0.0, |(_, step)| *step);
                    // `+ 0.0` turns an exact −0 (a parameter that does not enter) into 0.
                    (p, d + 0.0, d * step + 0.0)
                })
                .collect();
        rows.sort_by(|a, b| b.2.abs().total_cmp(&a.2.abs()));
        let mut out = String::from(
            "      dU/dp, ranked by the change of U for 1 % more of p (theta0_deg: 0.9° more):\n",
        );
        for (p, d, change) in rows {
            let unit = format!("m/s per {}", p.unit());
            out += &format!(
                "        {:<10} {d:>+14.6e} {unit:<15} {change:>+11.6} m/s\n",
                p.name()
            );
        }
        out
    }
}
