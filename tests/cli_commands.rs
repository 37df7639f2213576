//! End-to-end tests of `assemble`, `sweep`, `critical` and `analyse` (docs/cli.md): the keys and
//! shapes scripts depend on, for every example, and bad input at the command line.

mod common;

use common::{fails_naming, gallop, json, root};
use serde_json::Value;

const EXAMPLES: [&str; 4] = ["cs1-basic", "cs2-basic", "cs2-d3", "cs2-table"];

fn is_num(v: &Value) -> bool {
    v.as_f64().is_some_and(f64::is_finite)
}

// Protects the `assemble` contract: trial names in order and four square matrices of numbers.
#[test]
fn assemble_contract() {
    for case in EXAMPLES {
        let v = json(&[
            "assemble",
            &format!("examples/{case}.toml"),
            "--wind",
            "5",
            "--format",
            "json",
        ]);
        assert_eq!(v["trial"], serde_json::json!(["sym1", "w1"]), "{case}");
        assert!(v["assembler"].is_string());
        for key in ["M", "C", "K", "H"] {
            let rows = v[key].as_array().unwrap_or_else(|| panic!("{case}: {key}"));
            assert_eq!(rows.len(), 2);
            assert!(
                rows.iter().all(|r| r
                    .as_array()
                    .is_some_and(|r| r.len() == 2 && r.iter().all(is_num))),
                "{case}: {key}"
            );
        }
    }
}

// Protects the `sweep` contract: one row per grid speed with sorted eigenvalue pairs, in JSON
// and CSV, and that --no-circulatory changes the result.
#[test]
fn sweep_contract() {
    let with = json(&["sweep", "examples/cs2-d3.toml", "--format", "json"]);
    let rows = with.as_array().unwrap();
    assert_eq!(rows.len(), 251);
    for row in rows {
        for key in ["wind", "phi_deg", "tension", "max_re"] {
            assert!(is_num(&row[key]), "{key}");
        }
        let ev: Vec<f64> = row["eigenvalues"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e[0].as_f64().unwrap())
            .collect();
        assert_eq!(ev.len(), 4);
        assert!(
            ev.windows(2).all(|w| w[0] >= w[1]),
            "eigenvalues sorted by decreasing real part"
        );
        assert_eq!(ev[0], row["max_re"].as_f64().unwrap());
    }
    let without = json(&[
        "sweep",
        "examples/cs2-d3.toml",
        "--no-circulatory",
        "--format",
        "json",
    ]);
    assert_ne!(
        with[100]["max_re"], without[100]["max_re"],
        "H must matter at 10 m/s"
    );
    let csv = gallop(&["sweep", "examples/cs2-d3.toml", "--format", "csv"]);
    let text = String::from_utf8(csv.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("wind,phi_deg,tension,max_re,re1,im1,re2,im2,re3,im3,re4,im4")
    );
    assert_eq!(lines.count(), 251);
}

// Protects the `critical` contract: both lists, entries with wind/kind/frequency in increasing
// wind, and the per-branch crossings.
#[test]
fn critical_contract() {
    for case in EXAMPLES {
        let v = json(&[
            "critical",
            &format!("examples/{case}.toml"),
            "--format",
            "json",
        ]);
        for key in ["with_circulatory", "without_circulatory"] {
            let pts = v[key].as_array().unwrap_or_else(|| panic!("{case}: {key}"));
            assert!(!pts.is_empty(), "{case}: {key} has critical speeds");
            let winds: Vec<f64> = pts.iter().map(|p| p["wind"].as_f64().unwrap()).collect();
            assert!(
                winds.windows(2).all(|w| w[0] < w[1]),
                "{case}: increasing wind"
            );
            for p in pts {
                assert!(matches!(p["kind"].as_str(), Some("loses" | "regains")));
                assert!(is_num(&p["frequency"]));
            }
            assert!(v["branches"][key].is_array(), "{case}: branches.{key}");
        }
    }
}

