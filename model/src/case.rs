//! Case files (SPEC §10): the TOML description of one problem, parsed strictly (unknown fields
//! are errors) and validated (every bad value named in one sentence).
//!
//! Parsing goes through private `Raw*` mirrors of the file's tables, each
//! `#[serde(deny_unknown_fields)]`, so a misspelt key is an error naming it; validation then
//! turns them into the public types, naming the dotted field (`cable.mass`) of any bad value.
//!
//! Choices where SPEC §10 is silent (documented here, tested in `tests/case_files.rs`):
//! - inside the optional tables `[air]`, `[galerkin]` and `[wind]`, each key is optional too
//!   and takes its SPEC default;
//! - integers are accepted wherever a real number is expected (`span = 267`);
//! - the sag must satisfy `0 < sag ≤ MAX_SAG_RATIO · span` ([`MAX_SAG_RATIO`] = 1/4, where
//!   the parabola's slope at the supports reaches 45°);
//! - `damping` may be zero; `theta0_deg` may be −180 or 180;
//! - the section's `name` must not be empty.

use crate::section::{Curve, SectionCurves, TableSection};
use crate::section::{Section, SectionError};
use crate::trial::{TrialError, TrialSet};
use serde::de::{DeserializeOwned, MapAccess, Visitor, value::MapAccessDeserializer};
use serde::{Deserialize, Deserializer};
use std::fmt;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Largest accepted `sag / span` (-): 1/4.
///
/// The reduced model is built on the shallow (parabolic) cable of paper §3: constant tension
/// `T` along the span, curvature `kappa = 8 d / l²`, parabolic compatibility (SPEC §3.3). The
/// parabola `y = 4 d s (l − s) / l²` has slope `4 d / l` at the supports; at `d / l = 1/4`
/// that slope is 45°, the supports' tension is `√2` times the mid-span tension, and the
/// premise "tension constant along the span" is wrong by 40 %: beyond it the model has no
/// meaning, so it is an error. Between the paper's own limit of validity
/// (`delta = 8 d / l > 0.5`, i.e. `d / l > 1/16`) and this bound the state layer warns
/// (SPEC §3.4) but computes.
pub const MAX_SAG_RATIO: f64 = 0.25;

/// Largest number of wind speeds a grid may hold (SPEC §10 wind grid; a guard against a
/// mistyped `step`).
pub const MAX_WIND_POINTS: f64 = 1.0e6;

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

impl Cable {
    /// The paper's sample cable (§6; SPEC §1) with mass `mass` (kg/m) and no-wind sag `sag`
    /// (m): `l = 267 m`, `EA = 29.7e6 N`, `EI = 2100 N m²`, `GJ = 159 N m²`, `D = 0.0281 m`,
    /// `xi = 0.0044`, default polar inertia.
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
            polar_inertia: None,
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
    /// Reads and validates a case file (SPEC §10); a section table path is relative to the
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

    /// Parses and validates case-file text (SPEC §10); `base_dir` resolves a section table's
    /// path and `label` names the source in messages. The returned case has `path = None`.
    pub fn from_toml_str(text: &str, base_dir: &Path, label: &str) -> Result<Case, CaseError> {
        let raw: RawCase = toml::from_str(text).map_err(|e| syntax_error(&e, text, label))?;
        Ok(Case {
            cable: raw.cable.validate()?,
            air: raw.air.unwrap_or_default().validate()?,
            section: raw.section.build(base_dir)?,
            trial: raw.galerkin.unwrap_or_default().build()?,
            wind: raw.wind.unwrap_or_default().validate()?,
            path: None,
        })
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

/// An `Invalid` error for `field` holding `value`.
fn invalid(field: &str, value: f64, reason: &str) -> CaseError {
    CaseError::Invalid {
        field: field.to_string(),
        value: value.to_string(),
        reason: reason.to_string(),
    }
}

/// `value` if it is finite, else the error naming `field`.
fn finite(field: &str, value: f64) -> Result<f64, CaseError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(field, value, "it must be a finite number"))
    }
}

/// `value` if it is finite and `> 0`, else the error naming `field`.
fn positive(field: &str, value: f64) -> Result<f64, CaseError> {
    if finite(field, value)? > 0.0 {
        Ok(value)
    } else {
        Err(invalid(field, value, "it must be positive"))
    }
}

