//! State matrix, eigenvalues and eigenvectors (SPEC §7).

use super::StabilityError;
use crate::assembler::Matrices;
use nalgebra::{Complex, DMatrix, DVector, Matrix4, Schur};
use std::cmp::Ordering;

/// The spectrum of a state matrix (1/s), sorted by decreasing real part, ties by decreasing
/// imaginary part (SPEC §7, §10 `gallop sweep`).
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenvalues {
    /// All eigenvalues (1/s), in that order.
    pub values: Vec<Complex<f64>>,
}

impl Eigenvalues {
    /// Sorts `values` (1/s) by decreasing real part, ties by decreasing imaginary part, the
    /// order of SPEC §7 and §10.
    pub fn from_unsorted(mut values: Vec<Complex<f64>>) -> Self {
        values.sort_by(by_decreasing_real_part);
        Self { values }
    }

    /// `max Re lambda` (1/s); `-inf` for an empty spectrum. Stable when negative (SPEC §2).
    pub fn max_re(&self) -> f64 {
        self.values.first().map_or(f64::NEG_INFINITY, |l| l.re)
    }

    /// The eigenvalue with the largest real part (1/s; the one with `Im ≥ 0` of a pair): its
    /// `|Im|` is the `frequency` of a critical point (SPEC §7).
    pub fn leading(&self) -> Option<Complex<f64>> {
        self.values.first().copied()
    }

    /// The members with `Im lambda ≥ 0` (1/s): one per complex pair and every real eigenvalue,
    /// in the order of `values`; these are the members tracked along a sweep (SPEC §7).
    pub fn upper_half(&self) -> impl Iterator<Item = Complex<f64>> + '_ {
        self.values.iter().copied().filter(|l| l.im >= 0.0)
    }
}

fn by_decreasing_real_part(a: &Complex<f64>, b: &Complex<f64>) -> Ordering {
    b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im))
}

/// Checks that `M`, `C`, `K`, `H` are finite and of one square size `m + n > 0`.
fn check_matrices(matrices: &Matrices) -> Result<usize, StabilityError> {
    let n = matrices.m.nrows();
    if n == 0 {
        return Err(StabilityError::Empty);
    }
    let named = [
        ("M", &matrices.m),
        ("C", &matrices.c),
        ("K", &matrices.k),
        ("H", &matrices.h),
    ];
    for (name, matrix) in named {
        if matrix.nrows() != n || matrix.ncols() != n {
            return Err(StabilityError::DimensionMismatch {
                matrix: name,
                rows: matrix.nrows(),
                cols: matrix.ncols(),
                expected: n,
            });
        }
        check_finite(name, matrix)?;
    }
    Ok(n)
}

fn check_finite(name: &'static str, matrix: &DMatrix<f64>) -> Result<(), StabilityError> {
    for col in 0..matrix.ncols() {
        for row in 0..matrix.nrows() {
            let value = matrix[(row, col)];
            if !value.is_finite() {
                return Err(StabilityError::NotFinite {
                    matrix: name,
                    row,
                    col,
                    value,
                });
            }
        }
    }
    Ok(())
}

/// The state matrix of SPEC §7 for `x = (q, q̇)` (1/s units on the `q̇` rows):
/// `A = [[0, I], [−M⁻¹(K + H), −M⁻¹ C]]`, or with `H` dropped when `with_circulatory` is
/// false ("circulatory matrix neglected").
///
/// `M` is factorised by LU with partial pivoting; it counts as singular when its smallest
/// pivot is below `n · eps` times its largest (error [`StabilityError::SingularMassMatrix`]).
pub fn state_matrix(
    matrices: &Matrices,
    with_circulatory: bool,
) -> Result<DMatrix<f64>, StabilityError> {
    let n = check_matrices(matrices)?;
    let stiffness = if with_circulatory {
        &matrices.k + &matrices.h
    } else {
        matrices.k.clone()
    };
    let mut rhs = DMatrix::zeros(n, 2 * n);
    rhs.view_mut((0, 0), (n, n)).copy_from(&(-stiffness));
    rhs.view_mut((0, n), (n, n)).copy_from(&(-&matrices.c));
    let lower = solve_mass(&matrices.m, rhs)?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, 2 * n)).copy_from(&lower);
    Ok(a)
}

/// Solves `M X = rhs`, refusing a (numerically) singular `M`.
fn solve_mass(mass: &DMatrix<f64>, mut rhs: DMatrix<f64>) -> Result<DMatrix<f64>, StabilityError> {
    let n = mass.nrows();
    let lu = mass.clone().lu();
    let pivots = lu.u().diagonal().map(f64::abs);
    let largest = pivots.max();
    let smallest = pivots.min();
    if largest <= 0.0 || smallest <= (n as f64) * f64::EPSILON * largest {
        return Err(StabilityError::SingularMassMatrix);
    }
    if lu.solve_mut(&mut rhs) {
        Ok(rhs)
    } else {
        Err(StabilityError::SingularMassMatrix)
    }
}

