//! `critical --sensitivities` (docs/cli.md, docs/model.md §7): the derivatives `dU/dp` of
//! every crossing, computed from eigenvalue derivatives and implicit-function tangents,
//! against fourth-order central differences of whole analyses of the case with `p` moved, on
//! every bundled example and for every parameter of a map.

mod common;

use common::{json, root};
use gallop::assemblers;
use gallop::reports::critical::{CriticalPoint, CriticalReport};
use gallop_model::analysis::{Analysis, CaseAnalysis};
use gallop_model::stability::{Circulatory, WIND_TOLERANCE};
use gallop_model::{Case, Parameter};
use std::path::PathBuf;

/// Every bundled case file: `examples/*.toml` and `examples/paper/*.toml`.
fn bundled_examples() -> Vec<PathBuf> {
    let mut files = Vec::new();
    for dir in ["examples", "examples/paper"] {
        for entry in std::fs::read_dir(root().join(dir)).expect("examples") {
            let path = entry.expect("entry").path();
            if path.extension().is_some_and(|e| e == "toml") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

fn analyses(case: &Case) -> [Analysis; 2] {
    let chosen = assemblers::choose(&case.trial, None).expect("an assembler");
    let analysis = CaseAnalysis::new(case, chosen.assembler.as_ref()).expect("a path");
    Circulatory::BOTH.map(|c| analysis.analyse(c, &|| {}).expect("an analysis"))
}

/// The report of `case` with its sensitivities.
fn report(case: &Case) -> CriticalReport {
    let chosen = assemblers::choose(&case.trial, None).expect("an assembler");
    let [with, without] = analyses(case);
    let mut report = CriticalReport::new(case, chosen.kind, &with, &without);
    report
        .add_sensitivities(case, chosen.assembler.as_ref(), &with, &without)
        .expect("sensitivities");
    report
}

/// The step of the difference in `p`: 1e-3 of its value; 0.01° for `theta0_deg` (which may
/// be 0, and on which a crossing can depend so strongly that the fourth-order difference with
/// 0.09° errs by 4e-5: cs1-basic).
fn step(case: &Case, p: Parameter) -> f64 {
    match p {
        Parameter::Theta0Deg => 0.01,
        _ => 1e-3 * p.value(case).abs(),
    }
}

// Protects the sensitivities: for every crossing of every bundled example, with and without
// H, and every parameter, dU/dp agrees with (−U(2h) + 8 U(h) − 8 U(−h) + U(−2h)) / 12h of the
// crossing's refined wind to 1e-6 relative; where p hardly moves the crossing (EI and GJ with
// H neglected do not enter at all), to the resolution of that difference instead, the
// refinement's 1e-12 U times 18/12 over h.
#[test]
fn sensitivities_agree_with_differences_of_whole_analyses() {
    let (mut compared, mut resolved_relatively) = (0, 0);
    for file in bundled_examples() {
        let name = file.display().to_string();
        let case = Case::from_path(&file).expect("a bundled example");
        let base = report(&case);
        let lists = |r: &[Analysis; 2]| r.clone().map(|a| a.critical);
        for p in Parameter::ALL {
            let h = step(&case, p);
            let shifted = [2.0, 1.0, -1.0, -2.0].map(|k| {
                let moved = case.replace(&[(p, p.value(&case) + k * h)]).expect("valid");
                lists(&analyses(&moved))
            });
            for (c, points) in [&base.with_circulatory, &base.without_circulatory]
                .into_iter()
                .enumerate()
            {
                for (i, point) in points.iter().enumerate() {
                    let wind = |k: usize| {
                        let crossings = &shifted[k][c];
                        assert_eq!(crossings.len(), points.len(), "{name}, {p:?}");
                        assert_eq!(crossings[i].kind, point.kind, "{name}, {p:?}");
                        crossings[i].wind
                    };
                    let fd = (-wind(0) + 8.0 * wind(1) - 8.0 * wind(2) + wind(3)) / (12.0 * h);
                    let d = sensitivity(point, p);
                    let resolution = 1.5 * WIND_TOLERANCE * point.wind / h;
                    let relative = 1e-6 * fd.abs();
                    assert!(
                        (d - fd).abs() <= relative + resolution,
                        "{name}, crossing {i} at {} m/s ({c}), {p:?}: dU/dp {d:e}, difference {fd:e}",
                        point.wind
                    );
                    compared += 1;
                    if resolution < relative {
                        resolved_relatively += 1;
                    }
                }
            }
        }
    }
    println!("{compared} comparisons, {resolved_relatively} held to 1e-6 relative");
    assert!(compared >= 400, "{compared} comparisons");
    // The resolution floor decides only for parameters that hardly move a crossing.
    assert!(
        resolved_relatively * 10 >= compared * 7,
        "{resolved_relatively} of {compared} held to 1e-6 relative"
    );
}

fn sorted<'a>(names: &[&'a str]) -> Vec<&'a str> {
    let mut names = names.to_vec();
    names.sort_unstable();
    names
}

fn sensitivity(point: &CriticalPoint, p: Parameter) -> f64 {
    let s = point
        .sensitivities
        .as_ref()
        .expect("sensitivities asked for");
    s.0.iter()
        .find(|(q, _)| *q == p)
        .expect("every parameter")
        .1
}

// Protects the keys of `critical --sensitivities`: every crossing (changes of stability and
// branch crossings) carries an object with one finite number per parameter of a map, named
// as on the command line, and the crossings without the flag carry none.
#[test]
fn the_command_line_reports_a_sensitivity_per_parameter() {
    let with = json(&[
        "critical",
        "examples/cs2-d3.toml",
        "--sensitivities",
        "--format",
        "json",
    ]);
    let without = json(&["critical", "examples/cs2-d3.toml", "--format", "json"]);
    let names: Vec<&str> = Parameter::ALL.iter().map(|p| p.name()).collect();
    let mut crossings = 0;
    for list in [
        &with["with_circulatory"],
        &with["without_circulatory"],
        &with["branches"]["with_circulatory"],
        &with["branches"]["without_circulatory"],
    ] {
        for point in list.as_array().expect("an array") {
            let s = point["sensitivities"].as_object().expect("an object");
            let mut keys: Vec<&str> = s.keys().map(String::as_str).collect();
            keys.sort_unstable();
            assert_eq!(keys, sorted(&names));
            assert!(s.values().all(|v| v.as_f64().is_some_and(f64::is_finite)));
            crossings += 1;
        }
    }
    assert!(crossings >= 4);
    for point in without["with_circulatory"].as_array().expect("an array") {
        assert!(point.get("sensitivities").is_none());
    }
    assert_eq!(
        with["with_circulatory"][0]["wind"],
        without["with_circulatory"][0]["wind"]
    );
}
