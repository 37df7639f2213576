//! Natural cubic splines, section tables and analytic curves (docs/model.md §1).

use gallop_model::Section;
use gallop_model::section::{Curve, SectionCurves, SectionError, TableSection};
use gallop_model::spline::{CubicSpline, SplineError};
use std::path::PathBuf;

/// Knots on a non-uniform grid of `[a, b]`, so that no test relies on equal spacing.
fn uneven_knots(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let t = i as f64 / (n - 1) as f64;
            a + (b - a) * (t + 0.15 * (std::f64::consts::PI * t).sin() * (1.0 - t))
        })
        .collect()
}

/// A spline of `f` on `uneven_knots(a, b, n)`.
fn spline_of(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> CubicSpline {
    let x = uneven_knots(a, b, n);
    let y = x.iter().map(|&xi| f(xi)).collect();
    CubicSpline::natural(x, y).expect("valid knots")
}

/// A test function with no special values at the knots.
fn wiggle(x: f64) -> f64 {
    (1.3 * x).sin() + 0.4 * (2.9 * x + 0.3).cos() + 0.1 * x * x
}

// Protects: a natural spline reproduces a linear function (the only cubic with zero end
// curvature) exactly, in value and slope, between and beyond the knots.
#[test]
fn reproduces_linear_functions() {
    let s = spline_of(|x| 2.5 - 0.75 * x, -1.0, 3.0, 9);
    for i in 0..=80 {
        let x = -1.0 + 4.0 * i as f64 / 80.0;
        let (v, d) = s.value_and_slope(x);
        assert!((v - (2.5 - 0.75 * x)).abs() < 1e-14, "value at {x}: {v}");
        assert!((d + 0.75).abs() < 1e-14, "slope at {x}: {d}");
    }
    assert!(s.second_derivatives().iter().all(|m| m.abs() < 1e-13));
}

// Protects: the spline passes through every knot, including the last one (piece lookup at
// the right end).
#[test]
fn interpolates_the_knots() {
    let s = spline_of(wiggle, -2.0, 2.0, 13);
    for (&x, &y) in s.knots().iter().zip(s.values()) {
        let (v, _) = s.value_and_slope(x);
        assert!((v - y).abs() < 1e-14, "at knot {x}: {v} vs {y}");
    }
}

// Protects: the natural end conditions, m_0 = m_{n-1} = 0.
#[test]
fn second_derivative_vanishes_at_both_ends() {
    let s = spline_of(wiggle, -2.0, 2.0, 13);
    let m = s.second_derivatives();
    assert_eq!(m[0], 0.0);
    assert_eq!(m[m.len() - 1], 0.0);
    assert!(
        m.iter().any(|v| v.abs() > 0.1),
        "interior curvature expected"
    );
}

// Protects: C¹ and C² continuity at interior knots. The slope is quadratic on each piece, so
// the three-point one-sided difference of the slope is exact there: left and right second
// derivatives agree to round-off; likewise the value is cubic, so the four-point one-sided
// difference of the value gives exact one-sided slopes.
#[test]
fn is_c2_at_interior_knots() {
    let s = spline_of(wiggle, -2.0, 2.0, 13);
    let x = s.knots().to_vec();
    for i in 1..x.len() - 1 {
        let h = 1e-3 * (x[i + 1] - x[i]).min(x[i] - x[i - 1]);
        let slope = |t: f64| s.value_and_slope(t).1;
        let value = |t: f64| s.value_and_slope(t).0;
        let curvature_right =
            (-3.0 * slope(x[i]) + 4.0 * slope(x[i] + h) - slope(x[i] + 2.0 * h)) / (2.0 * h);
        let curvature_left =
            (3.0 * slope(x[i]) - 4.0 * slope(x[i] - h) + slope(x[i] - 2.0 * h)) / (2.0 * h);
        assert!(
            (curvature_right - curvature_left).abs() < 1e-7,
            "second derivative jumps at knot {i}: {curvature_left} vs {curvature_right}"
        );
        assert!((curvature_right - s.second_derivatives()[i]).abs() < 1e-7);
        let d =
            |a: f64, b: f64, c: f64, e: f64| (-11.0 * a + 18.0 * b - 9.0 * c + 2.0 * e) / (6.0 * h);
        let slope_right = d(
            value(x[i]),
            value(x[i] + h),
            value(x[i] + 2.0 * h),
            value(x[i] + 3.0 * h),
        );
        let slope_left = -d(
            value(x[i]),
            value(x[i] - h),
            value(x[i] - 2.0 * h),
            value(x[i] - 3.0 * h),
        );
        assert!(
            (slope_right - slope_left).abs() < 1e-9,
            "slope jumps at knot {i}: {slope_left} vs {slope_right}"
        );
    }
}

// Protects: the analytic slope is the derivative of the value (central difference) everywhere,
// between knots and at them.
#[test]
fn slope_matches_central_difference_of_value() {
    let s = spline_of(wiggle, -2.0, 2.0, 13);
    let h = 1e-5;
    for i in 1..400 {
        let x = -2.0 + 4.0 * i as f64 / 400.0;
        let central = (s.value_and_slope(x + h).0 - s.value_and_slope(x - h).0) / (2.0 * h);
        let (_, slope) = s.value_and_slope(x);
        assert!(
            (central - slope).abs() < 1e-8,
            "at {x}: {slope} vs {central}"
        );
    }
}

// Protects: fourth-order accuracy where the function itself has zero end curvature
// (sin on [0, pi]): halving the spacing divides the error by about 16 (value) and 8 (slope).
#[test]
fn converges_at_fourth_order_for_a_naturally_ended_function() {
    let max_errors = |n: usize| {
        let x: Vec<f64> = (0..n)
            .map(|i| std::f64::consts::PI * i as f64 / (n - 1) as f64)
            .collect();
        let y = x.iter().map(|v| v.sin()).collect();
        let s = CubicSpline::natural(x, y).expect("valid knots");
        (0..=1000).fold((0.0f64, 0.0f64), |(ev, ed), i| {
            let t = std::f64::consts::PI * i as f64 / 1000.0;
            let (v, d) = s.value_and_slope(t);
            (ev.max((v - t.sin()).abs()), ed.max((d - t.cos()).abs()))
        })
    };
    let (v1, d1) = max_errors(11);
    let (v2, d2) = max_errors(21);
    assert!(v1 < 1e-4 && d1 < 1e-3, "coarse errors {v1:e}, {d1:e}");
    let (value_order, slope_order) = ((v1 / v2).log2(), (d1 / d2).log2());
    assert!(
        (3.7..4.3).contains(&value_order),
        "value order {value_order}"
    );
    assert!(
        (2.7..3.3).contains(&slope_order),
        "slope order {slope_order}"
    );
}

// Protects: two knots give the straight line through them.
#[test]
fn two_knots_give_a_line() {
    let s = CubicSpline::natural(vec![1.0, 3.0], vec![2.0, 6.0]).expect("valid knots");
    assert_eq!(s.value_and_slope(2.0), (4.0, 2.0));
    assert_eq!(s.range(), (1.0, 3.0));
}

// Protects: invalid knots are errors, not panics.
#[test]
fn rejects_invalid_knots() {
    assert_eq!(
        CubicSpline::natural(vec![0.0], vec![1.0]),
        Err(SplineError::TooFewKnots { count: 1 })
    );
    assert!(matches!(
        CubicSpline::natural(vec![0.0, 1.0], vec![1.0]),
        Err(SplineError::LengthMismatch { .. })
    ));
    assert!(matches!(
        CubicSpline::natural(vec![0.0, 1.0, 1.0], vec![1.0, 2.0, 3.0]),
        Err(SplineError::NotIncreasing { index: 2, .. })
    ));
    assert!(matches!(
        CubicSpline::natural(vec![0.0, 1.0], vec![f64::NAN, 2.0]),
        Err(SplineError::NotFinite { index: 0, .. })
    ));
}

/// Writes `text` to a fresh file named `name` in the test's scratch directory.
fn scratch_file(name: &str, text: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("sections-tests");
    std::fs::create_dir_all(&dir).expect("scratch directory");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("scratch file");
    path
}

/// The error message of reading `text` as a table named `name`.
fn table_error(name: &str, text: &str) -> String {
    let path = scratch_file(name, text);
    match TableSection::from_csv_path(&path, name) {
        Ok(_) => panic!("{name} should be refused"),
        Err(e) => e.to_string(),
    }
}

// Protects: a well-formed table is read with alpha converted to radians and values
// interpolated (knots exactly, slopes of a linear table exactly).
#[test]
fn reads_a_table_in_degrees() {
    let path = scratch_file(
        "linear.csv",
        "alpha_deg,cd,cl\n-10,1.0,0.5\n0,1.0,0.0\n 10 , 1.0 , -0.5\n20,1.0,-1.0\n",
    );
    let t = TableSection::from_csv_path(&path, "linear.csv").expect("valid table");
    let (lo, hi) = t.drag.range();
    assert!((lo - (-10f64).to_radians()).abs() < 1e-16 && (hi - 20f64.to_radians()).abs() < 1e-16);
    let v = t.at_alpha(5f64.to_radians()).expect("inside");
    assert!((v.cd - 1.0).abs() < 1e-14 && v.cd_prime.abs() < 1e-12);
    assert!((v.cl + 0.25).abs() < 1e-14);
    assert!((v.cl_prime + 0.05 * 180.0 / std::f64::consts::PI).abs() < 1e-12);
    assert_eq!(t.source, "linear.csv");
}

// Protects: a missing file is an error naming it.
#[test]
fn missing_table_file_is_an_error() {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("no-such-table.csv");
    let e = TableSection::from_csv_path(&path, "no-such-table.csv").unwrap_err();
    let message = e.to_string();
    assert!(
        message.contains("no-such-table.csv") && message.contains("cannot be read"),
        "{message}"
    );
}

// Protects: a directory given as a table is named as such, not read.
#[test]
fn directory_as_table_is_an_error() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let m = TableSection::from_csv_path(&dir, "tmpdir")
        .unwrap_err()
        .to_string();
    assert!(m.contains("tmpdir") && m.contains("directory"), "{m}");
}

