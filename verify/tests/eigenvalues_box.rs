//! The small-matrix eigenvalue solver against nalgebra's general one (docs/verification.md §2):
//! state matrices of seeded random cases of the parameter box ([`harness::random_case`]), at
//! winds spread over each case's equilibrium path, with and without `H`, for every trial-set
//! size the analyses use — the five sets of the random cases and the (8, 8) set — have the
//! same eigenvalues by [`eigenvalues_of`] (block split by parity, balancing, Hessenberg,
//! double-shift QR) as by nalgebra's real Schur decomposition of the whole matrix, to
//! `1e-12 max|lambda|`; and so do the spectra of whole sweeps, where each block starts from
//! the previous winds' eigenvalues ([`spectrum_into`] with a [`SpectrumHistory`]: a block of
//! two to four coordinates by Newton on its characteristic polynomial, certified by inclusion
//! disks; a larger one by the QR iteration shifted by them).

use gallop_model::analysis::CaseAnalysis;
use gallop_model::stability::{
    Circulatory, Complex, SpectrumHistory, eigenvalues_of, spectrum_distance, spectrum_into,
    state_matrix,
};
use gallop_model::trial::TrialSet;
use gallop_model::{Case, GeneratedAssembler};
use gallop_verify::harness::{self, Rng};
use nalgebra::DMatrix;
use std::collections::BTreeMap;

/// State matrices compared per trial-set size, at least.
const PER_SIZE: usize = 2000;

/// Swept state matrices compared per state dimension, at least (five dimensions: over 10⁴
/// in all).
const SWEPT_PER_SIZE: usize = 2100;

/// Grid winds taken from each case's path.
const WINDS_PER_CASE: usize = 12;

/// The (8, 8) set of the catalogue.
fn eight_by_eight() -> TrialSet {
    let in_plane: Vec<String> = (1..=4)
        .flat_map(|j| [format!("sym{j}"), format!("anti{j}")])
        .collect();
    TrialSet::from_case_fields(&in_plane, &(1..=8).collect::<Vec<i64>>()).expect("(8, 8)")
}

/// How far `ours` is from nalgebra's eigenvalues of the state matrix `a`, relative to
/// `max|lambda|`, asserted within `1e-12` (the failure names `what` was compared).
fn relative_to_nalgebra(ours: &[Complex<f64>], a: &DMatrix<f64>, what: &dyn Fn() -> String) -> f64 {
    let theirs: Vec<Complex<f64>> = a.clone().complex_eigenvalues().iter().copied().collect();
    let scale = theirs.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let relative = spectrum_distance(ours, &theirs) / scale;
    assert!(relative <= 1e-12, "{}: {relative:e} of max|lambda|", what());
    relative
}

/// Compares the spectra at up to [`WINDS_PER_CASE`] grid winds of `case`; returns how many
/// matrices were compared and the worst relative difference.
fn compare(case: &Case) -> (usize, f64) {
    let assembler = GeneratedAssembler::new(&case.trial).expect("a catalogue set");
    let analysis = CaseAnalysis::new(case, &assembler).expect("a valid case has a path");
    let grid: Vec<_> = analysis.path().grid().collect();
    let every = (grid.len() / WINDS_PER_CASE).max(1);
    let (mut count, mut worst) = (0, 0.0f64);
    for (point, matrices) in grid.iter().step_by(every) {
        for circulatory in Circulatory::BOTH {
            let a = state_matrix(matrices, circulatory).expect("state matrix");
            let ours = eigenvalues_of(&a).expect("spectrum").values;
            let relative = relative_to_nalgebra(&ours, &a, &|| {
                format!(
                    "{} at U = {} ({circulatory:?})",
                    case.trial, point.state.wind
                )
            });
            worst = worst.max(relative);
            count += 1;
        }
    }
    (count, worst)
}

#[test]
fn the_qr_iteration_gives_nalgebras_eigenvalues_on_the_parameter_box() {
    let mut rng = Rng::seeded(2027);
    let mut by_size: BTreeMap<usize, (usize, f64)> = BTreeMap::new();
    let mut cases = 0;
    // State dimensions 4 ({sym1; w1}, {anti1; w2}), 8, 12, 16 and 32.
    while by_size.len() < 5 || by_size.values().any(|(n, _)| *n < PER_SIZE) {
        let mut case = harness::random_case(&mut rng);
        if cases % 6 == 5 {
            case.trial = eight_by_eight();
        }
        cases += 1;
        let size = 2 * case.trial.functions().len();
        if by_size.get(&size).is_some_and(|(n, _)| *n >= PER_SIZE) {
            continue;
        }
        let (count, worst) = compare(&case);
        let entry = by_size.entry(size).or_insert((0, 0.0));
        entry.0 += count;
        entry.1 = entry.1.max(worst);
    }
    let total: usize = by_size.values().map(|(n, _)| n).sum();
    for (size, (n, worst)) in &by_size {
        eprintln!("state dimension {size}: {n} matrices, worst {worst:.2e} of max|lambda|");
    }
    assert!(total >= 10_000, "{total} matrices");
}

