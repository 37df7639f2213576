//! The `reduce` stage, between lowering ([`crate::ir`]) and emission ([`crate::emit`]): every
//! transcendental of a lowered kernel rewritten over the fewest libm calls (the
//! transcendental floor of a kernel).
//!
//! Lowering leaves one atom per distinct special quantity (`cos(b1/2)`, `sinc(b1)`,
//! `sinc(b1/2 − pi/2)`, `E_0(−q l + i b1)`, `expm1(−q l)`, …), and each support function
//! would call libm again inside. Here the arguments are grouped by *direction*:
//! - an angle `r pi + Σ_k c_k m_k` (`m_k` monomials of the parameters) is expanded exactly:
//!   the quarter turns `r pi`, `2r ∈ ℤ`, rotate, and angle addition combines the `m_k`. Each
//!   monomial `m` has one base angle `g m`, `g` the rational gcd of every coefficient of `m`
//!   in the kernel, evaluated by one `sin` and one `cos`; its multiples `n g m` come from the
//!   base by doubling (`sin 2x = 2 sin x cos x`, `cos 2x = 1 − 2 sin² x`) and addition;
//! - an exponent `c X` (`X` with leading coefficient 1) uses one `exp_pair(g X)` (one libm
//!   call giving `e^u` and `e^u − 1`, both to full relative accuracy); its multiples are
//!   powers, and `e^{nu} − 1 = (e^u − 1) Σ_{j<n} e^{ju}` (a sum of positive terms);
//! - the support functions then receive these values (`sinc_from`, `one_minus_cos_from`,
//!   `ep_real_from`, `ep_from`) and call nothing; complex exponentials take the half angle,
//!   so `e^{iy} − 1 = −2 sin²(y/2) + i sin y` keeps its accuracy for small `y`.
//!
//! Every identity is exact in real arithmetic. The roundings they add are a few ulp of
//! absolute error on values bounded by 1 (relative for the exponentials), which the
//! value-preservation test below and the kernels' agreement with the quadrature reference
//! (`verify/tests/generated_agreement.rs`) pin.

use crate::emit::reachable_atoms;
use crate::ir::LoweredKernel;
use crate::symbolic::{Atom, AtomId, Atoms, Func, Monomial, Poly, Rational, Support};
use num_traits::{Signed, Zero};
use std::collections::HashMap;

/// Largest multiple `n` of a base angle or exponent built from the base by doubling and
/// addition; a coefficient needing more gets a base (and libm calls) of its own, so the
/// rounding of the recurrences stays a few ulp.
const MAX_MULTIPLE: i128 = 16;

/// `kernel` with every transcendental expressed over shared base calls (see the module
/// documentation); entries and their values are unchanged up to rounding.
pub fn reduce(kernel: &LoweredKernel) -> LoweredKernel {
    let order = reachable_atoms(kernel);
    let mut reducer = Reducer::new(&kernel.atoms);
    reducer.collect_units(&order);
    for &a in &order {
        reducer.translate_atom(a);
    }
    let translate = |entries: &crate::ir::MatrixEntries| {
        entries.clone().map(|matrix| {
            matrix
                .into_iter()
                .map(|row| {
                    row.into_iter()
                        .map(|entry| entry.and_then(|a| reducer.ids.get(&a).copied()))
                        .collect()
                })
                .collect()
        })
    };
    LoweredKernel {
        spec: kernel.spec.clone(),
        entries: translate(&kernel.entries),
        tangents: kernel.tangents.as_ref().map(translate),
        atoms: reducer.new,
    }
}

/// The rational gcd of `|a|` and `|b|` (`gcd(p/q, r/s) = gcd(p s, r q) / (q s)`).
fn rational_gcd(a: Rational, b: Rational) -> Rational {
    let (a, b) = (a.abs(), b.abs());
    if a.is_zero() {
        return b;
    }
    if b.is_zero() {
        return a;
    }
    let mut x = a.numer() * b.denom();
    let mut y = b.numer() * a.denom();
    while y != 0 {
        (x, y) = (y, x % y);
    }
    Rational::new(x, a.denom() * b.denom())
}

/// The base unit of one direction: gcd of its coefficients, and their common sign (`−1`
/// when all are negative, so the multiples are positive).
#[derive(Debug, Clone, Copy)]
struct Unit {
    gcd: Rational,
    all_negative: bool,
}

impl Unit {
    fn new(c: Rational) -> Unit {
        Unit {
            gcd: c.abs(),
            all_negative: c.is_negative(),
        }
    }

    fn join(self, c: Rational) -> Unit {
        Unit {
            gcd: rational_gcd(self.gcd, c),
            all_negative: self.all_negative && c.is_negative(),
        }
    }

