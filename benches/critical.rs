//! One full `critical` analysis (path over the 0–25 m/s grid at 0.1 m/s, sweep, Hopf
//! refinement, with and without H; SPEC §3, §7) of `examples/cs2-d3.toml` and
//! `examples/cs1-basic.toml`, with the generated kernel and with the quadrature reference
//! assembler, and its breakdown into the stages of the data flow, each measured on its own
//! over the same 251 grid winds (issue 5):
//!
//! - `path`: tracing the equilibrium path and landing on every grid wind (SPEC §3.1);
//! - `state`: the reference state at each landed swing (prestress solve, SPEC §3);
//! - `aero`: the Appendix B coefficients (SPEC §4);
//! - `roots-all-cold` / `roots-used-warm`: the eight Irvine roots by Brent's method at every
//!   wind (the old `kernel_inputs`) beside the roots of the trial set only, warm-started;
//! - `assembly`: the generated kernel at every grid wind (SPEC §6);
//! - `eigenvalues`: state matrix and spectrum at every grid wind, with and without H (SPEC §7;
//!   stack-only for `m + n` in `stability::STATIC_DIMENSIONS`);
//! - `refinement` / `refinement-retrace`: the refinement of every crossing, with and without
//!   H, on the traced path (what `critical` does) beside re-tracing the path from `U = 0` for
//!   every refinement wind (what it did before issue 5).
//!
//! Run: `cargo bench --bench critical`.

use criterion::{Criterion, criterion_group, criterion_main};
use gallop_model::analysis::{PathMatrices, at_wind, used_sym_indices};
use gallop_model::inputs::kernel_inputs_warm;
use gallop_model::stability::{self, SweepPoint};
use gallop_model::trial::irvine_roots;
use gallop_model::{Assembler, Case, GeneratedAssembler, ModelError, aero, continuation, state};
use gallop_reference::ReferenceAssembler;
use nalgebra::{Complex, Matrix2, Matrix4, Schur};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

/// The full analysis of `critical`: path, then sweep and refinement with and without H, the
/// matrices copied into the analysis's buffer as the `gallop` commands do.
fn critical(case: &Case, assembler: &dyn Assembler) -> usize {
    let winds = case.wind.speeds();
    let path = PathMatrices::new(case, assembler, &winds).expect("path");
    [true, false]
        .iter()
        .map(|&with_h| {
            stability::analyse_with::<ModelError, _>(&winds, with_h, |u, out| {
                path.matrices_into(u, out)
            })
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
    let points = path.points();
    let used = used_sym_indices(&case.trial);
    let sweeps: Vec<(bool, Vec<SweepPoint>)> = [true, false]
        .iter()
        .map(|&h| {
            let s = stability::sweep_with::<ModelError, _>(&winds, h, |u, out| {
                path.matrices_into(u, out)
            });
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
    group.bench_function("roots-all-cold", |b| {
        b.iter(|| {
            for p in points {
                black_box(irvine_roots(black_box(p.state.lambda2)).ok());
            }
        })
    });
    group.bench_function("roots-used-warm", |b| {
        b.iter(|| {
            let mut warm = None;
            for p in points {
                let inputs = kernel_inputs_warm(&case, &p.state, &p.aero, &used, warm.as_ref())
                    .expect("inputs");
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
                for h in [true, false] {
                    black_box(stability::eigenvalues(black_box(m), h).ok());
                }
            }
        })
    });
    if matrices[0].dim() == 2 {
        group.bench_function("eigenvalues-static4", |b| {
            b.iter(|| {
                for m in &matrices {
                    for h in [true, false] {
                        black_box(static_spectrum(black_box(m), h));
                    }
                }
            })
        });
    }
    group.bench_function("refinement", |b| {
        b.iter(|| {
            for (h, sweep) in &sweeps {
                stability::critical_speeds_with::<ModelError, _>(sweep, *h, |u, out| {
                    path.matrices_into(u, out)
                })
                .expect("refinement");
            }
        })
    });
    group.sample_size(10);
    group.bench_function("refinement-retrace", |b| {
        b.iter(|| {
            for (h, sweep) in &sweeps {
                stability::critical_speeds::<ModelError, _>(sweep, *h, |u| {
                    match points.binary_search_by(|p| p.state.wind.total_cmp(&u)) {
                        Ok(i) => Ok(matrices[i].clone()),
                        Err(_) => Ok(generated.assemble(&at_wind(&case, u)?.inputs)?),
                    }
                })
                .expect("refinement");
            }
        })
    });
    group.finish();
}

/// What a fixed-size eigenvalue path would cost for `m + n = 2` (a proposal for
/// `stability::eigen`, measured here only): the same state matrix and nalgebra's same real
/// Schur algorithm on a stack `Matrix4`, no heap; eigenvalues of the 2×2 blocks in closed form.
fn static_spectrum(m: &gallop_model::Matrices, with_h: bool) -> Option<[Complex<f64>; 4]> {
    let mass = Matrix2::from_fn(|i, j| m.m[(i, j)]);
    let stiffness = Matrix2::from_fn(|i, j| m.k[(i, j)] + if with_h { m.h[(i, j)] } else { 0.0 });
    let damping = Matrix2::from_fn(|i, j| m.c[(i, j)]);
    let lu = mass.lu();
    let lower_k = lu.solve(&(-stiffness))?;
    let lower_c = lu.solve(&(-damping))?;
    let mut a = Matrix4::zeros();
    a[(0, 2)] = 1.0;
    a[(1, 3)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            a[(2 + i, j)] = lower_k[(i, j)];
            a[(2 + i, 2 + j)] = lower_c[(i, j)];
        }
    }
    let t = Schur::try_new(a, f64::EPSILON, 4000)?.unpack().1;
    let mut out = [Complex::new(0.0, 0.0); 4];
    let mut i = 0;
    while i < 4 {
        if i + 1 < 4 && t[(i + 1, i)] != 0.0 {
            let (p, q, r, s) = (t[(i, i)], t[(i, i + 1)], t[(i + 1, i)], t[(i + 1, i + 1)]);
            let mean = 0.5 * (p + s);
            let disc = 0.25 * (p - s) * (p - s) + q * r;
            let root = Complex::new(disc, 0.0).sqrt();
            out[i] = Complex::new(mean, 0.0) + root;
            out[i + 1] = Complex::new(mean, 0.0) - root;
            i += 2;
        } else {
            out[i] = Complex::new(t[(i, i)], 0.0);
            i += 1;
        }
    }
    Some(out)
}

fn bench(c: &mut Criterion) {
    for name in ["cs2-d3", "cs1-basic"] {
        bench_full(c, name);
        bench_breakdown(c, name);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
