//! The small-matrix eigenvalue solver against nalgebra's general one (docs/verification.md §2):
//! state matrices of seeded random cases of the parameter box ([`harness::random_case`]), at
//! winds spread over each case's equilibrium path, with and without `H`, for every trial-set
//! size the analyses use — the five sets of the random cases and the (8, 8) set — have the
//! same eigenvalues by [`eigenvalues_of`] (block split by parity, balancing, Hessenberg,
//! double-shift QR) as by nalgebra's real Schur decomposition of the whole matrix, to
//! `1e-12 max|lambda|`.

use gallop_model::analysis::CaseAnalysis;
use gallop_model::stability::{
    Circulatory, Complex, eigenvalues_of, spectrum_distance, state_matrix,
};
use gallop_model::trial::TrialSet;
use gallop_model::{Case, GeneratedAssembler};
use gallop_verify::harness::{self, Rng};
use std::collections::BTreeMap;

/// State matrices compared per trial-set size, at least.
const PER_SIZE: usize = 2000;

/// Grid winds taken from each case's path.
const WINDS_PER_CASE: usize = 12;

/// The (8, 8) set of the catalogue.
fn eight_by_eight() -> TrialSet {
    let in_plane: Vec<String> = (1..=4)
        .flat_map(|j| [format!("sym{j}"), format!("anti{j}")])
        .collect();
    TrialSet::from_case_fields(&in_plane, &(1..=8).collect::<Vec<i64>>()).expect("(8, 8)")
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
            let theirs: Vec<Complex<f64>> =
                a.clone().complex_eigenvalues().iter().copied().collect();
            let scale = theirs.iter().map(|l| l.norm()).fold(0.0, f64::max);
            let relative = spectrum_distance(&ours, &theirs) / scale;
            assert!(
                relative <= 1e-12,
                "{} at U = {} ({circulatory:?}): {relative:e} of max|lambda|",
                case.trial,
                point.state.wind
            );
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
