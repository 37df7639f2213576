//! Aeroelastic stability of the complete model against the Galerkin model (docs/model.md §8,
//! paper §6.1): CS2-like, `d0 = 3 m`, {sym1; w1}, xi = 0.44 %.

use gallop_complete::*;
use gallop_model::stability::{Circulatory, CrossingKind, HopfPoint};
use gallop_model::{Case, WindGrid};
use gallop_reference::ReferenceAssembler;
use std::path::Path;

/// The shipped `cs2-d3` case (its `polar_inertia` is the paper's 1.686e-4 kg m), its wind
/// grid narrowed to 5.0 .. 7.0 m/s, step 0.1, which holds the first loss of stability (the
/// reference assembler is slow).
fn cs2_d3() -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/cs2-d3.toml");
    let mut case = Case::from_path(&path).expect("example case");
    case.wind = WindGrid {
        from: 5.0,
        to: 7.0,
        step: 0.1,
    };
    case
}

/// The Galerkin {sym1; w1} critical point (reference assembler).
fn galerkin(case: &Case, circulatory: Circulatory) -> HopfPoint {
    let assembler = ReferenceAssembler::new(case.trial.clone());
    galerkin_critical(case, &assembler, circulatory)
        .expect("Galerkin analysis")
        .expect("a Galerkin critical speed")
}

/// The options of docs/model.md §8 for the case, with `H` kept or not and `J1` scaled by
/// `j1_factor`.
fn options(case: &Case, circulatory: Circulatory, j1_factor: f64) -> CriticalOptions {
    let o = CriticalOptions::for_case(case);
    CriticalOptions {
        circulatory,
        polar_inertia: o.polar_inertia * j1_factor,
        ..o
    }
}

// Protects the quasi-static limit of docs/model.md §8: with J1/1000 the complete {sym1; w1}
// critical speed agrees with the Galerkin one (tests/reference: 6.29109 m/s) to 0.02 %, on
// the branch that continues the Galerkin mode (MAC ≈ 1, same frequency), of kind `loses`.
#[test]
fn quasi_static_twist_limit_agrees_with_galerkin() {
    let case = cs2_d3();
    let g = galerkin(&case, Circulatory::Kept);
    assert!((g.wind - 6.29109).abs() < 1e-5, "{}", g.wind);
    let c = critical_speed(&case, &g, &options(&case, Circulatory::Kept, 1e-3)).expect("complete");
    assert_eq!(c.kind, CrossingKind::Loses);
    assert!(
        c.relative_difference.abs() < 2e-4,
        "{}",
        c.relative_difference
    );
    assert!(c.galerkin_mac > 0.999);
    assert!((c.frequency / g.frequency - 1.0).abs() < 1e-3);
    assert!(c.eigenvalue.re.abs() < 1e-9);
}

// Protects the H-neglected comparison of docs/model.md §8: with the circulatory terms dropped
// in both models (and no damping of the tangential motion, c_u = 0) the critical speeds agree
// to 1e-5.
#[test]
fn circulatory_terms_neglected_agree_with_galerkin() {
    let case = cs2_d3();
    let g = galerkin(&case, Circulatory::Neglected);
    let c =
        critical_speed(&case, &g, &options(&case, Circulatory::Neglected, 1.0)).expect("complete");
    assert!(
        c.relative_difference.abs() < 1e-5,
        "{}",
        c.relative_difference
    );
}

// Protects the finding of docs/model.md §8 against the independent value of tests/reference
// (6.43814 m/s, J1 = 1.686e-4 kg m, c_u = 0): twist inertia raises the critical speed of
// CS2-like at d0 = 3 m by 2.34 % over the Galerkin 6.29109 m/s; agreement to the reference's
// last printed digit.
#[test]
fn the_papers_polar_inertia_raises_the_critical_speed_as_the_reference_says() {
    let case = cs2_d3();
    assert_eq!(case.cable.polar_inertia, Some(1.686e-4));
    let g = galerkin(&case, Circulatory::Kept);
    let c = critical_speed(&case, &g, &options(&case, Circulatory::Kept, 1.0)).expect("complete");
    assert!((c.wind - 6.43814).abs() < 1e-5, "{}", c.wind);
    assert!(
        (c.relative_difference - 0.0234).abs() < 5e-4,
        "{}",
        c.relative_difference
    );
    assert!(c.galerkin_mac > 0.99);
}

