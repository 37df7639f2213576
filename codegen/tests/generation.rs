//! The generator as a whole: idempotency, the `--check` logic, size growth, and the spanned
//! errors of the description parser.

use gallop_codegen::regen::{KERNELS_DIR, Staleness, check, generate, workspace_root, write};
use gallop_codegen::{STANDARD_DESCRIPTION, load_model};

// Protects idempotency (TSFC's test): two generations give identical text.
#[test]
fn two_generations_are_identical() {
    let root = workspace_root();
    let a = generate(&root).expect("first generation");
    let b = generate(&root).expect("second generation");
    assert_eq!(a.files, b.files);
}

// Protects the checked-in kernels: they equal what the description and catalogue produce
// (the `regen --check` logic).
#[test]
fn checked_in_kernels_are_up_to_date() {
    let root = workspace_root();
    let generation = generate(&root).expect("generation");
    let problems = check(&root, &generation);
    assert!(
        problems.is_empty(),
        "stale kernels, run regen: {problems:?}"
    );
}

// Protects `--check` itself: a changed, a missing and an extra file are each named.
#[test]
fn check_names_stale_missing_and_extra_files() {
    let root = workspace_root();
    let generation = generate(&root).expect("generation");
    let tmp = std::env::temp_dir().join(format!("gallop-regen-check-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    write(&tmp, &generation).expect("write into a scratch root");
    assert!(check(&tmp, &generation).is_empty());
    let kernels = tmp.join("kernels/src/generated");
    std::fs::write(kernels.join("sym1_w1.rs"), "// edited by hand\n").expect("edit");
    std::fs::remove_file(kernels.join("anti1_w2.rs")).expect("remove");
    std::fs::write(kernels.join("old_kernel.rs"), "").expect("extra");
    let problems = check(&tmp, &generation);
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(
        problems.contains(&Staleness::Stale("kernels/src/generated/sym1_w1.rs".into())),
        "{problems:?}"
    );
    assert!(
        problems.contains(&Staleness::Missing(
            "kernels/src/generated/anti1_w2.rs".into()
        )),
        "{problems:?}"
    );
    assert!(
        problems.contains(&Staleness::Extra(
            "kernels/src/generated/old_kernel.rs".into()
        )),
        "{problems:?}"
    );
    assert_eq!(problems.len(), 3, "{problems:?}");
}

// Protects the size law of the generated kernels: lines grow like (m + n)², not faster.
#[test]
fn generated_lines_grow_like_the_square_of_the_size() {
    let generation = generate(&workspace_root()).expect("generation");
    println!(
        "{:<40} {:>7} {:>6} {:>12}",
        "kernel", "(m, n)", "lines", "lines/(m+n)²"
    );
    let mut per_square = Vec::new();
    for s in &generation.stats {
        let n = (s.size.0 + s.size.1) as f64;
        println!(
            "{:<40} {:>7} {:>6} {:>12.2}",
            s.name,
            format!("({}, {})", s.size.0, s.size.1),
            s.lines,
            s.lines as f64 / (n * n)
        );
        per_square.push((n, s.lines as f64 / (n * n)));
    }
    let ratio_at = |size: f64| {
        per_square
            .iter()
            .filter(|(n, _)| *n == size)
            .map(|(_, r)| *r)
            .fold(0.0, f64::max)
    };
    // The largest kernels (16 and 12 functions) spend no more lines per entry than those of 8.
    assert!(
        ratio_at(16.0) <= ratio_at(8.0),
        "{} vs {}",
        ratio_at(16.0),
        ratio_at(8.0)
    );
    assert!(
        ratio_at(12.0) <= ratio_at(8.0),
        "{} vs {}",
        ratio_at(12.0),
        ratio_at(8.0)
    );
}

/// The rendered error of a description obtained by replacing `from` by `to` in the standard one.
fn error_of_edit(from: &str, to: &str) -> String {
    assert!(
        STANDARD_DESCRIPTION.contains(from),
        "edit target `{from}` not in the description"
    );
    let text = STANDARD_DESCRIPTION.replacen(from, to, 1);
    match load_model(&text) {
        Ok(_) => panic!("the edit `{from}` → `{to}` should be an error"),
        Err(d) => d.render("cable.gal"),
    }
}

/// `line:col` (1-based) of the first occurrence of `needle` in the edited text.
fn position_of(text: &str, needle: &str) -> String {
    let at = text.find(needle).expect("needle");
    let line = text[..at].matches('\n').count() + 1;
    let col = at - text[..at].rfind('\n').map_or(0, |p| p + 1) + 1;
    format!("{line}:{col}")
}

// Protects spanned, precise parser and resolver errors: each names the item at fault at its
// line and column.
#[test]
fn description_errors_are_spanned_and_precise() {
    let cases = [
        (
            "phi = sin(k*pi*s/l);",
            "phi = sin(k*pi*s/L);",
            "L",
            "undefined name `L`",
        ),
        (
            "parameter T = tension in N, positive;",
            "parameter T = tensile in N, positive;",
            "tensile",
            "reads `tensile`, which is not a KernelInputs field",
        ),
        (
            "entry M[i in out_of_plane",
            "entry Q[i in out_of_plane",
            "Q[",
            "unknown matrix `Q`",
        ),
        (
            "family anti[j in 1..=8]: in_plane",
            "family anti[j in 1..=8]: inplane",
            "inplane",
            "unknown plane `inplane`",
        ),
        (
            "    parity odd;\n    phi = sin(2",
            "    parity even;\n    phi = sin(2",
            "parity even;\n    phi = sin(2",
            "anti1: `phi` is not even about mid-span",
        ),
        (
            "phi = cos(b[j] * (s/l - 1/2))",
            "phi = cos(b[j] * (s/l - 1/2)) * b",
            "b - cos",
            "parameter `b` is indexed",
        ),
        ("let r = EI/GJ;", "let r = EI/GJ", "let q", "expected `;`"),
        (
            "        let C2 = C1;",
            "        let C2 = -C1;",
            "parity even; } else",
            "w1: `theta` is not even about mid-span",
        ),
        (
            "phi = sin(2*j*pi*s/l);",
            "phi = sin(2*j*pi*s/l)*exp(c2v*s);",
            "exp(c2v",
            "has no sign known from the positivity facts",
        ),
        (
            "phi = sin(2*j*pi*s/l);",
            "phi = sin(2*j*pi*s/l)*tan(s);",
            "tan(s)",
            "unknown function `tan`",
        ),
    ];
    for (from, to, at, message) in cases {
        let text = STANDARD_DESCRIPTION.replacen(from, to, 1);
        let rendered = error_of_edit(from, to);
        let expected_at = format!("cable.gal:{}", position_of(&text, at));
        assert!(
            rendered.starts_with(&expected_at),
            "`{to}`: {rendered} (expected at {expected_at})"
        );
        assert!(
            rendered.contains(message),
            "`{to}`: {rendered} (expected `{message}`)"
        );
    }
}

// Protects the `regen` binary front end: `--check` passes on the checked-in tree and, on a
// scratch copy with one edited kernel, exits non-zero naming that file.
#[test]
fn regen_binary_check_exit_codes() {
    let exe = env!("CARGO_BIN_EXE_regen");
    let ok = std::process::Command::new(exe)
        .arg("--check")
        .output()
        .expect("run regen");
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let root = workspace_root();
    let tmp = std::env::temp_dir().join(format!("gallop-regen-bin-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(tmp.join("codegen/description")).expect("scratch dirs");
    std::fs::copy(
        root.join("codegen/description/cable.gal"),
        tmp.join("codegen/description/cable.gal"),
    )
    .expect("copy description");
    std::fs::copy(
        root.join("codegen/catalogue.toml"),
        tmp.join("codegen/catalogue.toml"),
    )
    .expect("copy catalogue");
    let write = std::process::Command::new(exe)
        .arg("--root")
        .arg(&tmp)
        .output()
        .expect("run regen");
    assert!(
        write.status.success(),
        "{}",
        String::from_utf8_lossy(&write.stderr)
    );
    std::fs::write(tmp.join("kernels/src/generated/anti1_w1.rs"), "// stale\n").expect("edit");
    let stale = std::process::Command::new(exe)
        .arg("--root")
        .arg(&tmp)
        .arg("--check")
        .output()
        .expect("run regen");
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(
        !stale.status.success(),
        "--check must fail on a stale kernel"
    );
    let stderr = String::from_utf8_lossy(&stale.stderr);
    assert!(
        stderr.contains("kernels/src/generated/anti1_w1.rs is stale"),
        "{stderr}"
    );
}

/// A scratch workspace root holding a copy of the description and the catalogue.
fn scratch_root(tag: &str) -> std::path::PathBuf {
    let root = workspace_root();
    let tmp = std::env::temp_dir().join(format!("gallop-regen-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(tmp.join("codegen/description")).expect("scratch dirs");
    for file in ["codegen/description/cable.gal", "codegen/catalogue.toml"] {
        std::fs::copy(root.join(file), tmp.join(file)).expect("copy");
    }
    tmp
}

/// Every file under `dir`, relative path and contents, sorted by path.
fn files_under(dir: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("generated dir")
        .map(|e| {
            let path = e.expect("entry").path();
            let name = path
                .file_name()
                .expect("name")
                .to_string_lossy()
                .into_owned();
            (name, std::fs::read(&path).expect("read"))
        })
        .collect();
    out.sort();
    out
}

// Protects determinism across processes: `regen` run twice, each process with its own hash
// seeds (std's `HashMap` keys are random per process) and a different `RAYON_NUM_THREADS`,
// writes byte-identical files, identical to the checked-in kernels.
#[test]
fn separate_regen_processes_write_identical_files() {
    let exe = env!("CARGO_BIN_EXE_regen");
    let roots: Vec<std::path::PathBuf> = ["1", "2"]
        .iter()
        .map(|threads| {
            let root = scratch_root(&format!("determinism-{threads}"));
            let run = std::process::Command::new(exe)
                .env("RAYON_NUM_THREADS", threads)
                .arg("--root")
                .arg(&root)
                .output()
                .expect("run regen");
            assert!(
                run.status.success(),
                "{}",
                String::from_utf8_lossy(&run.stderr)
            );
            root
        })
        .collect();
    let a = files_under(&roots[0].join(KERNELS_DIR));
    let b = files_under(&roots[1].join(KERNELS_DIR));
    let checked_in = files_under(&workspace_root().join(KERNELS_DIR));
    for root in &roots {
        let _ = std::fs::remove_dir_all(root);
    }
    assert_eq!(a.len(), checked_in.len());
    for ((x, y), z) in a.iter().zip(&b).zip(&checked_in) {
        assert_eq!(x.0, y.0);
        assert!(x.1 == y.1, "{} differs between two regen processes", x.0);
        assert!(x.1 == z.1, "{} differs from the checked-in file", x.0);
    }
}
