//! The trial functions of docs/model.md §5 evaluated numerically from their *definitions*, with their
//! first and second derivatives obtained by differentiating those definitions by hand.
//!
//! Shares inputs with the model (the span `l` and the Irvine root `b` of `sym<j>`, read
//! from `KernelInputs::sym_roots`), never formulas: no closed-form integrals live here.

use std::f64::consts::PI;

/// A displacement trial function of docs/model.md §5 with its runtime parameters; `s ∈ [0, l]` (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// `sym<j>`: `cos(b (s/l − 1/2)) − cos(b/2)` with Irvine root `b` (-).
    Sym {
        /// The Irvine root `b` (-).
        b: f64,
        /// Span `l` (m).
        span: f64,
    },
    /// `anti<j>` and `w<k>`: `sin(n pi s / l)` with `n = 2j` (anti) or `n = k` (w).
    Sine {
        /// Number of half waves `n` over the span.
        half_waves: u32,
        /// Span `l` (m).
        span: f64,
    },
}

impl Shape {
    /// `[f, f', f'']` at `s` (m): value (-), slope (1/m), second derivative (1/m²).
    pub fn eval(&self, s: f64) -> [f64; 3] {
        match *self {
            Shape::Sym { b, span } => {
                let beta = b / span;
                let (sin, cos) = (b * (s / span - 0.5)).sin_cos();
                [cos - (0.5 * b).cos(), -beta * sin, -beta * beta * cos]
            }
            Shape::Sine { half_waves, span } => {
                let a = f64::from(half_waves) * PI / span;
                let (sin, cos) = (a * s).sin_cos();
                [sin, a * cos, -a * a * sin]
            }
        }
    }

    /// The value `f(s)` alone (-).
    pub fn value(&self, s: f64) -> f64 {
        self.eval(s)[0]
    }

    /// The slope `f'(s)` alone (1/m).
    pub fn slope(&self, s: f64) -> f64 {
        self.eval(s)[1]
    }

    /// Half waves of the function over the span (`ceil(b / pi)` for `sym<j>`), used to size
    /// quadrature panels.
    pub fn half_waves(&self) -> u32 {
        match *self {
            Shape::Sym { b, .. } => (b.abs() / PI).ceil().clamp(1.0, 1e3) as u32,
            Shape::Sine { half_waves, .. } => half_waves.max(1),
        }
    }
}
