//! The analysis along the path (docs/model.md §3.1, §7): a folded path is analysed leg by leg
//! and its fold reported, zero damping is a valid case, and a path that leaves the model is
//! analysed up to its limit.

use gallop_model::analysis::{Analysis, CaseAnalysis};
use gallop_model::continuation::LimitReason;
use gallop_model::section::Section;
use gallop_model::stability::{Bifurcation, Circulatory, CrossingKind};
use gallop_model::{Case, GeneratedAssembler, Matrices, WindGrid};
use std::cell::Cell;
use std::path::Path;

fn example(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(format!("{name}.toml"));
    Case::from_path(&path).expect("example case")
}

fn analyse(case: &Case, circulatory: Circulatory) -> Analysis {
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    CaseAnalysis::new(case, &assembler)
        .and_then(|a| a.analyse(circulatory, &|| {}))
        .expect("analysis")
}

// Protects the fold example of docs/model.md §7 (examples/fold.toml): the case is analysed;
// its critical points are the Hopf loss of stability below the folds and the static regain
// at the second fold (22.8779 m/s, where the middle, statically unstable leg ends and the
// spectrum is stable), in path order; the Hopf crossing equals that of a grid that stops
// below the folds to 1e-8; the sweep visits the winds between the folds once per leg.
#[test]
fn the_fold_example_is_analysed_and_its_fold_reported() {
    let case = example("fold");
    for circulatory in Circulatory::BOTH {
        let a = analyse(&case, circulatory);
        let kinds: Vec<(Bifurcation, CrossingKind)> =
            a.critical.iter().map(|h| (h.bifurcation, h.kind)).collect();
        assert_eq!(
            kinds,
            [
                (Bifurcation::Hopf, CrossingKind::Loses),
                (Bifurcation::Fold, CrossingKind::Regains)
            ],
            "{circulatory:?}"
        );
        let fold = &a.critical[1];
        assert!((fold.wind - 22.8779426).abs() < 1e-6, "{}", fold.wind);
        assert_eq!(fold.frequency, 0.0);
        assert!(fold.max_re < 0.0);
        assert!((fold.phi.expect("phi").to_degrees() + 49.4402).abs() < 1e-3);
        assert_eq!(a.folds.len(), 2);
        let below = Case {
            wind: WindGrid {
                to: 22.0,
                ..case.wind
            },
            ..case.clone()
        };
        let reference = analyse(&below, circulatory);
        assert_eq!(reference.critical.len(), 1);
        let (hopf, expected) = (&a.critical[0], &reference.critical[0]);
        assert!(
            (hopf.wind / expected.wind - 1.0).abs() < 1e-8,
            "{} vs {}",
            hopf.wind,
            expected.wind
        );
        let at_23: Vec<f64> = a
            .sweep
            .iter()
            .filter(|p| (p.spectrum.wind - 23.0).abs() < 1e-9)
            .map(|p| p.point.state.phi.to_degrees())
            .collect();
        assert_eq!(at_23.len(), 3, "{at_23:?}");
        assert!(
            at_23[0] > at_23[1] && at_23[1] > at_23[2],
            "path order: {at_23:?}"
        );
    }
}

// Protects zero damping (docs/model.md §7): xi = 0 is analysed; the equilibrium at rest is
// marginally stable (max Re lambda = 0 at U = 0) and no crossing is reported at U = 0,
// although CS2-like is unstable as soon as the wind blows (its Den Hartog coefficient is
// negative at rest): the first critical point is the regain of stability, later than with
// the damping of xi = 0.44 %; no wind below 0 is ever evaluated.
#[test]
fn zero_damping_is_a_valid_case() {
    let mut case = example("cs2-d3");
    case.cable.damping = 0.0;
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let analysis = CaseAnalysis::new(&case, &assembler).expect("path");
    let lowest = Cell::new(f64::INFINITY);
    let path = analysis.path();
    for circulatory in Circulatory::BOTH {
        let mut fill = |wind: f64, out: &mut Matrices| {
            lowest.set(lowest.get().min(wind));
            path.matrices_at(0, wind, out)
        };
        let winds = analysis.winds();
        let sweep = gallop_model::stability::sweep::<gallop_model::ModelError, _>(
            winds,
            circulatory,
            &mut fill,
        )
        .expect("sweep");
        let crossings = gallop_model::stability::critical_speeds(&sweep, circulatory, &mut fill)
            .expect("refinement");
        assert!(crossings.critical.iter().all(|h| h.wind > 0.0));
        let a = analysis.analyse(circulatory, &|| {}).expect("analysis");
        assert_eq!(a.sweep[0].spectrum.wind, 0.0);
        assert!(a.sweep[0].spectrum.max_re.abs() < 1e-12);
        assert!(a.sweep[1].spectrum.max_re > 0.0);
        let first = a.critical.first().expect("a crossing");
        assert_eq!(first.kind, CrossingKind::Regains);
        let damped = analyse(&example("cs2-d3"), circulatory);
        let damped_regain = damped.first_regain().expect("a regain").wind;
        assert!(
            first.wind > damped_regain,
            "{} vs {damped_regain}",
            first.wind
        );
    }
    assert!(
        lowest.get() >= 0.0,
        "a negative wind was evaluated: {}",
        lowest.get()
    );
}

