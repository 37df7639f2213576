//! One complete-model critical-speed computation (docs/model.md §8): CS2-like, `d0 = 3 m`,
//! {sym1; w1}, the case's `J1`, on the default graded grid (≈ 700 dofs, accurate to about
//! 1e-8 in the critical speed; verify/tests/complete_stability.rs) and on one refinement of it.
//!
//! Run: `cargo bench --bench complete`.

use criterion::{Criterion, criterion_group, criterion_main};
use gallop_complete::{CriticalOptions, critical_speed, galerkin_critical};
use gallop_model::stability::Circulatory;
use gallop_model::{Case, GeneratedAssembler};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/cs2-d3.toml");
    let case = Case::from_path(&path).expect("case");
    let assembler = GeneratedAssembler::new(&case.trial).expect("kernel");
    let galerkin = galerkin_critical(&case, &assembler, Circulatory::Kept)
        .expect("Galerkin analysis")
        .expect("cs2-d3 loses stability");
    let options = CriticalOptions::for_case(&case);
    let refined = CriticalOptions {
        grid: options.grid.refined(),
        ..options
    };
    let mut group = c.benchmark_group("complete critical cs2-d3");
    group.sample_size(10);
    for (name, opts) in [("default grid", options), ("refined grid", refined)] {
        let result = critical_speed(&case, &galerkin, &opts).expect("complete critical speed");
        println!(
            "{name}: {} dofs, U = {:.9} m/s ({:+.4} % from Galerkin)",
            result.dofs,
            result.wind,
            100.0 * result.relative_difference
        );
        group.bench_function(name, |b| {
            b.iter(|| {
                critical_speed(black_box(&case), &galerkin, &opts)
                    .expect("run")
                    .wind
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
