//! Test helpers: an independent numeric evaluation of SPEC §5–6 (trial functions written
//! directly in `s`, the twist in SPEC's stable exponential form, composite Gauss–Legendre
//! quadrature), seeded sampling of the SPEC §9 box, and the Irvine roots by bisection.
//! Shares inputs with the generated kernels, never formulas.

#![allow(dead_code)]

use gallop_generated::{AeroCoefficients, KernelEntry, KernelInputs, MAX_SYM_INDEX};

/// `n`-point Gauss–Legendre rule on [−1, 1] by Newton's method on `P_n`.
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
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

/// Nodes and weights of a composite rule on [0, l]: `panels` panels of 12 points, graded
/// towards both ends (where the twist's exponentials live).
pub fn span_rule(l: f64, panels: usize) -> Vec<(f64, f64)> {
    let rule = gauss_legendre(12);
    // break points: a smooth map t -> s concentrating near the ends
    let map = |t: f64| {
        l * (t - (2.0 * std::f64::consts::PI * t).sin() / (2.0 * std::f64::consts::PI) * 0.9)
    };
    let mut out = Vec::new();
    for i in 0..panels {
        let (a, b) = (
            map(i as f64 / panels as f64),
            map((i + 1) as f64 / panels as f64),
        );
        for &(x, w) in &rule {
            out.push((0.5 * (a + b) + 0.5 * (b - a) * x, 0.5 * (b - a) * w));
        }
    }
    out
}

/// The Irvine root `b_j` (SPEC §5): `x = b/2` solves `sin x − cos x (x − 4x³/λ²) = 0` in
/// `((2j−1)pi/2, (2j+1)pi/2)`, by bisection to the last bit.
pub fn irvine_root(j: usize, lambda2: f64) -> f64 {
    let f = |x: f64| x.sin() - x.cos() * (x - 4.0 * x * x * x / lambda2);
    let pi = std::f64::consts::PI;
    let (mut lo, mut hi) = ((2 * j - 1) as f64 * pi / 2.0, (2 * j + 1) as f64 * pi / 2.0);
    let flo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) > 0.0) == (flo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo + hi // b = 2x, x at the middle of the final bracket
}

/// A trial function's values at `s`: `(phi, phi', theta)`.
pub fn trial_values(name: &str, inputs: &KernelInputs, s: f64) -> (f64, f64, f64) {
    let l = inputs.span;
    let pi = std::f64::consts::PI;
    if let Some(j) = name.strip_prefix("sym") {
        let j: usize = j.parse().expect("index");
        let b = inputs.sym_roots[j - 1];
        let arg = b * (s / l - 0.5);
        return (arg.cos() - (b / 2.0).cos(), -(b / l) * arg.sin(), 0.0);
    }
    if let Some(j) = name.strip_prefix("anti") {
        let j: f64 = j.parse().expect("index");
        let a = 2.0 * j * pi / l;
        return ((a * s).sin(), a * (a * s).cos(), 0.0);
    }
    let k: i32 = name
        .strip_prefix('w')
        .and_then(|k| k.parse().ok())
        .expect("w<k>");
    let a = k as f64 * pi / l;
    let r = inputs.ei / inputs.gj;
    let kappa = inputs.kappa;
    let q = kappa * r.sqrt();
    let p = -(1.0 + r) * kappa * a * a / (a * a + q * q);
    let g = a * r.sqrt() * (kappa * kappa - a * a) / (a * a + q * q);
    let (c1, c2) = if k % 2 == 1 {
        let c = -g / (-q * l).exp_m1();
        (c, c)
    } else {
        let c = g / (1.0 + (-q * l).exp());
        (c, -c)
    };
    let theta = p * (a * s).sin() + c1 * (-q * s).exp() + c2 * (-q * (l - s)).exp();
    ((a * s).sin(), a * (a * s).cos(), theta)
}

/// `M, C, K, H` (row-major) of SPEC §6 by quadrature.
pub fn quadrature_matrices(entry: &KernelEntry, inputs: &KernelInputs) -> [Vec<f64>; 4] {
    let names: Vec<String> = entry
        .in_plane
        .iter()
        .map(|s| s.to_string())
        .chain(entry.out_of_plane.iter().map(|k| format!("w{k}")))
        .collect();
    let n = names.len();
    let mi = entry.in_plane.len();
    let rule = span_rule(inputs.span, 600);
    let values: Vec<Vec<(f64, f64, f64)>> = names
        .iter()
        .map(|f| {
            rule.iter()
                .map(|&(s, _)| trial_values(f, inputs, s))
                .collect()
        })
        .collect();
    let int = |f: &dyn Fn(usize) -> f64| {
        rule.iter()
            .enumerate()
            .map(|(q, &(_, w))| w * f(q))
            .sum::<f64>()
    };
    let mut m = vec![0.0; n * n];
    let mut c = vec![0.0; n * n];
    let mut k = vec![0.0; n * n];
    let mut h = vec![0.0; n * n];
    let AeroCoefficients {
        c2th,
        c2v,
        c2w,
        c3th,
        c3v,
        c3w,
    } = inputs.aero;
    let mean: Vec<f64> = (0..n).map(|i| int(&|q| values[i][q].0)).collect();
    for i in 0..n {
        for j in 0..n {
            let pp = int(&|q| values[i][q].0 * values[j][q].0);
            let dd = int(&|q| values[i][q].1 * values[j][q].1);
            let pt = int(&|q| values[i][q].0 * values[j][q].2);
            let at = i * n + j;
            match (i < mi, j < mi) {
                (true, true) => {
                    m[at] = inputs.mass * pp;
                    k[at] = inputs.tension * dd
                        + inputs.ea * inputs.kappa.powi(2) / inputs.span * mean[i] * mean[j];
                    c[at] = -c2v * pp;
                }
                (true, false) => {
                    c[at] = -c2w * pp;
                    h[at] = -c2th * pt;
                }
                (false, true) => c[at] = -c3v * pp,
                (false, false) => {
                    m[at] = inputs.mass * pp;
                    k[at] = inputs.tension * dd;
                    c[at] = -c3w * pp;
                    h[at] = -c3th * pt;
                }
            }
        }
    }
    for i in 0..n {
        c[i * n + i] += 2.0 * inputs.damping * (m[i * n + i] * k[i * n + i]).sqrt();
    }
    [m, c, k, h]
}

