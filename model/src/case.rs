//! Case files (SPEC §10): the TOML description of one problem, parsed strictly (unknown fields
//! are errors) and validated (every bad value named in one sentence).
//!
//! OWNER: sections/case helper. Types fixed; parsing and validation to be written.

use crate::section::{Section, SectionError};
use crate::trial::{TrialError, TrialSet};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The cable of SPEC §1 (`[cable]` of a case file), SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Cable {
    /// Span (chord length) `l` (m).
    pub span: f64,
    /// Midspan sag with no wind `d0` (m).
    pub sag: f64,
    /// Mass per unit length `m`, ice included (kg/m).
    pub mass: f64,
    /// Axial stiffness `EA` (N).
    pub ea: f64,
    /// Bending stiffness `EI` (N m²).
    pub ei: f64,
    /// Torsional stiffness `GJ` (N m²).
    pub gj: f64,
    /// Diameter `D`, the aerodynamic reference length of eq. (20) (m).
    pub diameter: f64,
    /// Modal structural damping ratio `xi` of every mode (-).
    pub damping: f64,
    /// Polar inertia `J1` of the section (kg m), used by the complete model (SPEC §8); `None`
    /// means the default `1.5e-2 · GJ · m / T0`.
    pub polar_inertia: Option<f64>,
}

/// Air and gravity (`[air]`, optional).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Air {
    /// Air density `rho_a` (kg/m³), default 1.225.
    pub density: f64,
    /// Gravity `g` (m/s²), default 9.81.
    pub gravity: f64,
}

impl Default for Air {
    fn default() -> Self {
        Self {
            density: 1.225,
            gravity: 9.81,
        }
    }
}

/// The wind grid `U_i = from + i·step`, `i = 0 ..= floor((to − from)/step + 1e-9)` (SPEC §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindGrid {
    /// First wind speed (m/s).
    pub from: f64,
    /// Last wind speed, reached within `1e-9` steps (m/s).
    pub to: f64,
    /// Step (m/s), positive.
    pub step: f64,
}

impl Default for WindGrid {
    fn default() -> Self {
        Self {
            from: 0.0,
            to: 25.0,
            step: 0.1,
        }
    }
}

impl WindGrid {
    /// The wind speeds of the grid, in increasing order.
    pub fn speeds(&self) -> Vec<f64> {
        let count = ((self.to - self.from) / self.step + 1e-9).floor() as usize;
        (0..=count)
            .map(|i| self.from + i as f64 * self.step)
            .collect()
    }
}

/// One problem: cable, air, section, trial set and wind grid (SPEC §10).
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The cable.
    pub cable: Cable,
    /// Air and gravity.
    pub air: Air,
    /// The aerodynamic section with its `theta0`.
    pub section: Section,
    /// The Galerkin trial set (default {sym1; w1}).
    pub trial: TrialSet,
    /// The wind grid of sweeps (default 0 to 25 m/s, step 0.1).
    pub wind: WindGrid,
    /// The file it was read from, if any.
    pub path: Option<PathBuf>,
}

/// An error in a case file: one sentence naming the field or value at fault.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum CaseError {
    /// The file could not be read.
    #[error("cannot read case file {path}: {message}")]
    Read {
        /// The file.
        path: String,
        /// The OS error.
        message: String,
    },
    /// The TOML is malformed or has an unknown or missing field.
    #[error("case file {path}: {message}")]
    Syntax {
        /// The file.
        path: String,
        /// The parser's message, naming the field.
        message: String,
    },
    /// A field has an invalid value.
    #[error("`{field}` is {value}: {reason}")]
    Invalid {
        /// The dotted field name, e.g. `cable.mass`.
        field: String,
        /// The value, as written.
        value: String,
        /// What it must be.
        reason: String,
    },
    /// A section could not be built.
    #[error(transparent)]
    Section(#[from] SectionError),
    /// A trial set is invalid.
    #[error(transparent)]
    Trial(#[from] TrialError),
}

impl Case {
    /// Reads and validates a case file; a section table path is relative to the file.
    pub fn from_path(path: &Path) -> Result<Case, CaseError> {
        todo!("read {}", path.display())
    }

    /// Parses and validates case-file text; `base_dir` resolves a section table's path and
    /// `label` names the source in messages.
    pub fn from_toml_str(text: &str, base_dir: &Path, label: &str) -> Result<Case, CaseError> {
        todo!(
            "parse {label} ({} bytes) relative to {}",
            text.len(),
            base_dir.display()
        )
    }
}
