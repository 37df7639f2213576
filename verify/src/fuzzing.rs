//! The bodies of the fuzz targets (`fuzz/`, `scripts/fuzz`), shared with the regression test
//! that replays their corpus and every input that once failed (`verify/tests/fuzz_corpus.rs`).
//! Each takes arbitrary bytes and must return without panicking, whatever they are; a
//! refusal is an `Err`, which is fine.

use gallop_codegen::{expand_assembler, format_file};
use gallop_model::analysis::CaseAnalysis;
use gallop_model::section::TableSection;
use gallop_model::stability::Circulatory;
use gallop_model::{Case, GeneratedAssembler};
use std::path::Path;

/// Most wind speeds analysed per fuzzed case: a case asking for more is analysed on a coarser
/// grid over the same range, so that one input stays fast.
pub const WIND_CAP: usize = 64;

/// A case file: parse and validate it; if it is valid, analyse it with `H` on a wind grid of at
/// most [`WIND_CAP`] speeds (its own range) with the generated kernel where the catalogue has
/// one. A section table it names is looked for beside nothing (relative paths are refused).
pub fn case_file(bytes: &[u8]) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    let Ok(mut case) =
        Case::from_toml_str(text, Path::new("/nonexistent-fuzz-folder"), "fuzz.toml")
    else {
        return;
    };
    let grid = &mut case.wind;
    let span = grid.to - grid.from;
    if span / grid.step > WIND_CAP as f64 {
        grid.step = span / (WIND_CAP - 1) as f64;
    }
    let Ok(assembler) = GeneratedAssembler::new(&case.trial) else {
        return;
    };
    if let Ok(analysis) = CaseAnalysis::new(&case, &assembler) {
        let _ = analysis.analyse(Circulatory::Kept, &|| {});
    }
}

/// A section table: parse it; if it is valid, evaluate both curves and their slopes across
/// its range and a little beyond.
pub fn section_table(bytes: &[u8]) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    let Ok(table) = TableSection::from_csv_text(text, "fuzz.csv") else {
        return;
    };
    for k in -2..=22 {
        let alpha = (f64::from(k) * 9.0 - 90.0).to_radians();
        let _ = table.at_alpha(alpha);
    }
}

/// An `assembler!` input (an optional inline description and kernel requests): tokenise,
/// parse, resolve and generate every kernel, then format the code.
pub fn description(bytes: &[u8]) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    let Ok(tokens) = text.parse::<proc_macro2::TokenStream>() else {
        return;
    };
    if let Ok(code) = expand_assembler(tokens) {
        let _ = format_file(code);
    }
}
