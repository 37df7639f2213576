//! End-to-end tests of `gallop complete` and of the complete-model files of `analyse`
//! (docs/model.md §8): the JSON keys scripts rely on, the figures of docs/model.md §8 as the
//! command line reports them, and bad input.

mod common;

use common::{fails_naming, gallop, json};
use serde_json::Value;
use std::sync::OnceLock;

/// `gallop complete examples/NAME.toml --format json`, run once per test binary.
fn complete(name: &'static str) -> &'static Value {
    static CS2_D3: OnceLock<Value> = OnceLock::new();
    static CS1_BASIC: OnceLock<Value> = OnceLock::new();
    let cell = match name {
        "cs2-d3" => &CS2_D3,
        "cs1-basic" => &CS1_BASIC,
        _ => panic!("no cached run for {name}"),
    };
    cell.get_or_init(|| {
        json(&[
            "complete",
            &format!("examples/{name}.toml"),
            "--format",
            "json",
        ])
    })
}

/// A finite number.
fn num(v: &Value, at: &str) -> f64 {
    let x = v
        .pointer(at)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{at} is not a number: {:?}", v.pointer(at)));
    assert!(x.is_finite(), "{at} = {x}");
    x
}

/// An array of finite numbers.
fn numbers(v: &Value, at: &str) -> Vec<f64> {
    let a = v
        .pointer(at)
        .and_then(Value::as_array)
        .unwrap_or_else(|| panic!("{at} is not an array"));
    a.iter().map(|x| num(x, "")).collect()
}

/// A profile object `{s, w, theta, kappa2}` of equal-length arrays of numbers; its length.
fn profile(v: &Value, at: &str) -> usize {
    let n = numbers(v, &format!("{at}/s")).len();
    assert!(n > 10, "{at}/s has {n} points");
    for field in ["w", "theta", "kappa2"] {
        assert_eq!(
            numbers(v, &format!("{at}/{field}")).len(),
            n,
            "{at}/{field}"
        );
    }
    n
}

/// Asserts every key of the `complete` document with its type (the documented list and the
/// additions documented in src/complete_report.rs); `trial_out` out-of-plane functions.
fn assert_contract(v: &Value, trial_out: usize) {
    num(v, "/wind");
    // static
    num(v, "/static/load");
    assert!(
        v.pointer("/static/load_source")
            .is_some_and(Value::is_string)
    );
    let n = profile(v, "/static/complete");
    assert_eq!(profile(v, "/static/reduced"), n);
    for key in ["margin", "w", "theta", "kappa2"] {
        num(v, &format!("/static/agreement/{key}"));
    }
    for key in [
        "expected",
        "measured",
        "complete_at_support",
        "reduced_at_support",
    ] {
        num(v, &format!("/static/boundary_layer/{key}"));
    }
    // modes
    for key in ["omega_complete", "omega_reduced", "relative_difference"] {
        assert_eq!(numbers(v, &format!("/modes/{key}")).len(), 2, "{key}");
    }
    num(v, "/modes/omega_twist");
    num(v, "/modes/omega_twist_estimate");
    let shapes = v["modes"]["shapes"].as_array().expect("modes.shapes");
    assert_eq!(shapes.len(), 2);
    for i in 0..2 {
        let at = format!("/modes/shapes/{i}");
        num(v, &format!("{at}/omega"));
        num(v, &format!("{at}/w_share"));
        assert_eq!(
            v.pointer(&format!("{at}/half_waves")),
            Some(&Value::from(i + 1))
        );
        profile(v, &format!("{at}/complete"));
        profile(v, &format!("{at}/reduced"));
        num(v, &format!("{at}/agreement/w"));
    }
    profile(v, "/modes/twist/complete");
    assert!(v["modes"]["twist"]["reduced"].is_null());
    // critical (both cases lose stability on their grid, so every value is a number)
    for key in [
        "wind_galerkin",
        "wind_complete",
        "wind_complete_quasi_static",
        "wind_galerkin_no_circulatory",
        "wind_complete_no_circulatory",
        "relative_difference",
        "relative_difference_quasi_static",
        "relative_difference_no_circulatory",
        "polar_inertia",
        "polar_inertia_quasi_static",
    ] {
        num(v, &format!("/critical/{key}"));
    }
    let runs = v["critical"]["runs"].as_array().expect("critical.runs");
    let settings: Vec<&str> = runs.iter().filter_map(|r| r["setting"].as_str()).collect();
    assert_eq!(settings, ["default", "quasi_static", "no_circulatory"]);
    for r in runs {
        assert!(r["with_circulatory"].is_boolean() && r["error"].is_null());
        assert_eq!(r["kind"], "loses");
        for key in ["wind", "galerkin_wind", "frequency", "galerkin_mac"] {
            num(r, &format!("/{key}"));
        }
        assert!(r["dofs"].as_u64().is_some_and(|d| d > 100));
    }
    let m = numbers(v, "/critical/mode/s").len();
    for key in ["v", "w", "theta"] {
        for part in ["re", "im", "galerkin_re", "galerkin_im"] {
            let at = format!("/critical/mode/{key}_{part}");
            assert_eq!(numbers(v, &at).len(), m, "{at}");
        }
    }
    // the checks of docs/model.md §8
    num(v, "/self_adjointness_ratio");
    num(v, "/self_adjointness_ratio_span");
    assert_eq!(numbers(v, "/twist_inertia_ratio").len(), trial_out);
    let warnings = v["warnings"].as_array().expect("warnings");
    assert!(warnings.iter().all(Value::is_string));
    // grid
    for key in ["points", "dofs", "critical_points", "critical_dofs"] {
        assert!(v["grid"][key].as_u64().is_some(), "grid.{key}");
    }
    for key in [
        "first_element",
        "growth",
        "max_element",
        "boundary_layer_length",
    ] {
        num(v, &format!("/grid/{key}"));
    }
    let points = numbers(v, "/grid/convergence/points");
    assert!(points.len() == 2 && points[1] > points[0]);
    for key in ["w", "theta", "kappa2"] {
        num(v, &format!("/grid/convergence/{key}"));
    }
}

// Protects the JSON contract of `complete` (its documented keys, with their types) for cs2-d3.
#[test]
fn complete_contract_cs2_d3() {
    assert_contract(complete("cs2-d3"), 1);
}

// Protects the JSON contract of `complete` for cs1-basic (the sample cable).
#[test]
fn complete_contract_cs1_basic() {
    assert_contract(complete("cs1-basic"), 1);
}

// Protects docs/model.md §8's frequencies as `complete` reports them: the sample cable's first two
// out-of-plane frequencies within 0.2 % between the models and of 1.3994 / 2.7988 rad/s, with
// both self-adjointness ratios below 1e-6 and the twist-inertia warning (ratio 0.33 > 0.1).
#[test]
fn sample_cable_frequencies_agree_between_the_models() {
    let v = complete("cs1-basic");
    let complete = numbers(v, "/modes/omega_complete");
    let reduced = numbers(v, "/modes/omega_reduced");
    for (i, paper) in [1.3994, 2.7988].into_iter().enumerate() {
        assert!((complete[i] / reduced[i] - 1.0).abs() < 2e-3, "{i}");
        assert!((complete[i] / paper - 1.0).abs() < 2e-3, "{}", complete[i]);
        assert!((reduced[i] / paper - 1.0).abs() < 2e-3, "{}", reduced[i]);
    }
    assert!(num(v, "/self_adjointness_ratio") < 1e-6);
    assert!(num(v, "/self_adjointness_ratio_span") < 1e-6);
    let ratio = numbers(v, "/twist_inertia_ratio")[0];
    assert!((ratio - 0.33).abs() < 0.005, "{ratio}");
    let warnings = v["warnings"].as_array().expect("warnings");
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().is_some_and(|w| w.contains("w1")))
    );
}

