//! The `gallop` command line (SPEC §10): reference states, Galerkin matrices, wind sweeps,
//! critical (Hopf) wind speeds and full analyses of a cable described by a case file.

mod assemblers;
mod cli;
mod commands;
mod complete_report;
mod output_dir;
mod plot;
mod progress;
mod report;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("gallop: error: {err:#}");
            ExitCode::FAILURE
        }
    }
}