/// Runs a catalogue kernel through its type-erased entry point.
pub fn kernel_matrices(entry: &KernelEntry, inputs: &KernelInputs) -> [Vec<f64>; 4] {
    let n = entry.dim();
    let mut out: [Vec<f64>; 4] = std::array::from_fn(|_| vec![f64::NAN; n * n]);
    let [m, c, k, h] = &mut out;
    entry
        .assemble_row_major(inputs, m, c, k, h)
        .expect("slices of N² entries");
    out
}

/// Largest `|a − b|` over a matrix relative to its largest `|b|` (the criterion of SPEC §9).
/// Any non-finite value counts as an infinite error.
pub fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    if a.iter().chain(b).any(|x| !x.is_finite()) {
        return f64::INFINITY;
    }
    let scale = b.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
    let err = a
        .iter()
        .zip(b)
        .fold(0.0_f64, |e, (x, y)| e.max((x - y).abs()));
    if scale == 0.0 { err } else { err / scale }
}

/// A seeded SplitMix64 generator (no dependency).
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Log-uniform in [lo, hi).
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
    }
}

/// Kernel inputs of a cable at no-wind-like state `(l, d0, m, EA, EI, GJ)` with the given
/// aerodynamic coefficients: `T = m g l²/(8 d0)`, `kappa = 8 d0/l²`, roots for `lambda²`.
pub fn cable_inputs(
    l: f64,
    d0: f64,
    mass: f64,
    ea: f64,
    ei: f64,
    gj: f64,
    aero: AeroCoefficients,
) -> KernelInputs {
    let tension = mass * 9.81 * l * l / (8.0 * d0);
    let kappa = 8.0 * d0 / (l * l);
    let lambda2 = ea * (kappa * l).powi(2) / tension;
    let mut sym_roots = [0.0; MAX_SYM_INDEX];
    for (j, b) in sym_roots.iter_mut().enumerate() {
        *b = irvine_root(j + 1, lambda2);
    }
    KernelInputs {
        span: l,
        mass,
        tension,
        ea,
        ei,
        gj,
        kappa,
        damping: 0.0044,
        aero,
        sym_roots,
    }
}

/// A random point of the SPEC §9 box (aerodynamic coefficients of the size `½ rho U² D`
/// gives for `U ≤ 40`, `D ≤ 0.05`).
pub fn random_inputs(rng: &mut Rng) -> KernelInputs {
    let l = rng.log_range(50.0, 1000.0);
    let d0 = l * rng.range(0.005, 0.08);
    let mut coefficient = |scale: f64| rng.range(-scale, scale);
    let aero = AeroCoefficients {
        c2th: coefficient(50.0),
        c2v: coefficient(1.0),
        c2w: coefficient(1.0),
        c3th: coefficient(50.0),
        c3v: coefficient(1.0),
        c3w: coefficient(1.0),
    };
    let mass = rng.range(0.3, 5.0);
    let ea = rng.log_range(1e6, 1e9);
    let ei = rng.log_range(10.0, 1e5);
    let gj = rng.log_range(10.0, 1e5);
    cable_inputs(l, d0, mass, ea, ei, gj, aero)
}

/// The sample cable of the paper at U = 7.3 m/s, CS1-like (values of
/// `/work/shared/reference/cs1-basic.json`; the roots beyond `b_1` from its `lambda²`).
pub fn sample_cable_inputs() -> KernelInputs {
    let lambda2 = 40.03473632877593;
    let mut sym_roots = [0.0; MAX_SYM_INDEX];
    for (j, b) in sym_roots.iter_mut().enumerate() {
        *b = irvine_root(j + 1, lambda2);
    }
    sym_roots[0] = 6.312560667347222;
    KernelInputs {
        span: 267.0,
        mass: 1.8,
        tension: 25398.379736486604,
        ea: 29.7e6,
        ei: 2100.0,
        gj: 159.0,
        kappa: 0.0006929980400360037,
        damping: 0.0044,
        aero: AeroCoefficients {
            c2th: -1.4387042975987725,
            c2v: 0.04581991153857183,
            c2w: -0.0032394331129572906,
            c3th: -0.15945956585534873,
            c3v: 0.04383820683948181,
            c3w: -0.3009563466072213,
        },
        sym_roots,
    }
}
