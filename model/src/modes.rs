//! Critical mode shapes along the span (docs/model.md §7): the Galerkin eigenvector `q` turned into
//! `v(s)`, `w(s)` and the slave twist `theta(s)` with the trial functions of docs/model.md §5.

use crate::trial::{ClosedFormTwist, TrialError, TrialSet, phi_v, phi_w};
use gallop_kernels::KernelInputs;
use nalgebra::Complex;

/// A complex mode shape sampled along the span.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    /// Abscissae `s` (m), from 0 to `l`.
    pub s: Vec<f64>,
    /// In-plane displacement `v(s)` (normalised).
    pub v: Vec<Complex<f64>>,
    /// Out-of-plane displacement `w(s)` (normalised).
    pub w: Vec<Complex<f64>>,
    /// Twist `theta(s)` (normalised, same factor as `v` and `w`).
    pub theta: Vec<Complex<f64>>,
}

/// The shape of the Galerkin vector `q` (matrix order of `trial`) at `points ≥ 2` abscissae,
/// scaled by one complex factor so that the largest modulus among all samples of `v`, `w` and
/// `theta` is `1 + 0i` (docs/model.md §7). `v`, `w` are in metres per unit amplitude and `theta` in
/// radians, so with symmetric modes (`theta/w = O(1/delta)`) the twist usually sets the scale.
pub fn mode_shape(
    trial: &TrialSet,
    inputs: &KernelInputs,
    q: &[Complex<f64>],
    points: usize,
) -> Result<ModeShape, TrialError> {
    let m = trial.in_plane.len();
    let twists = trial
        .out_of_plane
        .iter()
        .map(|&k| ClosedFormTwist::new(k, inputs))
        .collect::<Result<Vec<_>, _>>()?;
    let points = points.max(2);
    let l = inputs.span;
    let s: Vec<f64> = (0..points)
        .map(|i| l * i as f64 / (points - 1) as f64)
        .collect();
    let zero = Complex::new(0.0, 0.0);
    let mut v = vec![zero; points];
    let mut w = vec![zero; points];
    let mut theta = vec![zero; points];
    for (i, &si) in s.iter().enumerate() {
        for (j, &p) in trial.in_plane.iter().enumerate() {
            v[i] += q[j] * phi_v(p, inputs, si)[0];
        }
        for (j, (&k, twist)) in trial.out_of_plane.iter().zip(&twists).enumerate() {
            w[i] += q[m + j] * phi_w(k, inputs, si)[0];
            theta[i] += q[m + j] * twist.eval(si)[0];
        }
    }
    let largest = v
        .iter()
        .chain(&w)
        .chain(&theta)
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()));
    if let Some(scale) = largest.filter(|z| z.norm() > 0.0) {
        for z in v.iter_mut().chain(w.iter_mut()).chain(theta.iter_mut()) {
            *z /= scale;
        }
    }
    Ok(ModeShape { s, v, w, theta })
}
