//! Numerically stable special functions called by the generated kernels (docs/model.md §6, hazards).
//!
//! Hand-written and tested; no dependencies. Every closed-form integral of a generated kernel
//! goes through these functions, so the kernels never evaluate `sin(x)/x`, `(1 − cos x)/x` or
//! `(e^y − 1)/y` naively near their removable singularities. The central family is
//! `E_p(y) = ∫_0^1 t^p e^{y t} dt` (docs/generator.md, *Stability*), entire in
//! `y`, evaluated at complex `y` with `Re y ≤ 0` by the kernels (bounded by `1/(p + 1)` there).
//!
//! No fast-math: each branch is a plain sequence of IEEE operations.

/// A complex number `re + i im` (dimensionless), the argument and value of [`ep`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct C64 {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl C64 {
    /// `re + i im`.
    pub const fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }

    /// Modulus `|z|`.
    pub fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }

    /// `|re| + |im|`, within a factor `√2` of the modulus (cheap convergence tests).
    fn l1_norm(self) -> f64 {
        self.re.abs() + self.im.abs()
    }

    fn add(self, o: C64) -> C64 {
        C64::new(self.re + o.re, self.im + o.im)
    }

    fn sub(self, o: C64) -> C64 {
        C64::new(self.re - o.re, self.im - o.im)
    }

    fn mul(self, o: C64) -> C64 {
        C64::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }

    fn scale(self, a: f64) -> C64 {
        C64::new(self.re * a, self.im * a)
    }

    /// `self / o` by Smith's algorithm (no overflow of `|o|²`).
    fn div(self, o: C64) -> C64 {
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            C64::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            C64::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }

    /// `1 / self` with one division, `conj(z) / |z|²`, when `|z|²` is comfortably inside the
    /// normal range (always, for the kernels' arguments); else by Smith's algorithm.
    fn recip(self) -> C64 {
        let d = self.re * self.re + self.im * self.im;
        if d > 1e-290 && d < 1e290 {
            let inv = 1.0 / d;
            C64::new(self.re * inv, -self.im * inv)
        } else {
            C64::new(1.0, 0.0).div(self)
        }
    }

    /// `e^z`.
    pub fn exp(self) -> C64 {
        let m = self.re.exp();
        C64::new(m * self.im.cos(), m * self.im.sin())
    }

    /// `e^z − 1` without cancellation for small `|z|`:
    /// `Re = expm1(a) cos b − 2 sin²(b/2)`, `Im = e^a sin b`.
    pub fn exp_m1(self) -> C64 {
        let half = (0.5 * self.im).sin();
        C64::new(
            self.re.exp_m1() * self.im.cos() - 2.0 * half * half,
            self.re.exp() * self.im.sin(),
        )
    }
}

/// `e^x` and `e^x − 1` of one real `x`, both to full relative accuracy, from one libm call
/// (the reduced kernels' only exponential; see [`exp_pair`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExpPair {
    /// `e^x`.
    pub exp: f64,
    /// `e^x − 1`.
    pub exp_m1: f64,
}

/// Below this `|x|` the value `e^x − 1` lies in `(−1/2, 1)`, so `1 + expm1(x)` has no
/// cancellation; above it `e^x − 1` from `e^x` has none (`ln 2`).
const EXP_PAIR_SWITCH: f64 = core::f64::consts::LN_2;

/// `e^x` and `e^x − 1` with one libm call: `expm1(x)` (and `1 + expm1(x)`) for
/// `|x| < ln 2`, else `exp(x)` (and `exp(x) − 1`). Both results keep full relative accuracy
/// on each side of the switch, since `e^x − 1 ∈ (−1/2, 1)` inside and `|e^x − 1| ≥ 1/2`
/// outside.
pub fn exp_pair(x: f64) -> ExpPair {
    if x.abs() < EXP_PAIR_SWITCH {
        let exp_m1 = x.exp_m1();
        ExpPair {
            exp: 1.0 + exp_m1,
            exp_m1,
        }
    } else {
        let exp = x.exp();
        ExpPair {
            exp,
            exp_m1: exp - 1.0,
        }
    }
}

