//! Natural C² cubic spline with analytic first derivative (docs/model.md §1, measured tables).
//!
//! The second derivatives `m_i` at the knots solve the classical tridiagonal system
//! `h_{i−1} m_{i−1} + 2 (h_{i−1} + h_i) m_i + h_i m_{i+1} = 6 (Δ_i − Δ_{i−1})`, with
//! `h_i = x_{i+1} − x_i`, `Δ_i = (y_{i+1} − y_i) / h_i` and the natural end conditions
//! `m_0 = m_{n−1} = 0`. The system is strictly diagonally dominant, so the Thomas algorithm
//! (Gaussian elimination without pivoting) is stable.

use thiserror::Error;

/// A natural cubic spline through `(x_i, y_i)`, `x` strictly increasing, second derivative
/// zero at both ends (docs/model.md §1).
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the knots.
    m: Vec<f64>,
}

/// Knots from which no natural spline can be built (docs/model.md §1: at least two points, abscissae
/// strictly increasing, every number finite).
///
/// A table reader checks these itself first, so that it can name the file and line; these
/// errors protect every other caller.
#[derive(Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum SplineError {
    /// Fewer than two knots.
    #[error("a spline needs at least 2 knots, got {count}")]
    TooFewKnots {
        /// Number of knots given.
        count: usize,
    },
    /// `x` and `y` differ in length.
    #[error("a spline needs as many values as abscissae, got {x_len} abscissae and {y_len} values")]
    LengthMismatch {
        /// Number of abscissae.
        x_len: usize,
        /// Number of values.
        y_len: usize,
    },
    /// A knot holds NaN or an infinity.
    #[error("spline knot {index} is ({x}, {y}), which is not a pair of finite numbers")]
    NotFinite {
        /// Zero-based knot index.
        index: usize,
        /// Its abscissa.
        x: f64,
        /// Its value.
        y: f64,
    },
    /// `x_index ≤ x_{index−1}`.
    #[error(
        "spline abscissa {index} ({x}) is not greater than the one before it ({previous}): abscissae must be strictly increasing"
    )]
    NotIncreasing {
        /// Zero-based knot index.
        index: usize,
        /// Its abscissa.
        x: f64,
        /// The previous abscissa.
        previous: f64,
    },
}

impl CubicSpline {
    /// Builds the natural spline (docs/model.md §1) through the knots `(x_i, y_i)`: `x` strictly
    /// increasing, at least two knots, every number finite; anything else is an error.
    pub fn natural(x: Vec<f64>, y: Vec<f64>) -> Result<Self, SplineError> {
        validate_knots(&x, &y)?;
        let m = natural_second_derivatives(&x, &y);
        Ok(Self { x, y, m })
    }

    /// First and last abscissa (for a section table: `alpha` range in rad, docs/model.md §1).
    pub fn range(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// The knots' abscissae, as given (docs/model.md §1; rad for a section table).
    pub fn knots(&self) -> &[f64] {
        &self.x
    }

    /// The knots' values, as given (docs/model.md §1; `C_D` or `C_L` for a section table).
    pub fn values(&self) -> &[f64] {
        &self.y
    }

    /// The second derivatives at the knots (zero at both ends: natural spline, docs/model.md §1), in
    /// units of value per abscissa².
    pub fn second_derivatives(&self) -> &[f64] {
        &self.m
    }

    /// Value and first derivative (docs/model.md §1: analytic derivative) at `x`. Meant for `x`
    /// inside [`Self::range`]; outside, the end pieces' cubics are extrapolated (callers that
    /// must refuse, like [`crate::section::TableSection`], check the range first).
    pub fn value_and_slope(&self, x: f64) -> (f64, f64) {
        let [value, slope, _] = self.derivatives(x);
        (value, slope)
    }

    /// `[value, first, second derivative]` at `x` (the second derivative is the spline's
    /// piecewise-linear one; extrapolated outside [`Self::range`] as [`Self::value_and_slope`]).
    pub fn derivatives(&self, x: f64) -> [f64; 3] {
        let i = self.piece_index(x);
        let (x0, x1) = (self.x[i], self.x[i + 1]);
        let (y0, y1) = (self.y[i], self.y[i + 1]);
        let (m0, m1) = (self.m[i], self.m[i + 1]);
        let h = x1 - x0;
        let a = x1 - x; // distance to the right knot
        let b = x - x0; // distance from the left knot
        let value = (m0 * a * a * a + m1 * b * b * b) / (6.0 * h)
            + (y0 / h - m0 * h / 6.0) * a
            + (y1 / h - m1 * h / 6.0) * b;
        let slope = (m1 * b * b - m0 * a * a) / (2.0 * h) + (y1 - y0) / h - (m1 - m0) * h / 6.0;
        let curvature = (m0 * a + m1 * b) / h;
        [value, slope, curvature]
    }

    /// Index `i` of the piece `[x_i, x_{i+1}]` that holds `x` (clamped to the end pieces).
    fn piece_index(&self, x: f64) -> usize {
        let last_piece = self.x.len() - 2;
        // Number of knots ≤ x, minus one, is the piece to the left of x.
        let knots_at_or_below = self.x.partition_point(|&xi| xi <= x);
        knots_at_or_below.saturating_sub(1).min(last_piece)
    }
}

/// Checks the preconditions of [`CubicSpline::natural`].
fn validate_knots(x: &[f64], y: &[f64]) -> Result<(), SplineError> {
    if x.len() != y.len() {
        return Err(SplineError::LengthMismatch {
            x_len: x.len(),
            y_len: y.len(),
        });
    }
    if x.len() < 2 {
        return Err(SplineError::TooFewKnots { count: x.len() });
    }
    for (index, (&xi, &yi)) in x.iter().zip(y).enumerate() {
        if !(xi.is_finite() && yi.is_finite()) {
            return Err(SplineError::NotFinite {
                index,
                x: xi,
                y: yi,
            });
        }
    }
    for (index, pair) in x.windows(2).enumerate() {
        if pair[1] <= pair[0] {
            return Err(SplineError::NotIncreasing {
                index: index + 1,
                x: pair[1],
                previous: pair[0],
            });
        }
    }
    Ok(())
}

/// Second derivatives of the natural spline at the knots, by the Thomas algorithm on the
/// interior equations (validated knots).
fn natural_second_derivatives(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m; // two knots: a straight line
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let divided: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Unknowns m_1 .. m_{n-2}; row r (= knot r + 1) has sub h[r], diag 2(h[r] + h[r+1]),
    // super h[r+1], right side 6 (Δ_{r+1} − Δ_r).
    let rows = n - 2;
    let mut diag = vec![0.0; rows];
    let mut rhs = vec![0.0; rows];
    for r in 0..rows {
        diag[r] = 2.0 * (h[r] + h[r + 1]);
        rhs[r] = 6.0 * (divided[r + 1] - divided[r]);
    }
    // Forward elimination: the sub-diagonal of row r is h[r], the super-diagonal of row r − 1
    // is h[r].
    for r in 1..rows {
        let factor = h[r] / diag[r - 1];
        diag[r] -= factor * h[r];
        rhs[r] -= factor * rhs[r - 1];
    }
    // Back substitution.
    m[rows] = rhs[rows - 1] / diag[rows - 1];
    for r in (0..rows - 1).rev() {
        m[r + 1] = (rhs[r] - h[r + 1] * m[r + 2]) / diag[r];
    }
    m
}
