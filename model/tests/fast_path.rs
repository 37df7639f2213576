//! The fast path of a sweep: warm-started Irvine roots, roots of the used functions only, and
//! refinement winds landed on the once-traced path, each against the plain path.

use gallop_model::Matrices;
use gallop_model::continuation::{equilibria_at, first_equilibrium_on, trace_path};
use gallop_model::inputs::{Roots, kernel_inputs};
use gallop_model::path::{PathMatrices, at_wind, used_sym_indices};
use gallop_model::trial::irvine_root;
use gallop_model::{Case, GeneratedAssembler, TrialSet};
use std::path::Path;

fn example(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(format!("{name}.toml"));
    Case::from_path(&path).expect("example case")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

// Protects warm-started roots: from a neighbour's root they land on the cold search's root
// (within 4 ulp) over lambda² from 0.01 to 1e4 and all eight indices, also from a guess 1e-9
// off and from a poor one.
#[test]
fn warm_roots_agree_with_cold_ones() {
    let mut lambda2 = 0.01;
    while lambda2 < 1e4 {
        for j in 1..=8 {
            let cold = irvine_root(j, lambda2, None).unwrap();
            let neighbour = irvine_root(j, lambda2 * 1.05, None).unwrap();
            let warm = irvine_root(j, lambda2, Some(neighbour)).unwrap();
            assert!(
                rel(warm, cold) <= 4.0 * f64::EPSILON,
                "j {j} l2 {lambda2}: {warm} {cold}"
            );
            // From a guess as close as an extrapolation along a sweep (the curvature stop).
            let close = irvine_root(j, lambda2, Some(cold * (1.0 + 1e-9))).unwrap();
            assert!(
                rel(close, cold) <= 4.0 * f64::EPSILON,
                "close guess j {j} l2 {lambda2}: {close} {cold}"
            );
            let poor = irvine_root(j, lambda2, Some(f64::from(2 * j) * 3.0)).unwrap();
            assert!(
                rel(poor, cold) <= 4.0 * f64::EPSILON,
                "poor guess j {j} l2 {lambda2}"
            );
        }
        lambda2 *= 1.7;
    }
}

// Protects the used-only inputs: used roots equal kernel_inputs's, the others hold (2j − 1) pi,
// and an index outside 1..=8 is an error naming it.
#[test]
fn used_only_inputs_match_the_full_inputs() {
    let case = example("cs2-d3");
    let point = at_wind(&case, 7.3).unwrap();
    let full = kernel_inputs(&case, &point.state, &point.aero, Roots::all()).unwrap();
    let fast = kernel_inputs(&case, &point.state, &point.aero, Roots::only(&[1, 3])).unwrap();
    for j in 0..8 {
        if j == 0 || j == 2 {
            assert!(rel(fast.sym_roots[j], full.sym_roots[j]) <= 4.0 * f64::EPSILON);
        } else {
            assert_eq!(fast.sym_roots[j], (2 * j + 1) as f64 * std::f64::consts::PI);
        }
    }
    assert_eq!(fast.tension, full.tension);
    let e = kernel_inputs(&case, &point.state, &point.aero, Roots::only(&[9])).unwrap_err();
    assert!(e.to_string().contains("sym<j>"), "{e}");
}

// Protects the used-index list: only sym<j> of the set, in its order.
#[test]
fn used_sym_indices_are_the_sym_functions() {
    let set =
        TrialSet::from_case_fields(&["anti1".into(), "sym3".into(), "sym1".into()], &[1]).unwrap();
    assert_eq!(used_sym_indices(&set), vec![3, 1]);
}

// Protects landing off the grid on the traced path: the same swing as re-tracing from U = 0.
#[test]
fn first_equilibrium_on_the_traced_path_is_the_retraced_one() {
    for name in ["cs2-d3", "cs1-basic"] {
        let case = example(name);
        let path = trace_path(&case, 25.0).unwrap();
        for wind in [0.0, 0.05, 3.333, 6.29108, 12.7, 24.95, 25.0] {
            let fast = first_equilibrium_on(&case, &path, wind).unwrap().unwrap();
            let slow = equilibria_at(&case, wind).unwrap().phi[0];
            assert!(
                (fast - slow).abs() <= 1e-12 * (1.0 + slow.abs()),
                "{name} {wind}"
            );
        }
    }
}

// Protects the matrices of refinement winds: off the grid they equal those of at_wind.
#[test]
fn off_grid_matrices_equal_the_plain_path() {
    let case = example("cs2-d3");
    let generated = GeneratedAssembler::new(&case.trial).unwrap();
    let winds = case.wind.speeds();
    let path = PathMatrices::new(&case, &generated, &winds).unwrap();
    use gallop_model::Assembler;
    for wind in [6.2910882, 10.9015, 0.0333] {
        let mut fast = Matrices::zeros(0);
        path.matrices_at(0, wind, &mut fast).unwrap();
        let slow = generated
            .assemble(&at_wind(&case, wind).unwrap().inputs)
            .unwrap();
        for (a, b) in [
            (&fast.m, &slow.m),
            (&fast.c, &slow.c),
            (&fast.k, &slow.k),
            (&fast.h, &slow.h),
        ] {
            let scale = b.amax().max(f64::MIN_POSITIVE);
            assert!((a - b).amax() <= 1e-12 * scale, "wind {wind}");
        }
    }
    let mut on_grid = Matrices::zeros(0);
    path.matrices_at(0, winds[63], &mut on_grid).unwrap();
    let slow = generated
        .assemble(&at_wind(&case, winds[63]).unwrap().inputs)
        .unwrap();
    assert!((&on_grid.k - &slow.k).amax() <= 1e-12 * slow.k.amax());
}
