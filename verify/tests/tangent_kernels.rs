//! The derivative kernels (`NAME_tangent`, exact derivatives of the closed forms) against
//! fourth-order central differences of the plain kernels and of the description reference
//! (docs/verification.md §1), and their structural zeros.

use gallop_codegen::description_reference::DescriptionReference;
use gallop_codegen::ir::resolve_request;
use gallop_codegen::parse::MacroInput;
use gallop_codegen::verify::{VerifyOptions, points};
use gallop_codegen::{STANDARD_DESCRIPTION, load_model};
use gallop_kernels::{CATALOGUE, KernelEntry, KernelInputs};
use gallop_verify::harness::{kernel_matrices, relative_error};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Relative step of the differences (of each input's own size).
const STEP: f64 = 1e-3;

/// The agreement of the derivative kernels with the differences (target 1e-7 relative to the
/// largest entry of each derivative matrix).
const TOLERANCE: f64 = 1e-7;

/// `M, C, K, H` and their derivatives along `tangent`, row-major.
fn tangent_matrices(
    entry: &KernelEntry,
    inputs: &KernelInputs,
    tangent: &KernelInputs,
) -> ([Vec<f64>; 4], [Vec<f64>; 4]) {
    let n = entry.dim();
    // Zeroed: a kernel writes its structurally nonzero entries only.
    let mut v: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; n * n]);
    let mut d: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; n * n]);
    let [m, c, k, h] = &mut v;
    let [dm, dc, dk, dh] = &mut d;
    (entry.tangent)(inputs, tangent, m, c, k, h, dm, dc, dk, dh);
    (v, d)
}

/// The largest magnitude of a matrix.
fn amax(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |a, v| a.max(v.abs()))
}

/// `inputs + t tangent`.
fn along(inputs: &KernelInputs, tangent: &KernelInputs, t: f64) -> KernelInputs {
    let (x, dx) = (inputs.to_array(), tangent.to_array());
    KernelInputs::from_array(&std::array::from_fn(|i| x[i] + t * dx[i]))
}

/// The fourth-order central difference of `f` along `tangent` at `inputs`, step `STEP`.
fn difference(
    f: &dyn Fn(&KernelInputs) -> [Vec<f64>; 4],
    inputs: &KernelInputs,
    tangent: &KernelInputs,
) -> [Vec<f64>; 4] {
    let at = |t: f64| f(&along(inputs, tangent, t * STEP));
    let (p2, p1, m1, m2) = (at(2.0), at(1.0), at(-1.0), at(-2.0));
    std::array::from_fn(|mi| {
        (0..p1[mi].len())
            .map(|e| (-p2[mi][e] + 8.0 * p1[mi][e] - 8.0 * m1[mi][e] + m2[mi][e]) / (12.0 * STEP))
            .collect()
    })
}

/// A tangent moving every input by up to its own size (each root by up to 1e-3 of it, so the
/// differences stay inside the root's interval), in a random direction.
fn random_tangent(rng: &mut ChaCha8Rng, inputs: &KernelInputs) -> KernelInputs {
    let x = inputs.to_array();
    KernelInputs::from_array(&std::array::from_fn(|i| {
        let scale = if x[i] == 0.0 { 1e-3 } else { x[i].abs() };
        let share = if i >= 14 { 1e-3 } else { 1.0 };
        share * scale * rng.random_range(-1.0..1.0)
    }))
}

// Protects the derivative kernels: for every catalogue kernel, at the near-singular points
// and seeded box points, along random tangents of every input, the exact derivatives agree
// with fourth-order central differences of the kernel to 1e-7 of each derivative matrix's
// largest entry; the values they return are the plain kernel's to round-off (1e-14: the
// reduction shares its libm calls over more atoms); and every structural zero of the value
// is an exact zero of the derivative.
#[test]
fn derivative_kernels_agree_with_differences_of_the_kernels() {
    let sample = points(&VerifyOptions {
        points: 40,
        seed: 99,
    });
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut worst = 0.0f64;
    for entry in CATALOGUE {
        for point in &sample {
            let tangent = random_tangent(&mut rng, &point.inputs);
            let (values, derivatives) = tangent_matrices(entry, &point.inputs, &tangent);
            let plain = kernel_matrices(entry, &point.inputs);
            for mi in 0..4 {
                let e = relative_error(&values[mi], &plain[mi]);
                assert!(
                    e <= 1e-14,
                    "{}: values at {}: {e:e}",
                    entry.name,
                    point.label
                );
            }
            let differences = difference(&|x| kernel_matrices(entry, x), &point.inputs, &tangent);
            for mi in 0..4 {
                let e = relative_error(&derivatives[mi], &differences[mi]);
                assert!(
                    e <= TOLERANCE,
                    "{} matrix {mi}: derivative vs difference {e:e} at {}",
                    entry.name,
                    point.label
                );
                worst = worst.max(e);
                for (i, (&v, &d)) in plain[mi].iter().zip(&derivatives[mi]).enumerate() {
                    if v == 0.0 && differences[mi][i] == 0.0 {
                        assert_eq!(d, 0.0, "{} matrix {mi} entry {i}", entry.name);
                    }
                }
            }
        }
    }
    println!(
        "{} kernels x {} points: worst derivative vs difference {worst:e}",
        CATALOGUE.len(),
        sample.len()
    );
}

