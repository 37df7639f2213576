//! Derivatives of the analysis (docs/model.md §7, sensitivities): how a crossing's wind speed
//! moves with a parameter of the case, `dU/dp`, from derivatives, not from differences of
//! whole analyses.
//!
//! At an equilibrium, the model's inputs (the kernel inputs of docs/model.md §5–6) change along
//! a [`Direction`] (the wind, or one [`Parameter`] at fixed wind) by the implicit function
//! theorem, each equation written once for any number type ([`crate::numbers`]) and evaluated
//! on dual numbers: the swing from `F(phi, U; p) = 0`, the tension from the compatibility
//! `g(T; p, phi) = 0`, the Irvine roots from Irvine's equation, the Appendix B coefficients and
//! the load directly ([`input_tangent`]). The state matrix changes along that tangent of the
//! inputs by a central difference of the assembler (the kernels are exact closed forms, so the
//! difference is accurate to about 1e-10: [`state_matrix_tangent`]); an eigenvalue then moves
//! by `dlambda = y^H dA x / (y^H x)` with its left and right eigenvectors. At a Hopf crossing,
//! `Re lambda(U, p) = 0` gives `dU/dp = −Re(dlambda/dp) / Re(dlambda/dU)`; at a fold,
//! `F = F_phi = 0` gives `dU/dp = −F_p / F_U`.

use crate::aero::{Curves, coefficients_of};
use crate::assembler::{Assembler, Matrices};
use crate::case::{Case, Parameter};
use crate::error::ModelError;
use crate::numbers::CaseNumbers;
use crate::path::WindPoint;
use crate::stability::{
    self, Bifurcation, Circulatory, Complex, HopfPoint, StabilityError, eigenpair,
    eigenvalue_derivative,
};
use crate::state::{
    StateError, compatibility_of, in_plane_load_of, swing_residual_and_slopes, swing_residual_of,
};
use crate::trial::{irvine_residual, irvine_slope};
use gallop_kernels::{AeroCoefficients, KernelInputs, MAX_SYM_INDEX};
use nalgebra::DMatrix;
use num_dual::Dual64;

/// A direction of change of the model's inputs at an equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Direction {
    /// One m/s of wind, along the equilibrium path.
    Wind,
    /// One unit of a parameter (m of sag, degree of `theta0`, …) at fixed wind.
    Parameter(Parameter),
}

impl Direction {
    fn parameter(self) -> Option<Parameter> {
        match self {
            Direction::Wind => None,
            Direction::Parameter(p) => Some(p),
        }
    }
}

/// The change of the kernel inputs and of the swing at an equilibrium along a direction,
/// per unit of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputTangent {
    /// `dphi` (rad per unit).
    pub phi: f64,
    /// The derivative of every field of the kernel inputs (the Irvine roots of the
    /// `sym<j>` asked for; 0 for the others).
    pub inputs: KernelInputs,
}

