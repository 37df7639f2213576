//! `gallop map` end to end (docs/cli.md): the JSON document and its keys, CSV, the folder of
//! `--out`, and the errors of a bad request.

mod common;

use common::{fails_naming, gallop, json, root};

// Protects the keys of `map --format json`: the parameter, the seed grid, and per setting of
// H an array of curves, each with its bifurcation, ends and points of value, wind, frequency;
// the curves' points lie in the range and the wind grid.
#[test]
fn the_json_document_has_the_documented_keys() {
    let v = json(&[
        "map",
        "examples/cs2-d3.toml",
        "--vary",
        "damping",
        "--from",
        "0.003",
        "--to",
        "0.006",
        "--points",
        "8",
        "--format",
        "json",
    ]);
    assert_eq!(v["parameter"], "damping");
    assert_eq!(v["seeds"]["count"], 5);
    assert_eq!(v["seeds"]["values"].as_array().map(Vec::len), Some(5));
    let mut points = 0;
    for key in ["with_circulatory", "without_circulatory"] {
        let curves = v[key].as_array().expect("an array of curves");
        assert!(!curves.is_empty(), "{key}");
        for c in curves {
            assert!(["hopf", "fold"].contains(&c["bifurcation"].as_str().expect("bifurcation")));
            assert_eq!(c["ends"].as_array().map(Vec::len), Some(2));
            for p in c["points"].as_array().expect("points") {
                let value = p["value"].as_f64().expect("value");
                let wind = p["wind"].as_f64().expect("wind");
                assert!(p["frequency"].as_f64().is_some_and(|f| f > 0.0));
                assert!((0.003..=0.006).contains(&value), "{value}");
                assert!((0.0..=25.0).contains(&wind), "{wind}");
                points += 1;
            }
        }
    }
    assert!(points > 20);
}

// Protects `--out`: the folder holds map.json (the same document as stdout), map.csv (one row
// per point) and map.svg.
#[test]
fn out_writes_json_csv_and_svg() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("map");
    let args = [
        "map",
        "examples/cs2-d3.toml",
        "--vary",
        "sag",
        "--from",
        "2",
        "--to",
        "10",
        "--points",
        "20",
        "--format",
        "json",
        "--out",
    ];
    let mut all: Vec<&str> = args.to_vec();
    let out_text = out.to_string_lossy().into_owned();
    all.push(&out_text);
    let stdout = json(&all);
    let file: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("map.json")).expect("map.json"))
            .expect("JSON");
    assert_eq!(file, stdout);
    let csv = std::fs::read_to_string(out.join("map.csv")).expect("map.csv");
    let rows = csv.lines().count() - 1;
    let points: usize = ["with_circulatory", "without_circulatory"]
        .iter()
        .flat_map(|k| stdout[*k].as_array().expect("curves"))
        .map(|c| c["points"].as_array().map_or(0, Vec::len))
        .sum();
    assert_eq!(rows, points);
    assert!(csv.starts_with("circulatory,curve,bifurcation,sag,wind,frequency,kind,phi_deg"));
    let svg = std::fs::read_to_string(out.join("map.svg")).expect("map.svg");
    assert!(svg.starts_with("<svg") && svg.contains("</svg>"));
}

// Protects the errors of a bad request: one sentence naming the option or the parameter, a
// non-zero exit and nothing on stdout.
#[test]
fn bad_requests_name_the_option() {
    let case = root().join("examples/cs2-d3.toml");
    let case = case.to_string_lossy();
    fails_naming(
        &[
            "map",
            &case,
            "--vary",
            "stiffness",
            "--from",
            "1",
            "--to",
            "2",
        ],
        "stiffness",
    );
    fails_naming(
        &["map", &case, "--vary", "sag", "--from", "5", "--to", "2"],
        "--to",
    );
    fails_naming(
        &[
            "map", &case, "--vary", "sag", "--from", "1", "--to", "2", "--points", "1",
        ],
        "--points",
    );
    fails_naming(
        &["map", &case, "--vary", "sag", "--from", "-1", "--to", "2"],
        "cable.sag",
    );
    let out = gallop(&["map", &case, "--vary", "sag", "--from", "1"]);
    assert!(!out.status.success());
}
