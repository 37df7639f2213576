//! The TOML text of a case file (docs/case-files.md) read into a [`Case`], table by table:
//! private `Raw*` mirrors of the file's tables, each `#[serde(deny_unknown_fields)]`, so a
//! misspelt key is an error naming it; each table is then checked by the public type's
//! `validate` and the error names the dotted field (`cable.mass`) of any bad value.

use super::{Air, Cable, Case, CaseError, WindGrid, theta0_deg};
use crate::section::{Curve, Section, SectionCurves, SectionError, TableSection};
use crate::trial::TrialSet;
use crate::validate::InvalidValue;
use serde::de::{DeserializeOwned, MapAccess, Visitor, value::MapAccessDeserializer};
use serde::{Deserialize, Deserializer};
use std::fmt;
use std::marker::PhantomData;
use std::path::Path;

/// The case written in `text`, each table checked (the rules across tables are the caller's);
/// `base_dir` resolves a section table's path.
pub(super) fn parse(text: &str, base_dir: &Path) -> Result<Case, CaseError> {
    let raw: RawCase = toml::from_str(text).map_err(|e| syntax_error(&e, text))?;
    let cable = raw.cable.into_cable();
    cable.validate()?;
    let air = raw.air.unwrap_or_default().into_air();
    air.validate()?;
    let section = raw.section.build(base_dir)?;
    let trial = raw.galerkin.unwrap_or_default().build()?;
    let wind = raw.wind.unwrap_or_default().into_grid();
    wind.validate()?;
    Ok(Case {
        cable,
        air,
        section,
        trial,
        wind,
        path: None,
    })
}

/// The tables of a case file, for the messages about a table missing or misspelt.
const TABLES: [&str; 5] = ["cable", "air", "section", "galerkin", "wind"];

/// A TOML or schema error as one sentence: the source, the line, the enclosing table (when
/// the error is inside one) and the parser's message, which names the field: a missing or
/// unknown table is called a table (not a field of the table before it), a value of the
/// wrong type or an integer too large to read is named by its key, and Rust's type names
/// (`f64`, `i64`) read as "a number", "an integer".
fn syntax_error(error: &toml::de::Error, text: &str) -> CaseError {
    let mut message = error.message().trim().replace('\n', " ");
    if let Some(table) = quoted_after(&message, "missing field ")
        && TABLES.contains(&table)
    {
        return CaseError::Syntax {
            message: format!("the table [{table}] is missing"),
        };
    }
    let message = match error.span() {
        Some(span) if text.is_char_boundary(span.start) => {
            let start = span.start;
            let line = text[..start].matches('\n').count() + 1;
            let line_text = line_at(text, start).trim();
            if let Some(key) = key_without_value(text, start) {
                message = format!("`{key}` has no value");
            } else if let Some(unknown) = quoted_after(&message, "unknown field ")
                && line_text.starts_with('[')
            {
                let expected = TABLES.map(|t| format!("[{t}]")).join(", ");
                return CaseError::Syntax {
                    message: format!(
                        "line {line}: unknown table [{unknown}], expected one of {expected}"
                    ),
                };
            } else if let Some(key) = key_on_line(line_text) {
                if let Some(rest) = message.strip_prefix("invalid type: ") {
                    let rest = rest
                        .replace("expected f64", "expected a number")
                        .replace("expected i64", "expected an integer");
                    message = format!("`{key}` has the wrong type: {rest}");
                } else if message.contains("overflow") {
                    message = format!(
                        "`{key}` is an integer too large to be read (beyond ±{})",
                        i64::MAX
                    );
                } else if message == "duplicate key" {
                    message = format!("`{key}` is given twice");
                }
            }
            match enclosing_table(text, start) {
                Some(table) => format!("line {line} (in [{table}]): {message}"),
                None => format!("line {line}: {message}"),
            }
        }
        _ => message,
    };
    CaseError::Syntax { message }
}

/// The name in backquotes right after `prefix` at the start of `message`
/// (`` missing field `sag` `` → `sag`).
fn quoted_after<'m>(message: &'m str, prefix: &str) -> Option<&'m str> {
    let rest = message.strip_prefix(prefix)?.strip_prefix('`')?;
    rest.split_once('`').map(|(name, _)| name)
}

/// The line of `text` holding byte `offset`.
fn line_at(text: &str, offset: usize) -> &str {
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    &text[start..end]
}

/// The bare key of a `key = value` line, if it is one.
fn key_on_line(line: &str) -> Option<&str> {
    let (key, _) = line.split_once('=')?;
    let key = key.trim();
    let bare = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    bare.then_some(key)
}

/// The key of the line holding byte `offset` where that line is `key =` with nothing (or only
/// a comment) after the `=`: the parser then complains about quoting, which misleads.
fn key_without_value(text: &str, offset: usize) -> Option<&str> {
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let (key, value) = text[start..end].split_once('=')?;
    let value = value.split('#').next().unwrap_or("").trim();
    let key = key.trim();
    let bare = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    (value.is_empty() && bare).then_some(key)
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
        let shape_error = |value: &str, reason: &str| {
            CaseError::Invalid(InvalidValue {
                field: field.to_string(),
                value: value.to_string(),
                reason: reason.to_string(),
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
            (None, None) => Err(shape_error(
                "an empty table",
                "it must give exactly one of `polynomial` and `fourier`",
            )),
            (Some(_), Some(_)) => Err(shape_error(
                "a table with both `polynomial` and `fourier`",
                "it must give exactly one of the two",
            )),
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