/// Terms of the Taylor series of `sinc` used below `|x| = 1/2`: `(−1)^n / (2n + 1)!`.
const SINC_SERIES: [f64; 10] = {
    let mut c = [0.0; 10];
    let mut factorial = 1.0;
    let mut n = 0;
    while n < 10 {
        if n > 0 {
            factorial *= (2 * n) as f64 * (2 * n + 1) as f64;
        }
        c[n] = if n % 2 == 0 { 1.0 } else { -1.0 } / factorial;
        n += 1;
    }
    c
};

/// `sin(x)/x` from `x` and an already computed `sin x` (no libm call): the Taylor series
/// (Horner, 10 terms, the last below 1e-23) for `|x| < 1/2`, where `sin_x / x` would carry
/// the rounding of `x` itself, else `sin_x / x`. Equal to 1 at `x = 0` (docs/model.md §6 hazard).
pub fn sinc_from(x: f64, sin_x: f64) -> f64 {
    if x.abs() < 0.5 {
        let x2 = x * x;
        SINC_SERIES.iter().rev().fold(0.0, |acc, &c| acc * x2 + c)
    } else {
        sin_x / x
    }
}

/// `sin(x)/x`, equal to 1 at `x = 0` (docs/model.md §6 hazard `sin(x)/x → 1`); [`sinc_from`] with
/// `sin x` from libm.
pub fn sinc(x: f64) -> f64 {
    sinc_from(x, x.sin())
}

/// `sinh(x)/x`, equal to 1 at `x = 0`; Taylor series for `|x| < 0.5`.
pub fn sinhc(x: f64) -> f64 {
    if x.abs() < 0.5 {
        let x2 = x * x;
        let mut term = 1.0;
        let mut sum = 1.0;
        for n in 1..10 {
            term *= x2 / ((2 * n) as f64 * (2 * n + 1) as f64);
            sum += term;
        }
        sum
    } else {
        x.sinh() / x
    }
}

/// `(1 − cos x)/x` from `x` and an already computed `sin(x/2)` (no libm call), as
/// `(x/2) sinc²(x/2)`, which has no cancellation anywhere; 0 at `x = 0` (docs/model.md §6 hazard).
pub fn one_minus_cos_from(x: f64, sin_half: f64) -> f64 {
    let s = sinc_from(0.5 * x, sin_half);
    0.5 * x * s * s
}

/// `(1 − cos x)/x`, equal to 0 at `x = 0` (docs/model.md §6 hazard); [`one_minus_cos_from`] with
/// `sin(x/2)` from libm.
pub fn one_minus_cos_over(x: f64) -> f64 {
    one_minus_cos_from(x, (0.5 * x).sin())
}

/// `(cosh x − 1)/x²`, equal to 1/2 at `x = 0` (docs/model.md §6 hazard), computed as
/// `½ sinhc²(x/2)`.
pub fn cosh_minus_one_over_sq(x: f64) -> f64 {
    let s = sinhc(0.5 * x);
    0.5 * s * s
}

/// `expm1(x)/x = (e^x − 1)/x`, equal to 1 at `x = 0` (SciPy's `exprel`).
pub fn expm1_over(x: f64) -> f64 {
    if x == 0.0 { 1.0 } else { x.exp_m1() / x }
}

/// Largest `p` accepted by [`ep`] and [`ep_real`].
pub const MAX_EP_ORDER: u32 = 16;