/// The eigenvalues of the state matrix of `matrices` (SPEC §7), sorted by decreasing real
/// part (1/s).
pub fn eigenvalues(
    matrices: &Matrices,
    with_circulatory: bool,
) -> Result<Eigenvalues, StabilityError> {
    eigenvalues_of(&state_matrix(matrices, with_circulatory)?)
}

/// The eigenvalues (1/s) of a real square matrix `a` (e.g. the state matrix of SPEC §7 from
/// [`state_matrix`]), by nalgebra's
/// real Schur decomposition; each 2×2 diagonal block of the quasi-triangular factor is solved
/// here in closed form (complex pair or two reals), sorted by decreasing real part.
pub fn eigenvalues_of(a: &DMatrix<f64>) -> Result<Eigenvalues, StabilityError> {
    check_finite("A", a)?;
    let n = a.nrows();
    let max_iterations = 1000 * n.max(1);
    let not_converged = StabilityError::NoConvergence {
        what: "Schur decomposition of the state matrix",
    };
    // The paper's {1; 1} sets give a 4×4 state matrix: the same Schur algorithm on a stack
    // matrix avoids the heap and the dynamic-size overhead (issue 5; `cargo bench --bench
    // critical`, stage `eigenvalues`).
    let values = if n == 4 && a.ncols() == 4 {
        let t = Schur::try_new(
            Matrix4::from_fn(|i, j| a[(i, j)]),
            f64::EPSILON,
            max_iterations,
        )
        .ok_or(not_converged)?
        .unpack()
        .1;
        quasi_triangular_eigenvalues(4, |i, j| t[(i, j)])
    } else {
        let t = Schur::try_new(a.clone(), f64::EPSILON, max_iterations)
            .ok_or(not_converged)?
            .unpack()
            .1;
        quasi_triangular_eigenvalues(n, |i, j| t[(i, j)])
    };
    if values
        .iter()
        .any(|l| !l.re.is_finite() || !l.im.is_finite())
    {
        return Err(StabilityError::NoConvergence {
            what: "Schur decomposition of the state matrix",
        });
    }
    Ok(Eigenvalues::from_unsorted(values))
}

/// Eigenvalues of a real quasi-upper-triangular `n × n` matrix `t(i, j)` (1×1 and 2×2
/// diagonal blocks).
fn quasi_triangular_eigenvalues(n: usize, t: impl Fn(usize, usize) -> f64) -> Vec<Complex<f64>> {
    let mut out = Vec::with_capacity(n);
    let mut i = 0;
    while i < n {
        if i + 1 < n && t(i + 1, i) != 0.0 {
            let (l1, l2) = block_eigenvalues(t(i, i), t(i, i + 1), t(i + 1, i), t(i + 1, i + 1));
            out.push(l1);
            out.push(l2);
            i += 2;
        } else {
            out.push(Complex::new(t(i, i), 0.0));
            i += 1;
        }
    }
    out
}

/// Eigenvalues of the 2×2 block `[[a, b], [c, d]]`: `(a + d)/2 ± sqrt(((a − d)/2)² + b c)`.
fn block_eigenvalues(a: f64, b: f64, c: f64, d: f64) -> (Complex<f64>, Complex<f64>) {
    let mean = 0.5 * (a + d);
    let half_diff = 0.5 * (a - d);
    let discriminant = half_diff * half_diff + b * c;
    if discriminant < 0.0 {
        let im = (-discriminant).sqrt();
        (Complex::new(mean, im), Complex::new(mean, -im))
    } else {
        // Real pair: the larger-magnitude root first, the other from the product, to avoid
        // cancellation.
        let root = discriminant.sqrt();
        let big = mean + root.copysign(mean);
        let determinant = a * d - b * c;
        let small = if big != 0.0 { determinant / big } else { 0.0 };
        (Complex::new(big, 0.0), Complex::new(small, 0.0))
    }
}

/// An eigenvalue with its right and left eigenvectors (SPEC §7): `A x = lambda x`,
/// `y^H A = lambda y^H`, both of unit 2-norm.
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenpair {
    /// The eigenvalue (1/s), polished by the two-sided Rayleigh quotient `y^H A x / y^H x`.
    pub value: Complex<f64>,
    /// Right eigenvector `x` (state components `(q, q̇)`).
    pub right: DVector<Complex<f64>>,
    /// Left eigenvector `y`.
    pub left: DVector<Complex<f64>>,
}

