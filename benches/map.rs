//! A 200-point map of `examples/cs2-d3.toml` over the sag, 1.5 … 15 m (docs/cli.md `map`:
//! the critical speeds continued in the sag, with and without H, seeded by the default grid
//! of full analyses), against `gallop study` at the same 200 sags (200 full analyses, in
//! parallel on every core as the command runs them), and against the study on one thread;
//! the three side by side in one run.
//!
//! Run: `cargo bench --bench map`.

use criterion::{Criterion, criterion_group, criterion_main};
use gallop::study::{self, StudyGrid};
use gallop_model::map::{DEFAULT_SEEDS, MapRequest, map};
use gallop_model::{Case, GeneratedAssembler, Parameter};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

const POINTS: usize = 200;
const FROM: f64 = 1.5;
const TO: f64 = 15.0;

fn bench(c: &mut Criterion) {
    let case = Case::from_path(&Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/cs2-d3.toml"))
        .expect("case");
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let request = MapRequest {
        parameter: Parameter::Sag,
        from: FROM,
        to: TO,
        points: POINTS,
        seeds: DEFAULT_SEEDS,
    };
    let sags: Vec<f64> = (0..POINTS)
        .map(|i| FROM + (TO - FROM) * i as f64 / (POINTS - 1) as f64)
        .collect();
    let grid = StudyGrid {
        axes: vec![(Parameter::Sag, sags)],
    };
    let mut group = c.benchmark_group("map/cs2-d3-sag-200");
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs(3));
    group.bench_function("map", |b| {
        b.iter(|| map(black_box(&case), &assembler, &request).expect("map"))
    });
    group.sample_size(10);
    group.bench_function("study", |b| {
        b.iter(|| study::run(black_box(&case), &grid, None).expect("study"))
    });
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a thread pool");
    group.bench_function("study-one-thread", |b| {
        b.iter(|| one_thread.install(|| study::run(black_box(&case), &grid, None).expect("study")))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
