//! Case files (docs/cli.md): the TOML description of one problem, parsed strictly (unknown fields
//! are errors) and validated (every bad value named in one sentence).
//!
//! Parsing goes through private `Raw*` mirrors of the file's tables, each
//! `#[serde(deny_unknown_fields)]`, so a misspelt key is an error naming it; validation then
//! turns them into the public types, naming the dotted field (`cable.mass`) of any bad value.
//!
//! Choices where docs/cli.md is silent (documented here, tested in `tests/case_files.rs`):
//! - inside the optional tables `[air]`, `[galerkin]` and `[wind]`, each key is optional too
//!   and takes its documented default (docs/case-files.md);
//! - integers are accepted wherever a real number is expected (`span = 267`);
//! - the sag must satisfy `0 < sag ≤ MAX_SAG_RATIO · span` ([`MAX_SAG_RATIO`] = 1/4, where
//!   the parabola's slope at the supports reaches 45°);
//! - `damping` may be zero; `theta0_deg` may be −180 or 180;
//! - the section's `name` must not be empty.

mod file;
mod parameter;

pub use parameter::Parameter;

use crate::section::{Section, SectionError};
use crate::trial::{TrialError, TrialSet};
use crate::validate::{self, InvalidValue};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Largest accepted `sag / span` (-): 1/4.
///
/// The reduced model is built on the shallow (parabolic) cable of paper §3: constant tension
/// `T` along the span, curvature `kappa = 8 d / l²`, parabolic compatibility (docs/model.md §3.3). The
/// parabola `y = 4 d s (l − s) / l²` has slope `4 d / l` at the supports; at `d / l = 1/4`
/// that slope is 45°, the supports' tension is `√2` times the mid-span tension, and the
/// premise "tension constant along the span" is wrong by 40 %: beyond it the model has no
/// meaning, so it is an error. Between the paper's own limit of validity
/// (`delta = 8 d / l > 0.5`, i.e. `d / l > 1/16`) and this bound the state layer warns
/// (docs/model.md §3.4) but computes.
pub const MAX_SAG_RATIO: f64 = 0.25;

/// Largest number of wind speeds a grid may hold (docs/cli.md wind grid; a guard against a
/// mistyped `step`).
pub const MAX_WIND_POINTS: f64 = 1.0e6;

/// The cable of docs/model.md §1 (`[cable]` of a case file), SI units.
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
    /// Polar inertia `J1` of the section (kg m), used by the complete model (docs/model.md
    /// §8); `None` when the case file does not give it ([`Cable::polar_inertia`] then assumes
    /// a solid circular section).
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

/// The wind grid `U_i = from + i·step`, `i = 0 ..= floor((to − from)/step + 1e-9)` (docs/cli.md).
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

/// One problem: cable, air, section, trial set and wind grid (docs/cli.md).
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
    #[error("case file {path}: {message}")]
    Read {
        /// The file.
        path: String,
        /// Why, as the end of the sentence ("the file cannot be read (…)", "the file is
        /// larger than …").
        message: String,
    },
    /// The TOML is malformed or has an unknown or missing field.
    #[error("{message}")]
    Syntax {
        /// The parser's message, naming the line, the table and the field.
        message: String,
    },
    /// An error of the case file `path` (its text, or a value in it).
    #[error("case file {path}: {error}")]
    InFile {
        /// The file, as given.
        path: String,
        /// What is wrong in it (part of this message, so not a separate source).
        error: Box<CaseError>,
    },
    /// A field has an invalid value (its dotted name, e.g. `cable.mass`, the value and the
    /// rule).
    #[error(transparent)]
    Invalid(#[from] InvalidValue),
    /// Both or neither of (`drag` and `lift`) and `table` are given, or only one curve.
    #[error("`section` {problem}")]
    SectionShape {
        /// What is wrong with the combination of keys.
        problem: String,
    },
    /// A section could not be built.
    #[error(transparent)]
    Section(#[from] SectionError),
    /// A trial set is invalid.
    #[error(transparent)]
    Trial(#[from] TrialError),
}

/// The polar inertia `J1` the complete model uses (docs/model.md §8) and whether it was
/// assumed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolarInertia {
    /// `J1` (kg m).
    pub value: f64,
    /// True when the case file does not give `polar_inertia` and `J1 = m D² / 8` (a solid
    /// circular section of the cable's mass and diameter) was assumed; ice off the axis makes
    /// the real value larger.
    pub assumed: bool,
}

/// Largest axial stiffness `EA` (N) accepted: the Irvine parameter `lambda²`, proportional to
/// `EA`, stays finite (an `EA` of 1e308 made the path's first solve fail without naming it).
pub const MAX_EA: f64 = 1e100;

/// Whether [`Case::validate_with`] checks the section's curves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Curves {
    /// Checked, as in a case file.
    Checked,
    /// Not checked again: those of a case already validated, which no parameter changes.
    Unchanged,
}