// Protects the model's limit (docs/model.md §3.1): a section that lays the cable flat within
// the grid is analysed up to the limit, which the analysis reports (its wind from
// F(±90°, U) = 0 to round-off); the sweep holds exactly the grid winds below it.
#[test]
fn a_path_that_leaves_the_model_is_analysed_up_to_its_limit() {
    let section = Section::polynomial("lifting", &[1.2], &[-3.0], 0.0);
    let case = Case::sample(section, 1.8, 6.18);
    let limit_wind = f64::sqrt(1.8 * 9.81 / (3.0 * 0.5 * 1.225 * 0.0281));
    let a = analyse(&case, Circulatory::Kept);
    let limit = a.model_limit.expect("the limit is within the grid");
    assert_eq!(limit.reason, LimitReason::Swing);
    assert!(
        (limit.wind / limit_wind - 1.0).abs() < 1e-12,
        "{}",
        limit.wind
    );
    let below = case
        .wind
        .speeds()
        .into_iter()
        .filter(|&u| u < limit_wind)
        .count();
    assert_eq!(a.sweep.len(), below);
    assert!(a.sweep.iter().all(|p| p.spectrum.wind < limit_wind));
}

/// `Re lambda` (1/s) at `wind` (m/s) on leg `leg` of the analysed path, of the eigenvalue
/// nearest `near`.
fn growth_rate(
    analysis: &CaseAnalysis<'_>,
    leg: usize,
    circulatory: Circulatory,
    wind: f64,
    near: gallop_model::stability::Complex<f64>,
) -> f64 {
    let mut matrices = Matrices::zeros(0);
    analysis
        .path()
        .matrices_at(leg, wind, &mut matrices)
        .expect("matrices");
    let spectrum = gallop_model::stability::eigenvalues(&matrices, circulatory).expect("spectrum");
    spectrum
        .values
        .iter()
        .min_by(|a, b| (*a - near).norm().total_cmp(&(*b - near).norm()))
        .expect("an eigenvalue")
        .re
}

// Protects the slope of a crossing (docs/model.md §7): `Re dlambda/dU` from the derivative
// kernels along the path's tangent equals the derivative of `Re lambda` along the path taken
// from differences alone (central differences of the eigenvalues of landed equilibria,
// steps 1e-4 U, half and a quarter of it, Richardson-extrapolated twice), to 1e-8 of itself,
// at every branch
// crossing of three examples, the fold example's within 0.04 m/s of a fold included.
#[test]
fn crossing_slopes_are_the_derivatives_of_the_growth_rate_along_the_path() {
    let mut checked = 0;
    for name in ["cs1-basic", "cs2-d3", "fold"] {
        let case = example(name);
        let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
        let analysis = CaseAnalysis::new(&case, &assembler).expect("path");
        for circulatory in Circulatory::BOTH {
            let a = analysis.analyse(circulatory, &|| {}).expect("analysis");
            for h in &a.branches {
                let leg = h.leg.expect("a leg");
                let re = |wind| growth_rate(&analysis, leg, circulatory, wind, h.eigenvalue);
                let central = |step: f64| (re(h.wind + step) - re(h.wind - step)) / (2.0 * step);
                let step = 1e-4 * h.wind;
                let [d0, d1, d2] = [1.0, 0.5, 0.25].map(|f| central(f * step));
                let (r0, r1) = ((4.0 * d1 - d0) / 3.0, (4.0 * d2 - d1) / 3.0);
                let differences = (16.0 * r1 - r0) / 15.0;
                let slope = h.re_slope.expect("a slope");
                assert!(
                    (slope - differences).abs() <= 1e-8 * differences.abs(),
                    "{name} {circulatory:?} at {} m/s: slope {slope:e}, differences {differences:e}",
                    h.wind
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 14, "branch crossings checked");
}
