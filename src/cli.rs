//! Command-line arguments (docs/cli.md).

use clap::{Parser, Subcommand, ValueEnum};
use gallop::assemblers::AssemblerKind;
use gallop_model::Parameter;
use std::path::PathBuf;

/// Galloping of iced, sagged cables: at which wind speeds does the cable start and stop
/// galloping, and how much does its twist matter? (Luongo & Piccardo's curved-beam model.)
#[derive(Debug, Parser)]
#[command(name = "gallop", version, about, long_about = None)]
pub struct Cli {
    /// What to compute.
    #[command(subcommand)]
    pub command: Command,
}

/// Output format of a command that prints one document.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum Format {
    /// A readable table.
    #[default]
    Table,
    /// One JSON document on stdout (numbers at full double precision).
    Json,
}

/// Output format of a command that prints rows (`sweep`, `study`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum RowsFormat {
    /// A readable table.
    #[default]
    Table,
    /// One JSON document on stdout (numbers at full double precision).
    Json,
    /// Comma-separated values, one line per row.
    Csv,
}

/// The subcommands (docs/cli.md).
#[derive(Debug, Subcommand)]
pub enum Command {
    /// The reference state at one wind speed: swing, tension, curvature, Irvine's parameter,
    /// trial-function frequencies and Appendix B coefficients.
    State {
        /// The case file (TOML, docs/case-files.md).
        case: PathBuf,
        /// Wind speed U (m/s).
        #[arg(long, allow_negative_numbers = true)]
        wind: f64,
        /// Output format.
        #[arg(long, value_enum, default_value_t)]
        format: Format,
    },
    /// The Galerkin matrices M, C, K, H at one wind speed (docs/model.md §6).
    Assemble {
        /// The case file.
        case: PathBuf,
        /// Wind speed U (m/s).
        #[arg(long, allow_negative_numbers = true)]
        wind: f64,
        /// Assembler (default: generated when the trial set is in the catalogue).
        #[arg(long, value_enum)]
        assembler: Option<AssemblerKind>,
        /// Output format.
        #[arg(long, value_enum, default_value_t)]
        format: Format,
    },
    /// Eigenvalues along the wind grid of the case (docs/model.md §7).
    Sweep {
        /// The case file.
        case: PathBuf,
        /// Drop the circulatory matrix H (the twist's effect on the forces).
        #[arg(long)]
        no_circulatory: bool,
        /// Assembler (default: generated when the trial set is in the catalogue).
        #[arg(long, value_enum)]
        assembler: Option<AssemblerKind>,
        /// Output format.
        #[arg(long, value_enum, default_value_t)]
        format: RowsFormat,
    },
    /// The critical wind speeds where the equilibrium loses or regains stability, with and
    /// without the circulatory matrix H (docs/model.md §7).
    Critical {
        /// The case file.
        case: PathBuf,
        /// Add to each crossing dU/dp for every parameter of `map`, from derivatives of the
        /// analysis (docs/model.md §7).
        #[arg(long)]
        sensitivities: bool,
        /// Assembler (default: generated when the trial set is in the catalogue).
        #[arg(long, value_enum)]
        assembler: Option<AssemblerKind>,
        /// Output format.
        #[arg(long, value_enum, default_value_t)]
        format: Format,
    },
    /// The complete-model check of the reduced model (docs/model.md §8, paper §6.1): static response,
    /// out-of-plane normal modes, the self-adjointness check, the quasi-static-twist ratios and
    /// the complete model's critical speeds beside the Galerkin ones.
    Complete {
        /// The case file.
        case: PathBuf,
        /// Wind speed U (m/s) of the reference state of the static, modal and ratio checks
        /// (the critical speeds do not depend on it).
        #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
        wind: f64,
        /// Uniform binormal load b3 (N/m) of the static response (default: the drag at the
        /// wind speed, or 1 N/m where the drag is zero).
        #[arg(long, allow_negative_numbers = true)]
        load: Option<f64>,
        /// Output format.
        #[arg(long, value_enum, default_value_t)]
        format: Format,
    },
    /// The critical wind speeds over a grid of sags, damping ratios or `theta0` (comma-separated
    /// lists; two or three make their cartesian product), one row per point, in parallel.
    Study {
        /// The case file.
        case: PathBuf,
        /// Midspan sags d0 with no wind (m), e.g. `3,6.18,15`.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        sag: Vec<f64>,
        /// Modal structural damping ratios xi (-), e.g. `0.0044,0.0065`.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        damping: Vec<f64>,
        /// Section rotations theta0 at no wind (deg), e.g. `-47,-44.4`.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        theta0: Vec<f64>,
        /// Assembler (default: generated when the trial set is in the catalogue).
        #[arg(long, value_enum)]
        assembler: Option<AssemblerKind>,
        /// Output format.
        #[arg(long, value_enum, default_value_t)]
        format: RowsFormat,
    },
    /// The critical speeds continued in one parameter of the case: curves in the
    /// (value, wind) plane where the cable starts or stops galloping, with and without H
    /// (docs/model.md §7, maps).
    Map {
        /// The case file.
        case: PathBuf,
        /// The parameter varied: sag, damping, theta0_deg, mass, span, EA, EI, GJ, diameter
        /// or density.
        #[arg(long)]
        vary: Parameter,
        /// Its first value (units of the case file).
        #[arg(long, allow_negative_numbers = true)]
        from: f64,
        /// Its last value.
        #[arg(long, allow_negative_numbers = true)]
        to: f64,
        /// About how many points a curve across the whole range has.
        #[arg(long, default_value_t = gallop_model::map::DEFAULT_POINTS)]
        points: usize,
        /// How many full analyses, evenly spaced over the range, find the curves.
        #[arg(long, default_value_t = gallop_model::map::DEFAULT_SEEDS)]
        seeds: usize,
        /// Assembler (default: generated when the trial set is in the catalogue).
        #[arg(long, value_enum)]
        assembler: Option<AssemblerKind>,
        /// Output format.
        #[arg(long, value_enum, default_value_t)]
        format: RowsFormat,
        /// Also write map.json, map.csv and map.svg into this folder.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Everything for one case, written to a folder: CSV and JSON data, SVG plots and a
    /// summary. Given several case files, each goes to a sub-folder named after its file, with
    /// an index `summary.txt` of all their critical speeds.
    Analyse {
        /// The case file(s).
        #[arg(required = true, num_args = 1..)]
        cases: Vec<PathBuf>,
        /// The output folder (created; files in it are replaced).
        #[arg(long)]
        out: PathBuf,
        /// Assembler (default: generated when the trial set is in the catalogue).
        #[arg(long, value_enum)]
        assembler: Option<AssemblerKind>,
    },
}
