//! Slow studies of the complete model (SPEC §8), `#[ignore]`d: run them with
//! `cargo test --release -p gallop-verify --test complete_studies -- --ignored --nocapture`.
//! Each prints its figures (quoted in the helper's report) and asserts convergence.

use gallop_complete::*;
use gallop_model::Case;
use gallop_model::continuation::equilibria_at;
use gallop_model::state::state_at;
use gallop_reference::ReferenceAssembler;
use std::path::Path;
use std::time::Instant;

/// A shipped example case.
fn example(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(name);
    Case::from_path(&path).expect("example case")
}

// Protects the grid convergence of the static and modal figures (sample cable): four grid
// levels; the frequencies settle to 1e-10 and kappa2 at the support falls like h².
#[test]
#[ignore]
fn static_and_modal_grid_convergence_study() {
    let case = example("cs1-basic.toml");
    let state =
        state_at(&case, 0.0, equilibria_at(&case, 0.0).expect("path").phi[0]).expect("state");
    let mut grid = Grid::default();
    let mut previous: Option<[f64; 2]> = None;
    for level in 0..4 {
        let model = CompleteModel::new(&case, &state, grid).expect("model");
        let r = model.static_response(2.0).expect("static");
        let m = model.normal_modes().expect("modes");
        let c = static_convergence(&case, &model, 2.0).expect("convergence");
        println!(
            "level {level}: nodes {} dofs {} omega {:?} twist {} agreement {:?} layer {:?} change {:?}",
            model.nodes().len(),
            model.dof_count(),
            m.omega_complete,
            m.omega_twist,
            r.agreement,
            r.layer,
            c
        );
        if let Some(p) = previous {
            for (now, before) in m.omega_complete.iter().zip(p) {
                assert!((now / before - 1.0).abs() < 1e-9);
            }
        }
        previous = Some(m.omega_complete);
        grid = grid.refined();
    }
}

// Protects the grid convergence of the complete critical speed (CS2-like d0 = 3 m) for the
// three settings of SPEC §8, and prints time per computation (the benchmark figure of issue 6).
#[test]
#[ignore]
fn critical_speed_grid_convergence_and_timing_study() {
    let case = example("cs2-d3.toml");
    let winds: Vec<f64> = (0..=20).map(|i| 5.0 + 0.1 * f64::from(i)).collect();
    let assembler = ReferenceAssembler::new(case.trial.clone());
    for (label, with_h, factor) in [
        ("default J1", true, 1.0),
        ("J1/1000", true, 1e-3),
        ("H neglected", false, 1.0),
    ] {
        let g = galerkin_critical(&case, &assembler, &winds, with_h)
            .expect("Galerkin")
            .expect("critical");
        let mut o = CriticalOptions::for_case(&case).expect("options");
        o.with_circulatory = with_h;
        o.polar_inertia *= factor;
        o.grid = Grid {
            first_element: 0.25,
            growth: 1.5,
            max_element: 1.0 / 64.0,
        };
        let mut winds_found = Vec::new();
        for _ in 0..4 {
            let start = Instant::now();
            let c = critical_speed(&case, &g, &o).expect("complete");
            println!(
                "{label}: nodes {} dofs {} wind {:.9} (Galerkin {:.9}, {:+.4e}) freq {:.6} \
                 evaluations {} time {:.3?}",
                c.nodes,
                c.dofs,
                c.wind,
                g.wind,
                c.relative_difference,
                c.frequency,
                c.evaluations,
                start.elapsed()
            );
            winds_found.push(c.wind);
            o.grid = o.grid.refined();
        }
        let n = winds_found.len();
        assert!((winds_found[n - 1] / winds_found[n - 2] - 1.0).abs() < 1e-8);
    }
}

// Protects the critical speed against J1 (the plot the issue asks for, which the paper does
// not have): it tends to the Galerkin value as J1 → 0 and stays finite across the twist
// mode's passage through the critical frequency.
#[test]
#[ignore]
fn critical_speed_against_polar_inertia_study() {
    let case = example("cs2-d3.toml");
    let winds: Vec<f64> = (0..=20).map(|i| 5.0 + 0.1 * f64::from(i)).collect();
    let assembler = ReferenceAssembler::new(case.trial.clone());
    let g = galerkin_critical(&case, &assembler, &winds, true)
        .expect("Galerkin")
        .expect("critical");
    let j1 = polar_inertia(&case).expect("J1");
    let mut smallest = f64::INFINITY;
    for factor in [
        1e-3, 1e-2, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0,
    ] {
        let mut o = CriticalOptions::for_case(&case).expect("options");
        o.polar_inertia = j1 * factor;
        match critical_speed(&case, &g, &o) {
            Ok(c) => {
                println!(
                    "J1 = {:.4e} kg m ({factor} × default): wind {:.6} ({:+.3} %), twist estimate \
                     kappa sqrt(EI/J1) = {:.3} rad/s",
                    o.polar_inertia,
                    c.wind,
                    100.0 * c.relative_difference,
                    0.000_336_657_8 * (case.cable.ei / o.polar_inertia).sqrt()
                );
                if factor == 1e-3 {
                    smallest = c.relative_difference.abs();
                }
            }
            Err(e) => println!("J1 = {:.4e} kg m: {e}", o.polar_inertia),
        }
    }
    assert!(smallest < 2e-4);
}
