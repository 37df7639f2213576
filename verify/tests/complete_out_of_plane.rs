//! The complete model's out-of-plane checks of docs/model.md §8 (paper §6.1): static response, normal
//! modes, the non-self-adjointness check and the quasi-static-twist ratio, on the sample cable
//! (`cs1-basic`), the CS2-like `d0 = 3 m` case and a large-sag case outside the theory.

use gallop_complete::*;
use gallop_model::Case;
use gallop_model::ReferenceState;
use gallop_model::continuation::equilibria_at;
use gallop_model::state::state_at;
use std::path::Path;

/// A shipped example case.
fn example(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(name);
    Case::from_path(&path).expect("example case")
}

/// The sample cable with its sag replaced (m).
fn sample_with_sag(sag: f64) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/cs1-basic.toml");
    let text = std::fs::read_to_string(path).expect("example");
    let text = text.replace("sag = 6.18", &format!("sag = {sag}"));
    Case::from_toml_str(&text, Path::new("."), "large sag").expect("case")
}

/// The no-wind reference state of `case`.
fn no_wind(case: &Case) -> ReferenceState {
    let phi = equilibria_at(case, 0.0).expect("path").phi[0];
    state_at(case, 0.0, phi).expect("state")
}

/// The static load of the tests (N/m): about the drag of the sample cable at 10 m/s.
const B3: f64 = 2.0;

// Protects docs/model.md §8's frequency figures: the first two out-of-plane modes of the sample cable
// within 0.2 % of the reduced model and of 1.3994 / 2.7988 rad/s, and equal to the independent
// reference values 1.3994089 / 2.7988827 rad/s (reference/README.md) to their printed digits.
#[test]
fn sample_cable_out_of_plane_frequencies_match_the_reduced_model_and_the_reference() {
    let case = example("cs1-basic.toml");
    let model = CompleteModel::new(&case, &no_wind(&case), Grid::default()).expect("model");
    let modes = model.normal_modes().expect("modes");
    for (i, (paper, reference)) in [(1.3994, 1.3994089), (2.7988, 2.7988827)]
        .into_iter()
        .enumerate()
    {
        let omega = modes.omega_complete[i];
        assert!(modes.relative_difference[i].abs() < 2e-3);
        assert!((omega / paper - 1.0).abs() < 2e-3, "omega {omega}");
        assert!(
            (omega / reference - 1.0).abs() < 1e-7,
            "omega {omega} vs {reference}"
        );
        assert_eq!(modes.shapes[i].half_waves, i + 1);
        assert!(modes.shapes[i].w_share > 0.99);
    }
    // docs/model.md §8: an exact solution gives differences of about 1e-6 and 2e-5.
    assert!(modes.relative_difference[0].abs() < 3e-6);
    assert!((modes.relative_difference[1] - 2e-5).abs() < 1e-5);
}

// Protects the twist mode of docs/model.md §8: θ-dominated, between the two w modes, near
// kappa sqrt(EI/J1) = 2.44 rad/s for the sample cable with the paper's J1 = 1.686e-4 kg m.
#[test]
fn sample_cable_twist_mode_lies_between_the_w_modes_near_kappa_sqrt_ei_over_j1() {
    let case = example("cs1-basic.toml");
    assert_eq!(case.cable.polar_inertia().value, 1.686e-4);
    let model = CompleteModel::new(&case, &no_wind(&case), Grid::default()).expect("model");
    let modes = model.normal_modes().expect("modes");
    let omega_twist = *modes.omega_twist.as_ref().expect("a twist mode");
    let twist = modes.twist.as_ref().expect("a twist mode");
    assert!(omega_twist > modes.omega_complete[0]);
    assert!(omega_twist < modes.omega_complete[1]);
    assert!((omega_twist / 2.44 - 1.0).abs() < 5e-3, "{omega_twist}");
    assert!((omega_twist / modes.omega_twist_estimate - 1.0).abs() < 1e-2);
    assert!(twist.w_share < 1e-3);
}

// Protects the static comparison of docs/model.md §8: away from the supports (beyond 2 m) the models
// agree to about 1e-7 in w, 1e-5 in theta, a few 1e-3 in kappa2 (bounds: twice those).
#[test]
fn sample_cable_static_response_agrees_with_the_reduced_model_away_from_the_supports() {
    let case = example("cs1-basic.toml");
    let model = CompleteModel::new(&case, &no_wind(&case), Grid::default()).expect("model");
    let response = model.static_response(B3).expect("static");
    let a = response.agreement;
    assert!(a.w < 2e-7, "w {}", a.w);
    assert!(a.theta < 2e-5, "theta {}", a.theta);
    assert!(a.kappa2 < 1e-2, "kappa2 {}", a.kappa2);
    // The reduced model's w is exactly b3 s (l − s) / (2T): 0.7 m at mid-span here.
    let mid = response.complete.s.len() / 2;
    assert!((response.complete.s[mid] - 133.5).abs() < 1e-9);
    assert!((response.complete.w[mid] / response.reduced.w[mid] - 1.0).abs() < 1e-7);
}

