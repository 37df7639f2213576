//! Aeroelastic stability of the complete model against the Galerkin model (SPEC §8, paper
//! §6.1): CS2-like, `d0 = 3 m`, {sym1; w1}, xi = 0.44 %.

use gallop_complete::*;
use gallop_model::Case;
use gallop_model::stability::{CrossingKind, HopfPoint};
use gallop_reference::ReferenceAssembler;
use std::path::Path;

/// The shipped `cs2-d3` case.
fn cs2_d3() -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/cs2-d3.toml");
    Case::from_path(&path).expect("example case")
}

/// The Galerkin {sym1; w1} critical point (reference assembler) on 5.0 .. 7.0 m/s, step 0.1.
fn galerkin(case: &Case, with_circulatory: bool) -> HopfPoint {
    let winds: Vec<f64> = (0..=20).map(|i| 5.0 + 0.1 * f64::from(i)).collect();
    let assembler = ReferenceAssembler::new(case.trial.clone());
    galerkin_critical(case, &assembler, &winds, with_circulatory)
        .expect("Galerkin analysis")
        .expect("a Galerkin critical speed")
}

/// SPEC §8's options for the case, with `H` kept or not and `J1` scaled by `j1_factor`.
fn options(case: &Case, with_circulatory: bool, j1_factor: f64) -> CriticalOptions {
    let mut o = CriticalOptions::for_case(case).expect("options");
    o.with_circulatory = with_circulatory;
    o.polar_inertia *= j1_factor;
    o
}

// Protects SPEC §8's quasi-static limit: with J1/1000 the complete {sym1; w1} critical speed
// agrees with the Galerkin one (shared/reference: 6.291088 m/s) to 0.02 %, on the branch that
// continues the Galerkin mode (MAC ≈ 1, same frequency), of kind `loses`.
#[test]
fn quasi_static_twist_limit_agrees_with_galerkin() {
    let case = cs2_d3();
    let g = galerkin(&case, true);
    assert!((g.wind / 6.291088226077216 - 1.0).abs() < 1e-6);
    let c = critical_speed(&case, &g, &options(&case, true, 1e-3)).expect("complete");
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

// Protects the H-neglected comparison: with the circulatory terms dropped in both models the
// critical speeds agree within 0.01 % (issue 6). SPEC §8 says 1e-5: that figure comes out
// only without tangential damping (c_u = 0), which the second half checks.
#[test]
fn circulatory_terms_neglected_agree_with_galerkin() {
    let case = cs2_d3();
    let g = galerkin(&case, false);
    assert!((g.wind / 6.400618928144585 - 1.0).abs() < 1e-6);
    let spec = critical_speed(&case, &g, &options(&case, false, 1.0)).expect("complete");
    assert!(
        spec.relative_difference.abs() < 1e-4,
        "{}",
        spec.relative_difference
    );
    let mut undamped_axial = options(&case, false, 1.0);
    undamped_axial.axial_damping = false;
    let c = critical_speed(&case, &g, &undamped_axial).expect("complete");
    assert!(
        c.relative_difference.abs() < 1e-5,
        "{}",
        c.relative_difference
    );
}

// Protects the finding of SPEC §8 with the default J1 (1.5e-2 GJ m / T0 = 8.185e-5 kg m for
// d0 = 3 m): twist inertia raises the critical speed above the Galerkin one. The measured
// difference is +3.66 % (6.52103 m/s), not SPEC's +2.3 %: see the next test for where 2.3 %
// comes from.
#[test]
fn default_polar_inertia_raises_the_critical_speed() {
    let case = cs2_d3();
    let g = galerkin(&case, true);
    let c = critical_speed(&case, &g, &options(&case, true, 1.0)).expect("complete");
    assert!(
        c.relative_difference > 0.01 && c.relative_difference < 0.05,
        "{c:?}"
    );
    assert!(c.galerkin_mac > 0.99);
    assert!((c.polar_inertia / 8.1848e-5 - 1.0).abs() < 1e-4);
}

// Protects the pipeline against the independent reference (shared/reference/README.md:
// 6.43814 m/s): it comes out, to its printed digits, with the sample cable's J1 = 1.686e-4 kg m
// and no tangential damping, which is evidently how the reference was computed.
#[test]
fn reference_figure_comes_out_with_the_references_settings() {
    let case = cs2_d3();
    let g = galerkin(&case, true);
    let mut o = options(&case, true, 1.0);
    o.polar_inertia = 1.686e-4;
    o.axial_damping = false;
    let c = critical_speed(&case, &g, &o).expect("complete");
    assert!((c.wind / 6.43814 - 1.0).abs() < 1e-5, "{}", c.wind);
}

// Protects grid convergence of the critical speed: a coarse grid and the default one agree
// to 1e-6 (the default grid's own refinement changes it by about 3e-10, see the report).
#[test]
fn critical_speed_converges_with_the_grid() {
    let case = cs2_d3();
    let g = galerkin(&case, true);
    let fine = options(&case, true, 1e-3);
    let coarse = CriticalOptions {
        grid: Grid {
            first_element: 0.25,
            growth: 1.5,
            max_element: 1.0 / 64.0,
        },
        ..fine
    };
    let [a, b] = [coarse, fine].map(|o| critical_speed(&case, &g, &o).expect("complete"));
    assert!(a.dofs < b.dofs);
    assert!(
        (a.wind / b.wind - 1.0).abs() < 1e-6,
        "{} vs {}",
        a.wind,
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
    gallop_model::stability::eigenvalues(&m, true)
        .expect("dense spectrum")
        .values
}

// Protects the branch selection against an independent solver and against mesh modes: on a
// coarse mesh (226 dofs) the followed eigenvalue at the critical speed is an eigenvalue of the
// dense state matrix, and just below it every dense eigenvalue with Re > 0 is a
// high-frequency axial or mesh mode (|Im| > 100 omega_G, whose real parts are round-off), so
// `max Re` over the dense spectrum would misreport an instability that the harness ignores.
#[test]
fn mesh_modes_are_never_reported_and_the_followed_eigenvalue_is_in_the_dense_spectrum() {
    let case = cs2_d3();
    let g = galerkin(&case, true);
    let mut o = options(&case, true, 1.0);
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
        assert!(l.im.abs() > 100.0 * g.frequency, "unstable low mode {l}");
    }
}
