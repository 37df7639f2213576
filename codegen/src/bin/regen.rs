//! `regen`: writes `kernels/src/generated/` from `codegen/description/cable.gal` and
//! `codegen/catalogue.toml`; `--check` exits non-zero naming every stale, missing or extra
//! file; `--stats` prints per kernel `(m, n)`, lines, distinct transcendental calls and time;
//! `--explain KERNEL` prints its lowered, exact form after the reduction of its transcendentals (atoms, bindings, entries). `--root DIR`
//! (before the others) works on another checkout. `--verify [--points N] [--seed S]` checks
//! every compiled catalogue kernel against the description reference (the description
//! evaluated by quadrature, docs/verification.md §1) at `N` points (default 100) and prints the
//! worst error per kernel; non-zero exit when one exceeds 1e-10 of its matrix's largest entry.

use gallop_codegen::regen::{check, explain, generate, verify_catalogue, workspace_root, write};
use gallop_codegen::verify::{TOLERANCE, VerifyOptions};
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut check_only = false;
    let mut stats = false;
    let mut verify: Option<VerifyOptions> = None;
    let mut root = workspace_root();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--check" => check_only = true,
            "--stats" => stats = true,
            "--verify" => verify = Some(verify.unwrap_or_default()),
            "--points" | "--seed" => {
                let options = verify.get_or_insert_with(VerifyOptions::default);
                let Some(value) = it.next() else {
                    return fail(&format!("`{a}` needs a number"));
                };
                let parsed = value
                    .parse::<u64>()
                    .ok()
                    .filter(|&v| v > 0 || a == "--seed");
                match (a.as_str(), parsed) {
                    ("--points", Some(v)) => options.points = v as usize,
                    ("--seed", Some(v)) => options.seed = v,
                    _ => {
                        return fail(&format!(
                            "`{a} {value}`: expected a whole number{}",
                            if a == "--points" {
                                " of at least 1"
                            } else {
                                ""
                            }
                        ));
                    }
                }
            }
            "--explain" => match it.next() {
                Some(name) => {
                    return match explain(&root, name) {
                        Ok(text) => {
                            print!("{text}");
                            ExitCode::SUCCESS
                        }
                        Err(e) => fail(&e.to_string()),
                    };
                }
                None => return fail("`--explain` needs a kernel name"),
            },
            "--root" => match it.next() {
                Some(dir) => root = dir.into(),
                None => return fail("`--root` needs a directory"),
            },
            "-h" | "--help" => {
                println!(
                    "usage: regen [--root DIR] [--check] [--stats] [--explain KERNEL] [--verify [--points N] [--seed S]]"
                );
                return ExitCode::SUCCESS;
            }
            other => {
                return fail(&format!(
                    "unknown argument `{other}` (expected --check, --stats, --explain KERNEL, --verify, --points N, --seed S, --root DIR)"
                ));
            }
        }
    }
    if let Some(options) = verify {
        return run_verify(&root, &options);
    }
    let generation = match generate(&root) {
        Ok(g) => g,
        Err(e) => return fail(&e.to_string()),
    };
    if stats {
        println!(
            "{:<44} {:>7} {:>7} {:>8} {:>14} {:>9} {:>9}",
            "kernel", "(m, n)", "lines", "calls", "before reduce", "entries", "time ms"
        );
        for s in &generation.stats {
            println!(
                "{:<44} {:>7} {:>7} {:>8} {:>14} {:>9} {:>9.1}",
                s.name,
                format!("({}, {})", s.size.0, s.size.1),
                s.lines,
                s.counts.transcendental_calls,
                s.counts.before_reduction.total(),
                s.counts.nonzero_entries,
                s.time.as_secs_f64() * 1e3
            );
        }
    }
    if check_only {
        let problems = check(&root, &generation);
        if problems.is_empty() {
            println!("regen --check: {} files up to date", generation.files.len());
            return ExitCode::SUCCESS;
        }
        for p in &problems {
            eprintln!("regen --check: {p}");
        }
        eprintln!("regen --check: run `cargo run -p gallop-codegen --bin regen` to update");
        return ExitCode::FAILURE;
    }
    match write(&root, &generation) {
        Ok(()) => {
            println!(
                "regen: wrote {} files under kernels/src/generated",
                generation.files.len()
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(&e.to_string()),
    }
}

/// `--verify`: one line per kernel, the worst error and where, and a summary.
fn run_verify(root: &std::path::Path, options: &VerifyOptions) -> ExitCode {
    let start = std::time::Instant::now();
    let checks = match verify_catalogue(root, options) {
        Ok(c) => c,
        Err(e) => return fail(&e.to_string()),
    };
    println!(
        "{:<32} {:>7} {:>7} {:>9} {:>9} {:>9} {:>9}",
        "kernel", "(m, n)", "points", "M", "C", "K", "H"
    );
    for c in &checks {
        println!(
            "{:<32} {:>7} {:>7} {:>9.1e} {:>9.1e} {:>9.1e} {:>9.1e}",
            c.kernel,
            format!("({}, {})", c.size.0, c.size.1),
            c.points.len(),
            c.worst[0].error,
            c.worst[1].error,
            c.worst[2].error,
            c.worst[3].error
        );
    }
    let total: usize = checks.iter().map(|c| c.points.len()).sum();
    let worst = checks
        .iter()
        .max_by(|a, b| a.worst_error().total_cmp(&b.worst_error()));
    if let Some(w) = worst {
        println!(
            "regen --verify: {} kernels, {total} points in {:.1} s; worst {}: {}",
            checks.len(),
            start.elapsed().as_secs_f64(),
            w.kernel,
            w.describe_worst()
        );
    }
    let failing: Vec<&str> = checks
        .iter()
        .filter(|c| !c.passes())
        .map(|c| c.kernel.as_str())
        .collect();
    if failing.is_empty() {
        println!(
            "regen --verify: every kernel within {TOLERANCE:e} of its matrices' largest entries"
        );
        ExitCode::SUCCESS
    } else {
        eprintln!(
            "regen --verify: {} disagree with the description reference by more than {TOLERANCE:e}: {}",
            if failing.len() == 1 {
                "one kernel"
            } else {
                "kernels"
            },
            failing.join(", ")
        );
        ExitCode::FAILURE
    }
}

fn fail(message: &str) -> ExitCode {
    eprintln!("regen: {message}");
    ExitCode::FAILURE
}
