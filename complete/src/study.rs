//! The whole complete-model check of one case (docs/model.md §8): the static response, the
//! out-of-plane modes, the self-adjointness check, the twist-inertia ratios, and the complete
//! model's critical speeds beside the Galerkin ones — with the cable's `J1`, with `J1/1000`
//! (the reduced model's quasi-static twist) and with `H` neglected — computed in parallel
//! (rayon); and the complete critical speed against `J1`.

use super::{
    CompleteCritical, CompleteError, CompleteModel, CriticalOptions, Grid, NormalModes,
    SelfAdjointness, StaticConvergence, StaticResponse, TwistInertiaRatios, boundary_layer_length,
    critical_speed, drag_load, self_adjointness, static_convergence, twist_inertia_ratios,
};
use gallop_model::analysis::Analysis;
use gallop_model::path::at_wind;
use gallop_model::stability::{Circulatory, HopfPoint};
use gallop_model::{Case, PolarInertia};
use rayon::prelude::*;
use serde::Serialize;

/// `J1` of the quasi-static-twist limit, as a fraction of the cable's: a thousand times
/// smaller (docs/model.md §8).
pub const QUASI_STATIC_FACTOR: f64 = 1e-3;

/// The static load (N/m) used where the drag is zero (no wind) and no load is given: the
/// response is linear in `b3`, so a unit load shows its shape.
pub const UNIT_LOAD: f64 = 1.0;

/// `J1` factors of the critical speed against `J1` (from `J1/1000` to `2 J1`).
pub const POLAR_INERTIA_FACTORS: [f64; 6] = [QUASI_STATIC_FACTOR, 0.25, 0.5, 1.0, 1.5, 2.0];

/// Which complete-model critical-speed computation a [`Run`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Setting {
    /// The cable's `J1`, `H` kept.
    Default,
    /// `J1/1000`, `H` kept: the reduced model's quasi-static twist.
    QuasiStatic,
    /// The cable's `J1`, `H` neglected in both models.
    NoCirculatory,
    /// One point of the critical speed against `J1`.
    Sweep,
}

/// Where the static load `b3` comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LoadSource {
    /// The case's drag at the wind speed.
    Drag,
    /// Given by the caller (`--load`).
    Given,
    /// 1 N/m, because the drag is zero at this wind speed.
    Unit,
}

impl Setting {
    /// Its name in reports: `default`, `quasi_static`, `no_circulatory`, `sweep`.
    pub fn name(self) -> &'static str {
        match self {
            Setting::Default => "default",
            Setting::QuasiStatic => "quasi_static",
            Setting::NoCirculatory => "no_circulatory",
            Setting::Sweep => "sweep",
        }
    }
}

impl Serialize for Setting {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl LoadSource {
    /// Its name in reports: `drag`, `given`, `unit`.
    pub fn name(self) -> &'static str {
        match self {
            LoadSource::Drag => "drag",
            LoadSource::Given => "given",
            LoadSource::Unit => "unit",
        }
    }
}

impl Serialize for LoadSource {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

/// One complete-model critical-speed computation and the Galerkin point it continues.
#[derive(Debug, Clone)]
pub struct Run {
    /// Which computation.
    pub setting: Setting,
    /// Polar inertia used (kg m).
    pub polar_inertia: f64,
    /// `H` kept or neglected.
    pub circulatory: Circulatory,
    /// The first Galerkin point where stability is lost, if any.
    pub galerkin: Option<HopfPoint>,
    /// The outcome (the error's sentence when it failed); `None` when there is no Galerkin
    /// point to continue.
    pub outcome: Option<Result<CompleteCritical, String>>,
}

impl Run {
    /// The complete critical speed continuing `galerkin` with `J1 = polar_inertia`.
    pub fn compute(
        case: &Case,
        setting: Setting,
        polar_inertia: f64,
        circulatory: Circulatory,
        galerkin: Option<&HopfPoint>,
    ) -> Self {
        let options = CriticalOptions {
            polar_inertia,
            circulatory,
            ..CriticalOptions::for_case(case)
        };
        let outcome =
            galerkin.map(|g| critical_speed(case, g, &options).map_err(|e| e.to_string()));
        Run {
            setting,
            polar_inertia,
            circulatory,
            galerkin: galerkin.cloned(),
            outcome,
        }
    }