// Protects: the header must be exactly alpha_deg,cd,cl (names and order).
#[test]
fn wrong_header_is_an_error() {
    let m = table_error("header.csv", "alpha,cd,cl\n0,1,0\n1,1,0\n");
    assert!(
        m.contains("header.csv") && m.contains("line 1") && m.contains("`alpha,cd,cl`"),
        "{m}"
    );
    let m = table_error("order.csv", "alpha_deg,cl,cd\n0,1,0\n1,1,0\n");
    assert!(m.contains("`alpha_deg,cl,cd`"), "{m}");
}

// Protects: fewer than two data rows is an error.
#[test]
fn table_with_one_row_is_an_error() {
    let m = table_error("short.csv", "alpha_deg,cd,cl\n0,1,0\n");
    assert!(m.contains("short.csv") && m.contains("1 data row"), "{m}");
    let m = table_error("empty.csv", "alpha_deg,cd,cl\n");
    assert!(m.contains("0 data row"), "{m}");
}

// Protects: a cell that is not a number is an error naming file, line, column and value.
#[test]
fn non_numeric_cell_is_an_error() {
    let m = table_error("text.csv", "alpha_deg,cd,cl\n0,1,0\n1,one,0\n2,1,0\n");
    assert!(
        m.contains("text.csv") && m.contains("line 3") && m.contains("cd = `one`"),
        "{m}"
    );
}

