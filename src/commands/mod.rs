//! The subcommands of SPEC §10, one module each.

mod analyse;
mod analysis;
mod assemble;
mod complete;
mod critical;
mod state;
mod study;
mod sweep;

use crate::cli::{Cli, Command};
use anyhow::{Context, Result};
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
            assembler,
            format,
        } => critical::run(&load(&case)?, assembler, format),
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
        } => {
            let grid = study::StudyGrid {
                sag,
                damping,
                theta0_deg: theta0,
            };
            study::run(&load(&case)?, &grid, assembler, format)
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
    Case::from_path(path).with_context(|| format!("case file {}", path.display()))
}

/// Prints a value as one JSON document on stdout.
fn print_json<T: serde::Serialize>(value: &T) -> Result<()> {
    let mut text = serde_json::to_string_pretty(value)?;
    text.push('\n');
    emit(&text)
}

/// Writes `text` to stdout; a closed pipe (`gallop … | head`) ends the output quietly.
fn emit(text: &str) -> Result<()> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}

/// A wind speed given on the command line: finite and ≥ 0.
fn checked_wind(wind: f64) -> Result<f64> {
    if wind.is_finite() && wind >= 0.0 {
        Ok(wind)
    } else {
        anyhow::bail!("--wind {wind} is invalid: the wind speed must be a finite number ≥ 0 m/s")
    }
}
