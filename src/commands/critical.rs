//! `gallop critical CASE` (SPEC §10): the wind speeds where the equilibrium loses or regains
//! stability, with and without the circulatory matrix.

use super::analysis::CaseAnalysis;
use super::{emit, print_json};
use crate::assemblers;
use crate::cli::{AssemblerChoice, Format};
use crate::report::CriticalReport;
use anyhow::Result;
use gallop_model::Case;

/// Prints the critical speeds of `case`.
pub fn run(case: &Case, choice: Option<AssemblerChoice>, format: Format) -> Result<()> {
    let assembler = assemblers::choose(&case.trial, choice)?;
    let analysis = CaseAnalysis::new(case, assembler.as_ref())?;
    let with = analysis.analyse(true)?;
    let without = analysis.analyse(false)?;
    let report = CriticalReport::new(case, assembler.name(), &with, &without);
    match format {
        Format::Json => print_json(&report),
        Format::Table | Format::Csv => emit(&report.table()),
    }
}
