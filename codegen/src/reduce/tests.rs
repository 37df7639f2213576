//! Tests of the `reduce` stage: values preserved, calls minimal.

use super::*;
use crate::catalogue::parse_catalogue;
use crate::emit::libm_calls;
use crate::ir::{lower_kernel, resolve_request};
use crate::numeric::eval;
use crate::{STANDARD_DESCRIPTION, load_model};
use gallop_kernels::{AeroCoefficients, KernelInputs};

/// Every catalogue kernel, lowered (before the reduction).
fn catalogue_kernels() -> Vec<LoweredKernel> {
    let model = load_model(STANDARD_DESCRIPTION).expect("standard description");
    let text = crate::STANDARD_CATALOGUE;
    parse_catalogue(text)
        .expect("catalogue")
        .iter()
        .map(|entry| {
            let spec =
                resolve_request(&model, &entry.request().expect("request")).expect("catalogue set");
            lower_kernel(&model, &spec).expect("lowering")
        })
        .collect()
}

/// The value of a parameter from its `KernelInputs` source (`inputs.sym_roots[2]`, …).
fn input_value(inputs: &KernelInputs, source: &str) -> f64 {
    let field = source.trim_start_matches("inputs.");
    let (path, index) = match field.split_once('[') {
        Some((path, rest)) => (path, rest.trim_end_matches(']').parse().expect("index")),
        None => (field, 0),
    };
    inputs
        .field(path, index)
        .unwrap_or_else(|| panic!("unknown source {source}"))
}

/// Inputs of a cable `(l, d0)` with the sample cable's stiffnesses and `EI/GJ = ratio`
/// at its no-wind state (`T = m g l²/(8 d0)`, `kappa = 8 d0/l²`, Irvine roots of its
/// `lambda²` from `gallop-model`): the twist exponent
/// `−q l = −l kappa sqrt(EI/GJ)` then spans the series and recurrence branches of `E_p` and
/// the switch of `exp_pair`.
fn inputs(l: f64, d0: f64, ratio: f64) -> KernelInputs {
    let gj = 159.0;
    let aero = AeroCoefficients {
        c2th: -2.4,
        c2v: 0.055,
        c2w: 0.14,
        c3th: -0.7,
        c3v: 0.034,
        c3w: -0.36,
    };
    let (mass, ea, ei) = (2.0, 29.7e6, ratio * gj);
    let tension = mass * 9.81 * l * l / (8.0 * d0);
    let kappa = 8.0 * d0 / (l * l);
    let lambda2 = ea * (kappa * l).powi(2) / tension;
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
        sym_roots: gallop_model::trial::irvine_roots(lambda2).expect("a positive lambda²"),
    }
}

/// The entries `M, C, K, H` of a lowered kernel, evaluated.
fn entry_values(kernel: &LoweredKernel, inputs: &KernelInputs) -> Vec<Vec<f64>> {
    let param = |_: &str, source: &str| input_value(inputs, source);
    kernel
        .entries
        .iter()
        .map(|matrix| {
            matrix
                .iter()
                .flatten()
                .map(|e| e.map_or(0.0, |a| eval(&kernel.atoms, &param, &Poly::atom(a))))
                .collect()
        })
        .collect()
}

// Protects the reduction's identities: every entry of every catalogue kernel keeps its value
// (to 1e-13 of the largest entry of its matrix) at cables whose twist exponent −q l is
// −2.7e-4, −5.3e-3, −0.053, −0.33, −0.67, −8 and −48 (exp_pair on both sides of ln 2; the
// catalogue's E_p, all of order 0, from tiny to large arguments).
#[test]
fn reduction_preserves_every_entry() {
    let cables = [
        (267.0, 3.0, 13.2),
        (267.0, 6.18, 13.2),
        (60.0, 0.4, 0.01),
        (800.0, 40.0, 400.0),
        (150.0, 1.0, 1.0),
        (60.0, 0.2, 1e-4),
        (1000.0, 60.0, 1e4),
    ];
    let mut worst: f64 = 0.0;
    for kernel in catalogue_kernels() {
        let reduced = reduce(&kernel);
        for &(l, d0, ratio) in &cables {
            let inputs = inputs(l, d0, ratio);
            let before = entry_values(&kernel, &inputs);
            let after = entry_values(&reduced, &inputs);
            for (mi, (b, a)) in before.iter().zip(&after).enumerate() {
                let scale = b.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
                let err = b
                    .iter()
                    .zip(a)
                    .fold(0.0_f64, |e, (x, y)| e.max((x - y).abs()));
                let rel = if scale > 0.0 { err / scale } else { err };
                worst = worst.max(rel);
                assert!(
                    rel < 1e-13,
                    "{} at l = {l}, d0 = {d0}, EI/GJ = {ratio}: matrix {mi} differs by {rel:e}",
                    kernel.spec.name
                );
            }
        }
    }
    println!("worst change of an entry by the reduction, relative to its matrix: {worst:e}");
}

