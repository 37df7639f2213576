//! Generated Galerkin kernels of `gallop` (SPEC §6) and the hand-written, tested support
//! functions they call.
//!
//! This crate depends on `nalgebra` only, so other crates can embed the kernels. The kernels
//! in [`kernels`] are written by `cargo run -p gallop-codegen --bin regen` from the description
//! `model/galerkin/cable.gal` and the catalogue `generated/catalogue.toml`; [`inputs`],
//! [`kernel`] and [`support`] are hand-written.

#![warn(missing_docs)]

pub mod inputs;
pub mod kernel;
#[rustfmt::skip] // written by regen (prettyplease); `regen --check` compares it byte for byte
pub mod kernels;
pub mod support;

pub use inputs::{AeroCoefficients, KernelInputs, MAX_SYM_INDEX};
pub use kernel::{ErasedKernel, KernelEntry, KernelMatrices, SliceTooShort};
pub use kernels::CATALOGUE;

/// The catalogue kernel holding exactly these functions in any order (SPEC §5), if any.
/// `in_plane` are names `sym<j>`, `anti<j>`; `out_of_plane` the indices `k` of `w<k>`.
pub fn find_kernel(in_plane: &[&str], out_of_plane: &[u32]) -> Option<&'static KernelEntry> {
    CATALOGUE.iter().find(|e| e.matches(in_plane, out_of_plane))
}
