//! `gallop critical CASE` (docs/cli.md): the wind speeds where the equilibrium loses or
//! regains stability, with and without the circulatory matrix.

use super::note;
use crate::cli::Format;
use anyhow::Result;
use gallop::analyse::analyse_both;
use gallop::assemblers::{self, AssemblerKind};
use gallop::output::{emit, json_text};
use gallop::reports::critical::CriticalReport;
use gallop_model::Case;
use gallop_model::analysis::CaseAnalysis;

/// Prints the critical speeds of `case`, with their sensitivities when asked for.
pub fn run(
    case: &Case,
    sensitivities: bool,
    asked: Option<AssemblerKind>,
    format: Format,
) -> Result<()> {
    let chosen = assemblers::choose(&case.trial, asked)?;
    if let Some(text) = &chosen.note {
        note(text);
    }
    let analysis = CaseAnalysis::new(case, chosen.assembler.as_ref())?;
    let [with, without] = analyse_both(&analysis)?;
    let mut report = CriticalReport::new(case, chosen.kind, &with, &without);
    if sensitivities {
        report.add_sensitivities(case, chosen.assembler.as_ref(), &with, &without)?;
    }
    match format {
        Format::Json => emit(&json_text(&report)?),
        Format::Table => emit(&report.table()),
    }
}
