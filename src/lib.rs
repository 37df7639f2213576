//! `gallop`: the product behind the command line (docs/cli.md) — the documents it prints and
//! writes and the computations that only it assembles: the choice of assembler, studies over
//! parameter grids, the folder of `analyse`. The physics lives in `gallop-model`, the kernels
//! in `gallop-kernels`, the reference assembler in `gallop-reference`, the complete model in
//! `gallop-complete`; this crate ties them into reports, for the `gallop` binary and for
//! anyone who wants the same documents from Rust.

#![warn(missing_docs)]

pub mod analyse;
pub mod assemblers;
pub mod output;
pub mod output_dir;
pub mod plot;
pub mod progress;
pub mod reports;
pub mod study;
