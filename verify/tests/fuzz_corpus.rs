//! The fuzz targets' corpora and every input that once made one fail, replayed in the ordinary
//! suite (docs/verification.md): each file of `fuzz/corpus/TARGET/` and
//! `fuzz/regressions/TARGET/` through the target's body (`gallop_verify::fuzzing`), which must
//! return without panicking.

use std::path::{Path, PathBuf};

fn inputs(target: &str) -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz");
    let mut files = Vec::new();
    for folder in ["corpus", "regressions"] {
        if let Ok(entries) = std::fs::read_dir(root.join(folder).join(target)) {
            files.extend(entries.flatten().map(|e| e.path()).filter(|p| p.is_file()));
        }
    }
    files.sort();
    files
}

fn replay(target: &str, body: fn(&[u8])) {
    let files = inputs(target);
    assert!(!files.is_empty(), "fuzz/corpus/{target} has inputs");
    for file in &files {
        let bytes = std::fs::read(file).expect("a corpus file");
        let outcome = std::panic::catch_unwind(|| body(&bytes));
        assert!(outcome.is_ok(), "{target} panics on {}", file.display());
    }
    eprintln!("{target}: {} inputs replayed", files.len());
}

#[test]
fn case_files_of_the_corpus_never_panic() {
    replay("case_file", gallop_verify::fuzzing::case_file);
}

#[test]
fn section_tables_of_the_corpus_never_panic() {
    replay("section_table", gallop_verify::fuzzing::section_table);
}

#[test]
fn descriptions_of_the_corpus_never_panic() {
    replay("description", gallop_verify::fuzzing::description);
}
