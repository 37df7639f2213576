//! The closed-form slave twist of the out-of-plane functions (docs/model.md §5, paper
//! eq. (19)).

use super::functions::sine_mode_centred;
use super::{MAX_INDEX, TrialError};
use crate::validate::{self, InvalidValue};
use gallop_kernels::KernelInputs;
use std::f64::consts::PI;

/// The twist `phi_th` (rad per m of `w`) slave to `w<k>` by static condensation (docs/model.md §5,
/// paper eq. (19)): the solution of `GJ theta'' − EI kappa² theta + (EI + GJ) kappa phi_w'' = 0`
/// with `theta' + kappa phi_w' = 0` at `s = 0, l`, in the stable exponential form of docs/model.md §5
/// `phi_th = P sin(a s) + C1 e^{−q s} + C2 e^{−q (l − s)}`, with `a = k pi/l`, `r = EI/GJ`,
/// `q = kappa sqrt(r)`, `P = −(1 + r) kappa a²/(a² + q²)`,
/// `G = a sqrt(r) (kappa² − a²)/(a² + q²)`; odd `k`: `C1 = C2 = G/(1 − e^{−q l})` (by `expm1`),
/// even `k`: `C1 = −C2 = G/(1 + e^{−q l})`.
///
/// The exponentials are evaluated in the centred coordinate `x = s − l/2` as the sum and
/// difference `e^{−q(l/2+x)} ± e^{−q(l/2−x)}`, the difference through `expm1`, so the twist
/// has `w<k>`'s parity exactly, never overflows for any `q l`, and loses nothing as `q l → 0`.
/// At `kappa = 0` exactly the symmetric twist (odd `k`) is infinite (it grows like `1/q`):
/// [`ClosedFormTwist::new`] refuses it; the antisymmetric one (even `k`) has the finite limit
/// `theta ≡ 0`, which the formulas give without special treatment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedFormTwist {
    /// Index `k` of `w<k>`.
    k: u32,
    /// Span `l` (m).
    span: f64,
    /// `q = kappa sqrt(EI/GJ)` (1/m).
    q: f64,
    /// `P` (rad/m).
    p: f64,
    /// `G` (rad/m).
    g: f64,
    /// `C1` (rad/m); `C2 = ±C1` by the parity of `k`.
    c1: f64,
}

impl ClosedFormTwist {
    /// The twist of `w<k>` at the reference state of `inputs` (docs/model.md §5): needs `k ≥ 1`, a
    /// finite positive span, `EI`, `GJ`, and a finite `kappa ≥ 0`, positive for odd `k`.
    pub fn new(k: u32, inputs: &KernelInputs) -> Result<ClosedFormTwist, TrialError> {
        if k == 0 {
            return Err(TrialError::IndexOutOfRange {
                field: "w<k> of the twist".into(),
                index: 0,
                max: MAX_INDEX,
            });
        }
        validate::positive("kernel input span", inputs.span)?;
        validate::positive("kernel input ei", inputs.ei)?;
        validate::positive("kernel input gj", inputs.gj)?;
        let kappa = inputs.kappa;
        let symmetric = !k.is_multiple_of(2);
        if !(kappa.is_finite() && kappa >= 0.0) || (symmetric && kappa == 0.0) {
            return Err(InvalidValue::new(
                "kernel input kappa",
                kappa,
                "it must be a finite positive curvature (the symmetric twist grows like 1/kappa)",
            )
            .into());
        }
        let l = inputs.span;
        let a = f64::from(k) * PI / l;
        let sqrt_r = (inputs.ei / inputs.gj).sqrt();
        let q = kappa * sqrt_r;
        let denominator = a * a + q * q;
        let p = -(1.0 + sqrt_r * sqrt_r) * kappa * a * a / denominator;
        let g = a * sqrt_r * (kappa - a) * (kappa + a) / denominator;
        let c1 = if symmetric {
            g / -(-q * l).exp_m1()
        } else {
            g / (1.0 + (-q * l).exp())
        };
        Ok(ClosedFormTwist {
            k,
            span: l,
            q,
            p,
            g,
            c1,
        })
    }

    /// `q = kappa sqrt(EI/GJ)` (1/m), the decay rate of the boundary terms.
    pub fn q(&self) -> f64 {
        self.q
    }

    /// `P` (rad/m), the amplitude of the `sin(a s)` term.
    pub fn p(&self) -> f64 {
        self.p
    }

    /// `G = a sqrt(r) (kappa² − a²)/(a² + q²)` (rad/m), which equals `a (P + kappa)/q`.
    pub fn g(&self) -> f64 {
        self.g
    }

    /// `C1` (rad/m), the amplitude of `e^{−q s}`.
    pub fn c1(&self) -> f64 {
        self.c1
    }

    /// `C2` (rad/m), the amplitude of `e^{−q (l − s)}`: `C1` for odd `k`, `−C1` for even `k`.
    pub fn c2(&self) -> f64 {
        if !self.k.is_multiple_of(2) {
            self.c1
        } else {
            -self.c1
        }
    }

    /// `[theta, theta', theta'']` (rad/m, rad/m², rad/m³ per m of `w`) at `s` (m); the
    /// physical range is `s ∈ [0, l]`, outside it this is the closed form's continuation.
    pub fn eval(&self, s: f64) -> [f64; 3] {
        let l = self.span;
        let x = s - 0.5 * l;
        let u = x.abs();
        let near = (-self.q * (0.5 * l - u)).exp();
        let far_over_near = (-2.0 * self.q * u).exp();
        // e^{−q(l/2+x)} + e^{−q(l/2−x)} and e^{−q(l/2+x)} − e^{−q(l/2−x)}.
        let sum = near * (1.0 + far_over_near);
        let diff = x.signum() * near * (-2.0 * self.q * u).exp_m1();
        let [f, f1, f2] = sine_mode_centred(self.k, l, x);
        let (even_part, odd_part) = if !self.k.is_multiple_of(2) {
            (sum, diff)
        } else {
            (diff, sum)
        };
        let (c, q) = (self.c1, self.q);
        [
            self.p * f + c * even_part,
            self.p * f1 - q * c * odd_part,
            self.p * f2 + q * q * c * even_part,
        ]
    }
}
