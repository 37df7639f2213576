//! End-to-end tests of the analyses along the path (docs/cli.md): the keys of every crossing
//! (`bifurcation`, `phi_deg`), `model_limit`, a folded path and a path that leaves the model,
//! as the command line reports them.

mod common;

use common::{gallop, json, root};
use serde_json::Value;

/// A case file in a temporary folder: `examples/NAME.toml` with `edit` applied to its text.
fn edited_example(dir: &tempfile::TempDir, name: &str, edit: impl Fn(String) -> String) -> String {
    let text =
        std::fs::read_to_string(root().join(format!("examples/{name}.toml"))).expect("example");
    let path = dir.path().join(format!("{name}.toml"));
    std::fs::write(&path, edit(text)).expect("write the case");
    path.to_string_lossy().into_owned()
}

// Protects the crossing keys of `critical`: every crossing of every bundled example names its
// bifurcation and the swing of its equilibrium, and `model_limit` is null where the whole grid
// is inside the model.
#[test]
fn every_crossing_names_its_bifurcation_and_swing() {
    for name in ["cs1-basic", "cs2-basic", "cs2-d3", "cs2-table", "fold"] {
        let v = json(&[
            "critical",
            &format!("examples/{name}.toml"),
            "--format",
            "json",
        ]);
        assert_eq!(v["model_limit"], Value::Null, "{name}");
        for key in ["with_circulatory", "without_circulatory"] {
            for p in v[key].as_array().expect("an array") {
                let b = p["bifurcation"].as_str().expect("bifurcation");
                assert!(["hopf", "fold", "divergence"].contains(&b), "{name}: {b}");
                assert!(
                    p["phi_deg"].as_f64().is_some_and(f64::is_finite),
                    "{name}: {p}"
                );
            }
        }
    }
}

// Protects the fold example end to end: `critical` exits 0 and reports the Hopf loss below the
// folds and the static regain at the second fold, and the path's two folds with the swings a
// cable jumps to.
#[test]
fn the_fold_example_runs_end_to_end() {
    let v = json(&["critical", "examples/fold.toml", "--format", "json"]);
    let points = v["with_circulatory"].as_array().expect("an array");
    let kinds: Vec<(&str, &str)> = points
        .iter()
        .map(|p| {
            (
                p["bifurcation"].as_str().unwrap_or(""),
                p["kind"].as_str().unwrap_or(""),
            )
        })
        .collect();
    assert_eq!(kinds, [("hopf", "loses"), ("fold", "regains")]);
    assert_eq!(points[1]["frequency"], 0.0);
    let folds = v["folds"].as_array().expect("folds");
    assert_eq!(folds.len(), 2);
    assert_eq!(folds[0]["reached_by"], "rising");
    assert!(
        folds[0]["jump_to_phi_deg"]
            .as_f64()
            .is_some_and(|p| p < -50.0)
    );
}

// Protects the model's limit at the command line (docs/cli.md): a case whose wind lays the
// cable flat within the grid is analysed up to the limit; `critical` reports it in
// `model_limit` and in its table; `sweep` warns on stderr and stops there; `state` beyond it
// is an error naming the wind.
#[test]
fn a_case_that_leaves_the_model_is_analysed_up_to_its_limit() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let case = edited_example(&dir, "cs1-basic", |t| {
        t.replace(
            "lift = { polynomial = [0.0, -1.60, 0.0, 2.00] }",
            "lift = { polynomial = [-3.0] }",
        )
    });
    let limit_wind = f64::sqrt(1.8 * 9.81 / (3.0 * 0.5 * 1.225 * 0.0281));
    let v = json(&["critical", &case, "--format", "json"]);
    let limit = &v["model_limit"];
    assert_eq!(limit["reason"], "swing");
    assert_eq!(limit["phi_deg"], -90.0);
    let wind = limit["wind"].as_f64().expect("a wind");
    assert!(
        (wind / limit_wind - 1.0).abs() < 1e-8,
        "{wind} vs {limit_wind}"
    );
    let table = gallop(&["critical", &case]);
    assert!(String::from_utf8_lossy(&table.stdout).contains("the model's limit"));
    let sweep = gallop(&["sweep", &case, "--format", "json"]);
    assert!(sweep.status.success());
    let stderr = String::from_utf8_lossy(&sweep.stderr);
    assert!(
        stderr.contains("warning") && stderr.contains("limit"),
        "{stderr}"
    );
    let rows: Value = serde_json::from_slice(&sweep.stdout).expect("rows");
    let rows = rows.as_array().expect("an array");
    assert!(
        rows.iter()
            .all(|r| r["wind"].as_f64().is_some_and(|u| u < limit_wind))
    );
    assert!(rows.len() > 100);
    let beyond = gallop(&["state", &case, "--wind", "30"]);
    assert!(!beyond.status.success());
    let stderr = String::from_utf8_lossy(&beyond.stderr);
    assert!(
        stderr.contains("30") && stderr.contains("beyond the model's limit"),
        "{stderr}"
    );
}