// Protects the assumed polar inertia of docs/model.md §8: without `polar_inertia` the cable's
// J1 is m D²/8 (a solid circular section), marked as assumed; given, it is taken as it is.
#[test]
fn polar_inertia_is_assumed_as_a_solid_section_when_absent() {
    let mut case = cs2_d3();
    let given = case.cable.polar_inertia();
    assert_eq!((given.value, given.assumed), (1.686e-4, false));
    case.cable.polar_inertia = None;
    let assumed = case.cable.polar_inertia();
    assert!(assumed.assumed);
    assert_eq!(assumed.value, 2.0 * 0.0281 * 0.0281 / 8.0);
    assert_eq!(
        CriticalOptions::for_case(&case).polar_inertia,
        assumed.value
    );
}

// Protects grid convergence of the critical speed: a coarse grid, the default one and its
// refinement; the coarse one agrees with the default to 1e-6, the refinement changes the
// default's by less than 1e-8 (the bracket's width).
#[test]
fn critical_speed_converges_with_the_grid() {
    let case = cs2_d3();
    let g = galerkin(&case, Circulatory::Kept);
    let default = options(&case, Circulatory::Kept, 1.0);
    let coarse = CriticalOptions {
        grid: Grid {
            first_element: 0.25,
            growth: 1.5,
            max_element: 1.0 / 64.0,
        },
        ..default
    };
    let refined = CriticalOptions {
        grid: default.grid.refined(),
        ..default
    };
    let [a, b, c] =
        [coarse, default, refined].map(|o| critical_speed(&case, &g, &o).expect("complete"));
    assert!(a.dofs < b.dofs && b.dofs < c.dofs);
    assert!(
        (a.wind / b.wind - 1.0).abs() < 1e-6,
        "{} vs {}",
        a.wind,
        b.wind
    );
    assert!(
        (c.wind / b.wind - 1.0).abs() < 1e-8,
        "{} vs {}",
        c.wind,
        b.wind
    );
}

/// A dense copy of a band matrix.
fn dense(b: &gallop_complete::band::Band) -> nalgebra::DMatrix<f64> {
    nalgebra::DMatrix::from_fn(b.size(), b.size(), |i, j| b.get(i, j))
}

/// The whole spectrum of the complete model at `wind` by the dense solver of the model crate.
fn dense_spectrum(case: &Case, wind: f64, o: &CriticalOptions) -> Vec<nalgebra::Complex<f64>> {
    let (_, fe) = complete_matrices(case, wind, o).expect("matrices");
    let m = gallop_model::Matrices {
        m: dense(&fe.m),
        c: dense(&fe.c),
        k: dense(&fe.k),
        h: dense(&fe.h),
    };
    gallop_model::stability::eigenvalues(&m, Circulatory::Kept)
        .expect("dense spectrum")
        .values
}

// Protects the branch selection against an independent solver and against mesh modes: on a
// coarse mesh (226 dofs) the followed eigenvalue at the critical speed is an eigenvalue of the
// dense state matrix, and just below it no mode of the order of the Galerkin frequency has
// Re > 0: every dense eigenvalue with Re > 0 is a high-frequency axial or mesh mode
// (|Im| > 100 omega_G) or an undamped axial mode (c_u = 0) whose real part is round-off
// (below 1e-10 |lambda|), so `max Re` over the dense spectrum would misreport an instability
// that the harness ignores.
#[test]
fn mesh_modes_are_never_reported_and_the_followed_eigenvalue_is_in_the_dense_spectrum() {
    let case = cs2_d3();
    let g = galerkin(&case, Circulatory::Kept);
    let mut o = options(&case, Circulatory::Kept, 1.0);
    o.grid = Grid {
        first_element: 1.0,
        growth: 2.0,
        max_element: 1.0 / 16.0,
    };
    let c = critical_speed(&case, &g, &o).expect("complete");
    assert!((c.frequency / g.frequency - 1.0).abs() < 1e-2);
    let at_critical = dense_spectrum(&case, c.wind, &o);
    let distance = at_critical
        .iter()
        .map(|l| (l - c.eigenvalue).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(distance < 1e-8 * c.eigenvalue.norm(), "distance {distance}");
    let below = dense_spectrum(&case, 0.99 * c.wind, &o);
    for l in below.iter().filter(|l| l.re > 0.0) {
        assert!(
            l.im.abs() > 100.0 * g.frequency || l.re < 1e-10 * l.norm(),
            "unstable low mode {l}"
        );
    }
    let physical = below
        .iter()
        .filter(|l| l.im.abs() < 10.0 * g.frequency)
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(
        physical < 0.0,
        "a low mode is unstable below the critical speed: {physical}"
    );
}