    /// The signed base coefficient.
    fn base(self) -> Rational {
        if self.all_negative {
            -self.gcd
        } else {
            self.gcd
        }
    }
}

/// The rewriting of one kernel's atoms into a fresh table.
struct Reducer<'a> {
    old: &'a Atoms,
    new: Atoms,
    /// `pi` in the old table, if the kernel has it.
    old_pi: Option<AtomId>,
    /// Every translated atom as a monomial polynomial of the new table.
    value: HashMap<AtomId, Poly>,
    /// The new atom of each translated `Let`, complex or paired atom.
    ids: HashMap<AtomId, AtomId>,
    /// Base units of the angle monomials (old table).
    angle_units: HashMap<Monomial, Unit>,
    /// Base units of the exponent directions (old table, leading coefficient 1).
    exp_units: HashMap<Poly, Unit>,
    /// `(cos, sin)` of `n` times a base angle, by (monomial, base coefficient, n).
    multiples: HashMap<(Monomial, Rational, i128), (Poly, Poly)>,
    /// `(e^x, e^x − 1)` by old exponent.
    exps: HashMap<Poly, (Poly, Poly)>,
}

impl<'a> Reducer<'a> {
    fn new(old: &'a Atoms) -> Reducer<'a> {
        let old_pi = old
            .all()
            .find(|(_, a)| matches!(a, Atom::Pi))
            .map(|(id, _)| id);
        Reducer {
            old,
            new: Atoms::new(),
            old_pi,
            value: HashMap::new(),
            ids: HashMap::new(),
            angle_units: HashMap::new(),
            exp_units: HashMap::new(),
            multiples: HashMap::new(),
            exps: HashMap::new(),
        }
    }

    /// The angles (old polynomials) whose sine and cosine atom `a` needs, and the exponents
    /// whose `e^x`, `e^x − 1` it needs.
    fn needs(&self, a: AtomId) -> (Vec<Poly>, Vec<Poly>) {
        let half = |p: &Poly| p.scale(Rational::new(1, 2));
        match self.old.get(a) {
            Atom::Func(Func::Cos | Func::Sin, y) | Atom::CosMoment(0, y) => {
                (vec![y.clone()], vec![])
            }
            Atom::SinMoment(_, y) | Atom::CosMoment(_, y) => (vec![half(y)], vec![]),
            Atom::Func(Func::Exp | Func::Expm1, x) | Atom::EpReal(_, x) => {
                (vec![], vec![x.clone()])
            }
            Atom::EpComplex(_, re, im) => (vec![half(im)], vec![re.clone()]),
            _ => (vec![], vec![]),
        }
    }

    /// The quarter-turn shift `r` (`2r ∈ ℤ`, else 0 with `pi` left among the terms) and the
    /// `(monomial, coefficient)` terms of an angle.
    fn angle_terms(&self, angle: &Poly) -> (Rational, Vec<(Monomial, Rational)>) {
        let (shift, rest) = match self.old_pi {
            Some(pi) => {
                let (r, rest) = angle.split_pi(pi);
                if (r * Rational::from_integer(2)).is_integer() {
                    (r, rest)
                } else {
                    (Rational::zero(), angle.clone())
                }
            }
            None => (Rational::zero(), angle.clone()),
        };
        (shift, rest.0.into_iter().collect())
    }

    /// The direction (leading coefficient 1) and coefficient of an exponent.
    fn exp_direction(x: &Poly) -> (Poly, Rational) {
        let lead = x.leading_coefficient();
        (x.scale(lead.recip()), lead)
    }

    /// First pass: the base unit of every angle monomial and exponent direction.
    fn collect_units(&mut self, order: &[AtomId]) {
        for &a in order {
            let (angles, exponents) = self.needs(a);
            for angle in angles {
                for (m, c) in self.angle_terms(&angle).1 {
                    let unit = self.angle_units.get(&m).map_or(Unit::new(c), |u| u.join(c));
                    self.angle_units.insert(m, unit);
                }
            }
            for x in exponents.into_iter().filter(|x| !x.is_zero()) {
                let (direction, c) = Self::exp_direction(&x);
                let unit = self
                    .exp_units
                    .get(&direction)
                    .map_or(Unit::new(c), |u| u.join(c));
                self.exp_units.insert(direction, unit);
            }
        }
    }

    /// A monomial polynomial equal to `p`: `p` itself, or a `let` named `kind` bound to it.
    fn bind(&mut self, kind: &str, p: Poly) -> Poly {
        if p.as_monomial().is_some() || p.is_zero() {
            return p;
        }
        Poly::atom(self.new.intern(Atom::Let(kind.to_string(), p)))
    }

    /// `base^e` for a monomial `base` (every translated atom is one).
    fn power(&mut self, base: &Poly, e: i32) -> Poly {
        let base = self.bind("factor", base.clone());
        self.new.pow(&base, e).unwrap_or_else(Poly::zero)
    }

    /// An old monomial in the new table.
    fn translate_monomial(&mut self, m: &Monomial) -> Poly {
        let mut out = Poly::int(1);
        for &(a, e) in &m.0 {
            let factor = self.value[&a].clone();
            let factor = self.power(&factor, e);
            out = self.new.mul(&out, &factor);
        }
        out
    }

    /// An old polynomial in the new table.
    fn translate(&mut self, p: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in &p.0 {
            let term = self.translate_monomial(m).scale(*c);
            out = out.add(&term);
        }
        out
    }

    /// `(cos, sin)` of `n` times the base angle `g m`.
    fn multiple(&mut self, m: &Monomial, g: Rational, n: i128) -> (Poly, Poly) {
        if n < 0 {
            let (c, s) = self.multiple(m, g, -n);
            return (c, s.neg());
        }
        let key = (m.clone(), g, n);
        if let Some(done) = self.multiples.get(&key) {
            return done.clone();
        }
        let value = if n == 1 {
            let angle = self.translate_monomial(m).scale(g);
            let cos = self.new.intern(Atom::Func(Func::Cos, angle.clone()));
            let sin = self.new.intern(Atom::Func(Func::Sin, angle));
            (Poly::atom(cos), Poly::atom(sin))
        } else if n % 2 == 0 {
            let (c, s) = self.multiple(m, g, n / 2);
            let s2 = self.new.mul(&s, &s);
            let cos = Poly::int(1).sub(&s2.scale(Rational::from_integer(2)));
            let sin = self.new.mul(&s, &c).scale(Rational::from_integer(2));
            (self.bind("cos", cos), self.bind("sin", sin))
        } else {
            let (c1, s1) = self.multiple(m, g, n - 1);
            let (c, s) = self.multiple(m, g, 1);
            let (cos, sin) = self.rotate(&(c1, s1), &(c, s));
            (self.bind("cos", cos), self.bind("sin", sin))
        };
        self.multiples.insert(key, value.clone());
        value
    }

    /// `(cos(a + b), sin(a + b))` from `(cos a, sin a)` and `(cos b, sin b)`.
    fn rotate(&mut self, a: &(Poly, Poly), b: &(Poly, Poly)) -> (Poly, Poly) {
        let cos = self.new.mul(&a.0, &b.0).sub(&self.new.mul(&a.1, &b.1));
        let sin = self.new.mul(&a.1, &b.0).add(&self.new.mul(&a.0, &b.1));
        (cos, sin)
    }

    /// `(cos y, sin y)` of an old angle, as monomials of the new table.
    fn trig(&mut self, y: &Poly) -> (Poly, Poly) {
        let (shift, terms) = self.angle_terms(y);
        let quarter = (shift * Rational::from_integer(2))
            .to_integer()
            .rem_euclid(4);
        let (c0, s0) = [(1, 0), (0, 1), (-1, 0), (0, -1)][quarter as usize];
        let mut acc = (Poly::int(c0), Poly::int(s0));
        for (m, c) in terms {
            // Every angle was seen by `collect_units`; an unseen one is its own base.
            let unit = self.angle_units.get(&m).copied().unwrap_or(Unit::new(c));
            let (g, n) = base_and_multiple(unit, c);
            let term = self.multiple(&m, g, n);
            acc = self.rotate(&acc, &term);
        }
        (self.bind("cos", acc.0), self.bind("sin", acc.1))
    }

    /// `(e^x, e^x − 1)` of an old exponent, as monomials of the new table.
    fn exp_parts(&mut self, x: &Poly) -> (Poly, Poly) {
        if x.is_zero() {
            return (Poly::int(1), Poly::zero());
        }
        if let Some(done) = self.exps.get(x) {
            return done.clone();
        }
        let (direction, c) = Self::exp_direction(x);
        let unit = self.exp_units.get(&direction).copied();
        let (g, n) = base_and_multiple(unit.unwrap_or(Unit::new(c)), c);
        let u = self.translate(&direction).scale(g);
        let call = self.new.intern(Atom::Call(Support::ExpPair, vec![u]));
        let e1 = Poly::atom(self.new.intern(Atom::Part(call, false)));
        let m1 = Poly::atom(self.new.intern(Atom::Part(call, true)));
        let value = if n == 1 {
            (e1, m1)
        } else {
            let count = n.unsigned_abs();
            // e^{|n| u} − 1 = (e^u − 1) Σ_{j<|n|} e^{j u}
            let mut sum = Poly::zero();
            for j in 0..count {
                let ej = self.power(&e1, j as i32);
                sum = sum.add(&ej);
            }
            let m_abs = self.new.mul(&m1, &sum);
            let e = self.power(&e1, n as i32);
            // e^{−v} − 1 = −(e^v − 1) e^{−v}
            let m = if n > 0 {
                m_abs
            } else {
                self.new.mul(&m_abs, &e).neg()
            };
            (self.bind("exp", e), self.bind("expm1", m))
        };
        self.exps.insert(x.clone(), value.clone());
        value
    }

    /// A support call on new-table arguments.
    fn call(&mut self, f: Support, args: Vec<Poly>) -> AtomId {
        self.new.intern(Atom::Call(f, args))
    }

    /// `E_p` at `re + i im` (old polynomials) as a complex call atom.
    fn ep_call(&mut self, p: u32, re: &Poly, im: &Poly) -> AtomId {
        let (e, em1) = self.exp_parts(re);
        let (cos_half, sin_half) = self.trig(&im.scale(Rational::new(1, 2)));
        let args = vec![
            self.translate(re),
            self.translate(im),
            e,
            em1,
            sin_half,
            cos_half,
        ];
        self.call(Support::EpFrom(p), args)
    }

    /// Translates old atom `a` (its dependencies already translated).
    fn translate_atom(&mut self, a: AtomId) {
        let old = self.old.get(a).clone();
        let value = match &old {
            Atom::Param { .. } | Atom::Pi => Poly::atom(self.new.intern(old.clone())),
            Atom::Func(f @ (Func::Sqrt | Func::Inv), x) => {
                let x = self.translate(x);
                self.new.func(*f, &x)
            }
            Atom::Func(Func::Cos, y) => self.trig(y).0,
            Atom::Func(Func::Sin, y) => self.trig(y).1,
            Atom::Func(Func::Exp, x) => self.exp_parts(x).0,
            Atom::Func(Func::Expm1, x) => self.exp_parts(x).1,
            Atom::CosMoment(0, y) => {
                let args = vec![self.translate(y), self.trig(y).1];
                Poly::atom(self.call(Support::SincFrom, args))
            }
            Atom::SinMoment(0, y) => {
                let sin_half = self.trig(&y.scale(Rational::new(1, 2))).1;
                let args = vec![self.translate(y), sin_half];
                Poly::atom(self.call(Support::OneMinusCosFrom, args))
            }
            Atom::CosMoment(1, y) | Atom::SinMoment(1, y) => {
                let (cos, sin) = self.trig(y);
                let args = vec![self.translate(y), sin, cos];
                let call = self.call(Support::Ep1ImagFrom, args);
                let imag = matches!(old, Atom::SinMoment(..));
                Poly::atom(self.new.intern(Atom::Part(call, imag)))
            }
            Atom::CosMoment(p, y) | Atom::SinMoment(p, y) => {
                let call = self.ep_call(*p, &Poly::zero(), y);
                let imag = matches!(old, Atom::SinMoment(..));
                Poly::atom(self.new.intern(Atom::Part(call, imag)))
            }
            Atom::EpReal(p, x) => {
                let (e, em1) = self.exp_parts(x);
                let args = vec![self.translate(x), e, em1];
                Poly::atom(self.call(Support::EpRealFrom(*p), args))
            }
            Atom::EpComplex(p, re, im) => {
                let call = self.ep_call(*p, re, im);
                self.ids.insert(a, call);
                Poly::atom(call)
            }
            Atom::Part(of, imag) => match self.ids.get(of) {
                Some(&of) => Poly::atom(self.new.intern(Atom::Part(of, *imag))),
                // A part of an atom that is not complex has no meaning; keep it as it was.
                None => Poly::atom(self.new.intern(old.clone())),
            },
            Atom::Call(f, args) => {
                let args = args.iter().map(|p| self.translate(p)).collect();
                let call = self.call(*f, args);
                self.ids.insert(a, call);
                Poly::atom(call)
            }
            Atom::Let(kind, p) => {
                let p = self.translate(p);
                let id = self.new.intern(Atom::Let(kind.clone(), p));
                self.ids.insert(a, id);
                Poly::atom(id)
            }
        };
        let value = self.bind("value", value);
        self.value.insert(a, value);
    }
}

/// The signed base coefficient and the integer multiple `n` of it giving `c`; a coefficient
/// beyond [`MAX_MULTIPLE`] times the base is its own base (`n = 1`).
fn base_and_multiple(unit: Unit, c: Rational) -> (Rational, i128) {
    let g = unit.base();
    let n = c / g;
    if n.is_integer() && n.to_integer().abs() <= MAX_MULTIPLE {
        (g, n.to_integer())
    } else {
        (c, 1)
    }
}

#[cfg(test)]
mod tests;
