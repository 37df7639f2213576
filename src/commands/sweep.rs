//! `gallop sweep CASE [--no-circulatory]` (docs/cli.md): the spectrum along the wind grid,
//! written row by row as the analysis goes.

use super::{note, warn};
use crate::cli::RowsFormat;
use anyhow::{Context, Result};
use gallop::assemblers::{self, AssemblerKind};
use gallop::output::is_broken_pipe;
use gallop::progress::{self, Progress};
use gallop::reports::critical::ModelLimitReport;
use gallop::reports::sweep::{SweepFormat, SweepRow, SweepWriter};
use gallop_model::Case;
use gallop_model::analysis::{AnalysedPoint, PathStream};
use gallop_model::stability::Circulatory;
use std::io::BufWriter;

/// Prints one row per wind speed of the grid, each as soon as it is computed: the case, the
/// assembler and the equilibrium path (with the model's limit) are checked before the first
/// byte; a failure further on (a solver that does not converge at some wind speed) ends the
/// output after the rows before it (docs/cli.md).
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
    let stream = PathStream::new(case, chosen.assembler.as_ref())?;
    if let Some(limit) = &stream.model_limit() {
        warn(&ModelLimitReport::from(limit).sentence());
    }
    let format = match format {
        RowsFormat::Table => SweepFormat::Table,
        RowsFormat::Json => SweepFormat::Json,
        RowsFormat::Csv => SweepFormat::Csv,
    };
    let mut writer = SweepWriter::new(BufWriter::new(std::io::stdout().lock()), format);
    let bar = Progress::new(stream.winds().len() as u64, progress::label(circulatory));
    let mut write_row = |_, p: &AnalysedPoint| {
        writer
            .row(&SweepRow::of(p))
            .context("cannot write to standard output")
    };
    let result =
        stream.analyse::<anyhow::Error>(&[circulatory], &|| bar.step(), Some(&mut write_row));
    drop(bar);
    let result = result.and_then(|_| {
        writer
            .finish()
            .map(drop)
            .context("cannot write to standard output")
    });
    match result {
        Err(e) if is_broken_pipe(&e) => Ok(()),
        other => other,
    }
}
