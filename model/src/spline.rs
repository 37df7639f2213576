//! Natural C² cubic spline with analytic first derivative (SPEC §1, measured tables).
//!
//! OWNER: sections helper. Signatures fixed; bodies to be written.

/// A natural cubic spline through `(x_i, y_i)`, `x` strictly increasing, second derivative
/// zero at both ends.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the knots.
    m: Vec<f64>,
}

impl CubicSpline {
    /// Builds the spline; `x` must be strictly increasing with at least two points and every
    /// value finite (checked by the caller, which names the file and line).
    pub fn natural(x: Vec<f64>, y: Vec<f64>) -> Self {
        let m = vec![0.0; x.len()];
        todo!("natural spline second derivatives: {:?}", (x, y, m))
    }

    /// First and last abscissa.
    pub fn range(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// Value and first derivative at `x` (inside the range).
    pub fn value_and_slope(&self, x: f64) -> (f64, f64) {
        todo!(
            "evaluate spline at {x} ({} knots, {:?})",
            self.y.len(),
            self.m.len()
        )
    }
}
