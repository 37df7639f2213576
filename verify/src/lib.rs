//! `gallop-verify`: the agreement tests of `gallop` and the harness they share
//! (docs/verification.md). Nothing depends on this crate; it depends on every other one.
//!
//! Its tests pin the generated kernels against the quadrature reference assembler (the two
//! share inputs, never formulas), the reduced model against the complete one, the analyses
//! against the independent values of `tests/reference/`, and the matrices of every catalogue
//! kernel as review snapshots. [`harness`] holds what they share: seeded points of the
//! parameter box, cable inputs, the catalogue kernels run into row-major matrices, and the
//! error measure of docs/verification.md.

#![warn(missing_docs)]

pub mod fuzzing;
pub mod harness;
