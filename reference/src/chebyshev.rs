//! Chebyshev series on `[−1, 1]` and the operators of the ultraspherical spectral method
//! (Olver & Townsend, SIAM Review 55 (2013) 462–489): the numerical tools of the twist
//! boundary-value solve of docs/model.md §5. Collocation with differentiation matrices loses accuracy
//! like `N² eps` on the Neumann problem (1e-13 at `N = 32`, 7e-11 at `N = 512`, measured);
//! the ultraspherical discretisation is well conditioned, so its round-off stays near `eps`.
//!
//! A function is held as its coefficients `c_k` in `f(x) = Σ_{k=0}^{N} c_k T_k(x)`.

use std::f64::consts::PI;

/// The `N + 1` Chebyshev points `x_j = cos(j pi / N)`, `j = 0..=N` (so `x_0 = 1`), computed
/// as `sin(pi (N − 2j) / (2N))`, exactly antisymmetric about 0.
pub fn points(n: usize) -> Vec<f64> {
    let nf = n as f64;
    (0..=n)
        .map(|j| (PI * (nf - 2.0 * j as f64) / (2.0 * nf)).sin())
        .collect()
}

/// `cos(pi m / N)` for `m = 0..2N`, the table the discrete cosine transforms below index.
fn cosine_table(n: usize) -> Vec<f64> {
    (0..2 * n)
        .map(|m| (PI * m as f64 / n as f64).cos())
        .collect()
}

/// The Chebyshev coefficients `c_0..c_N` of the degree-`N` interpolant through the values
/// `f_j = f(x_j)` at [`points`] (a DCT-I, done directly in `O(N²)`).
pub fn coefficients_from_values(values: &[f64]) -> Vec<f64> {
    let n = values.len() - 1;
    let table = cosine_table(n);
    let half_at_ends = |j: usize| if j == 0 || j == n { 0.5 } else { 1.0 };
    (0..=n)
        .map(|k| {
            let sum: f64 = values
                .iter()
                .enumerate()
                .map(|(j, &f)| half_at_ends(j) * f * table[(k * j) % (2 * n)])
                .sum();
            half_at_ends(k) * 2.0 * sum / n as f64
        })
        .collect()
}

/// The values at [`points`] of the series with coefficients `c` (the inverse of
/// [`coefficients_from_values`]).
pub fn values_from_coefficients(c: &[f64]) -> Vec<f64> {
    let n = c.len() - 1;
    let table = cosine_table(n);
    (0..=n)
        .map(|j| {
            c.iter()
                .enumerate()
                .map(|(k, &ck)| ck * table[(k * j) % (2 * n)])
                .sum()
        })
        .collect()
}

/// `Σ c_k T_k(x)` by Clenshaw's recurrence (backward stable).
pub fn evaluate(c: &[f64], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = ck + 2.0 * x * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    c.first().copied().unwrap_or(0.0) + x * b1 - b2
}

/// The coefficients of the derivative `d/dx Σ c_k T_k` (one degree lower).
pub fn derivative(c: &[f64]) -> Vec<f64> {
    let n = c.len().saturating_sub(1);
    if n == 0 {
        return vec![0.0];
    }
    let mut d = vec![0.0; n + 1];
    for k in (1..=n).rev() {
        d[k - 1] = d.get(k + 1).copied().unwrap_or(0.0) + 2.0 * k as f64 * c[k];
    }
    d[0] *= 0.5;
    d.truncate(n);
    d
}

/// `∫_{−1}^{1} T_k dx`: `2 / (1 − k²)` for even `k`, 0 for odd `k`.
pub fn integral_of_t(k: usize) -> f64 {
    if k % 2 == 1 {
        0.0
    } else {
        2.0 / (1.0 - (k * k) as f64)
    }
}

/// `T_k'(x)` at `x = ±1`: `k²` at `+1`, `(−1)^{k+1} k²` at `−1`.
pub fn t_slope_at_end(k: usize, plus_one: bool) -> f64 {
    let k2 = (k * k) as f64;
    if plus_one || k % 2 == 1 { k2 } else { -k2 }
}

