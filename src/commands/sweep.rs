//! `gallop sweep CASE [--no-circulatory]` (docs/cli.md): the spectrum along the wind grid.

use super::{note, warn};
use crate::cli::RowsFormat;
use anyhow::Result;
use gallop::assemblers::{self, AssemblerKind};
use gallop::output::{emit, json_text};
use gallop::progress;
use gallop::reports::critical::ModelLimitReport;
use gallop::reports::sweep::SweepRow;
use gallop_model::Case;
use gallop_model::analysis::CaseAnalysis;
use gallop_model::stability::Circulatory;

/// Prints one row per wind speed of the grid.
pub fn run(
    case: &Case,
    no_circulatory: bool,
    asked: Option<AssemblerKind>,
    format: RowsFormat,
) -> Result<()> {
    let chosen = assemblers::choose(&case.trial, asked)?;
    if let Some(text) = &chosen.note {
        note(text);
    }
    let circulatory = if no_circulatory {
        Circulatory::Neglected
    } else {
        Circulatory::Kept
    };
    let analysis = CaseAnalysis::new(case, chosen.assembler.as_ref())?;
    let bar = progress::bar(analysis.winds().len() as u64, progress::label(circulatory));
    let result = analysis.analyse(circulatory, &|| bar.inc(1));
    bar.finish_and_clear();
    let result = result?;
    if let Some(limit) = &result.model_limit {
        warn(&ModelLimitReport::from(limit).sentence());
    }
    let rows = SweepRow::rows(&result);
    match format {
        RowsFormat::Json => emit(&json_text(&rows)?),
        RowsFormat::Csv => emit(&SweepRow::csv(&rows)?),
        RowsFormat::Table => emit(&SweepRow::table(&rows)),
    }
}
