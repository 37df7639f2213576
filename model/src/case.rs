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

use crate::section::{Curve, SectionCurves, TableSection};
use crate::section::{Section, SectionError};
use crate::trial::{TrialError, TrialSet};
use crate::validate::{self, InvalidValue};
use serde::de::{DeserializeOwned, MapAccess, Visitor, value::MapAccessDeserializer};
use serde::{Deserialize, Deserializer};
use std::fmt;
use std::marker::PhantomData;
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
    /// Reads and validates a case file (docs/cli.md); a section table path is relative to the
    /// directory of the file.
    pub fn from_path(path: &Path) -> Result<Case, CaseError> {
        let label = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| CaseError::Read {
            path: label.clone(),
            message: e.to_string(),
        })?;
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
        let raw: RawCase = toml::from_str(text).map_err(|e| syntax_error(&e, text, label))?;
        let cable = raw.cable.into_cable();
        cable.validate()?;
        let air = raw.air.unwrap_or_default().into_air();
        air.validate()?;
        let section = raw.section.build(base_dir)?;
        let trial = raw.galerkin.unwrap_or_default().build()?;
        let wind = raw.wind.unwrap_or_default().into_grid();
        wind.validate()?;
        let case = Case {
            cable,
            air,
            section,
            trial,
            wind,
            path: None,
        };
        case.validate_across_tables()?;
        Ok(case)
    }

    /// Every rule of docs/case-files.md on this case, table by table and across tables: what a
    /// case file must satisfy, checked again on a case built in code.
    pub fn validate(&self) -> Result<(), CaseError> {
        self.cable.validate()?;
        self.air.validate()?;
        self.section.validate()?;
        self.wind.validate()?;
        self.validate_across_tables()
    }

    /// The rules that involve two tables: the sag must exceed `m g l² / (8 EA)`, below which
    /// the no-wind tension `T0 = m g l² / (8 d0)` (docs/model.md §3.3) would stretch the cable
    /// by more than 100 %.
    fn validate_across_tables(&self) -> Result<(), CaseError> {
        let c = &self.cable;
        let taut = c.mass * self.air.gravity * c.span * c.span / (8.0 * c.ea);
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
    /// [`Parameter`]), validated by the same rules as a case file: a variant a study or a map
    /// analyses. The error names the case-file field of the first value refused.
    pub fn replace(&self, changes: &[(Parameter, f64)]) -> Result<Case, CaseError> {
        let mut case = self.clone();
        for &(parameter, value) in changes {
            parameter.set(&mut case, value)?;
        }
        case.validate()?;
        Ok(case)
    }
}

/// A number of a case that a study or a map may vary (docs/cli.md `study`, `map --vary`),
/// named as on the command line; values in the units of the case file (`theta0_deg` in
/// degrees).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
pub enum Parameter {
    /// `cable.sag`, the midspan sag with no wind `d0` (m).
    #[serde(rename = "sag")]
    Sag,
    /// `cable.damping`, the modal damping ratio `xi` (-).
    #[serde(rename = "damping")]
    Damping,
    /// `section.theta0_deg`, the section's rotation at no wind (degrees).
    #[serde(rename = "theta0_deg")]
    Theta0Deg,
    /// `cable.mass`, the mass per unit length `m` (kg/m).
    #[serde(rename = "mass")]
    Mass,
    /// `cable.span`, the span `l` (m).
    #[serde(rename = "span")]
    Span,
    /// `cable.EA` (N).
    #[serde(rename = "EA")]
    Ea,
    /// `cable.EI` (N m²).
    #[serde(rename = "EI")]
    Ei,
    /// `cable.GJ` (N m²).
    #[serde(rename = "GJ")]
    Gj,
    /// `cable.diameter` `D` (m).
    #[serde(rename = "diameter")]
    Diameter,
    /// `air.density` `rho_a` (kg/m³).
    #[serde(rename = "density")]
    Density,
}

