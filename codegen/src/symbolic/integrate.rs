//! Exact closed-form integrals of quasi-polynomials over the span `x ∈ [−h, h]`
//! (the hazards of docs/model.md §6).
//!
//! 1. Every term anchored at the right end is reflected (`x → −x`, exact), so all
//!    exponentials decay from the left end and equal terms of mirrored functions cancel
//!    exactly: parity zeros come out structurally, not as round-off.
//! 2. Without exponential: `∫ x^p trig(ω x) = 0` when the integrand is odd; otherwise
//!    `2 h^{p+1} ∫_0^1 t^p cos|sin(ω h t) dt`, exact when `ω h` is a multiple of `pi/2`
//!    (`sin(n pi) = 0`), else a stable moment (`sinc` for `p = 0`); `ω = 0` exactly (same
//!    family and index) takes the polynomial branch.
//! 3. With `e^{r (x + h)}`, `r < 0`: `x = −h + l t` gives
//!    `l Re|Im[e^{−i ω h} Σ_k C(p,k) l^k (−h)^{p−k} E_k((r + i ω) l)]` with
//!    `E_k(y) = ∫_0^1 t^k e^{y t} dt`, `Re y ≤ 0`: bounded, no overflow, no cancellation.

use super::poly::{Atom, Atoms, Poly, Rational, Sign};
use super::quasi::{Anchor, Quasi, TermKey, Trig, mirror_key};
use num_traits::{One, Zero};
use thiserror::Error;

/// An integral the closed forms do not cover.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum IntegrateError {
    /// An exponential that does not decay from its anchor.
    #[error("the exponential rate {rate} does not decay from its end of the span")]
    Growing {
        /// The rate, rendered.
        rate: String,
    },
}

/// `∫_{−h}^{h} f(x) dx` as an exact polynomial in atoms; `h` is the half span, `l = 2h`.
pub fn integrate_span(atoms: &mut Atoms, h: &Poly, f: &Quasi) -> Result<Poly, IntegrateError> {
    let mut total = Poly::zero();
    for (key, c) in &canonical_for_integration(f).0 {
        let value = integrate_term(atoms, h, key)?;
        total = total.add(&atoms.mul(c, &value));
    }
    Ok(total)
}

/// Every right-anchored term reflected to the left end (the integral over a symmetric span
/// does not change under `x → −x`).
pub fn canonical_for_integration(f: &Quasi) -> Quasi {
    let mut out = Quasi::zero();
    for (k, c) in &f.0 {
        if matches!(k.exp, Some((Anchor::Right, _))) {
            let (key, sign) = mirror_key(k);
            out = out.plus_term(key, c.scale(Rational::from_integer(sign)));
        } else {
            out = out.plus_term(k.clone(), c.clone());
        }
    }
    out
}

/// `∫_{−h}^{h}` of one shape (coefficient 1).
fn integrate_term(atoms: &mut Atoms, h: &Poly, key: &TermKey) -> Result<Poly, IntegrateError> {
    match &key.exp {
        None => Ok(integrate_symmetric(atoms, h, key.p, &key.trig)),
        Some((_, r)) => {
            if atoms.sign(r) != Some(Sign::Negative) {
                return Err(IntegrateError::Growing {
                    rate: atoms.show(r),
                });
            }
            Ok(integrate_left_exp(atoms, h, key.p, r, &key.trig))
        }
    }
}

/// `∫_{−h}^{h} x^p trig(ω x) dx`.
fn integrate_symmetric(atoms: &mut Atoms, h: &Poly, p: u32, trig: &Trig) -> Poly {
    let even_integrand = match trig {
        Trig::One | Trig::Cos(_) => p.is_multiple_of(2),
        Trig::Sin(_) => p % 2 == 1,
    };
    if !even_integrand {
        return Poly::zero();
    }
    let scale = atoms.pow(h, p as i32 + 1).unwrap_or_else(Poly::zero);
    let scale = scale.scale(Rational::from_integer(2));
    let moment = match trig {
        Trig::One => Poly::constant(Rational::new(1, i128::from(p) + 1)),
        Trig::Cos(w) | Trig::Sin(w) => {
            let y = atoms.mul(w, h);
            let cos = matches!(trig, Trig::Cos(_));
            trig_moment(atoms, p, &y, cos)
        }
    };
    atoms.mul(&scale, &moment)
}

