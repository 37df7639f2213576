//! `gallop study CASE --sag … --damping … --theta0 …` (issue 5): the critical wind speeds of
//! SPEC §7 over a grid of case parameters, one row per point, the points analysed in parallel
//! (rayon). Two or three parameters given make their cartesian product (sag outermost).

use super::{emit, print_json};
use crate::assemblers;
use crate::cli::{AssemblerChoice, Format};
use anyhow::{Result, bail};
use gallop_model::analysis::PathMatrices;
use gallop_model::stability::{self, Analysis, CrossingKind};
use gallop_model::{Case, GeneratedAssembler, ModelError};
use rayon::prelude::*;
use serde::Serialize;

/// The parameter grids of a study: each list empty when that parameter stays the case's.
#[derive(Debug, Clone, Default)]
pub struct StudyGrid {
    /// Midspan sags `d0` with no wind (m).
    pub sag: Vec<f64>,
    /// Modal structural damping ratios `xi` (-).
    pub damping: Vec<f64>,
    /// Section rotations `theta0` at no wind (deg).
    pub theta0_deg: Vec<f64>,
}

/// One point of the grid: the values set on the case (`None`: the case's own).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StudyPoint {
    /// Midspan sag `d0` (m), when varied.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sag: Option<f64>,
    /// Damping ratio `xi` (-), when varied.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<f64>,
    /// `theta0` (deg), when varied.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub theta0_deg: Option<f64>,
}

/// One output row: the point and its first critical speeds (m/s) with and without `H`
/// (SPEC §7): the first wind where stability is lost, and the first after it where it is
/// regained; `None` where there is none on the wind grid. `error` is the sentence of a
/// point whose analysis failed (its speeds are then `None`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyRow {
    /// The parameter values of the point.
    #[serde(flatten)]
    pub point: StudyPoint,
    /// First loss of stability with `H` (m/s).
    pub loses_with_h: Option<f64>,
    /// First regain after it with `H` (m/s).
    pub regains_with_h: Option<f64>,
    /// First loss of stability with `H` neglected (m/s).
    pub loses_without_h: Option<f64>,
    /// First regain after it with `H` neglected (m/s).
    pub regains_without_h: Option<f64>,
    /// Why the point could not be analysed, if it could not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// Prints one row per grid point of `grid` over `case`.
pub fn run(
    case: &Case,
    grid: &StudyGrid,
    choice: Option<AssemblerChoice>,
    format: Format,
) -> Result<()> {
    let points = grid_points(grid)?;
    let choice = resolve_choice(case, choice);
    let rows: Vec<StudyRow> = points
        .par_iter()
        .map(|point| study_row(case, *point, choice))
        .collect();
    match format {
        Format::Json => print_json(&rows),
        Format::Csv => emit(&csv(grid, &rows)?),
        Format::Table => emit(&table(grid, &rows)),
    }
}

/// The assembler choice, resolved once (so a default fallback is noted once, not per point).
fn resolve_choice(case: &Case, choice: Option<AssemblerChoice>) -> Option<AssemblerChoice> {
    match choice {
        Some(c) => Some(c),
        None if GeneratedAssembler::has_kernel(&case.trial) => Some(AssemblerChoice::Generated),
        None => {
            eprintln!(
                "gallop: note: no generated kernel for the trial set {}; using the quadrature reference assembler",
                case.trial
            );
            Some(AssemblerChoice::Reference)
        }
    }
}

/// Checks each list and forms their cartesian product (sag, then damping, then theta0).
pub fn grid_points(grid: &StudyGrid) -> Result<Vec<StudyPoint>> {
    if grid.sag.is_empty() && grid.damping.is_empty() && grid.theta0_deg.is_empty() {
        bail!("give at least one of --sag, --damping or --theta0 (comma-separated values)");
    }
    for &d in &grid.sag {
        if !(d.is_finite() && d > 0.0) {
            bail!("--sag {d} is invalid: each sag must be a finite number > 0 m");
        }
    }
    for &xi in &grid.damping {
        if !(xi.is_finite() && (0.0..1.0).contains(&xi)) {
            bail!("--damping {xi} is invalid: each damping ratio must be a number in [0, 1)");
        }
    }
    for &t in &grid.theta0_deg {
        if !t.is_finite() {
            bail!("--theta0 {t} is invalid: each theta0 must be a finite angle in degrees");
        }
    }
    let or_case = |v: &[f64]| -> Vec<Option<f64>> {
        if v.is_empty() {
            vec![None]
        } else {
            v.iter().copied().map(Some).collect()
        }
    };
    let mut points = Vec::new();
    for &sag in &or_case(&grid.sag) {
        for &damping in &or_case(&grid.damping) {
            for &theta0_deg in &or_case(&grid.theta0_deg) {
                points.push(StudyPoint {
                    sag,
                    damping,
                    theta0_deg,
                });
            }
        }
    }
    Ok(points)
}

