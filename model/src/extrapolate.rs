//! Guesses along a smooth curve of solutions (the swings along a leg of the path on which
//! `U` rises, docs/model.md §3.1): the polynomial through the last few solutions, evaluated at
//! the next abscissa. On an even grid of step `h` its error is of order `h⁵` (on `cs2-d3`'s
//! grid of 0.1 m/s, about `2e-9` of the swing, where the chord between two points of the traced
//! path misses by about `1e-4`), so that Newton's method with its curvature stop
//! ([`crate::solve::newton_within_curved`]) lands in one evaluation.

/// How many solutions a guess is extrapolated from: a polynomial of degree four.
pub(crate) const EXTRAPOLATED_POINTS: usize = 5;

/// The last solutions `y` (each of `K` numbers) at abscissae `x`, for the guess at the next
/// abscissa: a ring of [`EXTRAPOLATED_POINTS`] places, the oldest overwritten first.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RecentSolutions<const K: usize> {
    x: [f64; EXTRAPOLATED_POINTS],
    y: [[f64; K]; EXTRAPOLATED_POINTS],
    /// How many places hold a solution.
    len: usize,
    /// The place the next solution takes.
    next: usize,
}

impl<const K: usize> Default for RecentSolutions<K> {
    fn default() -> Self {
        RecentSolutions {
            x: [0.0; EXTRAPOLATED_POINTS],
            y: [[0.0; K]; EXTRAPOLATED_POINTS],
            len: 0,
            next: 0,
        }
    }
}

impl<const K: usize> RecentSolutions<K> {
    /// Adds the solution `y` found at `x`, in place of the oldest once there are
    /// [`EXTRAPOLATED_POINTS`].
    pub(crate) fn push(&mut self, x: f64, y: [f64; K]) {
        (self.x[self.next], self.y[self.next]) = (x, y);
        self.next = (self.next + 1) % EXTRAPOLATED_POINTS;
        self.len = (self.len + 1).min(EXTRAPOLATED_POINTS);
    }

    /// The solution at `x` by the polynomial through all [`EXTRAPOLATED_POINTS`] solutions
    /// (Lagrange's form: one set of weights for all `K` numbers), once there are that many; a
    /// number that comes out not finite (abscissae not distinct) is NaN.
    pub(crate) fn guess(&self, x: f64) -> Option<[f64; K]> {
        if self.len < EXTRAPOLATED_POINTS {
            return None;
        }
        let at = &self.x;
        let mut weights = [0.0; EXTRAPOLATED_POINTS];
        for (j, weight) in weights.iter_mut().enumerate() {
            let (mut numerator, mut denominator) = (1.0, 1.0);
            for (m, &other) in at.iter().enumerate() {
                if m != j {
                    numerator *= x - other;
                    denominator *= at[j] - other;
                }
            }
            *weight = numerator / denominator;
        }
        let mut guess = [0.0; K];
        for (weight, y) in weights.iter().zip(&self.y) {
            for (g, y) in guess.iter_mut().zip(y) {
                *g += weight * y;
            }
        }
        for g in &mut guess {
            if !g.is_finite() {
                *g = f64::NAN;
            }
        }
        Some(guess)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Protects the extrapolation: a quartic through five points, on an uneven grid, comes
    /// out exactly (to rounding) beyond them, each component on its own; fewer points give
    /// no guess; the oldest is dropped.
    #[test]
    fn quartics_are_extrapolated_exactly() {
        let quartic =
            |x: f64| 0.3 - 1.5 * x + 0.25 * x * x - 0.125 * x.powi(3) + 0.0625 * x.powi(4);
        let mut recent = RecentSolutions::<2>::default();
        for (i, x) in [0.0, 0.1, 0.25, 0.3, 0.45].into_iter().enumerate() {
            assert!(recent.guess(0.5).is_none(), "a guess from {i} points");
            recent.push(x, [quartic(x), 2.0 * x]);
        }
        let [y, line] = recent.guess(0.55).expect("five points");
        assert!(
            (y - quartic(0.55)).abs() <= 1e-14,
            "{y} vs {}",
            quartic(0.55)
        );
        assert!((line - 1.1).abs() <= 1e-14, "{line}");
        // The sixth point replaces the first; the five left still give the quartic.
        recent.push(0.6, [quartic(0.6), 1.2]);
        let [y, _] = recent.guess(0.7).expect("five points");
        assert!((y - quartic(0.7)).abs() <= 1e-13, "{y} vs {}", quartic(0.7));
        let mut doubled = RecentSolutions::<1>::default();
        for _ in 0..EXTRAPOLATED_POINTS {
            doubled.push(1.0, [2.0]);
        }
        assert!(doubled.guess(1.5).expect("five points")[0].is_nan());
    }
}
