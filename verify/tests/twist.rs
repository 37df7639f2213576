//! The numerical twist BVP against docs/model.md §5's closed form, written out here independently.

use gallop_kernels::{AeroCoefficients, KernelInputs};
use gallop_reference::twist_bvp;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// Inputs with the fields the twist reads; the rest plausible.
fn inputs(span: f64, kappa: f64, ei: f64, gj: f64) -> KernelInputs {
    KernelInputs {
        span,
        mass: 1.0,
        tension: 1e4,
        ea: 1e7,
        ei,
        gj,
        kappa,
        damping: 0.0,
        aero: AeroCoefficients::default(),
        sym_roots: [7.0, 19.0, 31.0, 44.0, 56.0, 69.0, 82.0, 94.0],
    }
}

/// docs/model.md §5's stable closed form `[theta, theta']` of the twist of `w<k>` at `s`.
fn closed_form(k: u32, inp: &KernelInputs, s: f64) -> [f64; 2] {
    let (l, kappa) = (inp.span, inp.kappa);
    let a = f64::from(k) * PI / l;
    let r = inp.ei / inp.gj;
    let q = kappa * r.sqrt();
    let den = a * a + q * q;
    let p = -(1.0 + r) * kappa * a * a / den;
    let g = a * r.sqrt() * (kappa * kappa - a * a) / den;
    // docs/model.md §5: odd k, C1 = C2 = G / (1 − e^{−q l}); even k, C1 = −C2 = G / (1 + e^{−q l}).
    let c1 = if k % 2 == 1 {
        g / -(-q * l).exp_m1()
    } else {
        g / (1.0 + (-q * l).exp())
    };
    // c1 e^{−q s} ± c1 e^{−q (l − s)} = 2 c1 e^{−q l/2} {cosh, sinh}(q (l/2 − s)): the same
    // form, centred, so the difference of exponentials (even k) does not cancel as q l → 0.
    let (x, decay) = (q * (0.5 * l - s), 2.0 * c1 * (-0.5 * q * l).exp());
    let (even_part, odd_part) = (decay * x.cosh(), decay * x.sinh());
    let (layer, layer_slope) = if k % 2 == 1 {
        (even_part, -q * odd_part)
    } else {
        (odd_part, -q * even_part)
    };
    [
        p * (a * s).sin() + layer,
        p * a * (a * s).cos() + layer_slope,
    ]
}

/// Worst relative errors `[value, slope]` (to the max of each) over 301 points and the ends.
fn worst_error(k: u32, inp: &KernelInputs) -> [f64; 2] {
    let sol = twist_bvp(k, inp).expect("twist solve");
    let pts: Vec<f64> = (0..=300).map(|i| inp.span * f64::from(i) / 300.0).collect();
    let mut err = [0.0_f64; 2];
    let mut scale = [0.0_f64; 2];
    for &s in &pts {
        let num = sol.eval(s);
        let exact = closed_form(k, inp, s);
        for c in 0..2 {
            err[c] = err[c].max((num[c] - exact[c]).abs());
            scale[c] = scale[c].max(exact[c].abs());
        }
    }
    [err[0] / scale[0], err[1] / scale[1]]
}

/// A random point of the parameter box of docs/verification.md §2 (log-uniform stiffnesses), as twist inputs.
fn random_box_point(rng: &mut ChaCha8Rng) -> KernelInputs {
    let l = rng.random_range(50.0..1000.0);
    let d0 = l * rng.random_range(0.005..0.08);
    let log = |rng: &mut ChaCha8Rng, lo: f64, hi: f64| 10f64.powf(rng.random_range(lo..hi));
    let ei = log(rng, 1.0, 5.0);
    let gj = log(rng, 1.0, 5.0);
    inputs(l, 8.0 * d0 / (l * l), ei, gj)
}

// Protects the twist BVP on the §9 box: it matches the closed form to far below 1e-9.
#[test]
fn matches_closed_form_on_random_box_points() {
    let mut rng = ChaCha8Rng::seed_from_u64(20240611);
    let mut worst = [0.0_f64; 2];
    for _ in 0..12 {
        let inp = random_box_point(&mut rng);
        for k in 1..=8 {
            let e = worst_error(k, &inp);
            worst = [worst[0].max(e[0]), worst[1].max(e[1])];
        }
    }
    println!(
        "worst relative error on the box: value {:.2e}, slope {:.2e}",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1e-9 && worst[1] < 1e-9, "{worst:?}");
}

// Protects the split-off mean: q l near 1e-6 (nearly singular Neumann problem) stays exact.
#[test]
fn matches_closed_form_as_q_l_vanishes() {
    // r = 1e-4, kappa l = 1e-4 → q l = 1e-6.
    let l = 300.0;
    let inp = inputs(l, 1e-4 / l, 10.0, 1e5);
    let mut worst = [0.0_f64; 2];
    for k in 1..=8 {
        let e = worst_error(k, &inp);
        worst = [worst[0].max(e[0]), worst[1].max(e[1])];
    }
    println!(
        "worst relative error at q l = 1e-6: value {:.2e}, slope {:.2e}",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1e-9 && worst[1] < 1e-9, "{worst:?}");
}

// Protects the boundary layers: q l = 64 (the §9 box's largest) and q l = 50.
#[test]
fn matches_closed_form_with_thin_boundary_layers() {
    let mut worst = [0.0_f64; 2];
    for (l, q_l) in [(1000.0, 64.0), (50.0, 50.0)] {
        // r = 1e4 → q l = 100 kappa l.
        let inp = inputs(l, q_l / 100.0 / l, 1e5, 10.0);
        for k in 1..=8 {
            let e = worst_error(k, &inp);
            worst = [worst[0].max(e[0]), worst[1].max(e[1])];
        }
    }
    println!(
        "worst relative error at q l = 50, 64: value {:.2e}, slope {:.2e}",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1e-9 && worst[1] < 1e-9, "{worst:?}");
}
