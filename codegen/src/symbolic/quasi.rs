//! Quasi-polynomials in the centred coordinate `x = s − l/2 ∈ [−h, h]`, `h = l/2`
//! (docs/model.md §6): sums of `c · x^p · e^{r (x − x0)} · trig(ω x)` with `trig` one of
//! `1`, `cos`, `sin`, rates `r` and frequencies `ω` exact polynomials, and the exponential
//! anchored at the end it decays from (`x0 = −h` for `r < 0`, `x0 = +h` for `r > 0`), so it
//! never exceeds 1 on the span. Closed under sum, product and derivative; [`mod@super::integrate`]
//! gives the exact integral over the span.

use super::poly::{Atoms, Poly, Rational, Sign};
use std::collections::BTreeMap;
use thiserror::Error;

/// Where an exponential factor equals 1: the end of the span it decays from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Anchor {
    /// `x0 = −h` (`s = 0`), for a negative rate: `e^{r (x + h)}`.
    Left,
    /// `x0 = +h` (`s = l`), for a positive rate: `e^{r (x − h)}`.
    Right,
}

/// The oscillating factor of a term: `1`, `cos(ω x)` or `sin(ω x)`, `ω` canonical (leading
/// coefficient positive, nonzero).
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Trig {
    /// No oscillation.
    One,
    /// `cos(ω x)`.
    Cos(Poly),
    /// `sin(ω x)`.
    Sin(Poly),
}

/// The shape of a term: `x^p · e^{r (x − x0)} · trig`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TermKey {
    /// Power of `x`.
    pub p: u32,
    /// Exponential factor `(anchor, r)`, `r ≠ 0`; `None` for none.
    pub exp: Option<(Anchor, Poly)>,
    /// Oscillating factor.
    pub trig: Trig,
}

/// A quasi-polynomial: shapes with their exact coefficients (canonical: no zero coefficient).
#[derive(Debug, Clone, PartialEq, Eq, Hash, Default)]
pub struct Quasi(pub BTreeMap<TermKey, Poly>);

/// A product the generator cannot keep bounded on the span.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum QuasiError {
    /// Two exponentials anchored at opposite ends whose summed rate has no known sign.
    #[error("the exponential rate {rate} has no sign known from the positivity facts")]
    UnknownRateSign {
        /// The rate, rendered.
        rate: String,
    },
}

impl TermKey {
    /// The constant shape `1`.
    pub fn one() -> TermKey {
        TermKey {
            p: 0,
            exp: None,
            trig: Trig::One,
        }
    }
}

impl Quasi {
    /// Zero.
    pub fn zero() -> Quasi {
        Quasi::default()
    }

    /// The constant (in `x`) `c`.
    pub fn constant(c: Poly) -> Quasi {
        Quasi::default().plus_term(TermKey::one(), c)
    }

    /// `x`.
    pub fn x() -> Quasi {
        let key = TermKey {
            p: 1,
            ..TermKey::one()
        };
        Quasi::default().plus_term(key, Poly::int(1))
    }

    /// True when zero (decided exactly).
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// Adds `c · key`, cancelling to nothing when the coefficients sum to zero.
    pub fn plus_term(mut self, key: TermKey, c: Poly) -> Quasi {
        if c.is_zero() {
            return self;
        }
        let sum = match self.0.remove(&key) {
            Some(old) => old.add(&c),
            None => c,
        };
        if !sum.is_zero() {
            self.0.insert(key, sum);
        }
        self
    }

    /// `self + other`.
    pub fn add(&self, other: &Quasi) -> Quasi {
        other.0.iter().fold(self.clone(), |acc, (k, c)| {
            acc.plus_term(k.clone(), c.clone())
        })
    }

    /// `c · self` for an `x`-independent `c`.
    pub fn scale(&self, atoms: &mut Atoms, c: &Poly) -> Quasi {
        let mut out = Quasi::zero();
        for (k, v) in &self.0 {
            out = out.plus_term(k.clone(), atoms.mul(v, c));
        }
        out
    }

    /// `−self`.
    pub fn neg(&self) -> Quasi {
        Quasi(self.0.iter().map(|(k, c)| (k.clone(), c.neg())).collect())
    }

    /// The polynomial when `self` does not depend on `x`.
    pub fn as_constant(&self) -> Option<Poly> {
        match self.0.len() {
            0 => Some(Poly::zero()),
            1 => self
                .0
                .get(&TermKey::one())
                .cloned()
                .filter(|_| self.0.len() == 1),
            _ => None,
        }
    }