/// `r_p = (p!/8)^{1/p}` for `p = 1..=MAX_EP_ORDER` (`r_0` unused): [`ep_from`] sums the
/// end-point series for `|y| ≤ r_p` and takes the upward recurrence beyond, where its error
/// growth `p!/|y|^p` stays below 8 (a few ulp), and the series' terms shrink by at least half
/// each step below.
const SERIES_RADIUS: [f64; MAX_EP_ORDER as usize + 1] = [
    0.0, 0.125, 0.5, 0.90856, 1.316074, 1.718772, 2.116933, 2.511342, 2.902711, 3.291608, 3.678471,
    4.063639, 4.447377, 4.829895, 5.211363, 5.591916, 5.971667,
];

/// Most terms of the end-point series of [`ep`].
const SERIES_TERMS: usize = 60;

/// `1/k` for `k < SERIES_TERMS + MAX_EP_ORDER + 2`, so the series multiplies instead of
/// dividing in its loop-carried chain.
const RECIPROCALS: [f64; SERIES_TERMS + MAX_EP_ORDER as usize + 2] = {
    let mut r = [0.0; SERIES_TERMS + MAX_EP_ORDER as usize + 2];
    let mut k = 1;
    while k < r.len() {
        r[k] = 1.0 / k as f64;
        k += 1;
    }
    r
};

/// `e^z` and `e^z − 1` of `z = a + i b` from `e^a`, `e^a − 1`, `sin(b/2)`, `cos(b/2)`
/// (no libm call): `e^z = e^a (cos b + i sin b)` with `cos b = 1 − 2 sin²(b/2)`,
/// `sin b = 2 sin(b/2) cos(b/2)`, and `e^z − 1 = (e^a − 1) cos b − 2 sin²(b/2) + i e^a sin b`,
/// without cancellation for small `|z|`.
fn complex_exp_parts(ea: f64, ea_m1: f64, sin_half: f64, cos_half: f64) -> (C64, C64) {
    let versine = 2.0 * sin_half * sin_half;
    let cos_b = 1.0 - versine;
    let sin_b = 2.0 * sin_half * cos_half;
    (
        C64::new(ea * cos_b, ea * sin_b),
        C64::new(ea_m1 * cos_b - versine, ea * sin_b),
    )
}

/// `E_p(y) = ∫_0^1 t^p e^{y t} dt` for complex `y = re + i im` (docs/generator.md, *Stability*): the closed form
/// of every generated integral of `x^p e^{z x}` over the span, from `e^{re}`, `e^{re} − 1`,
/// `sin(im/2)` and `cos(im/2)` computed by the caller (no libm call).
///
/// Branches: `E_0 = (e^y − 1)/y` (1 at `y = 0`) directly for `p = 0`; for `p ≥ 1` and
/// `|y| ≤ r_p = (p!/8)^{1/p}` (0.125 for `p = 1`, 0.5 for `p = 2`) the end-point series
/// `e^y Σ_n (−y)^n p!/(p + n + 1)!` (terms shrink by at least half each step); otherwise the
/// upward recurrence `E_k = (e^y − k E_{k−1})/y`, whose error growth `Π k/|y| ≤ p!/|y|^p`
/// stays below 8 there. `p` above [`MAX_EP_ORDER`] is clamped to it (the generator never
/// emits such orders).
pub fn ep_from(p: u32, re: f64, im: f64, ea: f64, ea_m1: f64, sin_half: f64, cos_half: f64) -> C64 {
    let p = p.min(MAX_EP_ORDER);
    let y = C64::new(re, im);
    let (ey, ey_m1) = complex_exp_parts(ea, ea_m1, sin_half, cos_half);
    if p == 0 {
        return if re == 0.0 && im == 0.0 {
            C64::new(1.0, 0.0)
        } else {
            ey_m1.mul(y.recip())
        };
    }
    let radius = SERIES_RADIUS[p as usize];
    if re * re + im * im <= radius * radius {
        return ey.mul(endpoint_series_sum(p, y));
    }
    let inv_y = y.recip();
    let mut e = ey_m1.mul(inv_y);
    for k in 1..=p {
        e = ey.sub(e.scale(k as f64)).mul(inv_y);
    }
    e
}

