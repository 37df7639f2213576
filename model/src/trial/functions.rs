//! The trial functions' frequencies and values along the span (docs/model.md §5), evaluated in
//! the centred coordinate `x = s − l/2` so that their parity about mid-span holds exactly.

use super::{InPlane, TrialFunction};
use gallop_kernels::KernelInputs;
use std::f64::consts::PI;

/// The Irvine root `b_j` (-) of `sym<j>` carried by `inputs`, or `None` when `j` is outside
/// `1..=MAX_SYM_INDEX`.
pub fn sym_root(inputs: &KernelInputs, j: u32) -> Option<f64> {
    let index = usize::try_from(j).ok()?.checked_sub(1)?;
    inputs.sym_roots.get(index).copied()
}

/// The circular frequency `omega` (rad/s) of trial function `f` at the reference state of
/// `inputs`, at `U = 0` of the aerodynamic problem (docs/model.md §5), with `c = sqrt(T/m)`:
/// `sym<j>`: `(b_j/l) c`; `anti<j>`: `(2 j pi/l) c`; `w<k>`: `(k pi/l) c`.
/// `NaN` for `sym<j>` with `j` outside `1..=MAX_SYM_INDEX` (no root carried).
pub fn omega(f: TrialFunction, inputs: &KernelInputs) -> f64 {
    let wave_speed = (inputs.tension / inputs.mass).sqrt();
    let b = match f {
        TrialFunction::InPlane(InPlane::Sym(j)) => sym_root(inputs, j).unwrap_or(f64::NAN),
        TrialFunction::InPlane(InPlane::Anti(j)) => 2.0 * f64::from(j) * PI,
        TrialFunction::OutOfPlane(k) => f64::from(k) * PI,
    };
    b / inputs.span * wave_speed
}

/// `(−1)^n` as a float.
fn alternating(n: u32) -> f64 {
    if n.is_multiple_of(2) { 1.0 } else { -1.0 }
}

/// An in-plane trial function with its first and second derivatives with respect to `s`
/// (m⁻¹, m⁻²) at `s ∈ [0, l]` (m) (docs/model.md §5), `[phi, phi', phi'']`, evaluated in the centred
/// coordinate `x = s − l/2`:
/// `sym<j>`: `cos(b x/l) − cos(b/2)` (bounded by 2 for every root `b`);
/// `anti<j>`: `sin(2 j pi s/l) = (−1)^j sin(2 j pi x/l)`.
/// `NaN`s for `sym<j>` with no root in `inputs` (`j` outside `1..=MAX_SYM_INDEX`).
pub fn phi_v(p: InPlane, inputs: &KernelInputs, s: f64) -> [f64; 3] {
    let l = inputs.span;
    let x = s - 0.5 * l;
    match p {
        InPlane::Sym(j) => {
            let b = sym_root(inputs, j).unwrap_or(f64::NAN);
            let beta = b / l;
            let (sn, cs) = (beta * x).sin_cos();
            [cs - (0.5 * b).cos(), -beta * sn, -beta * beta * cs]
        }
        InPlane::Anti(j) => {
            let alpha = 2.0 * f64::from(j) * PI / l;
            let sign = alternating(j);
            let (sn, cs) = (alpha * x).sin_cos();
            [sign * sn, sign * alpha * cs, -sign * alpha * alpha * sn]
        }
    }
}

/// The out-of-plane trial function `w<k>`, `sin(k pi s/l)`, with its first and second
/// derivatives (m⁻¹, m⁻²) at `s ∈ [0, l]` (m) (docs/model.md §5), `[phi, phi', phi'']`, in the centred
/// symmetric form: odd `k`: `(−1)^((k−1)/2) cos(k pi x/l)`; even `k`:
/// `(−1)^(k/2) sin(k pi x/l)`, `x = s − l/2`.
pub fn phi_w(k: u32, inputs: &KernelInputs, s: f64) -> [f64; 3] {
    sine_mode_centred(k, inputs.span, s - 0.5 * inputs.span)
}

/// `sin(k pi s/l)` and its two derivatives at the centred coordinate `x = s − l/2` (m), written
/// as a cosine (odd `k`) or a sine (even `k`) of `k pi x/l` so that its parity is exact.
pub(super) fn sine_mode_centred(k: u32, l: f64, x: f64) -> [f64; 3] {
    let a = f64::from(k) * PI / l;
    let (sn, cs) = (a * x).sin_cos();
    if !k.is_multiple_of(2) {
        let sign = alternating((k - 1) / 2);
        [sign * cs, -sign * a * sn, -sign * a * a * cs]
    } else {
        let sign = alternating(k / 2);
        [sign * sn, sign * a * cs, -sign * a * a * sn]
    }
}
