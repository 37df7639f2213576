//! `gallop state CASE --wind U` (SPEC §10).

use super::{checked_wind, emit, print_json};
use crate::cli::Format;
use crate::report::StateReport;
use anyhow::Result;
use gallop_model::{Case, analysis};

/// Prints the reference state at `wind`.
pub fn run(case: &Case, wind: f64, format: Format) -> Result<()> {
    let point = analysis::at_wind(case, checked_wind(wind)?)?;
    let report = StateReport::new(case, &point);
    for w in &report.warnings {
        eprintln!("gallop: warning: {w}");
    }
    match format {
        Format::Json => print_json(&report),
        Format::Table | Format::Csv => emit(&table(&report)),
    }
}

fn table(r: &StateReport) -> String {
    let mut out = String::new();
    let illustrative = if r.section.illustrative {
        " (illustrative section, SPEC §1)"
    } else {
        ""
    };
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
