//! Maps of the critical speeds over one parameter of the case (docs/model.md §7, *Maps*):
//! every change of stability that [`crate::analysis`] finds, continued in the parameter.
//!
//! # Method
//! Full analyses at `seeds` evenly spaced values of the parameter (the seed grid, ends
//! included) give the crossings to start from: every crossing of `Re lambda = 0` by a complex
//! pair on a statically stable leg of the path, and every fold of the path. Each is continued
//! by pseudo-arclength steps ([`crate::arclength`]) in a scaled plane `(a, b)` with
//! `a = (p − from) / (to − from)`:
//! - a **Hopf curve** `Re lambda(p, U) = 0` of one eigenvalue, `b = (U − U_lo) / (U_hi − U_lo)`
//!   over the case's wind grid: at each point the equilibrium is solved by Newton's method on
//!   `F(phi, U; p) = 0` from the swing carried along, the eigenvalue is found again by inverse
//!   iteration from the one carried along (and refused when another eigenvalue is nearer), and
//!   the gradient `(Re dlambda/dp, Re dlambda/dU)` comes from the eigenvalue derivatives of
//!   [`crate::sensitivity`];
//! - a **fold curve** `F_phi(phi, U(phi, p); p) = 0` on the path `U(phi, p)` that `F = 0`
//!   gives explicitly (docs/model.md §3.1), `b = phi / 90°`.
//!
//! The steps pass the turns of a curve in `p` (where a loss of stability and a regain meet
//! and the region where the cable gallops closes, or where it is born). A curve ends where it
//! leaves the range of `p` or the wind grid (its last point landed on the boundary), where it
//! closes on itself, or where it cannot be continued (the pair turns real, the path folds
//! under it, the model's limit). Passing a seed value, a curve locates its point there and
//! claims the seed's crossing, so that every crossing starts at most one curve.
//!
//! A point of a curve is a change of stability of the case at its value (a critical speed of
//! [`crate::analysis::Analysis::critical`]) only while every other eigenvalue is stable (and,
//! for a Hopf curve, the leg statically stable): the curves are cut into the stretches where
//! that holds, and the cuts, where another eigenvalue crosses, are located on the curve.
//! Curves that start and end between two seed values are not found: the seed grid bounds
//! the smallest region a map sees.

mod fold;
mod hopf;
mod trace;

use crate::analysis::{Analysis, CaseAnalysis};
use crate::assembler::Assembler;
use crate::case::{Case, Parameter};
use crate::error::ModelError;
use crate::stability::{Bifurcation, Circulatory, CrossingKind};
use crate::validate::InvalidValue;
use rayon::prelude::*;

/// What to map: `parameter` from `from` to `to` (units of the case file).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapRequest {
    /// The parameter varied.
    pub parameter: Parameter,
    /// Its first value.
    pub from: f64,
    /// Its last value (`> from`).
    pub to: f64,
    /// About how many points a curve that crosses the whole range has (`≥ 2`): the largest
    /// step is `1 / (points − 1)` in the scaled plane.
    pub points: usize,
    /// How many full analyses seed the curves (`≥ 2`, evenly spaced, ends included).
    pub seeds: usize,
}

/// The default number of points of a curve across the range.
pub const DEFAULT_POINTS: usize = 100;
/// The default number of seed analyses.
pub const DEFAULT_SEEDS: usize = 5;

impl MapRequest {
    /// The request's own rules (`from < to`, both finite, `points ≥ 2`, `seeds ≥ 2`) and that
    /// the case is valid at both ends of the range.
    pub fn validate(&self, case: &Case) -> Result<(), ModelError> {
        let invalid = |field: &str, value: f64, reason: &str| {
            Err(ModelError::from(crate::case::CaseError::Invalid(
                InvalidValue::new(field, value, reason),
            )))
        };
        if !self.from.is_finite() {
            return invalid("--from", self.from, "it must be a finite number");
        }
        if !(self.to.is_finite() && self.to > self.from) {
            return invalid("--to", self.to, "it must be a finite number above --from");
        }
        if self.points < 2 {
            return invalid("--points", self.points as f64, "it must be at least 2");
        }
        if self.seeds < 2 {
            return invalid("--seeds", self.seeds as f64, "it must be at least 2");
        }
        for value in [self.from, self.to] {
            case.replace(&[(self.parameter, value)])?;
        }
        Ok(())
    }

