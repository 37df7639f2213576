//! End-to-end tests of `gallop state` (docs/cli.md) on the bundled examples: the JSON keys, the
//! sample-cable figures of the paper, and one-sentence errors with a non-zero exit.

mod common;

use common::{gallop, json, root};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number in {v}"))
}

/// Writes a case file into a fresh temporary folder and returns its path.
fn temp_case(text: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("case.toml");
    std::fs::write(&path, text).expect("write case");
    (dir, path)
}

// Protects the paper's sample-cable figures at U = 0 through the whole CLI path (docs/model.md §5, §3):
// w1, w2 at 1.3994 and 2.7988 rad/s, lambda² ≈ 39.99, b1/pi ≈ 2.0087, sag back to 6.18 m.
#[test]
fn sample_cable_at_rest() {
    let text = std::fs::read_to_string(root().join("examples/cs1-basic.toml")).unwrap();
    let text = text.replace("out_of_plane = [1]", "out_of_plane = [1, 2]");
    let (_dir, path) = temp_case(&text);
    let v = json(&[
        "state",
        path.to_str().unwrap(),
        "--wind",
        "0",
        "--format",
        "json",
    ]);
    assert_eq!(num(&v, "phi_deg"), 0.0);
    assert!((num(&v, "sag") - 6.18).abs() < 1e-12);
    assert!(
        (num(&v, "lambda2") - 39.99496).abs() < 1e-4,
        "lambda2 = {}",
        v["lambda2"]
    );
    let w = v["out_of_plane"].as_array().unwrap();
    assert!((num(&w[0], "omega") - 1.3994).abs() < 5e-5, "w1 = {}", w[0]);
    assert!((num(&w[1], "omega") - 2.7988).abs() < 5e-5, "w2 = {}", w[1]);
    let sym1 = &v["in_plane"][0];
    assert_eq!(sym1["name"], "sym1");
    assert!(
        (num(sym1, "b") / std::f64::consts::PI - 2.0087).abs() < 5e-5,
        "b = {}",
        sym1["b"]
    );
}

// Protects the docs/cli.md contract of `state`: every key with its type, for every example.
#[test]
fn state_keys_for_every_example() {
    for case in ["cs1-basic", "cs2-basic", "cs2-d3", "cs2-table"] {
        let file = format!("examples/{case}.toml");
        let v = json(&["state", &file, "--wind", "5", "--format", "json"]);
        for key in [
            "wind", "phi_deg", "tension", "kappa", "sag", "lambda2", "delta", "tau",
        ] {
            assert!(v[key].is_f64(), "{case}: {key} missing or not a number");
        }
        assert!(v["warnings"].is_array(), "{case}: warnings");
        for key in ["c2th", "c2v", "c2w", "c3th", "c3v", "c3w"] {
            assert!(
                v["coefficients"][key].is_f64(),
                "{case}: coefficients.{key}"
            );
        }
        assert!(v["in_plane"][0]["b"].is_f64(), "{case}: sym1 has b");
        assert!(
            v["out_of_plane"][0].get("b").is_none(),
            "{case}: w1 has no b"
        );
        assert_eq!(
            v["section"]["illustrative"], true,
            "{case}: illustrative label"
        );
    }
}

// Protects agreement of the CLI with the independent reference values (tests/reference): the
// state at every listed wind to 1e-8 relative.
#[test]
fn state_matches_the_reference_files() {
    let reference = root().join("tests/reference");
    for case in ["cs1-basic", "cs2-basic", "cs2-d3"] {
        let text = std::fs::read_to_string(reference.join(format!("{case}.json"))).unwrap();
        let refv: Value = serde_json::from_str(&text).unwrap();
        for s in refv["state"].as_array().unwrap() {
            let wind = num(s, "wind").to_string();
            let v = json(&[
                "state",
                &format!("examples/{case}.toml"),
                "--wind",
                &wind,
                "--format",
                "json",
            ]);
            for key in ["phi_deg", "tension", "kappa", "sag", "lambda2", "delta"] {
                let (a, b) = (num(&v, key), num(s, key));
                assert!(
                    (a - b).abs() <= 1e-8 * b.abs().max(1e-12),
                    "{case} U={wind} {key}: {a} vs {b}"
                );
            }
            for key in ["c2th", "c2v", "c2w", "c3th", "c3v", "c3w"] {
                let (a, b) = (num(&v["coefficients"], key), num(&s["coefficients"], key));
                assert!(
                    (a - b).abs() <= 1e-8 * b.abs().max(1e-9),
                    "{case} U={wind} {key}: {a} vs {b}"
                );
            }
            let (a, b) = (num(&v["in_plane"][0], "b"), num(&s["in_plane"][0], "b"));
            assert!((a - b).abs() <= 1e-10 * b, "{case} U={wind} b: {a} vs {b}");
        }
    }
}

/// Runs `gallop state` on a case text and returns (exit success, stdout, stderr).
fn state_of(text: &str, wind: &str) -> (bool, String, String) {
    let (_dir, path) = temp_case(text);
    let out = gallop(&[
        "state",
        path.to_str().unwrap(),
        "--wind",
        wind,
        "--format",
        "json",
    ]);
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn example(name: &str) -> String {
    std::fs::read_to_string(root().join(Path::new("examples").join(name))).unwrap()
}

// Protects the bad-input contract at the CLI: non-zero exit, nothing on stdout, one line on
// stderr naming the field or value at fault.
#[test]
fn bad_input_is_one_sentence_naming_the_field() {
    let base = example("cs1-basic.toml");
    let cases: Vec<(String, &str, &str)> = vec![
        (base.replace("mass = 1.8", "mass = -1.8"), "0", "cable.mass"),
        (base.replace("EA = 29.7e6", "EA = 0.0"), "0", "cable.EA"),
        (
            base.replace("span = 267.0", "span = nan"),
            "0",
            "cable.span",
        ),
        (base.replace("sag = 6.18", "sag = 100.0"), "0", "cable.sag"),
        (
            base.replace("in_plane = [\"sym1\"]", "in_plane = [\"sim1\"]"),
            "0",
            "sim1",
        ),
        (base.replace("[cable]", "[cable]\nspna = 1.0"), "0", "spna"),
        (base.clone(), "-1", "--wind"),
    ];
    for (text, wind, needle) in cases {
        let (ok, stdout, stderr) = state_of(&text, wind);
        assert!(!ok, "{needle}: should fail");
        assert!(
            stdout.is_empty(),
            "{needle}: partial output on stdout: {stdout}"
        );
        assert!(
            stderr.contains(needle),
            "{needle}: error does not name it: {stderr}"
        );
        assert_eq!(
            stderr.trim().lines().count(),
            1,
            "{needle}: not one line: {stderr}"
        );
    }
}
