//! Every valid case of the parameter box is analysed (docs/verification.md §2): 1,200 seeded
//! random cases ([`harness::random_case`]: random cable, Fourier section, `theta0` in ±90°,
//! one of five trial sets, random wind grid up to 40 m/s) through the whole analysis with and
//! without `H`. None is refused; every reported crossing is refined (independently re-checked
//! on its leg: `|Re lambda| < 1e-10 max|lambda|` for the crossing eigenvalue, the spectrum
//! stable at a fold); and, for a seeded sample, the generated kernels and the quadrature
//! reference give the same crossings to 1e-9.

use gallop_model::analysis::{Analysis, CaseAnalysis};
use gallop_model::stability::{Bifurcation, Circulatory, eigenvalues};
use gallop_model::{Assembler, Case, GeneratedAssembler, Matrices};
use gallop_reference::ReferenceAssembler;
use gallop_verify::harness::{self, Rng};

/// Cases drawn.
const CASES: usize = 1200;

/// Every case whose index is a multiple of this, among those with at most four trial
/// functions, is also analysed with the reference assembler.
const REFERENCE_EVERY: usize = 40;

/// The analyses of `case` with and without `H`, by `assembler`.
fn analyses(case: &Case, assembler: &dyn Assembler) -> [Analysis; 2] {
    let analysis = CaseAnalysis::new(case, assembler)
        .unwrap_or_else(|e| panic!("the path of {case:?} is refused: {e}"));
    Circulatory::BOTH.map(|c| {
        analysis
            .analyse(c, &|| {})
            .unwrap_or_else(|e| panic!("{case:?} ({c:?}) is refused: {e}"))
    })
}

/// Asserts that every crossing of `a` is refined: at a Hopf crossing the crossing eigenvalue,
/// recomputed from the matrices on its leg, has `|Re lambda| < 1e-10 max|lambda|`; at a fold
/// the spectrum there is stable.
fn assert_refined(case: &Case, assembler: &dyn Assembler, a: &Analysis, label: &str) {
    let analysis = CaseAnalysis::new(case, assembler).expect("path");
    for h in a.critical.iter().chain(&a.branches) {
        let leg = h.leg.expect("every crossing lies on a leg");
        let mut m = Matrices::zeros(0);
        analysis
            .path()
            .matrices_at(leg, h.wind, &mut m)
            .expect("matrices at the crossing");
        let spectrum = eigenvalues(&m, a.circulatory).expect("spectrum");
        let largest = spectrum.values.iter().map(|l| l.norm()).fold(0.0, f64::max);
        match h.bifurcation {
            Bifurcation::Fold => assert!(spectrum.max_re() < 0.0, "{label}: fold at {}", h.wind),
            _ => {
                let nearest = spectrum
                    .values
                    .iter()
                    .min_by(|x, y| {
                        (*x - h.eigenvalue)
                            .norm()
                            .total_cmp(&(*y - h.eigenvalue).norm())
                    })
                    .expect("a spectrum");
                assert!(
                    nearest.re.abs() < 1e-10 * largest,
                    "{label}: Re lambda = {} at {} m/s (max |lambda| {largest})",
                    nearest.re,
                    h.wind
                );
            }
        }
    }
}

// Protects docs/verification.md §2's promise that every valid case is analysed: see the
// module documentation. Also counts how many cases reach the model's limit or fold (printed).
#[test]
fn every_random_case_of_the_box_is_analysed_and_its_crossings_refined() {
    let mut rng = Rng::seeded(0x6a11_0915);
    let (mut limits, mut folds, mut crossings, mut compared) = (0, 0, 0, 0);
    for index in 0..CASES {
        let case = harness::random_case(&mut rng);
        let generated = GeneratedAssembler::new(&case.trial).expect("a catalogue set");
        let [with, without] = analyses(&case, &generated);
        for a in [&with, &without] {
            assert_refined(&case, &generated, a, &format!("case {index}"));
            crossings += a.critical.len();
        }
        limits += usize::from(with.model_limit.is_some());
        folds += usize::from(!with.folds.is_empty());
        if index % REFERENCE_EVERY == 0 && case.trial.len() <= 4 {
            compared += 1;
            let reference = ReferenceAssembler::new(case.trial.clone());
            let [r_with, r_without] = analyses(&case, &reference);
            for (g, r) in [(&with, &r_with), (&without, &r_without)] {
                assert_eq!(g.critical.len(), r.critical.len(), "case {index}");
                for (x, y) in g.critical.iter().zip(&r.critical) {
                    assert_eq!((x.kind, x.bifurcation), (y.kind, y.bifurcation));
                    assert!(
                        (x.wind / y.wind - 1.0).abs() < 1e-9,
                        "case {index}: generated {} vs reference {}",
                        x.wind,
                        y.wind
                    );
                }
            }
        }
    }
    println!(
        "{CASES} random cases: {crossings} critical points, {limits} reach the model's limit, \
         {folds} fold, {compared} compared with the reference"
    );
    assert!(limits > 0 && folds > 0 && compared >= 10);
}
