//! The JSON documents of SPEC §10. Key names are a contract with scripts outside the project:
//! add to them, never rename or drop.

use gallop_model::analysis::WindPoint;
use gallop_model::stability::{Analysis, HopfPoint, SweepPoint};
use gallop_model::trial::{self, TrialFunction};
use gallop_model::{AeroCoefficients, Case, InPlane};
use nalgebra::DMatrix;
use serde::Serialize;

/// One trial function with its frequency at the state (SPEC §10 `in_plane` / `out_of_plane`).
#[derive(Debug, Serialize)]
pub struct FunctionReport {
    /// `sym<j>`, `anti<j>` or `w<k>`.
    pub name: String,
    /// Natural frequency of the function alone (rad/s), SPEC §5.
    pub omega: f64,
    /// Irvine root `b`, only for `sym<j>`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub b: Option<f64>,
}

/// Appendix B coefficients (SPEC §4).
#[derive(Debug, Serialize)]
pub struct CoefficientsReport {
    /// `c_{2θ}` (N/m per rad).
    pub c2th: f64,
    /// `c_{2v}` (N s/m²).
    pub c2v: f64,
    /// `c_{2w}` (N s/m²).
    pub c2w: f64,
    /// `c_{3θ}` (N/m per rad).
    pub c3th: f64,
    /// `c_{3v}` (N s/m²).
    pub c3v: f64,
    /// `c_{3w}` (N s/m²).
    pub c3w: f64,
}

impl From<&AeroCoefficients> for CoefficientsReport {
    fn from(a: &AeroCoefficients) -> Self {
        Self {
            c2th: a.c2th,
            c2v: a.c2v,
            c2w: a.c2w,
            c3th: a.c3th,
            c3v: a.c3v,
            c3w: a.c3w,
        }
    }
}

/// The section shown with every report, labelled illustrative where it is (SPEC §1).
#[derive(Debug, Serialize)]
pub struct SectionReport {
    /// The section's name.
    pub name: String,
    /// `theta0` (degrees).
    pub theta0_deg: f64,
    /// True for the illustrative `CS1-like` / `CS2-like` sections of SPEC §1.
    pub illustrative: bool,
}

impl SectionReport {
    /// The report of the case's section.
    pub fn of(case: &Case) -> Self {
        Self {
            name: case.section.name.clone(),
            theta0_deg: case.section.theta0.to_degrees(),
            illustrative: case.section.is_illustrative(),
        }
    }
}

/// `gallop state` (SPEC §10).
#[derive(Debug, Serialize)]
pub struct StateReport {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing of the cable plane (degrees).
    pub phi_deg: f64,
    /// Prestress `T` (N).
    pub tension: f64,
    /// Curvature (1/m).
    pub kappa: f64,
    /// Midspan sag (m).
    pub sag: f64,
    /// Irvine's parameter.
    pub lambda2: f64,
    /// `8 d / l`.
    pub delta: f64,
    /// `T / EA`.
    pub tau: f64,
    /// In-plane load `p` (N/m).
    pub load: f64,
    /// Validity warnings (paper §3.1).
    pub warnings: Vec<String>,
    /// The in-plane trial functions of the case.
    pub in_plane: Vec<FunctionReport>,
    /// The out-of-plane trial functions of the case.
    pub out_of_plane: Vec<FunctionReport>,
    /// Appendix B coefficients.
    pub coefficients: CoefficientsReport,
    /// Every swing of the path at this wind (degrees), where the path folds back over `U`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub equilibria: Option<Vec<f64>>,
    /// The section.
    pub section: SectionReport,
}

impl StateReport {
    /// The report of one wind point of a case.
    pub fn new(case: &Case, point: &WindPoint) -> Self {
        let s = &point.state;
        let function = |f: TrialFunction| FunctionReport {
            name: f.to_string(),
            omega: trial::omega(f, &point.inputs),
            b: match f {
                TrialFunction::InPlane(InPlane::Sym(j)) => {
                    Some(point.inputs.sym_roots[j as usize - 1])
                }
                _ => None,
            },
        };
        Self {
            wind: s.wind,
            phi_deg: s.phi.to_degrees(),
            tension: s.tension,
            kappa: s.kappa,
            sag: s.sag,
            lambda2: s.lambda2,
            delta: s.delta,
            tau: s.tau,
            load: s.load,
            warnings: s.warnings.clone(),
            in_plane: case
                .trial
                .in_plane
                .iter()
                .map(|&p| function(TrialFunction::InPlane(p)))
                .collect(),
            out_of_plane: case
                .trial
                .out_of_plane
                .iter()
                .map(|&k| function(TrialFunction::OutOfPlane(k)))
                .collect(),
            coefficients: CoefficientsReport::from(&point.aero),
            equilibria: (point.equilibria.len() > 1)
                .then(|| point.equilibria.iter().map(|p| p.to_degrees()).collect()),
            section: SectionReport::of(case),
        }
    }
}

