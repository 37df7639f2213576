//! Derivatives of the analysis (docs/model.md §7, sensitivities): how a crossing's wind speed
//! moves with a parameter of the case, `dU/dp`, from derivatives, not from differences of
//! whole analyses.
//!
//! At an equilibrium, the model's inputs (the kernel inputs of docs/model.md §5–6) change along
//! a [`Direction`] (the wind, or one [`Parameter`] at fixed wind) by the implicit function
//! theorem, each equation written once for any number type ([`crate::numbers`]) and evaluated
//! on dual numbers: the swing from `F(phi, U; p) = 0`, the tension from the compatibility
//! `g(T; p, phi) = 0`, the Irvine roots from Irvine's equation, the Appendix B coefficients and
//! the load directly ([`InputTangents`]). The state matrix changes along that tangent of the
//! inputs through the matrices `M, C, K, H`: exactly, by the derivative kernel of a generated
//! assembler, else by a fourth-order central difference of the assembler
//! ([`matrices_tangent`]: the matrices are smooth in every input, so it is accurate to about
//! 1e-12); an eigenvalue then moves by `dlambda = y^H dA x / (y^H x)` with its left and right
//! eigenvectors, evaluated on the changes of the matrices ([`EigenvalueChange`]). At a Hopf crossing,
//! `Re lambda(U, p) = 0` gives `dU/dp = −Re(dlambda/dp) / Re(dlambda/dU)`; at a fold,
//! `F = F_phi = 0` gives `dU/dp = −F_p / F_U`.

use crate::aero::{Curves, coefficients_of};
use crate::assembler::{Assembler, Matrices};
use crate::case::{Case, Parameter};
use crate::error::ModelError;
use crate::numbers::CaseNumbers;
use crate::path::WindPoint;
use crate::section::SectionValues;
use crate::stability::{
    self, Bifurcation, Circulatory, Complex, Eigenpair, HopfPoint, StabilityError, eigenpair,
};
use crate::state::{
    StateError, compatibility_of, in_plane_load_of, swing_residual_and_slopes, swing_residual_of,
};
use crate::trial::{irvine_residual, irvine_slope};
use gallop_kernels::{AeroCoefficients, KernelInputs, MAX_SYM_INDEX};
use nalgebra::{DMatrix, DVector};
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

/// The derivatives of the kernel inputs of one equilibrium of a case, along any
/// [`Direction`], by the implicit function theorem (see the module documentation): what they
/// share (the section there, `F_phi`) computed once.
pub struct InputTangents<'a> {
    case: &'a Case,
    point: &'a WindPoint,
    sym_used: &'a [u32],
    values: SectionValues,
    f_phi: f64,
}

impl<'a> InputTangents<'a> {
    /// At `point`, an equilibrium of `case`, for the Irvine roots of `sym<j>`, `j` in
    /// `sym_used`.
    pub fn at(
        case: &'a Case,
        point: &'a WindPoint,
        sym_used: &'a [u32],
    ) -> Result<Self, ModelError> {
        let (wind, phi) = (point.state.wind, point.state.phi);
        let values = case
            .section
            .at_gamma(-phi)
            .map_err(|error| StateError::Section { wind, error })?;
        let f_phi = swing_residual_and_slopes(case, wind, phi)?.d_phi;
        Ok(Self {
            case,
            point,
            sym_used,
            values,
            f_phi,
        })
    }

    /// `F_phi` (N/m per rad) at the equilibrium: positive on a statically stable leg.
    pub fn swing_slope(&self) -> f64 {
        self.f_phi
    }

    /// The derivative of the kernel inputs and of the swing along `direction`, per unit.
    pub fn along(&self, direction: Direction) -> InputTangent {
        let (case, point, values, f_phi) = (self.case, self.point, &self.values, self.f_phi);
        let (wind, phi) = (point.state.wind, point.state.phi);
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
        let f_moved =
            swing_residual_of(&n, &Curves::along(values, alpha_at_fixed_phi), u, fixed_phi);
        let d_phi = -f_moved.eps / f_phi;
        let phi_d = Dual64::new(phi, d_phi);
        let curves = Curves::along(values, Dual64::new(0.0, n.theta0.eps - d_phi));
        let load = in_plane_load_of(&n, &curves, u, phi_d);
        let tension = point.state.tension;
        let g_moved = compatibility_of(&n, load, Dual64::from(tension));
        let g_t = compatibility_slope(case, load.re, tension);
        let tension = Dual64::new(tension, -g_moved.eps / g_t);
        let kappa = load / tension;
        let kappa_l = kappa * n.span;
        let lambda2 = n.ea * kappa_l * kappa_l / tension;
        let mut roots = [0.0; MAX_SYM_INDEX];
        for &j in self.sym_used {
            let index = (j as usize).saturating_sub(1).min(MAX_SYM_INDEX - 1);
            let x = 0.5 * point.inputs.sym_roots[index];
            let g = irvine_residual(Dual64::from(x), lambda2);
            roots[index] = -2.0 * g.eps / irvine_slope(x, lambda2.re);
        }
        let half = n.dynamic_load(u);
        let r = n.density * u * n.diameter * 0.25;
        let [c2th, c2v, c2w, c3th, c3v, c3w] = coefficients_of(&curves, half, r, phi_d);
        InputTangent {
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
        }
    }
}