/// What [`compare_sweep`] found over the matrices of one state dimension.
#[derive(Debug, Default, Clone, Copy)]
struct Swept {
    matrices: usize,
    /// Blocks after the first wind of each sweep (the first has no estimates).
    blocks: usize,
    /// Blocks polished from the previous winds' eigenvalues (certified roots of their
    /// characteristic polynomials).
    polished: usize,
    /// Blocks the QR iteration, shifted by those eigenvalues, put in their places.
    followed: usize,
    /// The worst difference from nalgebra, relative to `max|lambda|`.
    worst: f64,
}

/// Compares the spectrum of every grid wind of `case` as a sweep computes it (one history
/// through the whole grid, in path order) with nalgebra's.
fn compare_sweep(case: &Case) -> Swept {
    let assembler = GeneratedAssembler::new(&case.trial).expect("a catalogue set");
    let analysis = CaseAnalysis::new(case, &assembler).expect("a valid case has a path");
    let mut swept = Swept::default();
    for circulatory in Circulatory::BOTH {
        let mut history = SpectrumHistory::default();
        let mut ours = Vec::new();
        for (k, (point, matrices)) in analysis.path().grid().enumerate() {
            spectrum_into(matrices, circulatory, &mut ours, &mut history).expect("spectrum");
            if k > 0 {
                swept.blocks += history.blocks();
            }
            swept.polished += history.polished_blocks();
            swept.followed += history.followed_blocks();
            let a = state_matrix(matrices, circulatory).expect("state matrix");
            let relative = relative_to_nalgebra(&ours, &a, &|| {
                let wind = point.state.wind;
                format!("{} at U = {wind} ({circulatory:?}), swept", case.trial)
            });
            swept.worst = swept.worst.max(relative);
            swept.matrices += 1;
        }
    }
    swept
}

#[test]
fn sweeps_started_from_the_previous_wind_give_nalgebras_eigenvalues_on_the_parameter_box() {
    let mut rng = Rng::seeded(2028);
    let mut by_size: BTreeMap<usize, Swept> = BTreeMap::new();
    let mut cases = 0;
    while [4, 8, 12, 16, 32].iter().any(|size| {
        by_size
            .get(size)
            .is_none_or(|swept| swept.matrices < SWEPT_PER_SIZE)
    }) {
        let mut case = harness::random_case(&mut rng);
        if cases % 6 == 5 {
            case.trial = eight_by_eight();
        }
        cases += 1;
        let size = 2 * case.trial.functions().len();
        if by_size
            .get(&size)
            .is_some_and(|swept| swept.matrices >= SWEPT_PER_SIZE)
        {
            continue;
        }
        let found = compare_sweep(&case);
        let entry = by_size.entry(size).or_default();
        entry.matrices += found.matrices;
        entry.blocks += found.blocks;
        entry.polished += found.polished;
        entry.followed += found.followed;
        entry.worst = entry.worst.max(found.worst);
    }
    let total: usize = by_size.values().map(|swept| swept.matrices).sum();
    let (mut blocks, mut warm) = (0, 0);
    for (&size, swept) in &by_size {
        eprintln!(
            "state dimension {size}, swept: {} matrices, of {} blocks after the first wind {} \
             polished (certified roots), {} followed (the QR iteration shifted by \
             the estimates), worst {:.2e} of max|lambda|",
            swept.matrices, swept.blocks, swept.polished, swept.followed, swept.worst
        );
        blocks += swept.blocks;
        warm += swept.polished + swept.followed;
    }
    // The warm paths are what is being checked: nearly every block after a sweep's first
    // wind comes from the previous winds' eigenvalues (the others, where the polynomial's
    // certificate fails and the QR iteration's eigenvalues do not match the estimates,
    // start afresh).
    assert!(10 * warm > 9 * blocks, "{warm} of {blocks} blocks warm");
    assert!(total >= 10_000, "{total} matrices");
}
