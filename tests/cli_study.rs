//! End-to-end tests of `gallop study`: one row per grid point, the cartesian product
//! of two parameters, rows equal to `critical` of the same case, CSV, and bad input.

mod common;

use common::{fails_naming, gallop, json};
use serde_json::Value;

/// The first `loses` and the first `regains` after it of one `critical` list.
fn first_loss_and_regain(list: &Value) -> (Option<f64>, Option<f64>) {
    let points = list.as_array().expect("critical list");
    let loses = points
        .iter()
        .find(|p| p["kind"] == "loses")
        .and_then(|p| p["wind"].as_f64());
    let regains = loses.and_then(|u| {
        points
            .iter()
            .find(|p| p["kind"] == "regains" && p["wind"].as_f64().is_some_and(|w| w > u))
            .and_then(|p| p["wind"].as_f64())
    });
    (loses, regains)
}

// Protects the study's numbers: each row is `critical` of the case with that sag (cs2-basic at
// d0 = 3 m is cs2-d3, at 6.18 m itself), with and without H.
#[test]
fn sag_rows_equal_critical_of_the_same_case() {
    let rows = json(&[
        "study",
        "examples/cs2-basic.toml",
        "--sag",
        "3,6.18",
        "--format",
        "json",
    ]);
    let rows = rows.as_array().expect("rows");
    assert_eq!(rows.len(), 2);
    for (row, case, sag) in [(&rows[0], "cs2-d3", 3.0), (&rows[1], "cs2-basic", 6.18)] {
        assert_eq!(row["sag"].as_f64(), Some(sag));
        assert!(
            row.get("damping").is_none() && row.get("error").is_none(),
            "{row}"
        );
        let critical = json(&[
            "critical",
            &format!("examples/{case}.toml"),
            "--format",
            "json",
        ]);
        for (key, with) in [
            ("with_h", "with_circulatory"),
            ("without_h", "without_circulatory"),
        ] {
            let (loses, regains) = first_loss_and_regain(&critical[with]);
            assert!(loses.is_some() && regains.is_some(), "{case} gallops");
            assert_eq!(row[format!("loses_{key}")].as_f64(), loses, "{case} {key}");
            assert_eq!(
                row[format!("regains_{key}")].as_f64(),
                regains,
                "{case} {key}"
            );
        }
    }
}

// Protects the cartesian product: two lists give every pair, sag outermost, in order.
#[test]
fn two_parameters_make_their_product() {
    let rows = json(&[
        "study",
        "examples/cs2-d3.toml",
        "--damping",
        "0.0044,0.02",
        "--theta0",
        "-47,-44.4",
        "--format",
        "json",
    ]);
    let rows = rows.as_array().expect("rows");
    let pairs: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| {
            (
                r["damping"].as_f64().unwrap(),
                r["theta0_deg"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        pairs,
        [
            (0.0044, -47.0),
            (0.0044, -44.4),
            (0.02, -47.0),
            (0.02, -44.4)
        ]
    );
    // More damping delays the onset of galloping (or removes it): the loss moves up.
    let onset = |r: &Value| r["loses_with_h"].as_f64().unwrap_or(f64::INFINITY);
    assert!(onset(&rows[2]) > onset(&rows[0]) && onset(&rows[3]) > onset(&rows[1]));
}

// Protects the CSV form: a header with the varied parameter and the four speeds, one line per point.
#[test]
fn csv_has_one_line_per_point() {
    let out = gallop(&[
        "study",
        "examples/cs1-basic.toml",
        "--damping",
        "0.0044,0.006,0.5",
        "--format",
        "csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "damping,loses_with_h,regains_with_h,loses_without_h,regains_without_h,model_limit,error"
    );
    assert_eq!(lines.len(), 4);
    // At 50 % damping nothing gallops: empty speed fields, no limit, no error.
    assert_eq!(lines[3], "0.5,,,,,,");
}

// Protects bad input: a non-positive sag, a damping ratio ≥ 1 and no parameter at all are refused.
#[test]
fn bad_grids_are_refused_naming_the_option() {
    fails_naming(
        &["study", "examples/cs2-d3.toml", "--sag", "3,-1"],
        "--sag -1",
    );
    fails_naming(
        &["study", "examples/cs2-d3.toml", "--damping", "1.5"],
        "--damping 1.5",
    );
    fails_naming(
        &["study", "examples/cs2-d3.toml"],
        "--sag, --damping or --theta0",
    );
}
