//! Output does not depend on the run or on the number of threads (docs/verification.md): the
//! parallel commands (`study`, `map`, `analyse`) print and write the same bytes with one rayon
//! thread as with two, and on a second run.

mod common;
use common::root;
use std::process::{Command, Output};

fn gallop_with_threads(threads: &str, args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_gallop"))
        .args(args)
        .current_dir(root())
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("gallop runs");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

#[test]
fn printed_results_are_the_same_bytes_with_one_thread_or_two_and_on_every_run() {
    let commands: [&[&str]; 3] = [
        &[
            "study",
            "examples/cs2-d3.toml",
            "--sag",
            "2,3,4,5,6",
            "--damping",
            "0.004,0.006",
            "--format",
            "json",
        ],
        &[
            "map",
            "examples/cs2-d3.toml",
            "--vary",
            "sag",
            "--from",
            "1.5",
            "--to",
            "8",
            "--format",
            "json",
        ],
        &[
            "critical",
            "examples/fold.toml",
            "--sensitivities",
            "--format",
            "json",
        ],
    ];
    for args in commands {
        let one = gallop_with_threads("1", args).stdout;
        let two = gallop_with_threads("2", args).stdout;
        let again = gallop_with_threads("2", args).stdout;
        assert!(!one.is_empty());
        assert!(one == two, "{args:?}: one thread and two differ");
        assert!(two == again, "{args:?}: two runs differ");
    }
}

#[test]
fn analysed_folders_are_the_same_bytes_with_one_thread_or_two() {
    let dir = tempfile::tempdir().unwrap();
    let read = |folder: &std::path::Path| {
        let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(folder)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                (
                    e.file_name().to_string_lossy().into_owned(),
                    std::fs::read(e.path()).unwrap(),
                )
            })
            .collect();
        files.sort();
        files
    };
    let mut folders = Vec::new();
    for threads in ["1", "2"] {
        let out = dir.path().join(format!("threads-{threads}"));
        gallop_with_threads(
            threads,
            &[
                "analyse",
                "examples/cs2-d3.toml",
                "--out",
                out.to_str().unwrap(),
            ],
        );
        folders.push(read(&out));
    }
    assert_eq!(folders[0].len(), 29);
    for ((name, a), (_, b)) in folders[0].iter().zip(&folders[1]) {
        assert!(a == b, "{name} differs between one thread and two");
    }
}
