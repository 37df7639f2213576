//! The per-wind loop of the sweep allocates nothing but its output records:
//! a counting global allocator in its own test binary.

use gallop_model::path::PathMatrices;
use gallop_model::stability::{Circulatory, StabilityError, sweep};
use gallop_model::{Assembler, Case, GeneratedAssembler, InPlane, ModelError, TrialSet};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::Path;

/// Counts every allocation and reallocation, per thread (tests run on parallel threads; each
/// counts only its own).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// Adds one to this thread's count (nothing once the thread is being torn down).
fn count_one() {
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

/// This thread's count so far.
fn allocations_so_far() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_one();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_one();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn sample_cable() -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/cs2-d3.toml");
    Case::from_path(&path).expect("example case")
}

fn grid(count: usize) -> Vec<f64> {
    (0..count)
        .map(|i| 0.5 + 19.5 * i as f64 / (count - 1) as f64)
        .collect()
}

/// Allocations made while `run` runs.
fn allocations_of<T>(run: impl FnOnce() -> T) -> (usize, T) {
    let before = allocations_so_far();
    let result = run();
    let after = allocations_so_far();
    (after - before, result)
}

/// Output allocations of one sweep point: its `eigenvalues` and its `tracked` vectors, each
/// allocated once at its exact length.
const PER_POINT: usize = 2;

/// Allocations of [`sweep`] over `count` winds on the sample cable with `trial`, the
/// generated kernel assembling into the sweep's buffer at every wind (the path and the kernel
/// inputs are computed before counting).
fn assembling_sweep(trial: &TrialSet, count: usize) -> usize {
    let mut case = sample_cable();
    case.trial = trial.clone();
    let assembler = GeneratedAssembler::new(trial).expect("catalogue set");
    let winds = grid(count);
    let path = PathMatrices::new(&case, &assembler, &winds).expect("path");
    let points = &path.legs()[0].points;
    let (allocations, sweep) = allocations_of(|| {
        sweep::<ModelError, _>(&winds, Circulatory::Kept, |u, out| {
            let index = points
                .binary_search_by(|p| p.state.wind.total_cmp(&u))
                .map_err(|_| StabilityError::EmptyWindGrid)?;
            Ok(assembler.assemble_into(&points[index].inputs, out)?)
        })
    });
    assert_eq!(sweep.expect("sweep").len(), count);
    allocations
}

/// Allocations of [`sweep`] over `count` winds on the sample cable, filled by
/// [`PathMatrices::matrices_at`] (what the `gallop` commands do).
fn path_sweep(count: usize) -> usize {
    let case = sample_cable();
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let winds = grid(count);
    let path = PathMatrices::new(&case, &assembler, &winds).expect("path");
    let (allocations, sweep) = allocations_of(|| {
        sweep::<ModelError, _>(&winds, Circulatory::Neglected, |u, out| {
            path.matrices_at(0, u, out)
        })
    });
    assert_eq!(sweep.expect("sweep").len(), count);
    allocations
}

fn set(in_plane: &[InPlane], out_of_plane: &[u32]) -> TrialSet {
    TrialSet {
        in_plane: in_plane.to_vec(),
        out_of_plane: out_of_plane.to_vec(),
    }
}

// Protects the allocation-free loop of the sweep with the generated kernel assembling at every
// wind: 100 more winds cost exactly 100 × 2 allocations (the two vectors of each record), for
// the paper's {sym1; w1} (state dimension 4) and the largest static size, a permuted
// {anti2, sym2, anti1, sym1; w4, w3, w2, w1} (state dimension 16, kernel reordered).
#[test]
fn the_sweep_loop_allocates_only_its_records() {
    use InPlane::{Anti, Sym};
    let sets = [
        set(&[Sym(1)], &[1]),
        set(&[Anti(2), Sym(2), Anti(1), Sym(1)], &[4, 3, 2, 1]),
    ];
    for trial in &sets {
        let short = assembling_sweep(trial, 50);
        let long = assembling_sweep(trial, 150);
        eprintln!("{trial}: 50 winds {short} allocations, 150 winds {long}");
        assert_eq!(
            long - short,
            PER_POINT * 100,
            "{trial}: 50 winds {short}, 150 winds {long}"
        );
    }
}

// Protects the fill-in path of the commands: copying the grid's matrices into the sweep's
// buffer adds no allocation per wind either.
#[test]
fn the_path_fed_sweep_allocates_only_its_records() {
    let short = path_sweep(50);
    let long = path_sweep(150);
    eprintln!("path-fed: 50 winds {short} allocations, 150 winds {long}");
    assert_eq!(
        long - short,
        PER_POINT * 100,
        "50 winds {short}, 150 winds {long}"
    );
}
