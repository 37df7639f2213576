//! `summary.txt` of `gallop analyse` (docs/cli.md): the case, its critical speeds, warnings,
//! the complete-model check and the files written beside it.

use super::critical::CriticalReport;
use crate::assemblers::AssemblerKind;
use crate::output_dir::OutputDir;
use gallop_model::Case;
use gallop_model::path::WindPoint;

/// The summary of one case's folder.
pub fn summary(
    case: &Case,
    assembler: AssemblerKind,
    points: &[&WindPoint],
    folds: usize,
    report: &CriticalReport,
    complete: &str,
    files: &OutputDir,
) -> String {
    let mut out = String::new();
    let source = case
        .path
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_else(|| "(in memory)".into());
    out += &format!("gallop analyse {source}\n\n");
    let c = &case.cable;
    out += &format!(
        "cable: span {} m, sag {} m, mass {} kg/m, EA {} N, EI {} N m², GJ {} N m², D {} m, damping {}\n",
        c.span, c.sag, c.mass, c.ea, c.ei, c.gj, c.diameter, c.damping
    );
    out += &format!("trial set {}  ({} assembler)\n", case.trial, assembler);
    if let (Some(first), Some(last)) = (points.first(), points.last()) {
        out += &format!(
            "wind grid {} to {} m/s ({} points on the path); swing {:.3}° to {:.3}°; tension {:.1} to {:.1} N\n",
            first.state.wind,
            last.state.wind,
            points.len(),
            first.state.phi.to_degrees(),
            last.state.phi.to_degrees(),
            first.state.tension,
            last.state.tension
        );
    }
    out.push('\n');
    out += &report.table();
    let mut warnings: Vec<&String> = points.iter().flat_map(|p| &p.state.warnings).collect();
    warnings.dedup();
    if let Some(w) = warnings.first() {
        out += &format!("\nwarnings ({} wind speeds): {w}\n", warnings.len());
    }
    if folds > 0 {
        out += &format!(
            "\nthe equilibrium path folds back over U ({folds} fold(s)): the analysis follows it leg by leg, so a wind the path meets more than once is analysed on each leg (see `gallop state` for every equilibrium at a wind).\n"
        );
    }

    out += complete;
    let names: Vec<&str> = files.names().collect();
    out += &format!("\nfiles: {}, summary.txt, index.html\n", names.join(", "));
    out
}
