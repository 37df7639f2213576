//! The `symbolic` and `integrate` stages: exact coefficient polynomials over
//! atoms ([`poly`]), quasi-polynomials in the centred coordinate ([`quasi`]) and their exact
//! integrals over the span ([`integrate`]).

pub mod integrate;
pub mod poly;
pub mod quasi;

#[cfg(test)]
mod tests;

pub use integrate::{IntegrateError, integrate_span};
pub use poly::{Atom, AtomId, Atoms, Func, Monomial, Poly, Rational, Sign, Support};
pub use quasi::{Anchor, Quasi, QuasiError, TermKey, Trig};
