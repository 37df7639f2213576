//! `gallop-kernels`: the Galerkin kernels of `gallop` and the hand-written interface they are
//! compiled against (docs/generator.md).
//!
//! ```
//! use gallop_kernels::{AeroCoefficients, KernelInputs, find_kernel, generated::sym1_w1};
//!
//! // The sample cable of the paper (l = 267 m, sag 3 m) at no wind.
//! let (span, mass) = (267.0, 2.0);
//! let kappa = 8.0 * 3.0 / (span * span);
//! let inputs = KernelInputs {
//!     span,
//!     mass,
//!     tension: mass * 9.81 / kappa,
//!     ea: 29.7e6,
//!     ei: 2100.0,
//!     gj: 159.0,
//!     kappa,
//!     damping: 0.0044,
//!     aero: AeroCoefficients::default(),
//!     // Irvine's roots for this cable's lambda² (gallop-model computes them); b_1 first.
//!     sym_roots: [6.2606, 15.4, 21.9, 28.2, 34.6, 40.9, 47.2, 53.5],
//! };
//!
//! // A typed kernel: the matrices of {sym1; w1} as nalgebra matrices.
//! let mats = sym1_w1(&inputs);
//! assert!((mats.m[(1, 1)] - mass * span / 2.0).abs() < 1e-12 * mass * span);
//! assert_eq!(mats.h, nalgebra::SMatrix::<f64, 2, 2>::zeros()); // no wind, no twist load
//!
//! // The same kernel chosen at run time by its trial set, into row-major slices.
//! let entry = find_kernel(&["sym1"], &[1]).expect("a catalogue set");
//! let (mut m, mut c, mut k, mut h) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
//! entry.assemble_row_major(&inputs, &mut m, &mut c, &mut k, &mut h)?;
//! assert_eq!(k[0], mats.k[(0, 0)]);
//! # Ok::<(), gallop_kernels::SliceTooShort>(())
//! ```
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

pub use catalogue::{ErasedKernel, ErasedTangentKernel, KernelEntry, SliceTooShort, find_kernel};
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
