//! Tests of the reference state (docs/model.md §3): prestress, sag, Irvine's parameter, the swing
//! residual and the errors, against closed forms and the independent reference values.

use gallop_model::case::Case;

use gallop_model::section::Section;
use gallop_model::state::{
    StateError, no_wind_tension, prestress, state_at, swing_residual, swing_residual_and_slopes,
    unstretched_length,
};

/// A section with polynomial drag and lift (ascending powers of alpha, rad), `theta0 = 0`.
fn polynomial_section(drag: &[f64], lift: &[f64]) -> Section {
    Section::polynomial("test polynomial", drag, lift, 0.0)
}

/// `|a − b| ≤ tol · |b|`, with a message naming the quantity.
fn assert_relative(what: &str, a: f64, b: f64, tol: f64) {
    let err = (a - b).abs() / b.abs();
    assert!(
        err <= tol,
        "{what}: {a} vs {b}, relative error {err:e} > {tol:e}"
    );
}

// Protects the no-wind state of docs/model.md §3.3: T0 = m g l²/(8 d0), the sag comes back, lambda² is
// Irvine's 39.99 of the sample cable (reference 39.994960998497234).
#[test]
fn no_wind_state_of_the_sample_cable() {
    let case = Case::sample(Section::cs1_like(), 1.8, 6.18);
    let s = state_at(&case, 0.0, 0.0).expect("the no-wind state exists");
    let t0 = 1.8 * 9.81 * 267.0 * 267.0 / (8.0 * 6.18);
    assert_relative("T0", no_wind_tension(&case), t0, 1e-15);
    assert_relative("tension", s.tension, t0, 1e-14);
    assert_relative("sag", s.sag, 6.18, 1e-14);
    assert_relative("load", s.load, 1.8 * 9.81, 1e-15);
    assert_relative("kappa", s.kappa, 8.0 * 6.18 / (267.0 * 267.0), 1e-14);
    assert_relative("lambda2", s.lambda2, 39.994960998497234, 1e-12);
    assert_relative("delta", s.delta, 8.0 * 6.18 / 267.0, 1e-14);
    assert_relative("tau", s.tau, t0 / 29.7e6, 1e-14);
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
}

/// The compatibility equation `L0 (1 + T/EA) = l (1 + p² l²/(24 T²))` of docs/model.md §3.3 as
/// `(left, right)`.
fn compatibility_sides(case: &Case, load: f64, tension: f64) -> (f64, f64) {
    let l = case.cable.span;
    let x = load * l / tension;
    (
        unstretched_length(case) * (1.0 + tension / case.cable.ea),
        l * (1.0 + x * x / 24.0),
    )
}

// Protects the prestress solve across Irvine's parameter 1e-3..1e5 (EA varied): it converges,
// meets the compatibility equation to 1e-12, gives back T0 at p0, and tends to the
// inextensible T0 p/p0 for large lambda².
#[test]
fn prestress_solves_the_compatibility_equation_for_every_lambda2() {
    let base = Case::sample(Section::cs1_like(), 1.8, 6.18);
    let t0 = no_wind_tension(&base);
    let p0 = 1.8 * 9.81;
    // lambda² = EA (8 d0/l)² / T0 at no wind.
    let ea_per_lambda2 = t0 / (8.0f64 * 6.18 / 267.0).powi(2);
    for exponent in -3..=5 {
        let lambda2 = 10f64.powi(exponent);
        let mut case = base.clone();
        case.cable.ea = lambda2 * ea_per_lambda2;
        let back = prestress(&case, p0, 0.0).expect("T0 at p0");
        assert_relative(&format!("T0 at lambda² = {lambda2}"), back, t0, 1e-14);
        for factor in [0.3, 0.8, 1.05, 1.7, 4.0] {
            let load = factor * p0;
            let t = prestress(&case, load, 1.0).expect("a prestress");
            let (left, right) = compatibility_sides(&case, load, t);
            assert_relative(
                &format!("compatibility at lambda² = {lambda2}, p = {factor} p0"),
                left,
                right,
                1e-12,
            );
            if exponent == 5 {
                let inextensible = t0 * factor;
                assert_relative("inextensible limit", t, inextensible, 1e-3);
            }
        }
    }
}

