//! `gallop map CASE --vary NAME --from A --to B` (docs/cli.md): the critical speeds continued
//! in one parameter, with and without the circulatory matrix.

use super::note;
use crate::cli::RowsFormat;
use anyhow::Result;
use gallop::assemblers::{self, AssemblerKind};
use gallop::output::{emit, json_text};
use gallop::output_dir::OutputDir;
use gallop::reports::map::MapReport;
use gallop_model::Case;
use gallop_model::map::MapRequest;
use std::path::Path;

/// Prints the map of `request` for `case`, and writes its files into `out` when given.
pub fn run(
    case: &Case,
    request: &MapRequest,
    asked: Option<AssemblerKind>,
    format: RowsFormat,
    out: Option<&Path>,
) -> Result<()> {
    let chosen = assemblers::choose(&case.trial, asked)?;
    if let Some(text) = &chosen.note {
        note(text);
    }
    let report = MapReport::compute(case, &chosen, request)?;
    let json = json_text(&report)?;
    if let Some(dir) = out {
        let mut files = OutputDir::new();
        files.add("map.json", json.clone());
        files.add("map.csv", report.csv()?);
        files.add("map.svg", report.svg()?);
        files.commit(dir)?;
    }
    match format {
        RowsFormat::Json => emit(&json),
        RowsFormat::Csv => emit(&report.csv()?),
        RowsFormat::Table => emit(&report.table()),
    }
}
