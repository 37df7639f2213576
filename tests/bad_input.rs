//! The catalogue of bad input (docs/cli.md "Errors", docs/case-files.md): for every hostile
//! input and every sentence of the validation, the binary exits with the documented status
//! (1 for a refused value, 2 for a malformed command line), prints on stderr exactly one
//! line, the whole expected sentence, and writes nothing on stdout nor into `--out`.
//!
//! Each row is a small edit of one base case written as `bad.toml` into a fresh folder (with
//! the section tables the rows name), the command line run there (`CASE` stands for
//! `bad.toml`), the exit status and the sentence.

use std::path::Path;
use std::process::Command;

/// The base case: `examples/cs2-d3.toml` without its comments, one key a line.
const BASE: &str = r#"[cable]
span = 267.0
sag = 3.0
mass = 2.0
EA = 29.7e6
EI = 2100.0
GJ = 159.0
diameter = 0.0281
damping = 0.0044
polar_inertia = 1.686e-4

[air]
density = 1.225
gravity = 9.81

[section]
name = "CS2-like"
theta0_deg = -44.4
drag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }
lift = { fourier = { sin = [0.0, -0.45, 0.0, 0.35] } }

[galerkin]
in_plane = ["sym1"]
out_of_plane = [1]

[wind]
from = 0.0
to = 25.0
step = 0.1
"#;

/// The two analytic curves of the base case, which a `table` row replaces.
const CURVES: &str = "drag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }\n\
                      lift = { fourier = { sin = [0.0, -0.45, 0.0, 0.35] } }";

/// The whole `[cable]` table of the base case.
const CABLE: &str = "[cable]\nspan = 267.0\nsag = 3.0\nmass = 2.0\nEA = 29.7e6\nEI = 2100.0\n\
                     GJ = 159.0\ndiameter = 0.0281\ndamping = 0.0044\npolar_inertia = 1.686e-4\n";

/// The section tables the rows name, written beside `bad.toml`.
const TABLES: [(&str, &str); 6] = [
    (
        "negative-cd.csv",
        "alpha_deg,cd,cl\n-90,1.0,0.1\n0,-0.5,0.2\n90,1.0,0.3\n",
    ),
    (
        "repeated.csv",
        "alpha_deg,cd,cl\n-90,1.0,0.1\n0,0.5,0.2\n0,1.0,0.3\n",
    ),
    ("header.csv", "alpha,cd,cl\n-90,1.0,0.1\n90,1.0,0.3\n"),
    ("one-row.csv", "alpha_deg,cd,cl\n-90,1.0,0.1\n"),
    ("letters.csv", "alpha_deg,cd,cl\n-90,1.0,0.1\n90,x,0.3\n"),
    ("narrow.csv", "alpha_deg,cd,cl\n-20,1.0,0.1\n-10,1.0,0.3\n"),
];

/// One hostile input.
struct Row {
    /// The edits of [`BASE`]: each `(old, new)` replaces the first `old`.
    edits: &'static [(&'static str, &'static str)],
    /// The command line; `CASE` is `bad.toml`.
    args: &'static [&'static str],
    /// The exit status.
    status: i32,
    /// The whole of stderr but its line end.
    stderr: &'static str,
}

/// A row of the command `critical CASE`.
const fn critical(edits: &'static [(&'static str, &'static str)], stderr: &'static str) -> Row {
    Row {
        edits,
        args: &["critical", "CASE"],
        status: 1,
        stderr,
    }
}

/// A row of a command line on the base case itself.
const fn command(args: &'static [&'static str], status: i32, stderr: &'static str) -> Row {
    Row {
        edits: &[],
        args,
        status,
        stderr,
    }
}