impl Cable {
    /// `J1` of this cable (docs/model.md §8): `polar_inertia` when given, else `m D² / 8`,
    /// marked as assumed.
    pub fn polar_inertia(&self) -> PolarInertia {
        match self.polar_inertia {
            Some(value) => PolarInertia {
                value,
                assumed: false,
            },
            None => PolarInertia {
                value: self.mass * self.diameter * self.diameter / 8.0,
                assumed: true,
            },
        }
    }

    /// The paper's sample cable (§6; docs/model.md §1) with mass `mass` (kg/m) and no-wind sag `sag`
    /// (m): `l = 267 m`, `EA = 29.7e6 N`, `EI = 2100 N m²`, `GJ = 159 N m²`, `D = 0.0281 m`,
    /// `xi = 0.0044`, `J1 = 1.686e-4 kg m` (docs/model.md §8).
    pub fn sample(mass: f64, sag: f64) -> Cable {
        Cable {
            span: 267.0,
            sag,
            mass,
            ea: 29.7e6,
            ei: 2100.0,
            gj: 159.0,
            diameter: 0.0281,
            damping: 0.0044,
            polar_inertia: Some(1.686e-4),
        }
    }
}

impl Case {
    /// The sample cable ([`Cable::sample`]) with `section`, default air, the basic trial set
    /// {sym1; w1} and the default wind grid: the paper's cases, built in code.
    pub fn sample(section: Section, mass: f64, sag: f64) -> Case {
        Case {
            cable: Cable::sample(mass, sag),
            air: Air::default(),
            section,
            trial: TrialSet::basic(),
            wind: WindGrid::default(),
            path: None,
        }
    }
    /// The text of the case file `path`, read up to [`crate::bounded_read::CASE_FILE_LIMIT`]
    /// bytes.
    pub fn read_text(path: &Path) -> Result<String, CaseError> {
        crate::bounded_read::read_text(path, crate::bounded_read::CASE_FILE_LIMIT).map_err(|e| {
            CaseError::Read {
                path: path.display().to_string(),
                message: e.describe("a case file"),
            }
        })
    }

    /// Reads and validates a case file (docs/cli.md); a section table path is relative to the
    /// directory of the file.
    pub fn from_path(path: &Path) -> Result<Case, CaseError> {
        let label = path.display().to_string();
        let text = Self::read_text(path)?;
        let base_dir = match path.parent() {
            Some(dir) if !dir.as_os_str().is_empty() => dir,
            _ => Path::new("."),
        };
        let mut case = Self::from_toml_str(&text, base_dir, &label)?;
        case.path = Some(path.to_path_buf());
        Ok(case)
    }

    /// Parses and validates case-file text (docs/cli.md); `base_dir` resolves a section table's
    /// path and `label` names the source in messages. The returned case has `path = None`.
    pub fn from_toml_str(text: &str, base_dir: &Path, label: &str) -> Result<Case, CaseError> {
        let in_file = |error: CaseError| CaseError::InFile {
            path: label.to_string(),
            error: Box::new(error),
        };
        let case = file::parse(text, base_dir).map_err(in_file)?;
        case.validate_across_tables().map_err(in_file)?;
        Ok(case)
    }

    /// Every rule of docs/case-files.md on this case, table by table and across tables: what a
    /// case file must satisfy, checked again on a case built in code.
    pub fn validate(&self) -> Result<(), CaseError> {
        self.validate_with(Curves::Checked)
    }

    /// [`Case::validate`], with the section's curves checked or not: a [`Parameter`] never
    /// changes them (only the cable, the air and `theta0`), so a variant of a case has the
    /// curves it was made from, and checking a Fourier drag over the full turn again at every
    /// point of a map or a study would cost more than the analysis.
    fn validate_with(&self, curves: Curves) -> Result<(), CaseError> {
        self.cable.validate()?;
        self.air.validate()?;
        self.section.validate_angle()?;
        if curves == Curves::Checked {
            self.section.validate_curves()?;
        }
        self.wind.validate()?;
        self.validate_across_tables()
    }

    /// The rules that involve two tables: the sag must exceed `m g l² / (8 EA)`, below which
    /// the no-wind tension `T0 = m g l² / (8 d0)` (docs/model.md §3.3) would stretch the cable
    /// by more than 100 %.
    pub(crate) fn validate_across_tables(&self) -> Result<(), CaseError> {
        let c = &self.cable;
        let taut = c.mass * self.air.gravity * c.span * c.span / (8.0 * c.ea);
        if !taut.is_finite() {
            return Err(InvalidValue::new(
                "cable.sag",
                c.sag,
                format!(
                    "the bound m g l² / (8 EA) it must exceed overflows, with cable.mass {} kg/m, air.gravity {} m/s², cable.span {} m and cable.EA {} N far outside any cable",
                    validate::number(c.mass),
                    validate::number(self.air.gravity),
                    validate::number(c.span),
                    validate::number(c.ea)
                ),
            )
            .into());
        }
        if c.sag.partial_cmp(&taut) != Some(std::cmp::Ordering::Greater) {
            return Err(InvalidValue::new(
                "cable.sag",
                c.sag,
                format!(
                    "it must be more than m g l² / (8 EA) = {} m, below which the no-wind tension would stretch the cable by more than 100 %",
                    validate::number(taut)
                ),
            )
            .into());
        }
        Ok(())
    }

