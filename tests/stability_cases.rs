//! The stability analysis of the bundled examples through the whole library path (case file →
//! path → reference assembler → docs/model.md §7), against the paper's qualitative findings and the
//! independent reference values of `tests/reference/`.

use gallop_model::analysis::{Analysis, CaseAnalysis};
use gallop_model::path::at_wind;
use gallop_model::stability::{self, Circulatory, CrossingKind};
use gallop_model::trial::{self, TrialFunction};
use gallop_model::{Case, TrialSet, WindGrid};
use gallop_reference::ReferenceAssembler;
use serde_json::Value;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn example(name: &str) -> Case {
    Case::from_path(&root().join("examples").join(format!("{name}.toml"))).expect("example parses")
}

fn analyse(case: &Case, circulatory: Circulatory) -> Analysis {
    let assembler = ReferenceAssembler::new(case.trial.clone());
    CaseAnalysis::new(case, &assembler)
        .and_then(|a| a.analyse(circulatory, &|| {}))
        .expect("analysis")
}

// Protects docs/model.md §6's check: at U = 0 every eigenvalue is −xi omega ± i omega sqrt(1 − xi²) of
// its own trial function (structural damping modal, no aerodynamics), for a mixed trial set.
#[test]
fn eigenvalues_at_rest_are_the_modal_ones() {
    let mut case = example("cs1-basic");
    case.trial =
        TrialSet::from_case_fields(&["sym1".into(), "anti1".into(), "sym2".into()], &[1, 2, 3])
            .unwrap();
    let point = at_wind(&case, 0.0).unwrap();
    let assembler = ReferenceAssembler::new(case.trial.clone());
    let mats = gallop_model::Assembler::assemble(&assembler, &point.inputs).unwrap();
    let eig = stability::eigenvalues(&mats, Circulatory::Kept).unwrap();
    let xi = case.cable.damping;
    let mut expected: Vec<(f64, f64)> = case
        .trial
        .functions()
        .iter()
        .flat_map(|&f: &TrialFunction| {
            let w = trial::omega(f, &point.inputs);
            let im = w * (1.0 - xi * xi).sqrt();
            [(-xi * w, im), (-xi * w, -im)]
        })
        .collect();
    assert_eq!(eig.values.len(), expected.len());
    for z in &eig.values {
        let (i, dist) = expected
            .iter()
            .enumerate()
            .map(|(i, &(re, im))| {
                (
                    i,
                    ((z.re - re).powi(2) + (z.im - im).powi(2)).sqrt() / (re * re + im * im).sqrt(),
                )
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            dist < 1e-10,
            "eigenvalue {z} is {dist:e} (relative) from the nearest modal value"
        );
        expected.remove(i);
    }
}

fn reference(case: &str) -> Value {
    let path = root().join("tests/reference").join(format!("{case}.json"));
    serde_json::from_str(
        &std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display())),
    )
    .unwrap()
}

fn assert_matches_reference(analysis: &Analysis, expected: &Value, label: &str) {
    let expected = expected.as_array().unwrap();
    assert_eq!(
        analysis.critical.len(),
        expected.len(),
        "{label}: number of critical speeds"
    );
    for (got, want) in analysis.critical.iter().zip(expected) {
        let wind = want["wind"].as_f64().unwrap();
        let freq = want["frequency"].as_f64().unwrap();
        assert_eq!(
            got.kind.as_str(),
            want["kind"].as_str().unwrap(),
            "{label}: kind at {wind}"
        );
        assert!(
            (got.wind - wind).abs() <= 1e-6 * wind,
            "{label}: wind {} vs reference {wind}",
            got.wind
        );
        assert!(
            (got.frequency - freq).abs() <= 1e-6 * freq,
            "{label}: frequency {} vs {freq}",
            got.frequency
        );
    }
}

// Protects the critical speeds of all three public examples against the independent reference
// implementation (tests/reference, ~1e-6), with and without H.
#[test]
fn critical_speeds_match_the_reference_files() {
    for name in ["cs1-basic", "cs2-basic", "cs2-d3"] {
        let case = example(name);
        let refv = reference(name);
        assert_matches_reference(
            &analyse(&case, Circulatory::Kept),
            &refv["critical"]["with_circulatory"],
            &format!("{name} with H"),
        );
        assert_matches_reference(
            &analyse(&case, Circulatory::Neglected),
            &refv["critical"]["without_circulatory"],
            &format!("{name} without H"),
        );
    }
}

// Protects the paper's findings (§6.1, Fig. 7 left): CS2-like at d0 = 3 m first gallops near
// 6.2 m/s; CS1-like in the basic case loses stability at a B1 and regains it at a B2.
#[test]
fn paper_findings_hold() {
    let cs2 = analyse(&example("cs2-d3"), Circulatory::Kept);
    let first = &cs2.critical[0];
    assert_eq!(first.kind, CrossingKind::Loses);
    assert!(
        (first.wind - 6.2).abs() < 0.15,
        "CS2-like d0 = 3 m: first critical speed {} m/s",
        first.wind
    );
    let cs1 = analyse(&example("cs1-basic"), Circulatory::Kept);
    let kinds: Vec<CrossingKind> = cs1.critical.iter().map(|h| h.kind).collect();
    assert_eq!(
        kinds,
        [CrossingKind::Loses, CrossingKind::Regains],
        "CS1-like basic: B1 then B2"
    );
    assert!(cs1.critical[0].wind < cs1.critical[1].wind);
}

// Protects the Hopf refinement on a real case (docs/model.md §7): |max Re lambda| < 1e-10 at each refined
// speed, and halving the sweep step does not move it (beyond the 1e-8 U bracket).
#[test]
fn refined_speeds_are_zeros_and_grid_independent() {
    let mut case = example("cs2-d3");
    case.wind = WindGrid {
        from: 0.0,
        to: 15.0,
        step: 0.1,
    };
    let coarse = analyse(&case, Circulatory::Kept);
    case.wind.step = 0.05;
    let fine = analyse(&case, Circulatory::Kept);
    assert_eq!(coarse.critical.len(), fine.critical.len());
    for (a, b) in coarse.critical.iter().zip(&fine.critical) {
        assert!(
            a.max_re.abs() < 1e-10,
            "max Re lambda {} at {}",
            a.max_re,
            a.wind
        );
        assert!(
            (a.wind - b.wind).abs() <= 2e-8 * a.wind,
            "moved from {} to {} when the step was halved",
            a.wind,
            b.wind
        );
    }
}