/// Applies `S_0` (Chebyshev `T` → `C^(1)` coefficients): `T_0 = C^(1)_0`, `T_1 = C^(1)_1/2`,
/// `T_k = (C^(1)_k − C^(1)_{k−2})/2`.
pub fn convert_t_to_c1(c: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; c.len()];
    for (k, &ck) in c.iter().enumerate() {
        out[k] += if k == 0 { ck } else { 0.5 * ck };
        if k >= 2 {
            out[k - 2] -= 0.5 * ck;
        }
    }
    out
}

/// Applies `S_1` (`C^(1)` → `C^(2)` coefficients): `C^(1)_k = (C^(2)_k − C^(2)_{k−2})/(k + 1)`.
pub fn convert_c1_to_c2(c: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; c.len()];
    for (k, &ck) in c.iter().enumerate() {
        let s = ck / (k as f64 + 1.0);
        out[k] += s;
        if k >= 2 {
            out[k - 2] -= s;
        }
    }
    out
}

/// Applies `D_2` (second derivative, `T` → `C^(2)` coefficients): `T_k'' = 2 k C^(2)_{k−2}`.
pub fn second_derivative_t_to_c2(c: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; c.len()];
    for (k, &ck) in c.iter().enumerate().skip(2) {
        out[k - 2] = 2.0 * k as f64 * ck;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the transforms: values → coefficients → values round-trips, and T_3 is found.
    #[test]
    fn transforms_round_trip() {
        let x = points(8);
        let v: Vec<f64> = x.iter().map(|t| 4.0 * t * t * t - 3.0 * t).collect();
        let c = coefficients_from_values(&v);
        for (k, ck) in c.iter().enumerate() {
            let expect = if k == 3 { 1.0 } else { 0.0 };
            assert!((ck - expect).abs() < 1e-15, "c_{k} = {ck}");
        }
        let back = values_from_coefficients(&c);
        for (a, b) in back.iter().zip(&v) {
            assert!((a - b).abs() < 1e-15);
        }
    }

    // Protects Clenshaw and the derivative recurrence on exp(2x).
    #[test]
    fn evaluates_and_differentiates() {
        let x = points(40);
        let c = coefficients_from_values(&x.iter().map(|t| (2.0 * t).exp()).collect::<Vec<_>>());
        let d = derivative(&c);
        for t in [-1.0, -0.3, 0.123, 1.0] {
            assert!((evaluate(&c, t) - (2.0 * t).exp()).abs() < 1e-13);
            // Relative to max |f'| = 2 e²: an interpolant's derivative loses ~N² eps at the ends.
            let exact = 2.0 * (2.0 * t).exp();
            let err = (evaluate(&d, t) - exact).abs() / (2.0 * 2f64.exp());
            assert!(err < 1e-12, "{err:e} at {t}");
        }
    }

    // Protects the ultraspherical operators: S1 S0 x³ and D2 x³ agree with C^(2) of 6x.
    #[test]
    fn ultraspherical_operators_agree() {
        // x³ = (3 T_1 + T_3)/4; its second derivative 6x = (3/2) C^(2)_1 (C^(2)_1 = 4x).
        let c = [0.0, 0.75, 0.0, 0.25, 0.0];
        let d2 = second_derivative_t_to_c2(&c);
        assert_eq!(d2, vec![0.0, 1.5, 0.0, 0.0, 0.0]);
        // S1 S0 x³ in the C^(2) basis (C^(2)_3 = 32x³ − 12x), checked by evaluation at x = 0.7.
        let s = convert_c1_to_c2(&convert_t_to_c1(&c));
        let t: f64 = 0.7;
        let c2 = [
            1.0,
            4.0 * t,
            12.0 * t * t - 2.0,
            32.0 * t.powi(3) - 12.0 * t,
            0.0,
        ];
        let val: f64 = s.iter().zip(&c2).map(|(a, b)| a * b).sum();
        assert!((val - t.powi(3)).abs() < 1e-15, "{val}");
    }
}
