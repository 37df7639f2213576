//! Tests of the equilibrium path (docs/model.md §3.1): continuation against direct root solves, folds
//! with three equilibria, the stopping rule at 90° of swing, and the errors.

use gallop_model::case::{Case, WindGrid};
use gallop_model::continuation::{
    LimitReason, PathEnd, PointKind, equilibria_at, follow, trace_path,
};
use gallop_model::section::Section;
use gallop_model::state::{StateError, swing_residual, swing_residual_and_slopes};
use std::f64::consts::FRAC_PI_2;

/// A section with polynomial drag and lift (ascending powers of alpha, rad), `theta0 = 0`.
fn polynomial_section(drag: &[f64], lift: &[f64]) -> Section {
    Section::polynomial("test polynomial", drag, lift, 0.0)
}

/// A section whose swing path is S-shaped within 0–25 m/s on the sample cable with
/// m = 1.8: `C_D = 1.2`, `C_L = 7 alpha − 30 alpha² + 20 alpha³` (slope −8 at alpha = 0.5).
fn folding_section() -> Section {
    polynomial_section(&[1.2], &[0.0, 7.0, -30.0, 20.0])
}

/// `F(phi, U)` (N/m).
fn residual(case: &Case, wind: f64, phi: f64) -> f64 {
    swing_residual(case, wind, phi).expect("analytic section").0
}

/// The sign changes of `F(·, U)` on a fine grid of `(lo, hi)`, each refined by bisection:
/// every root there, found without continuation (rad).
fn roots_by_scan(case: &Case, wind: f64, lo: f64, hi: f64) -> Vec<f64> {
    let n = 4000;
    let at = |i: usize| lo + (hi - lo) * i as f64 / n as f64;
    let mut roots = Vec::new();
    for i in 0..n {
        let (mut a, mut b) = (at(i), at(i + 1));
        let (fa, fb) = (residual(case, wind, a), residual(case, wind, b));
        if fa == 0.0 {
            roots.push(a);
            continue;
        }
        if (fa > 0.0) == (fb > 0.0) {
            continue;
        }
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            if (residual(case, wind, m) > 0.0) == (fa > 0.0) {
                a = m;
            } else {
                b = m;
            }
        }
        roots.push(0.5 * (a + b));
    }
    roots
}

// Protects the monotone fast path: on the 251-wind grid the continuation gives one
// equilibrium per wind, equal to the only root of F on the drag side (−90°, 0) found by a
// direct bracketed solve, with few path points. (F(0, U) = q c_d > 0, so the path from 0 swings
// to phi < 0; roots near +90°, off the path, exist at some winds and must not be reported.)
#[test]
fn monotone_paths_match_direct_root_solves() {
    let winds = WindGrid::default().speeds();
    assert_eq!(winds.len(), 251);
    for (section, mass) in [(Section::cs1_like(), 1.8), (Section::cs2_like(), 2.0)] {
        let case = Case::sample(section, mass, 6.18);
        let found = follow(&case, &winds).expect("a monotone path");
        for (eq, &wind) in found.iter().zip(&winds) {
            assert_eq!(eq.wind, wind);
            let direct = if wind == 0.0 {
                vec![0.0]
            } else {
                roots_by_scan(&case, wind, -FRAC_PI_2 + 1e-9, 0.0)
            };
            assert_eq!(
                direct.len(),
                1,
                "{} at {wind}: {direct:?}",
                case.section.name
            );
            assert_eq!(
                eq.phi.len(),
                1,
                "{} at {wind}: {:?}",
                case.section.name,
                eq.phi
            );
            assert!(
                (eq.phi[0] - direct[0]).abs() <= 1e-12,
                "{} at {wind}: {} vs {}",
                case.section.name,
                eq.phi[0],
                direct[0]
            );
        }
        let path = trace_path(&case, 25.0).unwrap();
        assert!(path.points.len() <= 40, "{} points", path.points.len());
        assert!(path.folds().is_empty());
        assert_eq!(path.end, PathEnd::BeyondWinds);
    }
}