// Protects docs/model.md §8's critical speeds for CS2-like d0 = 3 m, {sym1; w1}, as `complete`
// reports them: quasi-static twist within 0.02 % of Galerkin, H neglected within 1e-5, and the
// paper's J1 = 1.686e-4 kg m raising the critical speed to the independent 6.43814 m/s
// (tests/reference), +2.34 %.
#[test]
fn cs2_d3_critical_speeds_against_galerkin() {
    let v = complete("cs2-d3");
    let galerkin = num(v, "/critical/wind_galerkin");
    assert!((galerkin / 6.291088 - 1.0).abs() < 1e-6, "{galerkin}");
    let quasi = num(v, "/critical/wind_complete_quasi_static");
    assert!((quasi / galerkin - 1.0).abs() < 2e-4, "{quasi}");
    let no_h = num(v, "/critical/wind_complete_no_circulatory");
    let galerkin_no_h = num(v, "/critical/wind_galerkin_no_circulatory");
    assert!(
        (no_h / galerkin_no_h - 1.0).abs() < 1e-5,
        "{no_h} vs {galerkin_no_h}"
    );
    let default = num(v, "/critical/wind_complete");
    assert!((default - 6.43814).abs() < 1e-5, "{default}");
    let difference = num(v, "/critical/relative_difference");
    assert!((default / galerkin - 1.0 - difference).abs() < 1e-12);
    assert!((difference - 0.0234).abs() < 5e-4, "{difference}");
    assert_eq!(v["critical"]["polar_inertia_assumed"], false);
    let j1 = num(v, "/critical/polar_inertia");
    assert!((num(v, "/critical/polar_inertia_quasi_static") / j1 - 1e-3).abs() < 1e-15);
    let warnings = v["warnings"].as_array().expect("warnings");
    assert!(
        warnings.iter().any(|w| w
            .as_str()
            .is_some_and(|w| w.contains("twist-inertia ratio"))),
        "docs/model.md §8's warning (ratio 2.86 > 0.1): {warnings:?}"
    );
}

