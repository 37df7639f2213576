//! The `differentiate` stage, between lowering and reduction: the exact directional derivative
//! of every entry of a lowered kernel along a tangent of its inputs (docs/generator.md,
//! derivative kernels).
//!
//! Each runtime parameter `p` (every `KernelInputs` field a description reads, the Irvine
//! roots among them) gets a tangent parameter `d_p`, read from `tangent` instead of
//! `inputs`; every other atom is differentiated by the chain rule on its exact closed form:
//!
//! - `sqrt x → dx / (2 sqrt x)`, `e^x → e^x dx`, `e^x − 1 → e^x dx`, `cos x → −sin x dx`,
//!   `sin x → cos x dx`, `1/x → −dx / x²`;
//! - the span moments `∫_0^1 t^p cos(y t) dt → −∫_0^1 t^{p+1} sin(y t) dt · dy`, and
//!   `∫ t^p sin(y t) → ∫ t^{p+1} cos(y t) · dy`; `E_p(y) = ∫_0^1 t^p e^{y t} dt →
//!   E_{p+1}(y) dy`, for real and complex `y` (real and imaginary parts by `dE = E' dy`);
//! - a bound subexpression (an integral, a matrix entry, a multi-term `let`) → a binding of its
//!   derivative, so the derivative shares structure as the value does.
//!
//! The integrals are differentiated after integration, i.e. as the exact functions of the
//! inputs they are (the span `l` appears in their closed forms; differentiating the integrand
//! would need the boundary terms of Leibniz's rule for `d/dl`, which this form contains). A
//! derivative that is exactly zero is a structural zero of the tangent, as in the value.
//! Nothing here rounds: the result goes through the same `reduce`, CSE and emission stages as
//! the value.

use crate::ir::{LoweredKernel, MatrixEntries};
use crate::symbolic::{Atom, AtomId, Atoms, Func, Monomial, Poly, Rational};
use num_traits::One;
use std::collections::HashMap;

/// Prefix of the tangent parameters' names (`d_l`, `d_b1`): a description parameter may not
/// start with it.
pub const TANGENT_PREFIX: &str = "d_";

/// `kernel` with the derivatives of its entries along the tangent (`tangents`).
pub fn with_tangents(kernel: &LoweredKernel) -> LoweredKernel {
    let mut d = Differentiator {
        atoms: kernel.atoms.clone(),
        memo: HashMap::new(),
    };
    let tangents: MatrixEntries = kernel.entries.clone().map(|matrix| {
        matrix
            .into_iter()
            .map(|row| {
                row.into_iter()
                    .map(|entry| {
                        let a = entry?;
                        let value = match d.atoms.get(a) {
                            Atom::Let(_, v) => v.clone(),
                            _ => Poly::atom(a),
                        };
                        let derivative = d.poly(&value);
                        (!derivative.is_zero())
                            .then(|| d.atoms.intern(Atom::Let("entry".into(), derivative)))
                    })
                    .collect()
            })
            .collect()
    });
    LoweredKernel {
        spec: kernel.spec.clone(),
        atoms: d.atoms,
        entries: kernel.entries.clone(),
        tangents: Some(tangents),
    }
}

struct Differentiator {
    atoms: Atoms,
    memo: HashMap<AtomId, Poly>,
}

impl Differentiator {
    /// `d p`: the sum over monomials `c Π a^e` of `c e a^{e−1} (Π others) da`.
    fn poly(&mut self, p: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in &p.0 {
            for (i, &(a, e)) in m.0.iter().enumerate() {
                let da = self.atom(a);
                if da.is_zero() {
                    continue;
                }
                let mut rest = m.clone();
                rest.0[i].1 = e - 1;
                rest.0.retain(|&(_, e)| e != 0);
                let factor = Poly::monomial(c * Rational::from_integer(e.into()), rest);
                let term = self.atoms.mul(&factor, &da);
                out = out.add(&term);
            }
        }
        out
    }