/// The wind (m/s) at which swing `phi` (rad) is an equilibrium of the folding test case,
/// solved from `F = 0` for `U²`, without continuation.
fn wind_of_swing(case: &Case, phi: f64) -> f64 {
    let c = case.section.at_gamma(-phi).unwrap();
    let half_rho_d = 0.5 * case.air.density * case.cable.diameter;
    let weight = case.cable.mass * case.air.gravity;
    let q = -weight * phi.sin() / (c.cd * phi.cos() + c.cl * phi.sin());
    (q / half_rho_d).sqrt()
}

/// The extremum of `wind_of_swing` on `[a, b]` (a local max if `max`), by golden section.
fn extremum_of_wind(case: &Case, mut a: f64, mut b: f64, max: bool) -> (f64, f64) {
    let sign = if max { -1.0 } else { 1.0 };
    let f = |p: f64| sign * wind_of_swing(case, p);
    let r = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..200 {
        let (c, d) = (b - r * (b - a), a + r * (b - a));
        if f(c) < f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let p = 0.5 * (a + b);
    (p, wind_of_swing(case, p))
}

// Protects "roots of F off the path are not equilibria" (docs/model.md §3.1): CS1-like at 14 m/s has a
// root near +90° that the path from phi = 0 never reaches; only the drag-side one is reported.
#[test]
fn roots_off_the_path_are_not_reported() {
    let case = Case::sample(Section::cs1_like(), 1.8, 6.18);
    let off_path = roots_by_scan(&case, 14.0, 0.0, FRAC_PI_2 - 1e-9);
    assert_eq!(off_path.len(), 1, "{off_path:?}");
    assert!(off_path[0] > 1.0);
    let eq = equilibria_at(&case, 14.0).unwrap();
    assert_eq!(eq.phi.len(), 1);
    assert!(eq.phi[0] < 0.0, "{:?}", eq.phi);
}

// Protects the fold handling: every path point lies on the explicit graph U(phi); the S-shaped
// path has two folds that satisfy F = F_phi = 0 and match the extrema of U(phi); between them every wind has three distinct equilibria of the
// path (F = 0 to 1e-10 m g, in path order), outside them one, and they are all the roots.
#[test]
fn a_folding_path_gives_three_equilibria_between_its_folds() {
    let case = Case::sample(folding_section(), 1.8, 6.18);
    let weight = 1.8 * 9.81;
    let path = trace_path(&case, 25.0).expect("a path");
    let folds = path.folds();
    assert_eq!(folds.len(), 2, "{folds:?}");
    for fold in &folds {
        let r = swing_residual_and_slopes(&case, fold.wind, fold.phi).unwrap();
        assert!(r.value.abs() <= 1e-10 * weight, "{fold:?}: {r:?}");
        assert!(r.d_phi.abs() <= 1e-10 * weight, "{fold:?}: {r:?}");
    }
    let (upper, lower) = (folds[0], folds[1]);
    let (phi_max, wind_max) = extremum_of_wind(&case, -0.6, -0.2, true);
    let (phi_min, wind_min) = extremum_of_wind(&case, -1.0, -0.6, false);
    assert!(
        (upper.wind - wind_max).abs() <= 1e-9 * wind_max,
        "{upper:?} vs {wind_max}"
    );
    assert!(
        (lower.wind - wind_min).abs() <= 1e-9 * wind_min,
        "{lower:?} vs {wind_min}"
    );
    assert!((upper.phi - phi_max).abs() <= 1e-5 && (lower.phi - phi_min).abs() <= 1e-5);
    assert!(lower.wind < upper.wind && upper.wind < 25.0);
    for p in &path.points[1..] {
        let explicit = wind_of_swing(&case, p.phi);
        assert!(
            (p.wind - explicit).abs() <= 1e-12 * explicit,
            "{p:?} vs {explicit}"
        );
    }

    let winds = WindGrid::default().speeds();
    let found = follow(&case, &winds).expect("equilibria");
    let mut three = 0;
    for eq in &found {
        let expected = if eq.wind > lower.wind && eq.wind < upper.wind {
            3
        } else {
            1
        };
        three += usize::from(expected == 3);
        assert_eq!(eq.phi.len(), expected, "at {} m/s: {:?}", eq.wind, eq.phi);
        for &phi in &eq.phi {
            assert!(residual(&case, eq.wind, phi).abs() <= 1e-10 * weight);
        }
        // Along this path phi decreases monotonically, so path order is decreasing phi.
        for pair in eq.phi.windows(2) {
            assert!(pair[1] < pair[0] - 1e-6, "at {} m/s: {:?}", eq.wind, eq.phi);
        }
        if eq.wind > 0.0 {
            let direct = roots_by_scan(&case, eq.wind, -FRAC_PI_2 + 1e-9, 0.0);
            assert_eq!(direct.len(), expected, "at {} m/s: {direct:?}", eq.wind);
            let mut sorted = eq.phi.clone();
            sorted.sort_by(|a, b| b.total_cmp(a));
            let mut direct = direct;
            direct.sort_by(|a, b| b.total_cmp(a));
            for (a, b) in sorted.iter().zip(&direct) {
                assert!((a - b).abs() <= 1e-10, "at {} m/s: {a} vs {b}", eq.wind);
            }
        }
    }
    assert!(three >= 10, "only {three} winds between the folds");
}

// Protects the model's limit (docs/model.md §3.1): with lift −3 the swing reaches 90° where
// m g = 3 q; the path ends there, located by that equation to round-off (far below 1e-8 U);
// winds beyond get no equilibrium, and a state asked for there is an error naming the wind
// and the limit.
#[test]
fn a_swing_of_ninety_degrees_ends_the_path_at_the_models_limit() {
    let case = Case::sample(polynomial_section(&[1.2], &[-3.0]), 1.8, 6.18);
    let critical = f64::sqrt(1.8 * 9.81 / (3.0 * 0.5 * 1.225 * 0.0281));
    let path = trace_path(&case, 25.0).unwrap();
    let limit = path.limit().expect("the path leaves the model");
    assert_eq!(limit.reason, LimitReason::Swing);
    assert_eq!(limit.phi, -std::f64::consts::FRAC_PI_2);
    assert!(
        (limit.wind - critical).abs() <= 1e-12 * critical,
        "{} vs {critical}",
        limit.wind
    );
    assert!(matches!(path.end, PathEnd::Limit(_)));
    let grid = WindGrid::default().speeds();
    let found = follow(&case, &grid).expect("the grid up to the limit");
    for eq in &found {
        if eq.wind < critical {
            assert_eq!(eq.phi.len(), 1, "{} m/s", eq.wind);
            assert!(eq.phi[0] > -std::f64::consts::FRAC_PI_2);
        } else {
            assert!(eq.phi.is_empty(), "{} m/s: {:?}", eq.wind, eq.phi);
        }
    }
    let message = gallop_model::path::at_wind(&case, critical + 0.5)
        .expect_err("beyond the limit")
        .to_string();
    assert!(
        message.contains("beyond the model's limit") && message.contains("90°"),
        "{message}"
    );
}

// Protects the wind checks of follow: negative, NaN and infinite winds are BadWind.
#[test]
fn bad_winds_are_rejected() {
    let case = Case::sample(Section::cs1_like(), 1.8, 6.18);
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        match follow(&case, &[1.0, bad]) {
            Err(StateError::BadWind { wind }) => assert!(wind.is_nan() || wind == bad),
            other => panic!("expected BadWind for {bad}, got {other:?}"),
        }
    }
    assert!(follow(&case, &[]).unwrap().is_empty());
}

// Protects the bookkeeping of requested winds: any order and repeats give the same answers as
// the sorted list, U = 0 gives exactly phi = 0, and a single wind matches the grid's value.
#[test]
fn requested_winds_in_any_order() {
    let case = Case::sample(Section::cs2_like(), 2.0, 3.0);
    let sorted = [0.0, 2.5, 6.3, 6.3, 20.0];
    let shuffled = [20.0, 6.3, 0.0, 2.5, 6.3];
    let a = follow(&case, &sorted).unwrap();
    let b = follow(&case, &shuffled).unwrap();
    for eq in &b {
        let same = a.iter().find(|e| e.wind == eq.wind).unwrap();
        assert_eq!(same.phi.len(), 1);
        assert!(
            (same.phi[0] - eq.phi[0]).abs() <= 1e-14,
            "{same:?} vs {eq:?}"
        );
    }
    assert_eq!(a[0].phi, vec![0.0]);
    let single = equilibria_at(&case, 6.3).unwrap();
    assert!((single.phi[0] - a[2].phi[0]).abs() <= 1e-14);
    let path = trace_path(&case, 20.0).unwrap();
    assert!(path.points.iter().all(|p| p.kind == PointKind::Regular));
}
