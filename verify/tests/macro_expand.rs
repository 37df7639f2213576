//! `assembler!` (gallop-macros) expands into kernels that compile and agree with the
//! quadrature reference of gallop-verify.

use gallop_verify::harness as common;

use gallop_kernels::{KernelEntry, KernelInputs};
use gallop_model::trial::{InPlane, TrialSet};
use gallop_reference::ReferenceAssembler;

gallop_macros::assembler! {
    kernel custom = [sym2, anti1; w1, w3];
}

gallop_macros::assembler! {
    description {
        coordinate s from 0 to l;
        parameter l = span in m, positive;
        parameter m = mass in kg/m, positive;
        parameter T = tension in N, positive;
        family v[j in 1..=3]: in_plane {
            if odd(j) { parity even; } else { parity odd; }
            phi = sin(j*pi*s/l);
        }
        family w[k in 1..=3]: out_of_plane {
            if odd(k) { parity even; } else { parity odd; }
            phi = sin(k*pi*s/l);
            theta = 0;
        }
        entry M[i in in_plane, j in in_plane] = m*int(phi[i]*phi[j]);
        entry K[i in out_of_plane, j in out_of_plane] = T*int(d(phi[i])*d(phi[j]));
    }
    kernel string = [v1, v2; w3];
}

// Protects the macro front end: a custom trial set {sym2, anti1; w1, w3} compiled through
// `assembler!` agrees with the quadrature reference (gallop-verify) within 1e-10 relative at
// the sample cable and at 20 seeded points of the parameter box (docs/verification.md §2).
#[test]
fn custom_kernel_agrees_with_the_reference() {
    let entry = KernelEntry {
        name: "custom",
        in_plane: &["sym2", "anti1"],
        out_of_plane: &[1, 3],
        kernel: custom_row_major,
        tangent: custom_tangent_row_major,
    };
    let mut rng = common::Rng::seeded(7);
    let mut points: Vec<KernelInputs> = vec![common::sample_cable_inputs()];
    points.extend((0..20).map(|_| common::random_inputs(&mut rng)));
    let mut worst: f64 = 0.0;
    for inputs in &points {
        let got = common::kernel_matrices(&entry, inputs);
        let want = common::reference_matrices(&entry, inputs);
        for (label, (g, w)) in ["M", "C", "K", "H"].iter().zip(got.iter().zip(&want)) {
            let e = common::relative_error(g, w);
            worst = worst.max(e);
            assert!(e <= 1e-10, "{label}: relative error {e:e} at {inputs:?}");
        }
    }
    println!(
        "custom kernel vs reference, worst over {} points: {worst:e}",
        points.len()
    );
    // The typed entry point returns the same matrices.
    let typed = custom(&points[0]);
    assert_eq!(
        typed.m[(0, 0)],
        common::kernel_matrices(&entry, &points[0])[0][0]
    );
}

// Protects inline descriptions: a small string model gives M = m l/2 and K = T (3 pi/l)² l/2.
#[test]
fn inline_description_expands_and_runs() {
    let mut inputs = common::sample_cable_inputs();
    inputs.span = 100.0;
    let mats = string(&inputs);
    let l = inputs.span;
    assert!((mats.m[(0, 0)] - inputs.mass * l / 2.0).abs() < 1e-12 * inputs.mass * l);
    assert_eq!(mats.m[(0, 1)], 0.0);
    let k = inputs.tension * (3.0 * std::f64::consts::PI / l).powi(2) * l / 2.0;
    assert!(
        (mats.k[(2, 2)] - k).abs() < 1e-12 * k,
        "{} vs {k}",
        mats.k[(2, 2)]
    );
    assert!(mats.h.iter().all(|&x| x == 0.0), "no H rule: H = 0");
}

gallop_macros::assembler! {
    description {
        coordinate s from 0 to l;
        parameter l = span in m, positive;
        parameter T = tension in N, positive;
        family v[j in 1..=1]: in_plane { parity even; phi = cos(pi*(s/l - 1/2)); }
        family w[k in 1..=8]: out_of_plane {
            if odd(k) { parity even; } else { parity odd; }
            phi = sin(k*pi*s/l);
            theta = 0;
        }
        entry K[i in out_of_plane, j in out_of_plane] = T*int(d(phi[i])*d(phi[j]));
    }
    kernel stiffness_by_slopes = [v1; w1, w2, w3, w5, w8];
}

gallop_macros::assembler! {
    description {
        coordinate s from 0 to l;
        parameter l = span in m, positive;
        parameter T = tension in N, positive;
        family v[j in 1..=1]: in_plane { parity even; phi = cos(pi*(s/l - 1/2)); }
        family w[k in 1..=8]: out_of_plane {
            if odd(k) { parity even; } else { parity odd; }
            phi = sin(k*pi*s/l);
            theta = 0;
        }
        entry K[i in out_of_plane, j in out_of_plane] = -T*int(phi[i]*d(d(phi[j])));
    }
    kernel stiffness_by_curvature = [v1; w1, w2, w3, w5, w8];
}