/// The derivative of the kernel inputs of `point` (an equilibrium of `case`) along
/// `direction`, by the implicit function theorem (see the module documentation); the Irvine
/// roots of `sym<j>` for `j` in `sym_used`.
pub fn input_tangent(
    case: &Case,
    point: &WindPoint,
    sym_used: &[u32],
    direction: Direction,
) -> Result<InputTangent, ModelError> {
    let (wind, phi) = (point.state.wind, point.state.phi);
    let section_error = |source| StateError::Section { wind, source };
    let values = case.section.at_gamma(-phi).map_err(section_error)?;
    let n = CaseNumbers::along(case, direction.parameter());
    let u = Dual64::new(
        wind,
        if direction == Direction::Wind {
            1.0
        } else {
            0.0
        },
    );
    let alpha_at_fixed_phi = Dual64::new(0.0, n.theta0.eps);
    let fixed_phi = Dual64::from(phi);
    let f_moved = swing_residual_of(
        &n,
        &Curves::along(&values, alpha_at_fixed_phi),
        u,
        fixed_phi,
    );
    let f_phi = swing_residual_and_slopes(case, wind, phi)?.d_phi;
    let d_phi = -f_moved.eps / f_phi;
    let phi_d = Dual64::new(phi, d_phi);
    let curves = Curves::along(&values, Dual64::new(0.0, n.theta0.eps - d_phi));
    let load = in_plane_load_of(&n, &curves, u, phi_d);
    let tension = point.state.tension;
    let g_moved = compatibility_of(&n, load, Dual64::from(tension));
    let g_t = compatibility_slope(case, load.re, tension);
    let tension = Dual64::new(tension, -g_moved.eps / g_t);
    let kappa = load / tension;
    let kappa_l = kappa * n.span;
    let lambda2 = n.ea * kappa_l * kappa_l / tension;
    let mut roots = [0.0; MAX_SYM_INDEX];
    for &j in sym_used {
        let index = (j as usize).saturating_sub(1).min(MAX_SYM_INDEX - 1);
        let x = 0.5 * point.inputs.sym_roots[index];
        let g = irvine_residual(Dual64::from(x), lambda2);
        roots[index] = -2.0 * g.eps / irvine_slope(x, lambda2.re);
    }
    let half = n.dynamic_load(u);
    let r = n.density * u * n.diameter * 0.25;
    let [c2th, c2v, c2w, c3th, c3v, c3w] = coefficients_of(&curves, half, r, phi_d);
    Ok(InputTangent {
        phi: d_phi,
        inputs: KernelInputs {
            span: n.span.eps,
            mass: n.mass.eps,
            tension: tension.eps,
            ea: n.ea.eps,
            ei: n.ei.eps,
            gj: n.gj.eps,
            kappa: kappa.eps,
            damping: n.damping.eps,
            aero: AeroCoefficients {
                c2th: c2th.eps,
                c2v: c2v.eps,
                c2w: c2w.eps,
                c3th: c3th.eps,
                c3v: c3v.eps,
                c3w: c3w.eps,
            },
            sym_roots: roots,
        },
    })
}

/// `dg/dT` of the compatibility residual (docs/model.md §3.3) at `load` (N/m), `tension` (N).
fn compatibility_slope(case: &Case, load: f64, tension: f64) -> f64 {
    let n = CaseNumbers::of(case);
    let (e0, tau0) = n.no_wind_stretch_and_strain();
    let x = load * n.span / tension;
    (1.0 + e0) / n.ea + (1.0 + tau0) * x * x / (12.0 * tension)
}

/// The kernel inputs `inputs` moved by `h` along `tangent` (every field, the roots included).
fn moved(inputs: &KernelInputs, tangent: &KernelInputs, h: f64) -> KernelInputs {
    let mut out = *inputs;
    for field in KernelInputs::FIELDS {
        for index in 0..field.len.unwrap_or(1) {
            let (Some(x), Some(t)) = (
                out.field_mut(field.path, index),
                tangent.field(field.path, index),
            ) else {
                continue;
            };
            *x += h * t;
        }
    }
    out
}

/// The step of the central difference along `tangent`: every input moves by at most 1e-4 of
/// itself (with the fourth-order formula of [`state_matrix_tangent`], the truncation error is
/// then about 1e-16 and the round-off about 1e-12 of the matrices).
fn difference_step(inputs: &KernelInputs, tangent: &KernelInputs) -> f64 {
    let mut largest = 0.0_f64;
    for field in KernelInputs::FIELDS {
        for index in 0..field.len.unwrap_or(1) {
            let (Some(x), Some(t)) = (
                inputs.field(field.path, index),
                tangent.field(field.path, index),
            ) else {
                continue;
            };
            if t != 0.0 {
                largest = largest.max(t.abs() / x.abs().max(f64::MIN_POSITIVE));
            }
        }
    }
    if largest > 0.0 { 1e-4 / largest } else { 1.0 }
}

/// The derivative of the state matrix (docs/model.md §7) along the tangent `tangent` of the
/// kernel inputs `inputs`: the fourth-order central difference
/// `(−A(2h) + 8 A(h) − 8 A(−h) + A(−2h)) / 12h` of `assembler` along it (the kernels are
/// closed forms, smooth in every input).
pub fn state_matrix_tangent(
    assembler: &dyn Assembler,
    inputs: &KernelInputs,
    tangent: &KernelInputs,
    circulatory: Circulatory,
) -> Result<DMatrix<f64>, ModelError> {
    let h = difference_step(inputs, tangent);
    let mut matrices = Matrices::zeros(0);
    let mut at = |k: f64| -> Result<DMatrix<f64>, ModelError> {
        assembler.assemble_into(&moved(inputs, tangent, k * h), &mut matrices)?;
        Ok(stability::state_matrix(&matrices, circulatory)?)
    };
    let (a2, a1, b1, b2) = (at(2.0)?, at(1.0)?, at(-1.0)?, at(-2.0)?);
    Ok((a1 - b1) * (8.0 / (12.0 * h)) - (a2 - b2) * (1.0 / (12.0 * h)))
}

