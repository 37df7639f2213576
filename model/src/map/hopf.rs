//! A Hopf curve of a map: `Re lambda(p, U) = 0` of one eigenvalue, in the scaled plane
//! `a = (p − from)/(to − from)`, `b = (U − U_lo)/(U_hi − U_lo)` (see [`super`]).

use super::trace::{Found, Problem, Setting};
use super::{CurvePoint, SeedCrossing};
use crate::arclength::Need;
use crate::case::Case;
use crate::error::ModelError;
use crate::inputs::Roots;
use crate::path::{self, WindPoint};
use crate::sensitivity::{Direction, InputTangents, pair_derivatives};
use crate::solve;
use crate::stability::{
    self, Complex, CrossingKind, Eigenvalues, StabilityError, eigenpair, eigenvalues_of,
};
use crate::state::{StateError, swing_residual};
use gallop_kernels::MAX_SYM_INDEX;
use std::cell::RefCell;

/// The largest change of the swing (rad) the equilibrium may make from its prediction at one
/// evaluation: more means it has left the leg it was on.
const MAX_SWING_JUMP: f64 = 0.2;

/// What one evaluation carries to the next.
#[derive(Debug, Clone, Copy)]
pub(super) struct Carried {
    value: f64,
    wind: f64,
    phi: f64,
    /// `(dphi/dp, dphi/dU)`.
    d_phi: [f64; 2],
    lambda: Complex<f64>,
    /// `(dlambda/dp, dlambda/dU)`.
    d_lambda: [Complex<f64>; 2],
    /// The Irvine roots there (all 0 before the first evaluation: searched cold).
    roots: [f64; MAX_SYM_INDEX],
}

/// The Hopf curve's residual and what it carries along.
pub(super) struct HopfProblem<'a> {
    setting: &'a Setting<'a>,
    used: Vec<u32>,
    /// The case at the value of the last evaluation.
    variant: RefCell<Case>,
    carried: RefCell<Carried>,
    last: RefCell<Option<(Found, Carried)>>,
}

impl<'a> HopfProblem<'a> {
    pub fn new(setting: &'a Setting<'a>) -> Self {
        Self {
            setting,
            used: path::used_sym_indices(setting.assembler.trial()),
            variant: RefCell::new(setting.case.clone()),
            carried: RefCell::new(Carried {
                value: 0.0,
                wind: 0.0,
                phi: 0.0,
                d_phi: [0.0; 2],
                lambda: Complex::new(0.0, 0.0),
                d_lambda: [Complex::new(0.0, 0.0); 2],
                roots: [0.0; MAX_SYM_INDEX],
            }),
            last: RefCell::new(None),
        }
    }

    fn wind_of(&self, b: f64) -> f64 {
        let (lo, hi) = self.setting.winds;
        lo + b * (hi - lo)
    }

    /// The equilibrium of `case` at `wind` near the swing `guess`: Newton's method on
    /// `F(phi, U) = 0`, refused where it moves by more than [`MAX_SWING_JUMP`].
    fn equilibrium(
        &self,
        case: &Case,
        wind: f64,
        guess: f64,
        roots: &[f64; MAX_SYM_INDEX],
    ) -> Result<WindPoint, ModelError> {
        let lost = || StateError::NoConvergence {
            wind,
            what: "the equilibrium of a point of a map",
        };
        let residual = |phi: f64| swing_residual(case, wind, phi).ok().filter(|r| r.1 != 0.0);
        let phi = solve::newton(residual, guess, 20).ok_or_else(lost)?;
        if (phi - guess).abs() > MAX_SWING_JUMP {
            return Err(lost().into());
        }
        let warm = roots.iter().any(|&r| r != 0.0).then_some(roots);
        path::point_on(case, wind, phi, Roots::only(&self.used).warm_from(warm))
    }
}

/// The eigenvalue of `spectrum` nearest `guess` in the upper half-plane, and the largest
/// real part of the others (excluding its conjugate); `None` where another eigenvalue is
/// nearly as near (the eigenvalue carried along is then not known for sure).
fn nearest(spectrum: &Eigenvalues, guess: Complex<f64>) -> Option<(Complex<f64>, f64)> {
    let mut by_distance: Vec<(f64, Complex<f64>)> = spectrum
        .upper_half()
        .map(|l| ((l - guess).norm(), l))
        .collect();
    by_distance.sort_by(|x, y| x.0.total_cmp(&y.0));
    let &(d0, chosen) = by_distance.first()?;
    if let Some(&(d1, _)) = by_distance.get(1)
        && d1 <= 2.0 * d0
    {
        return None;
    }
    let conjugate = chosen.conj();
    let mut others = f64::NEG_INFINITY;
    let mut skipped = [false; 2];
    for l in &spectrum.values {
        if !skipped[0] && *l == chosen {
            skipped[0] = true;
        } else if !skipped[1] && *l == conjugate && chosen.im != 0.0 {
            skipped[1] = true;
        } else {
            others = others.max(l.re);
        }
    }
    Some((chosen, others))
}

