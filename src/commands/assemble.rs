//! `gallop assemble CASE --wind U [--assembler generated|reference]` (docs/cli.md).

use super::{checked_wind, note};
use crate::cli::Format;
use anyhow::Result;
use gallop::assemblers::{self, AssemblerKind};
use gallop::output::{emit, json_text};
use gallop::reports::assemble::AssembleReport;
use gallop_model::{Case, path};

/// Prints the Galerkin matrices at `wind`.
pub fn run(case: &Case, wind: f64, asked: Option<AssemblerKind>, format: Format) -> Result<()> {
    let point = path::at_wind(case, checked_wind(wind)?)?;
    let chosen = assemblers::choose(&case.trial, asked)?;
    if let Some(text) = &chosen.note {
        note(text);
    }
    let matrices = chosen.assembler.assemble(&point.inputs)?;
    let report = AssembleReport::new(point.state.wind, chosen.kind, case.trial.names(), &matrices);
    match format {
        Format::Json => emit(&json_text(&report)?),
        Format::Table => emit(&report.table(&case.trial.to_string())),
    }
}
