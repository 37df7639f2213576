//! Every catalogue kernel against the quadrature reference (docs/verification.md §2): each entry of
//! each matrix within 1e-10 of the reference, relative to the largest entry of that matrix,
//! at 200 seeded random points of the parameter box (docs/verification.md §2) and at targeted near-singular points. The
//! reference integrates to 1e-13 (its default), tighter than what is asserted.

use gallop_kernels::{AeroCoefficients, CATALOGUE, KernelEntry, KernelInputs};
use gallop_model::trial::{InPlane, irvine_roots};
use gallop_model::{Assembler, GeneratedAssembler, Matrices, TrialSet};
use gallop_reference::{DEFAULT_TOLERANCE, ReferenceAssembler};
use nalgebra::DMatrix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Asserted agreement, relative to the largest entry of each matrix.
const AGREEMENT: f64 = 1e-10;
/// Random points of the parameter box (docs/verification.md §2) per kernel.
const POINTS: usize = 200;

fn trial_of(entry: &KernelEntry) -> TrialSet {
    let names: Vec<String> = entry.in_plane.iter().map(|s| s.to_string()).collect();
    let outs: Vec<i64> = entry.out_of_plane.iter().map(|&k| k as i64).collect();
    TrialSet::from_case_fields(&names, &outs).expect("catalogue sets are valid")
}

/// A point of the parameter box (docs/verification.md §2): the description reference's box
/// point (`gallop_codegen::verify::box_point`: cable data log-uniform, the no-wind tension
/// and curvature of its sag, aerodynamic coefficients of the size a wind of 0–40 m/s gives)
/// with the Irvine roots of its own `lambda²` in place of roots drawn from their intervals.
fn box_point(rng: &mut ChaCha8Rng) -> KernelInputs {
    let mut inputs = gallop_codegen::verify::box_point(rng);
    let lambda2 = inputs.ea * (inputs.kappa * inputs.span).powi(2) / inputs.tension;
    inputs.sym_roots = irvine_roots(lambda2).expect("roots of a finite positive lambda²");
    inputs
}

/// Largest |generated − reference| of a matrix over its largest reference entry.
fn relative_error(generated: &DMatrix<f64>, reference: &DMatrix<f64>) -> f64 {
    let scale = reference.amax();
    if scale == 0.0 {
        return generated.amax();
    }
    (generated - reference).amax() / scale
}

/// Worst relative error over the four matrices, and which matrix.
fn compare(generated: &Matrices, reference: &Matrices) -> (f64, &'static str) {
    [
        ("M", &generated.m, &reference.m),
        ("C", &generated.c, &reference.c),
        ("K", &generated.k, &reference.k),
        ("H", &generated.h, &reference.h),
    ]
    .into_iter()
    .map(|(name, g, r)| (relative_error(g, r), name))
    .fold((0.0, "M"), |a, b| if b.0 > a.0 { b } else { a })
}

fn assert_agrees(entry: &KernelEntry, inputs: &KernelInputs, label: &str) -> f64 {
    let trial = trial_of(entry);
    let generated = GeneratedAssembler::new(&trial)
        .expect("kernel")
        .assemble(inputs)
        .expect("generated");
    let reference = ReferenceAssembler::with_tolerance(trial, DEFAULT_TOLERANCE)
        .assemble(inputs)
        .expect("reference");
    let (err, matrix) = compare(&generated, &reference);
    assert!(
        err <= AGREEMENT,
        "{}: {label}: {matrix} differs by {err:e} of its largest entry\ninputs {inputs:?}",
        entry.name
    );
    err
}

// Protects every catalogue kernel at 200 seeded random points of the parameter box (docs/verification.md §2).
#[test]
fn every_kernel_agrees_on_the_parameter_box() {
    let mut worst = 0.0f64;
    for (i, entry) in CATALOGUE.iter().enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(0x9a11_0900 + i as u64);
        for p in 0..POINTS {
            worst = worst.max(assert_agrees(
                entry,
                &box_point(&mut rng),
                &format!("box point {p}"),
            ));
        }
    }
    println!(
        "worst relative difference over {} kernels × {POINTS} box points: {worst:e}",
        CATALOGUE.len()
    );
}

/// The sample cable with `edit` applied (docs/model.md §6 hazards are reached by editing it).
fn sample(edit: impl Fn(&mut KernelInputs)) -> KernelInputs {
    let mut inputs = KernelInputs {
        span: 267.0,
        mass: 1.8,
        tension: 25461.59308252427,
        ea: 29.7e6,
        ei: 2100.0,
        gj: 159.0,
        kappa: 0.0006935151285612088,
        damping: 0.0044,
        aero: AeroCoefficients {
            c2th: -1.4387,
            c2v: 0.0458,
            c2w: -0.0032,
            c3th: -0.1595,
            c3v: 0.0438,
            c3w: -0.30096,
        },
        sym_roots: irvine_roots(39.994960998497234).unwrap(),
    };
    edit(&mut inputs);
    inputs
}

/// `kappa` giving `q l = ql` for the sample cable's `EI/GJ`.
fn kappa_for(ql: f64, inputs: &KernelInputs) -> f64 {
    ql / (inputs.span * (inputs.ei / inputs.gj).sqrt())
}

// Protects the docs/model.md §6 hazards: lambda² → 0 (b → pi and the other roots → (2j−1) pi), q l from
// 1e-6 to 50, and frequency differences of 1e-8 relative (b_j − (2j−1) pi).
#[test]
fn every_kernel_agrees_at_near_singular_points() {
    let mut points: Vec<(String, KernelInputs)> = Vec::new();
    for lambda2 in [1e-6, 1e-3, 0.1] {
        points.push((
            format!("lambda² = {lambda2}"),
            sample(|i| i.sym_roots = irvine_roots(lambda2).unwrap()),
        ));
    }
    for ql in [1e-6, 1e-4, 1e-2, 1.0, 10.0, 30.0, 50.0] {
        points.push((
            format!("q l = {ql}"),
            sample(|i| i.kappa = kappa_for(ql, i)),
        ));
    }
    for rel in [1e-8, 1e-6] {
        points.push((
            format!("b_j = (2j−1) pi (1 + {rel})"),
            sample(|i| {
                for (j, b) in i.sym_roots.iter_mut().enumerate() {
                    *b = (2 * j + 1) as f64 * std::f64::consts::PI * (1.0 + rel);
                }
            }),
        ));
    }
    let mut worst = 0.0f64;
    for entry in CATALOGUE {
        for (label, inputs) in &points {
            worst = worst.max(assert_agrees(entry, inputs, label));
        }
    }
    println!(
        "worst relative difference at {} near-singular points: {worst:e}",
        points.len()
    );
}

// Protects the permutation of rows and columns: a catalogue set given in another order gives
// the reference's matrices in that order.
#[test]
fn permuted_trial_sets_follow_the_case_order() {
    let trial = TrialSet::from_case_fields(&["anti1".into(), "sym1".into()], &[2, 1]).unwrap();
    assert_eq!(trial.in_plane, [InPlane::Anti(1), InPlane::Sym(1)]);
    let inputs = sample(|_| {});
    let generated = GeneratedAssembler::new(&trial)
        .unwrap()
        .assemble(&inputs)
        .unwrap();
    let reference = ReferenceAssembler::new(trial).assemble(&inputs).unwrap();
    let (err, matrix) = compare(&generated, &reference);
    assert!(err <= AGREEMENT, "{matrix}: {err:e}");
}
