//! `gallop-kernels`: the Galerkin kernels of `gallop` and the hand-written interface they are
//! compiled against (docs/generator.md).
//!
//! Depends on `nalgebra` only, so any crate can embed the kernels. The hand-written part is the
//! kernels' ABI — [`inputs`] (what a kernel reads: [`KernelInputs`]), [`sink`] (where it writes:
//! [`EntrySink`], [`KernelMatrices`]), [`catalogue`] (the type-erased [`KernelEntry`] and
//! [`find_kernel`]), [`parity`] — and [`support`], the numerically stable special functions
//! every closed-form integral goes through. The kernels themselves, in [`generated`], are
//! written by `cargo run -p gallop-codegen --bin regen` from the description and catalogue of
//! `gallop-codegen` and must not be edited by hand.

#![warn(missing_docs)]

pub mod catalogue;
#[rustfmt::skip] // written by regen (prettyplease); `regen --check` compares it byte for byte
pub mod generated;
pub mod inputs;
pub mod parity;
pub mod sink;
pub mod support;

pub use catalogue::{ErasedKernel, KernelEntry, SliceTooShort, find_kernel};
pub use generated::CATALOGUE;
pub use inputs::{AeroCoefficients, KernelInputs, MAX_SYM_INDEX};
pub use parity::Parity;
pub use sink::{EntrySink, KernelMatrices, RowMajorSink};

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
