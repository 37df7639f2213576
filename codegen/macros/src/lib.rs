//! `gallop-macros`: `assembler!{ … }`, a thin proc macro over
//! [`gallop_codegen::expand_assembler`], so another crate can compile a Galerkin kernel
//! (docs/model.md §6) for its own trial set from the standard description
//! `codegen/description/cable.gal` (or an inline one in the same grammar):
//!
//! ```
//! use gallop_codegen::verify::{VerifyOptions, verify_source};
//!
//! gallop_macros::assembler! { kernel my_kernel = [sym2, anti1; w1, w3]; }
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let inputs = gallop_codegen::verify::near_singular_points()[0].inputs;
//! let mats = my_kernel(&inputs); // gallop_kernels::KernelMatrices<4>
//! assert!(mats.m[(2, 2)] > 0.0 && mats.m[(0, 1)] == 0.0); // sym2 and anti1 do not couple
//!
//! // The kernel against its description evaluated by quadrature, at 30 points.
//! let options = VerifyOptions { points: 30, ..VerifyOptions::default() };
//! let check = verify_source(my_kernel_source(), my_kernel_row_major, &options)?;
//! assert!(check.passes(), "{}", check.describe_worst());
//! # Ok(())
//! # }
//! ```
//!
//! The calling crate depends on `gallop-kernels` (the kernels call its `support`
//! functions), and on `gallop-codegen` where it verifies them. Mistakes are
//! `compile_error!`s at the offending token. `examples/embedding` of the repository is a whole
//! crate built this way, with a trial family of its own.

#![warn(missing_docs)]

use proc_macro::TokenStream;

/// Generates `NAME(inputs: &KernelInputs) -> KernelMatrices<N>` and
/// `NAME_row_major(inputs, m, c, k, h)` for each `kernel NAME = [in-plane…; out-of-plane…];`
/// (docs/model.md §5 trial-set names, rows in the order written).
#[proc_macro]
pub fn assembler(input: TokenStream) -> TokenStream {
    match gallop_codegen::expand_assembler(input.into()) {
        Ok(tokens) => tokens.into(),
        Err(diagnostic) => diagnostic.to_compile_error().into(),
    }
}
