//! Studies (docs/cli.md `study`): the first critical speeds of a case over a grid of its
//! parameters, one row per point, the points analysed in parallel (rayon). Two or more
//! parameters make their cartesian product, the first listed outermost.

use crate::assemblers::{self, AssemblerKind};
use crate::reports::study::{StudyReport, StudyRow};
use anyhow::{Context, Result, bail};
use gallop_model::analysis::CaseAnalysis;
use gallop_model::stability::Circulatory;
use gallop_model::{Assembler, Case, Parameter};
use rayon::prelude::*;

/// One point of a study grid (each parameter with its value) and the case there.
pub type Variant = (Vec<(Parameter, f64)>, Case);

/// The values of each varied parameter, in the order given.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StudyGrid {
    /// Each parameter with its values (units of [`Parameter`]).
    pub axes: Vec<(Parameter, Vec<f64>)>,
}

impl StudyGrid {
    /// The variants of `case` at every point of the grid, each validated as a case file would
    /// be ([`Case::replace`]); the first value refused is an error naming the option and the
    /// case-file field.
    pub fn variants(&self, case: &Case) -> Result<Vec<Variant>> {
        if self.axes.iter().all(|(_, values)| values.is_empty()) {
            bail!("give at least one of --sag, --damping or --theta0 (comma-separated values)");
        }
        for (parameter, values) in &self.axes {
            for &value in values {
                case.replace(&[(*parameter, value)]).with_context(|| {
                    format!(
                        "--{} {}",
                        option_name(*parameter),
                        gallop_model::validate::number(value)
                    )
                })?;
            }
        }
        let mut points: Vec<Vec<(Parameter, f64)>> = vec![Vec::new()];
        for (parameter, values) in self.axes.iter().filter(|(_, v)| !v.is_empty()) {
            points = points
                .into_iter()
                .flat_map(|point| {
                    values.iter().map(move |&v| {
                        let mut next = point.clone();
                        next.push((*parameter, v));
                        next
                    })
                })
                .collect();
        }
        points
            .into_iter()
            .map(|point| {
                let variant = case.replace(&point).context("a point of the study grid")?;
                Ok((point, variant))
            })
            .collect()
    }
}

/// The command-line option of a study parameter (`--sag`, `--theta0`).
fn option_name(parameter: Parameter) -> &'static str {
    match parameter {
        Parameter::Theta0Deg => "theta0",
        other => other.name(),
    }
}

/// The study of `case` over `grid` with the assembler `asked` for (default as
/// [`assemblers::choose`]): one row per point, in grid order; a point whose analysis fails
/// carries its sentence in `error`.
pub fn run(case: &Case, grid: &StudyGrid, asked: Option<AssemblerKind>) -> Result<StudyReport> {
    let variants = grid.variants(case)?;
    let chosen = assemblers::choose(&case.trial, asked)?;
    let assembler: &(dyn Assembler + Send + Sync) = chosen.assembler.as_ref();
    let rows = variants
        .par_iter()
        .map(|(point, variant)| row(variant, assembler, point.clone()))
        .collect();
    Ok(StudyReport {
        parameters: grid
            .axes
            .iter()
            .filter(|(_, v)| !v.is_empty())
            .map(|(p, _)| *p)
            .collect(),
        rows,
        assembler: chosen.kind,
        note: chosen.note,
    })
}

/// The row of one point (`point`: the values set on `case`, in grid order; empty for a case
/// on its own): its first loss of stability and the regain after it, with and without `H`; a
/// failed analysis is the row's `error`, not an error.
pub fn row(case: &Case, assembler: &dyn Assembler, point: Vec<(Parameter, f64)>) -> StudyRow {
    let analyse = || -> Result<([Option<f64>; 4], Option<f64>)> {
        let analysis = CaseAnalysis::new(case, assembler)?;
        let mut speeds = [None; 4];
        for (i, circulatory) in Circulatory::BOTH.into_iter().enumerate() {
            let a = analysis.analyse(circulatory, &|| {})?;
            speeds[2 * i] = a.first_loss().map(|h| h.wind);
            speeds[2 * i + 1] = a.first_regain().map(|h| h.wind);
        }
        Ok((speeds, analysis.path().limit().map(|l| l.wind)))
    };
    let (speeds, model_limit, error) = match analyse() {
        Ok((speeds, limit)) => (speeds, limit, None),
        Err(e) => ([None; 4], None, Some(format!("{e:#}"))),
    };
    let [
        loses_with_h,
        regains_with_h,
        loses_without_h,
        regains_without_h,
    ] = speeds;
    StudyRow {
        point,
        loses_with_h,
        regains_with_h,
        loses_without_h,
        regains_without_h,
        model_limit,
        error,
    }
}
