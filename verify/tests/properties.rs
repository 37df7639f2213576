//! Invariants of the model as properties over the parameter box (docs/verification.md §2),
//! by proptest: each case is [`harness::random_case`] of numbers proptest draws, so a failure
//! shrinks parameter by parameter towards the low end of each range.
//!
//! - `M` is symmetric positive definite on the path, and `K` at `U = 0` too;
//! - at `U = 0` the eigenvalues are the damped modal ones, `−xi omega ± i omega sqrt(1 − xi²)`
//!   for each trial function's own `omega`;
//! - the generated kernels equal the quadrature reference;
//! - the critical speeds do not depend on the order in which the trial functions are listed.

use gallop_model::analysis::CaseAnalysis;
use gallop_model::stability::{Circulatory, Complex, eigenvalues};
use gallop_model::trial::{self, TrialSet};
use gallop_model::{Assembler, Case, GeneratedAssembler, Matrices};
use gallop_reference::ReferenceAssembler;
use gallop_verify::harness::{self, CASE_DRAWS, Uniforms};
use nalgebra::DMatrix;
use proptest::prelude::*;

/// A case of the box from proptest's numbers.
fn case_of(draws: &[f64]) -> Case {
    harness::random_case(&mut Uniforms(draws.iter()))
}

fn draws() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(0.0..1.0f64, CASE_DRAWS)
}

/// Whether `a` is symmetric to `1e-12` of its largest entry and positive definite (Cholesky).
fn symmetric_positive_definite(a: &DMatrix<f64>) -> Result<(), String> {
    let scale = a.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    let asymmetry = (a - a.transpose())
        .iter()
        .fold(0.0f64, |s, x| s.max(x.abs()));
    if asymmetry > 1e-12 * scale {
        return Err(format!("asymmetric by {asymmetry:e} of {scale:e}"));
    }
    a.clone()
        .cholesky()
        .map(|_| ())
        .ok_or_else(|| "not positive definite".to_string())
}

/// The matrices along the path of `case` (every `stride`-th grid wind) by the generated kernel.
fn matrices_along(case: &Case, stride: usize) -> Vec<(f64, Matrices)> {
    let assembler = GeneratedAssembler::new(&case.trial).expect("a catalogue set");
    let analysis = CaseAnalysis::new(case, &assembler).expect("a valid case has a path");
    analysis
        .path()
        .grid()
        .step_by(stride)
        .map(|(p, m)| (p.state.wind, m.clone()))
        .collect()
}

/// `case` with its in-plane and out-of-plane functions each listed in reverse.
fn reversed(case: &Case) -> Case {
    let mut other = case.clone();
    other.trial = TrialSet {
        in_plane: case.trial.in_plane.iter().rev().copied().collect(),
        out_of_plane: case.trial.out_of_plane.iter().rev().copied().collect(),
    };
    other
}

/// The critical winds of `case` with and without `H`, in path order.
fn critical_winds(case: &Case) -> Vec<f64> {
    let assembler = GeneratedAssembler::new(&case.trial).expect("a catalogue set");
    let analysis = CaseAnalysis::new(case, &assembler).expect("a path");
    Circulatory::BOTH
        .into_iter()
        .flat_map(|c| {
            analysis
                .analyse(c, &|| {})
                .expect("an analysis")
                .critical
                .into_iter()
                .map(|h| h.wind)
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn mass_is_symmetric_positive_definite_and_stiffness_at_rest_too(draws in draws()) {
        let case = case_of(&draws);
        let along = matrices_along(&case, 17);
        for (wind, m) in &along {
            symmetric_positive_definite(&m.m).map_err(|e| TestCaseError::fail(format!("M at U = {wind}: {e}")))?;
        }
        let (wind, at_rest) = &along[0];
        prop_assert_eq!(*wind, 0.0);
        symmetric_positive_definite(&at_rest.k).map_err(|e| TestCaseError::fail(format!("K at U = 0: {e}")))?;
    }

    #[test]
    fn at_rest_the_eigenvalues_are_the_damped_modal_ones(draws in draws()) {
        let case = case_of(&draws);
        let assembler = GeneratedAssembler::new(&case.trial).expect("a catalogue set");
        let analysis = CaseAnalysis::new(&case, &assembler).expect("a path");
        let (point, matrices) = analysis.path().grid().next().expect("the grid starts at U = 0");
        prop_assert_eq!(point.state.wind, 0.0);
        let xi = case.cable.damping;
        let mut expected: Vec<Complex<f64>> = case
            .trial
            .functions()
            .iter()
            .flat_map(|&f| {
                let omega = trial::omega(f, &point.inputs);
                let damped = omega * (1.0 - xi * xi).sqrt();
                [Complex::new(-xi * omega, damped), Complex::new(-xi * omega, -damped)]
            })
            .collect();
        let mut ours = eigenvalues(matrices, Circulatory::Kept).expect("spectrum").values;
        let order = |a: &Complex<f64>, b: &Complex<f64>| b.im.total_cmp(&a.im);
        expected.sort_by(order);
        ours.sort_by(order);
        let scale = expected.iter().map(|l| l.norm()).fold(0.0, f64::max);
        for (a, b) in ours.iter().zip(&expected) {
            prop_assert!((a - b).norm() <= 1e-9 * scale, "{} against {}", a, b);
        }
    }

    #[test]
    fn generated_kernels_equal_the_reference(draws in draws()) {
        let case = case_of(&draws);
        let generated = GeneratedAssembler::new(&case.trial).expect("a catalogue set");
        let reference = ReferenceAssembler::new(case.trial.clone());
        let analysis = CaseAnalysis::new(&case, &generated).expect("a path");
        let grid: Vec<_> = analysis.path().grid().collect();
        for (point, _) in [grid[0], grid[grid.len() / 2], grid[grid.len() - 1]] {
            let ours = harness::row_major(&generated.assemble(&point.inputs).expect("generated"));
            let theirs = harness::row_major(&reference.assemble(&point.inputs).expect("reference"));
            for (name, (a, b)) in ["M", "C", "K", "H"].iter().zip(ours.iter().zip(&theirs)) {
                let error = harness::relative_error(a, b);
                prop_assert!(error <= 1e-9, "{} at U = {}: {:e}", name, point.state.wind, error);
            }
        }
    }

    #[test]
    fn critical_speeds_do_not_depend_on_the_order_of_the_trial_functions(draws in draws()) {
        let case = case_of(&draws);
        let ours = critical_winds(&case);
        let theirs = critical_winds(&reversed(&case));
        prop_assert_eq!(ours.len(), theirs.len());
        for (a, b) in ours.iter().zip(&theirs) {
            prop_assert!((a - b).abs() <= 1e-9 * a.abs().max(1.0), "{} against {}", a, b);
        }
    }
}
