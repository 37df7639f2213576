//! Every catalogue kernel (docs/model.md §6) measured side by side, in one run, against
//! - the quadrature reference assembler (`gallop-verify`) on identical inputs, and
//! - its *floor*: the transcendental calls the kernel makes (counted from its generated source,
//!   see [`floor_calls`]) on black-boxed arguments, and nothing else;
//! - the *floor before reduction*: the same for the calls the kernel would make without the
//!   generator's `reduce` stage (one call per distinct special function, counted by
//!   `gallop-codegen` from the unreduced kernel), the cost a one-call-per-atom generator
//!   cannot go below;
//! - its derivative kernel (`tangent`: the matrices and their exact directional derivatives
//!   along a tangent moving every input).
//!
//! The inputs are those of `examples/cs2-d3.toml` at U = 10 m/s (all eight Irvine roots set).
//! `scripts/bench-report` turns criterion's estimates into the README's tables; the generated
//! line count of each kernel is read from its file by the same script.
//!
//! Run: `cargo bench --bench kernels` (a few minutes; `-- floor` or `-- generated` for parts).

use criterion::{Criterion, criterion_group, criterion_main};
use gallop_kernels::{CATALOGUE, KernelEntry, KernelInputs};
use gallop_model::path::at_wind;
use gallop_model::{Assembler, Case, TrialSet};
use gallop_reference::ReferenceAssembler;
use std::collections::HashMap;
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

/// The libm calls of one kernel call, by kind, counted from its generated source: every
/// `.sin()`, `.cos()`, `.exp()`, `.exp_m1()` call site once, and `support::exp_pair` (one
/// `exp` or `exp_m1` call, by the sign of a branch) as one `exp`. The other support functions
/// the reduced kernels call (`sinc_from`, `one_minus_cos_from`, `ep_real_from`, `ep_from`) take
/// values the kernel already computed and call no libm function; any other `support::` call
/// stops the benchmark, so the count cannot silently miss one. `sqrt` and `powi` are not
/// transcendental (one instruction, or multiplications) and are left out.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
struct FloorCalls {
    sin: usize,
    cos: usize,
    exp: usize,
    exp_m1: usize,
}

impl FloorCalls {
    fn total(&self) -> usize {
        self.sin + self.cos + self.exp + self.exp_m1
    }
}

/// Support functions that make no libm call (their callers pass the transcendental values).
const CALL_FREE_SUPPORT: [&str; 5] = [
    "sinc_from(",
    "one_minus_cos_from(",
    "ep_real_from(",
    "ep_from(",
    "ep1_imag_from(",
];

/// Counts the transcendental calls in a generated kernel's source (see [`FloorCalls`]).
fn floor_calls(name: &str, source: &str) -> FloorCalls {
    let count = |pattern: &str| source.matches(pattern).count();
    let exp_pair = count("support::exp_pair(");
    let call_free: usize = CALL_FREE_SUPPORT
        .iter()
        .map(|f| count(&format!("support::{f}")))
        .sum();
    let support_calls = count("support::") - count("support::C64");
    assert_eq!(
        support_calls,
        exp_pair + call_free,
        "kernel {name} calls a support function the floor does not know"
    );
    FloorCalls {
        sin: count(".sin()"),
        cos: count(".cos()"),
        exp: count(".exp()") + exp_pair,
        exp_m1: count(".exp_m1()"),
    }
}

/// The calls of every catalogue kernel before and after the generator's `reduce` stage, by
/// name, as `gallop-codegen` counts them (the same description and catalogue as the
/// checked-in kernels).
fn codegen_calls() -> HashMap<String, (FloorCalls, usize)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let generation = gallop_codegen::regen::generate(root).expect("regen of the catalogue");
    generation
        .stats
        .into_iter()
        .map(|s| {
            let b = s.counts.before_reduction;
            let before = FloorCalls {
                sin: b.sin,
                cos: b.cos,
                exp: b.exp,
                exp_m1: b.exp_m1,
            };
            (s.name, (before, s.counts.transcendental_calls))
        })
        .collect()
}

/// The generated source of a catalogue kernel's value entry points (its file up to the
/// derivative kernel that follows them).
fn kernel_source(entry: &KernelEntry) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("kernels/src/generated")
        .join(format!("{}.rs", entry.name));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let tangent = format!("pub fn {}_tangent_into(", entry.name);
    let end = text.find(&tangent).unwrap_or(text.len());
    let end = text[..end].rfind("\n///").unwrap_or(end);
    text[..end].to_string()
}

/// Arguments of the floor's calls: 64 distinct values in the range the kernels see
/// (`b_j / 2` up to ~25, `−l kappa sqrt(EI/GJ)` of order −1 … −10).
fn floor_arguments() -> [f64; 64] {
    std::array::from_fn(|i| 0.37 + 0.391 * i as f64)
}

/// The floor: `calls` transcendental calls on black-boxed arguments, their results summed (so
/// none is optimised away) and nothing else.
fn floor(calls: &FloorCalls, args: &[f64; 64]) -> f64 {
    let mut sum = 0.0;
    let mut i = 0;
    let mut next = || {
        i = (i + 1) & 63;
        black_box(args[i])
    };
    for _ in 0..calls.sin {
        sum += next().sin();
    }
    for _ in 0..calls.cos {
        sum += next().cos();
    }
    for _ in 0..calls.exp {
        sum += (-next()).exp();
    }
    for _ in 0..calls.exp_m1 {
        sum += (-next()).exp_m1();
    }
    sum
}

