//! The subcommands (docs/cli.md), each a thin layer over the reports of the `gallop` library:
//! read the case, compute, print the document in the format asked for.

mod analyse;
mod assemble;
mod complete;
mod critical;
mod map;
mod state;
mod study;
mod sweep;

use crate::cli::{Cli, Command};
use anyhow::Result;
use gallop_model::Case;
use std::path::Path;

/// Runs one command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::State { case, wind, format } => state::run(&load(&case)?, wind, format),
        Command::Assemble {
            case,
            wind,
            assembler,
            format,
        } => assemble::run(&load(&case)?, wind, assembler, format),
        Command::Sweep {
            case,
            no_circulatory,
            assembler,
            format,
        } => sweep::run(&load(&case)?, no_circulatory, assembler, format),
        Command::Critical {
            case,
            sensitivities,
            assembler,
            format,
        } => critical::run(&load(&case)?, sensitivities, assembler, format),
        Command::Complete {
            case,
            wind,
            load: static_load,
            format,
        } => complete::run(&load(&case)?, wind, static_load, format),
        Command::Study {
            case,
            sag,
            damping,
            theta0,
            assembler,
            format,
        } => study::run(&load(&case)?, sag, damping, theta0, assembler, format),
        Command::Map {
            case,
            vary,
            from,
            to,
            points,
            seeds,
            assembler,
            format,
            out,
        } => {
            let request = gallop_model::map::MapRequest {
                parameter: vary,
                from,
                to,
                points,
                seeds,
            };
            map::run(&load(&case)?, &request, assembler, format, out.as_deref())
        }
        Command::Analyse {
            cases,
            out,
            assembler,
        } => {
            let cases = cases.iter().map(|c| load(c)).collect::<Result<Vec<_>>>()?;
            analyse::run(&cases, &out, assembler)
        }
    }
}

/// Reads and validates a case file.
fn load(path: &Path) -> Result<Case> {
    Ok(Case::from_path(path)?)
}

/// A wind speed given on the command line (`validate::wind_speed`).
fn checked_wind(wind: f64) -> Result<f64> {
    Ok(gallop_model::validate::wind_speed("--wind", wind)?)
}

/// Prints a note for the user on stderr.
fn note(text: &str) {
    eprintln!("gallop: note: {text}");
}

/// Prints a warning on stderr.
fn warn(text: &str) {
    eprintln!("gallop: warning: {text}");
}
