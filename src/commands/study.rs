//! `gallop study CASE --sag … --damping … --theta0 …` (docs/cli.md): the first critical wind
//! speeds over a grid of case parameters, one row per point, analysed in parallel.

use super::note;
use crate::cli::RowsFormat;
use anyhow::Result;
use gallop::assemblers::AssemblerKind;
use gallop::output::{emit, json_text};
use gallop::study::{self, StudyGrid};
use gallop_model::{Case, Parameter};

/// Prints one row per point of the grid of `sag`, `damping` and `theta0_deg` values.
pub fn run(
    case: &Case,
    sag: Vec<f64>,
    damping: Vec<f64>,
    theta0_deg: Vec<f64>,
    asked: Option<AssemblerKind>,
    format: RowsFormat,
) -> Result<()> {
    let grid = StudyGrid {
        axes: vec![
            (Parameter::Sag, sag),
            (Parameter::Damping, damping),
            (Parameter::Theta0Deg, theta0_deg),
        ],
    };
    let report = study::run(case, &grid, asked)?;
    if let Some(text) = &report.note {
        note(text);
    }
    match format {
        RowsFormat::Json => emit(&json_text(&report.rows)?),
        RowsFormat::Csv => emit(&report.csv()?),
        RowsFormat::Table => emit(&report.table()),
    }
}
