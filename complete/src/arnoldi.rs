//! Arnoldi iteration with full re-orthogonalisation on a shift-invert operator (docs/model.md §8:
//! "refine candidates by shift-invert"): the eigenvalues of largest modulus of the operator,
//! which are the eigenvalues of the original problem nearest the shift.

use super::CompleteError;
use super::band::C64;
use nalgebra::DMatrix;

/// One Ritz pair of the operator: `op x ≈ value · x`, `|x| = 1`.
#[derive(Debug, Clone)]
pub struct RitzPair {
    /// The Ritz value (an eigenvalue estimate of the operator).
    pub value: C64,
    /// The unit Ritz vector.
    pub vector: Vec<C64>,
    /// The Arnoldi residual estimate `|op x − value x|`.
    pub residual: f64,
}

/// Hermitian inner product `a^H b`.
pub fn dot(a: &[C64], b: &[C64]) -> C64 {
    a.iter().zip(b).map(|(x, y)| x.conj() * y).sum()
}

/// Euclidean norm.
pub fn norm(a: &[C64]) -> f64 {
    a.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt()
}

/// Runs up to `steps` Arnoldi steps of `op` from `start` and returns every Ritz pair, sorted by
/// decreasing `|value|`. An invariant subspace found early (breakdown) ends the iteration with
/// exact pairs.
pub fn arnoldi<F>(mut op: F, start: &[C64], steps: usize) -> Result<Vec<RitzPair>, CompleteError>
where
    F: FnMut(&[C64]) -> Vec<C64>,
{
    let n = start.len();
    let steps = steps.min(n).max(1);
    let first = norm(start);
    if !(first > 0.0 && first.is_finite()) {
        return Err(CompleteError::NoConvergence {
            what: "Arnoldi iteration (zero or non-finite start vector)".into(),
        });
    }
    let mut basis: Vec<Vec<C64>> = vec![start.iter().map(|x| x / first).collect()];
    let mut h = DMatrix::<C64>::zeros(steps + 1, steps);
    let mut k = 0;
    while k < steps {
        let mut w = op(&basis[k]);
        if w.iter().any(|x| !x.re.is_finite() || !x.im.is_finite()) {
            return Err(CompleteError::NoConvergence {
                what: "Arnoldi iteration (the shifted solve returned non-finite values)".into(),
            });
        }
        for _pass in 0..2 {
            for (j, v) in basis.iter().enumerate() {
                let c = dot(v, &w);
                h[(j, k)] += c;
                for (wi, vi) in w.iter_mut().zip(v) {
                    *wi -= c * vi;
                }
            }
        }
        let beta = norm(&w);
        h[(k + 1, k)] = C64::new(beta, 0.0);
        k += 1;
        let scale = h.column(k - 1).iter().map(|x| x.norm()).fold(0.0, f64::max);
        if beta <= 1e-14 * scale {
            break;
        }
        if k < steps {
            basis.push(w.iter().map(|x| x / beta).collect());
        }
    }
    let small = h.view((0, 0), (k, k)).into_owned();
    let beta = h[(k, k - 1)].norm();
    let (q, t) = nalgebra::Schur::new(small).unpack();
    let mut pairs = Vec::with_capacity(k);
    for i in 0..k {
        let value = t[(i, i)];
        let y = triangular_eigenvector(&t, i);
        let z = &q * nalgebra::DVector::from_vec(y);
        let mut vector = vec![C64::new(0.0, 0.0); n];
        for (j, v) in basis.iter().enumerate().take(k) {
            for (xi, vi) in vector.iter_mut().zip(v) {
                *xi += z[j] * vi;
            }
        }
        let length = norm(&vector);
        if length.is_nan() || length <= 0.0 {
            continue;
        }
        vector.iter_mut().for_each(|x| *x /= length);
        pairs.push(RitzPair {
            value,
            vector,
            residual: beta * z[k - 1].norm() / length,
        });
    }
    pairs.sort_by(|a, b| b.value.norm().total_cmp(&a.value.norm()));
    Ok(pairs)
}

/// The eigenvector of the upper-triangular `t` for its `i`-th diagonal entry, by back
/// substitution (`y_i = 1`, `y_j = 0` for `j > i`), guarding tiny denominators.
fn triangular_eigenvector(t: &DMatrix<C64>, i: usize) -> Vec<C64> {
    let n = t.nrows();
    let lambda = t[(i, i)];
    let guard = 1e-14
        * t.iter()
            .map(|x| x.norm())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
    let mut y = vec![C64::new(0.0, 0.0); n];
    y[i] = C64::new(1.0, 0.0);
    for j in (0..i).rev() {
        let sum: C64 = (j + 1..=i).map(|m| t[(j, m)] * y[m]).sum();
        let mut d = t[(j, j)] - lambda;
        if d.norm() < guard {
            d = C64::new(guard, 0.0);
        }
        y[j] = -sum / d;
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the Arnoldi driver: on a diagonal operator it must return the largest-modulus
    // eigenvalues exactly, with small residual estimates.
    #[test]
    fn arnoldi_finds_the_dominant_eigenvalues_of_a_diagonal_operator() {
        let n = 50;
        let diag: Vec<f64> = (0..n).map(|i| 1.0 / (1.0 + i as f64)).collect();
        let start: Vec<C64> = (0..n).map(|i| C64::new(1.0, 0.1 * i as f64)).collect();
        let pairs = arnoldi(
            |x| x.iter().zip(&diag).map(|(a, d)| a * *d).collect(),
            &start,
            30,
        )
        .expect("converges");
        for (i, expected) in [1.0, 0.5, 1.0 / 3.0].iter().enumerate() {
            assert!((pairs[i].value - C64::new(*expected, 0.0)).norm() < 1e-12);
            assert!(pairs[i].residual < 1e-10, "residual {}", pairs[i].residual);
        }
    }
}
