//! `gallop-quadrature`: adaptive panel quadrature over the Clenshaw–Curtis rule of the
//! `quadrature` crate, the one integrator of gallop's two references (the physics reference
//! assembler `gallop-reference` and the description reference of `gallop-codegen`,
//! docs/verification.md).
//!
//! `quadrature` 0.1 has a fixed budget per call (257 evaluations for Clenshaw–Curtis, about
//! 385 for double-exponential), no adaptivity of its own, and silently replaces non-finite
//! integrand values by 0. Its double-exponential rule also truncates its end tails: it
//! integrates the constant 1 on `[0, 1]` with an error of −3.3e-14 at full budget (measured),
//! i.e. it loses about 3e-14 `· |f(ends)| · width` on integrands that do not vanish at the
//! panel ends, so this module uses Clenshaw–Curtis, which is exact to round-off for
//! polynomials and converges geometrically on the entire integrands of docs/model.md §6.
//! This module adds:
//! - panels: the caller's breakpoints (one panel per half wave of the fastest function);
//! - the convergence rule: a panel `[a, b]` with rule value `I` is bisected into halves with
//!   values `I_l`, `I_r`; it is accepted, with value `I_l + I_r`, when
//!   `|I_l + I_r − I| ≤ tol · F · (b − a)`, where `F` is the largest `|f|` seen so far on the
//!   whole span (so the sum over panels is within about `tol · F · (span)` of the integral, a
//!   bound of `∫|f|`); otherwise each half is treated the same way, down to
//!   [`MAX_DEPTH`] bisections, after which the result is `NoConvergence`;
//! - round-off guard: a half is also accepted when its discrepancy is within the round-off
//!   band `ROUNDOFF_BAND · F · (b − a)` (256 eps, the round-off of a 257-term rule sum)
//!   *and* bisecting did not shrink it (its discrepancy per unit width is at least half its
//!   parent's): such a discrepancy is round-off, which further bisection cannot remove;
//! - tolerances below [`TOLERANCE_FLOOR`] (4 eps) are raised to it, since round-off in the
//!   rule's sums alone reaches that level;
//! - every integrand value is checked: a non-finite one makes the result `NoConvergence`
//!   naming the abscissa, instead of being counted as 0.

#![warn(missing_docs)]

use std::cell::Cell;

/// Why an integral could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QuadratureError {
    /// The integrand was not finite at an abscissa.
    #[error("the integrand is {value} at s = {at}")]
    NonFinite {
        /// Where.
        at: f64,
        /// The value (NaN or infinite).
        value: f64,
    },
    /// A panel did not converge within [`MAX_DEPTH`] bisections.
    #[error("adaptive quadrature on [{a}, {b}] after {MAX_DEPTH} bisections")]
    NoConvergence {
        /// Left end of the panel.
        a: f64,
        /// Right end of the panel.
        b: f64,
    },
    /// The breakpoints or the tolerance are not admissible.
    #[error("{what} {value} is invalid: {reason}")]
    BadInput {
        /// `quadrature breakpoint` or `quadrature tolerance`.
        what: &'static str,
        /// The value at fault.
        value: f64,
        /// The rule it breaks.
        reason: &'static str,
    },
}

/// Most bisections of one initial panel before giving up (panels down to `2^-30` of it).
pub const MAX_DEPTH: u32 = 30;

/// Smallest relative tolerance used (4 eps): tighter requests are raised to it.
pub const TOLERANCE_FLOOR: f64 = 4.0 * f64::EPSILON;

/// Round-off level of one rule application, relative to `max |f| · width` (256 eps).
const ROUNDOFF_BAND: f64 = 256.0 * f64::EPSILON;

/// Fractions of each panel sampled once to estimate `max |f|` before integrating
/// (irrational-looking, so that zeros of trigonometric integrands are not hit).
const SAMPLE_FRACTIONS: [f64; 5] = [0.0731, 0.2917, 0.5113, 0.7069, 0.9283];

/// `∫_a^b f(s) ds` by the adaptive rule of this module, relative tolerance `tol` (see the
/// module docs for the convergence rule). `a < b` finite, `tol ≥ 0` finite.
pub fn integrate<F: Fn(f64) -> f64>(
    f: F,
    a: f64,
    b: f64,
    tol: f64,
) -> Result<f64, QuadratureError> {
    integrate_on_panels(f, &[a, b], tol)
}

/// `∫ f ds` over `[breaks[0], breaks[last]]`, starting from the panels between consecutive
/// `breaks` (strictly increasing, finite, at least two), relative tolerance `tol`.
pub fn integrate_on_panels<F: Fn(f64) -> f64>(
    f: F,
    breaks: &[f64],
    tol: f64,
) -> Result<f64, QuadratureError> {
    check_breaks(breaks)?;
    if !(tol.is_finite() && tol >= 0.0) {
        return Err(QuadratureError::BadInput {
            what: "quadrature tolerance",
            value: tol,
            reason: "it must be a finite number of at least 0",
        });
    }
    let watch = Watch::default();
    let g = |s: f64| watch.observe(s, f(s));
    for pair in breaks.windows(2) {
        for t in SAMPLE_FRACTIONS {
            g(pair[0] + t * (pair[1] - pair[0]));
        }
    }
    let rule = Rule {
        tol: tol.max(TOLERANCE_FLOOR),
        watch: &watch,
    };
    let mut total = 0.0;
    for pair in breaks.windows(2) {
        let coarse = rule.apply(&g, pair[0], pair[1]);
        total += rule.refine(&g, pair[0], pair[1], coarse, None)?;
    }
    watch.finite_or_error()?;
    Ok(total)
}

