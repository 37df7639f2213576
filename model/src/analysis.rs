//! The stability analysis of a case (docs/model.md §7): trace the equilibrium path over the
//! case's wind grid, assemble the matrices once, and follow the path leg by leg, in path
//! order: sweep the spectrum and refine its crossings on each leg, and add the static changes
//! of stability at the folds between legs; with `H` kept or neglected. Also the first loss
//! of stability and the regain after it, which `critical`, `study` and the complete model ask
//! for.

use crate::assembler::{Assembler, Matrices};
use crate::case::Case;
use crate::continuation::{ModelLimit, PointKind, land_on_leg};
use crate::error::ModelError;
use crate::path::{PathMatrices, WindPoint};
use crate::stability::{
    self, Bifurcation, Circulatory, Complex, CrossingKind, HopfPoint, SweepPoint,
};

/// One equilibrium of the sweep with its spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysedPoint {
    /// The leg of the path it lies on (an index of [`PathMatrices::legs`]).
    pub leg: usize,
    /// The equilibrium: reference state, coefficients, kernel inputs.
    pub point: WindPoint,
    /// Its spectrum, with branch ids unique over the whole analysis.
    pub spectrum: SweepPoint,
}

/// A fold of the equilibrium path within the wind grid (docs/model.md §3.1): where the path
/// turns back over `U`, and where a cable that reaches it jumps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fold {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing (rad).
    pub phi: f64,
    /// True when `U` rises along the path into the fold (a rising wind carries a cable to
    /// it), false when it falls (a falling wind does, from the leg after it).
    pub reached_rising: bool,
    /// The swing (rad) of the equilibrium at the same wind that a cable passing the fold
    /// jumps to: a rising wind carries a cable along the leg before a fold reached rising, and
    /// it lands on the nearest leg after the next one that reaches the wind; a falling wind
    /// carries it backwards along the leg after a fold reached falling, and it lands on the
    /// nearest leg before the fold's own leg.
    pub jump_to_phi: Option<f64>,
}

/// The whole stability analysis of one wind grid, `H` kept or neglected (docs/model.md §7).
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Whether the circulatory matrix `H` was kept.
    pub circulatory: Circulatory,
    /// The spectrum at every grid wind the path reaches, in path order: in increasing wind
    /// where the path does not fold, a wind once per leg that reaches it where it does.
    pub sweep: Vec<AnalysedPoint>,
    /// Changes of stability of the equilibrium, in path order: zeros of `max Re lambda` on a
    /// statically stable leg, and the folds where static stability changes while the spectrum
    /// is stable.
    pub critical: Vec<HopfPoint>,
    /// Every crossing of `Re lambda = 0` by a tracked complex pair, in path order.
    pub branches: Vec<HopfPoint>,
    /// Where the path leaves the model within the grid (the analysis stops there), if it does.
    pub model_limit: Option<ModelLimit>,
    /// The folds of the path within the grid, in path order.
    pub folds: Vec<Fold>,
}

impl Analysis {
    /// The first point, in path order, where the equilibrium loses stability, if any.
    pub fn first_loss(&self) -> Option<&HopfPoint> {
        self.critical.iter().find(|c| c.kind == CrossingKind::Loses)
    }

    /// The first point, in path order, where the equilibrium loses stability by a Hopf
    /// bifurcation (a complex pair: galloping starts), if any: what the complete model
    /// continues, since a static loss at a fold has no oscillation to follow.
    pub fn first_hopf_loss(&self) -> Option<&HopfPoint> {
        self.critical
            .iter()
            .find(|c| c.kind == CrossingKind::Loses && c.bifurcation == Bifurcation::Hopf)
    }

    /// The first point after [`Self::first_loss`] (in path order) where stability is
    /// regained, if any.
    pub fn first_regain(&self) -> Option<&HopfPoint> {
        let loss = self
            .critical
            .iter()
            .position(|c| c.kind == CrossingKind::Loses)?;
        self.critical[loss + 1..]
            .iter()
            .find(|c| c.kind == CrossingKind::Regains)
    }
}

/// A case ready for analyses: its equilibrium path over the case's wind grid with the
/// Galerkin matrices assembled once ([`PathMatrices`]), for any number of analyses (with and
/// without `H`) on it.
pub struct CaseAnalysis<'a> {
    case: &'a Case,
    path: PathMatrices<'a>,
    winds: Vec<f64>,
}