    /// `(A, B)` when `self = A x + B` (no exponential, no oscillation).
    pub fn as_affine(&self) -> Option<(Poly, Poly)> {
        let mut a = Poly::zero();
        let mut b = Poly::zero();
        for (k, c) in &self.0 {
            match (k.p, &k.exp, &k.trig) {
                (0, None, Trig::One) => b = c.clone(),
                (1, None, Trig::One) => a = c.clone(),
                _ => return None,
            }
        }
        Some((a, b))
    }

    /// `self · other`.
    pub fn mul(&self, atoms: &mut Atoms, h: &Poly, other: &Quasi) -> Result<Quasi, QuasiError> {
        let mut out = Quasi::zero();
        for (ka, ca) in &self.0 {
            for (kb, cb) in &other.0 {
                let coeff = atoms.mul(ca, cb);
                for (key, factor) in mul_keys(atoms, h, ka, kb)? {
                    let c = atoms.mul(&coeff, &factor);
                    out = out.plus_term(key, c);
                }
            }
        }
        Ok(out)
    }

    /// `d/dx self` (`= d/ds`).
    pub fn derivative(&self, atoms: &mut Atoms) -> Quasi {
        let mut out = Quasi::zero();
        for (k, c) in &self.0 {
            if k.p > 0 {
                let key = TermKey {
                    p: k.p - 1,
                    ..k.clone()
                };
                out = out.plus_term(key, c.scale(Rational::from_integer(k.p.into())));
            }
            if let Some((_, r)) = &k.exp {
                out = out.plus_term(k.clone(), atoms.mul(c, r));
            }
            match &k.trig {
                Trig::One => {}
                Trig::Cos(w) => {
                    let key = TermKey {
                        trig: Trig::Sin(w.clone()),
                        ..k.clone()
                    };
                    out = out.plus_term(key, atoms.mul(c, w).neg());
                }
                Trig::Sin(w) => {
                    let key = TermKey {
                        trig: Trig::Cos(w.clone()),
                        ..k.clone()
                    };
                    out = out.plus_term(key, atoms.mul(c, w));
                }
            }
        }
        out
    }

    /// `self(−x)`: exact reflection about mid-span (parity checks, integration canonical form).
    pub fn mirror(&self) -> Quasi {
        let mut out = Quasi::zero();
        for (k, c) in &self.0 {
            let (key, sign) = mirror_key(k);
            out = out.plus_term(key, c.scale(Rational::from_integer(sign)));
        }
        out
    }

    /// A readable rendering (the `symbolic` stage is printable).
    pub fn show(&self, atoms: &Atoms) -> String {
        if self.is_zero() {
            return "0".into();
        }
        let terms: Vec<String> = self
            .0
            .iter()
            .map(|(k, c)| {
                let mut s = format!("({})", atoms.show(c));
                if k.p > 0 {
                    s.push_str(&format!("·x^{}", k.p));
                }
                if let Some((anchor, r)) = &k.exp {
                    let at = if *anchor == Anchor::Left { "+h" } else { "-h" };
                    s.push_str(&format!("·exp(({})(x{at}))", atoms.show(r)));
                }
                match &k.trig {
                    Trig::One => {}
                    Trig::Cos(w) => s.push_str(&format!("·cos(({})x)", atoms.show(w))),
                    Trig::Sin(w) => s.push_str(&format!("·sin(({})x)", atoms.show(w))),
                }
                s
            })
            .collect();
        terms.join(" + ")
    }
}

/// The reflection `x → −x` of a shape: the mirrored shape and the sign it picks up.
pub fn mirror_key(k: &TermKey) -> (TermKey, i128) {
    let mut sign = if k.p % 2 == 1 { -1 } else { 1 };
    if matches!(k.trig, Trig::Sin(_)) {
        sign = -sign;
    }
    let exp = k.exp.as_ref().map(|(anchor, r)| {
        let flipped = match anchor {
            Anchor::Left => Anchor::Right,
            Anchor::Right => Anchor::Left,
        };
        (flipped, r.neg())
    });
    (
        TermKey {
            p: k.p,
            exp,
            trig: k.trig.clone(),
        },
        sign,
    )
}

/// `trig(ω x)` for any `ω`, as canonical `(trig, sign)`; `None` when it is `sin(0) = 0`.
pub fn canonical_trig(cos: bool, w: &Poly) -> Option<(Trig, i128)> {
    if w.is_zero() {
        return cos.then_some((Trig::One, 1));
    }
    let (w, sign) = w.canonical_sign();
    Some(if cos {
        (Trig::Cos(w), 1)
    } else {
        (Trig::Sin(w), sign)
    })
}

