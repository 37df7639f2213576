//! A fold curve of a map: where the equilibrium path `U(phi, p)` of `F = 0` turns back over
//! `U`, `F_phi(phi, U(phi, p); p) = 0` (docs/model.md §3.1), in the scaled plane
//! `a = (p − from)/(to − from)`, `b = phi / 90°` (see [`super`]).

use super::trace::{Found, Problem, Setting};
use super::{CurvePoint, SeedCrossing};
use crate::arclength::Need;
use crate::case::Case;
use crate::error::ModelError;
use crate::inputs::Roots;
use crate::path;
use crate::stability::{self, CrossingKind, eigenvalues_of};
use crate::state::{StateError, in_plane_load, swing_residual_and_slopes, wind_of_swing};
use std::cell::RefCell;
use std::f64::consts::FRAC_PI_2;

/// Step of the central differences of the residual in `phi` (rad).
const PHI_STEP: f64 = 1e-6;
/// Step of the central differences of the residual in the parameter, relative to its range.
const VALUE_STEP: f64 = 1e-6;

/// What one evaluation carries to the next: the point itself (the residual is explicit in
/// `phi` and `p`; nothing needs a warm start but the Irvine roots).
#[derive(Debug, Clone, Copy)]
pub(super) struct Carried {
    roots: [f64; gallop_kernels::MAX_SYM_INDEX],
}

/// The fold curve's residual.
pub(super) struct FoldProblem<'a> {
    setting: &'a Setting<'a>,
    used: Vec<u32>,
    carried: RefCell<Carried>,
    last: RefCell<Option<(Found, Carried)>>,
}

impl<'a> FoldProblem<'a> {
    pub fn new(setting: &'a Setting<'a>) -> Self {
        Self {
            setting,
            used: path::used_sym_indices(setting.assembler.trial()),
            carried: RefCell::new(Carried {
                roots: [0.0; gallop_kernels::MAX_SYM_INDEX],
            }),
            last: RefCell::new(None),
        }
    }

    /// `(F_phi / (m g), U)` on the path of `case` at swing `phi`.
    fn slope_on_path(case: &Case, phi: f64) -> Result<(f64, f64), ModelError> {
        let no_wind = || StateError::NoConvergence {
            wind: 0.0,
            what: "the wind of a swing on a fold curve of a map",
        };
        let wind = wind_of_swing(case, phi)
            .map_err(|error| StateError::Section { wind: 0.0, error })?
            .ok_or_else(no_wind)?;
        let r = swing_residual_and_slopes(case, wind, phi)?;
        Ok((r.d_phi / (case.cable.mass * case.air.gravity), wind))
    }

    /// `dh/dp` of `h = F_phi / (m g)` on the path at `phi`, by a central difference (one-sided
    /// where the case is not valid on one side).
    fn slope_in_value(&self, value: f64, phi: f64, h: f64) -> Result<f64, ModelError> {
        let request = self.setting.request;
        let step = VALUE_STEP * (request.to - request.from);
        let at = |v: f64| -> Result<f64, ModelError> {
            let case = self.setting.case.replace(&[(request.parameter, v)])?;
            Ok(Self::slope_on_path(&case, phi)?.0)
        };
        match (at(value + step), at(value - step)) {
            (Ok(up), Ok(down)) => Ok((up - down) / (2.0 * step)),
            (Ok(up), Err(_)) => Ok((up - h) / step),
            (Err(_), Ok(down)) => Ok((h - down) / step),
            (Err(e), Err(_)) => Err(e),
        }
    }
}

impl Problem for FoldProblem<'_> {
    type State = Carried;

    fn residual(&self, a: f64, b: f64, _need: Need) -> Result<[f64; 3], ModelError> {
        let setting = self.setting;
        let request = setting.request;
        let value = setting.value_of(a);
        let phi = b * FRAC_PI_2;
        if phi.is_nan() || phi.abs() >= FRAC_PI_2 {
            return Err(StateError::SwingTooLarge {
                wind: 0.0,
                phi_deg: phi.to_degrees(),
            }
            .into());
        }
        let case = setting.case.replace(&[(request.parameter, value)])?;
        let (h, wind) = Self::slope_on_path(&case, phi)?;
        let h_phi = (Self::slope_on_path(&case, phi + PHI_STEP)?.0
            - Self::slope_on_path(&case, phi - PHI_STEP)?.0)
            / (2.0 * PHI_STEP);
        let h_value = self.slope_in_value(value, phi, h)?;
        if in_plane_load(&case, wind, phi)? <= 0.0 {
            return Err(StateError::NoConvergence {
                wind,
                what: "a fold of a map beyond the model's limit",
            }
            .into());
        }
        // The spectrum of the equilibrium at the fold: the fold is a change of stability of
        // the case only where it is stable (docs/model.md §7, folds).
        let roots = *self.carried.borrow();
        let warm = roots
            .roots
            .iter()
            .any(|&r| r != 0.0)
            .then_some(&roots.roots);
        let point = path::point_on(&case, wind, phi, Roots::only(&self.used).warm_from(warm))?;
        let matrices = setting.assembler.assemble(&point.inputs)?;
        let a_matrix = stability::state_matrix(&matrices, setting.circulatory)?;
        let spectrum = eigenvalues_of(&a_matrix)?;
        // At a fold `U(phi)` has an extremum along the path, which runs from `phi = 0`
        // outwards; there `d²U/dphi² = −F_phiphi / F_U` with `F_U` of the sign of `−phi`, and
        // `h_phi = F_phiphi / (m g)` since `dU/dphi = 0`. A largest `U` (`h_phi phi < 0`) ends
        // a statically stable leg: stability is lost there as the wind rises; a smallest `U`
        // ends an unstable one: it is regained.
        let kind = if h_phi * phi < 0.0 {
            CrossingKind::Loses
        } else {
            CrossingKind::Regains
        };
        let found = Found {
            point: CurvePoint {
                value,
                wind,
                frequency: 0.0,
                phi,
                kind,
                growth_rate: 0.0,
                largest_modulus: spectrum.values.iter().map(|l| l.norm()).fold(0.0, f64::max),
            },
            margin: spectrum.max_re(),
        };
        let carried = Carried {
            roots: point.inputs.sym_roots,
        };
        *self.last.borrow_mut() = Some((found, carried));
        *self.carried.borrow_mut() = carried;
        Ok([h, h_value * (request.to - request.from), h_phi * FRAC_PI_2])
    }

    fn last(&self) -> (Found, Carried) {
        self.last.borrow().expect("a residual was evaluated")
    }

    fn settle(&self, state: &Carried) {
        *self.carried.borrow_mut() = *state;
    }

    fn b_of(&self, crossing: &SeedCrossing) -> f64 {
        crossing.phi / FRAC_PI_2
    }

    fn b_of_wind(&self, _wind: f64) -> Option<f64> {
        None
    }

    fn start_at(&self, _crossing: &SeedCrossing, _value: f64) {
        *self.carried.borrow_mut() = Carried {
            roots: [0.0; gallop_kernels::MAX_SYM_INDEX],
        };
    }
}