/// A matrix as an array of rows.
pub fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

/// `gallop assemble` (SPEC §10).
#[derive(Debug, Serialize)]
pub struct AssembleReport {
    /// Wind speed (m/s).
    pub wind: f64,
    /// `generated` or `reference`.
    pub assembler: String,
    /// Trial-function names in matrix order (in-plane first).
    pub trial: Vec<String>,
    /// Mass matrix.
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
    /// Damping matrix (aerodynamic plus structural).
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    /// Stiffness matrix.
    #[serde(rename = "K")]
    pub k: Vec<Vec<f64>>,
    /// Circulatory matrix.
    #[serde(rename = "H")]
    pub h: Vec<Vec<f64>>,
}

/// One row of `gallop sweep` (SPEC §10).
#[derive(Debug, Serialize)]
pub struct SweepRow {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing (degrees).
    pub phi_deg: f64,
    /// Prestress `T` (N).
    pub tension: f64,
    /// `max Re lambda` (1/s).
    pub max_re: f64,
    /// Every eigenvalue `[re, im]` (1/s), sorted by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
}

impl SweepRow {
    /// The rows of a sweep over the path points it was computed on.
    pub fn rows(points: &[WindPoint], sweep: &[SweepPoint]) -> Vec<SweepRow> {
        points
            .iter()
            .zip(sweep)
            .map(|(p, s)| SweepRow {
                wind: s.wind,
                phi_deg: p.state.phi.to_degrees(),
                tension: p.state.tension,
                max_re: s.max_re,
                eigenvalues: s.eigenvalues.iter().map(|z| [z.re, z.im]).collect(),
            })
            .collect()
    }

    /// The rows as CSV: `wind,phi_deg,tension,max_re,re1,im1,re2,im2,…`.
    pub fn csv(rows: &[SweepRow]) -> anyhow::Result<String> {
        let mut w = csv::Writer::from_writer(Vec::new());
        let count = rows.first().map_or(0, |r| r.eigenvalues.len());
        let mut header = vec![
            "wind".to_string(),
            "phi_deg".into(),
            "tension".into(),
            "max_re".into(),
        ];
        for i in 1..=count {
            header.push(format!("re{i}"));
            header.push(format!("im{i}"));
        }
        w.write_record(&header)?;
        for r in rows {
            let mut rec = vec![
                r.wind.to_string(),
                r.phi_deg.to_string(),
                r.tension.to_string(),
                r.max_re.to_string(),
            ];
            for e in &r.eigenvalues {
                rec.push(e[0].to_string());
                rec.push(e[1].to_string());
            }
            w.write_record(&rec)?;
        }
        Ok(String::from_utf8(
            w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?,
        )?)
    }
}

/// One critical speed (SPEC §10 `critical`).
#[derive(Debug, Serialize)]
pub struct CriticalPoint {
    /// Wind speed (m/s), refined to `1e-8 U`.
    pub wind: f64,
    /// `loses` or `regains`.
    pub kind: &'static str,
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
            kind: h.kind.as_str(),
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

/// `gallop critical` (SPEC §10).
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
    pub assembler: String,
    /// The section.
    pub section: SectionReport,
}

impl CriticalReport {
    /// The report of two analyses of one case.
    pub fn new(case: &Case, assembler: &str, with: &Analysis, without: &Analysis) -> Self {
        let points = |v: &[HopfPoint]| v.iter().map(CriticalPoint::from).collect::<Vec<_>>();
        Self {
            with_circulatory: points(&with.critical),
            without_circulatory: points(&without.critical),
            branches: BranchCrossings {
                with_circulatory: points(&with.branches),
                without_circulatory: points(&without.branches),
            },
            trial: case.trial.names(),
            assembler: assembler.to_string(),
            section: SectionReport::of(case),
        }
    }

    /// A readable table.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let ill = if self.section.illustrative {
            " (illustrative section, SPEC §1)"
        } else {
            ""
        };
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
                let verb = if p.kind == "loses" {
                    "loses stability"
                } else {
                    "regains stability"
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
