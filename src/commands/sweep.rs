//! `gallop sweep CASE [--no-circulatory]` (SPEC §10): the spectrum along the wind grid.

use super::analysis::CaseAnalysis;
use super::{emit, print_json};
use crate::assemblers;
use crate::cli::{AssemblerChoice, Format};
use crate::report::SweepRow;
use anyhow::Result;
use gallop_model::Case;

/// Prints one row per wind speed of the grid.
pub fn run(
    case: &Case,
    no_circulatory: bool,
    choice: Option<AssemblerChoice>,
    format: Format,
) -> Result<()> {
    let assembler = assemblers::choose(&case.trial, choice)?;
    let analysis = CaseAnalysis::new(case, assembler.as_ref())?;
    let result = analysis.analyse(!no_circulatory)?;
    let rows = SweepRow::rows(analysis.path.points(), &result.sweep);
    match format {
        Format::Json => print_json(&rows),
        Format::Csv => emit(&SweepRow::csv(&rows)?),
        Format::Table => {
            let mut out = format!(
                "{:>8} {:>11} {:>12} {:>14}  leading eigenvalue\n",
                "U (m/s)", "phi (deg)", "T (N)", "max Re (1/s)"
            );
            for r in &rows {
                let lead = r
                    .eigenvalues
                    .first()
                    .map(|e| format!("{:.6e} {:+.6}i", e[0], e[1]))
                    .unwrap_or_default();
                out += &format!(
                    "{:>8.3} {:>11.5} {:>12.3} {:>14.6e}  {lead}\n",
                    r.wind, r.phi_deg, r.tension, r.max_re
                );
            }
            emit(&out)
        }
    }
}
