//! Helpers shared by the command-line tests: run the built `gallop` binary from the project
//! root and read its JSON.

#![allow(dead_code)] // each test file uses its own subset

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

/// The project root (where `examples/` lives).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs `gallop ARGS…` from the project root.
pub fn gallop(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gallop"))
        .current_dir(root())
        .args(args)
        .output()
        .expect("run gallop")
}

/// Runs `gallop ARGS…`, asserts success and parses stdout as one JSON document.
pub fn json(args: &[&str]) -> Value {
    let out = gallop(args);
    assert!(
        out.status.success(),
        "gallop {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON document")
}

/// Asserts that `gallop ARGS…` fails, prints nothing on stdout, and names `needle` on stderr.
pub fn fails_naming(args: &[&str], needle: &str) {
    let out = gallop(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} should fail");
    assert!(out.stdout.is_empty(), "{args:?}: partial output on stdout");
    assert!(
        stderr.contains(needle),
        "{args:?}: error does not name {needle}: {stderr}"
    );
    assert_eq!(
        stderr.trim().lines().count(),
        1,
        "{args:?}: not one line: {stderr}"
    );
}