    /// The complete result, if it succeeded.
    pub fn ok(&self) -> Option<&CompleteCritical> {
        self.outcome.as_ref().and_then(|o| o.as_ref().ok())
    }

    /// The sentence of a failed computation, if it failed.
    pub fn failure(&self) -> Option<&str> {
        match &self.outcome {
            Some(Err(e)) => Some(e),
            _ => None,
        }
    }
}

/// One item of the complete-model check: its result, or why it could not be computed or
/// does not apply, in one sentence. An item that fails takes no other item with it.
pub type Item<T> = Result<T, String>;

/// Everything the complete-model check computes for one case (docs/model.md §8), item by
/// item.
#[derive(Debug, Clone)]
pub struct CompleteStudy {
    /// Wind speed of the static, modal and ratio checks (m/s).
    pub wind: f64,
    /// The cable's `J1`, and whether it was assumed.
    pub polar_inertia: PolarInertia,
    /// The static load `b3` (N/m) and where it comes from.
    pub load: f64,
    /// Where the static load comes from.
    pub load_source: LoadSource,
    /// The static response.
    pub statics: Item<StaticResponse>,
    /// The out-of-plane modes and the twist mode.
    pub modes: Item<NormalModes>,
    /// The non-self-adjointness check.
    pub adjoint: Item<SelfAdjointness>,
    /// `J1 omega² / (EI kappa²)` per out-of-plane function.
    pub ratios: Item<TwistInertiaRatios>,
    /// The static response's change under one refinement of the grid.
    pub convergence: Item<StaticConvergence>,
    /// The grid of the out-of-plane model.
    pub grid: Grid,
    /// `sqrt(EI/T)` at the wind speed (m).
    pub layer: f64,
    /// Mesh nodes and free dofs of the out-of-plane model.
    pub size: Item<(usize, usize)>,
    /// The reference state's validity warnings.
    pub state_warnings: Vec<String>,
    /// `default`, `quasi_static`, `no_circulatory`, in that order.
    pub runs: [Run; 3],
}

impl CompleteStudy {
    /// The complete-model check of `case` at `wind` (m/s) with the static load `load` (N/m;
    /// default the drag at `wind`, or [`UNIT_LOAD`] where it is zero), the critical speeds
    /// continuing the first losses of stability of the Galerkin analyses `with` and `without`
    /// `H`.
    pub fn new(
        case: &Case,
        wind: f64,
        load: Option<f64>,
        with: &Analysis,
        without: &Analysis,
    ) -> Result<Self, CompleteError> {
        let point = at_wind(case, wind)?;
        let state = &point.state;
        let grid = Grid::default();
        let model = CompleteModel::new(case, state, grid).map_err(|e| {
            format!("the complete out-of-plane model could not be built at {wind} m/s: {e}")
        });
        let (load, load_source) = match load {
            Some(b3) => (b3, LoadSource::Given),
            None => match drag_load(case, state)? {
                b3 if b3 != 0.0 => (b3, LoadSource::Drag),
                _ => (UNIT_LOAD, LoadSource::Unit),
            },
        };
        let j1 = case.cable.polar_inertia();
        let jobs = [
            (
                Setting::Default,
                j1.value,
                Circulatory::Kept,
                with.first_hopf_loss(),
            ),
            (
                Setting::QuasiStatic,
                QUASI_STATIC_FACTOR * j1.value,
                Circulatory::Kept,
                with.first_hopf_loss(),
            ),
            (
                Setting::NoCirculatory,
                j1.value,
                Circulatory::Neglected,
                without.first_hopf_loss(),
            ),
        ];
        let runs: Vec<Run> = jobs
            .into_par_iter()
            .map(|(setting, j1, circulatory, g)| Run::compute(case, setting, j1, circulatory, g))
            .collect();
        let runs: [Run; 3] = runs.try_into().map_err(|_| CompleteError::NoConvergence {
            what: "set of the three complete-model critical speeds".into(),
        })?;
        let statics = on_model(&model, |m| m.static_response(load));
        let modes = on_model(&model, CompleteModel::normal_modes);
        let convergence = on_model(&model, |m| static_convergence(case, m, load));
        let size = model
            .as_ref()
            .map(|m| (m.nodes().len(), m.dof_count()))
            .map_err(Clone::clone);
        Ok(CompleteStudy {
            wind,
            polar_inertia: j1,
            load,
            load_source,
            statics,
            modes,
            adjoint: self_adjointness(case, state).map_err(|e| {
                format!("the self-adjointness check does not apply to this cable: {e}")
            }),
            ratios: twist_inertia_ratios(case, state).map_err(|e| e.to_string()),
            convergence,
            grid,
            layer: boundary_layer_length(case, state.tension),
            size,
            state_warnings: state.warnings.clone(),
            runs,
        })
    }
}

/// `item` of the out-of-plane model `model`, or why it is not there (the model's own
/// failure, or the item's).
fn on_model<T>(
    model: &Result<CompleteModel, String>,
    item: impl FnOnce(&CompleteModel) -> Result<T, CompleteError>,
) -> Item<T> {
    let model = model.as_ref().map_err(Clone::clone)?;
    item(model).map_err(|e| e.to_string())
}

/// The complete model's critical speed against `J1` (not in the paper): one point per factor
/// of [`POLAR_INERTIA_FACTORS`], `H` kept, continuing the Galerkin critical point.
#[derive(Debug, Clone)]
pub struct PolarInertiaSweep {
    /// The Galerkin critical speed (m/s), if stability is lost on the grid.
    pub galerkin: Option<f64>,
    /// `EI kappa² / omega_G²` (kg m), `kappa` at the Galerkin critical speed: the `J1` at
    /// which the twist mode's estimate `kappa sqrt(EI/J1)` (docs/model.md §8) equals the
    /// Galerkin critical frequency `omega_G`, where the followed branch is ill-defined.
    pub twist_crossing: Option<f64>,
    /// `(factor, J1 (kg m), outcome)` per point.
    pub points: Vec<(f64, f64, Result<CompleteCritical, String>)>,
}

impl PolarInertiaSweep {
    /// Computes the sweep in parallel, reusing the study's `default` and `quasi_static`
    /// results.
    pub fn compute(
        case: &Case,
        study: &CompleteStudy,
        galerkin: Option<&HopfPoint>,
    ) -> Result<Self, CompleteError> {
        let Some(g) = galerkin else {
            return Ok(PolarInertiaSweep {
                galerkin: None,
                twist_crossing: None,
                points: Vec::new(),
            });
        };
        let kappa = at_wind(case, g.wind)?.state.kappa;
        let twist_crossing = case.cable.ei * kappa * kappa / (g.frequency * g.frequency);
        let j1 = study.polar_inertia.value;
        let points = POLAR_INERTIA_FACTORS
            .into_par_iter()
            .map(|factor| {
                let j1 = factor * j1;
                let reused = study.runs[..2]
                    .iter()
                    .find(|r| r.polar_inertia == j1)
                    .and_then(|r| r.outcome.clone());
                let outcome = reused.unwrap_or_else(|| {
                    Run::compute(case, Setting::Sweep, j1, Circulatory::Kept, Some(g))
                        .outcome
                        .unwrap_or_else(|| Err("no Galerkin point".into()))
                });
                (factor, j1, outcome)
            })
            .collect();
        Ok(PolarInertiaSweep {
            galerkin: Some(g.wind),
            twist_crossing: twist_crossing.is_finite().then_some(twist_crossing),
            points,
        })
    }

    /// The `J1` values (kg m) whose computation failed.
    pub fn failed(&self) -> Vec<f64> {
        self.points
            .iter()
            .filter(|p| p.2.is_err())
            .map(|p| p.1)
            .collect()
    }
}