// Protects docs/model.md §6 "K_ww = T ∫ phi' phi' = −T ∫ phi phi'' (both forms must agree)": the two
// descriptions give the same matrix, its off-diagonal entries are exactly zero, and its
// out-of-plane block equals the reference's −T ∫ phi phi'' (gallop-verify) within 1e-10.
#[test]
fn both_forms_of_the_out_of_plane_stiffness_agree() {
    let inputs = common::sample_cable_inputs();
    let a = stiffness_by_slopes(&inputs).k;
    let b = stiffness_by_curvature(&inputs).k;
    let outs = [1, 2, 3, 5, 8];
    let trial = TrialSet {
        in_plane: vec![InPlane::Sym(1)],
        out_of_plane: outs.to_vec(),
    };
    let reference = ReferenceAssembler::new(trial)
        .stiffness_ww_second_derivative_form(&inputs)
        .expect("reference K_ww");
    let worst = (0..outs.len())
        .flat_map(|i| (0..outs.len()).map(move |j| (i, j)))
        .map(|(i, j)| (b[(i + 1, j + 1)] - reference[(i, j)]).abs())
        .fold(0.0_f64, f64::max);
    assert!(
        worst <= 1e-10 * reference.amax(),
        "K_ww by curvature vs reference: {worst:e} of {:e}",
        reference.amax()
    );
    println!(
        "K_ww by curvature vs reference: {:e} of its largest entry",
        worst / reference.amax()
    );
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                (a[(i, j)] - b[(i, j)]).abs() <= 1e-14 * a.amax(),
                "K({i}, {j}): {} vs {}",
                a[(i, j)],
                b[(i, j)]
            );
            if i != j {
                assert_eq!(a[(i, j)], 0.0, "K({i}, {j}) by slopes");
                assert_eq!(b[(i, j)], 0.0, "K({i}, {j}) by curvature");
            }
        }
    }
}

gallop_macros::assembler! {
    description {
        coordinate s from 0 to l;
        parameter l = span in m, positive;
        parameter m = mass in kg/m, positive;
        parameter T = tension in N, positive;
        parameter EA = ea in N, positive;
        parameter kappa = kappa in 1/m, positive;
        parameter c3th = aero.c3th in N/m;
        // A family no hand-written reference knows: polynomial bubbles (s/l)^j (1 - s/l)^j,
        // even about mid-span for every j.
        family bubble[j in 1..=3]: in_plane {
            parity even;
            let u = s/l;
            phi = u^j*(1 - u)^j;
        }
        family w[k in 1..=4]: out_of_plane {
            if odd(k) { parity even; } else { parity odd; }
            phi = sin(k*pi*s/l);
            theta = kappa*l*sin(k*pi*s/l)*exp(-s/l)*exp(-(l - s)/l);
        }
        entry M[i in in_plane, j in in_plane] = m*int(phi[i]*phi[j]);
        entry M[i in out_of_plane, j in out_of_plane] = m*int(phi[i]*phi[j]);
        entry K[i in in_plane, j in in_plane] = T*int(d(phi[i])*d(phi[j])) + EA*kappa^2/l*int(phi[i])*int(phi[j]);
        entry K[i in out_of_plane, j in out_of_plane] = T*int(d(phi[i])*d(phi[j]));
        entry H[i in out_of_plane, j in out_of_plane] = -c3th*int(phi[i]*theta[j]);
    }
    kernel bubbles = [bubble1, bubble2, bubble3; w1, w2, w4];
}

// Protects the description reference on kernels of the macro: the standard description for
// a set outside the catalogue, a small inline model and an inline model with a family of its
// own each agree with their description evaluated by quadrature (`verify_source` on the
// `NAME_source()` the macro emits) to 1e-10 at the near-singular and 30 box points.
#[test]
fn macro_kernels_agree_with_their_description_reference() {
    use gallop_codegen::verify::{VerifyOptions, near_singular_points, verify_source};
    let options = VerifyOptions {
        points: near_singular_points().len() + 30,
        seed: 5,
    };
    let kernels: [(&str, gallop_kernels::ErasedKernel); 4] = [
        (custom_source(), custom_row_major),
        (string_source(), string_row_major),
        (
            stiffness_by_curvature_source(),
            stiffness_by_curvature_row_major,
        ),
        (bubbles_source(), bubbles_row_major),
    ];
    for (source, kernel) in kernels {
        let check = verify_source(source, kernel, &options).expect("the source checks");
        assert!(
            check.passes(),
            "{}: {}",
            check.kernel,
            check.describe_worst()
        );
        println!("{}: worst {:e}", check.kernel, check.worst_error());
    }
    assert!(bubbles_source().contains("kernel bubbles = [bubble1, bubble2, bubble3; w1, w2, w4];"));
}

// Protects the check of a macro kernel against a source it was not generated from: the
// bubbles kernel against its description with the in-plane mass rule doubled fails in M, at
// an in-plane entry the reference gives twice as large.
#[test]
fn a_macro_kernel_against_another_description_fails() {
    use gallop_codegen::verify::{VerifyOptions, verify_source};
    let changed = bubbles_source().replacen("= m * int", "= 2 * m * int", 1);
    assert_ne!(changed, bubbles_source(), "{}", bubbles_source());
    let check = verify_source(&changed, bubbles_row_major, &VerifyOptions::default())
        .expect("the source checks");
    assert!(!check.passes());
    let m = &check.worst[0];
    assert!(m.error > 1e-3 && m.row < 3 && m.col < 3, "{m:?}");
    assert!(
        (m.reference - 2.0 * m.kernel).abs() <= 1e-12 * m.reference.abs(),
        "{m:?}"
    );
}
