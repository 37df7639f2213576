//! Case files (docs/cli.md): strict parsing, validation naming the field, and the shipped
//! examples.

use gallop_model::case::{CaseError, MAX_SAG_RATIO};
use gallop_model::section::{Curve, SectionCurves};
use gallop_model::{Air, Cable, Case, InPlane, Section, TrialSet, WindGrid};
use std::path::{Path, PathBuf};

/// The example text of docs/cli.md, verbatim.
const SCHEMA_EXAMPLE: &str = r#"
[cable]
span = 267.0        # m
sag = 3.0           # m, midspan, no wind
mass = 2.0          # kg/m, ice included
EA = 29.7e6         # N
EI = 2100.0         # N m^2
GJ = 159.0          # N m^2
diameter = 0.0281   # m
damping = 0.0044    # modal damping ratio of every mode
polar_inertia = 1.686e-4  # kg m, optional: the section's J1, used by the complete model (§8)
[air]               # optional table
density = 1.225     # kg/m^3 (default)
gravity = 9.81      # m/s^2 (default)
[section]
name = "CS2-like"
theta0_deg = -44.4
drag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }   # sum a_k cos(k alpha), k = 0..
lift = { fourier = { sin = [0.0, -0.45, 0.0, 0.35] } }        # sum b_k sin(k alpha), k = 1..
# or: drag = { polynomial = [1.20, 0.0, 0.60] }  (alpha in rad, ascending powers)
# or, instead of drag and lift: table = "cs2.csv"  (header alpha_deg,cd,cl; relative to the case file)
[galerkin]          # optional; default in_plane = ["sym1"], out_of_plane = [1]
in_plane = ["sym1", "anti1"]   # sym<j> | anti<j>
out_of_plane = [1, 2]
[wind]              # optional; default from 0 to 25 m/s, step 0.1; the grid is
                    # U_i = from + i*step, i = 0 .. floor((to - from)/step + 1e-9)
from = 0.0
to = 25.0
step = 0.1
"#;

/// A minimal valid case: only required fields, CS1-like section.
const MINIMAL: &str = r#"
[cable]
span = 267.0
sag = 6.18
mass = 1.8
EA = 29.7e6
EI = 2100.0
GJ = 159.0
diameter = 0.0281
damping = 0.0044
[section]
name = "CS1-like"
theta0_deg = 0.0
drag = { polynomial = [1.20, 0.0, 0.60] }
lift = { polynomial = [0.0, -1.60, 0.0, 2.00] }
"#;

/// The repository's `examples/` directory.
fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples")
}

/// Parses `text` with no table directory.
fn parse(text: &str) -> Result<Case, CaseError> {
    Case::from_toml_str(text, Path::new("."), "test.toml")
}