// Protects `analyse`: the files it promises (CSV, JSON, at least four SVGs, summary.txt), with
// the illustrative label and the critical speeds in the summary.
#[test]
fn analyse_writes_every_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cs1");
    let run = gallop(&[
        "analyse",
        "examples/cs1-basic.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    for f in [
        "path.csv",
        "sweep.csv",
        "sweep_no_circulatory.csv",
        "critical.json",
        "circulatory.csv",
        "modes.csv",
        "summary.txt",
        "index.html",
    ] {
        assert!(out.join(f).is_file(), "missing {f}");
    }
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    for f in [
        "swing.svg",
        "max_re.svg",
        "mode_1_loses.svg",
        "mode_2_regains.svg",
    ] {
        let svg = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(page.contains(svg.trim_end()), "{f} is inline in index.html");
    }
    let outside = page.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(
        !outside.contains("http://") && !outside.contains("https://") && !outside.contains("src="),
        "index.html refers to nothing on the network"
    );
    for f in [
        "swing.svg",
        "tension.svg",
        "max_re.svg",
        "circulatory.svg",
        "mode_1_loses.svg",
        "mode_2_regains.svg",
    ] {
        let svg = std::fs::read_to_string(out.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(
            svg.starts_with("<svg") && svg.contains("</svg>"),
            "{f} is an SVG document"
        );
    }
    let summary = std::fs::read_to_string(out.join("summary.txt")).unwrap();
    assert!(
        summary.contains("illustrative"),
        "summary labels the illustrative section"
    );
    assert!(summary.contains("loses stability") && summary.contains("regains stability"));
    let circ = std::fs::read_to_string(out.join("circulatory.csv")).unwrap();
    assert!(
        circ.starts_with("wind,\"H[sym1,w1]\",\"H[w1,w1]\""),
        "h12, h22 columns: {}",
        &circ[..60]
    );
}

fn temp_case(dir: &tempfile::TempDir, edit: impl Fn(String) -> String) -> String {
    let text = std::fs::read_to_string(root().join("examples/cs2-d3.toml")).unwrap();
    let path = dir.path().join("case.toml");
    std::fs::write(&path, edit(text)).unwrap();
    path.to_string_lossy().into_owned()
}

// Protects bad input of the analyses: a trial set the case cannot provide, bad wind grids, and
// an explicit generated assembler where no kernel exists.
#[test]
fn bad_analysis_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let sym9 = temp_case(&dir, |t| {
        t.replace("in_plane = [\"sym1\"]", "in_plane = [\"sym9\"]")
    });
    fails_naming(&["critical", &sym9], "galerkin.in_plane");
    let step = temp_case(&dir, |t| t.replace("step = 0.1 ", "step = 0.0 "));
    fails_naming(&["sweep", &step], "wind.step");
    let back = temp_case(&dir, |t| t.replace("to = 25.0", "to = -5.0"));
    fails_naming(&["sweep", &back], "wind.to");
    let w9 = temp_case(&dir, |t| {
        t.replace("out_of_plane = [1]", "out_of_plane = [9]")
    });
    fails_naming(&["assemble", &w9, "--wind", "1"], "galerkin.out_of_plane");
    let nine = temp_case(&dir, |t| {
        t.replace(
            "in_plane = [\"sym1\"]",
            "in_plane = [\"sym1\", \"sym2\", \"sym3\", \"sym4\", \"sym5\", \"sym6\", \"sym7\", \"sym8\", \"anti1\"]",
        )
    });
    let out = gallop(&["critical", &nine]);
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).trim(),
        format!(
            "gallop: error: case file {nine}: `galerkin.in_plane` names 9 trial functions, but at most 8 per plane are supported"
        ),
        "refused before any assembler is chosen or announced"
    );
    let negative_drag = temp_case(&dir, |t| {
        t.replace(
            "cos = [1.10, 0.0, 0.10, 0.0, 0.05]",
            "cos = [0.20, 0.0, 0.50]",
        )
    });
    fails_naming(
        &["critical", &negative_drag],
        "`section.drag` gives C_D = -0.3 at alpha = -90°, but a drag coefficient must be positive at every angle of attack",
    );
    let huge = temp_case(&dir, |t| t.replace("EA = 29.7e6 ", "EA = 1e308 "));
    fails_naming(
        &["critical", &huge],
        "`cable.EA` is 1e308: it must be at most 1e100 N",
    );
    let empty = temp_case(&dir, |t| t.replace("span = 267.0 ", "span = "));
    fails_naming(
        &["critical", &empty],
        "line 5 (in [cable]): `span` has no value",
    );
}