impl Parameter {
    /// Every parameter, in the order of docs/cli.md.
    pub const ALL: [Parameter; 10] = [
        Parameter::Sag,
        Parameter::Damping,
        Parameter::Theta0Deg,
        Parameter::Mass,
        Parameter::Span,
        Parameter::Ea,
        Parameter::Ei,
        Parameter::Gj,
        Parameter::Diameter,
        Parameter::Density,
    ];

    /// The command-line name (`sag`, `theta0_deg`, `EA`, …).
    pub fn name(self) -> &'static str {
        match self {
            Parameter::Sag => "sag",
            Parameter::Damping => "damping",
            Parameter::Theta0Deg => "theta0_deg",
            Parameter::Mass => "mass",
            Parameter::Span => "span",
            Parameter::Ea => "EA",
            Parameter::Ei => "EI",
            Parameter::Gj => "GJ",
            Parameter::Diameter => "diameter",
            Parameter::Density => "density",
        }
    }

    /// The case-file field it sets (`cable.sag`, `section.theta0_deg`, `air.density`).
    pub fn field(self) -> &'static str {
        match self {
            Parameter::Sag => "cable.sag",
            Parameter::Damping => "cable.damping",
            Parameter::Theta0Deg => "section.theta0_deg",
            Parameter::Mass => "cable.mass",
            Parameter::Span => "cable.span",
            Parameter::Ea => "cable.EA",
            Parameter::Ei => "cable.EI",
            Parameter::Gj => "cable.GJ",
            Parameter::Diameter => "cable.diameter",
            Parameter::Density => "air.density",
        }
    }

    /// Its unit, for tables and plots (`m`, `deg`, `-` …).
    pub fn unit(self) -> &'static str {
        match self {
            Parameter::Sag | Parameter::Span | Parameter::Diameter => "m",
            Parameter::Damping => "-",
            Parameter::Theta0Deg => "deg",
            Parameter::Mass => "kg/m",
            Parameter::Ea => "N",
            Parameter::Ei | Parameter::Gj => "N m²",
            Parameter::Density => "kg/m³",
        }
    }

    /// Its value in `case`, in the units above.
    pub fn value(self, case: &Case) -> f64 {
        let c = &case.cable;
        match self {
            Parameter::Sag => c.sag,
            Parameter::Damping => c.damping,
            Parameter::Theta0Deg => case.section.theta0.to_degrees(),
            Parameter::Mass => c.mass,
            Parameter::Span => c.span,
            Parameter::Ea => c.ea,
            Parameter::Ei => c.ei,
            Parameter::Gj => c.gj,
            Parameter::Diameter => c.diameter,
            Parameter::Density => case.air.density,
        }
    }

    /// Sets it in `case` (`theta0_deg` checked here, since it is stored in radians; the rest
    /// by [`Case::validate`]).
    fn set(self, case: &mut Case, value: f64) -> Result<(), CaseError> {
        let c = &mut case.cable;
        match self {
            Parameter::Sag => c.sag = value,
            Parameter::Damping => c.damping = value,
            Parameter::Theta0Deg => {
                case.section.theta0 = theta0_deg(self.field(), value)?.to_radians();
            }
            Parameter::Mass => c.mass = value,
            Parameter::Span => c.span = value,
            Parameter::Ea => c.ea = value,
            Parameter::Ei => c.ei = value,
            Parameter::Gj => c.gj = value,
            Parameter::Diameter => c.diameter = value,
            Parameter::Density => case.air.density = value,
        }
        Ok(())
    }
}

impl std::str::FromStr for Parameter {
    type Err = String;

    /// The parameter of a command-line name; the error lists the names.
    fn from_str(name: &str) -> Result<Self, String> {
        Parameter::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Parameter::ALL.iter().map(|p| p.name()).collect();
                format!(
                    "`{name}` is not a parameter; expected one of {}",
                    names.join(", ")
                )
            })
    }
}

impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A TOML or schema error as one sentence: the source, the line, the enclosing table (when
/// the error is inside one) and the parser's message, which names the field.
fn syntax_error(error: &toml::de::Error, text: &str, label: &str) -> CaseError {
    let message = error.message().trim().replace('\n', " ");
    let message = match error.span() {
        Some(span) if text.is_char_boundary(span.start) => {
            let start = span.start;
            let line = text[..start].matches('\n').count() + 1;
            match enclosing_table(text, start) {
                Some(table) => format!("line {line} (in [{table}]): {message}"),
                None => format!("line {line}: {message}"),
            }
        }
        _ => message,
    };
    CaseError::Syntax {
        path: label.to_string(),
        message,
    }
}

/// The name of the last well-formed `[table]` header on or before the line holding byte
/// `offset`, if any.
fn enclosing_table(text: &str, offset: usize) -> Option<String> {
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    text[..line_end]
        .lines()
        .rev()
        .map(str::trim)
        .filter(|l| !l.starts_with("[["))
        .find_map(|l| {
            let (name, _) = l.strip_prefix('[')?.split_once(']')?;
            let name = name.trim();
            name.chars()
                .all(is_table_name_char)
                .then(|| name.to_string())
        })
}

/// A character that can appear in a table header's (possibly dotted or quoted) key; this
/// tells a header from a line of a multi-line array such as `[1.0, 2.0],`.
fn is_table_name_char(c: char) -> bool {
    c.is_alphanumeric() || "_-. \"'".contains(c)
}

/// A part of the file that must be written as a TOML table, never as an array: serde's
/// derived structs also accept a sequence of their fields in order, which would let
/// `cable = [267.0, 3.0, …]` or `drag = [[1.2]]` through outside the schema of docs/cli.md.
trait TableShape: DeserializeOwned {
    /// What the table looks like, for "expected …" messages.
    const EXPECTING: &'static str;
}

/// Deserialises a [`TableShape`] from a table only.
fn table_only<'de, D: Deserializer<'de>, T: TableShape>(deserializer: D) -> Result<T, D::Error> {
    /// Accepts a map and nothing else.
    struct TableVisitor<T>(PhantomData<T>);
    impl<'de, T: TableShape> Visitor<'de> for TableVisitor<T> {
        type Value = T;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(T::EXPECTING)
        }
        fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<T, A::Error> {
            T::deserialize(MapAccessDeserializer::new(map))
        }
    }
    deserializer.deserialize_map(TableVisitor(PhantomData))
}

/// [`table_only`] for an optional key (absent keys become `None` through `#[serde(default)]`).
fn optional_table_only<'de, D: Deserializer<'de>, T: TableShape>(
    deserializer: D,
) -> Result<Option<T>, D::Error> {
    table_only(deserializer).map(Some)
}

impl TableShape for RawCable {
    const EXPECTING: &'static str = "the table [cable]";
}

impl TableShape for RawAir {
    const EXPECTING: &'static str = "the table [air]";
}

impl TableShape for RawSection {
    const EXPECTING: &'static str = "the table [section]";
}

impl TableShape for RawGalerkin {
    const EXPECTING: &'static str = "the table [galerkin]";
}

impl TableShape for RawWind {
    const EXPECTING: &'static str = "the table [wind]";
}

impl TableShape for RawCurve {
    const EXPECTING: &'static str =
        "a curve `{ polynomial = [...] }` or `{ fourier = { cos = [...], sin = [...] } }`";
}

impl TableShape for RawFourier {
    const EXPECTING: &'static str = "a Fourier series `{ cos = [...], sin = [...] }`";
}

/// A whole case file as written (docs/cli.md).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    #[serde(deserialize_with = "table_only")]
    cable: RawCable,
    #[serde(default, deserialize_with = "optional_table_only")]
    air: Option<RawAir>,
    #[serde(deserialize_with = "table_only")]
    section: RawSection,
    #[serde(default, deserialize_with = "optional_table_only")]
    galerkin: Option<RawGalerkin>,
    #[serde(default, deserialize_with = "optional_table_only")]
    wind: Option<RawWind>,
}

