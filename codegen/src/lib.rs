//! `gallop-codegen`: the symbolic-to-code generator of gallop.
//!
//! ```
//! use gallop_codegen::description_reference::DescriptionReference;
//! use gallop_codegen::parse::MacroInput;
//! use gallop_codegen::{EmitOptions, STANDARD_DESCRIPTION, format_file, generate_kernel, load_model};
//!
//! // The standard description and one trial set, as `assembler!` or `regen` would read them.
//! let model = load_model(STANDARD_DESCRIPTION)?;
//! let input: MacroInput = syn::parse_str("kernel sym1_anti1_w2 = [sym1, anti1; w2];")?;
//! let request = &input.kernels[0];
//!
//! // Generated: an unrolled Rust function with every integral in closed form.
//! let kernel = generate_kernel(&model, request, &EmitOptions::external())?;
//! let code = format_file(kernel.tokens)?;
//! assert!(code.contains("pub fn sym1_anti1_w2("));
//!
//! // Evaluated: the same description read numerically and integrated by quadrature (what
//! // `regen --verify` and `verify::verify_source` hold a compiled kernel against).
//! let reference = DescriptionReference::new(&model, request)?;
//! let inputs = gallop_codegen::verify::near_singular_points()[0].inputs;
//! let matrices = reference.assemble(&inputs)?;
//! let mass_w2 = matrices.entries[0][2 * 3 + 2]; // M[w2, w2] = m l / 2
//! assert!((mass_w2 - inputs.mass * inputs.span / 2.0).abs() < 1e-12 * mass_w2);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A plain library with named stages, each a module with a type at its boundary:
//! [`parse`] (text or macro tokens → [`parse::Description`]) → [`ir`] (resolved
//! [`ir::Model`], [`ir::KernelSpec`], lowered [`ir::LoweredKernel`]) → [`symbolic`] (exact
//! quasi-polynomials and closed-form span integrals) → [`reduce`] (the transcendentals over
//! the fewest libm calls) → [`emit`] (CSE and `quote` tokens) →
//! [`format_file`] (`prettyplease`). The `regen` binary ([`regen`]) and the `assembler!`
//! proc macro (`gallop-macros`) are two front ends of [`generate_kernel`]. Beside them,
//! [`description_reference`] evaluates any description numerically (no symbolic stage), and
//! [`verify`] checks compiled kernels against it.

#![warn(missing_docs)]

pub mod catalogue;
pub mod description_reference;
pub mod differentiate;
pub mod emit;
pub mod error;
pub mod ir;
#[cfg(test)]
mod numeric;
pub mod parse;
pub mod reduce;
pub mod regen;
pub mod symbolic;
pub mod verify;

pub use emit::{EmitOptions, KernelCounts, LibmCalls};
pub use error::{Diagnostic, RegenError};
pub use ir::{KernelSpec, LoweredKernel, Model};

use proc_macro2::TokenStream;

/// The standard description `codegen/description/cable.gal` (docs/model.md §5–6), embedded
/// at build time: what `assembler!` compiles when no inline description is given.
pub const STANDARD_DESCRIPTION: &str = include_str!("../description/cable.gal");

/// Where the standard description lives, relative to the workspace root.
pub const STANDARD_DESCRIPTION_PATH: &str = "codegen/description/cable.gal";

/// The catalogue `codegen/catalogue.toml` (the trial sets `regen` compiles), embedded at build
/// time.
pub const STANDARD_CATALOGUE: &str = include_str!("../catalogue.toml");

/// Parses and resolves description text (the `parse` and `ir` stages).
pub fn load_model(text: &str) -> Result<Model, Diagnostic> {
    let description = parse::parse_description_text(text)?;
    ir::resolve(description)
}

/// One generated kernel: its spec, tokens and counts.
#[derive(Debug, Clone)]
pub struct GeneratedKernel {
    /// The kernel's trial set and name.
    pub spec: KernelSpec,
    /// The Rust items (`name` and `name_row_major`).
    pub tokens: TokenStream,
    /// Sizes for `--stats`.
    pub counts: KernelCounts,
}