/// The trial set of a catalogue entry.
fn trial_of(entry: &KernelEntry) -> TrialSet {
    let in_plane: Vec<String> = entry.in_plane.iter().map(|s| s.to_string()).collect();
    let out: Vec<i64> = entry.out_of_plane.iter().map(|&k| i64::from(k)).collect();
    TrialSet::from_case_fields(&in_plane, &out).expect("catalogue sets are valid")
}

/// Kernel inputs of cs2-d3 at 10 m/s.
fn inputs() -> KernelInputs {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/cs2-d3.toml");
    let case = Case::from_path(&path).expect("case");
    at_wind(&case, 10.0).expect("state").inputs
}

/// Row-major output buffers of the largest catalogue kernel (`N = 16`), allocated once.
type Buffers = [[f64; 256]; 4];

/// One kernel call through its type-erased entry point into reused buffers (the kernel writes
/// all `N²` entries of each, so nothing needs clearing between calls).
fn run_kernel(entry: &KernelEntry, inputs: &KernelInputs, buf: &mut Buffers) -> f64 {
    let [m, c, k, h] = buf;
    (entry.kernel)(inputs, m, c, k, h);
    m[0] + c[0] + k[0] + h[1]
}

/// One derivative-kernel call (values and the derivatives along `tangent`) into reused
/// buffers.
fn run_tangent(
    entry: &KernelEntry,
    inputs: &KernelInputs,
    tangent: &KernelInputs,
    buf: &mut Buffers,
    d_buf: &mut Buffers,
) -> f64 {
    let [m, c, k, h] = buf;
    let [dm, dc, dk, dh] = d_buf;
    (entry.tangent)(inputs, tangent, m, c, k, h, dm, dc, dk, dh);
    m[0] + dm[0] + dk[0] + dh[1]
}

/// A tangent moving every input: 1e-3 of each, alternating in sign.
fn tangent_of(inputs: &KernelInputs) -> KernelInputs {
    let x = inputs.to_array();
    KernelInputs::from_array(&std::array::from_fn(|i| {
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        sign * 1e-3 * x[i]
    }))
}

/// Writes each kernel's size, floor calls and generated lines as JSON lines to
/// `target/criterion/kernel-meta.jsonl`, for `scripts/bench-report`.
fn write_meta(codegen: &HashMap<String, (FloorCalls, usize)>) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/criterion");
    let lines: Vec<String> = CATALOGUE
        .iter()
        .map(|entry| {
            let source = kernel_source(entry);
            let calls = floor_calls(entry.name, &source);
            let before = codegen[entry.name].0;
            format!(
                "{{\"name\":\"{}\",\"m\":{},\"n\":{},\"lines\":{},\"floor_calls\":{},\"sin\":{},\"cos\":{},\"exp\":{},\"exp_m1\":{},\"floor_calls_before\":{}}}",
                entry.name,
                entry.in_plane.len(),
                entry.out_of_plane.len(),
                source.lines().count(),
                calls.total(),
                calls.sin,
                calls.cos,
                calls.exp,
                calls.exp_m1,
                before.total()
            )
        })
        .collect();
    if std::fs::create_dir_all(&dir).is_ok() {
        let _ = std::fs::write(dir.join("kernel-meta.jsonl"), lines.join("\n") + "\n");
    }
}

fn bench(c: &mut Criterion) {
    let codegen = codegen_calls();
    write_meta(&codegen);
    let inputs = inputs();
    let tangent = tangent_of(&inputs);
    let args = floor_arguments();
    for entry in CATALOGUE {
        let calls = floor_calls(entry.name, &kernel_source(entry));
        let (before, codegen_total) = codegen[entry.name];
        assert_eq!(
            calls.total(),
            codegen_total,
            "{}: the source shows {} calls, gallop-codegen counts {codegen_total}",
            entry.name,
            calls.total()
        );
        let trial = trial_of(entry);
        let reference = ReferenceAssembler::new(trial);
        let mut group = c.benchmark_group(format!("kernel/{}", entry.name));
        group.warm_up_time(Duration::from_millis(300));
        group.measurement_time(Duration::from_millis(800));
        let mut buf: Buffers = [[0.0; 256]; 4];
        group.bench_function("generated", |b| {
            b.iter(|| run_kernel(entry, black_box(&inputs), &mut buf))
        });
        let mut d_buf: Buffers = [[0.0; 256]; 4];
        group.bench_function("tangent", |b| {
            b.iter(|| {
                run_tangent(
                    entry,
                    black_box(&inputs),
                    black_box(&tangent),
                    &mut buf,
                    &mut d_buf,
                )
            })
        });
        group.bench_function("floor", |b| b.iter(|| floor(&calls, &args)));
        group.bench_function("floor-before-reduction", |b| {
            b.iter(|| floor(&before, &args))
        });
        group.sample_size(10);
        group.warm_up_time(Duration::from_millis(100));
        group.measurement_time(Duration::from_millis(500));
        group.bench_function("reference", |b| {
            b.iter(|| reference.assemble(black_box(&inputs)).expect("reference"))
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
