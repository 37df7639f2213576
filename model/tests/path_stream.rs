//! The analyses that hand their sweep out point by point ([`PathStream`]) against those that
//! keep it ([`CaseAnalysis`]): the same points in the same order and the same crossings, to
//! the last bit, on paths that rise, fold and leave the model; and what the stream holds
//! at once does not grow with the number of wind speeds.

use gallop_model::analysis::{AnalysedPoint, Analysis, CaseAnalysis, PathStream};
use gallop_model::stability::Circulatory;
use gallop_model::{Case, GeneratedAssembler, InPlane, ModelError, TrialSet, WindGrid};
use std::path::Path;

fn example(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(format!("{name}.toml"));
    Case::from_path(&path).expect("example case")
}

fn with_grid(mut case: Case, to: f64, step: f64) -> Case {
    case.wind = WindGrid {
        from: 0.0,
        to,
        step,
    };
    case
}

/// The streamed analyses of `case` with and without `H` (one pass), the points each handed
/// out, and the most points the stream held at once.
fn streamed(case: &Case) -> (Vec<Analysis>, [Vec<AnalysedPoint>; 2], usize) {
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let stream = PathStream::new(case, &assembler).expect("path");
    let mut seen: [Vec<AnalysedPoint>; 2] = [Vec::new(), Vec::new()];
    let analyses = stream
        .analyse::<ModelError>(
            &Circulatory::BOTH,
            &|| {},
            Some(&mut |s, p| {
                seen[s].push(p.clone());
                Ok(())
            }),
        )
        .expect("streamed analysis");
    (analyses, seen, stream.held_points())
}

/// Asserts that the streamed analyses of `case` equal the kept ones exactly, sweep included.
fn assert_stream_matches(case: &Case) {
    let assembler = GeneratedAssembler::new(&case.trial).expect("catalogue set");
    let kept = CaseAnalysis::new(case, &assembler).expect("path");
    let (analyses, seen, _) = streamed(case);
    assert_eq!(analyses.len(), 2);
    for ((circulatory, streamed), points) in Circulatory::BOTH.into_iter().zip(analyses).zip(seen) {
        let whole = kept.analyse(circulatory, &|| {}).expect("kept analysis");
        assert!(streamed.sweep.is_empty(), "the stream keeps no sweep");
        assert!(!points.is_empty());
        assert_eq!(
            points, whole.sweep,
            "{circulatory:?}: the points handed out"
        );
        let mut joined = streamed;
        joined.sweep = points;
        assert_eq!(joined, whole, "{circulatory:?}: the crossings");
    }
    // Without a visitor no point is handed out, and the crossings (and whether the sweep
    // starts stable) are the same.
    let stream = PathStream::new(case, &assembler).expect("path");
    let bare = stream
        .analyse::<ModelError>(&Circulatory::BOTH, &|| {}, None)
        .expect("streamed analysis");
    for (circulatory, bare) in Circulatory::BOTH.into_iter().zip(bare) {
        let mut whole = kept.analyse(circulatory, &|| {}).expect("kept analysis");
        whole.sweep.clear();
        assert_eq!(
            bare, whole,
            "{circulatory:?}: the crossings without a visitor"
        );
    }
}

// Protects the equality of `gallop critical` and `gallop sweep` (streamed) with the analyses
// that keep the sweep, on a path that rises all along, with the default and a larger set.
#[test]
fn a_rising_path_streams_what_the_kept_analysis_finds() {
    assert_stream_matches(&with_grid(example("cs2-d3"), 25.0, 0.004));
    let mut larger = with_grid(example("cs2-d3"), 25.0, 0.05);
    larger.trial = TrialSet {
        in_plane: vec![InPlane::Sym(1), InPlane::Anti(1), InPlane::Sym(2)],
        out_of_plane: vec![1, 2],
    };
    assert_stream_matches(&larger);
}

// Protects the streamed analysis of a folded path: the leg between the folds (where the wind
// falls) handed out in path order, the fold crossings and jumps, on a fine grid whose steps
// are shorter than the reach of a refinement near the folds.
#[test]
fn a_folded_path_streams_what_the_kept_analysis_finds() {
    assert_stream_matches(&example("fold"));
    assert_stream_matches(&with_grid(example("fold"), 30.0, 0.002));
}

// Protects the streamed analysis of a path that leaves the model inside the grid.
#[test]
fn a_path_to_the_models_limit_streams_what_the_kept_analysis_finds() {
    assert_stream_matches(&with_grid(example("fold"), 80.0, 0.01));
}

// Protects the memory of `gallop critical` and `gallop sweep` on large grids: on a rising
// path the stream holds the points within the reach of a refinement (about 1.2e-4 U around
// the step refined) and no more, so that the count does not grow with the grid's length.
#[test]
fn the_stream_holds_a_few_points_whatever_the_grid() {
    for step in [0.1, 0.01, 0.001, 0.0005] {
        let case = with_grid(example("cs2-d3"), 25.0, step);
        let points = case.wind.speeds().len();
        let (analyses, seen, held) = streamed(&case);
        assert_eq!(seen[0].len(), points);
        assert_eq!(analyses[0].critical.len(), 2, "step {step}");
        let reach = (1.22e-4 * 25.0 / step).ceil() as usize;
        assert!(
            held <= 4 + reach,
            "step {step}: {held} points held of {points}, more than 4 + {reach}"
        );
    }
}