/// `Σ_n (−y)^n p!/(p + n + 1)!`, the series of [`ep_from`] for `|y| ≤ (p + 1)/2` (before the
/// factor `e^y`); stops when a term is below 1e-18 of the sum (in the 1-norm, within `√2` of
/// the modulus).
fn endpoint_series_sum(p: u32, y: C64) -> C64 {
    let minus_y = y.scale(-1.0);
    let mut term = C64::new(RECIPROCALS[p as usize + 1], 0.0);
    let mut sum = term;
    for n in 1..SERIES_TERMS {
        term = term.mul(minus_y).scale(RECIPROCALS[p as usize + n + 1]);
        sum = sum.add(term);
        if term.l1_norm() <= 1e-18 * sum.l1_norm() {
            break;
        }
    }
    sum
}

/// Below this `|y|`, [`ep1_imag_from`] sums its series: above it the closed forms lose at
/// most a few ulp to the cancellation `sin y − y cos y ≈ y³/3`.
const EP1_IMAG_SERIES_BELOW: f64 = 1.0;

/// `E_1(i y) = ∫_0^1 t e^{i y t} dt` for real `y` (real part `∫ t cos(y t)`, imaginary part
/// `∫ t sin(y t)`, the first moments the derivatives of `sinc` need) from `sin y` and `cos y`
/// computed by the caller (no libm call): `(y sin y + cos y − 1)/y²` and
/// `(sin y − y cos y)/y²` for `|y| ≥ 1`, their Taylor series below (equal to `1/2` and `0` at
/// `y = 0`).
pub fn ep1_imag_from(y: f64, sin_y: f64, cos_y: f64) -> C64 {
    if y.abs() < EP1_IMAG_SERIES_BELOW {
        // Σ_k (−1)^k y^{2k} / ((2k)! (2k + 2)) and Σ_k (−1)^k y^{2k+1} / ((2k + 1)! (2k + 3)):
        // terms fall by y²/((2k+1)(2k+2)) at least; 12 terms leave less than 1e-20.
        let y2 = y * y;
        let (mut re, mut im) = (0.0, 0.0);
        let (mut even, mut odd) = (1.0, y); // y^{2k}/(2k)!, y^{2k+1}/(2k+1)!
        for k in 0..12 {
            let n = 2.0 * k as f64;
            re += even / (n + 2.0);
            im += odd / (n + 3.0);
            even *= -y2 / ((n + 1.0) * (n + 2.0));
            odd *= -y2 / ((n + 2.0) * (n + 3.0));
        }
        return C64::new(re, im);
    }
    let inv_y2 = 1.0 / (y * y);
    C64::new(
        (y * sin_y + cos_y - 1.0) * inv_y2,
        (sin_y - y * cos_y) * inv_y2,
    )
}

/// `E_p(y)` for complex `y` ([`ep_from`] with `e^{Re y}`, `e^{Re y} − 1`, `sin(Im y/2)`,
/// `cos(Im y/2)` from libm).
pub fn ep(p: u32, y: C64) -> C64 {
    let half = 0.5 * y.im;
    ep_from(
        p,
        y.re,
        y.im,
        y.re.exp(),
        y.re.exp_m1(),
        half.sin(),
        half.cos(),
    )
}

/// `E_p(y)` for real `y` from `e^y` and `e^y − 1` computed by the caller (no libm call): the
/// closed form of `∫ x^p e^{a x}` without oscillation; branches as [`ep_from`].
pub fn ep_real_from(p: u32, y: f64, ey: f64, ey_m1: f64) -> f64 {
    let p = p.min(MAX_EP_ORDER);
    if p == 0 {
        return if y == 0.0 { 1.0 } else { ey_m1 / y };
    }
    if y.abs() <= SERIES_RADIUS[p as usize] {
        return ey * endpoint_series_sum(p, C64::new(y, 0.0)).re;
    }
    let inv_y = 1.0 / y;
    let mut e = ey_m1 * inv_y;
    for k in 1..=p {
        e = (ey - k as f64 * e) * inv_y;
    }
    e
}