// Protects the analytic slopes and the curvature in phi of F (docs/model.md §3.1), including the
// chain rule through gamma = −phi and theta0 ≠ 0, against central differences.
#[test]
fn swing_residual_slopes_match_central_differences() {
    for section in [Section::cs1_like(), Section::cs2_like()] {
        let case = Case::sample(section, 2.0, 6.18);
        for (wind, phi) in [(3.0, -0.05), (12.0, -0.3), (22.0, 0.4), (0.0, 0.2)] {
            let r = swing_residual_and_slopes(&case, wind, phi).expect("analytic section");
            let f = |w: f64, p: f64| swing_residual(&case, w, p).expect("analytic").0;
            let h = 1e-5;
            let d_phi = (f(wind, phi + h) - f(wind, phi - h)) / (2.0 * h);
            let d_wind = (f(wind + h, phi) - f(wind - h, phi)) / (2.0 * h);
            let slope = |p: f64| swing_residual(&case, wind, p).expect("analytic").1;
            let d_phi_phi = (slope(phi + h) - slope(phi - h)) / (2.0 * h);
            let scale = 2.0 * 9.81;
            assert!(
                (r.d_phi_phi - d_phi_phi).abs() <= 1e-7 * scale,
                "{r:?} vs {d_phi_phi}"
            );
            assert!((r.d_phi - d_phi).abs() <= 1e-7 * scale, "{r:?} vs {d_phi}");
            assert!(
                (r.d_wind - d_wind).abs() <= 1e-7 * scale,
                "{r:?} vs {d_wind}"
            );
            assert_eq!(
                swing_residual(&case, wind, phi).unwrap(),
                (r.value, r.d_phi)
            );
        }
    }
}

// Protects the wind check of state_at: negative and NaN winds are BadWind.
#[test]
fn bad_winds_are_errors() {
    let case = Case::sample(Section::cs1_like(), 1.8, 6.18);
    for wind in [-1.0, f64::NAN, f64::INFINITY] {
        let e = state_at(&case, wind, 0.0).expect_err("a bad wind");
        assert!(matches!(e, StateError::BadWind { .. }), "{e}");
    }
}

// Protects NotHanging (docs/model.md §3.2): a section with no drag and lift −3 keeps phi = 0 an
// equilibrium at every wind, and above ~18.5 m/s its lift exceeds the weight, p < 0.
#[test]
fn a_lifting_section_is_not_hanging() {
    let case = Case::sample(polynomial_section(&[0.0], &[-3.0]), 1.8, 6.18);
    let wind = 20.0;
    assert_eq!(swing_residual(&case, wind, 0.0).unwrap().0, 0.0);
    let q = 0.5 * 1.225 * wind * wind * 0.0281;
    match state_at(&case, wind, 0.0) {
        Err(StateError::NotHanging { wind: w, load }) => {
            assert_eq!(w, wind);
            assert_relative("load", load, 1.8 * 9.81 - 3.0 * q, 1e-14);
        }
        other => panic!("expected NotHanging, got {other:?}"),
    }
    let below = state_at(&case, 15.0, 0.0).expect("still hanging at 15 m/s");
    assert!(below.load > 0.0 && below.tension < no_wind_tension(&case));
}

// Protects SwingTooLarge in state_at: a swing of 90° or more is outside the model.
#[test]
fn a_swing_of_ninety_degrees_is_an_error() {
    let case = Case::sample(Section::cs1_like(), 1.8, 6.18);
    for deg in [90.0, -91.0] {
        let e = state_at(&case, 5.0, f64::to_radians(deg)).expect_err("outside the model");
        assert!(
            matches!(e, StateError::SwingTooLarge { wind, .. } if wind == 5.0),
            "{e}"
        );
    }
}

// Protects the validity warnings of paper §3.1: delta > 0.5 and tau > 10 delta³, each one
// sentence, and none for the sample cable.
#[test]
fn validity_warnings_flag_deep_sag_and_large_strain() {
    let deep = Case::sample(Section::cs1_like(), 1.8, 20.0);
    let s = state_at(&deep, 0.0, 0.0).unwrap();
    assert!(s.delta > 0.5);
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
    assert!(s.warnings[0].contains("delta"), "{:?}", s.warnings);
    let taut = Case::sample(Section::cs1_like(), 1.8, 0.5);
    let s = state_at(&taut, 0.0, 0.0).unwrap();
    assert!(s.tau > 10.0 * s.delta.powi(3));
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
    assert!(s.warnings[0].contains("tau"), "{:?}", s.warnings);
}