/// `dg/dT` of the compatibility residual (docs/model.md §3.3) at `load` (N/m), `tension` (N).
fn compatibility_slope(case: &Case, load: f64, tension: f64) -> f64 {
    let n = CaseNumbers::of(case);
    let (e0, tau0) = n.no_wind_stretch_and_strain();
    let x = load * n.span / tension;
    (1.0 + e0) / n.ea + (1.0 + tau0) * x * x / (12.0 * tension)
}

/// The kernel inputs `inputs` moved by `h` along `tangent` (every field, the roots included).
fn moved(
    inputs: &[f64; KernelInputs::COUNT],
    tangent: &[f64; KernelInputs::COUNT],
    h: f64,
) -> KernelInputs {
    let mut out = *inputs;
    for (x, t) in out.iter_mut().zip(tangent) {
        *x += h * t;
    }
    KernelInputs::from_array(&out)
}

/// The step of the central difference along `tangent`: every input moves by at most 1e-4 of
/// itself (with the fourth-order formula of [`matrices_tangent`], the truncation error is
/// then about 1e-16 and the round-off about 1e-12 of the matrices).
fn difference_step(
    inputs: &[f64; KernelInputs::COUNT],
    tangent: &[f64; KernelInputs::COUNT],
) -> f64 {
    let largest = inputs
        .iter()
        .zip(tangent)
        .filter(|(_, t)| **t != 0.0)
        .map(|(x, t)| t.abs() / x.abs().max(f64::MIN_POSITIVE))
        .fold(0.0, f64::max);
    if largest > 0.0 { 1e-4 / largest } else { 1.0 }
}

/// The derivatives of the Galerkin matrices `M, C, K, H` along the tangent `tangent` of the
/// kernel inputs `inputs`, written into `out`: the assembler's exact derivatives where it has
/// them ([`Assembler::assemble_tangent_into`], the derivative kernels), else the fourth-order
/// central difference `(−X(2h) + 8 X(h) − 8 X(−h) + X(−2h)) / 12h` of `assembler` along it
/// (the matrices are smooth in every input); `scratch` holds the four assemblies.
pub fn matrices_tangent(
    assembler: &dyn Assembler,
    inputs: &KernelInputs,
    tangent: &KernelInputs,
    scratch: &mut [Matrices; 4],
    out: &mut Matrices,
) -> Result<(), ModelError> {
    if let Some(exact) = assembler.assemble_tangent_into(inputs, tangent, &mut scratch[0], out) {
        return Ok(exact?);
    }
    let (inputs, tangent) = (inputs.to_array(), tangent.to_array());
    let h = difference_step(&inputs, &tangent);
    for (k, buffer) in [2.0, 1.0, -1.0, -2.0].into_iter().zip(scratch.iter_mut()) {
        assembler.assemble_into(&moved(&inputs, &tangent, k * h), buffer)?;
    }
    let n = scratch[0].dim();
    out.ensure_size(n);
    let [a2, a1, b1, b2] = &*scratch;
    let (near, far) = (8.0 / (12.0 * h), 1.0 / (12.0 * h));
    for (o, x2, x1, y1, y2) in [
        (&mut out.m, &a2.m, &a1.m, &b1.m, &b2.m),
        (&mut out.c, &a2.c, &a1.c, &b1.c, &b2.c),
        (&mut out.k, &a2.k, &a1.k, &b1.k, &b2.k),
        (&mut out.h, &a2.h, &a1.h, &b1.h, &b2.h),
    ] {
        for i in 0..n * n {
            o[i] = (x1[i] - y1[i]) * near - (x2[i] - y2[i]) * far;
        }
    }
    Ok(())
}

