//! `gallop state CASE --wind U` (docs/cli.md).

use super::{checked_wind, warn};
use crate::cli::Format;
use anyhow::Result;
use gallop::output::{emit, json_text};
use gallop::reports::state::StateReport;
use gallop_model::{Case, continuation, path};

/// Prints the reference state at `wind`.
pub fn run(case: &Case, wind: f64, format: Format) -> Result<()> {
    let wind = checked_wind(wind)?;
    let point = path::at_wind(case, wind)?;
    let equilibria = continuation::equilibria_at(case, wind)?;
    let report = StateReport::new(case, &point, &equilibria.phi);
    for w in &report.warnings {
        warn(w);
    }
    match format {
        Format::Json => emit(&json_text(&report)?),
        Format::Table => emit(&report.table()),
    }
}
