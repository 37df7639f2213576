//! Maps of the critical speeds (docs/model.md §7, maps): every point of a curve is a refined
//! crossing (`|Re lambda| < 1e-10 max |lambda|`) and a critical speed that a full analysis of
//! the case at that value finds, to 1e-8; curves pass their turns, close on themselves, end
//! on the boundaries of the range; fold curves sit on the folds of the path.

use gallop_model::analysis::CaseAnalysis;
use gallop_model::map::{Curve, CurveEnd, Map, MapRequest, map};
use gallop_model::stability::{Bifurcation, Circulatory};
use gallop_model::{Case, GeneratedAssembler, Parameter, WindGrid};
use std::path::Path;

fn example(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(format!("{name}.toml"));
    Case::from_path(&path).expect("example case")
}

fn run(case: &Case, parameter: Parameter, from: f64, to: f64, points: usize) -> Map {
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let request = MapRequest {
        parameter,
        from,
        to,
        points,
        seeds: gallop_model::map::DEFAULT_SEEDS,
    };
    map(case, &assembler, &request).expect("a map")
}

/// The critical speeds of `case` at `value` of `parameter`, on a grid of `step` m/s from
/// `wind − 0.25` to `wind + 0.25` (0.002 m/s is fine enough that no change of stability near
/// it hides between two grid winds, except at the end of a curve: see
/// [`check_against_analyses`]).
fn critical_near(
    case: &Case,
    parameter: Parameter,
    value: f64,
    wind: f64,
    circulatory: Circulatory,
    step: f64,
) -> Vec<f64> {
    let mut variant = case.replace(&[(parameter, value)]).expect("a valid value");
    variant.wind = WindGrid {
        from: (wind - 0.25).max(0.0),
        to: wind + 0.25,
        step,
    };
    let assembler = GeneratedAssembler::new(&variant.trial).expect("catalogue set");
    let analysis = CaseAnalysis::new(&variant, &assembler).expect("a path");
    let found = analysis.analyse(circulatory, &|| {}).expect("an analysis");
    found.critical.iter().map(|c| c.wind).collect()
}

/// Checks every point of every curve of `m` for its residual, and every `every`-th point
/// (and the last, but no turn) against a full analysis at its value; returns how many were
/// compared.
///
/// A curve that ends lost or masked inside the range may end where its crossing comes within
/// a few 1e-4 m/s of another branch's (a regain and a loss bounding a narrow stable window):
/// its end points are compared with an analysis on a grid of 2e-5 m/s, which resolves that
/// window; the other points with one of 0.002 m/s.
fn check_against_analyses(case: &Case, m: &Map, every: usize) -> usize {
    let mut compared = 0;
    for circulatory in Circulatory::BOTH {
        for curve in m.curves(circulatory) {
            for p in &curve.points {
                assert!(
                    p.growth_rate.abs() < 1e-10 * p.largest_modulus,
                    "{circulatory:?}: Re lambda {} at {} {}",
                    p.growth_rate,
                    p.value,
                    p.wind
                );
            }
            let last = curve.points.len() - 1;
            for (i, p) in curve.points.iter().enumerate() {
                if i % every != 0 && i != last || is_turn(curve, i) {
                    continue;
                }
                let inner_end =
                    |side: usize| matches!(curve.ends[side], CurveEnd::Lost | CurveEnd::Masked);
                let fine = (i == 0 && inner_end(0)) || (i == last && inner_end(1));
                let step = if fine { 2e-5 } else { 0.002 };
                let winds = critical_near(
                    case,
                    m.request.parameter,
                    p.value,
                    p.wind,
                    circulatory,
                    step,
                );
                let nearest = winds
                    .iter()
                    .map(|w| (w - p.wind).abs() / p.wind)
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    nearest < 1e-8,
                    "{circulatory:?} {:?} curve: at {} = {} the map says {} m/s, the analysis {winds:?}",
                    curve.bifurcation,
                    m.request.parameter,
                    p.value,
                    p.wind
                );
                compared += 1;
            }
        }
    }
    compared
}

/// True at a turn of the curve in the parameter: there the loss and the regain meet, `Re
/// lambda` only touches 0 and an analysis at exactly that value sees no change of sign.
fn is_turn(curve: &Curve, i: usize) -> bool {
    let v = |k: usize| curve.points[k].value;
    i > 0 && i + 1 < curve.points.len() && (v(i) - v(i - 1)) * (v(i + 1) - v(i)) <= 0.0
}

fn ends(curve: &Curve) -> [CurveEnd; 2] {
    curve.ends
}

// Protects the sag map of cs2-d3 (the paper's Fig. 8 kind of study): with H one curve that
// turns at the smallest sag at which the cable gallops (the loss and the regain meet there)
// and ends at the largest sag on both branches; with H neglected a loss curve and a regain
// curve across the whole range; every point refined and equal to a full analysis at its sag.
#[test]
fn the_sag_map_of_cs2_d3_agrees_with_analyses_at_its_values() {
    let case = example("cs2-d3");
    let m = run(&case, Parameter::Sag, 1.5, 15.0, 60);
    assert_eq!(m.with_circulatory.len(), 1);
    let with = &m.with_circulatory[0];
    assert_eq!(ends(with), [CurveEnd::Range; 2]);
    let smallest = with
        .points
        .iter()
        .map(|p| p.value)
        .fold(f64::INFINITY, f64::min);
    assert!((smallest - 1.789).abs() < 1e-3, "turns at {smallest}");
    assert_eq!(m.without_circulatory.len(), 2);
    for c in &m.without_circulatory {
        assert_eq!(ends(c), [CurveEnd::Range; 2]);
        assert_eq!(c.points.first().map(|p| p.value), Some(1.5));
        assert_eq!(c.points.last().map(|p| p.value), Some(15.0));
    }
    // No crossing below the turn: a full analysis just below it finds none with H.
    let below = case
        .replace(&[(Parameter::Sag, smallest - 1e-3)])
        .expect("valid");
    let assembler = GeneratedAssembler::new(&below.trial).expect("catalogue set");
    let analysis = CaseAnalysis::new(&below, &assembler).expect("a path");
    assert!(
        analysis
            .analyse(Circulatory::Kept, &|| {})
            .expect("an analysis")
            .critical
            .is_empty()
    );
    let compared = check_against_analyses(&case, &m, 12);
    assert!(compared >= 25, "{compared} points compared");
}

