//! The stability analysis of a case (docs/model.md §7): trace the equilibrium path over the
//! case's wind grid, assemble the matrices once, sweep the spectrum and refine its crossings,
//! with `H` kept or neglected; and the first loss of stability and the regain after it, which
//! `critical`, `study` and the complete model ask for.

use crate::assembler::Assembler;
use crate::case::Case;
use crate::error::ModelError;
use crate::path::PathMatrices;
use crate::stability::{self, Circulatory, CrossingKind, HopfPoint, SweepPoint};

/// The whole stability analysis of one wind grid, `H` kept or neglected (docs/model.md §7).
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Whether the circulatory matrix `H` was kept.
    pub circulatory: Circulatory,
    /// The spectrum at each wind speed of the grid.
    pub sweep: Vec<SweepPoint>,
    /// Changes of stability of the equilibrium (zeros of `max Re lambda`), in increasing wind.
    pub critical: Vec<HopfPoint>,
    /// Every crossing of `Re lambda = 0` by a tracked complex pair, in increasing wind.
    pub branches: Vec<HopfPoint>,
}

impl Analysis {
    /// The first point where the equilibrium loses stability, if any.
    pub fn first_loss(&self) -> Option<&HopfPoint> {
        self.critical.iter().find(|c| c.kind == CrossingKind::Loses)
    }

    /// The first point where stability is regained after [`Self::first_loss`], if any.
    pub fn first_regain(&self) -> Option<&HopfPoint> {
        let loss = self.first_loss()?.wind;
        self.critical
            .iter()
            .find(|c| c.kind == CrossingKind::Regains && c.wind > loss)
    }
}

/// A case ready for analyses: its equilibrium path over the case's wind grid with the
/// Galerkin matrices assembled once ([`PathMatrices`]), for any number of analyses (with and
/// without `H`) on it.
pub struct CaseAnalysis<'a> {
    path: PathMatrices<'a>,
    winds: Vec<f64>,
}

impl<'a> CaseAnalysis<'a> {
    /// Traces the path of `case` over its wind grid and assembles it with `assembler`.
    pub fn new(case: &'a Case, assembler: &'a dyn Assembler) -> Result<Self, ModelError> {
        let winds = case.wind.speeds();
        let path = PathMatrices::new(case, assembler, &winds)?;
        Ok(Self { path, winds })
    }

    /// The path and its matrices.
    pub fn path(&self) -> &PathMatrices<'a> {
        &self.path
    }

    /// The wind grid (m/s).
    pub fn winds(&self) -> &[f64] {
        &self.winds
    }

    /// The sweep and its refined crossings, `H` kept or neglected; `progress` is called once
    /// per wind speed the analysis evaluates (grid and refinement), for a progress bar.
    pub fn analyse(
        &self,
        circulatory: Circulatory,
        progress: &dyn Fn(),
    ) -> Result<Analysis, ModelError> {
        let mut fill = |wind: f64, out: &mut crate::Matrices| {
            progress();
            self.path.matrices_at(wind, out)
        };
        let sweep = stability::sweep::<ModelError, _>(&self.winds, circulatory, &mut fill)?;
        let crossings = stability::critical_speeds(&sweep, circulatory, &mut fill)?;
        Ok(Analysis {
            circulatory,
            sweep,
            critical: crossings.critical,
            branches: crossings.branches,
        })
    }
}