/// `MINIMAL` with the line starting `key =` (first occurrence) replaced by `line`.
fn with_line(key: &str, line: &str) -> String {
    let prefix = format!("{key} =");
    let mut done = false;
    MINIMAL
        .lines()
        .map(|l| {
            if !done && l.starts_with(&prefix) {
                done = true;
                line.to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The error message of `text`, which must be refused.
fn error_of(text: &str) -> String {
    match parse(text) {
        Ok(case) => panic!("should be refused, parsed as {case:?}"),
        Err(e) => e.to_string(),
    }
}

/// Asserts that `text` is refused with a message containing every one of `needles`.
fn assert_refused(text: &str, needles: &[&str]) {
    let message = error_of(text);
    for needle in needles {
        assert!(
            message.contains(needle),
            "`{needle}` missing from: {message}"
        );
    }
    assert!(!message.contains('\n'), "not one line: {message}");
}

/// An example case as intended: sample cable, {sym1; w1}, wind 0–25 step 0.1.
fn intended(mass: f64, sag: f64, section: Section, file: &str) -> Case {
    Case {
        cable: Cable::sample(mass, sag),
        air: Air::default(),
        section,
        trial: TrialSet::basic(),
        wind: WindGrid::default(),
        path: Some(examples_dir().join(file)),
    }
}

// Protects: the docs/cli.md example text parses, with every field where the schema puts it.
#[test]
fn spec_example_parses() {
    let case = parse(SCHEMA_EXAMPLE).expect("docs/cli.md example");
    assert_eq!(
        case.cable,
        Cable {
            polar_inertia: Some(1.686e-4),
            ..Cable::sample(2.0, 3.0)
        }
    );
    assert_eq!(case.air, Air::default());
    assert_eq!(case.section, Section::cs2_like());
    assert_eq!(
        case.trial,
        TrialSet {
            in_plane: vec![InPlane::Sym(1), InPlane::Anti(1)],
            out_of_plane: vec![1, 2],
        }
    );
    assert_eq!(case.wind, WindGrid::default());
    assert_eq!(case.wind.speeds().len(), 251);
    assert_eq!(case.path, None);
}

// Protects: the optional tables and `polar_inertia` take their documented defaults when absent.
#[test]
fn optional_tables_take_spec_defaults() {
    let case = parse(MINIMAL).expect("minimal case");
    assert_eq!(
        case.air,
        Air {
            density: 1.225,
            gravity: 9.81
        }
    );
    assert_eq!(case.trial, TrialSet::basic());
    assert_eq!(
        case.wind,
        WindGrid {
            from: 0.0,
            to: 25.0,
            step: 0.1
        }
    );
    assert_eq!(case.cable.polar_inertia, None);
    assert_eq!(case.section, Section::cs1_like());
}

// Protects: keys omitted inside an optional table take their defaults one by one.
#[test]
fn keys_inside_optional_tables_default_individually() {
    let text = format!(
        "{MINIMAL}\n[air]\ndensity = 1.2\n[wind]\nto = 10\n[galerkin]\nout_of_plane = [2]\n"
    );
    let case = parse(&text).expect("partial optional tables");
    assert_eq!(
        case.air,
        Air {
            density: 1.2,
            gravity: 9.81
        }
    );
    assert_eq!(
        case.wind,
        WindGrid {
            from: 0.0,
            to: 10.0,
            step: 0.1
        }
    );
    assert_eq!(
        case.trial,
        TrialSet {
            in_plane: vec![InPlane::Sym(1)],
            out_of_plane: vec![2]
        }
    );
}

// Protects: integers are accepted where reals are expected (`span = 267`).
#[test]
fn integers_are_accepted_as_reals() {
    let case = parse(&with_line("span", "span = 267")).expect("integer span");
    assert_eq!(case.cable.span, 267.0);
}

// Protects: `theta0_deg` is stored in radians.
#[test]
fn theta0_is_stored_in_radians() {
    let case = parse(&with_line("theta0_deg", "theta0_deg = -47.0")).expect("theta0");
    assert_eq!(case.section.theta0, (-47.0f64).to_radians());
}

// Protects: a misspelt key in any table is refused, naming the key, its line and table.
#[test]
fn unknown_fields_are_refused_everywhere() {
    assert_refused(
        &with_line("span", "sapn = 267.0"),
        &["test.toml", "`sapn`", "line 3", "[cable]"],
    );
    assert_refused(
        &format!("{MINIMAL}\n[air]\ndensty = 1.2\n"),
        &["`densty`", "[air]"],
    );
    assert_refused(
        &format!("{MINIMAL}\n[wind]\nstpe = 1.0\n"),
        &["`stpe`", "[wind]"],
    );
    assert_refused(
        &format!("{MINIMAL}\n[galerkin]\ninplane = [\"sym1\"]\n"),
        &["`inplane`"],
    );
    assert_refused(
        &format!("{MINIMAL}\ncolour = \"red\"\n"),
        &["`colour`", "[section]"],
    );
    assert_refused(
        &format!("[extra]\nx = 1\n{MINIMAL}"),
        &["unknown table [extra]", "[section]"],
    );
    assert_refused(
        &with_line("drag", "drag = { polynomal = [1.2] }"),
        &["`polynomal`", "[section]"],
    );
    assert_refused(
        &with_line("drag", "drag = { fourier = { cos = [1.2], son = [0.1] } }"),
        &["`son`"],
    );
}

// Protects: a missing required field is refused, naming it.
#[test]
fn missing_required_fields_are_refused() {
    assert_refused(&with_line("mass", ""), &["`mass`", "[cable]"]);
    assert_refused(&with_line("theta0_deg", ""), &["`theta0_deg`"]);
    assert_refused(&with_line("name", ""), &["`name`"]);
    let no_section = MINIMAL.split("[section]").next().expect("cable part");
    assert_refused(no_section, &["the table [section] is missing"]);
}

// Protects: zero and negative sizes, masses and stiffnesses are refused, each naming its field.
#[test]
fn non_positive_cable_values_are_refused() {
    for (key, field) in [
        ("span", "cable.span"),
        ("sag", "cable.sag"),
        ("mass", "cable.mass"),
        ("EA", "cable.EA"),
        ("EI", "cable.EI"),
        ("GJ", "cable.GJ"),
        ("diameter", "cable.diameter"),
    ] {
        for value in ["0.0", "-1.0"] {
            let text = with_line(key, &format!("{key} = {value}"));
            assert_refused(&text, &[&format!("`{field}`"), "positive"]);
        }
    }
}

// Protects: damping must be a ratio in [0, 1); zero is allowed.
#[test]
fn damping_outside_0_to_1_is_refused() {
    assert_refused(
        &with_line("damping", "damping = -0.001"),
        &["`cable.damping`"],
    );
    assert_refused(
        &with_line("damping", "damping = 1.0"),
        &["`cable.damping`", "less than 1"],
    );
    assert_eq!(
        parse(&with_line("damping", "damping = 0.0"))
            .expect("zero damping")
            .cable
            .damping,
        0.0
    );
}

// Protects: polar inertia, air density and gravity must be positive.
#[test]
fn non_positive_polar_inertia_density_gravity_are_refused() {
    let j1 = with_line("damping", "damping = 0.0044\npolar_inertia = 0.0");
    assert_refused(&j1, &["`cable.polar_inertia`", "positive"]);
    let j1 = with_line("damping", "damping = 0.0044\npolar_inertia = -1e-4");
    assert_refused(&j1, &["`cable.polar_inertia`"]);
    assert_refused(
        &format!("{MINIMAL}\n[air]\ndensity = 0.0\n"),
        &["`air.density`", "positive"],
    );
    assert_refused(
        &format!("{MINIMAL}\n[air]\ngravity = -9.81\n"),
        &["`air.gravity`", "positive"],
    );
}

// Protects: TOML's `nan` and `inf` literals are refused wherever a number is read.
#[test]
fn nan_and_infinity_are_refused_everywhere() {
    for literal in ["nan", "inf", "-inf", "+nan"] {
        for (key, field) in [
            ("span", "cable.span"),
            ("sag", "cable.sag"),
            ("mass", "cable.mass"),
            ("EA", "cable.EA"),
            ("EI", "cable.EI"),
            ("GJ", "cable.GJ"),
            ("diameter", "cable.diameter"),
            ("damping", "cable.damping"),
            ("theta0_deg", "section.theta0_deg"),
        ] {
            let text = with_line(key, &format!("{key} = {literal}"));
            assert_refused(&text, &[&format!("`{field}`")]);
        }
        let extra = [
            (format!("[air]\ndensity = {literal}"), "air.density"),
            (format!("[air]\ngravity = {literal}"), "air.gravity"),
            (format!("[wind]\nfrom = {literal}"), "wind.from"),
            (format!("[wind]\nto = {literal}"), "wind.to"),
            (format!("[wind]\nstep = {literal}"), "wind.step"),
        ];
        for (table, field) in extra {
            assert_refused(&format!("{MINIMAL}\n{table}\n"), &[&format!("`{field}`")]);
        }
        let j1 = with_line(
            "damping",
            &format!("damping = 0.0044\npolar_inertia = {literal}"),
        );
        assert_refused(&j1, &["`cable.polar_inertia`"]);
        let drag = with_line(
            "drag",
            &format!("drag = {{ polynomial = [1.2, {literal}] }}"),
        );
        assert_refused(&drag, &["`section.drag.polynomial[1]`"]);
        let lift = with_line(
            "lift",
            &format!("lift = {{ fourier = {{ cos = [0.0], sin = [0.1, 0.2, {literal}] }} }}"),
        );
        assert_refused(&lift, &["`section.lift.fourier.sin[2]`"]);
    }
}

// Protects: theta0_deg must lie in [-180, 180] (the ends allowed).
#[test]
fn theta0_outside_half_turns_is_refused() {
    assert_refused(
        &with_line("theta0_deg", "theta0_deg = 180.5"),
        &["`section.theta0_deg`", "180"],
    );
    assert_refused(
        &with_line("theta0_deg", "theta0_deg = -181"),
        &["`section.theta0_deg`"],
    );
    assert!(parse(&with_line("theta0_deg", "theta0_deg = -180")).is_ok());
    assert!(parse(&with_line("theta0_deg", "theta0_deg = 180")).is_ok());
}

// Protects: the parabolic-cable limit sag/span <= 1/4 (45° support slope): at the limit
// accepted, just beyond refused naming cable.sag.
#[test]
fn sag_beyond_the_parabolic_limit_is_refused() {
    assert_eq!(MAX_SAG_RATIO, 0.25);
    let at_limit = with_line("sag", "sag = 66.75");
    assert_eq!(parse(&at_limit).expect("d/l = 1/4").cable.sag, 66.75);
    assert_refused(
        &with_line("sag", "sag = 66.76"),
        &["`cable.sag`", "0.25", "cable.span", "parabolic"],
    );
    // d/l = 0.1 (delta = 0.8, beyond the paper's validity warning) is still accepted.
    assert!(parse(&with_line("sag", "sag = 26.7")).is_ok());
}

// Protects: each invalid wind grid is refused naming the field.
#[test]
fn invalid_wind_grids_are_refused() {
    let wind = |body: &str| format!("{MINIMAL}\n[wind]\n{body}\n");
    assert_refused(&wind("step = 0.0"), &["`wind.step`", "positive"]);
    assert_refused(&wind("step = -0.1"), &["`wind.step`"]);
    assert_refused(&wind("from = 5.0\nto = 4.0"), &["`wind.to`", "wind.from"]);
    assert_refused(&wind("from = -1.0"), &["`wind.from`"]);
    assert_refused(
        &wind("from = 0.0\nto = 25.0\nstep = 1e-5"),
        &["`wind.step`", "more than"],
    );
    // Exactly 1e6 speeds is accepted.
    let grid = parse(&wind("from = 0.0\nto = 999.999\nstep = 0.001"))
        .expect("1e6 points")
        .wind;
    assert_eq!((grid.from, grid.to, grid.step), (0.0, 999.999, 0.001));
    assert_eq!(grid.speeds().len(), 1_000_000);
    // The last speed at most 1000 m/s (three times the speed of sound).
    assert_refused(&wind("to = 1000.5\nstep = 1.0"), &["`wind.to`", "1000 m/s"]);
    assert!(parse(&wind("to = 1000.0\nstep = 1.0")).is_ok());
    // A single speed (from = to) is a grid.
    assert_eq!(
        parse(&wind("from = 6.0\nto = 6.0"))
            .expect("one point")
            .wind
            .speeds(),
        vec![6.0]
    );
}

// Protects: trial-set errors name `galerkin.in_plane` / `galerkin.out_of_plane`.
#[test]
fn invalid_trial_sets_are_refused() {
    let galerkin = |body: &str| format!("{MINIMAL}\n[galerkin]\n{body}\n");
    assert_refused(
        &galerkin("in_plane = [\"sim1\"]"),
        &["`galerkin.in_plane`", "sim1"],
    );
    assert_refused(&galerkin("in_plane = [\"w1\"]"), &["`galerkin.in_plane`"]);
    assert_refused(&galerkin("in_plane = []"), &["`galerkin.in_plane`"]);
    assert_refused(
        &galerkin("out_of_plane = [0]"),
        &["`galerkin.out_of_plane`"],
    );
    assert_refused(
        &galerkin("out_of_plane = [1, 1]"),
        &["`galerkin.out_of_plane`", "twice"],
    );
    assert_refused(&galerkin("out_of_plane = [\"w1\"]"), &["[galerkin]"]);
}

// Protects: a section needs exactly one of (drag and lift) or table.
#[test]
fn section_needs_curves_or_table_not_both() {
    let both = with_line("name", "name = \"x\"\ntable = \"t.csv\"");
    assert_refused(&both, &["`section`", "both"]);
    let neither = with_line("drag", "").replace("lift =", "# lift =");
    assert_refused(&neither, &["`section`", "neither"]);
    assert_refused(&with_line("lift", ""), &["`drag` without `lift`"]);
    assert_refused(&with_line("drag", ""), &["`lift` without `drag`"]);
}

// Protects: a Fourier curve with neither cos nor sin, and an empty polynomial, are refused.
#[test]
fn empty_curves_are_refused() {
    assert_refused(
        &with_line("drag", "drag = { fourier = {} }"),
        &["`section.drag.fourier`"],
    );
    assert_refused(
        &with_line("lift", "lift = { polynomial = [] }"),
        &["`section.lift.polynomial`"],
    );
    assert_refused(&with_line("name", "name = \"  \""), &["`section.name`"]);
}

// Protects: a missing case file and a missing table are errors naming the file.
#[test]
fn missing_files_are_named() {
    let e = Case::from_path(Path::new("/no/such/case.toml")).unwrap_err();
    assert!(
        matches!(e, CaseError::Read { .. }) && e.to_string().contains("/no/such/case.toml"),
        "{e}"
    );
    let text = with_line("drag", "table = \"absent.csv\"").replace("lift =", "# lift =");
    let e = Case::from_toml_str(&text, Path::new("/no/such/dir"), "t.toml").unwrap_err();
    assert!(e.to_string().contains("/no/such/dir/absent.csv"), "{e}");
}

// Protects: the three analytic examples parse to exactly the intended cases (sample cable,
// builtin illustrative sections, {sym1; w1}, wind 0–25 step 0.1).
#[test]
fn analytic_examples_are_the_intended_cases() {
    for (file, mass, sag, section) in [
        ("cs1-basic.toml", 1.8, 6.18, Section::cs1_like()),
        ("cs2-basic.toml", 2.0, 6.18, Section::cs2_like()),
        ("cs2-d3.toml", 2.0, 3.0, Section::cs2_like()),
    ] {
        let path = examples_dir().join(file);
        let case = Case::from_path(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(case, intended(mass, sag, section, file), "{file}");
        assert!(case.section.is_illustrative());
    }
}

// Protects: every file in examples/ is a valid case (or a table one of them uses), so a new
// example cannot rot unnoticed.
#[test]
fn every_example_file_parses() {
    let mut cases = 0;
    for entry in std::fs::read_dir(examples_dir()).expect("examples/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "toml") {
            Case::from_path(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            cases += 1;
        }
    }
    assert!(
        cases >= 4,
        "expected the four shipped examples, found {cases}"
    );
}

/// Largest differences (drag value, lift value, drag slope, lift slope) between the table
/// section and the Fourier CS2-like at 0.1° steps of `alpha` in `[-limit, limit]` degrees.
fn table_vs_fourier(table: &Section, limit_deg: f64) -> [f64; 4] {
    let fourier = Section::cs2_like();
    let steps = (20.0 * limit_deg) as i64;
    let mut worst = [0.0f64; 4];
    for i in -steps..=steps {
        let alpha = (i as f64 * 0.05).to_radians();
        let t = table.at_alpha(alpha).expect("inside the table");
        let f = fourier.at_alpha(alpha).expect("analytic");
        let diffs = [
            t.cd - f.cd,
            t.cl - f.cl,
            t.cd_prime - f.cd_prime,
            t.cl_prime - f.cl_prime,
        ];
        for (w, d) in worst.iter_mut().zip(diffs) {
            *w = w.max(d.abs());
        }
    }
    worst
}

// Protects: the table example is CS2-like sampled every degree on [-90°, 90°]; its splines
// agree with the Fourier curves to spline accuracy. Measured (1° knots, 0.05° probes):
// for |alpha| <= 80°, C_D 3.5e-9, C_L 2.3e-8, C_D' 6.1e-7, C_L' 4.0e-6 (h⁴ and h³ accuracy);
// over the whole range C_D 6.0e-6 and C_D' 2.0e-3, within 10° of ±90°, where the natural end
// condition C_D'' = 0 differs from the Fourier curve's C_D''(±90°) = -0.4 (C_L'' vanishes
// there, so C_L keeps its interior accuracy). Bounds are about 3x the measured figures.
#[test]
fn table_example_matches_fourier_cs2_to_spline_accuracy() {
    let case = Case::from_path(&examples_dir().join("cs2-table.toml")).expect("cs2-table");
    assert_eq!(case.cable, Cable::sample(2.0, 6.18));
    assert_eq!(
        (case.air, &case.trial, case.wind),
        (Air::default(), &TrialSet::basic(), WindGrid::default())
    );
    assert_eq!(case.section.theta0, Section::cs2_like().theta0);
    assert!(case.section.is_illustrative());
    let SectionCurves::Table(table) = &case.section.curves else {
        panic!("cs2-table must hold a table section");
    };
    let (lo, hi) = table.drag.range();
    assert_eq!((lo, hi), ((-90f64).to_radians(), 90f64.to_radians()));
    assert_eq!(table.drag.knots().len(), 181);
    let interior = table_vs_fourier(&case.section, 80.0);
    let whole = table_vs_fourier(&case.section, 90.0);
    println!("table vs Fourier, |alpha| <= 80°: {interior:?}; whole range: {whole:?}");
    assert!(interior[0] < 1e-8 && interior[1] < 7e-8, "{interior:?}");
    assert!(interior[2] < 2e-6 && interior[3] < 1.2e-5, "{interior:?}");
    assert!(whole[0] < 2e-5 && whole[1] < 7e-8, "{whole:?}");
    assert!(whole[2] < 6e-3 && whole[3] < 1.2e-5, "{whole:?}");
    // The knots hold the Fourier values to full precision.
    let fourier = Section::cs2_like();
    let SectionCurves::Analytic { drag, lift } = &fourier.curves else {
        unreachable!()
    };
    for (i, &alpha) in table.drag.knots().iter().enumerate() {
        assert!((table.drag.values()[i] - drag.value_and_slope(alpha).0).abs() < 1e-15);
        assert!((table.lift.values()[i] - lift.value_and_slope(alpha).0).abs() < 1e-15);
    }
    assert!(matches!(drag, Curve::Fourier { .. }));
}
// Protects: tables cannot be written as arrays of their fields in order (which serde's
// derived structs would otherwise accept): only the schema of docs/cli.md parses.
#[test]
fn array_forms_of_tables_are_refused() {
    assert_refused(
        &with_line("drag", "drag = [[1.2]]"),
        &["sequence", "polynomial"],
    );
    assert_refused(
        &with_line("drag", "drag = { fourier = [[1.0]] }"),
        &["sequence", "Fourier"],
    );
    assert_refused(&format!("wind = [0.0, 25.0, 0.1]\n{MINIMAL}"), &["[wind]"]);
    let cable = "cable = [267.0, 6.18, 1.8, 29.7e6, 2100.0, 159.0, 0.0281, 0.0044]\n";
    let section = MINIMAL.split("[cable]").nth(1).expect("after [cable]");
    let section = &section[section.find("[section]").expect("[section]")..];
    assert_refused(&format!("{cable}{section}"), &["[cable]", "sequence"]);
}

// Protects: a curve must give exactly one of `polynomial` and `fourier`.
#[test]
fn curve_with_both_or_neither_form_is_refused() {
    let both = "drag = { polynomial = [1.2], fourier = { cos = [1.0] } }";
    assert_refused(&with_line("drag", both), &["`section.drag`", "exactly one"]);
    assert_refused(
        &with_line("lift", "lift = { }"),
        &["`section.lift`", "exactly one"],
    );
}

// Protects: an empty table name is refused naming `section.table`, not read as the directory.
#[test]
fn empty_table_name_is_refused() {
    let text = with_line("drag", "table = \"\"").replace("lift =", "# lift =");
    assert_refused(&text, &["`section.table`", "CSV file"]);
}

// Protects the variants that studies and maps analyse: `Case::replace` and `Case::set` apply
// the case file's rules to the new value (a sag too large, a theta0 beyond ±180°, a negative
// damping are refused naming the field), and a refused `set` leaves the case as it was.
#[test]
fn variants_follow_the_case_file_rules() {
    use gallop_model::Parameter;
    let case = Case::sample(Section::cs2_like(), 2.0, 3.0);
    for (parameter, value, field) in [
        (Parameter::Sag, 200.0, "cable.sag"),
        (Parameter::Theta0Deg, 1e6, "section.theta0_deg"),
        (Parameter::Damping, -0.1, "cable.damping"),
        (Parameter::Sag, 1e-308, "cable.sag"),
    ] {
        let e = case.replace(&[(parameter, value)]).expect_err("refused");
        assert!(e.to_string().contains(field), "{e}");
        let mut variant = case.clone();
        let e = variant.set(parameter, value).expect_err("refused");
        assert!(e.to_string().contains(field), "{e}");
        assert_eq!(variant, case, "a refused value leaves the case as it was");
    }
    let mut variant = case.clone();
    variant.set(Parameter::Sag, 6.18).expect("a valid sag");
    assert_eq!(
        variant,
        case.replace(&[(Parameter::Sag, 6.18)]).expect("valid")
    );
}