    /// `d a` of one atom (memoised): a derivative of two or more terms is bound once (as
    /// forward-mode differentiation of straight-line code binds `dx` beside `x`), so a
    /// product of atoms differentiates into one term per factor instead of the expansion of
    /// every factor's derivative.
    fn atom(&mut self, a: AtomId) -> Poly {
        if let Some(d) = self.memo.get(&a) {
            return d.clone();
        }
        let d = self.derive(a);
        let d = if d.0.len() >= 2 {
            let kind = match self.atoms.get(a) {
                Atom::Let(kind, _) if kind == "int" || kind == "entry" => kind.clone(),
                Atom::Let(name, _) => format!("{TANGENT_PREFIX}{name}"),
                _ => TANGENT_PREFIX.trim_end_matches('_').to_string(),
            };
            Poly::atom(self.atoms.intern(Atom::Let(kind, d)))
        } else {
            d
        };
        self.memo.insert(a, d.clone());
        d
    }

    fn derive(&mut self, a: AtomId) -> Poly {
        let atom = self.atoms.get(a).clone();
        match atom {
            Atom::Param { name, source, .. } => {
                let tangent = Atom::Param {
                    name: format!("{TANGENT_PREFIX}{name}"),
                    source: source.replacen("inputs.", "tangent.", 1),
                    positive: false,
                };
                Poly::atom(self.atoms.intern(tangent))
            }
            Atom::Pi => Poly::zero(),
            Atom::Func(f, x) => {
                let dx = self.poly(&x);
                if dx.is_zero() {
                    return Poly::zero();
                }
                let factor = match f {
                    Func::Sqrt => Poly::monomial(Rational::new(1, 2), Monomial(vec![(a, -1)])),
                    Func::Exp | Func::Expm1 => self.atoms.func(Func::Exp, &x),
                    Func::Cos => self.atoms.func(Func::Sin, &x).neg(),
                    Func::Sin => self.atoms.func(Func::Cos, &x),
                    Func::Inv => Poly::monomial(-Rational::one(), Monomial(vec![(a, 2)])),
                };
                self.atoms.mul(&factor, &dx)
            }
            Atom::CosMoment(p, y) => {
                let dy = self.poly(&y);
                let next = Poly::atom(self.atoms.intern(Atom::SinMoment(p + 1, y)));
                self.atoms.mul(&next.neg(), &dy)
            }
            Atom::SinMoment(p, y) => {
                let dy = self.poly(&y);
                let next = Poly::atom(self.atoms.intern(Atom::CosMoment(p + 1, y)));
                self.atoms.mul(&next, &dy)
            }
            Atom::EpReal(p, y) => {
                let dy = self.poly(&y);
                let next = Poly::atom(self.atoms.intern(Atom::EpReal(p + 1, y)));
                self.atoms.mul(&next, &dy)
            }
            Atom::Part(of, imag) => match self.atoms.get(of).clone() {
                Atom::EpComplex(p, re, im) => {
                    let (dre, dim) = (self.poly(&re), self.poly(&im));
                    let next = self.atoms.intern(Atom::EpComplex(p + 1, re, im));
                    let next_re = Poly::atom(self.atoms.intern(Atom::Part(next, false)));
                    let next_im = Poly::atom(self.atoms.intern(Atom::Part(next, true)));
                    // d(E) = E' (dre + i dim): real part E'_re dre − E'_im dim, imaginary
                    // part E'_im dre + E'_re dim.
                    let (first, second) = if imag {
                        (
                            self.atoms.mul(&next_im, &dre),
                            self.atoms.mul(&next_re, &dim),
                        )
                    } else {
                        (
                            self.atoms.mul(&next_re, &dre),
                            self.atoms.mul(&next_im, &dim).neg(),
                        )
                    };
                    first.add(&second)
                }
                other => unreachable!("a lowered kernel has parts of E_p only, not {other:?}"),
            },
            Atom::EpComplex(..) => {
                unreachable!("a complex E_p is used through its parts only")
            }
            Atom::Call(..) => unreachable!("support calls appear after reduction only"),
            Atom::Let(_, v) => self.poly(&v),
        }
    }
}
