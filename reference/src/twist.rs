//! The slave twist `phi_th_k` of `w<k>` (docs/model.md §5, eq. (19)), computed by a numerical
//! boundary-value solve — never from the closed form of docs/model.md §5 — so that it can
//! check that form.
//!
//! Problem, for `phi_w = sin(k pi s / l)` on `s ∈ [0, l]`:
//! `GJ theta'' − EI kappa² theta + (EI + GJ) kappa phi_w'' = 0`,
//! `theta' + kappa phi_w' = 0` at `s = 0, l`.
//!
//! Method: the ultraspherical spectral method (Olver & Townsend 2013) on `x = 2 s / l − 1`:
//! `theta = Σ c_k T_k(x)`, the ODE imposed in the `C^(2)` basis (`D_2 c − (q l/2)² S_1 S_0 c`,
//! a banded, well-conditioned discretisation), the two Neumann conditions as rows
//! `Σ c_k T_k'(±1)`, solved by dense LU. As `q l → 0` (`q = kappa sqrt(EI/GJ)`) the Neumann
//! problem is nearly singular, so the mean is split off: integrating the ODE over the span
//! gives exactly `∫ theta ds = [phi_w']_0^l / kappa`, so `theta = theta_mean + psi` with
//! `theta_mean = [phi_w']_0^l / (kappa l)` and `psi` solved from
//! `psi'' − q² psi = source + q² theta_mean`, the same Neumann conditions, and the extra row
//! `∫ psi = Σ c_k ∫ T_k = 0`, balanced by an extra unknown constant `mu` added to the ODE (its
//! exact value is 0; it keeps the bordered system regular for every `q ≥ 0`). The series
//! then holds only the variation `psi`, so `theta'` keeps its accuracy even when the mean
//! dominates (`theta ~ 1/(q l)` as `q l → 0`).
//! `N` doubles from 16 until the solutions at `N` and `2N` differ by at most
//! [`TWIST_TOLERANCE`] of `max |psi|` (the bound `Σ |Δc_k|` on the sup-norm difference);
//! the `2N` solution is kept, trailing coefficients below `1e-18 max |c_k|` dropped.
//! The solution is evaluated anywhere by Clenshaw's recurrence on its coefficients.

use crate::basis::Shape;
use crate::chebyshev;
use gallop_kernels::KernelInputs;
use gallop_model::assembler::AssembleError;
use gallop_model::trial::MAX_INDEX;
use gallop_model::validate;
use nalgebra::{DMatrix, DVector};

/// Relative change (to `max |theta|`) between the solutions at `N` and `2N` below which the
/// twist solve is accepted.
pub const TWIST_TOLERANCE: f64 = 5e-14;

/// First degree tried.
const FIRST_DEGREE: usize = 16;

/// Largest degree tried before giving up (enough for `q l` up to several hundred).
const MAX_DEGREE: usize = 512;

/// Trailing coefficients below this fraction of the largest are dropped after convergence.
const TRIM: f64 = 1e-18;

/// The numerical twist `phi_th_k(s)` of docs/model.md §5 (rad per unit `w` amplitude), with its
/// slope and curvature, evaluable anywhere on `[0, l]`.
#[derive(Debug, Clone)]
pub struct TwistSolution {
    span: f64,
    kappa: f64,
    ratio: f64,
    shape: Shape,
    mean: f64,
    coefficients: Vec<f64>,
    slope_coefficients: Vec<f64>,
    degree: usize,
    change: f64,
}

impl TwistSolution {
    /// `[theta, theta', theta'']` at `s` (m): rad, rad/m, rad/m². `theta` and `theta'` come
    /// from the Chebyshev series; `theta''` from the ODE itself,
    /// `theta'' = (EI/GJ) kappa² theta − (1 + EI/GJ) kappa phi_w''`, which is more accurate
    /// than twice differentiating the series.
    pub fn eval(&self, s: f64) -> [f64; 3] {
        let x = self.local(s);
        let value = self.mean + chebyshev::evaluate(&self.coefficients, x);
        let slope = chebyshev::evaluate(&self.slope_coefficients, x) * 2.0 / self.span;
        let w2 = self.shape.eval(s)[2];
        let curvature =
            self.ratio * self.kappa * self.kappa * value - (1.0 + self.ratio) * self.kappa * w2;
        [value, slope, curvature]
    }

