//! `regen`: writes `kernels/src/generated/` from `codegen/description/cable.gal` and
//! `codegen/catalogue.toml`; `--check` exits non-zero naming every stale, missing or extra
//! file; `--stats` prints per kernel `(m, n)`, lines, distinct transcendental calls and time;
//! `--explain KERNEL` prints its lowered, exact form after the reduction of its transcendentals (atoms, bindings, entries). `--root DIR`
//! (before the others) works on another checkout.

use gallop_codegen::regen::{check, explain, generate, workspace_root, write};
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut check_only = false;
    let mut stats = false;
    let mut root = workspace_root();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--check" => check_only = true,
            "--stats" => stats = true,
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
                println!("usage: regen [--root DIR] [--check] [--stats] [--explain KERNEL]");
                return ExitCode::SUCCESS;
            }
            other => {
                return fail(&format!(
                    "unknown argument `{other}` (expected --check, --stats, --explain KERNEL, --root DIR)"
                ));
            }
        }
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

fn fail(message: &str) -> ExitCode {
    eprintln!("regen: {message}");
    ExitCode::FAILURE
}
