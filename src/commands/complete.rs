//! `gallop complete CASE [--wind U] [--load B3]` (docs/cli.md, docs/model.md §8): the complete
//! model against the reduced one, the Galerkin side from the case's stability analysis.

use super::{checked_wind, note};
use crate::cli::Format;
use anyhow::Result;
use gallop::analyse::complete_report;
use gallop::assemblers;
use gallop::output::{emit, json_text};
use gallop_model::Case;

/// Prints the complete-model check of `case` at wind `wind` (m/s), static load `load` (N/m;
/// default the drag there).
pub fn run(case: &Case, wind: f64, load: Option<f64>, format: Format) -> Result<()> {
    let wind = checked_wind(wind)?;
    let load = load.map(checked_load).transpose()?;
    let chosen = assemblers::choose(&case.trial, None)?;
    if let Some(text) = &chosen.note {
        note(text);
    }
    let report = complete_report(case, &chosen, wind, load)?;
    match format {
        Format::Json => emit(&json_text(&report)?),
        Format::Table => emit(&report.table()),
    }
}

/// A `--load` given on the command line: finite, non-zero, at most 1e6 N/m in magnitude.
fn checked_load(load: f64) -> Result<f64> {
    Ok(gallop_model::validate::static_load("--load", load)?)
}
