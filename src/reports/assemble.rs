//! `gallop assemble` (docs/cli.md): the Galerkin matrices at one wind speed.

use crate::assemblers::{AssemblerKind, Chosen};
use gallop_model::Matrices;
use nalgebra::DMatrix;
use serde::Serialize;

/// A matrix as an array of rows.
fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

/// `gallop assemble` (docs/cli.md).
#[derive(Debug, Serialize)]
pub struct AssembleReport {
    /// Wind speed (m/s).
    pub wind: f64,
    /// `generated` or `reference`.
    pub assembler: AssemblerKind,
    /// Trial-function names in matrix order (in-plane first).
    pub trial: Vec<String>,
    /// Mass matrix.
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
    /// Damping matrix (aerodynamic plus structural).
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    /// Stiffness matrix.
    #[serde(rename = "K")]
    pub k: Vec<Vec<f64>>,
    /// Circulatory matrix.
    #[serde(rename = "H")]
    pub h: Vec<Vec<f64>>,
}

impl AssembleReport {
    /// The report of the matrices `m` at `wind` (m/s), assembled by `assembler` for the trial
    /// functions `trial` (names in matrix order).
    /// The report of `gallop assemble` for `case` at `wind` (m/s, checked by the caller) with
    /// the assembler `chosen`: the matrices at the first equilibrium of the path there.
    pub fn at(
        case: &gallop_model::Case,
        wind: f64,
        chosen: &Chosen,
    ) -> Result<Self, gallop_model::ModelError> {
        let point = gallop_model::path::at_wind(case, wind)?;
        let matrices = chosen.assembler.assemble(&point.inputs)?;
        Ok(Self::new(
            point.state.wind,
            chosen.kind,
            case.trial.names(),
            &matrices,
        ))
    }

    /// The report of matrices `m` at `wind`.
    pub fn new(wind: f64, assembler: AssemblerKind, trial: Vec<String>, m: &Matrices) -> Self {
        Self {
            wind,
            assembler,
            trial,
            m: rows(&m.m),
            c: rows(&m.c),
            k: rows(&m.k),
            h: rows(&m.h),
        }
    }

    /// A readable table: each matrix with the trial functions as row and column labels.
    pub fn table(&self, trial_set: &str) -> String {
        let mut out = format!(
            "wind {:.4} m/s, assembler {}, trial {trial_set}\n",
            self.wind, self.assembler
        );
        for (name, mat) in [
            ("M", &self.m),
            ("C", &self.c),
            ("K", &self.k),
            ("H", &self.h),
        ] {
            out += &format!("{name} =\n{}", matrix_table(mat, &self.trial));
        }
        out
    }
}

/// One matrix as a table with `names` on its rows and columns.
fn matrix_table(rows: &[Vec<f64>], names: &[String]) -> String {
    let mut out = format!("  {:>8}", "");
    for n in names {
        out += &format!(" {n:>14}");
    }
    out.push('\n');
    for (n, row) in names.iter().zip(rows) {
        out += &format!("  {n:>8}");
        for value in row {
            out += &format!(" {value:>14.6e}");
        }
        out.push('\n');
    }
    out
}
