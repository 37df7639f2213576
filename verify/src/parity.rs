//! The parity table of SPEC §6: every trial function is even or odd about mid-span, and an
//! integral of a product of functions of different parity is *exactly* zero (not integrated).
//!
//! This module is the one place where the parity of each family is declared.

use gallop_model::{InPlane, TrialFunction};

/// Parity of a function about mid-span `s = l/2` (SPEC §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parity {
    /// `f(l − s) = f(s)`.
    Even,
    /// `f(l − s) = −f(s)`.
    Odd,
}

/// The parity table (SPEC §6): `sym<j>` even; `anti<j>` odd; `w<k>` (and its slave twist,
/// which has the parity of its `w`) even for odd `k`, odd for even `k`.
pub fn parity(f: TrialFunction) -> Parity {
    match f {
        TrialFunction::InPlane(InPlane::Sym(_)) => Parity::Even,
        TrialFunction::InPlane(InPlane::Anti(_)) => Parity::Odd,
        TrialFunction::OutOfPlane(k) if k % 2 == 1 => Parity::Even,
        TrialFunction::OutOfPlane(_) => Parity::Odd,
    }
}

/// True when the integral over the span of the product of `f` and `g` (or of their slopes,
/// or of either's twist) vanishes by parity alone.
pub fn product_vanishes(f: TrialFunction, g: TrialFunction) -> bool {
    parity(f) != parity(g)
}

/// True when `∫ f ds` vanishes by parity alone (`f` odd about mid-span).
pub fn integral_vanishes(f: TrialFunction) -> bool {
    parity(f) == Parity::Odd
}
