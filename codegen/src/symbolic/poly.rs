//! Exact coefficient algebra of the generator, exact until emission (nothing is rounded
//! before the emitter writes `f64` literals): Laurent polynomials with rational coefficients
//! over interned *atoms* — runtime parameters, `pi`, and transcendental functions of
//! polynomials (`cos(b/2)`, `exp(−q l)`, `sqrt(EI/GJ)`, …).
//!
//! Atoms are hash-consed in an [`Atoms`] table, so two equal expressions are one atom, and
//! the emitter evaluates each distinct atom once per kernel call (the `cse` stage).

use num_rational::Ratio;
use num_traits::{One, Signed, Zero};
use std::collections::{BTreeMap, HashMap};
use std::fmt;

/// An exact rational number (generation time only).
pub type Rational = Ratio<i128>;

/// The index of an atom in its [`Atoms`] table; atoms created later may refer to earlier ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct AtomId(pub u32);

/// A function of one polynomial argument, evaluated at run time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    /// `sqrt(x)`.
    Sqrt,
    /// `e^x`.
    Exp,
    /// `e^x − 1`, without cancellation for small `x`.
    Expm1,
    /// `cos(x)`.
    Cos,
    /// `sin(x)`.
    Sin,
    /// `1/x` of a polynomial that is not a monomial.
    Inv,
}

/// A function of `gallop_kernels::support` called on values the kernel already computed:
/// what the `reduce` stage ([`crate::reduce`]) leaves in place of the lowering's special
/// functions. Only [`Support::ExpPair`] calls libm (once); the others are arithmetic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Support {
    /// `exp_pair(x)`: `e^x` and `e^x − 1` (parts `false`, `true`), one libm call.
    ExpPair,
    /// `sinc_from(x, sin x)`.
    SincFrom,
    /// `one_minus_cos_from(x, sin(x/2))`.
    OneMinusCosFrom,
    /// `ep_real_from(p, y, e^y, e^y − 1)`.
    EpRealFrom(u32),
    /// `ep_from(p, re, im, e^re, e^re − 1, sin(im/2), cos(im/2))`, complex (parts `re`, `im`).
    EpFrom(u32),
    /// `ep1_imag_from(y, sin y, cos y)`: `E_1(i y)`, complex (parts `re`, `im`: the first
    /// cosine and sine moments).
    Ep1ImagFrom,
}

/// A real-valued (or, for [`Atom::EpComplex`], complex-valued) quantity the generated code
/// computes once per call.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Atom {
    /// A runtime parameter of the description (`l`, `T`, `b1`, `c2th`, …).
    Param {
        /// The name in the description, with the family index appended for indexed ones.
        name: String,
        /// The Rust expression reading it from `inputs` (e.g. `inputs.sym_roots[0]`).
        source: String,
        /// Declared `positive` in the description.
        positive: bool,
    },
    /// The number `pi`, kept symbolic so `sin(n pi)`, `cos(n pi/2)` are decided exactly.
    Pi,
    /// `f(arg)`.
    Func(Func, Poly),
    /// `∫_0^1 t^p cos(y t) dt` (support `cos_moment`, `sinc` for `p = 0`).
    CosMoment(u32, Poly),
    /// `∫_0^1 t^p sin(y t) dt` (support `sin_moment`).
    SinMoment(u32, Poly),
    /// `E_p(y)` for real `y` (support `ep_real`).
    EpReal(u32, Poly),
    /// `E_p(re + i im)` (support `ep`), complex: used only through [`Atom::Part`].
    EpComplex(u32, Poly, Poly),
    /// Real (`imag = false`) or imaginary part of an [`Atom::EpComplex`] or of an
    /// [`Atom::Call`] of [`Support::EpFrom`]; `e^x` (`false`) or `e^x − 1` (`true`) of a
    /// [`Support::ExpPair`] call.
    Part(AtomId, bool),
    /// A support call on already computed values ([`Support`]); its arguments in order.
    Call(Support, Vec<Poly>),
    /// A shared subexpression bound once: an integral (`int`), a matrix entry (`entry`), or
    /// a multi-term `let` of a family, named `<let>_<function>` (`P_w3`).
    Let(String, Poly),
}