impl<'a> CaseAnalysis<'a> {
    /// Traces the path of `case` over its wind grid and assembles it with `assembler`.
    pub fn new(case: &'a Case, assembler: &'a dyn Assembler) -> Result<Self, ModelError> {
        let winds = case.wind.speeds();
        let path = PathMatrices::new(case, assembler, &winds)?;
        Ok(Self { case, path, winds })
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
        let mut analysis = Analysis {
            circulatory,
            sweep: Vec::new(),
            critical: Vec::new(),
            branches: Vec::new(),
            model_limit: self.path.limit(),
            folds: self.folds()?,
        };
        let mut next_branch = 0;
        for (k, lg) in self.path.legs().iter().enumerate() {
            if lg.points.is_empty() {
                continue;
            }
            let mut fill = |wind: f64, out: &mut Matrices| {
                progress();
                self.path.matrices_at(k, wind, out)
            };
            let winds = lg.winds();
            let mut sweep = stability::sweep::<ModelError, _>(&winds, circulatory, &mut fill)?;
            let crossings = stability::critical_speeds(&sweep, circulatory, &mut fill)?;
            let offset = next_branch;
            for s in &mut sweep {
                for t in &mut s.tracked {
                    t.branch += offset;
                    next_branch = next_branch.max(t.branch + 1);
                }
            }
            for i in lg.path_order() {
                if lg.on_grid[i] {
                    analysis.sweep.push(AnalysedPoint {
                        leg: k,
                        point: lg.points[i].clone(),
                        spectrum: sweep[i].clone(),
                    });
                }
            }
            let on_path = |mut crossings: Vec<HopfPoint>| -> Result<Vec<HopfPoint>, ModelError> {
                if !lg.leg.rising {
                    crossings.reverse();
                }
                for h in &mut crossings {
                    if !lg.leg.rising {
                        h.kind = h.kind.reversed();
                    }
                    h.branch = h.branch.map(|b| b + offset);
                    h.leg = Some(k);
                    h.phi = land_on_leg(self.case, self.path.path(), &lg.leg, h.wind)?;
                }
                Ok(crossings)
            };
            let critical = on_path(crossings.critical)?;
            if lg.leg.statically_stable {
                analysis.critical.extend(critical);
            }
            analysis.branches.extend(on_path(crossings.branches)?);
            if let Some(fold) = self.fold_crossing(k, &winds, &sweep)? {
                analysis.critical.push(fold);
            }
        }
        Ok(analysis)
    }

    /// The change of stability at the fold that ends leg `k`, if the fold is within the grid
    /// and the spectrum there (`sweep` of the leg at `winds`) is stable: static stability is
    /// lost (leaving a statically stable leg) or regained there (docs/model.md §7).
    fn fold_crossing(
        &self,
        k: usize,
        winds: &[f64],
        sweep: &[SweepPoint],
    ) -> Result<Option<HopfPoint>, ModelError> {
        let legs = self.path.legs();
        let lg = &legs[k];
        let path = self.path.path();
        let fold = &path.points[lg.leg.last];
        if fold.kind != PointKind::Fold || k + 1 >= legs.len() {
            return Ok(None);
        }
        let Some(i) = winds.iter().position(|&w| w == fold.wind) else {
            return Ok(None);
        };
        let max_re = sweep[i].max_re;
        if max_re >= 0.0 {
            return Ok(None);
        }
        let kind = if lg.leg.statically_stable {
            CrossingKind::Loses
        } else {
            CrossingKind::Regains
        };
        let jump_to_phi = if kind == CrossingKind::Loses && lg.leg.rising {
            self.jump_target(k, fold.wind)?
        } else {
            None
        };
        Ok(Some(HopfPoint {
            wind: fold.wind,
            kind,
            frequency: 0.0,
            eigenvalue: Complex::new(0.0, 0.0),
            mode: Vec::new(),
            branch: None,
            max_re,
            re_slope: None,
            bifurcation: Bifurcation::Fold,
            phi: Some(fold.phi),
            jump_to_phi,
            leg: Some(k),
        }))
    }

    /// The folds of the path within the grid: every leg but the last ends at one.
    fn folds(&self) -> Result<Vec<Fold>, ModelError> {
        let legs = self.path.legs();
        let path = self.path.path();
        let (lowest, highest) = match (self.winds.first(), self.winds.last()) {
            (Some(&a), Some(&b)) => (a, b),
            _ => return Ok(Vec::new()),
        };
        let mut folds = Vec::new();
        for (k, lg) in legs.iter().enumerate() {
            let end = &path.points[lg.leg.last];
            if end.kind != PointKind::Fold || end.wind < lowest || end.wind > highest {
                continue;
            }
            let beyond: Box<dyn Iterator<Item = &crate::path::LegGrid>> = if lg.leg.rising {
                Box::new(legs.iter().skip(k + 2))
            } else {
                Box::new(legs[..k].iter().rev())
            };
            let mut jump_to_phi = None;
            for other in beyond {
                if let Some(phi) = land_on_leg(self.case, path, &other.leg, end.wind)? {
                    jump_to_phi = Some(phi);
                    break;
                }
            }
            folds.push(Fold {
                wind: end.wind,
                phi: end.phi,
                reached_rising: lg.leg.rising,
                jump_to_phi,
            });
        }
        Ok(folds)
    }

    /// The swing (rad) a cable at the fold ending leg `k` (wind `wind`, m/s) jumps to: the
    /// equilibrium at the same wind on the first later leg that is statically stable.
    fn jump_target(&self, k: usize, wind: f64) -> Result<Option<f64>, ModelError> {
        let path = self.path.path();
        for lg in self.path.legs().iter().skip(k + 2) {
            if lg.leg.statically_stable
                && let Some(phi) = land_on_leg(self.case, path, &lg.leg, wind)?
            {
                return Ok(Some(phi));
            }
        }
        Ok(None)
    }
}