/// Breakpoints must be finite, strictly increasing, and at least two.
fn check_breaks(breaks: &[f64]) -> Result<(), QuadratureError> {
    let bad = |value, reason| QuadratureError::BadInput {
        what: "quadrature breakpoint",
        value,
        reason,
    };
    if breaks.len() < 2 {
        return Err(bad(f64::NAN, "there must be at least two"));
    }
    if let Some(&v) = breaks.iter().find(|v| !v.is_finite()) {
        return Err(bad(v, "it must be a finite number"));
    }
    match breaks.windows(2).find(|p| p[1] <= p[0]) {
        Some(p) => Err(bad(p[1], "breakpoints must be strictly increasing")),
        None => Ok(()),
    }
}

/// What the integrand has shown so far: its largest magnitude and any non-finite value.
#[derive(Default)]
struct Watch {
    max_abs: Cell<f64>,
    non_finite_at: Cell<Option<(f64, f64)>>,
}

impl Watch {
    /// Records `value = f(s)` and passes it through.
    fn observe(&self, s: f64, value: f64) -> f64 {
        if value.is_finite() {
            self.max_abs.set(self.max_abs.get().max(value.abs()));
        } else if self.non_finite_at.get().is_none() {
            self.non_finite_at.set(Some((s, value)));
        }
        value
    }

    /// `NoConvergence` naming the first non-finite value seen, if any.
    fn finite_or_error(&self) -> Result<(), QuadratureError> {
        match self.non_finite_at.get() {
            None => Ok(()),
            Some((at, value)) => Err(QuadratureError::NonFinite { at, value }),
        }
    }
}

/// The Clenshaw–Curtis rule with the bisection test of the module docs.
struct Rule<'a> {
    tol: f64,
    watch: &'a Watch,
}

impl Rule<'_> {
    /// The allowed discrepancy on a panel of width `width`.
    fn allowed(&self, width: f64) -> f64 {
        self.tol * self.watch.max_abs.get() * width
    }

    /// One Clenshaw–Curtis estimate on `[a, b]`, asked for a tenth of the allowance.
    fn apply<G: Fn(f64) -> f64>(&self, g: &G, a: f64, b: f64) -> f64 {
        quadrature::clenshaw_curtis::integrate(g, a, b, 0.1 * self.allowed(b - a)).integral
    }

    /// Accepts `[a, b]` (whose own estimate is `coarse`) or bisects it again; `parent` is
    /// the depth and discrepancy per unit width of the panel it was cut from.
    fn refine<G: Fn(f64) -> f64>(
        &self,
        g: &G,
        a: f64,
        b: f64,
        coarse: f64,
        parent: Option<(u32, f64)>,
    ) -> Result<f64, QuadratureError> {
        self.watch.finite_or_error()?;
        let mid = 0.5 * (a + b);
        let (left, right) = (self.apply(g, a, mid), self.apply(g, mid, b));
        let diff = (left + right - coarse).abs();
        if diff <= self.allowed(b - a) || self.is_roundoff(diff, b - a, parent) {
            return Ok(left + right);
        }
        let depth = parent.map_or(0, |(d, _)| d + 1);
        let here = Some((depth, diff / (b - a)));
        if depth >= MAX_DEPTH {
            return Err(QuadratureError::NoConvergence { a, b });
        }
        Ok(self.refine(g, a, mid, left, here)? + self.refine(g, mid, b, right, here)?)
    }

    /// The round-off guard of the module docs.
    fn is_roundoff(&self, diff: f64, width: f64, parent: Option<(u32, f64)>) -> bool {
        let in_band = diff <= ROUNDOFF_BAND * self.watch.max_abs.get() * width;
        let not_shrinking = parent.is_some_and(|(_, density)| diff / width >= 0.5 * density);
        in_band && not_shrinking
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the convergence rule on a thin layer: ∫_0^1 e^{−200 s} = (1 − e^{−200})/200
    // within tol · max|f| · span (= tol here), or the round-off band when tol is below it.
    #[test]
    fn integrates_a_boundary_layer_within_the_rule() {
        for tol in [1e-10, 1e-14, 0.0] {
            let v = integrate(|s| (-200.0 * s).exp(), 0.0, 1.0, tol).expect("converges");
            let err = (v - 1.0 / 200.0).abs();
            assert!(err <= tol.max(ROUNDOFF_BAND), "tol {tol:e}: error {err:e}");
        }
    }

    // Protects NaN detection: a NaN inside the span is an error, not a silent 0.
    #[test]
    fn rejects_nan_integrands() {
        let r = integrate(|s| if s > 0.5 { f64::NAN } else { 1.0 }, 0.0, 1.0, 1e-12);
        assert!(matches!(r, Err(QuadratureError::NonFinite { .. })), "{r:?}");
    }

    // Protects the bounds check: reversed or non-finite bounds are errors.
    #[test]
    fn rejects_bad_bounds() {
        assert!(integrate(|s| s, 1.0, 0.0, 1e-12).is_err());
        assert!(integrate(|s| s, 0.0, f64::INFINITY, 1e-12).is_err());
        assert!(integrate(|s| s, 0.0, 1.0, f64::NAN).is_err());
    }
}
