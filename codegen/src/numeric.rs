//! Numeric evaluation of atoms and polynomials (tests only): the generator's exact forms
//! evaluated in `f64` through the same support functions the kernels call, so stages can be
//! checked against each other and against quadrature.

use crate::symbolic::{Atom, AtomId, Atoms, Func, Poly, Support};
use gallop_kernels::support::{self, C64};

/// The value of a parameter atom from its description name and `KernelInputs` source.
pub type ParamValue<'a> = &'a dyn Fn(&str, &str) -> f64;

/// The complex (or paired) value of atom `a`: `(re, im)`, or `(e^x, e^x − 1)`.
fn pair(atoms: &Atoms, param: ParamValue, a: AtomId) -> (f64, f64) {
    let ev = |p: &Poly| eval(atoms, param, p);
    match atoms.get(a) {
        Atom::EpComplex(p, re, im) => {
            let e = support::ep(*p, C64::new(ev(re), ev(im)));
            (e.re, e.im)
        }
        Atom::Call(Support::EpFrom(p), args) => {
            let v: Vec<f64> = args.iter().map(ev).collect();
            let e = support::ep_from(*p, v[0], v[1], v[2], v[3], v[4], v[5]);
            (e.re, e.im)
        }
        Atom::Call(Support::ExpPair, args) => {
            let e = support::exp_pair(ev(&args[0]));
            (e.exp, e.exp_m1)
        }
        Atom::Call(Support::Ep1ImagFrom, args) => {
            let e = support::ep1_imag_from(ev(&args[0]), ev(&args[1]), ev(&args[2]));
            (e.re, e.im)
        }
        _ => (f64::NAN, f64::NAN),
    }
}

/// The value of atom `a` (NaN for a complex atom used whole).
pub fn eval_atom(atoms: &Atoms, param: ParamValue, a: AtomId) -> f64 {
    let ev = |p: &Poly| eval(atoms, param, p);
    match atoms.get(a) {
        Atom::Param { name, source, .. } => param(name, source),
        Atom::Pi => std::f64::consts::PI,
        Atom::Func(f, arg) => {
            let x = ev(arg);
            match f {
                Func::Sqrt => x.sqrt(),
                Func::Exp => x.exp(),
                Func::Expm1 => x.exp_m1(),
                Func::Cos => x.cos(),
                Func::Sin => x.sin(),
                Func::Inv => 1.0 / x,
            }
        }
        Atom::CosMoment(p, y) => support::cos_moment(*p, ev(y)),
        Atom::SinMoment(p, y) => support::sin_moment(*p, ev(y)),
        Atom::EpReal(p, y) => support::ep_real(*p, ev(y)),
        Atom::Call(f, args) => {
            let v: Vec<f64> = args.iter().map(ev).collect();
            match f {
                Support::SincFrom => support::sinc_from(v[0], v[1]),
                Support::OneMinusCosFrom => support::one_minus_cos_from(v[0], v[1]),
                Support::EpRealFrom(p) => support::ep_real_from(*p, v[0], v[1], v[2]),
                Support::ExpPair | Support::EpFrom(_) | Support::Ep1ImagFrom => f64::NAN,
            }
        }
        Atom::EpComplex(..) => f64::NAN,
        Atom::Part(of, imag) => {
            let (re, im) = pair(atoms, param, *of);
            if *imag { im } else { re }
        }
        Atom::Let(_, v) => ev(v),
    }
}

/// The value of `p`.
pub fn eval(atoms: &Atoms, param: ParamValue, p: &Poly) -> f64 {
    p.0.iter()
        .map(|(m, c)| {
            let c = *c.numer() as f64 / *c.denom() as f64;
            m.0.iter()
                .fold(c, |acc, &(a, e)| acc * eval_atom(atoms, param, a).powi(e))
        })
        .sum()
}