/// The derivative entries of a kernel with tangents, evaluated along `tangent`.
fn tangent_values(
    kernel: &LoweredKernel,
    inputs: &KernelInputs,
    tangent: &KernelInputs,
) -> Vec<Vec<f64>> {
    let param = |_: &str, source: &str| match source.strip_prefix("tangent.") {
        Some(field) => input_value(tangent, &format!("inputs.{field}")),
        None => input_value(inputs, source),
    };
    kernel
        .tangents
        .as_ref()
        .expect("a kernel with tangents")
        .iter()
        .map(|matrix| {
            matrix
                .iter()
                .flatten()
                .map(|e| e.map_or(0.0, |a| eval(&kernel.atoms, &param, &Poly::atom(a))))
                .collect()
        })
        .collect()
}

// Protects the reduction of the derivative kernels (the moments `E_1`, `∫ t cos`, `∫ t sin`
// their derivatives need, with `ep1_imag_from` for the imaginary ones): every derivative
// entry of every catalogue kernel keeps its value to 1e-13 of its matrix, along a tangent of
// every input, at the cables of `reduction_preserves_every_entry`.
#[test]
fn reduction_preserves_every_derivative() {
    let cables = [
        (267.0, 3.0, 13.2),
        (60.0, 0.4, 0.01),
        (800.0, 40.0, 400.0),
        (60.0, 0.2, 1e-4),
    ];
    let mut worst: f64 = 0.0;
    for kernel in catalogue_kernels() {
        let with = crate::differentiate::with_tangents(&kernel);
        let reduced = reduce(&with);
        for &(l, d0, ratio) in &cables {
            let inputs = inputs(l, d0, ratio);
            let x = inputs.to_array();
            let tangent = KernelInputs::from_array(&std::array::from_fn(|i| {
                let rate = if i % 2 == 0 { 0.3 } else { -0.2 };
                rate * x[i]
            }));
            let before = tangent_values(&with, &inputs, &tangent);
            let after = tangent_values(&reduced, &inputs, &tangent);
            for (mi, (b, a)) in before.iter().zip(&after).enumerate() {
                let scale = b.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
                let err = b
                    .iter()
                    .zip(a)
                    .fold(0.0_f64, |e, (x, y)| e.max((x - y).abs()));
                let rel = if scale > 0.0 { err / scale } else { err };
                worst = worst.max(rel);
                assert!(
                    rel < 1e-13,
                    "{} at l = {l}, d0 = {d0}, EI/GJ = {ratio}: derivative of matrix {mi} differs by {rel:e}",
                    kernel.spec.name
                );
            }
        }
    }
    println!("worst change of a derivative by the reduction, relative to its matrix: {worst:e}");
}

// Protects the point of the stage: the paper's {sym1; w1} needs sin and cos of b1/2 and one
// exponential of −q l, nothing else, and no kernel calls more than before the reduction.
#[test]
fn reduction_leaves_the_fewest_calls() {
    for kernel in catalogue_kernels() {
        let before = libm_calls(&kernel).total();
        let after = libm_calls(&reduce(&kernel)).total();
        assert!(
            after <= before,
            "{}: {after} calls after, {before} before",
            kernel.spec.name
        );
        if kernel.spec.name == "sym1_w1" {
            assert_eq!(after, 3, "sym1_w1 calls {after} libm functions");
        }
    }
}

// Protects the rational gcd behind the base angles and exponents.
#[test]
fn rational_gcd_of_coefficients() {
    let r = Rational::new;
    assert_eq!(rational_gcd(r(1, 2), r(1, 1)), r(1, 2));
    assert_eq!(rational_gcd(r(-3, 4), r(1, 6)), r(1, 12));
    assert_eq!(rational_gcd(r(0, 1), r(-5, 3)), r(5, 3));
}