// Protects the readable table: it names the models and prints the critical speeds that the
// JSON document holds.
#[test]
fn complete_table_is_readable() {
    let out = gallop(&["complete", "examples/cs2-d3.toml"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let table = String::from_utf8(out.stdout).expect("utf-8");
    let galerkin = num(complete("cs2-d3"), "/critical/wind_galerkin");
    assert!(table.contains("complete model vs reduced model"), "{table}");
    assert!(table.contains(&format!("{galerkin:.6} m/s")), "{table}");
    assert!(table.contains("out-of-plane mode 2"), "{table}");
}

// Protects `analyse`'s complete-model files: complete.json (the same document as `complete`),
// the SVG plots of Figs. 3–5 and of the critical speed against J1, the J1 table, and the
// summary's complete-model section.
#[test]
fn analyse_writes_the_complete_model_files() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("cs2-d3");
    let run = gallop(&[
        "analyse",
        "examples/cs2-d3.toml",
        "--out",
        out.to_str().expect("path"),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(out.join("complete.json")).expect("complete.json");
    let document: Value = serde_json::from_str(&text).expect("JSON");
    assert_eq!(&document, complete("cs2-d3"));
    let mut svgs = vec![
        "complete_critical_vs_j1.svg".to_string(),
        "complete_critical_mode_v.svg".into(),
        "complete_critical_mode_w.svg".into(),
        "complete_critical_mode_theta.svg".into(),
    ];
    for field in ["w", "theta", "kappa2"] {
        svgs.push(format!("complete_static_{field}.svg"));
        svgs.push(format!("complete_mode_1_{field}.svg"));
        svgs.push(format!("complete_mode_2_{field}.svg"));
    }
    for f in &svgs {
        let svg = std::fs::read_to_string(out.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(
            svg.starts_with("<svg") && svg.contains("<circle"),
            "{f}: dots"
        );
    }
    let table = std::fs::read_to_string(out.join("complete_polar_inertia.csv")).expect("csv");
    let rows: Vec<&str> = table.lines().collect();
    assert!(rows[0].starts_with("j1_factor,polar_inertia,wind"));
    assert_eq!(rows.len(), 7, "six J1 values: {table}");
    let summary = std::fs::read_to_string(out.join("summary.txt")).expect("summary");
    assert!(
        summary.contains("complete model (docs/model.md §8"),
        "{summary}"
    );
    assert!(summary.contains("critical speed against J1"), "{summary}");
    assert!(summary.contains("complete.json"), "file list: {summary}");
}

// Protects bad input: a negative wind, a zero load and the csv format are each refused with one
// sentence naming them, nothing on stdout.
#[test]
fn bad_input_is_one_sentence() {
    fails_naming(
        &["complete", "examples/cs2-d3.toml", "--wind", "-1"],
        "--wind",
    );
    fails_naming(
        &["complete", "examples/cs2-d3.toml", "--load", "0"],
        "--load",
    );
    fails_naming(
        &["complete", "examples/cs2-d3.toml", "--format", "csv"],
        "csv",
    );
    fails_naming(&["complete", "examples/missing.toml"], "missing.toml");
}

// Protects the assumed polar inertia (docs/model.md §8): a case without `polar_inertia` is
// analysed with J1 = m D²/8, and the output says it was assumed (a key and a warning).
#[test]
fn an_absent_polar_inertia_is_assumed_and_said_so() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let text = std::fs::read_to_string(common::root().join("examples/cs2-d3.toml"))
        .expect("example")
        .lines()
        .filter(|l| !l.starts_with("polar_inertia"))
        .collect::<Vec<_>>()
        .join("\n");
    let path = dir.path().join("no-j1.toml");
    std::fs::write(&path, text).expect("write the case");
    let v = json(&["complete", path.to_str().expect("path"), "--format", "json"]);
    assert_eq!(v["critical"]["polar_inertia_assumed"], true);
    let j1 = num(&v, "/critical/polar_inertia");
    assert!((j1 - 2.0 * 0.0281 * 0.0281 / 8.0).abs() < 1e-18, "{j1}");
    let warnings = v["warnings"].as_array().expect("warnings");
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().is_some_and(|w| w.contains("was assumed"))),
        "{warnings:?}"
    );
}

/// The paths of every `null` and every non-finite number of a JSON document.
fn nulls_and_non_finite(v: &Value, path: String, nulls: &mut Vec<String>, bad: &mut Vec<String>) {
    match v {
        Value::Null => nulls.push(path),
        Value::Number(n) if !n.as_f64().is_some_and(f64::is_finite) => bad.push(path),
        Value::Object(map) => {
            for (k, x) in map {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                nulls_and_non_finite(x, p, nulls, bad);
            }
        }
        Value::Array(items) => {
            for (i, x) in items.iter().enumerate() {
                nulls_and_non_finite(x, format!("{path}[{i}]"), nulls, bad);
            }
        }
        _ => {}
    }
}

// Protects the item-by-item check on cables where one item cannot be computed (each a case of
// the parameter box on which the check once failed whole, tests/cases/complete-*.toml): the
// command exits 0, every number it gives is finite, every `null` has its reason in `why`, the
// item at fault says why (no solution of the torqued reduced model; the twist spread over
// the bending modes) and the twist mode above the lowest modes is found near its estimate.
#[test]
fn an_item_that_cannot_be_computed_says_why_and_takes_nothing_with_it() {
    for (file, item, needle) in [
        (
            "complete-adjoint-na",
            "self_adjointness_ratio",
            "GJ − (EI + GJ)² kappa² / T",
        ),
        (
            "complete-twist-spread",
            "modes.twist",
            "spread over the bending modes",
        ),
        ("complete-twist-high", "", ""),
    ] {
        let v = json(&[
            "complete",
            &format!("tests/cases/{file}.toml"),
            "--format",
            "json",
        ]);
        let (mut nulls, mut bad) = (Vec::new(), Vec::new());
        nulls_and_non_finite(&v, String::new(), &mut nulls, &mut bad);
        assert!(bad.is_empty(), "{file}: not finite: {bad:?}");
        let why = v["why"].as_object().expect("why");
        for path in &nulls {
            assert!(
                why.contains_key(path),
                "{file}: {path} is null without a reason"
            );
        }
        if item.is_empty() {
            let twist = num(&v, "/modes/omega_twist");
            let estimate = num(&v, "/modes/omega_twist_estimate");
            assert!(
                (twist / estimate - 1.0).abs() < 0.05,
                "{twist} vs {estimate}"
            );
        } else {
            let reason = why[item].as_str().expect("a reason for the item");
            assert!(reason.contains(needle), "{file}: {reason}");
        }
        assert!(
            num(&v, "/modes/omega_complete/0") > 0.0,
            "{file}: the modes are still there"
        );
        let table = gallop(&["complete", &format!("tests/cases/{file}.toml")]);
        assert!(table.status.success());
        if !needle.is_empty() {
            assert!(String::from_utf8_lossy(&table.stdout).contains(needle));
        }
    }
}

// Protects the model's limit in the complete-model check: where the path leaves the model on
// the wind grid (tests/cases/complete-model-limit.toml, at 50.2 m/s), the Galerkin and complete
// critical speeds below it are still computed and the command exits 0.
#[test]
fn the_critical_speeds_below_the_models_limit_are_computed() {
    let v = json(&[
        "complete",
        "tests/cases/complete-model-limit.toml",
        "--format",
        "json",
    ]);
    let galerkin = num(&v, "/critical/wind_galerkin");
    let complete = num(&v, "/critical/wind_complete");
    assert!((galerkin - 11.793013).abs() < 1e-5, "{galerkin}");
    assert!(complete > galerkin && complete < 50.0, "{complete}");
}

// Protects the static item of the library's report against a load too large for double
// precision (the command line refuses a `--load` above 1e6 N/m before it gets there): not NaN
// with a perfect agreement, but not computed, with its reason.
#[test]
fn a_load_beyond_double_precision_is_not_a_perfect_agreement() {
    let case = gallop_model::Case::from_path(&common::root().join("examples/cs2-d3.toml"))
        .expect("example case");
    let chosen = gallop::assemblers::choose(&case.trial, None).expect("an assembler");
    let report =
        gallop::analyse::complete_report(&case, &chosen, 0.0, Some(1e300)).expect("a report");
    let report = serde_json::to_value(&report).expect("JSON");
    assert!(report["static"].is_null(), "{}", report["static"]);
    assert_eq!(
        report["why"]["static"],
        "`static load b3` is 1e300: it is too large: the static response to it is not finite in double precision"
    );
}