/// The catalogue: files without end, section tables, curves, every field's rule, the wind
/// grid, the trial set, the TOML itself, and the command line of each command.
fn catalogue() -> Vec<Row> {
    const PARSER_FORMAT: &str =
        "gallop: error: invalid value 'csv' for '--format <FORMAT>' [possible values: table, json]";
    vec![
        // Files without end, too large, missing or not text.
        command(
            &["critical", "/dev/zero"],
            1,
            "gallop: error: case file /dev/zero: the file is larger than 1 MiB, the limit for a case file",
        ),
        critical(
            &[(CURVES, "table = \"/dev/zero\"")],
            "gallop: error: case file bad.toml: section table /dev/zero: the file is larger than 16 MiB, the limit for a section table",
        ),
        command(
            &["critical", "missing.toml"],
            1,
            "gallop: error: case file missing.toml: the file cannot be read (No such file or directory (os error 2))",
        ),
        command(
            &["critical", "."],
            1,
            "gallop: error: case file .: the file cannot be read (it is a directory)",
        ),
        command(
            &["critical", "binary.toml"],
            1,
            "gallop: error: case file binary.toml: the file is not UTF-8 text",
        ),
        // Section tables.
        critical(
            &[(CURVES, "table = \"negative-cd.csv\"")],
            "gallop: error: case file bad.toml: section table ./negative-cd.csv: line 3: cd = -0.5 at alpha_deg = 0, but a drag coefficient must be positive at every angle of attack",
        ),
        critical(
            &[(CURVES, "table = \"repeated.csv\"")],
            "gallop: error: case file bad.toml: section table ./repeated.csv: line 4: alpha_deg = 0 is not greater than the previous row's 0, but alpha_deg must be strictly increasing",
        ),
        critical(
            &[(CURVES, "table = \"header.csv\"")],
            "gallop: error: case file bad.toml: section table ./header.csv: line 1: the header is `alpha,cd,cl`, but it must be exactly `alpha_deg,cd,cl`",
        ),
        critical(
            &[(CURVES, "table = \"one-row.csv\"")],
            "gallop: error: case file bad.toml: section table ./one-row.csv: it has 1 data row, but a table needs at least 2",
        ),
        critical(
            &[(CURVES, "table = \"letters.csv\"")],
            "gallop: error: case file bad.toml: section table ./letters.csv: line 3: cd = `x` is not a number",
        ),
        critical(
            &[(CURVES, "table = \"absent.csv\"")],
            "gallop: error: case file bad.toml: section table ./absent.csv: the file cannot be read (No such file or directory (os error 2))",
        ),
        critical(
            &[(CURVES, "table = \"narrow.csv\"")],
            "gallop: error: case file bad.toml: `section.theta0_deg` is -44.4: it must lie within the angles of the table ./narrow.csv (-20° to -10°), since it is the angle of attack at no wind",
        ),
        critical(
            &[(CURVES, "table = \"\"")],
            "gallop: error: case file bad.toml: `section.table` is \"\": it must name a CSV file",
        ),
        // Curves and the section's shape.
        critical(
            &[("cos = [1.10,", "cos = [-1.10,")],
            "gallop: error: case file bad.toml: `section.drag` gives C_D = -1.175 at alpha = -60°, but a drag coefficient must be positive at every angle of attack",
        ),
        critical(
            &[("cos = [1.10, 0.0, 0.10,", "cos = [1.10, 0.0, nan,")],
            "gallop: error: case file bad.toml: `section.drag.fourier.cos[2]` holds NaN, which is not a finite number",
        ),
        critical(
            &[(
                "drag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }",
                "drag = { polynomial = [] }",
            )],
            "gallop: error: case file bad.toml: `section.drag.polynomial` has no coefficients",
        ),
        critical(
            &[(
                "drag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }",
                "drag = { fourier = { } }",
            )],
            "gallop: error: case file bad.toml: `section.drag.fourier` has no coefficients",
        ),
        critical(
            &[(
                "drag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }",
                "drag = { polynomial = [1.0], fourier = { cos = [1.0] } }",
            )],
            "gallop: error: case file bad.toml: `section.drag` is a table with both `polynomial` and `fourier`: it must give exactly one of the two",
        ),
        critical(
            &[(
                "drag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }",
                "drag = { }",
            )],
            "gallop: error: case file bad.toml: `section.drag` is an empty table: it must give exactly one of `polynomial` and `fourier`",
        ),
        critical(
            &[(
                "\nlift = { fourier = { sin = [0.0, -0.45, 0.0, 0.35] } }",
                "",
            )],
            "gallop: error: case file bad.toml: `section` gives `drag` without `lift`, but an analytic section needs both",
        ),
        critical(
            &[(CURVES, "")],
            "gallop: error: case file bad.toml: `section` gives neither `drag` and `lift` nor `table`, but must give one of them",
        ),
        critical(
            &[(
                CURVES,
                "drag = { polynomial = [1.0] }\nlift = { polynomial = [0.0] }\ntable = \"narrow.csv\"",
            )],
            "gallop: error: case file bad.toml: `section` gives both `table` and a `drag` or `lift` curve, but must give one or the other",
        ),
        critical(
            &[("name = \"CS2-like\"", "name = \"\"")],
            "gallop: error: case file bad.toml: `section.name` is \"\": it must name the section",
        ),
        critical(
            &[("theta0_deg = -44.4", "theta0_deg = -200")],
            "gallop: error: case file bad.toml: `section.theta0_deg` is -200: it must lie between -180 and 180 degrees",
        ),
        // Every positive field at zero and below, and the other rules of [cable] and [air].
        critical(
            &[("span = 267.0", "span = 0")],
            "gallop: error: case file bad.toml: `cable.span` is 0: it must be positive",
        ),
        critical(
            &[("span = 267.0", "span = -2")],
            "gallop: error: case file bad.toml: `cable.span` is -2: it must be positive",
        ),
        critical(
            &[("sag = 3.0", "sag = 0")],
            "gallop: error: case file bad.toml: `cable.sag` is 0: it must be positive",
        ),
        critical(
            &[("sag = 3.0", "sag = -2")],
            "gallop: error: case file bad.toml: `cable.sag` is -2: it must be positive",
        ),
        critical(
            &[("mass = 2.0", "mass = 0")],
            "gallop: error: case file bad.toml: `cable.mass` is 0: it must be positive",
        ),
        critical(
            &[("mass = 2.0", "mass = -2")],
            "gallop: error: case file bad.toml: `cable.mass` is -2: it must be positive",
        ),
        critical(
            &[("EA = 29.7e6", "EA = 0")],
            "gallop: error: case file bad.toml: `cable.EA` is 0: it must be positive",
        ),
        critical(
            &[("EA = 29.7e6", "EA = -2")],
            "gallop: error: case file bad.toml: `cable.EA` is -2: it must be positive",
        ),
        critical(
            &[("EI = 2100.0", "EI = 0")],
            "gallop: error: case file bad.toml: `cable.EI` is 0: it must be positive",
        ),
        critical(
            &[("EI = 2100.0", "EI = -2")],
            "gallop: error: case file bad.toml: `cable.EI` is -2: it must be positive",
        ),
        critical(
            &[("GJ = 159.0", "GJ = 0")],
            "gallop: error: case file bad.toml: `cable.GJ` is 0: it must be positive",
        ),
        critical(
            &[("GJ = 159.0", "GJ = -2")],
            "gallop: error: case file bad.toml: `cable.GJ` is -2: it must be positive",
        ),
        critical(
            &[("diameter = 0.0281", "diameter = 0")],
            "gallop: error: case file bad.toml: `cable.diameter` is 0: it must be positive",
        ),
        critical(
            &[("diameter = 0.0281", "diameter = -2")],
            "gallop: error: case file bad.toml: `cable.diameter` is -2: it must be positive",
        ),
        critical(
            &[("polar_inertia = 1.686e-4", "polar_inertia = 0")],
            "gallop: error: case file bad.toml: `cable.polar_inertia` is 0: it must be positive",
        ),
        critical(
            &[("polar_inertia = 1.686e-4", "polar_inertia = -2")],
            "gallop: error: case file bad.toml: `cable.polar_inertia` is -2: it must be positive",
        ),
        critical(
            &[("density = 1.225", "density = 0")],
            "gallop: error: case file bad.toml: `air.density` is 0: it must be positive",
        ),
        critical(
            &[("density = 1.225", "density = -2")],
            "gallop: error: case file bad.toml: `air.density` is -2: it must be positive",
        ),
        critical(
            &[("gravity = 9.81", "gravity = 0")],
            "gallop: error: case file bad.toml: `air.gravity` is 0: it must be positive",
        ),
        critical(
            &[("gravity = 9.81", "gravity = -2")],
            "gallop: error: case file bad.toml: `air.gravity` is -2: it must be positive",
        ),
        critical(
            &[("damping = 0.0044", "damping = 1")],
            "gallop: error: case file bad.toml: `cable.damping` is 1: it must be a damping ratio, at least 0 and less than 1",
        ),
        critical(
            &[("damping = 0.0044", "damping = -0.1")],
            "gallop: error: case file bad.toml: `cable.damping` is -0.1: it must be a damping ratio, at least 0 and less than 1",
        ),
        critical(
            &[("mass = 2.0", "mass = inf")],
            "gallop: error: case file bad.toml: `cable.mass` is inf: it must be a finite number",
        ),
        critical(
            &[("EI = 2100.0", "EI = nan")],
            "gallop: error: case file bad.toml: `cable.EI` is NaN: it must be a finite number",
        ),
        critical(
            &[("sag = 3.0", "sag = 70")],
            "gallop: error: case file bad.toml: `cable.sag` is 70: it must be at most 0.25 times cable.span (267 m), beyond which the parabolic cable model does not hold",
        ),
        critical(
            &[("sag = 3.0", "sag = 1e-4")],
            "gallop: error: case file bad.toml: `cable.sag` is 0.0001: it must be more than m g l² / (8 EA) = 0.005886743182 m, below which the no-wind tension would stretch the cable by more than 100 %",
        ),
        critical(
            &[("EA = 29.7e6", "EA = 1e101")],
            "gallop: error: case file bad.toml: `cable.EA` is 1e101: it must be at most 1e100 N, beyond which the Irvine parameter lambda² overflows (real cables are below 1e12 N)",
        ),
        // Huge numbers: 309 digits, as an integer and as a real number.
        critical(
            leaked_edit("span = 267.0", format!("span = 1{}", "0".repeat(308))),
            "gallop: error: case file bad.toml: line 2 (in [cable]): `span` is an integer too large to be read (beyond ±9223372036854775807)",
        ),
        critical(
            leaked_edit("span = 267.0", format!("span = 1{}.0", "0".repeat(308))),
            "gallop: error: case file bad.toml: `cable.sag` is 3: the bound m g l² / (8 EA) it must exceed overflows, with cable.mass 2 kg/m, air.gravity 9.81 m/s², cable.span 1e308 m and cable.EA 29700000 N far outside any cable",
        ),
        critical(
            &[("mass = 2.0", "mass = 1e308")],
            "gallop: error: case file bad.toml: `cable.sag` is 3: the bound m g l² / (8 EA) it must exceed overflows, with cable.mass 1e308 kg/m, air.gravity 9.81 m/s², cable.span 267 m and cable.EA 29700000 N far outside any cable",
        ),
        // The wind grid.
        critical(
            &[("step = 0.1", "step = 0.0")],
            "gallop: error: case file bad.toml: `wind.step` is 0: it must be positive",
        ),
        critical(
            &[("step = 0.1", "step = -0.1")],
            "gallop: error: case file bad.toml: `wind.step` is -0.1: it must be positive",
        ),
        critical(
            &[("to = 25.0", "to = -0.5")],
            "gallop: error: case file bad.toml: `wind.to` is -0.5: it must not be below wind.from (0 m/s)",
        ),
        critical(
            &[("to = 25.0", "to = 1e6"), ("step = 0.1", "step = 1000")],
            "gallop: error: case file bad.toml: `wind.to` is 1000000: it must be from 0 to 1000 m/s (three times the speed of sound, far beyond the model's quasi-steady aerodynamics)",
        ),
        critical(
            &[("from = 0.0", "from = -1")],
            "gallop: error: case file bad.toml: `wind.from` is -1: it must be at least 0",
        ),
        critical(
            &[("to = 25.0", "to = inf")],
            "gallop: error: case file bad.toml: `wind.to` is inf: it must be a finite number",
        ),
        critical(
            &[("step = 0.1", "step = 0.000001")],
            "gallop: error: case file bad.toml: `wind.step` is 0.000001: the grid from 0 to 25 m/s would hold 25000001 speeds, more than 1000000",
        ),
        // The trial set.
        critical(
            &[(
                "in_plane = [\"sym1\"]",
                "in_plane = [\"sym1\", \"anti1\", \"sym2\", \"anti2\", \"sym3\", \"anti3\", \"sym4\", \"anti4\", \"sym5\"]",
            )],
            "gallop: error: case file bad.toml: `galerkin.in_plane` names 9 trial functions, but at most 8 per plane are supported",
        ),
        critical(
            &[(
                "out_of_plane = [1]",
                "out_of_plane = [1, 2, 3, 4, 5, 6, 7, 8, 1]",
            )],
            "gallop: error: case file bad.toml: `galerkin.out_of_plane` names 9 trial functions, but at most 8 per plane are supported",
        ),
        critical(
            &[("in_plane = [\"sym1\"]", "in_plane = [\"sym9\"]")],
            "gallop: error: case file bad.toml: trial function index 9 in `galerkin.in_plane` is outside 1..=8",
        ),
        critical(
            &[("in_plane = [\"sym1\"]", "in_plane = [\"anti0\"]")],
            "gallop: error: case file bad.toml: trial function index 0 in `galerkin.in_plane` is outside 1..=8",
        ),
        critical(
            &[("in_plane = [\"sym1\"]", "in_plane = [\"foo\"]")],
            "gallop: error: case file bad.toml: unknown trial function `foo` in `galerkin.in_plane`: expected sym<j> or anti<j> with j = 1..=8",
        ),
        critical(
            &[("in_plane = [\"sym1\"]", "in_plane = [\"w1\"]")],
            "gallop: error: case file bad.toml: unknown trial function `w1` in `galerkin.in_plane`: expected sym<j> or anti<j> with j = 1..=8",
        ),
        critical(
            &[("in_plane = [\"sym1\"]", "in_plane = [\"sym1\", \"sym1\"]")],
            "gallop: error: case file bad.toml: trial function `sym1` appears twice in `galerkin.in_plane`",
        ),
        critical(
            &[("in_plane = [\"sym1\"]", "in_plane = []")],
            "gallop: error: case file bad.toml: `galerkin.in_plane` must name at least one trial function",
        ),
        critical(
            &[("out_of_plane = [1]", "out_of_plane = [9]")],
            "gallop: error: case file bad.toml: trial function index 9 in `galerkin.out_of_plane` is outside 1..=8",
        ),
        critical(
            &[("out_of_plane = [1]", "out_of_plane = [-1]")],
            "gallop: error: case file bad.toml: trial function index -1 in `galerkin.out_of_plane` is outside 1..=8",
        ),
        critical(
            &[("out_of_plane = [1]", "out_of_plane = [1, 1]")],
            "gallop: error: case file bad.toml: trial function `w1` appears twice in `galerkin.out_of_plane`",
        ),
        critical(
            &[("out_of_plane = [1]", "out_of_plane = []")],
            "gallop: error: case file bad.toml: `galerkin.out_of_plane` must name at least one trial function",
        ),
        // The TOML: keys without values, missing and unknown tables and keys, wrong types.
        critical(
            &[("span = 267.0", "span = ")],
            "gallop: error: case file bad.toml: line 2 (in [cable]): `span` has no value",
        ),
        critical(
            &[(
                "[section]\nname = \"CS2-like\"\ntheta0_deg = -44.4\ndrag = { fourier = { cos = [1.10, 0.0, 0.10, 0.0, 0.05] } }\nlift = { fourier = { sin = [0.0, -0.45, 0.0, 0.35] } }\n",
                "",
            )],
            "gallop: error: case file bad.toml: the table [section] is missing",
        ),
        critical(
            &[(CABLE, "")],
            "gallop: error: case file bad.toml: the table [cable] is missing",
        ),
        critical(
            &[("sag = 3.0\n", "")],
            "gallop: error: case file bad.toml: line 1 (in [cable]): missing field `sag`",
        ),
        critical(
            &[("mass = 2.0", "mass = 2.0\nmasss = 2.0")],
            "gallop: error: case file bad.toml: line 5 (in [cable]): unknown field `masss`, expected one of `span`, `sag`, `mass`, `EA`, `EI`, `GJ`, `diameter`, `damping`, `polar_inertia`",
        ),
        critical(
            &[("[wind]", "[windx]")],
            "gallop: error: case file bad.toml: line 26: unknown table [windx], expected one of [cable], [air], [section], [galerkin], [wind]",
        ),
        critical(
            &[("span = 267.0", "span = \"long\"")],
            "gallop: error: case file bad.toml: line 2 (in [cable]): `span` has the wrong type: string \"long\", expected a number",
        ),
        critical(
            &[("name = \"CS2-like\"", "name = 3")],
            "gallop: error: case file bad.toml: line 17 (in [section]): `name` has the wrong type: integer `3`, expected a string",
        ),
        critical(
            &[("out_of_plane = [1]", "out_of_plane = [1.0]")],
            "gallop: error: case file bad.toml: line 24 (in [galerkin]): `out_of_plane` has the wrong type: floating point `1.0`, expected an integer",
        ),
        critical(
            &[("mass = 2.0", "mass = 2.0\nmass = 3.0")],
            "gallop: error: case file bad.toml: line 5 (in [cable]): `mass` is given twice",
        ),
        critical(
            &[("[cable]", "[[cable]]")],
            "gallop: error: case file bad.toml: line 1: invalid type: sequence, expected the table [cable]",
        ),
        // Formats a command does not offer, and other malformed command lines (status 2).
        command(
            &["state", "CASE", "--wind", "5", "--format", "csv"],
            2,
            PARSER_FORMAT,
        ),
        command(
            &["assemble", "CASE", "--wind", "5", "--format", "csv"],
            2,
            PARSER_FORMAT,
        ),
        command(&["critical", "CASE", "--format", "csv"], 2, PARSER_FORMAT),
        command(&["complete", "CASE", "--format", "csv"], 2, PARSER_FORMAT),
        command(
            &["sweep", "CASE", "--format", "xml"],
            2,
            "gallop: error: invalid value 'xml' for '--format <FORMAT>' [possible values: table, json, csv]",
        ),
        command(
            &["state", "CASE"],
            2,
            "gallop: error: the following required arguments were not provided: --wind <WIND>",
        ),
        command(
            &["study", "CASE", "--sag", "3,x"],
            2,
            "gallop: error: invalid value 'x' for '--sag <SAG>': invalid float literal",
        ),
        command(
            &["map", "CASE", "--vary", "sags", "--from", "2", "--to", "5"],
            2,
            "gallop: error: invalid value 'sags' for '--vary <VARY>': `sags` is not a parameter; expected one of sag, damping, theta0_deg, mass, span, EA, EI, GJ, diameter, density",
        ),
        // Values of the command line.
        command(
            &["state", "CASE", "--wind", "-1"],
            1,
            "gallop: error: `--wind` is -1: it must be from 0 to 1000 m/s (three times the speed of sound, far beyond the model's quasi-steady aerodynamics)",
        ),
        command(
            &["state", "CASE", "--wind", "1e6"],
            1,
            "gallop: error: `--wind` is 1000000: it must be from 0 to 1000 m/s (three times the speed of sound, far beyond the model's quasi-steady aerodynamics)",
        ),
        command(
            &["assemble", "CASE", "--wind", "nan"],
            1,
            "gallop: error: `--wind` is NaN: it must be a finite number",
        ),
        command(
            &["complete", "CASE", "--wind", "-1"],
            1,
            "gallop: error: `--wind` is -1: it must be from 0 to 1000 m/s (three times the speed of sound, far beyond the model's quasi-steady aerodynamics)",
        ),
        command(
            &["state", "CASE", "--wind", "60"],
            1,
            "gallop: error: wind speed 60 m/s is beyond the model's limit: the swing reaches 90° at 49.53628385 m/s on the equilibrium path",
        ),
        command(
            &["complete", "CASE", "--load", "1e300"],
            1,
            "gallop: error: `--load` is 1e300: it must be a non-zero number of magnitude at most 1e6 N/m",
        ),
        command(
            &["complete", "CASE", "--load", "0"],
            1,
            "gallop: error: `--load` is 0: it must be a non-zero number of magnitude at most 1e6 N/m",
        ),
        command(
            &["study", "CASE"],
            1,
            "gallop: error: give at least one of --sag, --damping or --theta0 (comma-separated values)",
        ),
        command(
            &["study", "CASE", "--sag", "70"],
            1,
            "gallop: error: --sag 70: `cable.sag` is 70: it must be at most 0.25 times cable.span (267 m), beyond which the parabolic cable model does not hold",
        ),
        command(
            &["study", "CASE", "--damping", "1"],
            1,
            "gallop: error: --damping 1: `cable.damping` is 1: it must be a damping ratio, at least 0 and less than 1",
        ),
        command(
            &["study", "CASE", "--theta0", "200"],
            1,
            "gallop: error: --theta0 200: `section.theta0_deg` is 200: it must lie between -180 and 180 degrees",
        ),
        command(
            &["map", "CASE", "--vary", "sag", "--from", "5", "--to", "2"],
            1,
            "gallop: error: `--to` is 2: it must be a finite number above --from",
        ),
        command(
            &["map", "CASE", "--vary", "sag", "--from", "nan", "--to", "5"],
            1,
            "gallop: error: `--from` is NaN: it must be a finite number",
        ),
        command(
            &[
                "map", "CASE", "--vary", "sag", "--from", "2", "--to", "5", "--points", "1",
            ],
            1,
            "gallop: error: `--points` is 1: it must be at least 2",
        ),
        command(
            &[
                "map", "CASE", "--vary", "sag", "--from", "2", "--to", "5", "--seeds", "1",
                "--out", "out",
            ],
            1,
            "gallop: error: `--seeds` is 1: it must be at least 2",
        ),
        command(
            &[
                "map", "CASE", "--vary", "sag", "--from", "100", "--to", "200",
            ],
            1,
            "gallop: error: `cable.sag` is 100: it must be at most 0.25 times cable.span (267 m), beyond which the parabolic cable model does not hold",
        ),
        // The output folder of `analyse`.
        command(
            &["analyse", "CASE", "--out", "/proc/x"],
            1,
            "gallop: error: output folder /proc/x cannot be written: No such file or directory (os error 2)",
        ),
        command(
            &["analyse", "CASE", "sub/bad.toml", "--out", "out"],
            1,
            "gallop: error: the case files bad.toml and sub/bad.toml would both be written to out/bad: give them different file names",
        ),
        command(
            &["analyse", "CASE", "--out", "CASE"],
            1,
            "gallop: error: output folder bad.toml exists and is not a folder",
        ),
        // The same validation before the first byte of every command that reads a case.
        Row {
            edits: &[("step = 0.1", "step = 0.0")],
            args: &["sweep", "CASE", "--format", "csv"],
            status: 1,
            stderr: "gallop: error: case file bad.toml: `wind.step` is 0: it must be positive",
        },
        Row {
            edits: &[("step = 0.1", "step = 0.0")],
            args: &["sweep", "CASE", "--format", "json"],
            status: 1,
            stderr: "gallop: error: case file bad.toml: `wind.step` is 0: it must be positive",
        },
        Row {
            edits: &[("mass = 2.0", "mass = -2")],
            args: &["analyse", "CASE", "--out", "out"],
            status: 1,
            stderr: "gallop: error: case file bad.toml: `cable.mass` is -2: it must be positive",
        },
        Row {
            edits: &[(CURVES, "table = \"narrow.csv\"")],
            args: &["study", "CASE", "--sag", "3", "--format", "csv"],
            status: 1,
            stderr: "gallop: error: case file bad.toml: `section.theta0_deg` is -44.4: it must lie within the angles of the table ./narrow.csv (-20° to -10°), since it is the angle of attack at no wind",
        },
        Row {
            edits: &[("sag = 3.0", "sag = 1e-4")],
            args: &[
                "map", "CASE", "--vary", "damping", "--from", "0.001", "--to", "0.01", "--out",
                "out",
            ],
            status: 1,
            stderr: "gallop: error: case file bad.toml: `cable.sag` is 0.0001: it must be more than m g l² / (8 EA) = 0.005886743182 m, below which the no-wind tension would stretch the cable by more than 100 %",
        },
        Row {
            edits: &[("theta0_deg = -44.4", "theta0_deg = -200")],
            args: &["state", "CASE", "--wind", "5", "--format", "json"],
            status: 1,
            stderr: "gallop: error: case file bad.toml: `section.theta0_deg` is -200: it must lie between -180 and 180 degrees",
        },
        Row {
            edits: &[("EA = 29.7e6", "EA = 1e101")],
            args: &["complete", "CASE", "--format", "json"],
            status: 1,
            stderr: "gallop: error: case file bad.toml: `cable.EA` is 1e101: it must be at most 1e100 N, beyond which the Irvine parameter lambda² overflows (real cables are below 1e12 N)",
        },
    ]
}