    /// The value `theta(s)` alone (rad per unit `w`).
    pub fn value(&self, s: f64) -> f64 {
        self.mean + chebyshev::evaluate(&self.coefficients, self.local(s))
    }

    /// The exact mean `[phi_w']_0^l / (kappa l)` of the twist over the span (rad).
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// `x = 2 s / l − 1`.
    fn local(&self, s: f64) -> f64 {
        2.0 * s / self.span - 1.0
    }

    /// The degree `N` of the kept solve.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The number of Chebyshev coefficients kept after trimming.
    pub fn terms(&self) -> usize {
        self.coefficients.len()
    }

    /// The relative change between the last two degrees (the convergence figure).
    pub fn last_change(&self) -> f64 {
        self.change
    }

    /// `q l = kappa sqrt(EI/GJ) l` (-), the boundary-layer parameter of the problem.
    pub fn q_l(&self) -> f64 {
        self.kappa * self.ratio.sqrt() * self.span
    }
}

/// The data of one twist problem, in the units of docs/model.md §5.
struct Problem {
    span: f64,
    kappa: f64,
    ratio: f64,
    shape: Shape,
    mean: f64,
}

/// Solves the twist BVP of docs/model.md §5 for `w<k>` (`1 ≤ k ≤ 8`) with the span, `EI`, `GJ` and
/// `kappa` of `inputs` (other fields are not read). Errors: `BadInput` for a non-finite or
/// non-positive field used, `Unsupported` for `k` outside `1..=8`, `NoConvergence` when
/// `N = 512` is not enough (`q l` far beyond the parameter box of docs/verification.md §2).
pub fn twist_bvp(k: u32, inputs: &KernelInputs) -> Result<TwistSolution, AssembleError> {
    if !(1..=MAX_INDEX).contains(&k) {
        return Err(AssembleError::Unsupported {
            assembler: "reference".into(),
            trial: format!("w{k}"),
            reason: format!("out-of-plane indices must be in 1..={MAX_INDEX}"),
        });
    }
    validate::twist_fields(inputs)?;
    let shape = Shape::Sine {
        half_waves: k,
        span: inputs.span,
    };
    let mean = (shape.slope(inputs.span) - shape.slope(0.0)) / (inputs.kappa * inputs.span);
    let problem = Problem {
        span: inputs.span,
        kappa: inputs.kappa,
        ratio: inputs.ei / inputs.gj,
        shape,
        mean,
    };
    validate::finite("mean twist [phi_w'] / (kappa l)", mean)?;
    validate::positive("ei / gj", problem.ratio)?;
    solve_converged(&problem)
}

/// Doubles `N` until two successive solutions agree (see the module docs).
fn solve_converged(p: &Problem) -> Result<TwistSolution, AssembleError> {
    let mut n = FIRST_DEGREE;
    let mut coarse = solve_at(p, n)?;
    while 2 * n <= MAX_DEGREE {
        let fine = solve_at(p, 2 * n)?;
        let change = relative_change(&coarse, &fine);
        if change <= TWIST_TOLERANCE {
            return Ok(finish(p, fine, 2 * n, change));
        }
        coarse = fine;
        n *= 2;
    }
    Err(AssembleError::NoConvergence {
        assembler: "reference".into(),
        what: format!(
            "the twist BVP of {:?} with q l = {:.3e} did not settle by N = {MAX_DEGREE}",
            p.shape,
            p.kappa * p.ratio.sqrt() * p.span
        ),
    })
}

/// `Σ_k |coarse_k − fine_k|` (a bound on the sup-norm difference) over `max |fine|` at the
/// Chebyshev points.
fn relative_change(coarse: &[f64], fine: &[f64]) -> f64 {
    let diff: f64 = fine
        .iter()
        .enumerate()
        .map(|(k, &f)| (f - coarse.get(k).copied().unwrap_or(0.0)).abs())
        .sum();
    let scale = chebyshev::values_from_coefficients(fine)
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    if scale > 0.0 { diff / scale } else { diff }
}

