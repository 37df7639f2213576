//! `gallop critical` (docs/cli.md): the wind speeds where the equilibrium loses or regains
//! stability, with and without the circulatory matrix `H`.

use super::SectionReport;
use crate::assemblers::AssemblerKind;
use gallop_model::Case;
use gallop_model::analysis::Analysis;
use gallop_model::stability::{CrossingKind, HopfPoint};
use serde::Serialize;

/// One critical speed (docs/cli.md `critical`).
#[derive(Debug, Serialize)]
pub struct CriticalPoint {
    /// Wind speed (m/s), refined to `1e-8 U`.
    pub wind: f64,
    /// `loses` or `regains`.
    pub kind: CrossingKind,
    /// `|Im lambda|` of the crossing eigenvalue (rad/s).
    pub frequency: f64,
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
            growth_rate_slope: h.re_slope,
            branch: h.branch,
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
    /// The trial set, in matrix order.
    pub trial: Vec<String>,
    /// The assembler used.
    pub assembler: AssemblerKind,
    /// The section.
    pub section: SectionReport,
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
            trial: case.trial.names(),
            assembler,
            section: SectionReport::of(case),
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
        for (title, pts) in [
            ("with circulatory matrix H", &self.with_circulatory),
            ("H neglected", &self.without_circulatory),
        ] {
            out += &format!("{title}:\n");
            if pts.is_empty() {
                out += "  stable over the whole wind grid\n";
            }
            for p in pts {
                let verb = match p.kind {
                    CrossingKind::Loses => "loses stability",
                    CrossingKind::Regains => "regains stability",
                };
                out += &format!(
                    "  U = {:>10.6} m/s  {verb:<18} frequency {:.6} rad/s\n",
                    p.wind, p.frequency
                );
            }
        }
        out
    }
}
