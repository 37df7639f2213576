//! `gallop assemble CASE --wind U [--assembler generated|reference]` (docs/cli.md).

use super::{checked_wind, note};
use crate::cli::Format;
use anyhow::Result;
use gallop::assemblers::{self, AssemblerKind};
use gallop::output::{emit, json_text};
use gallop::reports::assemble::AssembleReport;
use gallop_model::Case;

/// Prints the Galerkin matrices at `wind`.
pub fn run(case: &Case, wind: f64, asked: Option<AssemblerKind>, format: Format) -> Result<()> {
    let wind = checked_wind(wind)?;
    let chosen = assemblers::choose(&case.trial, asked)?;
    if let Some(text) = &chosen.note {
        note(text);
    }
    let report = AssembleReport::at(case, wind, &chosen)?;
    match format {
        Format::Json => emit(&json_text(&report)?),
        Format::Table => emit(&report.table(&case.trial.to_string())),
    }
}
