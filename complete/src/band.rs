//! Banded matrices and their complex LU factorisation with partial pivoting, the linear
//! algebra of the complete-model solver (docs/model.md §8).
//!
//! The finite-element matrices of [`super`] couple only the dofs of neighbouring nodes, so in
//! node-major order they are banded with half-bandwidth ≤ 15. Every solve of the harness (the
//! static response, the shift-invert operators of the eigenvalue searches) goes through a
//! banded LU in `O(n b²)`, which is what keeps a critical-speed computation on a graded mesh of
//! a few thousand dofs well under a second.

use nalgebra::Complex;

/// A complex number (`f64` parts).
pub type C64 = Complex<f64>;

/// A real `n × n` band matrix with `kl` sub- and `ku` super-diagonals, stored row by row:
/// entry `(i, j)`, `i − kl ≤ j ≤ i + ku`, at `i · (kl + ku + 1) + (j + kl − i)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    n: usize,
    kl: usize,
    ku: usize,
    data: Vec<f64>,
}

impl Band {
    /// A zero band matrix of size `n` with `kl` sub- and `ku` super-diagonals.
    pub fn zeros(n: usize, kl: usize, ku: usize) -> Band {
        Band {
            n,
            kl,
            ku,
            data: vec![0.0; n * (kl + ku + 1)],
        }
    }

    /// The size `n`.
    pub fn size(&self) -> usize {
        self.n
    }

    /// The number of sub-diagonals `kl`.
    pub fn lower(&self) -> usize {
        self.kl
    }

    /// The number of super-diagonals `ku`.
    pub fn upper(&self) -> usize {
        self.ku
    }

    /// True when `(i, j)` lies inside the band.
    fn in_band(&self, i: usize, j: usize) -> bool {
        i < self.n && j < self.n && j + self.kl >= i && j <= i + self.ku
    }

    /// Entry `(i, j)`: zero outside the band.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if self.in_band(i, j) {
            self.data[i * (self.kl + self.ku + 1) + (j + self.kl - i)]
        } else {
            0.0
        }
    }

    /// Adds `value` to entry `(i, j)`, which must lie inside the band (a programming error of
    /// the assembler otherwise, so it panics).
    pub fn add(&mut self, i: usize, j: usize, value: f64) {
        assert!(self.in_band(i, j), "entry ({i}, {j}) outside the band");
        let w = self.kl + self.ku + 1;
        self.data[i * w + (j + self.kl - i)] += value;
    }

    /// `y = A x` for a complex vector `x` of length `n`.
    pub fn mul_vec(&self, x: &[C64]) -> Vec<C64> {
        let w = self.kl + self.ku + 1;
        (0..self.n)
            .map(|i| {
                let first = i.saturating_sub(self.kl);
                let last = (i + self.ku).min(self.n - 1);
                (first..=last)
                    .map(|j| x[j] * self.data[i * w + (j + self.kl - i)])
                    .sum()
            })
            .collect()
    }
}

/// The LU factorisation with partial (row) pivoting of a complex band matrix
/// `sum_k c_k B_k`, as LAPACK's `gbtf2` does it: `U` gets `kl + ku` super-diagonals.
#[derive(Debug, Clone)]
pub struct BandLu {
    n: usize,
    kl: usize,
    /// Width of a row of `U`: `2 kl + ku + 1` (columns `i − kl ..= i + kl + ku`).
    width: usize,
    /// Rows of the working matrix; after factorisation their upper part is `U`.
    data: Vec<C64>,
    /// Multipliers of `L`: `kl` per column.
    multipliers: Vec<C64>,
    /// Row interchanged with row `k` at step `k`.
    pivots: Vec<usize>,
}

impl BandLu {
    /// Factorises `sum_k terms[k].0 · terms[k].1`; all terms must have one size and their
    /// bands must fit in the first term's `kl`, `ku`. `None` when a pivot is exactly zero.
    pub fn factor(terms: &[(C64, &Band)]) -> Option<BandLu> {
        let first = terms.first()?.1;
        let (n, kl, ku) = (first.n, first.kl, first.ku);
        let width = 2 * kl + ku + 1;
        let mut data = vec![C64::new(0.0, 0.0); n * width];
        for &(c, band) in terms {
            debug_assert!(band.n == n && band.kl <= kl && band.ku <= ku);
            for i in 0..n {
                let lo = i.saturating_sub(band.kl);
                let hi = (i + band.ku).min(n - 1);
                for j in lo..=hi {
                    data[i * width + (j + kl - i)] += c * band.get(i, j);
                }
            }
        }
        let mut lu = BandLu {
            n,
            kl,
            width,
            data,
            multipliers: vec![C64::new(0.0, 0.0); n * kl.max(1)],
            pivots: vec![0; n],
        };
        lu.eliminate()?;
        Some(lu)
    }