// Protects each input's derivative on its own: at a point of the box, the tangent along each
// input in turn (its partial derivative) agrees with the difference; the derivative along
// an input a matrix does not read (e.g. M along the damping) is exactly zero, where the
// difference is round-off.
#[test]
fn partial_derivatives_of_every_input() {
    let entry = CATALOGUE
        .iter()
        .find(|k| k.name == "sym1_anti1_sym2_anti2_w1to4")
        .expect("catalogue kernel");
    let inputs = points(&VerifyOptions { points: 1, seed: 1 })[0].inputs;
    let x = inputs.to_array();
    let mut worst = 0.0f64;
    for i in 0..KernelInputs::COUNT {
        let mut direction = [0.0; KernelInputs::COUNT];
        direction[i] = if i >= 14 {
            1e-3 * x[i]
        } else {
            x[i].abs().max(1e-3)
        };
        let tangent = KernelInputs::from_array(&direction);
        let (values, derivatives) = tangent_matrices(entry, &inputs, &tangent);
        let differences = difference(&|p| kernel_matrices(entry, p), &inputs, &tangent);
        for mi in 0..4 {
            let e = relative_error(&derivatives[mi], &differences[mi]);
            if derivatives[mi].iter().all(|&d| d == 0.0) {
                // A matrix that does not read this input: its differences are round-off.
                let noise = 64.0 * f64::EPSILON * amax(&values[mi]) / STEP;
                assert!(amax(&differences[mi]) <= noise, "input {i}, matrix {mi}");
                continue;
            }
            assert!(e <= TOLERANCE, "input {i}, matrix {mi}: {e:e}");
            worst = worst.max(e);
        }
        if i == 7 {
            assert!(
                derivatives[0].iter().all(|&d| d == 0.0),
                "M does not read the damping"
            );
        }
    }
    println!(
        "partial derivatives of {} inputs: worst {worst:e}",
        KernelInputs::COUNT
    );
}

// Protects the derivatives against an independent computation: central differences of the
// description reference (the description evaluated by quadrature, which shares no formula
// with the closed forms) agree with the derivative kernels to 1e-7, at three points for
// every kernel up to (4, 4) and for (8, 8).
#[test]
fn derivative_kernels_agree_with_differences_of_the_description_reference() {
    let model = load_model(STANDARD_DESCRIPTION).expect("standard description");
    let sample = points(&VerifyOptions { points: 3, seed: 3 });
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let mut worst = 0.0f64;
    for entry in CATALOGUE.iter().filter(|e| e.dim() <= 8 || e.dim() == 16) {
        let ins: Vec<String> = entry.in_plane.iter().map(|s| s.to_string()).collect();
        let outs: Vec<String> = entry.out_of_plane.iter().map(|k| format!("w{k}")).collect();
        let input: MacroInput = syn::parse_str(&format!(
            "kernel {} = [{}; {}];",
            entry.name,
            ins.join(", "),
            outs.join(", ")
        ))
        .expect("request");
        let spec = resolve_request(&model, &input.kernels[0]).expect("resolves");
        let reference = DescriptionReference::of_spec(&model, spec).expect("compiles");
        let assemble = |x: &KernelInputs| reference.assemble(x).expect("evaluates").entries;
        for point in &sample {
            let tangent = random_tangent(&mut rng, &point.inputs);
            let (_, derivatives) = tangent_matrices(entry, &point.inputs, &tangent);
            let differences = difference(&assemble, &point.inputs, &tangent);
            for mi in 0..4 {
                let e = relative_error(&derivatives[mi], &differences[mi]);
                assert!(
                    e <= TOLERANCE,
                    "{} matrix {mi}: {e:e} at {}",
                    entry.name,
                    point.label
                );
                worst = worst.max(e);
            }
        }
    }
    println!("derivative kernels vs differences of the description reference: worst {worst:e}");
}
