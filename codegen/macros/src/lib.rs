//! `gallop-macros`: `assembler!{ … }`, a thin proc macro over
//! [`gallop_codegen::expand_assembler`], so another crate can compile a Galerkin kernel
//! (docs/model.md §6) for its own trial set from the standard description
//! `codegen/description/cable.gal` (or an inline one in the same grammar):
//!
//! ```ignore
//! gallop_macros::assembler! { kernel my_kernel = [sym2, anti1; w1, w3]; }
//! let mats = my_kernel(&inputs); // gallop_kernels::KernelMatrices<4>
//! ```
//!
//! The calling crate depends on `gallop-kernels` (the kernels call its `support`
//! functions). Mistakes are `compile_error!`s at the offending token.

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