/// The case with a point's values set.
fn case_at(case: &Case, point: StudyPoint) -> Case {
    let mut case = case.clone();
    if let Some(sag) = point.sag {
        case.cable.sag = sag;
    }
    if let Some(xi) = point.damping {
        case.cable.damping = xi;
    }
    if let Some(t) = point.theta0_deg {
        case.section.theta0 = t.to_radians();
    }
    case
}

/// The row of one point (its error, if any, in the row).
fn study_row(case: &Case, point: StudyPoint, choice: Option<AssemblerChoice>) -> StudyRow {
    let empty = |error: Option<String>| StudyRow {
        point,
        loses_with_h: None,
        regains_with_h: None,
        loses_without_h: None,
        regains_without_h: None,
        error,
    };
    match analyse_point(&case_at(case, point), choice) {
        Ok((with, without)) => {
            let (loses_with_h, regains_with_h) = first_loss_and_regain(&with);
            let (loses_without_h, regains_without_h) = first_loss_and_regain(&without);
            StudyRow {
                loses_with_h,
                regains_with_h,
                loses_without_h,
                regains_without_h,
                ..empty(None)
            }
        }
        Err(e) => empty(Some(format!("{e:#}"))),
    }
}

/// The analyses with and without `H` of one case.
fn analyse_point(case: &Case, choice: Option<AssemblerChoice>) -> Result<(Analysis, Analysis)> {
    let assembler = assemblers::choose(&case.trial, choice)?;
    let winds = case.wind.speeds();
    let path = PathMatrices::new(case, assembler.as_ref(), &winds)?;
    let run = |with_h| {
        stability::analyse_with::<ModelError, _>(&winds, with_h, |u, out| {
            path.matrices_into(u, out)
        })
    };
    Ok((run(true)?, run(false)?))
}

/// The first `loses` (m/s) and the first `regains` after it.
fn first_loss_and_regain(analysis: &Analysis) -> (Option<f64>, Option<f64>) {
    let loses = analysis
        .critical
        .iter()
        .find(|c| c.kind == CrossingKind::Loses)
        .map(|c| c.wind);
    let regains = loses.and_then(|u| {
        analysis
            .critical
            .iter()
            .find(|c| c.kind == CrossingKind::Regains && c.wind > u)
            .map(|c| c.wind)
    });
    (loses, regains)
}

/// The varied parameters' column names, in row order.
fn parameter_columns(grid: &StudyGrid) -> Vec<&'static str> {
    let mut columns = Vec::new();
    if !grid.sag.is_empty() {
        columns.push("sag_m");
    }
    if !grid.damping.is_empty() {
        columns.push("damping");
    }
    if !grid.theta0_deg.is_empty() {
        columns.push("theta0_deg");
    }
    columns
}

/// The varied parameters' values of a row, in column order.
fn parameter_values(point: &StudyPoint) -> Vec<f64> {
    [point.sag, point.damping, point.theta0_deg]
        .into_iter()
        .flatten()
        .collect()
}

/// The speed columns of a row, empty where there is none.
fn speeds(row: &StudyRow) -> [Option<f64>; 4] {
    [
        row.loses_with_h,
        row.regains_with_h,
        row.loses_without_h,
        row.regains_without_h,
    ]
}

const SPEED_COLUMNS: [&str; 4] = [
    "loses_with_h",
    "regains_with_h",
    "loses_without_h",
    "regains_without_h",
];

/// The rows as CSV: parameter columns, the four speeds (m/s, empty: none) and `error`.
fn csv(grid: &StudyGrid, rows: &[StudyRow]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<&str> = parameter_columns(grid);
    header.extend(SPEED_COLUMNS);
    header.push("error");
    w.write_record(&header)?;
    for row in rows {
        let mut record: Vec<String> = parameter_values(&row.point)
            .iter()
            .map(|v| v.to_string())
            .collect();
        record.extend(
            speeds(row)
                .iter()
                .map(|s| s.map(|v| v.to_string()).unwrap_or_default()),
        );
        record.push(row.error.clone().unwrap_or_default());
        w.write_record(&record)?;
    }
    Ok(String::from_utf8(w.into_inner()?)?)
}

/// The rows as a readable table (speeds in m/s, `-` where there is none).
fn table(grid: &StudyGrid, rows: &[StudyRow]) -> String {
    let mut out = String::new();
    for c in parameter_columns(grid) {
        out += &format!("{c:>12}");
    }
    for c in SPEED_COLUMNS {
        out += &format!(" {c:>17}");
    }
    out.push('\n');
    for row in rows {
        for v in parameter_values(&row.point) {
            out += &format!("{v:>12.4}");
        }
        for s in speeds(row) {
            match s {
                Some(v) => out += &format!(" {v:>17.4}"),
                None => out += &format!(" {:>17}", "-"),
            }
        }
        if let Some(e) = &row.error {
            out += &format!("  error: {e}");
        }
        out.push('\n');
    }
    out
}
