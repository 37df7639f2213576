//! The reference assembler against closed forms written out here (no code shared with it),
//! its exact zeros, its two `K_ww` forms, its convergence, docs/model.md §5's frequencies, and errors.

use gallop_kernels::{AeroCoefficients, KernelInputs};
use gallop_model::assembler::{AssembleError, Assembler, Matrices};
use gallop_model::trial::{InPlane, TrialSet};
use gallop_reference::ReferenceAssembler;
use std::f64::consts::PI;

const L: f64 = 267.0;
const MASS: f64 = 1.8;
const T: f64 = 25461.59308252427;
const KAPPA: f64 = 0.0006935151285612088;
const EA: f64 = 29.7e6;
const LAMBDA2: f64 = 39.994960998497234;
const B1: f64 = 6.310469562416513;

/// The j-th Irvine root `b = 2x`, `sin x − cos x (x − 4x³/λ²) = 0`, x in ((2j−1)π/2, (2j+1)π/2), by bisection.
fn irvine_root(j: u32) -> f64 {
    let g = |x: f64| x.sin() - x.cos() * (x - 4.0 * x.powi(3) / LAMBDA2);
    let (mut lo, mut hi) = (
        f64::from(2 * j - 1) * PI / 2.0,
        f64::from(2 * j + 1) * PI / 2.0,
    );
    let glo = g(lo);
    assert!(glo * g(hi) < 0.0, "root {j} not bracketed");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (g(mid) > 0.0) == (glo > 0.0) {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo + hi
}

/// The sample cable of the paper at U = 0 (aero coefficients all 0).
fn sample_cable() -> KernelInputs {
    let mut roots = [0.0; 8];
    for (j, r) in roots.iter_mut().enumerate() {
        *r = irvine_root(j as u32 + 1);
    }
    KernelInputs {
        span: L,
        mass: MASS,
        tension: T,
        ea: EA,
        ei: 2100.0,
        gj: 159.0,
        kappa: KAPPA,
        damping: 0.0044,
        aero: AeroCoefficients::default(),
        sym_roots: roots,
    }
}

/// The sample cable with every aerodynamic coefficient nonzero (values of the order of CS2's).
fn windy_cable() -> KernelInputs {
    let mut inp = sample_cable();
    inp.aero = AeroCoefficients {
        c2th: 0.83,
        c2v: -0.021,
        c2w: 0.0137,
        c3th: -0.41,
        c3v: 0.0093,
        c3w: -0.052,
    };
    inp
}

fn set(in_plane: &[InPlane], out: &[u32]) -> TrialSet {
    TrialSet {
        in_plane: in_plane.to_vec(),
        out_of_plane: out.to_vec(),
    }
}

/// {sym1, anti1, sym2, anti2; w1, w2, w3, w4}: both parities in both planes.
fn mixed_set() -> TrialSet {
    use InPlane::{Anti, Sym};
    set(&[Sym(1), Anti(1), Sym(2), Anti(2)], &[1, 2, 3, 4])
}

fn assemble(trial: TrialSet, inp: &KernelInputs) -> Matrices {
    ReferenceAssembler::new(trial)
        .assemble(inp)
        .expect("assembles")
}

fn largest(m: &nalgebra::DMatrix<f64>) -> f64 {
    m.iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

// Protects the given root: the test's bisection reproduces b_1 of the brief.
#[test]
fn irvine_root_matches_the_brief() {
    assert!((irvine_root(1) - B1).abs() < 4e-15, "{}", irvine_root(1));
}

// Protects M_ww, K_ww against m l/2 and T (k pi/l)² l/2, and sine orthogonality to 1e-15.
#[test]
fn out_of_plane_blocks_match_closed_forms() {
    let inp = sample_cable();
    let outs: Vec<u32> = (1..=8).collect();
    let mats = assemble(set(&[InPlane::Sym(1)], &outs), &inp);
    let (mut worst_diag, mut worst_off) = (0.0_f64, 0.0_f64);
    for (r, &i) in outs.iter().enumerate() {
        for (c, &k) in outs.iter().enumerate() {
            let (m, kk) = (mats.m[(1 + r, 1 + c)], mats.k[(1 + r, 1 + c)]);
            if i == k {
                let a = f64::from(k) * PI / L;
                worst_diag = worst_diag.max(((m - MASS * L / 2.0) / (MASS * L / 2.0)).abs());
                let k_exact = T * a * a * L / 2.0;
                worst_diag = worst_diag.max(((kk - k_exact) / k_exact).abs());
            } else {
                worst_off = worst_off.max((m / (MASS * L / 2.0)).abs());
            }
        }
    }
    println!("M_ww, K_ww diagonal worst {worst_diag:.2e}; M_ww off-diagonal worst {worst_off:.2e}");
    assert!(worst_diag < 1e-13, "{worst_diag:e}");
    assert!(worst_off < 1e-15, "{worst_off:e}");
}

/// `∫ sym_j²` and `∫ sym_j'²`, `∫ sym_j` by elementary antiderivatives (u = s/l − 1/2).
fn sym_closed_forms(b: f64) -> (f64, f64, f64) {
    let (s, c) = (0.5 * b).sin_cos();
    let square = L * (0.5 + b.sin() / (2.0 * b) - 4.0 * c * s / b + c * c);
    let slope_square = b * b / L * (0.5 - b.sin() / (2.0 * b));
    let integral = L * (2.0 * s / b - c);
    (square, slope_square, integral)
}

// Protects M_vv, K_vv of sym<j> (mass, T ∫phi'², in-plane stiffness (EA kappa²/l)(∫phi)²).
#[test]
fn symmetric_in_plane_entries_match_closed_forms() {
    let inp = sample_cable();
    use InPlane::Sym;
    let ins: Vec<InPlane> = (1..=8).map(Sym).collect();
    let trial = set(&ins, &[1]);
    let mats = assemble(trial.clone(), &inp);
    let mut stiffer = inp;
    stiffer.ea *= 3.0;
    let stiff = assemble(trial, &stiffer);
    let mut worst = 0.0_f64;
    for i in 0..8 {
        let (sq_i, slope_sq, int_i) = sym_closed_forms(inp.sym_roots[i]);
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        worst = worst.max(rel(mats.m[(i, i)], MASS * sq_i));
        let axial = EA * KAPPA * KAPPA / L;
        worst = worst.max(rel(mats.k[(i, i)], T * slope_sq + axial * int_i * int_i));
        // Off the diagonal K_ij ≈ 0 (Irvine orthogonality), so tripling EA adds exactly
        // 2 (EA kappa²/l) I_i I_j without cancellation (on the diagonal the difference of
        // two ~1e5 numbers would lose digits; the diagonal is checked in full above).
        for j in (0..8).filter(|&j| j != i) {
            let (_, _, int_j) = sym_closed_forms(inp.sym_roots[j]);
            let extra = stiff.k[(i, j)] - mats.k[(i, j)];
            worst = worst.max(rel(extra, 2.0 * axial * int_i * int_j));
        }
    }
    println!("sym<j> closed forms: worst relative {worst:.2e}");
    assert!(worst < 1e-12, "{worst:e}");
}

// Protects docs/model.md §6's exact zeros: different parities (and the structural blocks) are == 0.0.
#[test]
fn parity_zeros_are_exact() {
    let trial = mixed_set();
    let mats = assemble(trial, &windy_cable());
    // Parity in matrix order: sym1 E, anti1 O, sym2 E, anti2 O; w1 E, w2 O, w3 E, w4 O.
    let even = [true, false, true, false, true, false, true, false];
    let mut zeros = 0;
    for i in 0..8 {
        for j in 0..8 {
            let cross_plane = (i < 4) != (j < 4);
            for (name, mat) in [
                ("M", &mats.m),
                ("C", &mats.c),
                ("K", &mats.k),
                ("H", &mats.h),
            ] {
                let structural = match name {
                    "M" | "K" => cross_plane,
                    "H" => j < 4,
                    _ => false,
                };
                if even[i] != even[j] || structural {
                    assert!(mat[(i, j)] == 0.0, "{name}[{i},{j}] = {:e}", mat[(i, j)]);
                    zeros += 1;
                } else if !structural && i == j {
                    assert!(
                        name == "H" && i < 4 || mat[(i, j)] != 0.0,
                        "{name}[{i},{i}] is 0"
                    );
                }
            }
        }
    }
    assert!(zeros > 100, "{zeros}");
}

// Protects K_ww: T ∫phi'phi' and −T ∫phi phi'' agree to 1e-12 of the largest entry.
#[test]
fn both_stiffness_forms_agree() {
    let inp = sample_cable();
    let outs: Vec<u32> = (1..=8).collect();
    let asm = ReferenceAssembler::new(set(&[InPlane::Sym(1)], &outs));
    let k = asm.assemble(&inp).expect("assembles").k;
    let second = asm
        .stiffness_ww_second_derivative_form(&inp)
        .expect("assembles");
    let scale = largest(&second);
    let worst = (0..8)
        .flat_map(|r| (0..8).map(move |c| (r, c)))
        .map(|(r, c)| (k[(1 + r, 1 + c)] - second[(r, c)]).abs() / scale)
        .fold(0.0_f64, f64::max);
    println!("K_ww forms: worst difference {worst:.2e} of the largest entry");
    assert!(worst < 1e-12, "{worst:e}");
}

// Protects quadrature convergence: a 100× tighter tolerance moves no entry by 1e-12 of its matrix's largest.
#[test]
fn tightening_the_tolerance_changes_nothing() {
    let inp = windy_cable();
    let loose = ReferenceAssembler::with_tolerance(mixed_set(), 1e-13)
        .assemble(&inp)
        .expect("loose");
    let tight = ReferenceAssembler::with_tolerance(mixed_set(), 1e-15)
        .assemble(&inp)
        .expect("tight");
    let mut worst = 0.0_f64;
    for (a, b) in [
        (&loose.m, &tight.m),
        (&loose.c, &tight.c),
        (&loose.k, &tight.k),
        (&loose.h, &tight.h),
    ] {
        let scale = largest(b);
        worst = worst.max(largest(&(a - b)) / scale);
    }
    println!("tolerance 1e-13 vs 1e-15: worst change {worst:.2e} of the largest entry");
    assert!(worst < 1e-12, "{worst:e}");
}

// Protects docs/model.md §5–6 at U = 0: K_ii/M_ii = omega_i² and C_ii = 2 xi M_ii omega_i, every family.
#[test]
fn diagonal_quotients_are_the_trial_frequencies() {
    use InPlane::{Anti, Sym};
    let inp = sample_cable();
    let ins: Vec<InPlane> = (1..=4).flat_map(|j| [Sym(j), Anti(j)]).collect();
    let outs: Vec<u32> = (1..=8).collect();
    let mats = assemble(set(&ins, &outs), &inp);
    let c = (T / MASS).sqrt();
    let mut omegas: Vec<f64> = ins
        .iter()
        .map(|f| match *f {
            Sym(j) => inp.sym_roots[j as usize - 1] / L * c,
            Anti(j) => f64::from(2 * j) * PI / L * c,
        })
        .collect();
    omegas.extend(outs.iter().map(|&k| f64::from(k) * PI / L * c));
    let mut worst = 0.0_f64;
    for (i, w) in omegas.iter().enumerate() {
        let quotient = mats.k[(i, i)] / mats.m[(i, i)];
        worst = worst.max(((quotient - w * w) / (w * w)).abs());
        let damping = 2.0 * inp.damping * mats.m[(i, i)] * w;
        worst = worst.max(((mats.c[(i, i)] - damping) / damping).abs());
    }
    println!("K_ii/M_ii vs omega_i²: worst relative {worst:.2e}");
    assert!(worst < 1e-12, "{worst:e}");
}

fn is_bad_input(r: Result<Matrices, AssembleError>, field: &str) -> bool {
    matches!(r, Err(AssembleError::BadInput(e)) if e.field == format!("kernel input {field}"))
}

// Protects input validation: NaN anywhere, non-positive tension, damping ≥ 1 → BadInput naming the field.
#[test]
fn bad_inputs_are_errors() {
    let asm = ReferenceAssembler::new(mixed_set());
    let base = windy_cable();
    type Setter = fn(&mut KernelInputs, f64);
    let fields: [(&str, Setter); 15] = [
        ("span", |i, v| i.span = v),
        ("mass", |i, v| i.mass = v),
        ("tension", |i, v| i.tension = v),
        ("ea", |i, v| i.ea = v),
        ("ei", |i, v| i.ei = v),
        ("gj", |i, v| i.gj = v),
        ("kappa", |i, v| i.kappa = v),
        ("damping", |i, v| i.damping = v),
        ("aero.c2th", |i, v| i.aero.c2th = v),
        ("aero.c2v", |i, v| i.aero.c2v = v),
        ("aero.c2w", |i, v| i.aero.c2w = v),
        ("aero.c3th", |i, v| i.aero.c3th = v),
        ("aero.c3v", |i, v| i.aero.c3v = v),
        ("aero.c3w", |i, v| i.aero.c3w = v),
        ("sym_roots[1]", |i, v| i.sym_roots[1] = v),
    ];
    for (field, put) in fields {
        let mut inp = base;
        put(&mut inp, f64::NAN);
        assert!(is_bad_input(asm.assemble(&inp), field), "NaN in {field}");
    }
    let mut inp = base;
    inp.tension = -1.0;
    assert!(is_bad_input(asm.assemble(&inp), "tension"));
    inp = base;
    inp.damping = 1.0;
    assert!(is_bad_input(asm.assemble(&inp), "damping"));
    inp = base;
    inp.sym_roots[7] = f64::NAN; // sym8 is not in the set: its root is not read
    assert!(asm.assemble(&inp).is_ok());
}

// Protects the supported range: indices > 8, index 0, m or n outside 1..=8, repeats → Unsupported.
#[test]
fn unsupported_sets_are_errors() {
    use InPlane::{Anti, Sym};
    let inp = sample_cable();
    let nine: Vec<u32> = (1..=9).collect();
    for trial in [
        set(&[Sym(9)], &[1]),
        set(&[Anti(1)], &[9]),
        set(&[Sym(0)], &[1]),
        set(&[Sym(1)], &[0]),
        set(&[], &[1]),
        set(&[Sym(1)], &nine),
        set(&[Sym(1), Sym(1)], &[1]),
    ] {
        let r = ReferenceAssembler::new(trial.clone()).assemble(&inp);
        assert!(
            matches!(r, Err(AssembleError::Unsupported { .. })),
            "{trial}: {r:?}"
        );
    }
    let r = ReferenceAssembler::with_tolerance(TrialSet::basic(), f64::NAN).assemble(&inp);
    assert!(matches!(r, Err(AssembleError::BadInput { .. })), "{r:?}");
}

/// `∫_0^l sin(a s) phi_th_k ds` from docs/model.md §5's closed-form twist, integrated by hand:
/// `P l/2 + 2 C1 a (1 − (−1)^k e^{−q l}) / (a² + q²)`.
fn twist_moment(k: u32, inp: &KernelInputs) -> f64 {
    let (l, kappa) = (inp.span, inp.kappa);
    let a = f64::from(k) * PI / l;
    let r = inp.ei / inp.gj;
    let q = kappa * r.sqrt();
    let den = a * a + q * q;
    let p = -(1.0 + r) * kappa * a * a / den;
    let g = a * r.sqrt() * (kappa * kappa - a * a) / den;
    let sign = if k % 2 == 1 { -1.0 } else { 1.0 };
    let c1 = if k % 2 == 1 {
        g / -(-q * l).exp_m1()
    } else {
        g / (1.0 + (-q * l).exp())
    };
    p * l / 2.0 + 2.0 * c1 * a * (1.0 - sign * (-q * l).exp()) / den
}

// Protects H_ww = −c3th ∫ phi_w phi_th against the closed-form twist, also with q l = 64 layers.
#[test]
fn circulatory_diagonal_matches_the_closed_form_twist() {
    let outs: Vec<u32> = (1..=8).collect();
    let trial = set(&[InPlane::Sym(1)], &outs);
    let mut thin = windy_cable();
    (thin.ei, thin.gj) = (1e5, 10.0);
    thin.kappa = 0.64 / thin.span; // q l = 100 kappa l = 64
    let mut worst = 0.0_f64;
    for inp in [windy_cable(), thin] {
        let h = assemble(trial.clone(), &inp).h;
        for (c, &k) in outs.iter().enumerate() {
            let exact = -inp.aero.c3th * twist_moment(k, &inp);
            worst = worst.max(((h[(1 + c, 1 + c)] - exact) / exact).abs());
        }
    }
    println!("H_ww diagonal vs closed-form twist: worst relative {worst:.2e}");
    assert!(worst < 1e-12, "{worst:e}");
}
