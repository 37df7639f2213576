//! Trial functions of docs/model.md §5: Irvine roots, frequencies, evaluation, the closed-form twist,
//! parity, the lowest-frequency trial set and the kernel inputs.

use gallop_model::case::Case;
use gallop_model::inputs::{Roots, kernel_inputs};
use gallop_model::trial::{
    ClosedFormTwist, InPlane, Parity, TrialError, TrialFunction, TrialSet, irvine_root,
    irvine_roots, omega, phi_v, phi_w,
};
use gallop_model::{AeroCoefficients, KernelInputs, ReferenceState, Section};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

const G: f64 = 9.81;

/// Irvine's parameter of the sample cable with CS1-like ice (m = 1.8), docs/model.md §3.4.
const SAMPLE_LAMBDA2: f64 = 39.994960998497234;

/// Roots `b_1..b_8` computed independently with mpmath at 50 digits (bisection of
/// `sin x − cos x (x − 4x³/lambda²)` on the same bracket, 400 halvings), rounded to the
/// nearest double, for `lambda²` given as the double shown. (At the cross-over `4 pi²` the
/// first root is 2 pi rounded, hence the lint allowance.)
#[allow(clippy::approx_constant)]
const MPMATH_ROOTS: [(f64, [f64; 8]); 8] = [
    (
        1e-3,
        [
            3.1417216569061983,
            9.424782738821005,
            15.707964300002047,
            21.9911489512405,
            28.27433405927151,
            34.557519286412024,
            40.84070455538657,
            47.12388984207096,
        ],
    ),
    (
        0.1,
        [
            3.154465166857235,
            9.42525622691198,
            15.708066512667022,
            21.991186193833098,
            28.274351580803962,
            34.557528882713314,
            40.84071036893936,
            47.12389362642219,
        ],
    ),
    (
        1.0,
        [
            3.267886207620111,
            9.429602888986565,
            15.708999311145325,
            21.991525446236338,
            28.27451106376254,
            34.55761619411997,
            40.84076325086407,
            47.12392804501524,
        ],
    ),
    (
        39.47841760435743,
        [
            6.283185307179586,
            9.718272546111002,
            15.755960858324457,
            22.00727872050917,
            28.281677074229012,
            34.56147502717861,
            40.84307841435378,
            47.12542598880227,
        ],
    ),
    (
        39.994960998497234,
        [
            6.310469562416513,
            9.724051020730757,
            15.75670143225825,
            22.00750821502206,
            28.28177812761017,
            34.561528560002614,
            40.84311023240819,
            47.125446455106875,
        ],
    ),
    (
        36.0,
        [
            6.093133360774348,
            9.681053114395034,
            15.751060873475556,
            22.00574664966756,
            28.28100007645055,
            34.56111576519475,
            40.84286467112819,
            47.1252884187206,
        ],
    ),
    (
        1000.0,
        [
            8.948084122029504,
            15.370464294246725,
            21.646867600009497,
            27.67542797475574,
            31.553602747384428,
            35.047362925501815,
            40.98405132540155,
            47.19293044386575,
        ],
    ),
    (
        1e5,
        [
            8.986459181334954,
            15.44988422468495,
            21.8073668913445,
            28.131253645471084,
            34.440116459653915,
            40.74094884271765,
            47.03698102828911,
            53.329912966562986,
        ],
    ),
];

/// Unit in the last place of `x`.
fn ulp(x: f64) -> f64 {
    let x = x.abs();
    f64::from_bits(x.to_bits() + 1) - x
}

/// Irvine's pole-free function of `x = b/2`, written out again for the tests.
fn irvine_g(x: f64, lambda2: f64) -> f64 {
    x.sin() - x.cos() * (x - 4.0 * x.powi(3) / lambda2)
}