impl Eigenpair {
    /// The critical mode of SPEC §7: the first `dofs` (`= m + n`) components of the right
    /// eigenvector, scaled so that the component of largest modulus is `1 + 0i`.
    pub fn mode(&self, dofs: usize) -> Vec<Complex<f64>> {
        let q: Vec<Complex<f64>> = self.right.iter().take(dofs).copied().collect();
        let pivot = q
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(Complex::new(1.0, 0.0));
        if pivot.norm() == 0.0 {
            return q;
        }
        q.into_iter().map(|c| c / pivot).collect()
    }
}

/// Most inverse-iteration steps per eigenvector.
const INVERSE_ITERATIONS: usize = 8;

/// Right and left eigenvectors of `a` for the eigenvalue nearest `estimate` (1/s), by inverse
/// iteration with the complex shifted matrix `A − mu I` (nalgebra's complex LU), `mu` the
/// estimate nudged by `1e-12 ‖A‖` so that the factorisation is not exactly singular.
/// The eigenvalue is then polished by the two-sided Rayleigh quotient.
pub fn eigenpair(a: &DMatrix<f64>, estimate: Complex<f64>) -> Result<Eigenpair, StabilityError> {
    check_finite("A", a)?;
    let scale = a.norm().max(f64::MIN_POSITIVE);
    let complex = a.map(|x| Complex::new(x, 0.0));
    let right = inverse_iteration(&complex, estimate, scale)?;
    let left = inverse_iteration(&complex.adjoint(), estimate.conj(), scale)?;
    let value = rayleigh_quotient(&complex, &right, &left);
    Ok(Eigenpair { value, right, left })
}

/// The eigenvector of `a` for the eigenvalue nearest `shift`, of unit norm.
fn inverse_iteration(
    a: &DMatrix<Complex<f64>>,
    shift: Complex<f64>,
    scale: f64,
) -> Result<DVector<Complex<f64>>, StabilityError> {
    let failure = StabilityError::NoConvergence {
        what: "inverse iteration for an eigenvector",
    };
    let n = a.nrows();
    let nudge = Complex::new(1e-12 * scale, 1e-12 * scale);
    let identity = DMatrix::<Complex<f64>>::identity(n, n);
    let lu = (a - identity * (shift + nudge)).lu();
    let mut x = DVector::from_fn(n, |i, _| Complex::new(1.0, 0.5 / (i as f64 + 1.0)));
    x /= Complex::new(x.norm(), 0.0);
    for _ in 0..INVERSE_ITERATIONS {
        let mut next = x.clone();
        if !lu.solve_mut(&mut next) {
            return Err(failure);
        }
        let norm = next.norm();
        if !norm.is_finite() || norm == 0.0 {
            return Err(failure);
        }
        next /= Complex::new(norm, 0.0);
        let converged = residual(a, &next) <= 1e-14 * scale;
        x = next;
        if converged {
            break;
        }
    }
    Ok(x)
}

/// `‖A x − (x^H A x) x‖` for a unit vector `x`.
fn residual(a: &DMatrix<Complex<f64>>, x: &DVector<Complex<f64>>) -> f64 {
    let ax = a * x;
    let lambda = x.dotc(&ax);
    (ax - x * lambda).norm()
}

/// `y^H A x / y^H x`, or `x^H A x` where `y^H x` is negligible (defective eigenvalue).
fn rayleigh_quotient(
    a: &DMatrix<Complex<f64>>,
    right: &DVector<Complex<f64>>,
    left: &DVector<Complex<f64>>,
) -> Complex<f64> {
    let ax = a * right;
    let overlap = left.dotc(right);
    if overlap.norm() > 1e-8 {
        left.dotc(&ax) / overlap
    } else {
        right.dotc(&ax)
    }
}

/// First-order perturbation of a simple eigenvalue (SPEC §7):
/// `dlambda = y^H (dA) x / (y^H x)`, e.g. `dlambda/dU` (1/s per m/s) for `dA = dA/dU`.
/// `None` when `|y^H x| < 1e-8` (both unit vectors): the eigenvalue is (nearly) defective
/// and its derivative is not defined.
pub fn eigenvalue_derivative(pair: &Eigenpair, da: &DMatrix<f64>) -> Option<Complex<f64>> {
    let overlap = pair.left.dotc(&pair.right);
    if overlap.norm() < 1e-8 || da.nrows() != pair.right.len() {
        return None;
    }
    let dax = da.map(|x| Complex::new(x, 0.0)) * &pair.right;
    let value = pair.left.dotc(&dax) / overlap;
    (value.re.is_finite() && value.im.is_finite()).then_some(value)
}
