//! `gallop state CASE --wind U` (docs/cli.md).

use super::{checked_wind, warn};
use crate::cli::Format;
use anyhow::Result;
use gallop::output::{emit, json_text};
use gallop::reports::state::StateReport;
use gallop_model::Case;

/// Prints the reference state at `wind`.
pub fn run(case: &Case, wind: f64, format: Format) -> Result<()> {
    let report = StateReport::at(case, checked_wind(wind)?)?;
    for w in &report.warnings {
        warn(w);
    }
    match format {
        Format::Json => emit(&json_text(&report)?),
        Format::Table => emit(&report.table()),
    }
}
