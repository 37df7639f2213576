//! The complete-model check answers item by item on random cases of the parameter box
//! (docs/verification.md §2, docs/model.md §8): 100 seeded cases ([`harness::random_case`],
//! seed 7) through the Galerkin analyses and `CompleteStudy`. The study is never refused as a
//! whole; an item that cannot be computed says why in a sentence; every number of every item
//! that is computed is finite.

use gallop_complete::study::CompleteStudy;
use gallop_model::analysis::CaseAnalysis;
use gallop_model::stability::Circulatory;
use gallop_model::{Assembler, GeneratedAssembler};
use gallop_reference::ReferenceAssembler;
use gallop_verify::harness::{self, Rng};
use rayon::prelude::*;

/// Cases drawn.
const CASES: usize = 100;

/// True when the debug form of an item holds no NaN or infinity (it prints every number).
fn finite<T: std::fmt::Debug>(item: &T) -> bool {
    let text = format!("{item:?}");
    !(text.contains("NaN") || text.contains("inf"))
}

// Protects the item-by-item complete-model check: on 100 random valid cases none is refused
// whole, every item not computed gives a reason, and every computed item is finite throughout.
#[test]
fn random_cases_are_checked_item_by_item() {
    let mut rng = Rng::seeded(7);
    let cases: Vec<_> = (0..CASES).map(|_| harness::random_case(&mut rng)).collect();
    let skipped: Vec<Vec<String>> = cases
        .par_iter()
        .enumerate()
        .map(|(i, case)| {
            let assembler: Box<dyn Assembler + Sync> = match GeneratedAssembler::new(&case.trial) {
                Ok(a) => Box::new(a),
                Err(_) => Box::new(ReferenceAssembler::new(case.trial.clone())),
            };
            let analysis = CaseAnalysis::new(case, assembler.as_ref()).expect("a path");
            let [with, without] =
                Circulatory::BOTH.map(|c| analysis.analyse(c, &|| {}).expect("an analysis"));
            let study = CompleteStudy::new(case, 0.0, None, &with, &without)
                .unwrap_or_else(|e| panic!("case {i} refused whole: {e}\n{case:?}"));
            let mut why = Vec::new();
            let mut check = |name: &str, ok: bool, reason: Option<&String>| match reason {
                Some(r) => {
                    assert!(
                        r.len() > 20,
                        "case {i}: {name} skipped without a sentence: {r:?}"
                    );
                    why.push(format!("{name}: {r}"));
                }
                None => assert!(ok, "case {i}: {name} is not finite\n{case:?}"),
            };
            check(
                "static",
                finite(&study.statics),
                study.statics.as_ref().err(),
            );
            check("modes", finite(&study.modes), study.modes.as_ref().err());
            if let Ok(m) = &study.modes {
                check("twist mode", finite(&m.twist), m.twist.as_ref().err());
            }
            check(
                "self-adjointness",
                finite(&study.adjoint),
                study.adjoint.as_ref().err(),
            );
            check(
                "twist-inertia ratios",
                finite(&study.ratios),
                study.ratios.as_ref().err(),
            );
            check(
                "convergence",
                finite(&study.convergence),
                study.convergence.as_ref().err(),
            );
            for run in &study.runs {
                let name = format!("critical speed ({})", run.setting.name());
                let failure = run.failure().map(str::to_string);
                check(&name, finite(&run.ok()), failure.as_ref());
            }
            why
        })
        .collect();
    let count: usize = skipped.iter().map(Vec::len).sum();
    println!("{count} items not computed over {CASES} cases");
    assert!(count < CASES, "most items are computed");
}