    /// This case with `changes` applied (each parameter set to its value, in the units of
    /// [`Parameter`]), validated by the same rules as a case file (but for the section's
    /// curves, which no parameter changes: they stay those of `self`): a variant a study or a
    /// map analyses. The error names the case-file field of the first value refused.
    pub fn replace(&self, changes: &[(Parameter, f64)]) -> Result<Case, CaseError> {
        let mut case = self.clone();
        for &(parameter, value) in changes {
            parameter.set(&mut case, value)?;
        }
        case.validate_with(Curves::Unchanged)?;
        Ok(case)
    }

    /// Sets `parameter` to `value` in place, validated as [`Case::replace`] does; on an error
    /// the case is left as it was (for a caller that varies one parameter many times).
    pub fn set(&mut self, parameter: Parameter, value: f64) -> Result<(), CaseError> {
        let before = (self.cable.clone(), self.air, self.section.theta0);
        let result = parameter
            .set(self, value)
            .and_then(|()| self.validate_with(Curves::Unchanged));
        if result.is_err() {
            (self.cable, self.air, self.section.theta0) = before;
        }
        result
    }
}

impl Cable {
    /// The rules of docs/case-files.md `[cable]`: every stiffness, length and mass positive
    /// and finite; `0 ≤ damping < 1`; `sag ≤ MAX_SAG_RATIO · span`; `polar_inertia`, when
    /// given, positive. (The sag's lower bound depends on gravity: [`Case::validate`].)
    pub fn validate(&self) -> Result<(), CaseError> {
        let span = validate::positive("cable.span", self.span)?;
        let sag = validate::positive("cable.sag", self.sag)?;
        if sag > MAX_SAG_RATIO * span {
            return Err(InvalidValue::new(
                "cable.sag",
                sag,
                format!(
                    "it must be at most {MAX_SAG_RATIO} times cable.span ({} m), beyond which the parabolic cable model does not hold",
                    validate::number(span)
                ),
            )
            .into());
        }
        validate::positive("cable.mass", self.mass)?;
        validate::positive("cable.EA", self.ea)?;
        validate::within(
            "cable.EA",
            self.ea,
            0.0,
            MAX_EA,
            "it must be at most 1e100 N, beyond which the Irvine parameter lambda² overflows (real cables are below 1e12 N)",
        )?;
        validate::positive("cable.EI", self.ei)?;
        validate::positive("cable.GJ", self.gj)?;
        validate::positive("cable.diameter", self.diameter)?;
        validate::damping_ratio("cable.damping", self.damping)?;
        if let Some(j1) = self.polar_inertia {
            validate::positive("cable.polar_inertia", j1)?;
        }
        Ok(())
    }
}

impl Air {
    /// The rules of docs/case-files.md `[air]`: density and gravity positive and finite.
    pub fn validate(&self) -> Result<(), CaseError> {
        validate::positive("air.density", self.density)?;
        validate::positive("air.gravity", self.gravity)?;
        Ok(())
    }
}

impl WindGrid {
    /// The rules of docs/case-files.md `[wind]`: `0 ≤ from ≤ to ≤ 1000 m/s`
    /// ([`validate::MAX_WIND`]), `step > 0`, all finite, at most [`MAX_WIND_POINTS`] speeds.
    pub fn validate(&self) -> Result<(), CaseError> {
        let from = validate::non_negative("wind.from", self.from)?;
        let to = validate::finite("wind.to", self.to)?;
        if to > validate::MAX_WIND {
            validate::wind_speed("wind.to", to)?;
        }
        let step = validate::positive("wind.step", self.step)?;
        if to < from {
            return Err(InvalidValue::new(
                "wind.to",
                to,
                format!(
                    "it must not be below wind.from ({} m/s)",
                    validate::number(from)
                ),
            )
            .into());
        }
        let points = ((to - from) / step + 1e-9).floor() + 1.0;
        if points > MAX_WIND_POINTS {
            return Err(InvalidValue::new(
                "wind.step",
                step,
                format!(
                    "the grid from {} to {} m/s would hold {} speeds, more than {MAX_WIND_POINTS}",
                    validate::number(from),
                    validate::number(to),
                    validate::number(points)
                ),
            )
            .into());
        }
        Ok(())
    }
}

/// `theta0` in degrees if it is finite and in `[−180, 180]` (docs/case-files.md
/// `[section]`); `field` names it (`section.theta0_deg`, or a command-line option).
pub fn theta0_deg(field: &str, value: f64) -> Result<f64, InvalidValue> {
    validate::within(
        field,
        value,
        -180.0,
        180.0,
        "it must lie between -180 and 180 degrees",
    )
}