/// `∫_0^1 t^p cos|sin(y t) dt`: exact when `y` is a multiple of `pi/2`, else a support call.
fn trig_moment(atoms: &mut Atoms, p: u32, y: &Poly, cos: bool) -> Poly {
    if let Some((re, im)) = exact_imaginary_ep(atoms, p, y) {
        return if cos { re } else { im };
    }
    let (y, sign) = y.canonical_sign();
    if cos {
        Poly::atom(atoms.intern(Atom::CosMoment(p, y)))
    } else {
        Poly::atom(atoms.intern(Atom::SinMoment(p, y))).scale(sign.into())
    }
}

/// `E_p(i y)` exactly, for `y = c pi`, `2c ∈ ℤ`, `c ≠ 0`: `E_0 = (e^{iy} − 1)/(iy)` and
/// `E_k = (e^{iy} − k E_{k−1})/(iy)` with `e^{iy}` one of `±1, ±i`.
fn exact_imaginary_ep(atoms: &mut Atoms, p: u32, y: &Poly) -> Option<(Poly, Poly)> {
    let pi = atoms.pi();
    let (c, rest) = y.split_pi(pi);
    if !rest.is_zero() || c.is_zero() || !(c * Rational::from_integer(2)).is_integer() {
        return None;
    }
    let (cos, sin) = atoms.cos_sin(y);
    // 1/(i y) = −i / y
    let inv_y = atoms.pow(y, -1)?;
    let mut re = Poly::zero();
    let mut im = Poly::zero();
    for k in 0..=p {
        // numerator e^{iy} − k E_{k−1} (with −1 for k = 0)
        let (nr, ni) = if k == 0 {
            (cos.sub(&Poly::int(1)), sin.clone())
        } else {
            let kk = Rational::from_integer(k.into());
            (cos.sub(&re.scale(kk)), sin.sub(&im.scale(kk)))
        };
        // (nr + i ni)(−i / y) = (ni / y) − i (nr / y)
        re = atoms.mul(&ni, &inv_y);
        im = atoms.mul(&nr, &inv_y).neg();
    }
    Some((re, im))
}

/// `∫_{−h}^{h} x^p e^{r (x + h)} trig(ω x) dx`, `r < 0`.
fn integrate_left_exp(atoms: &mut Atoms, h: &Poly, p: u32, r: &Poly, trig: &Trig) -> Poly {
    let l = h.scale(Rational::from_integer(2));
    let rl = atoms.mul(r, &l);
    let w = match trig {
        Trig::One => Poly::zero(),
        Trig::Cos(w) | Trig::Sin(w) => w.clone(),
    };
    let wl = atoms.mul(&w, &l);
    // F = Σ_k C(p,k) l^k (−h)^{p−k} E_k(r l + i ω l)
    let mut f_re = Poly::zero();
    let mut f_im = Poly::zero();
    let minus_h = h.neg();
    for k in 0..=p {
        let lk = atoms.pow(&l, k as i32).unwrap_or_else(Poly::zero);
        let hk = atoms
            .pow(&minus_h, (p - k) as i32)
            .unwrap_or_else(Poly::zero);
        let weight = atoms.mul(&lk, &hk).scale(binomial(p, k));
        if w.is_zero() {
            let e = Poly::atom(atoms.intern(Atom::EpReal(k, rl.clone())));
            f_re = f_re.add(&atoms.mul(&weight, &e));
        } else {
            let call = atoms.intern(Atom::EpComplex(k, rl.clone(), wl.clone()));
            let e_re = Poly::atom(atoms.intern(Atom::Part(call, false)));
            let e_im = Poly::atom(atoms.intern(Atom::Part(call, true)));
            f_re = f_re.add(&atoms.mul(&weight, &e_re));
            f_im = f_im.add(&atoms.mul(&weight, &e_im));
        }
    }
    let value = match trig {
        Trig::One => f_re,
        Trig::Cos(_) | Trig::Sin(_) => {
            let wh = atoms.mul(&w, h);
            let (c, s) = atoms.cos_sin(&wh);
            // Re[e^{−iωh} F] = c Re F + s Im F;  Im[e^{−iωh} F] = c Im F − s Re F
            if matches!(trig, Trig::Cos(_)) {
                atoms.mul(&c, &f_re).add(&atoms.mul(&s, &f_im))
            } else {
                atoms.mul(&c, &f_im).sub(&atoms.mul(&s, &f_re))
            }
        }
    };
    atoms.mul(&l, &value)
}

/// The binomial coefficient `C(p, k)`.
fn binomial(p: u32, k: u32) -> Rational {
    let mut c = Rational::one();
    for i in 0..k {
        c = c * Rational::from_integer((p - i).into()) / Rational::from_integer((i + 1).into());
    }
    if c.is_zero() { Rational::zero() } else { c }
}