    /// The seed values, evenly spaced from `from` to `to`.
    pub fn seed_values(&self) -> Vec<f64> {
        let n = self.seeds.max(2);
        (0..n)
            .map(|k| {
                if k + 1 == n {
                    self.to
                } else {
                    self.from + (self.to - self.from) * k as f64 / (n - 1) as f64
                }
            })
            .collect()
    }
}

/// One point of a curve of a map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    /// The parameter's value (units of the case file).
    pub value: f64,
    /// The critical wind speed (m/s).
    pub wind: f64,
    /// `|Im lambda|` of the crossing eigenvalue (rad/s); 0 on a fold curve.
    pub frequency: f64,
    /// The swing of the equilibrium there (rad).
    pub phi: f64,
    /// Whether stability is lost or regained there as `U` rises (docs/model.md §7).
    pub kind: CrossingKind,
    /// `Re lambda` of the crossing eigenvalue there (1/s; 0 on a fold curve): what the
    /// corrector drove to zero.
    pub growth_rate: f64,
    /// The largest `|lambda|` of the spectrum there (1/s).
    pub largest_modulus: f64,
}

/// Why a curve ends on one side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveEnd {
    /// At an end of the parameter's range.
    Range,
    /// At an end of the case's wind grid.
    Winds,
    /// Where another eigenvalue becomes unstable (the crossing is no longer a change of
    /// stability), or the leg stops being statically stable.
    Masked,
    /// Where it closes on itself.
    Closed,
    /// Where it could not be continued (the pair turns real, the path folds under it, the
    /// model's limit).
    Lost,
}

impl CurveEnd {
    /// The name used in documents.
    pub fn name(self) -> &'static str {
        match self {
            CurveEnd::Range => "range",
            CurveEnd::Winds => "winds",
            CurveEnd::Masked => "masked",
            CurveEnd::Closed => "closed",
            CurveEnd::Lost => "lost",
        }
    }
}

/// A curve of critical speeds in the `(value, wind)` plane, in continuation order.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// `Hopf` or `Fold`.
    pub bifurcation: Bifurcation,
    /// Its points, each a change of stability of the case at its value.
    pub points: Vec<CurvePoint>,
    /// Why it ends at its first and at its last point.
    pub ends: [CurveEnd; 2],
}

/// The seed analysis at one value.
#[derive(Debug, Clone, PartialEq)]
pub struct Seed {
    /// The parameter's value.
    pub value: f64,
    /// Whether the equilibrium at the first wind of the grid is stable, with `H` kept and
    /// neglected.
    pub stable_at_start: [bool; 2],
    /// The number of changes of stability the analysis found, with `H` kept and neglected.
    pub crossings: [usize; 2],
}

/// A map of the critical speeds over one parameter (docs/model.md §7, *Maps*).
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// What was asked.
    pub request: MapRequest,
    /// The case's wind grid `[U_lo, U_hi]` (m/s), to which the curves are confined.
    pub winds: (f64, f64),
    /// The seed analyses, in increasing value.
    pub seeds: Vec<Seed>,
    /// The curves with `H` kept.
    pub with_circulatory: Vec<Curve>,
    /// The curves with `H` neglected.
    pub without_circulatory: Vec<Curve>,
}

impl Map {
    /// The curves of one setting of `H`.
    pub fn curves(&self, circulatory: Circulatory) -> &[Curve] {
        match circulatory {
            Circulatory::Kept => &self.with_circulatory,
            Circulatory::Neglected => &self.without_circulatory,
        }
    }
}

/// A crossing of a seed analysis to continue.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SeedCrossing {
    /// Index of the seed value.
    seed: usize,
    /// `Hopf` or `Fold`.
    bifurcation: Bifurcation,
    /// Wind (m/s).
    wind: f64,
    /// Swing (rad).
    phi: f64,
    /// The crossing eigenvalue (upper half-plane member; 0 at a fold).
    eigenvalue: crate::stability::Complex<f64>,
    /// Claimed by a curve already.
    claimed: bool,
}