// Protects the points of curves that start on a boundary of the range: the seed at the
// range's first value has a curve that heads out of the range at once, and its exit, located
// on the boundary to round-off of the seed, is not a second copy of the seed (as it was while
// any distance above zero counted as a step). No two consecutive points of any curve are
// closer than 1e-9 of the plane (each coordinate scaled by its range).
#[test]
fn no_curve_repeats_a_point() {
    for (name, from, to) in [
        ("cs1-basic", 0.003, 0.006),
        ("cs2-basic", 0.004, 0.008),
        ("cs2-d3", 0.001, 0.004),
    ] {
        let m = run(&example(name), Parameter::Damping, from, to, 8);
        let (lo, hi) = m.winds;
        let mut curves = 0;
        for circulatory in Circulatory::BOTH {
            for curve in m.curves(circulatory) {
                curves += 1;
                for pair in curve.points.windows(2) {
                    let distance = ((pair[1].value - pair[0].value) / (to - from))
                        .hypot((pair[1].wind - pair[0].wind) / (hi - lo));
                    assert!(
                        distance > 1e-9,
                        "{name}, {circulatory:?}: ({}, {} m/s) twice",
                        pair[0].value,
                        pair[0].wind
                    );
                }
            }
        }
        assert!(curves >= 2, "{name}: {curves} curves");
    }
}

// Protects closed curves: a theta0 map of the tabulated CS2-like section holds a galloping
// region that is born and dies inside the range; its boundary is one curve that closes on
// itself, every point of it a critical speed of a full analysis.
#[test]
fn a_region_inside_the_range_is_one_closed_curve() {
    let case = example("cs2-table");
    let m = run(&case, Parameter::Theta0Deg, -60.0, -30.0, 50);
    for circulatory in Circulatory::BOTH {
        let curves = m.curves(circulatory);
        assert_eq!(curves.len(), 1, "{circulatory:?}");
        assert_eq!(ends(&curves[0]), [CurveEnd::Closed; 2], "{circulatory:?}");
        let values: Vec<f64> = curves[0].points.iter().map(|p| p.value).collect();
        let (lo, hi) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        assert!(lo > -60.0 && hi < -30.0, "{lo} … {hi}");
    }
    check_against_analyses(&case, &m, 10);
}

// Protects fold curves: in a theta0 map of the fold example, the static regain at the second
// fold of the path is one fold curve from the range's end to where the spectrum there turns
// unstable (masked); each of its points is a fold of the path (the analysis at that value
// reports the same fold, as a change of stability of the same kind) and a critical speed of
// the analysis.
#[test]
fn fold_curves_follow_the_folds_of_the_path() {
    let case = example("fold");
    let m = run(&case, Parameter::Theta0Deg, 55.0, 62.0, 30);
    for circulatory in Circulatory::BOTH {
        let folds: Vec<&Curve> = m
            .curves(circulatory)
            .iter()
            .filter(|c| c.bifurcation == Bifurcation::Fold)
            .collect();
        assert_eq!(folds.len(), 1, "{circulatory:?}");
        for p in &folds[0].points {
            let variant = case
                .replace(&[(Parameter::Theta0Deg, p.value)])
                .expect("valid");
            let assembler = GeneratedAssembler::new(&variant.trial).expect("catalogue set");
            let analysis = CaseAnalysis::new(&variant, &assembler).expect("a path");
            let a = analysis.analyse(circulatory, &|| {}).expect("an analysis");
            let fold = a
                .folds
                .iter()
                .map(|f| (f.wind - p.wind).abs() / p.wind)
                .fold(f64::INFINITY, f64::min);
            assert!(
                fold < 1e-8,
                "at theta0 {} the nearest fold is {fold:e} away",
                p.value
            );
        }
    }
    check_against_analyses(&case, &m, 8);
}

// Protects the request's rules: an empty or reversed range, too few points or seeds, and a
// value the case refuses are errors that name the option or field.
#[test]
fn bad_requests_are_refused_naming_the_value() {
    let case = example("cs2-d3");
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let request = |from: f64, to: f64, points: usize, seeds: usize| MapRequest {
        parameter: Parameter::Sag,
        from,
        to,
        points,
        seeds,
    };
    for (r, needle) in [
        (request(3.0, 3.0, 10, 5), "--to"),
        (request(3.0, 2.0, 10, 5), "--to"),
        (request(f64::NAN, 2.0, 10, 5), "--from"),
        (request(1.0, 3.0, 1, 5), "--points"),
        (request(1.0, 3.0, 10, 1), "--seeds"),
        (request(-1.0, 3.0, 10, 5), "cable.sag"),
    ] {
        let e = map(&case, &assembler, &r).expect_err("refused").to_string();
        assert!(e.contains(needle), "{e}");
    }
}
