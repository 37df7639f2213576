//! One full `critical` analysis (path over the 0–25 m/s grid at 0.1 m/s, sweep, Hopf
//! refinement, with and without H; docs/model.md §3, §7) of `examples/cs2-d3.toml` and
//! `examples/cs1-basic.toml`, with the generated kernel and with the quadrature reference
//! assembler, and its breakdown into the stages of the data flow, each measured on its own
//! over the same 251 grid winds:
//!
//! - `path`: tracing the equilibrium path and landing on every grid wind (docs/model.md §3.1);
//! - `state`: the reference state at each landed swing (prestress solve, docs/model.md §3);
//! - `aero`: the Appendix B coefficients (docs/model.md §4);
//! - `roots-used-warm`: the kernel inputs with the Irvine roots of the trial set only, each
//!   warm-started from the previous wind's;
//! - `assembly`: the generated kernel at every grid wind (docs/model.md §6);
//! - `eigenvalues`: state matrix and spectrum at every grid wind, with and without H
//!   (docs/model.md §7; stack-only for `m + n` in `stability::STATIC_DIMENSIONS`), each
//!   computed afresh;
//! - `eigenvalues-swept`: the same spectra as a sweep computes them, in order of wind, each
//!   two-coordinate block started from the previous wind's eigenvalues;
//! - `refinement`: the refinement of every crossing, with and without H, on the traced path.
//!
//! Run: `cargo bench --bench critical`.

use criterion::{Criterion, criterion_group, criterion_main};
use gallop_model::analysis::CaseAnalysis;
use gallop_model::inputs::{Roots, kernel_inputs};
use gallop_model::path::{PathMatrices, used_sym_indices};
use gallop_model::stability::{self, Circulatory, SweepPoint};
use gallop_model::{Assembler, Case, GeneratedAssembler, ModelError, aero, continuation, state};
use gallop_reference::ReferenceAssembler;
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

/// The full analysis of `critical`: path, then sweep and refinement with and without H, the
/// matrices copied into the analysis's buffer as the `gallop` commands do.
fn critical(case: &Case, assembler: &dyn Assembler) -> usize {
    let analysis = CaseAnalysis::new(case, assembler).expect("path");
    Circulatory::BOTH
        .into_iter()
        .map(|circulatory| {
            analysis
                .analyse(circulatory, &|| {})
                .expect("analysis")
                .critical
                .len()
        })
        .sum()
}

fn load(name: &str) -> Case {
    Case::from_path(&Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("examples/{name}.toml")))
        .expect("case")
}

/// The full analysis, generated vs reference, side by side.
fn bench_full(c: &mut Criterion, name: &str) {
    let case = load(name);
    let generated = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let reference = ReferenceAssembler::new(case.trial.clone());
    let mut group = c.benchmark_group(format!("critical/{name}"));
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs(2));
    group.bench_function("generated", |b| {
        b.iter(|| critical(black_box(&case), &generated))
    });
    group.sample_size(10);
    group.bench_function("reference", |b| {
        b.iter(|| critical(black_box(&case), &reference))
    });
    group.finish();
}

/// The stages of the analysis with the generated kernel, each on its own.
fn bench_breakdown(c: &mut Criterion, name: &str) {
    let case = load(name);
    let winds = case.wind.speeds();
    let generated = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let path = PathMatrices::new(&case, &generated, &winds).expect("path");
    // The bundled examples' paths do not fold: one leg holds every grid wind.
    assert_eq!(path.legs().len(), 1, "{name} folds");
    let points = &path.legs()[0].points;
    let used = used_sym_indices(&case.trial);
    let sweeps: Vec<(Circulatory, Vec<SweepPoint>)> = Circulatory::BOTH
        .into_iter()
        .map(|h| {
            let s =
                stability::sweep::<ModelError, _>(&winds, h, |u, out| path.matrices_at(0, u, out));
            (h, s.expect("sweep"))
        })
        .collect();
    let matrices: Vec<_> = points
        .iter()
        .map(|p| generated.assemble(&p.inputs).expect("assembly"))
        .collect();

    let mut group = c.benchmark_group(format!("breakdown/{name}"));
    group.warm_up_time(Duration::from_millis(300));
    group.measurement_time(Duration::from_secs(1));
    group.bench_function("path", |b| {
        b.iter(|| {
            let traced = continuation::trace_path(&case, 25.0).expect("trace");
            continuation::follow_on(&case, &traced, black_box(&winds)).expect("landing")
        })
    });
    group.bench_function("path-trace-only", |b| {
        b.iter(|| continuation::trace_path(&case, black_box(25.0)).expect("trace"))
    });
    group.bench_function("state", |b| {
        b.iter(|| {
            for p in points {
                black_box(state::state_at(&case, p.state.wind, black_box(p.state.phi)).ok());
            }
        })
    });
    group.bench_function("aero", |b| {
        b.iter(|| {
            for p in points {
                let (w, phi) = (p.state.wind, black_box(p.state.phi));
                black_box(aero::coefficients(&case.section, &case.air, &case.cable, w, phi).ok());
            }
        })
    });
    group.bench_function("roots-used-warm", |b| {
        b.iter(|| {
            let mut warm = None;
            for p in points {
                let roots = Roots::only(&used).warm_from(warm.as_ref());
                let inputs = kernel_inputs(&case, &p.state, &p.aero, roots).expect("inputs");
                warm = Some(inputs.sym_roots);
                black_box(&inputs);
            }
        })
    });
    group.bench_function("assembly", |b| {
        b.iter(|| {
            for p in points {
                black_box(generated.assemble(black_box(&p.inputs)).ok());
            }
        })
    });
    group.bench_function("eigenvalues", |b| {
        b.iter(|| {
            for m in &matrices {
                for h in Circulatory::BOTH {
                    black_box(stability::eigenvalues(black_box(m), h).ok());
                }
            }
        })
    });
    group.bench_function("eigenvalues-swept", |b| {
        let mut values = Vec::new();
        b.iter(|| {
            for h in Circulatory::BOTH {
                let mut history = stability::SpectrumHistory::default();
                for m in &matrices {
                    black_box(
                        stability::spectrum_into(black_box(m), h, &mut values, &mut history).ok(),
                    );
                }
            }
        })
    });
    group.bench_function("refinement", |b| {
        b.iter(|| {
            for (h, sweep) in &sweeps {
                stability::critical_speeds::<ModelError, _>(
                    sweep,
                    *h,
                    path.leg_matrices(0, &|| {}),
                )
                .expect("refinement");
            }
        })
    });
    group.finish();
}

fn bench(c: &mut Criterion) {
    for name in ["cs2-d3", "cs1-basic"] {
        bench_full(c, name);
        bench_breakdown(c, name);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
