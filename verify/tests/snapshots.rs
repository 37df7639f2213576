//! Review snapshots (insta) of every catalogue kernel's matrices at pinned inputs (10
//! significant digits), one snapshot per trial set, named by it, and a check that no snapshot
//! is left unreferenced. A change of a kernel's *source* is reviewed once, in the checked-in
//! file (`regen --check` and the git diff); these snapshots show what it does to the numbers.

use gallop_kernels::CATALOGUE;
use gallop_verify::harness;
use std::path::Path;

/// Entries below this fraction of their matrix's largest are round-off (e.g. `sym<i>`–`sym<j>`
/// entries that vanish only for exact Irvine roots, docs/model.md §6) and are shown as `~0`, so the
/// snapshot pins what is significant and not the last bits of the inputs.
const ROUND_OFF: f64 = 1e-12;

fn format_matrices(mats: &[Vec<f64>; 4], n: usize) -> String {
    let mut out = String::new();
    for (label, mat) in ["M", "C", "K", "H"].iter().zip(mats) {
        out.push_str(&format!("{label}:\n"));
        let scale = mat.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        for row in mat.chunks(n) {
            let cells: Vec<String> = row
                .iter()
                .map(|&x| {
                    if x != 0.0 && x.abs() < ROUND_OFF * scale {
                        format!("{:>17}", "~0")
                    } else {
                        format!("{x:>17.9e}")
                    }
                })
                .collect();
            out.push_str(&cells.join(" "));
            out.push('\n');
        }
    }
    out
}

// Protects the matrices of every catalogue kernel at the sample cable (U = 7.3 m/s, CS1-like),
// rounded to 10 significant digits.
#[test]
fn matrix_snapshots_at_pinned_inputs() {
    let inputs = harness::sample_cable_inputs();
    for entry in CATALOGUE {
        let mats = harness::kernel_matrices(entry, &inputs);
        insta::assert_snapshot!(
            format!("matrices_{}", entry.name),
            format_matrices(&mats, entry.dim())
        );
    }
}

// Protects against stale review files: every snapshot names a catalogue kernel.
#[test]
fn no_unreferenced_snapshots() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    let mut unreferenced = Vec::new();
    for file in std::fs::read_dir(&dir).expect("snapshot directory") {
        let name = file
            .expect("entry")
            .file_name()
            .to_string_lossy()
            .into_owned();
        let Some(stem) = name
            .strip_prefix("snapshots__")
            .and_then(|n| n.strip_suffix(".snap"))
        else {
            unreferenced.push(name);
            continue;
        };
        let kernel = stem.strip_prefix("matrices_");
        if !kernel.is_some_and(|k| CATALOGUE.iter().any(|e| e.name == k)) {
            unreferenced.push(name);
        }
    }
    assert!(
        unreferenced.is_empty(),
        "unreferenced snapshots: {unreferenced:?}"
    );
}