impl Problem for HopfProblem<'_> {
    type State = Carried;

    fn residual(&self, a: f64, b: f64, need: Need) -> Result<[f64; 3], ModelError> {
        let setting = self.setting;
        let request = setting.request;
        let value = setting.value_of(a);
        let wind = self.wind_of(b);
        if wind.is_nan() || wind < 0.0 {
            return Err(StateError::BadWind { wind }.into());
        }
        let mut variant = self.variant.borrow_mut();
        variant.set(request.parameter, value)?;
        let case = &*variant;
        let c = *self.carried.borrow();
        let (dp, du) = (value - c.value, wind - c.wind);
        let guess = c.phi + c.d_phi[0] * dp + c.d_phi[1] * du;
        let point = self.equilibrium(case, wind, guess, &c.roots)?;
        let matrices = setting.assembler.assemble(&point.inputs)?;
        let a_matrix = stability::state_matrix(&matrices, setting.circulatory)?;
        let spectrum = eigenvalues_of(&a_matrix)?;
        let predicted = c.lambda + c.d_lambda[0] * dp + c.d_lambda[1] * du;
        let (chosen, others) =
            nearest(&spectrum, predicted).ok_or(StabilityError::NoConvergence {
                what: "tracking of the eigenvalue of a map curve",
            })?;
        // The derivatives where the corrector needs them; at a converged point those of the
        // corrector's last iterate, a Newton update away, serve the next warm start.
        let (lambda, d_phi, d_lambda, swing_slope) = match need {
            Need::Gradient => {
                let pair = eigenpair(&a_matrix, chosen)?;
                let directions = [Direction::Parameter(request.parameter), Direction::Wind];
                let tangents = InputTangents::at(case, &point, &self.used)?;
                let d = pair_derivatives(
                    &tangents,
                    setting.assembler,
                    &matrices.m,
                    &pair,
                    setting.circulatory,
                    &directions,
                )?;
                (
                    pair.value,
                    [d[0].phi, d[1].phi],
                    [d[0].lambda, d[1].lambda],
                    tangents.swing_slope(),
                )
            }
            Need::Value => (
                chosen,
                c.d_phi,
                c.d_lambda,
                swing_residual(case, wind, point.state.phi)?.1,
            ),
        };
        // Below 0 where this is a change of stability of the case: the leg statically
        // stable and every other eigenvalue stable.
        let margin = match (swing_slope > 0.0, others) {
            (false, _) => 1.0,
            (true, o) if o == f64::NEG_INFINITY => -1.0,
            (true, o) => o,
        };
        let found = Found {
            point: CurvePoint {
                value,
                wind,
                frequency: lambda.im.abs(),
                phi: point.state.phi,
                kind: if d_lambda[1].re > 0.0 {
                    CrossingKind::Loses
                } else {
                    CrossingKind::Regains
                },
                growth_rate: lambda.re,
                largest_modulus: spectrum.values.iter().map(|l| l.norm()).fold(0.0, f64::max),
            },
            margin,
        };
        let carried = Carried {
            value,
            wind,
            phi: point.state.phi,
            d_phi,
            lambda,
            d_lambda,
            roots: point.inputs.sym_roots,
        };
        *self.last.borrow_mut() = Some((found, carried));
        *self.carried.borrow_mut() = carried;
        let span = request.to - request.from;
        let (lo, hi) = setting.winds;
        Ok(match need {
            Need::Gradient => [lambda.re, d_lambda[0].re * span, d_lambda[1].re * (hi - lo)],
            Need::Value => [lambda.re, f64::NAN, f64::NAN],
        })
    }

    fn last(&self) -> (Found, Carried) {
        self.last.borrow().expect("a residual was evaluated")
    }

    fn settle(&self, state: &Carried) {
        *self.carried.borrow_mut() = *state;
    }

    fn b_of(&self, crossing: &SeedCrossing) -> f64 {
        self.b_of_wind(crossing.wind).unwrap_or(0.0)
    }

    fn b_of_wind(&self, wind: f64) -> Option<f64> {
        let (lo, hi) = self.setting.winds;
        Some((wind - lo) / (hi - lo))
    }

    fn start_at(&self, crossing: &SeedCrossing, value: f64) {
        *self.carried.borrow_mut() = Carried {
            value,
            wind: crossing.wind,
            phi: crossing.phi,
            d_phi: [0.0; 2],
            lambda: crossing.eigenvalue,
            d_lambda: [Complex::new(0.0, 0.0); 2],
            roots: [0.0; MAX_SYM_INDEX],
        };
    }
}