/// The map of `request` for `case`, with `assembler` (docs/model.md §7, *Maps*; the method in
/// the module documentation). The seed analyses run in parallel, and so do the curves with
/// `H` kept and neglected (rayon).
pub fn map(
    case: &Case,
    assembler: &(dyn Assembler + Sync),
    request: &MapRequest,
) -> Result<Map, ModelError> {
    request.validate(case)?;
    let values = request.seed_values();
    let winds = case.wind.speeds();
    let range = match (winds.first(), winds.last()) {
        (Some(&lo), Some(&hi)) => (lo, hi),
        _ => (case.wind.from, case.wind.to),
    };
    let seeded = values
        .par_iter()
        .enumerate()
        .map(|(k, &value)| seed(case, assembler, request.parameter, k, value))
        .collect::<Result<Vec<_>, ModelError>>()?;
    let mut seeds = Vec::with_capacity(values.len());
    let mut crossings: [Vec<SeedCrossing>; 2] = [Vec::new(), Vec::new()];
    for (s, [with, without]) in seeded {
        seeds.push(s);
        crossings[0].extend(with);
        crossings[1].extend(without);
    }
    let traced = Circulatory::BOTH
        .into_par_iter()
        .zip(crossings.into_par_iter())
        .map(|(circulatory, mut crossings)| {
            let setting = trace::Setting {
                case,
                assembler,
                circulatory,
                request,
                winds: range,
                seed_values: &values,
            };
            trace::curves(&setting, &mut crossings)
        })
        .collect::<Result<Vec<_>, ModelError>>()?;
    let [with_circulatory, without_circulatory]: [Vec<Curve>; 2] = traced
        .try_into()
        .unwrap_or_else(|_| [Vec::new(), Vec::new()]);
    Ok(Map {
        request: *request,
        winds: range,
        seeds,
        with_circulatory,
        without_circulatory,
    })
}

/// The seed analysis at seed `k`, `value` of `parameter`: its summary and the crossings it
/// gives each setting of `H` to start curves from.
fn seed(
    case: &Case,
    assembler: &dyn Assembler,
    parameter: Parameter,
    k: usize,
    value: f64,
) -> Result<(Seed, [Vec<SeedCrossing>; 2]), ModelError> {
    let variant = case.replace(&[(parameter, value)])?;
    let analysis = CaseAnalysis::new(&variant, assembler)?;
    let mut seed = Seed {
        value,
        stable_at_start: [false; 2],
        crossings: [0; 2],
    };
    let mut crossings: [Vec<SeedCrossing>; 2] = [Vec::new(), Vec::new()];
    for (c, circulatory) in Circulatory::BOTH.into_iter().enumerate() {
        let a = analysis.analyse(circulatory, &|| {})?;
        seed.stable_at_start[c] = a.stable_at_start;
        seed.crossings[c] = a.critical.len();
        crossings[c] = seed_crossings(&analysis, &a, k);
    }
    Ok((seed, crossings))
}

/// The crossings of the seed analysis `analysis` (of the path of `case_analysis`) at seed `k`
/// that start curves: the crossings of `Re lambda = 0` by complex pairs on statically stable
/// legs, and the folds of the path.
fn seed_crossings(
    case_analysis: &CaseAnalysis<'_>,
    analysis: &Analysis,
    k: usize,
) -> Vec<SeedCrossing> {
    let legs = case_analysis.path().legs();
    let stable_leg = |leg: Option<usize>| {
        leg.and_then(|l| legs.get(l))
            .is_some_and(|l| l.leg.statically_stable && l.leg.rising)
    };
    let hopf = analysis
        .branches
        .iter()
        .filter(|h| h.bifurcation == Bifurcation::Hopf && stable_leg(h.leg) && h.wind > 0.0)
        .filter_map(|h| {
            Some(SeedCrossing {
                seed: k,
                bifurcation: Bifurcation::Hopf,
                wind: h.wind,
                phi: h.phi?,
                eigenvalue: crate::stability::Complex::new(h.eigenvalue.re, h.eigenvalue.im.abs()),
                claimed: false,
            })
        });
    let folds = analysis.folds.iter().map(|f| SeedCrossing {
        seed: k,
        bifurcation: Bifurcation::Fold,
        wind: f.wind,
        phi: f.phi,
        eigenvalue: crate::stability::Complex::new(0.0, 0.0),
        claimed: false,
    });
    hopf.chain(folds).collect()
}