    /// Index of entry `(i, j)` of the working rows.
    fn at(&self, i: usize, j: usize) -> usize {
        i * self.width + (j + self.kl - i)
    }

    /// Gaussian elimination with partial pivoting inside the band.
    fn eliminate(&mut self) -> Option<()> {
        let (n, kl) = (self.n, self.kl);
        for k in 0..n {
            let last_row = (k + kl).min(n - 1);
            let last_col = (k + self.width - 1 - kl).min(n - 1);
            let p = (k..=last_row)
                .max_by(|&a, &b| {
                    let (x, y) = (
                        self.data[self.at(a, k)].norm(),
                        self.data[self.at(b, k)].norm(),
                    );
                    x.total_cmp(&y)
                })
                .unwrap_or(k);
            self.pivots[k] = p;
            if p != k {
                for j in k..=last_col {
                    let (a, b) = (self.at(k, j), self.at(p, j));
                    self.data.swap(a, b);
                }
            }
            let pivot = self.data[self.at(k, k)];
            if pivot.norm() == 0.0 {
                return None;
            }
            for i in k + 1..=last_row {
                let factor = self.data[self.at(i, k)] / pivot;
                self.multipliers[k * kl + (i - k - 1)] = factor;
                if factor.norm() == 0.0 {
                    continue;
                }
                for j in k + 1..=last_col {
                    let upper = self.data[self.at(k, j)];
                    let idx = self.at(i, j);
                    self.data[idx] -= factor * upper;
                }
            }
        }
        Some(())
    }

    /// Solves `A x = b` in place.
    pub fn solve_in_place(&self, b: &mut [C64]) {
        let (n, kl) = (self.n, self.kl);
        for k in 0..n {
            let p = self.pivots[k];
            if p != k {
                b.swap(k, p);
            }
            let bk = b[k];
            let last = (k + kl).min(n - 1);
            let factors = &self.multipliers[k * kl..k * kl + (last - k)];
            for (bi, f) in b[k + 1..=last].iter_mut().zip(factors) {
                *bi -= f * bk;
            }
        }
        for i in (0..n).rev() {
            let last = (i + self.width - 1 - kl).min(n - 1);
            let row = &self.data[self.at(i, i + 1).min(self.data.len())..];
            let sum: C64 = b[i + 1..=last]
                .iter()
                .zip(row)
                .fold(b[i], |acc, (bj, a)| acc - a * bj);
            b[i] = sum / self.data[self.at(i, i)];
        }
    }

    /// `A⁻¹ b` for a real right-hand side.
    pub fn solve_real(&self, b: &[f64]) -> Vec<C64> {
        let mut x: Vec<C64> = b.iter().map(|&v| C64::new(v, 0.0)).collect();
        self.solve_in_place(&mut x);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A deterministic pseudo-random band matrix of size `n` (entries in [−1, 1], a weak
    /// diagonal so that pivoting is needed).
    fn sample(n: usize, kl: usize, ku: usize) -> Band {
        let mut b = Band::zeros(n, kl, ku);
        let mut state = 12345_u64;
        for i in 0..n {
            for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let r = ((state >> 11) as f64) / ((1_u64 << 53) as f64) * 2.0 - 1.0;
                b.add(i, j, if i == j { 0.01 * r } else { r });
            }
        }
        b
    }

    // Protects the pivoted band LU: its solution must match a dense LU solve of the same system.
    #[test]
    fn band_lu_matches_dense_solve() {
        let (n, kl, ku) = (40, 3, 2);
        let a = sample(n, kl, ku);
        let shift = C64::new(0.3, -0.7);
        let lu = BandLu::factor(&[(C64::new(1.0, 0.0), &a), (shift, &Band::identity(n))])
            .expect("non-singular");
        let rhs: Vec<C64> = (0..n).map(|i| C64::new(i as f64, 1.0)).collect();
        let mut x = rhs.clone();
        lu.solve_in_place(&mut x);
        let dense = DMatrix::from_fn(n, n, |i, j| {
            C64::new(a.get(i, j), 0.0) + if i == j { shift } else { C64::new(0.0, 0.0) }
        });
        let expected = dense
            .lu()
            .solve(&nalgebra::DVector::from_vec(rhs))
            .expect("solve");
        let error = (0..n)
            .map(|i| (x[i] - expected[i]).norm())
            .fold(0.0, f64::max);
        let scale = expected.iter().map(|v| v.norm()).fold(0.0, f64::max);
        assert!(error <= 1e-12 * scale, "error {error} vs scale {scale}");
    }

    impl Band {
        /// The identity as a band matrix with no off-diagonals.
        fn identity(n: usize) -> Band {
            let mut b = Band::zeros(n, 0, 0);
            for i in 0..n {
                b.add(i, i, 1.0);
            }
            b
        }
    }
}