/// A part of the file that must be written as a TOML table, never as an array: serde's
/// derived structs also accept a sequence of their fields in order, which would let
/// `cable = [267.0, 3.0, …]` or `drag = [[1.2]]` through outside the schema of SPEC §10.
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

/// A whole case file as written (SPEC §10).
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

/// `[cable]` as written (SPEC §10).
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
    /// Every stiffness, length and mass positive and finite; `0 ≤ damping < 1`;
    /// `sag / span ≤ MAX_SAG_RATIO`; `polar_inertia`, when given, positive.
    fn validate(self) -> Result<Cable, CaseError> {
        let span = positive("cable.span", self.span)?;
        let sag = positive("cable.sag", self.sag)?;
        if sag > MAX_SAG_RATIO * span {
            return Err(invalid(
                "cable.sag",
                sag,
                &format!(
                    "it must be at most {MAX_SAG_RATIO} times cable.span ({span} m), beyond which the parabolic cable model does not hold"
                ),
            ));
        }
        let damping = finite("cable.damping", self.damping)?;
        if !(0.0..1.0).contains(&damping) {
            return Err(invalid(
                "cable.damping",
                damping,
                "it must be a damping ratio, at least 0 and less than 1",
            ));
        }
        Ok(Cable {
            span,
            sag,
            mass: positive("cable.mass", self.mass)?,
            ea: positive("cable.EA", self.ea)?,
            ei: positive("cable.EI", self.ei)?,
            gj: positive("cable.GJ", self.gj)?,
            diameter: positive("cable.diameter", self.diameter)?,
            damping,
            polar_inertia: self
                .polar_inertia
                .map(|j1| positive("cable.polar_inertia", j1))
                .transpose()?,
        })
    }
}

/// `[air]` as written; each key defaults to SPEC §10's value.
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
    /// Density and gravity positive and finite.
    fn validate(self) -> Result<Air, CaseError> {
        Ok(Air {
            density: positive("air.density", self.density)?,
            gravity: positive("air.gravity", self.gravity)?,
        })
    }
}

/// `[section]` as written (SPEC §10).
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
        let shape_error = |value: &str| CaseError::Invalid {
            field: field.to_string(),
            value: value.to_string(),
            reason: "it must give exactly one of `polynomial` and `fourier`".to_string(),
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
            return Err(CaseError::Invalid {
                field: "section.name".into(),
                value: format!("{:?}", self.name),
                reason: "it must name the section".into(),
            });
        }
        let theta0_deg = finite("section.theta0_deg", self.theta0_deg)?;
        if !(-180.0..=180.0).contains(&theta0_deg) {
            return Err(invalid(
                "section.theta0_deg",
                theta0_deg,
                "it must lie between -180 and 180 degrees",
            ));
        }
        let curves = match (self.drag, self.lift, self.table) {
            (Some(drag), Some(lift), None) => SectionCurves::Analytic {
                drag: drag.build("section.drag")?,
                lift: lift.build("section.lift")?,
            },
            (None, None, Some(table)) if table.trim().is_empty() => {
                return Err(CaseError::Invalid {
                    field: "section.table".into(),
                    value: format!("{table:?}"),
                    reason: "it must name a CSV file".into(),
                });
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

/// `[wind]` as written; each key defaults to SPEC §10's value.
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
    /// `0 ≤ from ≤ to`, `step > 0`, all finite, at most [`MAX_WIND_POINTS`] speeds.
    fn validate(self) -> Result<WindGrid, CaseError> {
        let from = finite("wind.from", self.from)?;
        let to = finite("wind.to", self.to)?;
        let step = positive("wind.step", self.step)?;
        if from < 0.0 {
            return Err(invalid("wind.from", from, "wind speeds must be at least 0"));
        }
        if to < from {
            return Err(invalid(
                "wind.to",
                to,
                &format!("it must not be below wind.from ({from} m/s)"),
            ));
        }
        let points = ((to - from) / step + 1e-9).floor() + 1.0;
        if points > MAX_WIND_POINTS {
            return Err(invalid(
                "wind.step",
                step,
                &format!(
                    "the grid from {from} to {to} m/s would hold {points} speeds, more than {MAX_WIND_POINTS}"
                ),
            ));
        }
        Ok(WindGrid { from, to, step })
    }
}
