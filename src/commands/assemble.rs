//! `gallop assemble CASE --wind U [--assembler generated|reference]` (SPEC §10).

use super::{checked_wind, emit, print_json};
use crate::assemblers;
use crate::cli::{AssemblerChoice, Format};
use crate::report::{AssembleReport, rows};
use anyhow::Result;
use gallop_model::{Case, analysis};
use nalgebra::DMatrix;

/// Prints the Galerkin matrices at `wind`.
pub fn run(case: &Case, wind: f64, choice: Option<AssemblerChoice>, format: Format) -> Result<()> {
    let point = analysis::at_wind(case, checked_wind(wind)?)?;
    let assembler = assemblers::choose(&case.trial, choice)?;
    let m = assembler.assemble(&point.inputs)?;
    let report = AssembleReport {
        wind: point.state.wind,
        assembler: assembler.name().to_string(),
        trial: case.trial.names(),
        m: rows(&m.m),
        c: rows(&m.c),
        k: rows(&m.k),
        h: rows(&m.h),
    };
    match format {
        Format::Json => print_json(&report),
        Format::Table | Format::Csv => {
            let mut out = format!(
                "wind {:.4} m/s, assembler {}, trial {}\n",
                report.wind, report.assembler, case.trial
            );
            for (name, mat) in [("M", &m.m), ("C", &m.c), ("K", &m.k), ("H", &m.h)] {
                out += &format!("{name} =\n{}", matrix_table(mat, &report.trial));
            }
            emit(&out)
        }
    }
}

fn matrix_table(m: &DMatrix<f64>, names: &[String]) -> String {
    let mut out = format!("  {:>8}", "");
    for n in names {
        out += &format!(" {n:>14}");
    }
    out.push('\n');
    for (i, n) in names.iter().enumerate() {
        out += &format!("  {n:>8}");
        for j in 0..m.ncols() {
            out += &format!(" {:>14.6e}", m[(i, j)]);
        }
        out.push('\n');
    }
    out
}
