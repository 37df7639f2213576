//! Every catalogue kernel against an independent quadrature of SPEC §6, and the U = 0 checks
//! of SPEC §5–6 (frequencies, `M_ww = m l/2`, structural zeros, modal damping).

mod common;

use common::*;
use gallop_generated::{AeroCoefficients, CATALOGUE, KernelEntry};

fn names(entry: &KernelEntry) -> Vec<String> {
    entry
        .in_plane
        .iter()
        .map(|s| s.to_string())
        .chain(entry.out_of_plane.iter().map(|k| format!("w{k}")))
        .collect()
}

fn assert_agrees(
    entry: &KernelEntry,
    inputs: &gallop_generated::KernelInputs,
    tol: f64,
    what: &str,
) -> f64 {
    let got = kernel_matrices(entry, inputs);
    let want = quadrature_matrices(entry, inputs);
    let mut worst: f64 = 0.0;
    for (mi, label) in ["M", "C", "K", "H"].iter().enumerate() {
        let e = relative_error(&got[mi], &want[mi]);
        worst = worst.max(e);
        assert!(
            e <= tol,
            "{} {label} at {what}: relative error {e:e} (kernel {:?}, quadrature {:?}, inputs {inputs:?})",
            entry.name,
            got[mi],
            want[mi]
        );
    }
    worst
}

// Protects every catalogue kernel: each entry within 1e-10 of quadrature relative to the
// largest entry of its matrix, at the sample cable and at seeded random points of the box.
#[test]
fn every_kernel_agrees_with_quadrature() {
    let mut rng = Rng(2026);
    let mut worst: f64 = 0.0;
    for entry in CATALOGUE {
        worst = worst.max(assert_agrees(
            entry,
            &sample_cable_inputs(),
            1e-10,
            "the sample cable",
        ));
        let points = if entry.dim() > 8 { 4 } else { 12 };
        for p in 0..points {
            let inputs = random_inputs(&mut rng);
            worst = worst.max(assert_agrees(
                entry,
                &inputs,
                1e-10,
                &format!("random point {p}"),
            ));
        }
    }
    println!("worst relative error over the catalogue: {worst:e}");
}

// Protects the numerical hazards of SPEC §6: lambda² → 0 (b → pi), q l from 1e-6 to 50,
// and b_1 within 1e-8 relative of pi (frequency difference with w1).
#[test]
fn near_singular_points_agree_with_quadrature() {
    let sets = ["sym1_w1", "sym1_anti1_sym2_anti2_w1to4", "anti1_w2"];
    let aero = AeroCoefficients {
        c2th: 3.0,
        c2v: -0.5,
        c2w: 0.2,
        c3th: -4.0,
        c3v: 0.3,
        c3w: -0.7,
    };
    let mut worst: f64 = 0.0;
    for name in sets {
        let entry = CATALOGUE
            .iter()
            .find(|e| e.name == name)
            .expect("catalogue kernel");
        // q l = kappa sqrt(EI/GJ) l from 1e-6 to 50 (EI/GJ stretched beyond the box at the ends).
        for ql in [1e-6, 1e-3, 0.1, 1.0, 10.0, 50.0] {
            let (l, d0): (f64, f64) = (300.0, 3.0);
            let kappa = 8.0 * d0 / (l * l);
            let ratio = (ql / (kappa * l)).powi(2);
            let inputs = cable_inputs(l, d0, 2.0, 3e7, 100.0 * ratio, 100.0, aero);
            worst = worst.max(assert_agrees(entry, &inputs, 1e-10, &format!("q l = {ql}")));
        }
        // lambda² → 0: tiny EA, so b_1 → pi.
        for ea in [1e-2, 1e-6] {
            let inputs = cable_inputs(300.0, 3.0, 2.0, ea, 2000.0, 150.0, aero);
            worst = worst.max(assert_agrees(entry, &inputs, 1e-10, &format!("EA = {ea}")));
        }
        // b_1 = pi (1 + 1e-8) set directly: sym1 and w1 frequencies differ by 1e-8 relative.
        let mut inputs = cable_inputs(300.0, 3.0, 2.0, 3e7, 2000.0, 150.0, aero);
        inputs.sym_roots[0] = std::f64::consts::PI * (1.0 + 1e-8);
        worst = worst.max(assert_agrees(entry, &inputs, 1e-10, "b1 = pi (1 + 1e-8)"));
    }
    println!("worst relative error at near-singular points: {worst:e}");
}

