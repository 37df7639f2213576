//! Guesses along a smooth curve of solutions on an even grid (the swings along a leg of the
//! path on which `U` rises, docs/model.md §3.1; the eigenvalues of a sweep, §7): Newton's
//! backward differences of the solutions found, up to [`DIFFERENCES`] of them, which give the
//! polynomial through the last five, evaluated one step on. Its error is of the fifth order in
//! the step (on `cs2-d3`'s grid of 0.1 m/s about `2e-9` of the swing and `3e-10` of an
//! eigenvalue, where the line through the last two misses by `1e-4` and `8e-6`), so that
//! Newton's method from it ends after one or two evaluations.

use std::ops::{Add, Sub};

/// How many backward differences a guess uses at most: four, the polynomial through the last
/// five solutions.
pub(crate) const DIFFERENCES: usize = 4;

/// The backward differences `∇¹ … ∇ᵈ` of one quantity at the last point of an even grid
/// (`d = depth`, how many steps in a row it was followed through, up to [`DIFFERENCES`]).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct BackwardDifferences<T> {
    of_order: [T; DIFFERENCES],
    depth: usize,
}

impl<T: Copy + Default + Add<Output = T> + Sub<Output = T>> BackwardDifferences<T> {
    /// The value at the next point of the grid, `z + ∇¹ + … + ∇ᵈ`, from `z` at the last.
    pub(crate) fn extrapolate(&self, z: T) -> T {
        self.of_order[..self.depth]
            .iter()
            .fold(z, |sum, &d| sum + d)
    }

    /// The differences at the next point, where the quantity moved from `last` to `next`.
    pub(crate) fn after(&self, last: T, next: T) -> Self {
        let mut of_order = [T::default(); DIFFERENCES];
        of_order[0] = next - last;
        for k in 1..DIFFERENCES {
            of_order[k] = of_order[k - 1] - self.of_order[k - 1];
        }
        BackwardDifferences {
            of_order,
            depth: (self.depth + 1).min(DIFFERENCES),
        }
    }

    /// Whether all [`DIFFERENCES`] are known (the quantity was followed over five points).
    pub(crate) fn is_full(&self) -> bool {
        self.depth == DIFFERENCES
    }
}

/// A quantity followed along consecutive points of an even grid: its last value and the
/// backward differences there, whose extrapolation is the guess at the next point.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Followed<T> {
    last: Option<T>,
    differences: BackwardDifferences<T>,
}

impl<T: Copy + Default + Add<Output = T> + Sub<Output = T>> Followed<T> {
    /// Adds the value at the next point of the grid.
    pub(crate) fn push(&mut self, value: T) {
        if let Some(last) = self.last {
            self.differences = self.differences.after(last, value);
        }
        self.last = Some(value);
    }

    /// The guess of the value at the next point of the grid, once five values are known.
    pub(crate) fn guess(&self) -> Option<T> {
        let last = self.last?;
        self.differences
            .is_full()
            .then(|| self.differences.extrapolate(last))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    /// Protects the extrapolation: followed over five points of an even grid, a quantity
    /// moving along a quartic (real or complex) is predicted at the sixth exactly (to
    /// rounding); with fewer points only the differences known are used (after one step the
    /// estimate is the line through two points).
    #[test]
    fn backward_differences_extrapolate_quartics_exactly() {
        let path = |k: f64| {
            Complex::new(
                -0.01 + 0.002 * k - 1e-4 * k.powi(3),
                2.3 + 0.01 * k + 3e-5 * k.powi(4),
            )
        };
        let mut differences = BackwardDifferences::default();
        let mut real = BackwardDifferences::default();
        let mut last = path(0.0);
        assert_eq!(differences.extrapolate(last), last);
        for k in 1u32..=5 {
            let next = path(f64::from(k));
            differences = differences.after(last, next);
            real = real.after(last.im, next.im);
            last = next;
            let predicted = differences.extrapolate(last);
            if k == 1 {
                assert_eq!(predicted, 2.0 * path(1.0) - path(0.0));
            }
            let full = k as usize >= DIFFERENCES;
            assert_eq!(differences.is_full(), full);
            if full {
                let exact = path(f64::from(k + 1));
                assert!(
                    (predicted - exact).norm() <= 1e-14,
                    "{k}: {predicted} vs {exact}"
                );
                assert!((real.extrapolate(last.im) - exact.im).abs() <= 1e-14);
            }
        }
        assert!(differences.is_full());
    }
}
