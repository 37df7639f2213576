//! `gallop state` (docs/cli.md): the reference state at one wind speed.

use super::SectionReport;
use gallop_model::path::WindPoint;
use gallop_model::trial::{self, TrialFunction};
use gallop_model::{AeroCoefficients, Case, InPlane};
use serde::Serialize;

/// One trial function with its frequency at the state (docs/cli.md `in_plane` / `out_of_plane`).
#[derive(Debug, Serialize)]
pub struct FunctionReport {
    /// `sym<j>`, `anti<j>` or `w<k>`.
    pub name: String,
    /// Natural frequency of the function alone (rad/s), docs/model.md §5.
    pub omega: f64,
    /// Irvine root `b`, only for `sym<j>`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub b: Option<f64>,
}

/// `gallop state` (docs/cli.md).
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
    pub coefficients: AeroCoefficients,
    /// Every swing of the path at this wind (degrees), where the path folds back over `U`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub equilibria: Option<Vec<f64>>,
    /// The section.
    pub section: SectionReport,
}

impl StateReport {
    /// The report of `gallop state` for `case` at `wind` (m/s, checked by the caller): the
    /// first equilibrium of the path there, with every equilibrium where the path folds.
    pub fn at(case: &Case, wind: f64) -> Result<Self, gallop_model::ModelError> {
        let point = gallop_model::path::at_wind(case, wind)?;
        let equilibria = gallop_model::continuation::equilibria_at(case, wind)?;
        Ok(Self::new(case, &point, &equilibria.phi))
    }

    /// The report of one wind point of a case; `equilibria` are every swing (rad) of the path
    /// at its wind, in path order.
    pub fn new(case: &Case, point: &WindPoint, equilibria: &[f64]) -> Self {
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
            coefficients: point.aero,
            equilibria: (equilibria.len() > 1)
                .then(|| equilibria.iter().map(|p| p.to_degrees()).collect()),
            section: SectionReport::of(case),
        }
    }
}

impl StateReport {
    /// A readable table.
    pub fn table(&self) -> String {
        let r = self;
        let mut out = String::new();
        let illustrative = r.section.illustrative_label();
        out += &format!(
            "section            {}{illustrative}, theta0 = {:.3}°\n",
            r.section.name, r.section.theta0_deg
        );
        out += &format!("wind speed U       {:.4} m/s\n", r.wind);
        out += &format!("swing phi          {:.6}°\n", r.phi_deg);
        if let Some(eq) = &r.equilibria {
            let all: Vec<String> = eq.iter().map(|p| format!("{p:.6}°")).collect();
            out += &format!(
                "equilibria         {} (the path folds back over U)\n",
                all.join(", ")
            );
        }
        out += &format!("in-plane load p    {:.6} N/m\n", r.load);
        out += &format!("tension T          {:.3} N\n", r.tension);
        out += &format!("curvature kappa    {:.6e} 1/m\n", r.kappa);
        out += &format!("sag d              {:.5} m\n", r.sag);
        out += &format!("lambda²            {:.5}\n", r.lambda2);
        out += &format!("delta = 8d/l       {:.6}\n", r.delta);
        out += &format!("tau = T/EA         {:.6e}\n", r.tau);
        out += "trial functions    omega (rad/s)   b\n";
        for f in r.in_plane.iter().chain(&r.out_of_plane) {
            let b =
                f.b.map(|b| format!("{b:.6} ({:.5} pi)", b / std::f64::consts::PI))
                    .unwrap_or_default();
            out += &format!("  {:<16} {:<15.6} {b}\n", f.name, f.omega);
        }
        let c = &r.coefficients;
        out += "Appendix B coefficients\n";
        out += &format!(
            "  c2th {:>14.6e}   c2v {:>14.6e}   c2w {:>14.6e}\n",
            c.c2th, c.c2v, c.c2w
        );
        out += &format!(
            "  c3th {:>14.6e}   c3v {:>14.6e}   c3w {:>14.6e}\n",
            c.c3th, c.c3v, c.c3w
        );
        for w in &r.warnings {
            out += &format!("warning: {w}\n");
        }
        out
    }
}