/// A product of atoms to integer powers, sorted by atom.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Monomial(pub Vec<(AtomId, i32)>);

/// A Laurent polynomial `Σ c_k Π atom^e` with exact rational coefficients.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Poly(pub BTreeMap<Monomial, Rational>);

/// The sign of a polynomial, when the positivity facts decide it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sign {
    /// Every monomial is positive.
    Positive,
    /// Every monomial is negative.
    Negative,
}

impl Monomial {
    fn mul(&self, other: &Monomial) -> Monomial {
        let mut map: BTreeMap<AtomId, i32> = self.0.iter().copied().collect();
        for &(a, e) in &other.0 {
            *map.entry(a).or_insert(0) += e;
        }
        Monomial(map.into_iter().filter(|&(_, e)| e != 0).collect())
    }

    fn pow(&self, n: i32) -> Monomial {
        Monomial(self.0.iter().map(|&(a, e)| (a, e * n)).collect())
    }
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Poly {
        Poly(BTreeMap::new())
    }

    /// A rational constant.
    pub fn constant(c: Rational) -> Poly {
        let mut map = BTreeMap::new();
        if !c.is_zero() {
            map.insert(Monomial::default(), c);
        }
        Poly(map)
    }

    /// An integer constant.
    pub fn int(n: i128) -> Poly {
        Poly::constant(Rational::from_integer(n))
    }

    /// The atom `a` to the first power.
    pub fn atom(a: AtomId) -> Poly {
        Poly::monomial(Rational::one(), Monomial(vec![(a, 1)]))
    }

    /// `c · m`.
    pub fn monomial(c: Rational, m: Monomial) -> Poly {
        let mut map = BTreeMap::new();
        if !c.is_zero() {
            map.insert(m, c);
        }
        Poly(map)
    }

    /// True for the zero polynomial (decided exactly).
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// The value when the polynomial is a rational constant.
    pub fn as_constant(&self) -> Option<Rational> {
        match self.0.len() {
            0 => Some(Rational::zero()),
            1 => self
                .0
                .iter()
                .next()
                .filter(|(m, _)| m.0.is_empty())
                .map(|(_, c)| *c),
            _ => None,
        }
    }

    /// The single term `(c, m)` when the polynomial is a nonzero monomial.
    pub fn as_monomial(&self) -> Option<(Rational, &Monomial)> {
        if self.0.len() == 1 {
            self.0.iter().next().map(|(m, c)| (*c, m))
        } else {
            None
        }
    }

    /// `self + other`.
    pub fn add(&self, other: &Poly) -> Poly {
        let mut map = self.0.clone();
        for (m, c) in &other.0 {
            let entry = map.entry(m.clone()).or_insert_with(Rational::zero);
            *entry += c;
            if entry.is_zero() {
                map.remove(m);
            }
        }
        Poly(map)
    }

    /// `−self`.
    pub fn neg(&self) -> Poly {
        Poly(self.0.iter().map(|(m, c)| (m.clone(), -c)).collect())
    }

    /// `self − other`.
    pub fn sub(&self, other: &Poly) -> Poly {
        self.add(&other.neg())
    }

    /// `r · self`.
    pub fn scale(&self, r: Rational) -> Poly {
        if r.is_zero() {
            return Poly::zero();
        }
        Poly(self.0.iter().map(|(m, c)| (m.clone(), c * r)).collect())
    }

    /// The coefficient of the leading monomial (in the canonical order), zero for zero.
    pub fn leading_coefficient(&self) -> Rational {
        self.0
            .values()
            .next()
            .copied()
            .unwrap_or_else(Rational::zero)
    }

    /// The canonical sign representative: `(self, 1)` or `(−self, −1)` so that the leading
    /// coefficient is positive (for even/odd functions such as `cos`, `sin`).
    pub fn canonical_sign(&self) -> (Poly, i128) {
        if self.leading_coefficient().is_negative() {
            (self.neg(), -1)
        } else {
            (self.clone(), 1)
        }
    }