// Protects: NaN and infinite cells (which Rust would parse) are refused.
#[test]
fn non_finite_cell_is_an_error() {
    let m = table_error("nan.csv", "alpha_deg,cd,cl\n0,1,0\n1,1,NaN\n");
    assert!(
        m.contains("line 3") && m.contains("cl = `NaN`") && m.contains("finite"),
        "{m}"
    );
    let m = table_error("inf.csv", "alpha_deg,cd,cl\n0,1,0\ninf,1,0\n");
    assert!(
        m.contains("alpha_deg = `inf`") && m.contains("finite"),
        "{m}"
    );
}

// Protects: alpha_deg must be strictly increasing (repeats and decreases both refused).
#[test]
fn non_increasing_alpha_is_an_error() {
    let m = table_error("repeat.csv", "alpha_deg,cd,cl\n0,1,0\n1,1,0\n1,1,0\n");
    assert!(
        m.contains("repeat.csv") && m.contains("line 4") && m.contains("strictly increasing"),
        "{m}"
    );
    let m = table_error("down.csv", "alpha_deg,cd,cl\n0,1,0\n-1,1,0\n");
    assert!(m.contains("line 3") && m.contains("alpha_deg = -1"), "{m}");
}

// Protects: a row with a missing cell is an error with its line.
#[test]
fn short_row_is_an_error() {
    let m = table_error("ragged.csv", "alpha_deg,cd,cl\n0,1,0\n1,1\n");
    assert!(m.contains("line 3") && m.contains("2 cell"), "{m}");
}