/// The derivatives of an eigenvalue near `estimate` of the state matrix at `point` along each
/// of `directions`: `dlambda = y^H dA x / (y^H x)` (1/s per unit), and the refined eigenvalue.
pub fn eigenvalue_derivatives(
    case: &Case,
    assembler: &dyn Assembler,
    point: &WindPoint,
    estimate: Complex<f64>,
    circulatory: Circulatory,
    directions: &[Direction],
) -> Result<(Complex<f64>, Vec<Complex<f64>>), ModelError> {
    let matrices = assembler.assemble(&point.inputs)?;
    let a = stability::state_matrix(&matrices, circulatory)?;
    let pair = eigenpair(&a, estimate)?;
    let used = crate::path::used_sym_indices(assembler.trial());
    let mut derivatives = Vec::with_capacity(directions.len());
    for &direction in directions {
        let tangent = input_tangent(case, point, &used, direction)?;
        let da = state_matrix_tangent(assembler, &point.inputs, &tangent.inputs, circulatory)?;
        let d = eigenvalue_derivative(&pair, &da).ok_or(StabilityError::NoConvergence {
            what: "derivative of a defective eigenvalue",
        })?;
        derivatives.push(d);
    }
    Ok((pair.value, derivatives))
}

/// `dU/dp` (m/s per unit of `p`) of a crossing `crossing` of the analysis of `case` by
/// `assembler` (with `H` kept or neglected), for each parameter of [`Parameter::ALL`], in that
/// order (see the module documentation).
pub fn crossing_sensitivities(
    case: &Case,
    assembler: &dyn Assembler,
    crossing: &HopfPoint,
    circulatory: Circulatory,
) -> Result<Vec<(Parameter, f64)>, ModelError> {
    let phi = crossing.phi.ok_or(StabilityError::NoConvergence {
        what: "sensitivity of a crossing whose equilibrium is not known",
    })?;
    let used = crate::path::used_sym_indices(assembler.trial());
    let roots = crate::inputs::Roots::only(&used);
    let point = crate::path::point_on(case, crossing.wind, phi, roots)?;
    if crossing.bifurcation == Bifurcation::Fold {
        return fold_sensitivities(case, &point);
    }
    let mut directions = vec![Direction::Wind];
    directions.extend(Parameter::ALL.map(Direction::Parameter));
    let (_, d) = eigenvalue_derivatives(
        case,
        assembler,
        &point,
        crossing.eigenvalue,
        circulatory,
        &directions,
    )?;
    let slope = d[0].re;
    Ok(Parameter::ALL
        .into_iter()
        .zip(&d[1..])
        .map(|(p, dp)| (p, -dp.re / slope))
        .collect())
}

/// `dU/dp = −F_p / F_U` at a fold of the path (`F = F_phi = 0`, docs/model.md §3.1) at
/// `point`, for each parameter of [`Parameter::ALL`].
fn fold_sensitivities(case: &Case, point: &WindPoint) -> Result<Vec<(Parameter, f64)>, ModelError> {
    let (wind, phi) = (point.state.wind, point.state.phi);
    let values = case
        .section
        .at_gamma(-phi)
        .map_err(|source| StateError::Section { wind, source })?;
    let f_u = swing_residual_and_slopes(case, wind, phi)?.d_wind;
    Ok(Parameter::ALL
        .into_iter()
        .map(|p| {
            let n = CaseNumbers::along(case, Some(p));
            let curves = Curves::along(&values, Dual64::new(0.0, n.theta0.eps));
            let f_p = swing_residual_of(&n, &curves, Dual64::from(wind), Dual64::from(phi)).eps;
            (p, -f_p / f_u)
        })
        .collect())
}