    /// Splits off the part `c · pi` (the monomial `pi¹` alone): `(c, rest)`.
    pub fn split_pi(&self, pi: AtomId) -> (Rational, Poly) {
        let key = Monomial(vec![(pi, 1)]);
        let mut rest = self.clone();
        let c = rest.0.remove(&key).unwrap_or_else(Rational::zero);
        (c, rest)
    }

    /// The atoms this polynomial mentions.
    pub fn atoms(&self) -> impl Iterator<Item = AtomId> + '_ {
        self.0.keys().flat_map(|m| m.0.iter().map(|&(a, _)| a))
    }
}

/// The interning table of atoms, the context of every symbolic operation.
#[derive(Debug, Clone, Default)]
pub struct Atoms {
    list: Vec<Atom>,
    index: HashMap<Atom, AtomId>,
}

impl Atoms {
    /// An empty table.
    pub fn new() -> Atoms {
        Atoms::default()
    }

    /// The id of `atom`, interning it if new.
    pub fn intern(&mut self, atom: Atom) -> AtomId {
        if let Some(&id) = self.index.get(&atom) {
            return id;
        }
        let id = AtomId(self.list.len() as u32);
        self.list.push(atom.clone());
        self.index.insert(atom, id);
        id
    }

    /// The atom behind `id`.
    pub fn get(&self, id: AtomId) -> &Atom {
        &self.list[id.0 as usize]
    }

    /// Every atom, in creation order (dependencies first).
    pub fn all(&self) -> impl Iterator<Item = (AtomId, &Atom)> {
        self.list
            .iter()
            .enumerate()
            .map(|(i, a)| (AtomId(i as u32), a))
    }

    /// `pi`.
    pub fn pi(&mut self) -> AtomId {
        self.intern(Atom::Pi)
    }

    /// `self · other`, with `sqrt(x)²` replaced by `x`.
    pub fn mul(&mut self, a: &Poly, b: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (ma, ca) in &a.0 {
            for (mb, cb) in &b.0 {
                let term = self.reduce_sqrt(ca * cb, ma.mul(mb));
                out = out.add(&term);
            }
        }
        out
    }

    /// `c · m` with each `sqrt(x)^e`, `|e| ≥ 2`, rewritten as `x^(e div 2) sqrt(x)^(e mod 2)`.
    fn reduce_sqrt(&mut self, c: Rational, m: Monomial) -> Poly {
        let sqrt_at = m
            .0
            .iter()
            .position(|&(a, e)| e.abs() >= 2 && matches!(self.get(a), Atom::Func(Func::Sqrt, _)));
        let Some(pos) = sqrt_at else {
            return Poly::monomial(c, m);
        };
        let (a, e) = m.0[pos];
        let Atom::Func(Func::Sqrt, arg) = self.get(a).clone() else {
            return Poly::monomial(c, m);
        };
        let half = e / 2;
        let mut rest = m.clone();
        rest.0[pos].1 = e - 2 * half;
        rest.0.retain(|&(_, e)| e != 0);
        let Some(factor) = self.pow(&arg, half) else {
            return Poly::monomial(c, m);
        };
        let rest = Poly::monomial(c, rest);
        self.mul(&rest, &factor)
    }

    /// `base^n`; `None` when `n < 0` and `base` is not a monomial (use [`Atoms::inv`]).
    pub fn pow(&mut self, base: &Poly, n: i32) -> Option<Poly> {
        if n < 0 {
            let (c, m) = base.as_monomial()?;
            let c = num_traits::pow::Pow::pow(c, n);
            return Some(self.reduce_sqrt(c, m.pow(n)));
        }
        let mut out = Poly::int(1);
        for _ in 0..n {
            out = self.mul(&out, base);
        }
        Some(out)
    }

    /// `1/p`: exact for a monomial, the atom `Inv(p/c)/c` otherwise (normalised so equal
    /// denominators share one atom); `None` for `p = 0`.
    pub fn inv(&mut self, p: &Poly) -> Option<Poly> {
        if p.is_zero() {
            return None;
        }
        if p.as_monomial().is_some() {
            return self.pow(p, -1);
        }
        let lead = p.leading_coefficient();
        let normalised = p.scale(lead.recip());
        let id = self.intern(Atom::Func(Func::Inv, normalised));
        Some(Poly::atom(id).scale(lead.recip()))
    }