/// `n` values log-spaced from `lo` to `hi` inclusive.
fn log_space(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (lo.ln() + (hi.ln() - lo.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

/// Kernel inputs of a cable with no wind: `T = m g l²/(8 d0)`, `kappa = 8 d0/l²`, roots for
/// the cable's own `lambda² = EA (kappa l)²/T`.
fn cable_inputs(l: f64, d0: f64, ea: f64, ei: f64, gj: f64, m: f64) -> KernelInputs {
    let tension = m * G * l * l / (8.0 * d0);
    let kappa = 8.0 * d0 / (l * l);
    let lambda2 = ea * (kappa * l).powi(2) / tension;
    KernelInputs {
        span: l,
        mass: m,
        tension,
        ea,
        ei,
        gj,
        kappa,
        damping: 0.0044,
        aero: AeroCoefficients::default(),
        sym_roots: irvine_roots(lambda2).expect("box lambda² is finite and positive"),
    }
}

/// The paper's sample cable (docs/model.md §1) with mass `m`.
fn sample_cable(m: f64) -> KernelInputs {
    cable_inputs(267.0, 6.18, 29.7e6, 2100.0, 159.0, m)
}

/// A seeded random cable of the parameter box (docs/verification.md §2) (log-uniform in each range).
fn random_cable(rng: &mut ChaCha8Rng) -> KernelInputs {
    let mut log_uniform = |lo: f64, hi: f64| (lo.ln() + rng.random::<f64>() * (hi / lo).ln()).exp();
    let l = log_uniform(50.0, 1000.0);
    let sag_ratio = log_uniform(0.005, 0.08);
    let ea = log_uniform(1e6, 1e9);
    let ei = log_uniform(10.0, 1e5);
    let gj = log_uniform(10.0, 1e5);
    let m = log_uniform(0.3, 5.0);
    cable_inputs(l, sag_ratio * l, ea, ei, gj, m)
}

/// Random cables of the box plus its two `q l` corners (64 and 4e-4).
fn box_cables(count: usize, seed: u64) -> Vec<KernelInputs> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut cables: Vec<KernelInputs> = (0..count).map(|_| random_cable(&mut rng)).collect();
    // q l = 8 (d0/l) sqrt(EI/GJ): 8 · 0.08 · 100 = 64 (shortest span: thinnest layer).
    cables.push(cable_inputs(50.0, 0.08 * 50.0, 1e9, 1e5, 10.0, 5.0));
    // 8 · 0.005 · 0.01 = 4e-4 (longest span, smallest curvature).
    cables.push(cable_inputs(1000.0, 0.005 * 1000.0, 1e6, 10.0, 1e5, 0.3));
    cables
}

// ------------------------------------------------------------------------------------------
// Irvine roots
// ------------------------------------------------------------------------------------------

/// Protects full double precision of the roots: within 4 ulp of mpmath for j = 1..8 from
/// lambda² = 1e-3 to 1e5 (including the sample cable and the cross-over).
#[test]
fn irvine_roots_match_multiprecision_to_four_ulp() {
    let mut worst: f64 = 0.0;
    for (lambda2, expected) in MPMATH_ROOTS {
        for (j, &b_true) in (1..=8u32).zip(expected.iter()) {
            let b = irvine_root(j, lambda2, None).unwrap();
            let in_ulp = (b - b_true).abs() / ulp(b_true);
            worst = worst.max(in_ulp);
            assert!(
                in_ulp <= 4.0,
                "b_{j}(lambda² = {lambda2}) = {b:e}, mpmath {b_true:e}: {in_ulp} ulp"
            );
        }
    }
    println!("worst Irvine root error against mpmath: {worst} ulp");
}

/// Protects the sample-cable value of docs/model.md §5: b_1 ≈ 2.0087 pi, reference 6.310469562416513.
#[test]
fn sample_cable_first_root() {
    let b = irvine_root(1, SAMPLE_LAMBDA2, None).unwrap();
    println!("sample cable b_1 = {b:.17} = {:.6} pi", b / PI);
    assert!((b / PI - 2.0087).abs() < 5e-5);
    assert!((b - 6.310469562416513).abs() <= 4.0 * ulp(b));
}

/// Protects the cross-over of docs/model.md §5: at lambda² = 4 pi², b_1 = 2 pi exactly (x = pi).
#[test]
fn crossover_root_is_two_pi() {
    let b = irvine_root(1, 4.0 * PI * PI, None).unwrap();
    assert!((b - 2.0 * PI).abs() <= 4.0 * ulp(2.0 * PI), "b_1 = {b:e}");
}

/// Protects bracketing over the whole range: every root lies inside its open interval, the
/// roots increase, and the evaluated function changes sign within ±4 ulp of each root.
#[test]
fn roots_sit_on_a_sign_change_for_every_lambda2() {
    for lambda2 in log_space(1e-3, 1e5, 161) {
        let roots = irvine_roots(lambda2).unwrap();
        for (i, &b) in roots.iter().enumerate() {
            let j = i as f64 + 1.0;
            assert!(
                b > (2.0 * j - 1.0) * PI && b < (2.0 * j + 1.0) * PI,
                "b_{j} = {b} outside its bracket at lambda² = {lambda2}"
            );
            let x = 0.5 * b;
            let (left, right) = (
                irvine_g(x - 4.0 * ulp(x), lambda2),
                irvine_g(x + 4.0 * ulp(x), lambda2),
            );
            assert!(
                left.signum() != right.signum(),
                "no sign change around b_{j} = {b} at lambda² = {lambda2}: {left:e}, {right:e}"
            );
            assert_eq!(b, irvine_root(i as u32 + 1, lambda2, None).unwrap());
        }
        assert!(roots.windows(2).all(|w| w[0] < w[1]));
    }
}

/// Protects the lambda² → 0 limit: b_j − (2j−1) pi matches its asymptote lambda²/(2 x0³),
/// x0 = (2j−1) pi/2, to 1e-3 at lambda² = 1e-3 (the root hugs the bracket's left end).
#[test]
fn small_lambda2_roots_hug_the_left_end() {
    let lambda2 = 1e-3;
    for j in 1..=8u32 {
        let left = f64::from(2 * j - 1) * PI;
        let x0 = 0.5 * left;
        let b = irvine_root(j, lambda2, None).unwrap();
        let predicted = lambda2 / (2.0 * x0.powi(3));
        let ratio = (b - left) / predicted;
        println!(
            "j = {j}: b − (2j−1)pi = {:.6e}, asymptote {predicted:.6e}",
            b - left
        );
        assert!((ratio - 1.0).abs() < 1e-3, "j = {j}: ratio {ratio}");
    }
}

/// Protects agreement with the paper's form tan(b/2) = b/2 − (4/lambda²)(b/2)³ where it is
/// well-conditioned (|cos(b/2)| ≥ 0.05): residual below 1e-13 of its largest term.
#[test]
fn roots_satisfy_the_paper_form_where_well_conditioned() {
    let mut checked = 0;
    for lambda2 in log_space(1e-3, 1e5, 161) {
        for b in irvine_roots(lambda2).unwrap() {
            let x = 0.5 * b;
            if x.cos().abs() < 0.05 {
                continue;
            }
            let cubic = 4.0 * x.powi(3) / lambda2;
            let residual = x.tan() - (x - cubic);
            let scale = x.tan().abs().max(x).max(cubic);
            assert!(
                residual.abs() <= 1e-13 * scale,
                "b = {b} at lambda² = {lambda2}: residual {residual:e} of {scale:e}"
            );
            checked += 1;
        }
    }
    println!("paper-form residual checked at {checked} roots");
    assert!(checked > 300);
}

/// Protects the error values: index 0 or 9, and a lambda² that is not finite and positive.
#[test]
fn irvine_root_rejects_bad_input() {
    assert!(matches!(
        irvine_root(0, 1.0, None),
        Err(TrialError::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        irvine_root(9, 1.0, None),
        Err(TrialError::IndexOutOfRange { .. })
    ));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err = irvine_root(1, bad, None).unwrap_err();
        assert!(
            matches!(
                err,
                TrialError::BadInput(ref e) if e.field == "lambda²"
            ),
            "{err}"
        );
        assert!(err.to_string().contains("lambda²"));
    }
}

// ------------------------------------------------------------------------------------------
// Frequencies and evaluation
// ------------------------------------------------------------------------------------------

/// Protects docs/model.md §5's sample-cable frequencies at U = 0: w1 1.3994, w2 2.7988 rad/s, and the
/// frequency formulas of sym and anti.
#[test]
fn sample_cable_frequencies() {
    let inputs = sample_cable(1.8);
    let (w1, w2) = (
        omega(TrialFunction::OutOfPlane(1), &inputs),
        omega(TrialFunction::OutOfPlane(2), &inputs),
    );
    println!("sample cable: w1 {w1:.6}, w2 {w2:.6} rad/s");
    assert!((w1 - 1.3994).abs() < 5e-5 && (w2 - 2.7988).abs() < 5e-5);
    let c = (inputs.tension / inputs.mass).sqrt() / inputs.span;
    let anti1 = omega(TrialFunction::InPlane(InPlane::Anti(1)), &inputs);
    assert!((anti1 - 2.0 * PI * c).abs() <= 1e-15 * anti1);
    let sym1 = omega(TrialFunction::InPlane(InPlane::Sym(1)), &inputs);
    assert!((sym1 - inputs.sym_roots[0] * c).abs() <= 1e-15 * sym1);
    assert!(omega(TrialFunction::InPlane(InPlane::Sym(9)), &inputs).is_nan());
}

/// Protects the analytic first and second derivatives of phi_v and phi_w: they match
/// Richardson-extrapolated central differences of the values to 1e-8.
#[test]
fn analytic_derivatives_match_finite_differences() {
    let inputs = sample_cable(2.0);
    let l = inputs.span;
    let mut functions: Vec<Box<dyn Fn(f64) -> [f64; 3]>> = Vec::new();
    for j in 1..=8u32 {
        functions.push(Box::new(move |s| phi_v(InPlane::Sym(j), &inputs, s)));
        functions.push(Box::new(move |s| phi_v(InPlane::Anti(j), &inputs, s)));
        functions.push(Box::new(move |s| phi_w(j, &inputs, s)));
    }
    for f in &functions {
        let h = l / 2000.0;
        let value = |s: f64| f(s)[0];
        for i in 0..=40 {
            let s = l * (0.05 + 0.9 * i as f64 / 40.0);
            let [_, d1, d2] = f(s);
            let (fd1, fd2) = (
                first_derivative(&value, s, h),
                second_derivative(&value, s, h),
            );
            let scale1 = 16.0 * 8.0 * PI / l;
            let scale2 = scale1 * scale1;
            assert!(
                (d1 - fd1).abs() < 1e-8 * scale1,
                "phi' at s = {s}: {d1} vs {fd1}"
            );
            assert!(
                (d2 - fd2).abs() < 1e-8 * scale2,
                "phi'' at s = {s}: {d2} vs {fd2}"
            );
        }
    }
}

/// Protects the end conditions and boundedness: every function vanishes at s = 0 and l, and
/// sym<j> stays bounded by 2 even as lambda² → 0 (b → (2j−1) pi, no tan pole).
#[test]
fn functions_vanish_at_the_supports_and_stay_bounded() {
    for lambda2 in [1e-3, 1.0, SAMPLE_LAMBDA2, 1e5] {
        let mut inputs = sample_cable(1.8);
        inputs.sym_roots = irvine_roots(lambda2).unwrap();
        let l = inputs.span;
        for j in 1..=8u32 {
            for s in [0.0, l] {
                assert!(phi_v(InPlane::Sym(j), &inputs, s)[0].abs() < 1e-14);
                assert!(phi_v(InPlane::Anti(j), &inputs, s)[0].abs() < 1e-14);
                assert!(phi_w(j, &inputs, s)[0].abs() < 1e-14);
            }
            let peak = (0..=200)
                .map(|i| phi_v(InPlane::Sym(j), &inputs, l * i as f64 / 200.0)[0].abs())
                .fold(0.0, f64::max);
            assert!(peak <= 2.0 + 1e-15 && peak > 0.5, "sym{j} peak {peak}");
        }
    }
}

/// Protects docs/model.md §6's exact parity about mid-span of every function and twist (bitwise, on a
/// span where `s − l/2` is exact), and the declared `parity()` of each family.
#[test]
fn parity_is_exact_and_declared() {
    let mut inputs = cable_inputs(256.0, 5.0, 29.7e6, 2100.0, 159.0, 1.8);
    inputs.span = 256.0;
    let sign = |p: Parity| if p == Parity::Even { 1.0 } else { -1.0 };
    for j in 1..=8u32 {
        assert_eq!(InPlane::Sym(j).parity(), Parity::Even);
        assert_eq!(InPlane::Anti(j).parity(), Parity::Odd);
        let w = TrialFunction::OutOfPlane(j).parity();
        assert_eq!(
            w,
            if j % 2 == 1 {
                Parity::Even
            } else {
                Parity::Odd
            }
        );
        let twist = ClosedFormTwist::new(j, &inputs).unwrap();
        for i in 1..=64 {
            let x = f64::from(i) * 2.0; // exact in binary
            let (right, left) = (128.0 + x, 128.0 - x);
            for p in [InPlane::Sym(j), InPlane::Anti(j)] {
                let sg = sign(p.parity());
                assert_eq!(phi_v(p, &inputs, right)[0], sg * phi_v(p, &inputs, left)[0]);
            }
            let sg = sign(w);
            assert_eq!(phi_w(j, &inputs, right)[0], sg * phi_w(j, &inputs, left)[0]);
            assert_eq!(twist.eval(right)[0], sg * twist.eval(left)[0]);
            assert_eq!(twist.eval(right)[1], -sg * twist.eval(left)[1]);
        }
    }
}

// ------------------------------------------------------------------------------------------
// Closed-form twist
// ------------------------------------------------------------------------------------------

/// Central first difference, Richardson-extrapolated: error O(h⁴).
fn first_derivative(f: &impl Fn(f64) -> f64, s: f64, h: f64) -> f64 {
    let d = |h: f64| (f(s + h) - f(s - h)) / (2.0 * h);
    (4.0 * d(h) - d(2.0 * h)) / 3.0
}

/// Central second difference, Richardson-extrapolated: error O(h⁴).
fn second_derivative(f: &impl Fn(f64) -> f64, s: f64, h: f64) -> f64 {
    let d = |h: f64| (f(s + h) - 2.0 * f(s) + f(s - h)) / (h * h);
    (4.0 * d(h) - d(2.0 * h)) / 3.0
}

/// One-sided fourth-order first difference at `s` into the span (`dir = ±1`).
fn one_sided_derivative(f: &impl Fn(f64) -> f64, s: f64, h: f64, dir: f64) -> f64 {
    let g = |i: f64| f(s + dir * i * h);
    dir * (-25.0 * g(0.0) + 48.0 * g(1.0) - 36.0 * g(2.0) + 16.0 * g(3.0) - 3.0 * g(4.0))
        / (12.0 * h)
}

/// Size of the closed form, to pick finite-difference steps: `(max |theta|, K = max(a, q))`.
fn twist_scales(twist: &ClosedFormTwist, k: u32, inputs: &KernelInputs) -> (f64, f64) {
    let a = f64::from(k) * PI / inputs.span;
    let samples = 400;
    let peak = (0..=samples)
        .map(|i| twist.eval(inputs.span * i as f64 / samples as f64)[0].abs())
        .fold(0.0, f64::max);
    (peak, a.max(twist.q()))
}

/// Bound of |theta^(n)| on the span: |P| a^n + 2 |C1| q^n.
fn derivative_bound(twist: &ClosedFormTwist, k: u32, inputs: &KernelInputs, n: i32) -> f64 {
    let a = f64::from(k) * PI / inputs.span;
    twist.p().abs() * a.powi(n) + 2.0 * twist.c1().abs() * twist.q().powi(n)
}

/// Step of the Richardson second difference: balances truncation `h⁴ M6 / 90` against
/// round-off `~6 eps max|theta| / h²`, kept below `0.1/K` so the expansion holds.
fn second_difference_step(twist: &ClosedFormTwist, k: u32, inputs: &KernelInputs) -> f64 {
    let (peak, wave) = twist_scales(twist, k, inputs);
    let m6 = derivative_bound(twist, k, inputs, 6);
    ((f64::EPSILON * peak * 540.0 / m6).powf(1.0 / 6.0)).min(0.1 / wave)
}

/// Protects the closed-form twist against the docs/model.md §5 ODE across the §9 box (k = 1..8, q l
/// up to 64): `GJ theta'' − EI kappa² theta + (EI + GJ) kappa phi_w''` from finite differences
/// of eval's value at ≥ 50 points, small against the largest of the three terms.
#[test]
fn twist_satisfies_its_ode_across_the_box() {
    let mut worst: f64 = 0.0;
    let mut worst_analytic: f64 = 0.0;
    let mut ql_range = (f64::INFINITY, 0.0f64);
    for inputs in box_cables(60, 0x7715) {
        let l = inputs.span;
        for k in 1..=8u32 {
            let twist = ClosedFormTwist::new(k, &inputs).unwrap();
            let ql = twist.q() * l;
            ql_range = (ql_range.0.min(ql), ql_range.1.max(ql));
            let h = second_difference_step(&twist, k, &inputs);
            let value = |s: f64| twist.eval(s)[0];
            let points = interior_points(l, 2.0 * h, twist.q(), 60);
            let mut scale: f64 = 0.0;
            let mut residual: f64 = 0.0;
            let mut analytic: f64 = 0.0;
            for &s in &points {
                let [th, _, th2_exact] = twist.eval(s);
                analytic = analytic.max(
                    (inputs.gj * th2_exact - inputs.ei * inputs.kappa.powi(2) * th
                        + (inputs.ei + inputs.gj) * inputs.kappa * phi_w(k, &inputs, s)[2])
                        .abs(),
                );
                let th2 = second_derivative(&value, s, h);
                let terms = [
                    inputs.gj * th2,
                    -inputs.ei * inputs.kappa.powi(2) * value(s),
                    (inputs.ei + inputs.gj) * inputs.kappa * phi_w(k, &inputs, s)[2],
                ];
                scale = terms.iter().fold(scale, |m, t| m.max(t.abs()));
                residual = residual.max(terms.iter().sum::<f64>().abs());
            }
            let relative = residual / scale;
            worst = worst.max(relative);
            worst_analytic = worst_analytic.max(analytic / scale);
            assert!(
                analytic < 1e-12 * scale,
                "k = {k}, q l = {ql:.3e}: analytic residual {analytic:e}"
            );
            assert!(
                relative < 1e-6,
                "k = {k}, q l = {ql:.3e}, l = {l:.1}: ODE residual {relative:e}"
            );
        }
    }
    println!(
        "twist ODE: worst relative residual {worst:.3e} (finite differences), \
         {worst_analytic:.3e} (eval's theta''), q l in [{:.2e}, {:.2}]",
        ql_range.0, ql_range.1
    );
    assert!(ql_range.1 > 63.9 && ql_range.0 < 5e-4);
}

/// `count` points in `[margin, l − margin]`: uniform, plus points graded into the boundary
/// layers of width `1/q` at both ends.
fn interior_points(l: f64, margin: f64, q: f64, count: usize) -> Vec<f64> {
    let mut points: Vec<f64> = (0..count)
        .map(|i| margin + (l - 2.0 * margin) * i as f64 / (count - 1) as f64)
        .collect();
    let layer = (1.0 / q).min(0.5 * l);
    for i in 0..10 {
        let d = margin + layer * (i as f64 / 10.0).powi(2);
        points.push(d);
        points.push(l - d);
    }
    points
}

/// Protects the twist's boundary conditions `theta' + kappa phi_w' = 0` at s = 0 and l, from
/// one-sided finite differences of eval's value, across the §9 box; also eval's own derivative.
#[test]
fn twist_satisfies_its_boundary_conditions_across_the_box() {
    let mut worst: f64 = 0.0;
    for inputs in box_cables(60, 0xbc) {
        let l = inputs.span;
        for k in 1..=8u32 {
            let twist = ClosedFormTwist::new(k, &inputs).unwrap();
            let (peak, wave) = twist_scales(&twist, k, &inputs);
            // Balance truncation h⁴ M5 / 5 against round-off ~ 10 eps max|theta| / h.
            let m5 = derivative_bound(&twist, k, &inputs, 5);
            let h = ((f64::EPSILON * peak * 50.0 / m5).powf(0.2)).min(0.1 / wave);
            let value = |s: f64| twist.eval(s)[0];
            for (s, dir) in [(0.0, 1.0), (l, -1.0)] {
                let slope = one_sided_derivative(&value, s, h, dir);
                let forcing = inputs.kappa * phi_w(k, &inputs, s)[1];
                // θ' = P φ_w' + (boundary terms): its largest part is |P φ_w'|.
                let largest_part = (twist.p() * phi_w(k, &inputs, s)[1]).abs();
                let scale = slope.abs().max(forcing.abs()).max(largest_part);
                let relative = (slope + forcing).abs() / scale;
                worst = worst.max(relative);
                assert!(
                    relative < 1e-6,
                    "k = {k}, s = {s}: BC residual {relative:e}"
                );
                let analytic = twist.eval(s)[1] + forcing;
                assert!(
                    analytic.abs() < 1e-12 * scale,
                    "k = {k}, s = {s}: analytic BC {analytic:e}"
                );
            }
        }
    }
    println!("twist BCs: worst relative residual {worst:.3e}");
}

/// Protects eval's analytic theta', theta'' (used by assemblers): they match Richardson
/// central differences of the value across the box.
#[test]
fn twist_derivatives_match_finite_differences() {
    for inputs in box_cables(20, 0xd1) {
        let l = inputs.span;
        for k in 1..=8u32 {
            let twist = ClosedFormTwist::new(k, &inputs).unwrap();
            let h = second_difference_step(&twist, k, &inputs);
            let (m1, m2) = (
                derivative_bound(&twist, k, &inputs, 1),
                derivative_bound(&twist, k, &inputs, 2),
            );
            let value = |s: f64| twist.eval(s)[0];
            let points = interior_points(l, 2.0 * h, twist.q(), 30);
            let (mut scale1, mut scale2, mut err1, mut err2) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
            for &s in &points {
                let [_, d1, d2] = twist.eval(s);
                scale1 = scale1.max(d1.abs()).max(m1);
                scale2 = scale2.max(d2.abs()).max(m2);
                err1 = err1.max((d1 - first_derivative(&value, s, h)).abs());
                err2 = err2.max((d2 - second_derivative(&value, s, h)).abs());
            }
            assert!(
                err1 < 1e-7 * scale1 && err2 < 1e-6 * scale2,
                "k = {k}: {err1:e}, {err2:e}"
            );
        }
    }
}

/// docs/model.md §5's cosh/sinh form, fine where `q l` is small.
fn cosh_sinh_twist(k: u32, inputs: &KernelInputs, s: f64) -> f64 {
    let l = inputs.span;
    let a = f64::from(k) * PI / l;
    let r = inputs.ei / inputs.gj;
    let kappa = inputs.kappa;
    let q = kappa * r.sqrt();
    let p = -(1.0 + r) * kappa * a * a / (a * a + q * q);
    let b = -a * (p + kappa) / q;
    let sign = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
    let big_a = a * (p + kappa) * ((q * l).cosh() - sign) / (q * (q * l).sinh());
    p * (a * s).sin() + big_a * (q * s).cosh() + b * (q * s).sinh()
}

/// Protects the algebra of the stable form (G, C1, C2): it equals the cosh/sinh form of docs/model.md §5 to
/// 1e-10 of max|theta| where that form does not cancel (q l ≤ 4).
#[test]
fn stable_form_equals_cosh_sinh_form() {
    let mut compared = 0;
    for inputs in box_cables(80, 0xc05) {
        let l = inputs.span;
        for k in 1..=8u32 {
            let twist = ClosedFormTwist::new(k, &inputs).unwrap();
            if twist.q() * l > 4.0 || twist.q() * l < 1e-2 {
                continue;
            }
            let (peak, _) = twist_scales(&twist, k, &inputs);
            for i in 0..=50 {
                let s = l * i as f64 / 50.0;
                let diff = twist.eval(s)[0] - cosh_sinh_twist(k, &inputs, s);
                assert!(
                    diff.abs() < 1e-10 * peak,
                    "k = {k}, s = {s}: {diff:e} of {peak:e}"
                );
            }
            compared += 1;
        }
    }
    assert!(compared > 50, "only {compared} functions compared");
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for j in 2..=n {
                    let jf = j as f64;
                    (p0, p1) = (p1, ((2.0 * jf - 1.0) * x * p1 - (jf - 1.0) * p0) / jf);
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let step = p1 / dp;
                x -= step;
                if step.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// ∫_0^l f ds by composite 8-point Gauss–Legendre on `panels` panels.
fn integrate(f: impl Fn(f64) -> f64, l: f64, panels: usize) -> f64 {
    let rule = gauss_legendre(8);
    let h = l / panels as f64;
    (0..panels)
        .map(|p| {
            let mid = (p as f64 + 0.5) * h;
            rule.iter()
                .map(|&(x, w)| w * f(mid + 0.5 * h * x))
                .sum::<f64>()
                * 0.5
                * h
        })
        .sum()
}

/// Protects docs/model.md §5's exact mean: integrating the ODE over the span gives
/// ∫_0^l theta ds = [phi_w']_0^l / kappa, i.e. the mean [phi_w']_0^l / (kappa l); checked by
/// quadrature across the box to 1e-10 of ∫|theta|.
#[test]
fn twist_has_the_exact_mean() {
    let mut worst: f64 = 0.0;
    for inputs in box_cables(40, 0x3ea) {
        let l = inputs.span;
        for k in 1..=8u32 {
            let twist = ClosedFormTwist::new(k, &inputs).unwrap();
            let integral = integrate(|s| twist.eval(s)[0], l, 400);
            let size = integrate(|s| twist.eval(s)[0].abs(), l, 400);
            let jump = phi_w(k, &inputs, l)[1] - phi_w(k, &inputs, 0.0)[1];
            let exact = jump / inputs.kappa;
            let relative = (integral - exact).abs() / size;
            worst = worst.max(relative);
            assert!(
                relative < 1e-10,
                "k = {k}: ∫theta = {integral:e}, exact {exact:e}"
            );
        }
    }
    println!("twist mean: worst relative error {worst:.3e} (∫theta ds = [phi_w']/kappa)");
}

/// Protects Appendix A's orders: at sags a factor 2 apart (small q l), max|theta|/max|w|
/// doubles when the sag halves for odd k (O(1/delta)) and halves for even k (O(delta)).
#[test]
fn twist_scales_with_sag_as_appendix_a() {
    for (d_big, d_small) in [(2.0, 1.0), (6.18, 3.09)] {
        let big = cable_inputs(267.0, d_big, 29.7e6, 2100.0, 159.0, 1.8);
        let small = cable_inputs(267.0, d_small, 29.7e6, 2100.0, 159.0, 1.8);
        for k in 1..=4u32 {
            let ratio = |inputs: &KernelInputs| {
                let twist = ClosedFormTwist::new(k, inputs).unwrap();
                twist_scales(&twist, k, inputs).0 // max|w| = 1
            };
            let growth = ratio(&small) / ratio(&big);
            let exponent = growth.log2();
            println!(
                "d0 {d_big} → {d_small}, k = {k}: theta/w grows by {growth:.4} (exponent {exponent:.4})"
            );
            let expected = if k % 2 == 1 { 1.0 } else { -1.0 };
            assert!(
                (exponent - expected).abs() < 0.1,
                "k = {k}: exponent {exponent}"
            );
        }
    }
}

/// Protects the kappa = 0 behaviour: the symmetric twist is refused (infinite), the
/// antisymmetric one is its finite limit 0; negative or NaN kappa and k = 0 are refused.
#[test]
fn twist_at_zero_and_bad_curvature() {
    let mut inputs = sample_cable(1.8);
    inputs.kappa = 0.0;
    for k in [1, 3, 7] {
        let err = ClosedFormTwist::new(k, &inputs).unwrap_err();
        assert!(err.to_string().contains("kappa"), "{err}");
    }
    for k in [2, 4, 8] {
        let twist = ClosedFormTwist::new(k, &inputs).unwrap();
        for s in [0.0, 50.0, 133.5, 267.0] {
            assert_eq!(twist.eval(s).map(f64::abs), [0.0; 3]);
        }
    }
    // Tiny positive kappa: finite, and the symmetric twist follows its mean −2a/(kappa l).
    inputs.kappa = 1e-12;
    let twist = ClosedFormTwist::new(1, &inputs).unwrap();
    let mean = -2.0 * PI / inputs.span / (inputs.kappa * inputs.span);
    let mid = twist.eval(133.5)[0];
    assert!(
        mid.is_finite() && ((mid - mean) / mean).abs() < 1e-6,
        "{mid:e} vs {mean:e}"
    );
    for bad in [-1e-4, f64::NAN] {
        inputs.kappa = bad;
        assert!(ClosedFormTwist::new(2, &inputs).is_err());
    }
    assert!(ClosedFormTwist::new(0, &sample_cable(1.8)).is_err());
}

/// Protects large q l: at q l = 64 (and far beyond, 1e4) the twist is finite everywhere and
/// the coefficient C2 has the parity-given sign.
#[test]
fn twist_is_finite_for_very_large_q_l() {
    let mut inputs = cable_inputs(50.0, 4.0, 1e9, 1e5, 10.0, 5.0);
    for scale in [1.0, 150.0] {
        inputs.ei = 1e5 * scale * scale;
        for k in 1..=8u32 {
            let twist = ClosedFormTwist::new(k, &inputs).unwrap();
            assert_eq!(
                twist.c2(),
                if k % 2 == 1 { twist.c1() } else { -twist.c1() }
            );
            for i in 0..=100 {
                let s = inputs.span * i as f64 / 100.0;
                assert!(
                    twist.eval(s).iter().all(|v| v.is_finite()),
                    "k = {k}, q l = {}",
                    twist.q() * 50.0
                );
            }
        }
    }
}

// ------------------------------------------------------------------------------------------
// Trial sets and kernel inputs
// ------------------------------------------------------------------------------------------

/// Protects "first m, first n" of docs/model.md §5: below the cross-over sym1 comes first, above it
/// anti1, at it (a tie) sym1; out-of-plane w1..wn.
#[test]
fn first_by_frequency_interleaves_sym_and_anti() {
    use InPlane::{Anti, Sym};
    let below = TrialSet::first_by_frequency(4, 3, 36.0).unwrap();
    assert_eq!(below.in_plane, vec![Sym(1), Anti(1), Sym(2), Anti(2)]);
    assert_eq!(below.out_of_plane, vec![1, 2, 3]);
    let above = TrialSet::first_by_frequency(3, 1, SAMPLE_LAMBDA2).unwrap();
    assert_eq!(above.in_plane, vec![Anti(1), Sym(1), Sym(2)]);
    let tie = TrialSet::first_by_frequency(2, 1, 4.0 * PI * PI).unwrap();
    assert_eq!(irvine_root(1, 4.0 * PI * PI, None).unwrap(), 2.0 * PI);
    assert_eq!(tie.in_plane, vec![Sym(1), Anti(1)]);
    // Far above: sym_j (→ tan x = x) sits above anti_j for every j.
    let stiff = TrialSet::first_by_frequency(8, 8, 1e5).unwrap();
    assert_eq!(
        stiff.in_plane,
        vec![
            Anti(1),
            Sym(1),
            Anti(2),
            Sym(2),
            Anti(3),
            Sym(3),
            Anti(4),
            Sym(4)
        ]
    );
    assert_eq!(
        stiff.to_string(),
        "{anti1, sym1, anti2, sym2, anti3, sym3, anti4, sym4; w1, w2, w3, w4, w5, w6, w7, w8}"
    );
    for (m, n) in [(0, 1), (1, 0), (9, 1), (1, 9)] {
        assert!(matches!(
            TrialSet::first_by_frequency(m, n, 36.0),
            Err(TrialError::SetSize { .. })
        ));
    }
}

/// A case with the sample cable and the CS1-like section.
fn sample_case() -> Case {
    Case::sample(Section::cs1_like(), 1.8, 6.18)
}

/// The no-wind reference state of the sample cable (docs/model.md §3), written out for the test.
fn no_wind_state(case: &Case) -> ReferenceState {
    let c = &case.cable;
    let load = c.mass * G;
    let tension = load * c.span * c.span / (8.0 * c.sag);
    let kappa = load / tension;
    ReferenceState {
        wind: 0.0,
        phi: 0.0,
        load,
        tension,
        kappa,
        sag: c.sag,
        delta: 8.0 * c.sag / c.span,
        tau: tension / c.ea,
        lambda2: c.ea * (kappa * c.span).powi(2) / tension,
        warnings: vec![],
    }
}

/// Protects kernel_inputs: every field from the case, state and coefficients, roots for the
/// state's lambda² (sample cable: b_1 = 6.310469562416513).
#[test]
fn kernel_inputs_fill_every_field() {
    let case = sample_case();
    let state = no_wind_state(&case);
    let aero = AeroCoefficients {
        c2th: 1.0,
        c2v: 2.0,
        c2w: 3.0,
        c3th: 4.0,
        c3v: 5.0,
        c3w: 6.0,
    };
    let k = kernel_inputs(&case, &state, &aero, Roots::all()).unwrap();
    assert_eq!(
        (k.span, k.mass, k.ea, k.ei, k.gj, k.damping),
        (267.0, 1.8, 29.7e6, 2100.0, 159.0, 0.0044)
    );
    assert_eq!(
        (k.tension, k.kappa, k.aero),
        (state.tension, state.kappa, aero)
    );
    assert_eq!(k.sym_roots, irvine_roots(state.lambda2).unwrap());
    assert!((state.lambda2 - SAMPLE_LAMBDA2).abs() < 1e-12 * SAMPLE_LAMBDA2);
    assert!((k.sym_roots[0] - 6.310469562416513).abs() < 1e-13);
}

/// Protects kernel_inputs' errors: a non-finite tension, curvature, lambda² or coefficient,
/// each named in its message.
#[test]
fn kernel_inputs_reject_non_finite_values() {
    let case = sample_case();
    let aero = AeroCoefficients::default();
    let mut state = no_wind_state(&case);
    state.tension = f64::NAN;
    let err = kernel_inputs(&case, &state, &aero, Roots::all()).unwrap_err();
    assert!(err.to_string().contains("tension"), "{err}");
    let mut state = no_wind_state(&case);
    state.kappa = f64::INFINITY;
    assert!(
        kernel_inputs(&case, &state, &aero, Roots::all())
            .unwrap_err()
            .to_string()
            .contains("kappa")
    );
    let mut state = no_wind_state(&case);
    state.lambda2 = f64::NAN;
    assert!(
        kernel_inputs(&case, &state, &aero, Roots::all())
            .unwrap_err()
            .to_string()
            .contains("lambda²")
    );
    let state = no_wind_state(&case);
    let bad = AeroCoefficients {
        c3w: f64::NAN,
        ..aero
    };
    assert!(
        kernel_inputs(&case, &state, &bad, Roots::all())
            .unwrap_err()
            .to_string()
            .contains("c3w")
    );
    let mut bad_case = sample_case();
    bad_case.cable.mass = -1.0;
    assert!(
        kernel_inputs(&bad_case, &state, &aero, Roots::all())
            .unwrap_err()
            .to_string()
            .contains("kernel input mass")
    );
}
