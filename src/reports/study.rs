//! `gallop study` (docs/cli.md): the first critical speeds at every point of a parameter grid.

use crate::assemblers::AssemblerKind;
use crate::output::{csv_number, csv_text};
use anyhow::Result;
use gallop_model::Parameter;
use serde::ser::{Serialize, SerializeMap, Serializer};

/// One point of a study: the values set on the case and its first critical speeds (m/s) with
/// and without `H` (docs/model.md §7): the first wind where stability is lost, and the first
/// after it where it is regained; `None` where there is none on the wind grid.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyRow {
    /// The parameters varied and their values at this point, in grid order.
    pub point: Vec<(Parameter, f64)>,
    /// First loss of stability with `H` (m/s).
    pub loses_with_h: Option<f64>,
    /// First regain after it with `H` (m/s).
    pub regains_with_h: Option<f64>,
    /// First loss of stability with `H` neglected (m/s).
    pub loses_without_h: Option<f64>,
    /// First regain after it with `H` neglected (m/s).
    pub regains_without_h: Option<f64>,
    /// The wind (m/s) where the path leaves the model within the grid, if it does (the
    /// analysis stops there).
    pub model_limit: Option<f64>,
    /// Why the point could not be analysed, if it could not (its speeds are then `None`).
    pub error: Option<String>,
}

/// JSON: one key per varied parameter (`sag`, `damping`, `theta0_deg`, …) with its value,
/// then the four speeds (`null`: none on the grid), `model_limit` (`null` where the grid is
/// inside the model) and `error` where there is one.
impl Serialize for StudyRow {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(None)?;
        for (parameter, value) in &self.point {
            map.serialize_entry(parameter.name(), value)?;
        }
        for (key, value) in SPEED_COLUMNS.iter().zip(self.speeds()) {
            map.serialize_entry(key, &value)?;
        }
        map.serialize_entry("model_limit", &self.model_limit)?;
        if let Some(error) = &self.error {
            map.serialize_entry("error", error)?;
        }
        map.end()
    }
}

/// The keys of the four speeds, in row order.
const SPEED_COLUMNS: [&str; 4] = [
    "loses_with_h",
    "regains_with_h",
    "loses_without_h",
    "regains_without_h",
];

impl StudyRow {
    /// The four speeds, in the order of [`SPEED_COLUMNS`].
    fn speeds(&self) -> [Option<f64>; 4] {
        [
            self.loses_with_h,
            self.regains_with_h,
            self.loses_without_h,
            self.regains_without_h,
        ]
    }
}

/// A whole study: its rows, in grid order (the first parameter outermost).
#[derive(Debug, Clone, PartialEq)]
pub struct StudyReport {
    /// The parameters varied, in grid order.
    pub parameters: Vec<Parameter>,
    /// One row per point.
    pub rows: Vec<StudyRow>,
    /// The assembler used at every point.
    pub assembler: AssemblerKind,
    /// A note for the user (the default assembler fell back to the reference), if any.
    pub note: Option<String>,
}

/// The CSV column of a parameter (`sag_m` carries its unit, as it always has).
fn column(parameter: Parameter) -> String {
    match parameter {
        Parameter::Sag => "sag_m".into(),
        other => other.name().into(),
    }
}

impl StudyReport {
    /// The rows as CSV: parameter columns, the four speeds (m/s, empty: none) and `error`.
    pub fn csv(&self) -> Result<String> {
        let mut header: Vec<String> = self.parameters.iter().map(|&p| column(p)).collect();
        header.extend(SPEED_COLUMNS.map(String::from));
        header.push("model_limit".into());
        header.push("error".into());
        csv_text(
            &header,
            self.rows.iter().map(|row| {
                row.point
                    .iter()
                    .map(|&(_, v)| csv_number(Some(v)))
                    .chain(row.speeds().map(csv_number))
                    .chain(std::iter::once(csv_number(row.model_limit)))
                    .chain(std::iter::once(row.error.clone().unwrap_or_default()))
            }),
        )
    }

    /// The rows as a readable table (speeds in m/s, `-` where there is none).
    pub fn table(&self) -> String {
        let mut out = String::new();
        for &p in &self.parameters {
            out += &format!("{:>12}", column(p));
        }
        for c in SPEED_COLUMNS {
            out += &format!(" {c:>17}");
        }
        out.push('\n');
        for row in &self.rows {
            for (_, v) in &row.point {
                out += &format!("{v:>12.4}");
            }
            for s in row.speeds() {
                match s {
                    Some(v) => out += &format!(" {v:>17.4}"),
                    None => out += &format!(" {:>17}", "-"),
                }
            }
            if let Some(limit) = row.model_limit {
                out += &format!("  (model's limit at {limit:.4} m/s)");
            }
            if let Some(e) = &row.error {
                out += &format!("  error: {e}");
            }
            out.push('\n');
        }
        out
    }
}
