//! `gallop analyse CASE… --out DIR` (docs/cli.md): every file of the analysis of each case.

use super::note;
use anyhow::Result;
use gallop::assemblers::AssemblerKind;
use gallop_model::Case;
use std::path::Path;

/// Writes the analyses of `cases` into `out`.
pub fn run(cases: &[Case], out: &Path, asked: Option<AssemblerKind>) -> Result<()> {
    for text in gallop::analyse::run(cases, out, asked)? {
        note(&text);
    }
    Ok(())
}
