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
pub use kernel::{
    EntrySink, ErasedKernel, KernelEntry, KernelMatrices, RowMajorSink, SliceTooShort,
};
pub use kernels::CATALOGUE;

/// The catalogue kernel holding exactly these functions in any order (SPEC §5), if any.
/// `in_plane` are names `sym<j>`, `anti<j>`; `out_of_plane` the indices `k` of `w<k>`.
pub fn find_kernel(in_plane: &[&str], out_of_plane: &[u32]) -> Option<&'static KernelEntry> {
    CATALOGUE.iter().find(|e| e.matches(in_plane, out_of_plane))
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects trial-set lookup: a set matches its kernel in any order, and only its kernel.
    #[test]
    fn kernels_are_found_by_trial_set_in_any_order() {
        let e = find_kernel(&["anti1", "sym1"], &[2, 1]).expect("catalogue set");
        assert_eq!(e.name, "sym1_anti1_w1to2");
        assert!(find_kernel(&["sym2"], &[1]).is_none());
        assert!(find_kernel(&["sym1"], &[1, 1]).is_none());
    }
}
