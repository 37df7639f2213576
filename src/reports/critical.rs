//! `gallop critical` (docs/cli.md): the wind speeds where the equilibrium loses or regains
//! stability, with and without the circulatory matrix `H`.

use super::SectionReport;
use crate::assemblers::AssemblerKind;
use gallop_model::Case;
use gallop_model::analysis::{Analysis, Fold};
use gallop_model::continuation::ModelLimit;
use gallop_model::stability::{Bifurcation, CrossingKind, HopfPoint};
use serde::Serialize;

/// One critical speed (docs/cli.md `critical`).
#[derive(Debug, Serialize)]
pub struct CriticalPoint {
    /// Wind speed (m/s), refined to `1e-8 U`.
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
        }
    }
}

/// Where the path leaves the model (docs/model.md §3.1): the analyses stop there.
#[derive(Debug, Clone, Copy, Serialize)]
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
#[derive(Debug, Clone, Copy, Serialize)]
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
#[derive(Debug, Serialize)]
pub struct BranchCrossings {
    /// Every crossing of `Re lambda = 0` by an eigenvalue pair, `H` kept.
    pub with_circulatory: Vec<CriticalPoint>,
    /// The same with `H` neglected.
    pub without_circulatory: Vec<CriticalPoint>,
}

/// `gallop critical` (docs/cli.md).
#[derive(Debug, Serialize)]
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
            stable_at_start: [with, without]
                .map(|a| a.sweep.first().is_some_and(|p| p.spectrum.max_re < 0.0)),
        }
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
}