/// Trims the kept series and packs it with its derivative into a [`TwistSolution`].
fn finish(p: &Problem, mut c: Vec<f64>, degree: usize, change: f64) -> TwistSolution {
    let largest = c.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    while c.len() > 1 && c.last().is_some_and(|v| v.abs() <= TRIM * largest) {
        c.pop();
    }
    TwistSolution {
        span: p.span,
        kappa: p.kappa,
        ratio: p.ratio,
        shape: p.shape,
        mean: p.mean,
        slope_coefficients: chebyshev::derivative(&c),
        coefficients: c,
        degree,
        change,
    }
}

/// Column `k` of the ODE operator `D_2 − (q l/2)² S_1 S_0` in the `C^(2)` basis.
fn operator_column(k: usize, n: usize, q_half_sq: f64) -> Vec<f64> {
    let mut unit = vec![0.0; n + 1];
    unit[k] = 1.0;
    let d2 = chebyshev::second_derivative_t_to_c2(&unit);
    let s = chebyshev::convert_c1_to_c2(&chebyshev::convert_t_to_c1(&unit));
    d2.iter().zip(&s).map(|(d, s)| d - q_half_sq * s).collect()
}

/// The right side `−(l²/4)(1 + r) kappa phi_w''` in the `C^(2)` basis (sampled at the `N + 1`
/// Chebyshev points, transformed, converted).
fn source_in_c2(p: &Problem, n: usize) -> Vec<f64> {
    let half = 0.5 * p.span;
    let samples: Vec<f64> = chebyshev::points(n)
        .iter()
        .map(|&x| -half * half * (1.0 + p.ratio) * p.kappa * p.shape.eval(half * (x + 1.0))[2])
        .collect();
    let t = chebyshev::coefficients_from_values(&samples);
    chebyshev::convert_c1_to_c2(&chebyshev::convert_t_to_c1(&t))
}

/// One bordered ultraspherical solve at degree `n`; returns `c_0..c_N`.
///
/// Unknowns `c_0..c_N, mu`. Rows: `theta_x(−1) = −(l/2) kappa phi_w'(0)`,
/// `theta_x(1) = −(l/2) kappa phi_w'(l)`, `Σ c_k ∫T_k = 0`, then the first `N − 1` `C^(2)`
/// coefficients of `psi_xx − (q l/2)² psi + mu = source + (q l/2)² theta_mean`.
fn solve_at(p: &Problem, n: usize) -> Result<Vec<f64>, AssembleError> {
    let half = 0.5 * p.span;
    let q_half_sq = p.ratio * (p.kappa * half).powi(2);
    let mut a = DMatrix::zeros(n + 2, n + 2);
    let mut rhs = DVector::zeros(n + 2);
    for k in 0..=n {
        a[(0, k)] = chebyshev::t_slope_at_end(k, false);
        a[(1, k)] = chebyshev::t_slope_at_end(k, true);
        a[(2, k)] = chebyshev::integral_of_t(k);
        for (i, v) in operator_column(k, n, q_half_sq)
            .iter()
            .take(n - 1)
            .enumerate()
        {
            a[(3 + i, k)] = *v;
        }
    }
    a[(3, n + 1)] = 1.0;
    rhs[0] = -half * p.kappa * p.shape.slope(0.0);
    rhs[1] = -half * p.kappa * p.shape.slope(p.span);
    for (i, v) in source_in_c2(p, n).iter().take(n - 1).enumerate() {
        rhs[3 + i] = *v;
    }
    rhs[3] += q_half_sq * p.mean;
    let sol = a
        .lu()
        .solve(&rhs)
        .filter(|x| x.iter().all(|v| v.is_finite()));
    let sol = sol.ok_or_else(|| AssembleError::NoConvergence {
        assembler: "reference".into(),
        what: format!("the twist spectral system at N = {n} is singular"),
    })?;
    Ok(sol.rows(0, n + 1).iter().copied().collect())
}