// Protects the U = 0 physics: K_ii/M_ii = omega_i² m (SPEC §5), M_ww = m l/2 exactly, C is
// the modal damping 2 xi sqrt(M_ii K_ii) alone, H = 0, and entries between parities are 0.0.
#[test]
fn no_wind_frequencies_mass_and_structural_zeros() {
    let inputs = cable_inputs(
        267.0,
        6.18,
        1.8,
        29.7e6,
        2100.0,
        159.0,
        AeroCoefficients::default(),
    );
    let pi = std::f64::consts::PI;
    let (l, t, m) = (inputs.span, inputs.tension, inputs.mass);
    for entry in CATALOGUE {
        let n = entry.dim();
        let [mm, cc, kk, hh] = kernel_matrices(entry, &inputs);
        let funcs = names(entry);
        for (i, f) in funcs.iter().enumerate() {
            let d = i * n + i;
            let wave = if let Some(j) = f.strip_prefix("sym") {
                inputs.sym_roots[j.parse::<usize>().unwrap() - 1] / l
            } else if let Some(j) = f.strip_prefix("anti") {
                2.0 * j.parse::<f64>().unwrap() * pi / l
            } else {
                f[1..].parse::<f64>().unwrap() * pi / l
            };
            let omega2 = wave * wave * t / m;
            let ratio = kk[d] / mm[d];
            assert!(
                (ratio / omega2 - 1.0).abs() < 1e-11,
                "{}: {f}: K/M = {ratio}, omega² = {omega2}",
                entry.name
            );
            if f.starts_with('w') {
                assert_eq!(mm[d], m * l / 2.0, "{}: M_{f}{f} = m l/2", entry.name);
            }
            let damping = 2.0 * inputs.damping * (mm[d] * kk[d]).sqrt();
            assert!(
                (cc[d] - damping).abs() <= 1e-15 * damping,
                "{}: modal damping of {f}",
                entry.name
            );
        }
        assert!(
            hh.iter().all(|&x| x == 0.0),
            "{}: H must vanish without wind",
            entry.name
        );
        let parity = |f: &str| {
            if f.starts_with("sym") {
                0
            } else if f.starts_with("anti") {
                1
            } else {
                (f[1..].parse::<u32>().unwrap() + 1) % 2
            }
        };
        for i in 0..n {
            for j in 0..n {
                if parity(&funcs[i]) != parity(&funcs[j]) {
                    for mat in [&mm, &cc, &kk] {
                        assert_eq!(
                            mat[i * n + j].to_bits(),
                            0.0f64.to_bits(),
                            "{}: ({}, {}) must be exactly 0.0",
                            entry.name,
                            funcs[i],
                            funcs[j]
                        );
                    }
                }
            }
        }
    }
}

// Protects the exact zeros of the aerodynamic blocks: sine–sine products of different index
// vanish exactly (sin(n pi) = 0), and parities never couple, with wind on.
#[test]
fn exact_zeros_with_wind() {
    let inputs = sample_cable_inputs();
    let entry = CATALOGUE
        .iter()
        .find(|e| e.name == "sym1to4_anti1to4_w1to8")
        .expect("largest kernel");
    let n = entry.dim();
    let [mm, cc, _, hh] = kernel_matrices(entry, &inputs);
    let funcs = names(entry);
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (&funcs[i], &funcs[j]);
            let both_sines = (a.starts_with("anti") || a.starts_with('w'))
                && (b.starts_with("anti") || b.starts_with('w'));
            let same_plane = a.starts_with('w') == b.starts_with('w');
            if both_sines && same_plane && a != b {
                assert_eq!(mm[i * n + j], 0.0, "M({a}, {b})");
                assert_eq!(cc[i * n + j], 0.0, "C({a}, {b})");
            }
        }
    }
    // H_vv and H_wv are zero by SPEC §6.
    for i in 0..n {
        for j in 0..8 {
            assert_eq!(hh[i * n + j], 0.0, "H({}, {})", funcs[i], funcs[j]);
        }
    }
}

// Protects the type-erased entry point: a slice shorter than N² is an error, not a panic.
#[test]
fn short_slices_are_an_error() {
    let entry = &CATALOGUE[0];
    let mut small = vec![0.0; 1];
    let mut ok = vec![0.0; 4];
    let (mut c, mut k) = (ok.clone(), ok.clone());
    let err = entry
        .assemble_row_major(&sample_cable_inputs(), &mut small, &mut c, &mut k, &mut ok)
        .unwrap_err();
    assert_eq!((err.needed, err.given), (4, 1));
}

// Protects the whole SPEC §9 box more densely than the default run (about a minute in
// release): 300 seeded points per catalogue kernel, same 1e-10 criterion.
#[test]
#[ignore = "stress run: cargo test --release -p gallop-codegen --test kernels -- --ignored"]
fn stress_every_kernel_on_the_box() {
    let mut rng = Rng(99);
    let mut worst: f64 = 0.0;
    for entry in CATALOGUE {
        for p in 0..300 {
            let inputs = random_inputs(&mut rng);
            worst = worst.max(assert_agrees(
                entry,
                &inputs,
                1e-10,
                &format!("stress point {p}"),
            ));
        }
    }
    println!("worst relative error over 300 points per kernel: {worst:e}");
}
