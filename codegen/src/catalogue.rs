//! The kernel catalogue `codegen/catalogue.toml` (one line per kernel: name, in-plane
//! names, out-of-plane indices), so adding a kernel for a new trial set is one line and a
//! `regen`.

use crate::error::Diagnostic;
use crate::parse::{KernelRequest, split_function_name};
use proc_macro2::{Ident, Span};
use serde::Deserialize;

/// Where the catalogue lives, relative to the workspace root.
pub const CATALOGUE_PATH: &str = "codegen/catalogue.toml";

/// One catalogue line.
#[derive(Debug, Clone, Deserialize, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct CatalogueEntry {
    /// Kernel function and file name.
    pub name: String,
    /// In-plane functions (`"sym1"`, `"anti1"`), in row order.
    pub in_plane: Vec<String>,
    /// Out-of-plane indices `k` of `w<k>`, in row order.
    pub out_of_plane: Vec<u32>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CatalogueFile {
    kernels: Vec<CatalogueEntry>,
}

/// Parses the catalogue; names must be Rust identifiers and unique.
pub fn parse_catalogue(text: &str) -> Result<Vec<CatalogueEntry>, Diagnostic> {
    let file: CatalogueFile =
        toml::from_str(text).map_err(|e| Diagnostic::plain(format!("{e}")))?;
    let mut seen = Vec::new();
    for k in &file.kernels {
        if syn::parse_str::<Ident>(&k.name).is_err() {
            return Err(Diagnostic::plain(format!(
                "kernel name `{}` is not a Rust identifier",
                k.name
            )));
        }
        if seen.contains(&k.name) {
            return Err(Diagnostic::plain(format!(
                "kernel `{}` is listed twice",
                k.name
            )));
        }
        seen.push(k.name.clone());
    }
    Ok(file.kernels)
}

impl CatalogueEntry {
    /// The entry as a kernel request (names checked against the description later).
    pub fn request(&self) -> Result<KernelRequest, Diagnostic> {
        let ident = |s: &str| {
            syn::parse_str::<Ident>(s).map_err(|_| {
                Diagnostic::plain(format!(
                    "kernel `{}`: `{s}` is not a trial function name",
                    self.name
                ))
            })
        };
        let in_plane = self
            .in_plane
            .iter()
            .map(|s| ident(s).map(split_function_name))
            .collect::<Result<_, _>>()?;
        let out_of_plane = self
            .out_of_plane
            .iter()
            .map(|k| ident(&format!("w{k}")).map(split_function_name))
            .collect::<Result<_, _>>()?;
        Ok(KernelRequest {
            name: ident(&self.name)?,
            in_plane,
            out_of_plane,
            span: Span::call_site(),
        })
    }
}