// Protects: evaluation outside a table's range is an `OutsideTable` error, never an
// extrapolation.
#[test]
fn outside_the_table_is_an_error() {
    let path = scratch_file("range.csv", "alpha_deg,cd,cl\n-10,1,0\n10,1,0\n");
    let t = TableSection::from_csv_path(&path, "range.csv").expect("valid table");
    let e = t.at_alpha(11f64.to_radians()).unwrap_err();
    assert!(matches!(e, SectionError::OutsideTable { .. }), "{e}");
    assert!(t.at_alpha(f64::NAN).is_err());
    assert!(t.at_alpha(10f64.to_radians()).is_ok());
}

/// An analytic section with the given curves.
fn analytic(drag: Curve, lift: Curve) -> Section {
    Section {
        name: "test".into(),
        theta0: 0.0,
        curves: SectionCurves::Analytic { drag, lift },
    }
}

// Protects: the builtin illustrative sections are valid.
#[test]
fn builtin_sections_validate() {
    assert_eq!(Section::cs1_like().validate(), Ok(()));
    assert_eq!(Section::cs2_like().validate(), Ok(()));
}

// Protects: a non-finite coefficient is named with its case-file path and index.
#[test]
fn non_finite_coefficients_are_named() {
    let bad = analytic(
        Curve::Fourier {
            cos: vec![1.0, 0.0, f64::INFINITY],
            sin: vec![],
        },
        Curve::Polynomial(vec![0.0]),
    );
    let e = bad.validate().unwrap_err();
    assert!(
        matches!(&e, SectionError::NotFinite { field, .. } if field == "section.drag.fourier.cos[2]"),
        "{e}"
    );
    let bad = analytic(
        Curve::Polynomial(vec![1.0]),
        Curve::Polynomial(vec![0.0, f64::NAN]),
    );
    let e = bad.validate().unwrap_err();
    assert!(
        e.to_string().contains("`section.lift.polynomial[1]`"),
        "{e}"
    );
    let bad = analytic(
        Curve::Polynomial(vec![1.0]),
        Curve::Fourier {
            cos: vec![],
            sin: vec![0.0, f64::NEG_INFINITY],
        },
    );
    assert!(
        bad.validate()
            .unwrap_err()
            .to_string()
            .contains("section.lift.fourier.sin[1]")
    );
}

// Protects: curves without coefficients are errors naming the field.
#[test]
fn empty_curves_are_errors() {
    let e = analytic(Curve::Polynomial(vec![]), Curve::Polynomial(vec![0.0]))
        .validate()
        .unwrap_err();
    assert_eq!(
        e,
        SectionError::EmptyCurve {
            field: "section.drag.polynomial".into()
        }
    );
    let e = analytic(
        Curve::Polynomial(vec![1.0]),
        Curve::Fourier {
            cos: vec![],
            sin: vec![],
        },
    )
    .validate()
    .unwrap_err();
    assert_eq!(
        e,
        SectionError::EmptyCurve {
            field: "section.lift.fourier".into()
        }
    );
}