/// The exponential `e^{r x + c}` as an anchored factor times an `x`-independent coefficient.
pub fn anchored_exp(
    atoms: &mut Atoms,
    h: &Poly,
    r: &Poly,
    c: &Poly,
) -> Result<(Option<(Anchor, Poly)>, Poly), QuasiError> {
    if r.is_zero() {
        return Ok((None, atoms.func(super::poly::Func::Exp, c)));
    }
    let rh = atoms.mul(r, h);
    let (anchor, shift) = match atoms.sign(r) {
        // e^{r x + c} = e^{r (x + h)} e^{c − r h}
        Some(Sign::Negative) => (Anchor::Left, c.sub(&rh)),
        // e^{r x + c} = e^{r (x − h)} e^{c + r h}
        Some(Sign::Positive) => (Anchor::Right, c.add(&rh)),
        None => {
            return Err(QuasiError::UnknownRateSign {
                rate: atoms.show(r),
            });
        }
    };
    let factor = atoms.func(super::poly::Func::Exp, &shift);
    Ok((Some((anchor, r.clone())), factor))
}

/// The product of two shapes, as shapes with `x`-independent factors.
fn mul_keys(
    atoms: &mut Atoms,
    h: &Poly,
    a: &TermKey,
    b: &TermKey,
) -> Result<Vec<(TermKey, Poly)>, QuasiError> {
    let (exp, exp_factor) = mul_exps(atoms, h, a.exp.as_ref(), b.exp.as_ref())?;
    let half = Rational::new(1, 2);
    let trig_terms: Vec<(bool, Poly, Rational)> = match (&a.trig, &b.trig) {
        (Trig::One, Trig::One) => vec![(true, Poly::zero(), Rational::from_integer(1))],
        (Trig::One, Trig::Cos(w)) | (Trig::Cos(w), Trig::One) => {
            vec![(true, w.clone(), Rational::from_integer(1))]
        }
        (Trig::One, Trig::Sin(w)) | (Trig::Sin(w), Trig::One) => {
            vec![(false, w.clone(), Rational::from_integer(1))]
        }
        (Trig::Cos(u), Trig::Cos(v)) => vec![(true, u.sub(v), half), (true, u.add(v), half)],
        (Trig::Sin(u), Trig::Sin(v)) => vec![(true, u.sub(v), half), (true, u.add(v), -half)],
        (Trig::Sin(u), Trig::Cos(v)) => vec![(false, u.add(v), half), (false, u.sub(v), half)],
        (Trig::Cos(u), Trig::Sin(v)) => vec![(false, u.add(v), half), (false, u.sub(v), -half)],
    };
    let mut out = Vec::new();
    for (cos, w, factor) in trig_terms {
        if let Some((trig, sign)) = canonical_trig(cos, &w) {
            let key = TermKey {
                p: a.p + b.p,
                exp: exp.clone(),
                trig,
            };
            out.push((key, exp_factor.scale(factor * Rational::from_integer(sign))));
        }
    }
    Ok(out)
}

/// The product of two anchored exponentials, re-anchored so it stays bounded.
#[allow(clippy::type_complexity)]
fn mul_exps(
    atoms: &mut Atoms,
    h: &Poly,
    a: Option<&(Anchor, Poly)>,
    b: Option<&(Anchor, Poly)>,
) -> Result<(Option<(Anchor, Poly)>, Poly), QuasiError> {
    match (a, b) {
        (None, None) => Ok((None, Poly::int(1))),
        (Some(e), None) | (None, Some(e)) => Ok((Some(e.clone()), Poly::int(1))),
        (Some((aa, ra)), Some((ab, rb))) => {
            // e^{ra (x − xa)} e^{rb (x − xb)} = e^{(ra + rb) x − ra xa − rb xb}
            let offset = |anchor: &Anchor, r: &Poly, atoms: &mut Atoms| {
                let rh = atoms.mul(r, h);
                match anchor {
                    Anchor::Left => rh,        // −r·(−h)
                    Anchor::Right => rh.neg(), // −r·(+h)
                }
            };
            let c = offset(aa, ra, atoms).add(&offset(ab, rb, atoms));
            anchored_exp(atoms, h, &ra.add(rb), &c)
        }
    }
}
