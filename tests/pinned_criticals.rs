//! Every bundled example's `gallop critical --format json` against the document pinned in
//! `tests/pinned/criticals.json` (its provenance is in the file; tests/pinned/README.md says
//! how it is written and why these tolerances): speed-ups of the path, the spectra or the
//! refinement must leave every result where it was.

mod common;

use common::{json, root};
use serde_json::Value;

/// Relative tolerance of every number, of `max(|a|, |b|)`.
const RELATIVE: f64 = 1e-10;

/// Every difference of `ours` from `pinned` below `at` (a JSON path), as sentences.
fn differences(at: &str, pinned: &Value, ours: &Value, found: &mut Vec<String>) {
    match (pinned, ours) {
        (Value::Object(p), Value::Object(o)) => {
            let (pk, ok): (Vec<_>, Vec<_>) = (p.keys().collect(), o.keys().collect());
            if pk != ok {
                found.push(format!("{at}: keys {ok:?}, pinned {pk:?}"));
                return;
            }
            for (key, value) in p {
                differences(&format!("{at}.{key}"), value, &o[key], found);
            }
        }
        (Value::Array(p), Value::Array(o)) => {
            if p.len() != o.len() {
                found.push(format!("{at}: {} entries, pinned {}", o.len(), p.len()));
                return;
            }
            for (i, (a, b)) in p.iter().zip(o).enumerate() {
                differences(&format!("{at}[{i}]"), a, b, found);
            }
        }
        (Value::Number(p), Value::Number(o)) if p.is_f64() || o.is_f64() => {
            let (a, b) = (
                p.as_f64().unwrap_or(f64::NAN),
                o.as_f64().unwrap_or(f64::NAN),
            );
            let bound = RELATIVE * a.abs().max(b.abs());
            if (a - b).abs() > bound {
                found.push(format!(
                    "{at}: {b:e}, pinned {a:e} (off by {:.1e})",
                    (a - b).abs()
                ));
            }
        }
        _ if pinned == ours => {}
        _ => found.push(format!("{at}: {ours}, pinned {pinned}")),
    }
}

// Protects the results of every bundled example against changes meant only to make them
// faster: the same crossings (kinds, branches, bifurcations, folds, trial set, assembler) and
// the same numbers to 1e-10 relative.
#[test]
fn every_bundled_example_gives_its_pinned_critical_document() {
    let text = std::fs::read_to_string(root().join("tests/pinned/criticals.json"))
        .expect("tests/pinned/criticals.json");
    let pinned: Value = serde_json::from_str(&text).expect("pinned JSON");
    let documents = pinned["documents"].as_object().expect("documents");
    let mut bundled: Vec<String> = ["examples", "examples/paper"]
        .iter()
        .flat_map(|dir| std::fs::read_dir(root().join(dir)).expect("examples"))
        .map(|entry| entry.expect("entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "toml"))
        .map(|path| {
            path.strip_prefix(root())
                .expect("inside the root")
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    bundled.sort();
    let mut listed: Vec<&String> = documents.keys().collect();
    listed.sort();
    assert_eq!(
        listed.iter().map(|s| s.as_str()).collect::<Vec<_>>(),
        bundled,
        "every bundled example is pinned, and only those: run scripts/pin-criticals"
    );
    let mut found = Vec::new();
    for (file, document) in documents {
        let ours = json(&["critical", file, "--format", "json"]);
        differences(file, document, &ours, &mut found);
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

// Protects the comparison itself: a wind or a swing angle moved by 1e-9 of itself, a crossing
// more or fewer, a kind changed, a slope moved by 1e-9 are differences; round-off in the last digits is not.
#[test]
fn the_comparison_finds_moved_results_and_passes_round_off() {
    let pinned = serde_json::json!({"with_circulatory": [
        {"wind": 6.291088226077103, "kind": "loses", "phi_deg": -2.08,
         "growth_rate_slope": 0.0014416547968337924, "branch": 1}
    ]});
    let varied = |key: &str, value: Value| {
        let mut ours = pinned.clone();
        ours["with_circulatory"][0][key] = value;
        let mut found = Vec::new();
        differences("doc", &pinned, &ours, &mut found);
        found
    };
    assert!(varied("wind", (6.291088226077103 * (1.0 + 1e-13)).into()).is_empty());
    assert!(
        varied(
            "growth_rate_slope",
            (0.0014416547968337924 * (1.0 + 1e-13)).into()
        )
        .is_empty()
    );
    assert_eq!(
        varied("wind", (6.291088226077103 * (1.0 + 1e-9)).into()).len(),
        1
    );
    assert_eq!(
        varied(
            "growth_rate_slope",
            (0.0014416547968337924 * (1.0 + 1e-9)).into()
        )
        .len(),
        1
    );
    assert_eq!(varied("phi_deg", (-2.08 * (1.0 + 1e-9)).into()).len(), 1);
    assert_eq!(varied("kind", "regains".into()).len(), 1);
    assert_eq!(varied("branch", 2.into()).len(), 1);
    let mut longer = pinned.clone();
    longer["with_circulatory"]
        .as_array_mut()
        .expect("a list")
        .push(Value::Null);
    let mut found = Vec::new();
    differences("doc", &pinned, &longer, &mut found);
    assert_eq!(found.len(), 1);
}
