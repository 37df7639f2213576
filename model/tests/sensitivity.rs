//! The derivatives of the model's inputs at an equilibrium (docs/model.md §7, sensitivities):
//! the implicit-function tangents of the swing and of every kernel input, along the wind and
//! along every parameter of a map, against fourth-order central differences of the
//! equilibrium itself (solved afresh at each shifted wind or parameter).

use gallop_model::path::{self, WindPoint};
use gallop_model::sensitivity::{Direction, InputTangents};
use gallop_model::{Case, KernelInputs, Parameter};
use std::path::Path;

fn example(name: &str) -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(format!("{name}.toml"));
    Case::from_path(&path).expect("example case")
}

/// The step of the difference along `direction`: 1e-3 of the wind or of the parameter's
/// value; 0.01° for `theta0_deg`, which may be 0 (and which moves the angle of attack across
/// the knots of a tabulated section, where the spline is only twice differentiable: a wider
/// stencil there errs by 3e-7).
fn step(case: &Case, wind: f64, direction: Direction) -> f64 {
    match direction {
        Direction::Wind => 1e-3 * wind,
        Direction::Parameter(Parameter::Theta0Deg) => 0.01,
        Direction::Parameter(p) => 1e-3 * p.value(case).abs(),
    }
}

/// The equilibrium on the first leg at `wind` of `case` moved by `x` along `direction`.
fn moved(case: &Case, wind: f64, direction: Direction, x: f64) -> WindPoint {
    match direction {
        Direction::Wind => path::at_wind(case, wind + x),
        Direction::Parameter(p) => {
            let moved = case.replace(&[(p, p.value(case) + x)]).expect("valid");
            path::at_wind(&moved, wind)
        }
    }
    .expect("an equilibrium")
}

/// Compares the tangent along `direction` with the difference
/// `(−f(2h) + 8 f(h) − 8 f(−h) + f(−2h)) / 12h` of every input: to 1e-7 relative, or, for
/// inputs that hardly move, to the round-off of the difference (`1e-13 |f| / h`).
fn check(case: &Case, wind: f64, direction: Direction) -> usize {
    let used = path::used_sym_indices(&case.trial);
    let at = path::at_wind(case, wind).expect("an equilibrium");
    let tangent = InputTangents::at(case, &at, &used)
        .expect("the tangents")
        .along(direction);
    let h = step(case, wind, direction);
    let points = [2.0, 1.0, -1.0, -2.0].map(|k| moved(case, wind, direction, k * h));
    let difference = |f: &dyn Fn(&WindPoint) -> f64| {
        (-f(&points[0]) + 8.0 * f(&points[1]) - 8.0 * f(&points[2]) + f(&points[3])) / (12.0 * h)
    };
    let mut compared = 0;
    let mut compare = |name: String, derivative: f64, f: &dyn Fn(&WindPoint) -> f64| {
        let fd = difference(f);
        let floor = 1e-13 * f(&at).abs().max(1e-300) / h;
        assert!(
            (derivative - fd).abs() <= 1e-7 * fd.abs() + floor,
            "{direction:?} at {wind} m/s, {name}: tangent {derivative:e}, difference {fd:e}"
        );
        compared += 1;
    };
    compare("phi".into(), tangent.phi, &|p| p.state.phi);
    for field in KernelInputs::FIELDS {
        for index in 0..field.len.unwrap_or(1) {
            if field.len.is_some() && !used.contains(&(index as u32 + 1)) {
                continue;
            }
            let derivative = tangent.inputs.field(field.path, index).expect("a field");
            compare(format!("{}[{index}]", field.path), derivative, &|p| {
                p.inputs.field(field.path, index).expect("a field")
            });
        }
    }
    compared
}

// Protects the implicit-function tangents of the inputs: along the wind and along every
// parameter, on a Fourier section with sym1 (cs2-d3), a tabulated section through its spline
// (cs2-table), and a steep ice angle past a fold of the path (fold), the
// swing and every kernel input move as differences of equilibria solved afresh say.
#[test]
fn input_tangents_agree_with_differences_of_the_equilibrium() {
    let mut directions = vec![Direction::Wind];
    directions.extend(Parameter::ALL.map(Direction::Parameter));
    let mut compared = 0;
    for (name, winds) in [
        ("cs2-d3", &[4.0, 10.9][..]),
        ("cs2-table", &[7.5, 12.0][..]),
        ("fold", &[8.0, 26.0][..]),
    ] {
        let case = example(name);
        for &wind in winds {
            for &direction in &directions {
                compared += check(&case, wind, direction);
            }
        }
    }
    assert_eq!(
        compared,
        3 * 2 * 11 * 16,
        "swing and 15 inputs, 11 directions, 6 points"
    );
}