/// One edit whose new text is made at run time (e.g. a number of 309 digits).
fn leaked_edit(old: &'static str, new: String) -> &'static [(&'static str, &'static str)] {
    Box::leak(vec![(old, &*Box::leak(new.into_boxed_str()))].into_boxed_slice())
}

/// The base case with `edits` applied; every `old` must be in the text.
fn edited(edits: &[(&str, &str)]) -> String {
    let mut text = BASE.to_string();
    for (old, new) in edits {
        assert!(text.contains(old), "the base case has no {old:?}");
        text = text.replacen(old, new, 1);
    }
    text
}

/// Writes the row's case, the section tables, a copy of the case in `sub/` (a second case
/// of the same file name) and a file that is not text into `dir`.
fn prepare(dir: &Path, row: &Row) {
    let text = edited(row.edits);
    std::fs::write(dir.join("bad.toml"), &text).expect("write the case");
    std::fs::create_dir(dir.join("sub")).expect("sub-folder");
    std::fs::write(dir.join("sub/bad.toml"), &text).expect("write the second case");
    for (name, table) in TABLES {
        std::fs::write(dir.join(name), table).expect("write a table");
    }
    std::fs::write(dir.join("binary.toml"), [0xff, 0xfe, 0x00, 0x80]).expect("write bytes");
}

// Protects docs/cli.md "Errors" and every refusal of docs/case-files.md: each hostile input
// is refused with its status and exactly its one sentence, and nothing is written on stdout
// or into the output folder.
#[test]
fn every_bad_input_is_refused_with_its_one_sentence_and_no_output() {
    let mut failures = Vec::new();
    for row in catalogue() {
        let dir = tempfile::tempdir().expect("a folder");
        prepare(dir.path(), &row);
        let args: Vec<&str> = row
            .args
            .iter()
            .map(|&a| if a == "CASE" { "bad.toml" } else { a })
            .collect();
        let out = Command::new(env!("CARGO_BIN_EXE_gallop"))
            .current_dir(dir.path())
            .args(&args)
            .output()
            .expect("run gallop");
        let stderr = String::from_utf8_lossy(&out.stderr);
        let expected = format!("{}\n", row.stderr);
        let mut wrong = Vec::new();
        if out.status.code() != Some(row.status) {
            wrong.push(format!(
                "status {:?}, not {}",
                out.status.code(),
                row.status
            ));
        }
        if stderr != expected {
            wrong.push(format!("stderr {stderr:?}\n      expected {expected:?}"));
        }
        if !out.stdout.is_empty() {
            wrong.push(format!("{} bytes on stdout", out.stdout.len()));
        }
        if dir.path().join("out").exists() {
            wrong.push("the output folder was written".to_string());
        }
        if !wrong.is_empty() {
            failures.push(format!("gallop {}: {}", args.join(" "), wrong.join("; ")));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of the catalogue's rows fail:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

// Protects the catalogue itself: every row's edits apply to the base case, each row is
// one error line, and no two rows are the same input (a row copied without its edit).
#[test]
fn the_catalogue_rows_are_well_formed() {
    let rows = catalogue();
    let mut inputs = std::collections::HashSet::new();
    for row in &rows {
        let input = (edited(row.edits), row.args.join(" "));
        assert!(inputs.insert(input), "a repeated row: {:?}", row.args);
        assert!(row.stderr.starts_with("gallop: error: "), "{}", row.stderr);
        assert!(!row.stderr.contains('\n'), "{}", row.stderr);
        assert!(matches!(row.status, 1 | 2));
    }
}
