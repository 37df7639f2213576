//! Generated Galerkin kernels of `gallop` (SPEC §6) and the hand-written, tested support
//! functions they call.
//!
//! This crate depends on `nalgebra` only, so other crates can embed the kernels. The kernels
//! themselves are written by `cargo run -p gallop-codegen --bin regen` from the description in
//! `model/galerkin/`; [`inputs`] and `support` are hand-written.

pub mod inputs;

pub use inputs::{AeroCoefficients, KernelInputs, MAX_SYM_INDEX};
