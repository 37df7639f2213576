//! `gallop-reference`: the quadrature reference assembler of `gallop` (docs/verification.md).
//!
//! [`ReferenceAssembler`] builds the Galerkin matrices of docs/model.md §6 for any trial set of
//! the standard families (`sym<j>`, `anti<j>`, `w<k>`, `m, n ≤ 8`) from their definitions: the
//! trial functions evaluated numerically ([`basis`]), each slave twist by a numerical
//! boundary-value solve ([`twist`], Chebyshev spectral, never the closed form), every
//! integral by adaptive quadrature (`gallop-quadrature`). It shares *inputs*
//! (`KernelInputs`) with the generated kernels, never formulas, which is what makes it an
//! independent check of them; and it is what the command line uses for a trial set the
//! catalogue does not hold.

#![warn(missing_docs)]

pub mod basis;
pub mod chebyshev;
pub mod reference;
pub mod twist;

pub use reference::{DEFAULT_TOLERANCE, ReferenceAssembler};
pub use twist::{TwistSolution, twist_bvp};