/// `E_p(y)` for real `y` ([`ep_real_from`] with `e^y`, `e^y − 1` from libm).
pub fn ep_real(p: u32, y: f64) -> f64 {
    ep_real_from(p, y, y.exp(), y.exp_m1())
}

/// `∫_0^1 t^p cos(y t) dt = Re E_p(i y)`; [`sinc`] for `p = 0`.
pub fn cos_moment(p: u32, y: f64) -> f64 {
    if p == 0 {
        sinc(y)
    } else {
        ep(p, C64::new(0.0, y)).re
    }
}

/// `∫_0^1 t^p sin(y t) dt = Im E_p(i y)`; [`one_minus_cos_over`] for `p = 0`.
pub fn sin_moment(p: u32, y: f64) -> f64 {
    if p == 0 {
        one_minus_cos_over(y)
    } else {
        ep(p, C64::new(0.0, y)).im
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n`-point Gauss–Legendre nodes and weights on [−1, 1], by Newton's method on `P_n`.
    fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
        (0..n)
            .map(|i| {
                let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
                loop {
                    let (mut p0, mut p1) = (1.0, x);
                    for k in 2..=n {
                        let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                        p0 = p1;
                        p1 = p2;
                    }
                    let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                    let dx = p1 / dp;
                    x -= dx;
                    if dx.abs() < 1e-15 {
                        return (x, 2.0 / ((1.0 - x * x) * dp * dp));
                    }
                }
            })
            .collect()
    }

    /// Composite Gauss–Legendre quadrature of `f` over [0, 1] with `panels` panels.
    fn quad(panels: usize, f: impl Fn(f64) -> C64) -> C64 {
        let mut sum = C64::default();
        let h = 1.0 / panels as f64;
        let rule = gauss_legendre(20);
        for i in 0..panels {
            let mid = (i as f64 + 0.5) * h;
            for &(x, w) in &rule {
                sum = sum.add(f(mid + 0.5 * h * x).scale(0.5 * h * w));
            }
        }
        sum
    }

    fn ep_by_quadrature(p: u32, y: C64) -> C64 {
        quad(64, |t| y.scale(t).exp().scale(t.powi(p as i32)))
    }

    fn rel(a: C64, b: C64) -> f64 {
        a.sub(b).abs() / b.abs().max(1e-300)
    }

    /// Error of `E_p(y)` relative to `∫_0^1 t^p |e^{y t}| dt = E_p(Re y)`, the size of the
    /// integrand: the condition of the integral, which is what quadrature can resolve.
    fn err_to_size(p: u32, a: C64, b: C64, y: C64) -> f64 {
        a.sub(b).abs() / ep_real(p, y.re)
    }

    const ARGS: [f64; 12] = [
        0.0, 1e-8, 1e-4, 0.13, 0.3, 0.52, 0.92, 1.0, 3.0, 10.0, 40.0, 64.0,
    ];

    // Protects E_p against quadrature on a grid of moduli (0 to 64) and directions (Re y ≤ 0
    // and beyond), for every order the generator can emit.
    #[test]
    fn ep_matches_quadrature() {
        let mut worst: f64 = 0.0;
        for p in 0..=6 {
            for &r in &ARGS {
                for angle in [0.0, 0.5, 1.3, 1.57, 2.2, 3.1, -2.0] {
                    let y = C64::new(-r * f64::cos(angle), r * f64::sin(angle));
                    if y.re > 12.0 {
                        continue;
                    }
                    let e = err_to_size(p, ep(p, y), ep_by_quadrature(p, y), y);
                    worst = worst.max(e);
                    assert!(e < 1e-14, "p = {p}, y = {y:?}: error {e:e} of the size");
                }
            }
        }
        println!("worst error of ep against quadrature, relative to the integrand size: {worst:e}");
    }

    // Protects the first moments of a purely imaginary argument: against quadrature on both
    // sides of their switch to the series, at 0, and for large arguments.
    #[test]
    fn ep1_imag_matches_quadrature() {
        let mut worst: f64 = 0.0;
        for y in [
            0.0, 1e-9, 1e-3, 0.3, 0.999, 1.0, 1.001, 2.5, 7.0, 31.0, 64.0, -0.7, -3.0,
        ] {
            let got = ep1_imag_from(y, f64::sin(y), f64::cos(y));
            let want = ep_by_quadrature(1, C64::new(0.0, y));
            let e = got.sub(want).abs() / 0.5;
            worst = worst.max(e);
            assert!(e < 4e-16 * 8.0, "y = {y}: {got:?} vs {want:?}, error {e:e}");
        }
        println!("worst error of ep1_imag_from against quadrature: {worst:e}");
    }

    // Protects the switch between the series and the recurrence: both sides agree at the
    // switching radius, where the recurrence's error growth is largest.
    #[test]
    fn ep_branches_agree_at_the_switch() {
        for p in 1..=6 {
            let r = SERIES_RADIUS[p as usize];
            for angle in [0.0, 1.0, 1.57, 2.5, 3.1] {
                let y = C64::new(-r * f64::cos(angle), r * f64::sin(angle));
                let series = y.exp().mul(endpoint_series_sum(p, y));
                let ey = y.exp();
                let mut rec = y.exp_m1().div(y);
                for k in 1..=p {
                    rec = ey.sub(rec.scale(k as f64)).div(y);
                }
                let e = rel(series, rec);
                assert!(e < 1e-13, "p = {p}, y = {y:?}: branches differ by {e:e}");
            }
        }
    }

    // Protects the real variant against the complex one (same function on the real axis).
    #[test]
    fn ep_real_matches_complex() {
        for p in 0..=6 {
            for &r in &ARGS {
                for y in [r, -r] {
                    let a = ep_real(p, y);
                    let b = ep(p, C64::new(y, 0.0)).re;
                    assert!(
                        (a - b).abs() <= 1e-14 * b.abs(),
                        "p = {p}, y = {y}: {a} vs {b}"
                    );
                }
            }
        }
    }

    // Protects the exact limits at the removable singularities.
    #[test]
    fn limits_at_zero_are_exact() {
        assert_eq!(sinc(0.0), 1.0);
        assert_eq!(sinhc(0.0), 1.0);
        assert_eq!(one_minus_cos_over(0.0), 0.0);
        assert_eq!(cosh_minus_one_over_sq(0.0), 0.5);
        assert_eq!(expm1_over(0.0), 1.0);
        assert_eq!(ep(0, C64::new(0.0, 0.0)), C64::new(1.0, 0.0));
        assert_eq!(ep_real(3, 0.0), 0.25);
    }

    // Protects sinc, (1 − cos x)/x, (cosh x − 1)/x² and expm1(x)/x at and beside their
    // singular point against independent forms (quadrature of their integral representations).
    #[test]
    fn elementary_functions_match_integral_forms() {
        for &x in &ARGS {
            for x in [x, -x] {
                // sinc(x) = ∫_0^1 cos(x t) dt; (1 − cos x)/x = ∫_0^1 sin(x t) dt.
                let c = quad(64, |t| C64::new((x * t).cos(), (x * t).sin()));
                assert!((sinc(x) - c.re).abs() < 1e-14, "sinc({x})");
                assert!(
                    (one_minus_cos_over(x) - c.im).abs() < 1e-14,
                    "(1-cos)/x at {x}"
                );
                if x.abs() <= 40.0 {
                    // (cosh x − 1)/x² = ∫_0^1 (1 − t) cosh(x t) dt; expm1(x)/x = ∫_0^1 e^{x t} dt.
                    let ch = quad(64, |t| C64::new((1.0 - t) * (x * t).cosh(), 0.0)).re;
                    let c2 = cosh_minus_one_over_sq(x);
                    assert!(
                        (c2 - ch).abs() <= 1e-14 * ch,
                        "(cosh-1)/x² at {x}: {c2} vs {ch}"
                    );
                    let ex = quad(64, |t| C64::new((x * t).exp(), 0.0)).re;
                    let e2 = expm1_over(x);
                    assert!(
                        (e2 - ex).abs() <= 1e-14 * ex,
                        "expm1/x at {x}: {e2} vs {ex}"
                    );
                }
            }
        }
    }

    // Protects the moments of cos and sin (the trig-only closed forms) against quadrature.
    #[test]
    fn trig_moments_match_quadrature() {
        for p in 0..=4 {
            for &y in &ARGS {
                let q = quad(64, |t| {
                    C64::new(
                        t.powi(p as i32) * (y * t).cos(),
                        t.powi(p as i32) * (y * t).sin(),
                    )
                });
                assert!(
                    (cos_moment(p, y) - q.re).abs() < 1e-14,
                    "cos moment {p} {y}"
                );
                assert!(
                    (sin_moment(p, y) - q.im).abs() < 1e-14,
                    "sin moment {p} {y}"
                );
            }
        }
    }

    // Protects exp_pair: both values keep full relative accuracy on both sides of its switch
    // at ln 2, for tiny, moderate and large arguments of either sign.
    #[test]
    fn exp_pair_is_accurate_on_both_branches() {
        let mut xs = vec![0.0, 1e-300, -1e-300, 1e-12, -1e-12, 700.0, -700.0];
        for i in 0..=400 {
            let x = -20.0 + 0.1 * i as f64;
            xs.extend([x, EXP_PAIR_SWITCH * (1.0 + 1e-9 * (i as f64 - 200.0))]);
        }
        for x in xs {
            for x in [x, -x] {
                let pair = exp_pair(x);
                let (e, m) = (x.exp(), x.exp_m1());
                assert!(
                    (pair.exp - e).abs() <= 4e-16 * e,
                    "exp at {x}: {} vs {e}",
                    pair.exp
                );
                assert!(
                    (pair.exp_m1 - m).abs() <= 4e-16 * m.abs(),
                    "exp_m1 at {x}: {} vs {m}",
                    pair.exp_m1
                );
            }
        }
    }

    // Protects the series constants of sinc: they reproduce sin(x)/x just inside the switch.
    #[test]
    fn sinc_series_matches_the_quotient_inside_the_switch() {
        for x in [0.1, 0.3, 0.49, -0.45] {
            let quotient = f64::sin(x) / x;
            assert!((sinc(x) - quotient).abs() <= 2e-16, "sinc({x})");
        }
    }

    // Protects the one-division reciprocal and its fallback at the ends of the range.
    #[test]
    fn complex_reciprocal_on_and_off_the_fast_path() {
        for z in [
            C64::new(-0.33, 3.6),
            C64::new(-60.0, 0.0),
            C64::new(1e-8, -1e-8),
            C64::new(1e-200, 3e-200),
            C64::new(-2e200, 1e200),
        ] {
            let one = z.mul(z.recip());
            assert!(
                (one.re - 1.0).abs() < 4e-16 && one.im.abs() < 4e-16,
                "z = {z:?}: z / z = {one:?}"
            );
        }
    }

    // Protects the cancellation-free expm1: tiny arguments keep full relative accuracy.
    #[test]
    fn complex_expm1_is_accurate_for_tiny_arguments() {
        let z = C64::new(1e-10, 2e-10);
        let e = z.exp_m1();
        // e^z − 1 = z + z²/2 + …: relative 1e-10 from z itself.
        assert!((e.re - (1e-10 + (1e-20 - 4e-20) / 2.0)).abs() < 1e-25);
        assert!((e.im - (2e-10 + 2e-20)).abs() < 1e-25);
    }
}