/// Generates one kernel and its derivative entry points from a resolved model (lowering,
/// integration, exact differentiation for the tangent, reduction of the transcendentals, CSE,
/// emission): the
/// single function behind `regen`, `regen --check` and `assembler!`.
pub fn generate_kernel(
    model: &Model,
    request: &parse::KernelRequest,
    opts: &EmitOptions,
) -> Result<GeneratedKernel, Diagnostic> {
    let spec = ir::resolve_request(model, request)?;
    let lowered = ir::lower_kernel(model, &spec)?;
    let before_reduction = emit::libm_calls(&lowered);
    let reduced = reduce::reduce(&lowered);
    let mut tokens = emit::emit_kernel(&reduced, opts);
    let with_tangents = reduce::reduce(&differentiate::with_tangents(&lowered));
    tokens.extend(emit::emit_tangent_kernel(&with_tangents, opts));
    Ok(GeneratedKernel {
        tokens,
        counts: emit::counts(&reduced, before_reduction),
        spec,
    })
}

/// Formats tokens of whole items as a file with `prettyplease` (the `format` stage).
pub fn format_file(tokens: TokenStream) -> Result<String, Diagnostic> {
    let file: syn::File = syn::parse2(tokens)
        .map_err(|e| Diagnostic::plain(format!("the generated code does not parse: {e}")))?;
    Ok(prettyplease::unparse(&file))
}

/// The expansion of `assembler!{ … }` (the proc-macro front end, `gallop-macros`): an
/// optional inline `description { … }` (else [`STANDARD_DESCRIPTION`]) and one or more
/// `kernel NAME = [in-plane…; out-of-plane…];`, each becoming `NAME(inputs) ->
/// KernelMatrices<N>` and `NAME_row_major`, referring to `::gallop_kernels`, and
/// `NAME_source() -> &'static str`, the kernel's description and `kernel` line as text, which
/// [`verify::verify_source`] checks the kernel against. Mistakes are diagnostics at the span of
/// the offending token.
pub fn expand_assembler(input: TokenStream) -> Result<TokenStream, Diagnostic> {
    let parsed: parse::MacroInput = syn::parse2(input)?;
    let description_text = match &parsed.description_text {
        Some(text) => text.clone(),
        None => STANDARD_DESCRIPTION
            .parse::<TokenStream>()
            .map_err(|e| Diagnostic::plain(format!("{STANDARD_DESCRIPTION_PATH}: {e}")))?
            .to_string(),
    };
    let model = match parsed.description {
        Some(description) => ir::resolve(description)?,
        None => load_model(STANDARD_DESCRIPTION).map_err(|d| {
            Diagnostic::plain(format!(
                "the standard description {STANDARD_DESCRIPTION_PATH} is invalid: {}",
                d.message
            ))
        })?,
    };
    let mut out = TokenStream::new();
    let mut names: Vec<String> = Vec::new();
    for request in &parsed.kernels {
        let name = request.name.to_string();
        if names.contains(&name) {
            return Err(Diagnostic::at(
                request.name.span(),
                format!("kernel `{name}` is defined twice"),
            ));
        }
        names.push(name);
        let kernel = generate_kernel(&model, request, &EmitOptions::external())?;
        out.extend(kernel.tokens);
        out.extend(source_function(&description_text, request));
    }
    Ok(out)
}

/// `NAME_source()`: the macro input of one kernel as text (its description and its `kernel`
/// line), so a test can check the kernel against the description it came from.
fn source_function(description_text: &str, request: &parse::KernelRequest) -> TokenStream {
    let names = |fs: &[parse::FunctionName]| {
        fs.iter()
            .map(|f| f.ident.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let source = format!(
        "description {{ {description_text} }} kernel {} = [{}; {}];",
        request.name,
        names(&request.in_plane),
        names(&request.out_of_plane)
    );
    let name = quote::format_ident!("{}_source", request.name);
    let doc = format!(
        " The description and trial set `{}` was generated from, as text, for \
         `gallop_codegen::verify::verify_source`.",
        request.name
    );
    quote::quote! {
        #[doc = #doc]
        pub fn #name() -> &'static str {
            #source
        }
    }
}