// Protects the boundary layer of docs/model.md §8: the complete kappa2 vanishes at the supports (the
// natural condition of eq. (8), weakly: it tends to zero as h²), the reduced one does not, and
// the layer decays over sqrt(EI/T).
#[test]
fn sample_cable_boundary_layer_vanishes_at_the_support_and_decays_over_sqrt_ei_over_t() {
    let case = example("cs1-basic.toml");
    let state = no_wind(&case);
    let coarse = CompleteModel::new(&case, &state, Grid::default()).expect("model");
    let fine = CompleteModel::new(&case, &state, Grid::default().refined()).expect("model");
    let [a, b] = [&coarse, &fine].map(|m| m.static_response(B3).expect("static").layer);
    assert!((a.expected - 0.2872).abs() < 1e-4);
    assert!(a.reduced_at_support > 0.5);
    assert!(a.complete_at_support < 1e-3);
    assert!(b.complete_at_support < 0.3 * a.complete_at_support);
    let measured = |l: &gallop_complete::BoundaryLayer| l.measured.expect("a decay length");
    assert!((measured(&a) / a.expected - 1.0).abs() < 3e-2, "{a:?}");
    assert!((measured(&b) / b.expected - 1.0).abs() < 1e-2, "{b:?}");
}

// Protects grid convergence (docs/model.md §8): one refinement changes w and theta far below their
// agreement figures and kappa2 (boundary layer included) below the stated few 1e-3.
#[test]
fn static_response_converges_with_the_grid() {
    let case = example("cs1-basic.toml");
    let model = CompleteModel::new(&case, &no_wind(&case), Grid::default()).expect("model");
    let c = static_convergence(&case, &model, B3).expect("convergence");
    assert!(c.points[1] > c.points[0]);
    assert!(c.w < 1e-9 && c.theta < 1e-8, "{c:?}");
    assert!(c.kappa2 < 5e-3, "{c:?}");
}

// Protects docs/model.md §8's non-self-adjointness check: both ratios below 1e-6, near the stated
// 4.9e-7 (by d) and 1.1e-8 (by l) for the sample cable.
#[test]
fn sample_cable_self_adjointness_ratios_are_below_one_in_a_million() {
    let case = example("cs1-basic.toml");
    let check = self_adjointness(&case, &no_wind(&case)).expect("check");
    assert!(check.ratio_sag < 1e-6 && check.ratio_span < 1e-6);
    assert!(
        (check.ratio_sag / 4.9e-7 - 1.0).abs() < 0.02,
        "{}",
        check.ratio_sag
    );
    assert!(
        (check.ratio_span / 1.1e-8 - 1.0).abs() < 0.03,
        "{}",
        check.ratio_span
    );
}

// Protects the quasi-static-twist ratio of docs/model.md §8: 0.33 for w1 of the sample cable, with the
// warning above 0.1; and, for the paper's J1 = 1.686e-4 kg m, 2.86 for CS2-like d0 = 3 m,
// against the ratio written out here from w1's frequency (pi/l) sqrt(T/m).
#[test]
fn twist_inertia_ratios_and_their_warning() {
    let case = example("cs1-basic.toml");
    let ratios = twist_inertia_ratios(&case, &no_wind(&case)).expect("ratios");
    assert_eq!(ratios.names, ["w1"]);
    assert!(
        (ratios.ratio[0] - 0.33).abs() < 0.005,
        "{}",
        ratios.ratio[0]
    );
    assert_eq!(ratios.warnings.len(), 1);
    let case = example("cs2-d3.toml");
    let state = no_wind(&case);
    let ratios = twist_inertia_ratios(&case, &state).expect("ratios");
    let c = &case.cable;
    let omega_squared = (std::f64::consts::PI / c.span).powi(2) * state.tension / c.mass;
    let expected = 1.686e-4 * omega_squared / (c.ei * state.kappa * state.kappa);
    assert!((expected - 2.86).abs() < 5e-3, "{expected}");
    assert!((ratios.ratio[0] / expected - 1.0).abs() < 1e-12);
    assert!(ratios.ratio[0] > TWIST_INERTIA_WARNING && !ratios.warnings.is_empty());
}

// Protects the behaviour outside the theory: a large-sag cable (delta ≈ 0.51) runs,
// carries the state's warning, and the models drift apart: every static figure is worse than
// for the sample cable, and the self-adjointness ratio by d exceeds 1e-6.
#[test]
fn large_sag_case_runs_and_shows_the_models_drifting_apart() {
    let sample = example("cs1-basic.toml");
    let large = sample_with_sag(17.0);
    let figures = |case: &Case| {
        let state = no_wind(case);
        let model = CompleteModel::new(case, &state, Grid::default()).expect("model");
        let a = model.static_response(B3).expect("static").agreement;
        let r = self_adjointness(case, &state).expect("check");
        (state, a, r)
    };
    let (_, a0, r0) = figures(&sample);
    let (state, a1, r1) = figures(&large);
    assert!(state.delta > 0.5 && state.warnings.iter().any(|w| w.contains("delta")));
    assert!(a1.w > 5.0 * a0.w && a1.theta > 5.0 * a0.theta && a1.kappa2 > a0.kappa2);
    assert!(r1.ratio_sag > 1e-6 && r1.ratio_sag > 5.0 * r0.ratio_sag);
}

// Protects input checks: a zero load and a non-positive polar inertia are refused, named.
#[test]
fn bad_inputs_are_refused_with_a_sentence_naming_them() {
    let case = example("cs1-basic.toml");
    let state = no_wind(&case);
    let model = CompleteModel::new(&case, &state, Grid::default()).expect("model");
    let message = model
        .static_response(0.0)
        .expect_err("zero load")
        .to_string();
    assert!(message.contains("b3"), "{message}");
    let message = CompleteModel::with_polar_inertia(&case, &state, Grid::default(), -1.0)
        .expect_err("negative J1")
        .to_string();
    assert!(message.contains("J1"), "{message}");
}
