//! One full `critical` analysis (path over the 0–25 m/s grid at 0.1 m/s, sweep, Hopf
//! refinement, with and without H) of `examples/cs2-d3.toml` with the quadrature reference
//! assembler: the baseline the generated kernels are compared with (issue 3, issue 5).
//!
//! Run: `cargo bench --bench critical`.

use criterion::{Criterion, criterion_group, criterion_main};
use gallop_model::analysis::PathMatrices;
use gallop_model::{Case, ModelError, stability};
use gallop_verify::ReferenceAssembler;
use std::hint::black_box;
use std::path::Path;

fn critical(case: &Case, assembler: &ReferenceAssembler) -> usize {
    let winds = case.wind.speeds();
    let path = PathMatrices::new(case, assembler, &winds).expect("path");
    [true, false]
        .iter()
        .map(|&with_h| {
            stability::analyse::<ModelError, _>(&winds, with_h, |u| path.matrices_at(u))
                .expect("analysis")
                .critical
                .len()
        })
        .sum()
}

fn bench(c: &mut Criterion) {
    let case = Case::from_path(&Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/cs2-d3.toml"))
        .expect("case");
    let reference = ReferenceAssembler::new(case.trial.clone());
    let mut group = c.benchmark_group("critical cs2-d3");
    group.sample_size(20);
    group.bench_function("reference assembler", |b| {
        b.iter(|| critical(black_box(&case), &reference))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