/// `[cable]` as written (docs/cli.md).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCable {
    span: f64,
    sag: f64,
    mass: f64,
    #[serde(rename = "EA")]
    ea: f64,
    #[serde(rename = "EI")]
    ei: f64,
    #[serde(rename = "GJ")]
    gj: f64,
    diameter: f64,
    damping: f64,
    polar_inertia: Option<f64>,
}

impl RawCable {
    /// The cable as written (checked by [`Cable::validate`]).
    fn into_cable(self) -> Cable {
        Cable {
            span: self.span,
            sag: self.sag,
            mass: self.mass,
            ea: self.ea,
            ei: self.ei,
            gj: self.gj,
            diameter: self.diameter,
            damping: self.damping,
            polar_inertia: self.polar_inertia,
        }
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

/// `[air]` as written; each key defaults to docs/cli.md's value.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAir {
    #[serde(default = "default_density")]
    density: f64,
    #[serde(default = "default_gravity")]
    gravity: f64,
}

fn default_density() -> f64 {
    Air::default().density
}

fn default_gravity() -> f64 {
    Air::default().gravity
}

impl Default for RawAir {
    fn default() -> Self {
        Self {
            density: default_density(),
            gravity: default_gravity(),
        }
    }
}

impl RawAir {
    /// The air as written (checked by [`Air::validate`]).
    fn into_air(self) -> Air {
        Air {
            density: self.density,
            gravity: self.gravity,
        }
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

/// `[section]` as written (docs/cli.md).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSection {
    name: String,
    theta0_deg: f64,
    #[serde(default, deserialize_with = "optional_table_only")]
    drag: Option<RawCurve>,
    #[serde(default, deserialize_with = "optional_table_only")]
    lift: Option<RawCurve>,
    table: Option<String>,
}

/// `{ polynomial = [...] }` or `{ fourier = { cos = [...], sin = [...] } }`: a table with
/// exactly one of the two keys (checked in [`RawCurve::build`], which names the field).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCurve {
    polynomial: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "optional_table_only")]
    fourier: Option<RawFourier>,
}

/// `fourier = { cos = [...], sin = [...] }`, each optional (not both: checked later).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFourier {
    cos: Option<Vec<f64>>,
    sin: Option<Vec<f64>>,
}

impl RawCurve {
    /// The curve; `field` (`section.drag`) names it when it has neither or both of
    /// `polynomial` and `fourier`, or a `fourier` with neither `cos` nor `sin`.
    fn build(self, field: &str) -> Result<Curve, CaseError> {
        let shape_error = |value: &str| {
            CaseError::Invalid(InvalidValue {
                field: field.to_string(),
                value: value.to_string(),
                reason: "it must give exactly one of `polynomial` and `fourier`".to_string(),
            })
        };
        match (self.polynomial, self.fourier) {
            (Some(c), None) => Ok(Curve::Polynomial(c)),
            (
                None,
                Some(RawFourier {
                    cos: None,
                    sin: None,
                }),
            ) => Err(CaseError::Section(SectionError::EmptyCurve {
                field: format!("{field}.fourier"),
            })),
            (None, Some(RawFourier { cos, sin })) => Ok(Curve::Fourier {
                cos: cos.unwrap_or_default(),
                sin: sin.unwrap_or_default(),
            }),
            (None, None) => Err(shape_error("an empty table")),
            (Some(_), Some(_)) => Err(shape_error("a table with both")),
        }
    }
}

