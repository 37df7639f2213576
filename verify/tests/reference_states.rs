//! The reference state against the independent values of `tests/reference/` (their
//! provenance is in its README): swing, tension, curvature, sag, `lambda²` and `delta` of the
//! three example cases at every wind the files list, to 1e-8 relative.

use gallop_model::case::Case;
use gallop_model::continuation::equilibria_at;
use gallop_model::section::Section;
use gallop_model::state::state_at;
use std::path::Path;

/// `|a − b| ≤ tol · |b|`, with a message naming the quantity.
fn assert_relative(what: &str, a: f64, b: f64, tol: f64) {
    let err = (a - b).abs() / b.abs();
    assert!(
        err <= tol,
        "{what}: {a} vs {b}, relative error {err:e} > {tol:e}"
    );
}

/// The independent reference values, in the repository.
fn reference_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference")
}

// Protects the whole state pipeline (swing by continuation, load, prestress, groups) against
// the independent reference values of the three example cases, to 1e-8 relative.
#[test]
fn states_match_the_reference_files() {
    let cases = [
        ("cs1-basic", Section::cs1_like(), 1.8, 6.18),
        ("cs2-basic", Section::cs2_like(), 2.0, 6.18),
        ("cs2-d3", Section::cs2_like(), 2.0, 3.0),
    ];
    for (name, section, mass, sag) in cases {
        let file = reference_dir().join(format!("{name}.json"));
        let text = std::fs::read_to_string(&file)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
        let json: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
        let case = Case::sample(section, mass, sag);
        let states = json["state"].as_array().expect("a `state` array");
        assert!(!states.is_empty());
        for expected in states {
            let field = |k: &str| expected[k].as_f64().expect("a number");
            let wind = field("wind");
            let eq = equilibria_at(&case, wind).expect("an equilibrium");
            assert_eq!(eq.phi.len(), 1, "{name} at {wind} m/s: {:?}", eq.phi);
            let s = state_at(&case, wind, eq.phi[0]).expect("a state");
            let label = |k: &str| format!("{name} at {wind} m/s: {k}");
            if field("phi_deg") == 0.0 {
                assert_eq!(s.phi, 0.0, "{}", label("phi_deg"));
            } else {
                assert_relative(
                    &label("phi_deg"),
                    s.phi.to_degrees(),
                    field("phi_deg"),
                    1e-8,
                );
            }
            assert_relative(&label("tension"), s.tension, field("tension"), 1e-8);
            assert_relative(&label("kappa"), s.kappa, field("kappa"), 1e-8);
            assert_relative(&label("sag"), s.sag, field("sag"), 1e-8);
            assert_relative(&label("lambda2"), s.lambda2, field("lambda2"), 1e-8);
            assert_relative(&label("delta"), s.delta, field("delta"), 1e-8);
        }
    }
}
