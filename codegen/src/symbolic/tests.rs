//! Unit tests of the symbolic engine against numeric evaluation and quadrature.

use super::*;
use std::collections::HashMap;

/// Numeric values of the parameter atoms, by name.
struct Env(HashMap<&'static str, f64>);

fn eval(atoms: &Atoms, env: &Env, p: &Poly) -> f64 {
    crate::numeric::eval(atoms, &|name, _| env.0[name], p)
}

/// `f(x)` numerically.
fn eval_quasi(atoms: &Atoms, env: &Env, h: f64, f: &Quasi, x: f64) -> f64 {
    f.0.iter()
        .map(|(k, c)| {
            let mut v = eval(atoms, env, c) * x.powi(k.p as i32);
            if let Some((anchor, r)) = &k.exp {
                let x0 = if *anchor == Anchor::Left { -h } else { h };
                v *= (eval(atoms, env, r) * (x - x0)).exp();
            }
            match &k.trig {
                Trig::One => v,
                Trig::Cos(w) => v * (eval(atoms, env, w) * x).cos(),
                Trig::Sin(w) => v * (eval(atoms, env, w) * x).sin(),
            }
        })
        .sum()
}

/// Composite 10-point Gauss–Legendre over [−h, h] with 400 panels.
fn quadrature(h: f64, f: impl Fn(f64) -> f64) -> f64 {
    const NODES: [(f64, f64); 5] = [
        (0.148_874_338_981_631_2, 0.295_524_224_714_752_87),
        (0.433_395_394_129_247_2, 0.269_266_719_309_996_35),
        (0.679_409_568_299_024_4, 0.219_086_362_515_982_04),
        (0.865_063_366_688_984_5, 0.149_451_349_150_580_6),
        (0.973_906_528_517_171_7, 0.066_671_344_308_688_14),
    ];
    let panels = 400;
    let width = 2.0 * h / panels as f64;
    let mut sum = 0.0;
    for i in 0..panels {
        let mid = -h + (i as f64 + 0.5) * width;
        for &(x, w) in &NODES {
            sum += 0.5 * width * w * (f(mid - 0.5 * width * x) + f(mid + 0.5 * width * x));
        }
    }
    sum
}

struct Setup {
    atoms: Atoms,
    env: Env,
    l: Poly,
    h: Poly,
    q: Poly,
    b: Poly,
}

fn setup() -> Setup {
    let mut atoms = Atoms::new();
    let param = |atoms: &mut Atoms, name: &str| {
        Poly::atom(atoms.intern(Atom::Param {
            name: name.into(),
            source: name.into(),
            positive: true,
        }))
    };
    let l = param(&mut atoms, "l");
    let q = param(&mut atoms, "q");
    let b = param(&mut atoms, "b");
    let h = l.scale(Rational::new(1, 2));
    let env = Env(HashMap::from([("l", 267.0), ("q", 0.011), ("b", 6.31)]));
    Setup {
        atoms,
        env,
        l,
        h,
        q,
        b,
    }
}

/// `cos(w x)` as a quasi-polynomial.
fn cos_of(w: &Poly) -> Quasi {
    Quasi::zero().plus_term(
        TermKey {
            trig: Trig::Cos(w.clone()),
            ..TermKey::one()
        },
        Poly::int(1),
    )
}

fn sin_of(w: &Poly) -> Quasi {
    Quasi::zero().plus_term(
        TermKey {
            trig: Trig::Sin(w.clone()),
            ..TermKey::one()
        },
        Poly::int(1),
    )
}

/// `e^{r (x − x0)}`.
fn exp_of(anchor: Anchor, r: &Poly) -> Quasi {
    Quasi::zero().plus_term(
        TermKey {
            exp: Some((anchor, r.clone())),
            ..TermKey::one()
        },
        Poly::int(1),
    )
}

fn check_integral(s: &mut Setup, f: &Quasi, what: &str) {
    let exact = integrate_span(&mut s.atoms, &s.h, f).expect("integrable");
    let value = eval(&s.atoms, &s.env, &exact);
    let h = eval(&s.atoms, &s.env, &s.h);
    let numeric = quadrature(h, |x| eval_quasi(&s.atoms, &s.env, h, f, x));
    let size = quadrature(h, |x| eval_quasi(&s.atoms, &s.env, h, f, x).abs());
    assert!(
        (value - numeric).abs() <= 1e-12 * size,
        "{what}: closed form {value:e}, quadrature {numeric:e}"
    );
}

// Protects the closed forms of every term kind (polynomial, cos, sin, anchored exponentials,
// their products and derivatives) against numeric quadrature.
#[test]
fn integrals_of_each_term_kind_match_quadrature() {
    let mut s = setup();
    let pi = Poly::atom(s.atoms.pi());
    let inv_l = s.atoms.pow(&s.l, -1).unwrap();
    let beta = s.atoms.mul(&s.b, &inv_l);
    let three_pi_l = s.atoms.mul(&pi, &inv_l).scale(Rational::from_integer(3));
    let minus_q = s.q.neg();
    let x = Quasi::x();
    let cases: Vec<(&str, Quasi)> = vec![
        ("x^2", x.mul(&mut s.atoms, &s.h, &x).unwrap()),
        ("cos(beta x)", cos_of(&beta)),
        (
            "x sin(beta x)",
            x.mul(&mut s.atoms, &s.h, &sin_of(&beta)).unwrap(),
        ),
        ("cos(3 pi x / l)", cos_of(&three_pi_l)),
        ("e^{-q(x+h)}", exp_of(Anchor::Left, &minus_q)),
        ("e^{q(x-h)}", exp_of(Anchor::Right, &s.q)),
        (
            "x e^{-q(x+h)} cos(beta x)",
            x.mul(&mut s.atoms, &s.h, &exp_of(Anchor::Left, &minus_q))
                .unwrap()
                .mul(&mut s.atoms, &s.h, &cos_of(&beta))
                .unwrap(),
        ),
        (
            "e^{q(x-h)} sin(3 pi x/l)",
            exp_of(Anchor::Right, &s.q)
                .mul(&mut s.atoms, &s.h, &sin_of(&three_pi_l))
                .unwrap(),
        ),
        (
            "cos(beta x) sin(3 pi x / l) e^{-q(x+h)} e^{q(x-h)}",
            cos_of(&beta)
                .mul(&mut s.atoms, &s.h, &sin_of(&three_pi_l))
                .unwrap()
                .mul(&mut s.atoms, &s.h, &exp_of(Anchor::Left, &minus_q))
                .unwrap()
                .mul(&mut s.atoms, &s.h, &exp_of(Anchor::Right, &s.q))
                .unwrap(),
        ),
        ("(d/dx cos(beta x) e^{-q(x+h)})^2", {
            let f = cos_of(&beta)
                .mul(&mut s.atoms, &s.h, &exp_of(Anchor::Left, &minus_q))
                .unwrap()
                .derivative(&mut s.atoms);
            f.mul(&mut s.atoms, &s.h, &f).unwrap()
        }),
    ];
    for (what, f) in &cases {
        check_integral(&mut s, f, what);
    }
}

// Protects sin(n pi) = 0 exactly: sine–sine integrals of different index vanish
// symbolically, and equal index gives exactly l/2.
#[test]
fn sine_orthogonality_is_exact() {
    let mut s = setup();
    let pi = Poly::atom(s.atoms.pi());
    let inv_l = s.atoms.pow(&s.l, -1).unwrap();
    let pi_l = s.atoms.mul(&pi, &inv_l);
    // sin(k pi s / l) in x: sin(k pi x/l + k pi/2)
    let w = |s: &mut Setup, k: i128| {
        let w = pi_l.scale(Rational::from_integer(k));
        let (c, sn) = s.atoms.cos_sin(&pi.scale(Rational::new(k, 2)));
        sin_of(&w)
            .scale(&mut s.atoms, &c)
            .add(&cos_of(&w).scale(&mut s.atoms, &sn))
    };
    for i in 1..=4 {
        for k in 1..=4 {
            let (a, b) = (w(&mut s, i), w(&mut s, k));
            let prod = a.mul(&mut s.atoms, &s.h, &b).unwrap();
            let integral = integrate_span(&mut s.atoms, &s.h, &prod).unwrap();
            if i == k {
                assert_eq!(integral, s.h, "∫ w{i}² should be exactly l/2");
            } else {
                assert!(
                    integral.is_zero(),
                    "∫ w{i} w{k} = {}",
                    s.atoms.show(&integral)
                );
            }
        }
    }
}

// Protects the symbolic zero frequency: cos(beta x)² has a constant part decided exactly,
// with no sinc(0) call left for it.
#[test]
fn same_frequency_product_takes_the_polynomial_branch() {
    let mut s = setup();
    let inv_l = s.atoms.pow(&s.l, -1).unwrap();
    let beta = s.atoms.mul(&s.b, &inv_l);
    let c = cos_of(&beta);
    let sq = c.mul(&mut s.atoms, &s.h, &c).unwrap();
    assert_eq!(
        sq.0.len(),
        2,
        "1/2 + cos(2 beta x)/2: {}",
        sq.show(&s.atoms)
    );
    assert_eq!(
        sq.0.get(&TermKey::one()),
        Some(&Poly::constant(Rational::new(1, 2)))
    );
}

// Protects parity: an exponential pair with opposite signs (odd) integrates to exactly zero
// against an even function.
#[test]
fn mirrored_exponentials_cancel_exactly() {
    let mut s = setup();
    let inv_l = s.atoms.pow(&s.l, -1).unwrap();
    let beta = s.atoms.mul(&s.b, &inv_l);
    let odd = exp_of(Anchor::Left, &s.q.neg()).add(&exp_of(Anchor::Right, &s.q).neg());
    assert_eq!(
        odd.mirror(),
        odd.neg(),
        "e^{{-q(x+h)}} - e^{{q(x-h)}} is odd"
    );
    let prod = odd.mul(&mut s.atoms, &s.h, &cos_of(&beta)).unwrap();
    assert!(integrate_span(&mut s.atoms, &s.h, &prod).unwrap().is_zero());
}

// Protects the product rule of the derivative against a numeric central difference.
#[test]
fn derivative_matches_central_difference() {
    let mut s = setup();
    let inv_l = s.atoms.pow(&s.l, -1).unwrap();
    let beta = s.atoms.mul(&s.b, &inv_l);
    let f = Quasi::x()
        .mul(&mut s.atoms, &s.h, &cos_of(&beta))
        .unwrap()
        .mul(&mut s.atoms, &s.h, &exp_of(Anchor::Left, &s.q.neg()))
        .unwrap();
    let df = f.derivative(&mut s.atoms);
    let h = 133.5;
    for x in [-100.0, -3.0, 0.0, 50.0, 120.0] {
        let step = 1e-4;
        let fd = (eval_quasi(&s.atoms, &s.env, h, &f, x + step)
            - eval_quasi(&s.atoms, &s.env, h, &f, x - step))
            / (2.0 * step);
        let exact = eval_quasi(&s.atoms, &s.env, h, &df, x);
        assert!(
            (fd - exact).abs() < 1e-6 * (1.0 + exact.abs()),
            "x = {x}: {fd} vs {exact}"
        );
    }
}

// Protects the exact trigonometric values: cos(k pi/2), sin(k pi/2) and sqrt(x)^2 = x.
#[test]
fn exact_values_are_decided_at_generation() {
    let mut s = setup();
    let pi = Poly::atom(s.atoms.pi());
    for k in 0..8 {
        let (c, sn) = s.atoms.cos_sin(&pi.scale(Rational::new(k, 2)));
        let expect = [(1, 0), (0, 1), (-1, 0), (0, -1)][(k % 4) as usize];
        assert_eq!(
            (c, sn),
            (Poly::int(expect.0), Poly::int(expect.1)),
            "k = {k}"
        );
    }
    let root = s.atoms.func(Func::Sqrt, &s.q);
    assert_eq!(s.atoms.mul(&root, &root), s.q);
}