impl RawSection {
    /// The section: analytic (`drag` and `lift`) or tabulated (`table`, relative to
    /// `base_dir`), never both; `theta0_deg` finite and in `[−180, 180]`, stored in radians.
    fn build(self, base_dir: &Path) -> Result<Section, CaseError> {
        if self.name.trim().is_empty() {
            return Err(
                InvalidValue::text("section.name", &self.name, "it must name the section").into(),
            );
        }
        let theta0_deg = theta0_deg("section.theta0_deg", self.theta0_deg)?;
        let curves = match (self.drag, self.lift, self.table) {
            (Some(drag), Some(lift), None) => SectionCurves::Analytic {
                drag: drag.build("section.drag")?,
                lift: lift.build("section.lift")?,
            },
            (None, None, Some(table)) if table.trim().is_empty() => {
                return Err(
                    InvalidValue::text("section.table", &table, "it must name a CSV file").into(),
                );
            }
            (None, None, Some(table)) => {
                let path = base_dir.join(&table);
                let label = path.display().to_string();
                SectionCurves::Table(TableSection::from_csv_path(&path, &label)?)
            }
            (drag, lift, table) => return Err(section_shape_error(drag, lift, table)),
        };
        let section = Section {
            name: self.name,
            theta0: theta0_deg.to_radians(),
            curves,
        };
        section.validate()?;
        Ok(section)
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

/// The error for a `[section]` that is neither exactly (`drag`, `lift`) nor exactly `table`.
fn section_shape_error(
    drag: Option<RawCurve>,
    lift: Option<RawCurve>,
    table: Option<String>,
) -> CaseError {
    let problem = match (drag.is_some(), lift.is_some(), table.is_some()) {
        (_, _, true) => {
            "gives both `table` and a `drag` or `lift` curve, but must give one or the other"
        }
        (false, false, false) => {
            "gives neither `drag` and `lift` nor `table`, but must give one of them"
        }
        (true, false, false) => "gives `drag` without `lift`, but an analytic section needs both",
        _ => "gives `lift` without `drag`, but an analytic section needs both",
    };
    CaseError::SectionShape {
        problem: problem.to_string(),
    }
}

/// `[galerkin]` as written; each key defaults to the basic set {sym1; w1}.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGalerkin {
    #[serde(default = "default_in_plane")]
    in_plane: Vec<String>,
    #[serde(default = "default_out_of_plane")]
    out_of_plane: Vec<i64>,
}

fn default_in_plane() -> Vec<String> {
    vec!["sym1".into()]
}

fn default_out_of_plane() -> Vec<i64> {
    vec![1]
}

impl Default for RawGalerkin {
    fn default() -> Self {
        Self {
            in_plane: default_in_plane(),
            out_of_plane: default_out_of_plane(),
        }
    }
}

impl RawGalerkin {
    /// The trial set, by [`TrialSet::from_case_fields`] (names and indices checked there).
    fn build(self) -> Result<TrialSet, CaseError> {
        Ok(TrialSet::from_case_fields(
            &self.in_plane,
            &self.out_of_plane,
        )?)
    }
}

/// `[wind]` as written; each key defaults to docs/cli.md's value.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWind {
    #[serde(default = "default_wind_from")]
    from: f64,
    #[serde(default = "default_wind_to")]
    to: f64,
    #[serde(default = "default_wind_step")]
    step: f64,
}

fn default_wind_from() -> f64 {
    WindGrid::default().from
}

fn default_wind_to() -> f64 {
    WindGrid::default().to
}

fn default_wind_step() -> f64 {
    WindGrid::default().step
}

impl Default for RawWind {
    fn default() -> Self {
        Self {
            from: default_wind_from(),
            to: default_wind_to(),
            step: default_wind_step(),
        }
    }
}

impl RawWind {
    /// The grid as written (checked by [`WindGrid::validate`]).
    fn into_grid(self) -> WindGrid {
        WindGrid {
            from: self.from,
            to: self.to,
            step: self.step,
        }
    }
}

impl WindGrid {
    /// The rules of docs/case-files.md `[wind]`: `0 ≤ from ≤ to`, `step > 0`, all finite, at
    /// most [`MAX_WIND_POINTS`] speeds.
    pub fn validate(&self) -> Result<(), CaseError> {
        let from = validate::non_negative("wind.from", self.from)?;
        let to = validate::finite("wind.to", self.to)?;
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