    /// `f(arg)` as a polynomial, with the exact cases decided at generation time:
    /// `exp(0) = 1`, `expm1(0) = 0`, `sqrt(0) = 0`, `sqrt` of a square monomial, and `cos`,
    /// `sin` of `c pi + rest` expanded with `cos(c pi)`, `sin(c pi)` exact for `2c ∈ ℤ`.
    pub fn func(&mut self, f: Func, arg: &Poly) -> Poly {
        match f {
            Func::Exp if arg.is_zero() => Poly::int(1),
            Func::Expm1 | Func::Sqrt if arg.is_zero() => Poly::zero(),
            Func::Sqrt => self.sqrt(arg),
            Func::Cos => self.cos_sin(arg).0,
            Func::Sin => self.cos_sin(arg).1,
            Func::Inv => self.inv(arg).unwrap_or_else(Poly::zero),
            _ => Poly::atom(self.intern(Atom::Func(f, arg.clone()))),
        }
    }

    fn sqrt(&mut self, arg: &Poly) -> Poly {
        if let Some((c, m)) = arg.as_monomial() {
            let all_even = m.0.iter().all(|&(_, e)| e % 2 == 0);
            if all_even && let Some(root) = rational_sqrt(c) {
                return Poly::monomial(root, m.pow(1).halved());
            }
        }
        Poly::atom(self.intern(Atom::Func(Func::Sqrt, arg.clone())))
    }

    /// `(cos y, sin y)` with the `pi` part of `y` handled exactly (docs/model.md §6: `sin(n pi) = 0`,
    /// `cos(n pi) = (−1)^n`, `cos(k pi/2)`, `sin(k pi/2)` for integer `k`).
    pub fn cos_sin(&mut self, y: &Poly) -> (Poly, Poly) {
        let pi = self.pi();
        let (c, rest) = y.split_pi(pi);
        let (cc, sc) = self.cos_sin_of_pi_multiple(c, pi);
        if rest.is_zero() {
            return (cc, sc);
        }
        let (canonical, sign) = rest.canonical_sign();
        let cr = Poly::atom(self.intern(Atom::Func(Func::Cos, canonical.clone())));
        let sr = Poly::atom(self.intern(Atom::Func(Func::Sin, canonical))).scale(sign.into());
        let cos = self.mul(&cc, &cr).sub(&self.mul(&sc, &sr));
        let sin = self.mul(&sc, &cr).add(&self.mul(&cc, &sr));
        (cos, sin)
    }

    fn cos_sin_of_pi_multiple(&mut self, c: Rational, pi: AtomId) -> (Poly, Poly) {
        let twice = c * Rational::from_integer(2);
        if twice.is_integer() {
            // c pi = (twice) pi/2: cos, sin take the values of the quarter turns.
            let quarter = twice.to_integer().rem_euclid(4);
            let (cos, sin) = [(1, 0), (0, 1), (-1, 0), (0, -1)][quarter as usize];
            return (Poly::int(cos), Poly::int(sin));
        }
        let (canonical, sign) = Poly::monomial(c, Monomial(vec![(pi, 1)])).canonical_sign();
        let cos = Poly::atom(self.intern(Atom::Func(Func::Cos, canonical.clone())));
        let sin = Poly::atom(self.intern(Atom::Func(Func::Sin, canonical))).scale(sign.into());
        (cos, sin)
    }

    /// The sign of `p` when the positivity facts decide it (every monomial a positive product
    /// of positive atoms times coefficients of one sign).
    pub fn sign(&self, p: &Poly) -> Option<Sign> {
        if p.is_zero() {
            return None;
        }
        let mut signs = p.0.iter().map(|(m, c)| {
            let atoms_positive = m.0.iter().all(|&(a, e)| e % 2 == 0 || self.is_positive(a));
            atoms_positive.then_some(c.is_positive())
        });
        let first = signs.next()??;
        if signs.all(|s| s == Some(first)) {
            Some(if first {
                Sign::Positive
            } else {
                Sign::Negative
            })
        } else {
            None
        }
    }

