//! The kernels of this crate against their description, and its analysis against gallop's.

use gallop_codegen::verify::{VerifyOptions, near_singular_points, verify_source};
use gallop_embedding_example::*;
use gallop_kernels::KernelInputs;

fn case() -> gallop_model::Case {
    gallop_model::Case::from_toml_str(
        include_str!("../../cs2-d3.toml"),
        std::path::Path::new("."),
        "cs2-d3.toml",
    )
    .expect("the bundled case")
}

fn inputs_at(wind: f64) -> KernelInputs {
    gallop_model::path::at_wind(&case(), wind)
        .expect("on the path")
        .inputs
}

// The generated kernels equal their description evaluated by quadrature (gallop-codegen's
// description reference; no line of code here knows the bubble family) to 1e-10 of each
// matrix's largest entry, at the near-singular points and 40 seeded points of the box.
#[test]
fn kernels_agree_with_their_description() {
    let options = VerifyOptions {
        points: near_singular_points().len() + 40,
        seed: 1,
    };
    for (source, kernel) in [
        (bubble1_w1_source(), BUBBLE1_W1.assemble),
        (bubble1_anti1_w1to2_source(), BUBBLE1_ANTI1_W1TO2.assemble),
    ] {
        let check = verify_source(source, kernel, &options).expect("the description evaluates");
        assert!(
            check.passes(),
            "{}: {}",
            check.kernel,
            check.describe_worst()
        );
        println!("{}: worst {:e}", check.kernel, check.worst_error());
    }
}

// This crate's analysis, run on gallop's catalogue kernel {sym1; w1}, finds gallop's own
// critical speed: 6.2910882260772105 m/s with H and 6.400618928144407 without
// (`gallop critical examples/cs2-d3.toml --format json`), within its 1e-8 m/s bisection.
#[test]
fn the_analysis_reproduces_gallop_on_its_catalogue_kernel() {
    let entry = gallop_kernels::find_kernel(&["sym1"], &[1]).expect("catalogue kernel");
    let irvine = Kernel {
        assemble: entry.kernel,
        dim: 2,
    };
    let winds: Vec<f64> = (0..=40).map(|i| 0.25 * f64::from(i)).collect();
    let with = first_loss(irvine, &case(), &winds, true).expect("analysis");
    let without = first_loss(irvine, &case(), &winds, false).expect("analysis");
    assert!(
        (with.expect("gallops") - 6.2910882260772105).abs() < 2e-8,
        "{with:?}"
    );
    assert!(
        (without.expect("gallops") - 6.400618928144407).abs() < 2e-8,
        "{without:?}"
    );
}

// At no wind each function is its own mode (the set is orthogonal in M and K: one bubble,
// the others of another parity or plane), so the eigenvalues are −xi w ± i w sqrt(1 − xi²)
// with w² = K_ii / M_ii; and the bubble's frequency bounds Irvine's exact first symmetric
// mode from above (Rayleigh), within 1 %.
#[test]
fn at_no_wind_the_eigenvalues_are_the_damped_modal_ones() {
    let inputs = inputs_at(0.0);
    let kernel = BUBBLE1_ANTI1_W1TO2;
    let n = kernel.dim;
    let mut parts = [
        vec![0.0; n * n],
        vec![0.0; n * n],
        vec![0.0; n * n],
        vec![0.0; n * n],
    ];
    let [m, c, k, h] = &mut parts;
    (kernel.assemble)(&inputs, m, c, k, h);
    let omegas: Vec<f64> = (0..n)
        .map(|i| (parts[2][i * n + i] / parts[0][i * n + i]).sqrt())
        .collect();
    let mut eigenvalues: Vec<_> = state_matrix(kernel, &inputs, true)
        .expect("M is regular")
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|l| l.im > 0.0)
        .collect();
    eigenvalues.sort_by(|a, b| a.im.total_cmp(&b.im));
    let mut expected: Vec<(f64, f64)> = omegas
        .iter()
        .map(|&w| {
            (
                -inputs.damping * w,
                w * (1.0 - inputs.damping.powi(2)).sqrt(),
            )
        })
        .collect();
    expected.sort_by(|a, b| a.1.total_cmp(&b.1));
    assert_eq!(eigenvalues.len(), n);
    for (got, (re, im)) in eigenvalues.iter().zip(&expected) {
        assert!(
            (got.re - re).abs() < 1e-10 * im && (got.im - im).abs() < 1e-10 * im,
            "{got} vs {re} + {im} i"
        );
    }
    let irvine = gallop_kernels::find_kernel(&["sym1"], &[1]).expect("catalogue kernel");
    let mut sym = [vec![0.0; 4], vec![0.0; 4], vec![0.0; 4], vec![0.0; 4]];
    let [m, c, k, h] = &mut sym;
    (irvine.kernel)(&inputs, m, c, k, h);
    let omega_sym1 = (sym[2][0] / sym[0][0]).sqrt();
    assert!(
        omegas[0] >= omega_sym1 && omegas[0] < 1.01 * omega_sym1,
        "{} vs {omega_sym1}",
        omegas[0]
    );
}

// The bubble changes the in-plane shape only slightly, so the first loss moves little: within
// 2 % of {sym1; w1}'s (measured 6.3602 against 6.2911 m/s with H).
#[test]
fn the_bubble_set_gallops_near_the_irvine_set() {
    let winds: Vec<f64> = (0..=40).map(|i| 0.25 * f64::from(i)).collect();
    let bubble = first_loss(BUBBLE1_W1, &case(), &winds, true)
        .expect("analysis")
        .expect("gallops");
    assert!((bubble / 6.2910882260772105 - 1.0).abs() < 0.02, "{bubble}");
}
