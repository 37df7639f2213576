//! The eigenpairs of the complete model's quadratic problem
//! `T(lambda) = lambda² M + lambda C + K + H` (docs/model.md §8) near a shift: shift-invert
//! Arnoldi on its linearisation, the candidate chosen by its shape (mass-weighted MAC), then
//! Newton's method on `T(lambda) x = 0`.

use super::CompleteError;
use super::arnoldi::{arnoldi, dot, norm};
use super::band::{BandLu, C64};
use super::fem::FeMatrices;

/// Krylov steps of each shift-invert search.
const KRYLOV_STEPS: usize = 24;
/// Newton steps of the polish, at most.
const NEWTON_STEPS: usize = 12;

/// Mass-weighted MAC `|a^H M b|² / ((a^H M a)(b^H M b))` (-).
fn mac(m: &super::band::Band, a: &[C64], b: &[C64]) -> f64 {
    let mb = m.mul_vec(b);
    let ma = m.mul_vec(a);
    let ab = dot(a, &mb);
    ab.norm_sqr() / (dot(a, &ma).re * dot(b, &mb).re)
}

/// The eigenpair of `T(lambda) = lambda² M + lambda C + K + H` near `shift` (1/s) whose vector
/// correlates best (mass-weighted MAC) with `reference`: shift-invert Arnoldi on the
/// linearisation, then Newton's polish. Returns `(lambda, x, MAC)`.
pub(crate) fn eigenpair_near(
    fe: &FeMatrices,
    shift: C64,
    reference: &[C64],
) -> Result<(C64, Vec<C64>, f64), CompleteError> {
    let n = fe.k.size();
    let one = C64::new(1.0, 0.0);
    let lu = factor_t(fe, shift)?;
    let mut start = reference.to_vec();
    start.extend(reference.iter().map(|x| x * shift));
    let pairs = arnoldi(
        |z| {
            let (a, b) = z.split_at(n);
            let mut rhs: Vec<C64> = b.iter().zip(a).map(|(bi, ai)| bi + ai * shift).collect();
            rhs = fe.m.mul_vec(&rhs);
            let ca = fe.c.mul_vec(a);
            for (r, c) in rhs.iter_mut().zip(&ca) {
                *r = -(*r + c);
            }
            lu.solve_in_place(&mut rhs);
            let mut out: Vec<C64> = rhs.clone();
            out.extend(a.iter().zip(&rhs).map(|(ai, xi)| ai + xi * shift));
            out
        },
        &start,
        KRYLOV_STEPS,
    )?;
    let best = pairs
        .iter()
        .filter(|p| p.value.norm() > 0.0 && p.residual <= 1e-6 * p.value.norm())
        .map(|p| {
            let x = p.vector[..n].to_vec();
            (mac(&fe.m, &x, reference), p)
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .ok_or_else(|| CompleteError::NoConvergence {
            what: "shift-invert search near the Galerkin eigenvalue (no converged candidate)"
                .into(),
        })?;
    let candidate = shift + one / best.1.value;
    let x = best.1.vector[..n].to_vec();
    let (lambda, x) = newton_polish(fe, candidate, x)?;
    let correlation = mac(&fe.m, &x, reference);
    Ok((lambda, x, correlation))
}

/// LU of `T(lambda)`.
fn factor_t(fe: &FeMatrices, lambda: C64) -> Result<BandLu, CompleteError> {
    let one = C64::new(1.0, 0.0);
    BandLu::factor(&[
        (one, &fe.k),
        (one, &fe.h),
        (lambda, &fe.c),
        (lambda * lambda, &fe.m),
    ])
    .ok_or(CompleteError::Singular {
        what: "shifted complete-model matrix T(lambda)",
    })
}

/// Newton's method for `T(lambda) x = 0` (nonlinear inverse iteration): `u = T⁻¹ T' x`,
/// `lambda ← lambda − (x^H x)/(x^H u)`, `x ← u / |u|`, until the step is below `1e-14 |lambda|`.
fn newton_polish(
    fe: &FeMatrices,
    mut lambda: C64,
    mut x: Vec<C64>,
) -> Result<(C64, Vec<C64>), CompleteError> {
    let length = norm(&x);
    x.iter_mut().for_each(|v| *v /= length);
    for _ in 0..NEWTON_STEPS {
        let lu = factor_t(fe, lambda)?;
        let mx = fe.m.mul_vec(&x);
        let cx = fe.c.mul_vec(&x);
        let mut u: Vec<C64> = mx
            .iter()
            .zip(&cx)
            .map(|(m, c)| m * (lambda * 2.0) + c)
            .collect();
        lu.solve_in_place(&mut u);
        let denominator = dot(&x, &u);
        if denominator.norm() == 0.0 || !denominator.re.is_finite() {
            break;
        }
        let step = C64::new(1.0, 0.0) / denominator;
        lambda -= step;
        let length = norm(&u);
        x = u.iter().map(|v| v / length).collect();
        if step.norm() <= 1e-14 * lambda.norm() {
            return Ok((lambda, x));
        }
    }
    Ok((lambda, x))
}