/// The derivative `dlambda = y^H dA x / (y^H x)` of one eigenvalue of the state matrix
/// `A = [[0, I], [L]]`, `L = −M⁻¹ [K + H, C]` (docs/model.md §7), for changes of the matrices
/// themselves, without forming `dA`: `dL = −M⁻¹ (dM L + [dK + dH, dC])` and `L x = lambda x₂`
/// give `y^H dA x = −w^H (lambda dM x₂ + (dK + dH) x₁ + dC x₂)` with `w = M^(−H) y₂`
/// (`x = (x₁, x₂)`, `y = (y₁, y₂)` split at the coordinates).
pub struct EigenvalueChange {
    lambda: Complex<f64>,
    x1: DVector<Complex<f64>>,
    x2: DVector<Complex<f64>>,
    w: DVector<Complex<f64>>,
    overlap: Complex<f64>,
}

impl EigenvalueChange {
    /// For the eigenpair `pair` of the state matrix with mass matrix `mass`; `None` where
    /// the eigenvalue is (nearly) defective (`|y^H x| < 1e-8`, both unit vectors) or `M` is
    /// singular.
    pub fn new(pair: &Eigenpair, mass: &DMatrix<f64>) -> Option<Self> {
        let n = mass.nrows();
        if pair.right.len() != 2 * n {
            return None;
        }
        let overlap = pair.left.dotc(&pair.right);
        if overlap.norm() < 1e-8 {
            return None;
        }
        let y2 = pair.left.rows(n, n);
        let lu = mass.transpose().lu();
        let re = lu.solve(&y2.map(|c| c.re))?;
        let im = lu.solve(&y2.map(|c| c.im))?;
        Some(Self {
            lambda: pair.value,
            x1: pair.right.rows(0, n).into_owned(),
            x2: pair.right.rows(n, n).into_owned(),
            w: re.zip_map(&im, Complex::new),
            overlap,
        })
    }

    /// `dlambda` (1/s per unit) for the changes `d` of `M, C, K, H` (per unit), with `H`
    /// kept or neglected.
    pub fn along(&self, d: &Matrices, circulatory: Circulatory) -> Complex<f64> {
        let n = self.x1.len();
        let kept = circulatory.is_kept();
        let mut product = Complex::new(0.0, 0.0);
        for i in 0..n {
            let mut change = Complex::new(0.0, 0.0);
            for j in 0..n {
                let stiffness = if kept {
                    d.k[(i, j)] + d.h[(i, j)]
                } else {
                    d.k[(i, j)]
                };
                change +=
                    self.x2[j] * (self.lambda * d.m[(i, j)] + d.c[(i, j)]) + self.x1[j] * stiffness;
            }
            product += self.w[i].conj() * change;
        }
        -product / self.overlap
    }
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
    let tangents = InputTangents::at(case, point, &used)?;
    let derivatives = pair_derivatives(
        &tangents,
        assembler,
        &matrices.m,
        &pair,
        circulatory,
        directions,
    )?;
    Ok((
        pair.value,
        derivatives.into_iter().map(|d| d.lambda).collect(),
    ))
}

/// The change of an eigenvalue and of the swing along one direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairTangent {
    /// `dlambda` (1/s per unit).
    pub lambda: Complex<f64>,
    /// `dphi` (rad per unit).
    pub phi: f64,
}

/// The derivatives along each of `directions` of the eigenvalue of `pair`, an eigenpair of
/// the state matrix at the equilibrium of `tangents` (whose mass matrix is `mass`),
/// `dlambda = y^H dA x / (y^H x)`, with those of the swing.
pub fn pair_derivatives(
    tangents: &InputTangents<'_>,
    assembler: &dyn Assembler,
    mass: &DMatrix<f64>,
    pair: &Eigenpair,
    circulatory: Circulatory,
    directions: &[Direction],
) -> Result<Vec<PairTangent>, ModelError> {
    let defective = || StabilityError::NoConvergence {
        what: "derivative of a defective eigenvalue",
    };
    let change = EigenvalueChange::new(pair, mass).ok_or_else(defective)?;
    let mut scratch: [Matrices; 4] = std::array::from_fn(|_| Matrices::zeros(0));
    let mut d = Matrices::zeros(0);
    let mut derivatives = Vec::with_capacity(directions.len());
    for &direction in directions {
        let tangent = tangents.along(direction);
        let point = &tangents.point.inputs;
        matrices_tangent(assembler, point, &tangent.inputs, &mut scratch, &mut d)?;
        let lambda = change.along(&d, circulatory);
        if !(lambda.re.is_finite() && lambda.im.is_finite()) {
            return Err(defective().into());
        }
        derivatives.push(PairTangent {
            lambda,
            phi: tangent.phi,
        });
    }
    Ok(derivatives)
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
        .map_err(|error| StateError::Section { wind, error })?;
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
