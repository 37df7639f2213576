//! The stability analysis of a case, shared by `sweep`, `critical` and `analyse` (SPEC §7):
//! the equilibrium path on the case's wind grid, assembled once, then analysed with and
//! without the circulatory matrix `H`.

use crate::progress;
use anyhow::Result;
use gallop_model::analysis::PathMatrices;
use gallop_model::stability::{self, Analysis};
use gallop_model::{Assembler, Case, ModelError};

/// The path of a case and its assembler, ready for analyses.
pub struct CaseAnalysis<'a> {
    /// The matrices along the path.
    pub path: PathMatrices<'a>,
    /// The wind grid (m/s).
    pub winds: Vec<f64>,
}

impl<'a> CaseAnalysis<'a> {
    /// Follows the path of `case` over its wind grid.
    pub fn new(case: &'a Case, assembler: &'a dyn Assembler) -> Result<Self> {
        let winds = case.wind.speeds();
        let path = PathMatrices::new(case, assembler, &winds)?;
        Ok(Self { path, winds })
    }

    /// The sweep and its refined crossings, with `H` kept or dropped.
    pub fn analyse(&self, with_circulatory: bool) -> Result<Analysis> {
        let label = if with_circulatory {
            "sweep (with H)"
        } else {
            "sweep (H neglected)"
        };
        let bar = progress::bar(self.winds.len() as u64, label);
        let result =
            stability::analyse_with::<ModelError, _>(&self.winds, with_circulatory, |u, out| {
                bar.inc(1);
                self.path.matrices_into(u, out)
            });
        bar.finish_and_clear();
        Ok(result?)
    }
}