    /// True when the atom is positive by the description's facts.
    pub fn is_positive(&self, a: AtomId) -> bool {
        match self.get(a) {
            Atom::Param { positive, .. } => *positive,
            Atom::Pi | Atom::Func(Func::Exp, _) => true,
            Atom::Part(of, false) => matches!(self.get(*of), Atom::Call(Support::ExpPair, _)),
            Atom::Func(Func::Sqrt, arg) | Atom::Func(Func::Inv, arg) => {
                self.sign(arg) == Some(Sign::Positive)
            }
            _ => false,
        }
    }

    /// The Rust field names of the two parts of atom `of`: `("exp", "exp_m1")` of a
    /// [`Support::ExpPair`] call, `("re", "im")` of the complex ones.
    pub fn part_fields(&self, of: AtomId) -> (&'static str, &'static str) {
        match self.get(of) {
            Atom::Call(Support::ExpPair, _) => ("exp", "exp_m1"),
            _ => ("re", "im"),
        }
    }

    /// A readable rendering of `p` (for tests, errors and `Display` of stages).
    pub fn show(&self, p: &Poly) -> String {
        self.show_named(p, &|_| None)
    }

    /// [`Atoms::show`] with some atoms written by a given name (the emitted bindings).
    pub fn show_named(&self, p: &Poly, name: &dyn Fn(AtomId) -> Option<String>) -> String {
        if p.is_zero() {
            return "0".into();
        }
        let terms: Vec<String> =
            p.0.iter()
                .map(|(m, c)| {
                    let mut s = format!("{c}");
                    for &(a, e) in &m.0 {
                        s.push('·');
                        s.push_str(&name(a).unwrap_or_else(|| self.show_atom(a)));
                        if e != 1 {
                            s.push_str(&format!("^{e}"));
                        }
                    }
                    s
                })
                .collect();
        terms.join(" + ")
    }

    /// A readable rendering of one atom.
    pub fn show_atom(&self, a: AtomId) -> String {
        match self.get(a) {
            Atom::Param { name, .. } => name.clone(),
            Atom::Pi => "pi".into(),
            Atom::Func(f, arg) => {
                format!("{}({})", format!("{f:?}").to_lowercase(), self.show(arg))
            }
            Atom::CosMoment(p, y) => format!("cosm{p}({})", self.show(y)),
            Atom::SinMoment(p, y) => format!("sinm{p}({})", self.show(y)),
            Atom::EpReal(p, y) => format!("E{p}({})", self.show(y)),
            Atom::EpComplex(p, r, i) => format!("E{p}({} + i({}))", self.show(r), self.show(i)),
            Atom::Part(of, imag) => {
                let (first, second) = self.part_fields(*of);
                format!(
                    "{}.{}",
                    self.show_atom(*of),
                    if *imag { second } else { first }
                )
            }
            Atom::Call(f, args) => {
                let args: Vec<String> = args.iter().map(|p| self.show(p)).collect();
                format!("{f:?}({})", args.join(", "))
            }
            Atom::Let(kind, _) => format!("{kind}#{}", a.0),
        }
    }
}

impl Monomial {
    fn halved(&self) -> Monomial {
        Monomial(self.0.iter().map(|&(a, e)| (a, e / 2)).collect())
    }
}

/// The exact square root of a non-negative rational that is a perfect square.
fn rational_sqrt(c: Rational) -> Option<Rational> {
    if c.is_negative() {
        return None;
    }
    let n = integer_sqrt(*c.numer())?;
    let d = integer_sqrt(*c.denom())?;
    Some(Rational::new(n, d))
}

fn integer_sqrt(n: i128) -> Option<i128> {
    let r = (n as f64).sqrt().round() as i128;
    (r.checked_mul(r) == Some(n)).then_some(r)
}

impl fmt::Display for Sign {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Sign::Positive => "positive",
            Sign::Negative => "negative",
        })
    }
}