// Protects re-analysing into a folder: the files of an earlier analysis that this one does not
// write (here a mode plot of a crossing that is gone) are removed, files of the user stay, and
// every file the analysis writes is one it knows as its own.
#[test]
fn reanalysing_removes_the_leftovers_of_an_earlier_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let analyse = || {
        let run = gallop(&[
            "analyse",
            "examples/cs2-d3.toml",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
    };
    let listing = || {
        let mut names: Vec<String> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    };
    analyse();
    let first = listing();
    assert_eq!(first.len(), 29, "{first:?}");
    std::fs::write(out.join("mode_3_loses.svg"), "<svg/>").unwrap();
    std::fs::write(out.join("complete_critical_mode_v.svg"), "stale").unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    std::fs::write(out.join("mode_3_loses.svg.bak"), "mine").unwrap();
    analyse();
    let mut expected = first.clone();
    expected.extend(["mode_3_loses.svg.bak".to_string(), "notes.txt".to_string()]);
    expected.sort();
    assert_eq!(listing(), expected);
    assert_ne!(
        std::fs::read_to_string(out.join("complete_critical_mode_v.svg")).unwrap(),
        "stale",
        "a file it writes again is replaced"
    );
}

// Protects the staging of output folders on the file system they end on: a folder that is a
// mount point of its own (`/proc`) is refused with the reason the system gives for it, not
// "Invalid cross-device link" from moving files across file systems.
#[test]
fn an_output_folder_on_another_file_system_is_refused_for_its_own_reason() {
    if !std::path::Path::new("/proc").is_dir() {
        return; // not Linux
    }
    let out = gallop(&["analyse", "examples/cs1-basic.toml", "--out", "/proc"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("output folder /proc cannot be written"),
        "{stderr}"
    );
    assert!(!stderr.contains("cross-device"), "{stderr}");
}

// Protects the folders of several cases: two case files of the same name (from different
// folders) would share a sub-folder, so the command refuses them before writing anything.
#[test]
fn cases_of_the_same_file_name_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let other = dir.path().join("other");
    std::fs::create_dir(&other).unwrap();
    std::fs::copy(
        root().join("examples/cs2-d3.toml"),
        other.join("cs2-d3.toml"),
    )
    .unwrap();
    let out = dir.path().join("out");
    let twin = other.join("cs2-d3.toml").to_string_lossy().into_owned();
    fails_naming(
        &[
            "analyse",
            "examples/cs2-d3.toml",
            &twin,
            "--out",
            out.to_str().unwrap(),
        ],
        "would both be written to",
    );
    assert!(!out.exists(), "nothing is written");
}

// Protects the sentence of a table too narrow for the winds of the grid: said once, with
// numbers of sensible length (the angles come back from radians).
#[test]
fn a_table_too_narrow_for_the_wind_is_one_short_sentence() {
    let dir = tempfile::tempdir().unwrap();
    let table = std::fs::read_to_string(root().join("examples/cs2-like.csv")).unwrap();
    let rows: Vec<&str> = table
        .lines()
        .filter(|l| {
            l.starts_with("alpha")
                || l.split(',')
                    .next()
                    .and_then(|a| a.parse::<f64>().ok())
                    .is_some_and(|a| (-60.0..=-20.0).contains(&a))
        })
        .collect();
    std::fs::write(dir.path().join("narrow.csv"), rows.join("\n") + "\n").unwrap();
    let case = std::fs::read_to_string(root().join("examples/cs2-table.toml")).unwrap();
    let path = dir.path().join("narrow.toml");
    std::fs::write(
        &path,
        case.replace("table = \"cs2-like.csv\"", "table = \"narrow.csv\""),
    )
    .unwrap();
    let out = gallop(&["critical", path.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert_eq!(stderr.matches("outside the table").count(), 1, "{stderr}");
    assert!(stderr.contains("(-60° to -20°)"), "{stderr}");
    assert!(stderr.contains("at wind speed 20.6690048 m/s"), "{stderr}");
}

// Protects docs/case-files.md's size limits: a case file or a section table without end
// (`/dev/zero`) is refused with one sentence at the limit, not read until memory runs out.
#[test]
fn files_without_end_are_refused_at_the_size_limit() {
    fails_naming(
        &["critical", "/dev/zero"],
        "case file /dev/zero: the file is larger than 1 MiB, the limit for a case file",
    );
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(root().join("examples/cs2-table.toml")).unwrap();
    let path = dir.path().join("zero-table.toml");
    std::fs::write(
        &path,
        text.replace("table = \"cs2-like.csv\"", "table = \"/dev/zero\""),
    )
    .unwrap();
    let path = path.to_string_lossy().into_owned();
    fails_naming(
        &["critical", &path],
        "section table /dev/zero: the file is larger than 16 MiB, the limit for a section table",
    );
}

// Protects docs/cli.md's "no partial output": an output folder that cannot be written fails with
// one sentence naming it, and leaves nothing behind.
#[test]
fn unwritable_output_folder_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("not-a-folder");
    std::fs::write(&blocker, "x").unwrap();
    let out = blocker.join("out");
    fails_naming(
        &[
            "analyse",
            "examples/cs2-d3.toml",
            "--out",
            out.to_str().unwrap(),
        ],
        "not-a-folder",
    );
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        left,
        vec![std::ffi::OsString::from("not-a-folder")],
        "something was left behind"
    );
    fails_naming(
        &[
            "analyse",
            "examples/cs2-d3.toml",
            "--out",
            blocker.to_str().unwrap(),
        ],
        "not a folder",
    );
}

// Protects the one-command regeneration of the paper's studies: several cases go to one
// sub-folder each, with an index summary naming every case.
#[test]
fn analyse_several_cases_into_one_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let run = gallop(&[
        "analyse",
        "examples/paper/fig8-cs1-d3-sym.toml",
        "examples/paper/fig8-cs1-d3-anti.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    for case in ["fig8-cs1-d3-sym", "fig8-cs1-d3-anti"] {
        assert!(
            out.join(case).join("summary.txt").is_file(),
            "{case}/summary.txt"
        );
        assert!(
            out.join(case).join("max_re.svg").is_file(),
            "{case}/max_re.svg"
        );
    }
    let index = std::fs::read_to_string(out.join("summary.txt")).unwrap();
    assert!(
        index.contains("== fig8-cs1-d3-sym") && index.contains("== fig8-cs1-d3-anti"),
        "{index}"
    );
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    for case in ["fig8-cs1-d3-sym", "fig8-cs1-d3-anti"] {
        assert!(
            page.contains(&format!("<a href=\"{case}/index.html\">{case}</a>")),
            "the index page links to {case}"
        );
        assert!(
            out.join(case).join("index.html").is_file(),
            "{case}/index.html"
        );
    }
    assert!(
        index.contains("stable over the whole wind grid"),
        "the antisymmetric set is stable: {index}"
    );
}

// Protects the assembler choice: a catalogue set runs on its generated kernel by
// default; a set outside the catalogue falls back to the reference with a note on stderr; an
// explicit `--assembler generated` for it is an error naming the nearest catalogue sets and how
// to generate the kernel; both assemblers give the same critical speeds.
#[test]
fn assembler_choice() {
    let v = json(&[
        "assemble",
        "examples/cs2-d3.toml",
        "--wind",
        "6",
        "--format",
        "json",
    ]);
    assert_eq!(v["assembler"], "generated");
    let dir = tempfile::tempdir().unwrap();
    let outside = temp_case(&dir, |t| {
        t.replace("out_of_plane = [1]", "out_of_plane = [1, 5]")
    });
    let run = gallop(&["assemble", &outside, "--wind", "6", "--format", "json"]);
    assert!(run.status.success());
    let v: Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(v["assembler"], "reference");
    assert!(String::from_utf8_lossy(&run.stderr).contains("using the quadrature reference"));
    fails_naming(
        &[
            "assemble",
            &outside,
            "--wind",
            "6",
            "--assembler",
            "generated",
        ],
        "nearest: {sym1; w1}",
    );
    fails_naming(
        &[
            "assemble",
            &outside,
            "--wind",
            "6",
            "--assembler",
            "generated",
        ],
        "codegen/catalogue.toml",
    );
    let generated = json(&["critical", "examples/cs2-d3.toml", "--format", "json"]);
    let reference = json(&[
        "critical",
        "examples/cs2-d3.toml",
        "--assembler",
        "reference",
        "--format",
        "json",
    ]);
    for key in ["with_circulatory", "without_circulatory"] {
        for (g, r) in generated[key]
            .as_array()
            .unwrap()
            .iter()
            .zip(reference[key].as_array().unwrap())
        {
            let (g, r) = (g["wind"].as_f64().unwrap(), r["wind"].as_f64().unwrap());
            assert!(
                (g - r).abs() <= 1e-9 * r,
                "{key}: generated {g} vs reference {r}"
            );
        }
    }
}

// Protects the one stdout writer: a reader that closes the pipe early (`gallop … | head`)
// ends the output quietly, with exit 0 and nothing on stderr, for a long table and for the
// complete model's report.
#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    use std::io::Read;
    use std::process::{Command, Stdio};
    for args in [
        &["sweep", "examples/cs2-d3.toml", "--format", "csv"][..],
        &["complete", "examples/cs2-d3.toml", "--format", "json"][..],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_gallop"))
            .current_dir(root())
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("run gallop");
        let mut first = [0u8; 16];
        child
            .stdout
            .take()
            .expect("stdout")
            .read_exact(&mut first)
            .expect("the first bytes");
        // The read end is dropped here: the rest of the output meets a closed pipe.
        let out = child.wait_with_output().expect("gallop ends");
        assert!(out.status.success(), "{args:?}: {:?}", out.status);
        assert!(
            out.stderr.is_empty(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
