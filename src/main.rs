//! The `gallop` command line (docs/cli.md): reference states, Galerkin matrices, wind sweeps,
//! critical (Hopf) wind speeds, studies and full analyses of a cable described by a case file.

mod cli;
mod commands;

use clap::Parser;
use clap::error::ErrorKind;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if is_requested_output(e.kind()) => e.exit(),
        Err(e) => {
            eprintln!("gallop: error: {}", one_sentence(&e));
            return ExitCode::from(2);
        }
    };
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("gallop: error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

/// Help and version, which clap prints on stdout as asked.
fn is_requested_output(kind: ErrorKind) -> bool {
    matches!(
        kind,
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    )
}

/// A command-line error of clap as one line (docs/cli.md: every error is one sentence): its
/// message with the accepted values, without the usage and the pointer to `--help`.
fn one_sentence(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let parts: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more"))
        .map(|l| l.strip_prefix("error: ").unwrap_or(l))
        .collect();
    parts.join(" ")
}
