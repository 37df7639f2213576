//! `gallop critical CASE` (docs/cli.md): the wind speeds where the equilibrium loses or
//! regains stability, with and without the circulatory matrix.

use super::note;
use crate::cli::Format;
use anyhow::Result;
use gallop::analyse::critical_report;
use gallop::assemblers::{self, AssemblerKind};
use gallop::output::{emit, json_text};
use gallop_model::Case;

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
    let report = critical_report(case, &chosen, sensitivities)?;
    match format {
        Format::Json => emit(&json_text(&report)?),
        Format::Table => emit(&report.table()),
    }
}
