//! The U = 0 checks of docs/model.md §5–6 on every catalogue kernel (frequencies, `M_ww = m l/2`,
//! modal damping, structural zeros), the exact zeros of the aerodynamic blocks, and the
//! type-erased entry point. Agreement of every kernel with the quadrature reference on the
//! the parameter box (docs/verification.md §2) and at near-singular points lives in verify/tests/generated_agreement.rs.

use gallop_kernels::{AeroCoefficients, CATALOGUE};
use gallop_model::trial::{InPlane, TrialFunction, omega};
use gallop_verify::harness::*;

// Protects the U = 0 physics: K_ii/M_ii = omega_i² (docs/model.md §5), M_ww = m l/2 exactly, C is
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
    let (l, m) = (inputs.span, inputs.mass);
    for entry in CATALOGUE {
        let n = entry.dim();
        let [mm, cc, kk, hh] = kernel_matrices(entry, &inputs);
        let funcs = trial_of(entry).functions();
        for (i, f) in funcs.iter().enumerate() {
            let d = i * n + i;
            let omega2 = omega(*f, &inputs).powi(2);
            let ratio = kk[d] / mm[d];
            assert!(
                (ratio / omega2 - 1.0).abs() < 1e-11,
                "{}: {f}: K/M = {ratio}, omega² = {omega2}",
                entry.name
            );
            if matches!(f, TrialFunction::OutOfPlane(_)) {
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
        for (i, fi) in funcs.iter().enumerate() {
            for (j, fj) in funcs.iter().enumerate() {
                if fi.parity() != fj.parity() {
                    for mat in [&mm, &cc, &kk] {
                        assert_eq!(
                            mat[i * n + j].to_bits(),
                            0.0f64.to_bits(),
                            "{}: ({fi}, {fj}) must be exactly 0.0",
                            entry.name
                        );
                    }
                }
            }
        }
    }
}

// Protects the exact zeros of the aerodynamic blocks: sine–sine products of different index
// vanish exactly (sin(n pi) = 0), and H_vv, H_wv are zero by docs/model.md §6, with wind on.
#[test]
fn exact_zeros_with_wind() {
    let inputs = sample_cable_inputs();
    let entry = CATALOGUE
        .iter()
        .find(|e| e.name == "sym1to4_anti1to4_w1to8")
        .expect("largest kernel");
    let n = entry.dim();
    let [mm, cc, _, hh] = kernel_matrices(entry, &inputs);
    let funcs = trial_of(entry).functions();
    let is_sine = |f: &TrialFunction| !matches!(f, TrialFunction::InPlane(InPlane::Sym(_)));
    let out_of_plane = |f: &TrialFunction| matches!(f, TrialFunction::OutOfPlane(_));
    for (i, a) in funcs.iter().enumerate() {
        for (j, b) in funcs.iter().enumerate() {
            let same_plane = out_of_plane(a) == out_of_plane(b);
            if is_sine(a) && is_sine(b) && same_plane && a != b {
                assert_eq!(mm[i * n + j], 0.0, "M({a}, {b})");
                assert_eq!(cc[i * n + j], 0.0, "C({a}, {b})");
            }
            if !out_of_plane(b) {
                assert_eq!(hh[i * n + j], 0.0, "H({a}, {b})");
            }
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
