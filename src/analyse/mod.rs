//! `gallop analyse` (docs/cli.md): everything for one case as CSV, JSON and SVG files plus a
//! `summary.txt`, written all-or-nothing; several cases go to one sub-folder each, with an
//! index `summary.txt`.

mod complete_files;
mod files;
mod html;

use crate::assemblers::{self, AssemblerKind};
use crate::output::json_text;
use crate::output_dir::OutputDir;
use crate::progress::{self, Progress};
use crate::reports::critical::CriticalReport;
use crate::reports::summary;
use crate::reports::sweep::SweepRow;
use anyhow::Result;
use gallop_model::analysis::{Analysis, CaseAnalysis, PathStream};
use gallop_model::modes::mode_shape;
use gallop_model::path::WindPoint;
use gallop_model::stability::Circulatory;
use gallop_model::{Case, Matrices};
use std::path::Path;

/// Samples along the span in mode-shape files.
const MODE_POINTS: usize = 201;

/// Writes the analysis of one case into `out`, or of several into sub-folders of `out` named
/// after their files with an index `summary.txt`; nothing is written unless every case
/// succeeds. Notes for the user (an assembler fallback) are returned, not printed.
pub fn run(cases: &[Case], out: &Path, asked: Option<AssemblerKind>) -> Result<Vec<String>> {
    let mut notes = Vec::new();
    if let [case] = cases {
        let folder = case_folder(case, asked, &mut notes)?;
        folder.files.commit(out)?;
        return Ok(notes);
    }
    let names: Vec<String> = cases.iter().map(folder_name).collect();
    for (i, name) in names.iter().enumerate() {
        if let Some(j) = names[..i].iter().position(|other| other == name) {
            let source = |case: &Case| {
                case.path
                    .as_ref()
                    .map_or_else(|| "(in memory)".to_string(), |p| p.display().to_string())
            };
            anyhow::bail!(
                "the case files {} and {} would both be written to {}: give them different file names",
                source(&cases[j]),
                source(&cases[i]),
                out.join(name).display()
            );
        }
    }
    let mut folders = Vec::with_capacity(cases.len());
    let mut reports = Vec::with_capacity(cases.len());
    let mut index = String::from(
        "gallop analyse: critical speeds of every case (details in each folder's summary.txt)\n\n",
    );
    for (case, name) in cases.iter().zip(names) {
        let folder = case_folder(case, asked, &mut notes)?;
        index += &format!("== {name}\n{}\n", folder.critical.table());
        folders.push((name.clone(), folder.files));
        reports.push((name, folder.critical));
    }
    let mut top = OutputDir::new();
    top.add("summary.txt", index);
    let links: Vec<(String, &CriticalReport)> =
        reports.iter().map(|(n, r)| (n.clone(), r)).collect();
    top.add("index.html", html::index(&links));
    for (name, files) in folders {
        top.add_folder(&name, files);
    }
    top.commit(out)?;
    Ok(notes)
}

/// The files that the folder of one case may hold (docs/cli.md `analyse`); one of these that
/// an analysis does not write (the mode plot of a crossing that is gone) is left from an
/// earlier run and removed.
fn is_case_file(name: &str) -> bool {
    const FIXED: [&str; 15] = [
        "path.csv",
        "sweep.csv",
        "sweep_no_circulatory.csv",
        "critical.json",
        "circulatory.csv",
        "swing.svg",
        "tension.svg",
        "max_re.svg",
        "circulatory.svg",
        "modes.csv",
        "complete.json",
        "complete_polar_inertia.csv",
        "complete_critical_vs_j1.svg",
        "summary.txt",
        "index.html",
    ];
    let mode_plot = |name: &str| {
        name.strip_prefix("mode_")
            .and_then(|rest| rest.strip_suffix(".svg"))
            .and_then(|rest| rest.split_once('_'))
            .is_some_and(|(index, kind)| {
                !index.is_empty()
                    && index.bytes().all(|b| b.is_ascii_digit())
                    && matches!(kind, "loses" | "regains")
            })
    };
    let complete_plot = |name: &str| {
        let Some(stem) = name.strip_suffix(".svg") else {
            return false;
        };
        let component = |rest: &str, allowed: &[&str]| allowed.contains(&rest);
        let profiles = ["w", "theta", "kappa2"];
        stem.strip_prefix("complete_static_")
            .is_some_and(|r| component(r, &profiles))
            || stem
                .strip_prefix("complete_mode_1_")
                .or_else(|| stem.strip_prefix("complete_mode_2_"))
                .is_some_and(|r| component(r, &profiles))
            || stem
                .strip_prefix("complete_critical_mode_")
                .is_some_and(|r| component(r, &["v", "w", "theta"]))
    };
    FIXED.contains(&name) || mode_plot(name) || complete_plot(name)
}

/// The sub-folder of a case: its file's stem.
fn folder_name(case: &Case) -> String {
    case.path
        .as_ref()
        .and_then(|p| p.file_stem())
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "case".into())
}

/// The files of one case's folder and its critical-speed report.
pub struct CaseFolder {
    /// The files, not yet written.
    pub files: OutputDir,
    /// The critical speeds with and without `H`.
    pub critical: CriticalReport,
}

/// `gallop critical`'s report of `case` with the assembler `chosen`, with the sensitivities
/// of every crossing when `sensitivities` is set.
pub fn critical_report(
    case: &Case,
    chosen: &assemblers::Chosen,
    sensitivities: bool,
) -> Result<CriticalReport> {
    let [with, without] = analyse_both_streaming(case, chosen)?;
    let mut report = CriticalReport::new(case, chosen.kind, &with, &without);
    if sensitivities {
        report.add_sensitivities(case, chosen.assembler.as_ref(), &with, &without)?;
    }
    Ok(report)
}

/// `gallop complete`'s report of `case` at `wind` (m/s) with the static load `load` (N/m;
/// default the drag there), the Galerkin side with the assembler `chosen`.
pub fn complete_report(
    case: &Case,
    chosen: &assemblers::Chosen,
    wind: f64,
    load: Option<f64>,
) -> Result<crate::reports::complete::CompleteReport> {
    let analysis = CaseAnalysis::new(case, chosen.assembler.as_ref())?;
    let [with, without] = analyse_both(&analysis)?;
    let study = gallop_complete::study::CompleteStudy::new(case, wind, load, &with, &without)?;
    Ok(crate::reports::complete::CompleteReport::new(
        &study,
        case,
        chosen.kind,
    ))
}

/// The analysis of `case` with and without `H`, with a progress bar on a terminal.
pub fn analyse_both(analysis: &CaseAnalysis<'_>) -> Result<[Analysis; 2]> {
    let run = |circulatory| -> Result<Analysis> {
        let bar = Progress::new(analysis.winds().len() as u64, progress::label(circulatory));
        Ok(analysis.analyse(circulatory, &|| bar.step())?)
    };
    Ok([run(Circulatory::Kept)?, run(Circulatory::Neglected)?])
}

/// The analysis of `case` with and without `H` in one pass over its path, keeping none of
/// its sweep ([`PathStream`]: memory independent of the number of wind speeds), with a
/// progress bar on a terminal.
pub fn analyse_both_streaming(case: &Case, chosen: &assemblers::Chosen) -> Result<[Analysis; 2]> {
    let stream = PathStream::new(case, chosen.assembler.as_ref())?;
    let bar = Progress::new(
        2 * stream.winds().len() as u64,
        "sweep (with H and H neglected)",
    );
    let result = stream.analyse::<anyhow::Error>(&Circulatory::BOTH, &|| bar.step(), None);
    match <[Analysis; 2]>::try_from(result?) {
        Ok(both) => Ok(both),
        Err(_) => anyhow::bail!("the analysis did not return one result per setting of H"),
    }
}

/// Every file of the analysis of one case.
pub fn case_folder(
    case: &Case,
    asked: Option<AssemblerKind>,
    notes: &mut Vec<String>,
) -> Result<CaseFolder> {
    let chosen = assemblers::choose(&case.trial, asked)?;
    notes.extend(chosen.note.clone());
    let analysis = CaseAnalysis::new(case, chosen.assembler.as_ref())?;
    let [with, without] = analyse_both(&analysis)?;
    let path = analysis.path();
    let (points, matrices): (Vec<&WindPoint>, Vec<&Matrices>) = path.grid().unzip();
    let mut critical = CriticalReport::new(case, chosen.kind, &with, &without);
    critical.add_sensitivities(case, chosen.assembler.as_ref(), &with, &without)?;

    let mut files = OutputDir::new().owning(is_case_file);
    files.add("path.csv", files::path_csv(case, &points)?);
    files.add("sweep.csv", SweepRow::csv(&SweepRow::rows(&with))?);
    files.add(
        "sweep_no_circulatory.csv",
        SweepRow::csv(&SweepRow::rows(&without))?,
    );
    files.add("critical.json", json_text(&critical)?);
    let circulatory = files::circulatory_table(case, &points, &matrices);
    files.add("circulatory.csv", circulatory.csv()?);
    files.add(
        "swing.svg",
        files::path_plot(&points, "Swing of the cable plane", "phi (deg)", |p| {
            p.state.phi.to_degrees()
        })
        .to_svg()?,
    );
    files.add(
        "tension.svg",
        files::path_plot(&points, "Prestress", "T (N)", |p| p.state.tension).to_svg()?,
    );
    files.add("max_re.svg", files::max_re_plot(&with, &without).to_svg()?);
    files.add("circulatory.svg", circulatory.plot().to_svg()?);

    let mut modes = Vec::with_capacity(with.critical.len());
    for (i, h) in with.critical.iter().enumerate() {
        let (Some(leg), false) = (h.leg, h.mode.is_empty()) else {
            continue; // a fold: a static change, with no mode of the Galerkin model
        };
        let point = path.point_on_leg(leg, h.wind)?;
        let shape = mode_shape(&case.trial, &point.inputs, &h.mode, MODE_POINTS)?;
        files.add(
            &format!("mode_{}_{}.svg", i + 1, h.kind),
            files::mode_plot(h, &shape).to_svg()?,
        );
        modes.push((i + 1, h, shape));
    }
    files.add("modes.csv", files::modes_csv(&modes)?);
    let complete = complete_files::add_files(&mut files, case, chosen.kind, &with, &without)?;
    let folds = path.path().folds().len();
    let text = summary::summary(
        case,
        chosen.kind,
        &points,
        folds,
        &critical,
        &complete,
        &files,
    );
    let page = html::CasePage {
        name: &folder_name(case),
        critical: &critical,
        summary: &text,
        complete: &complete,
    }
    .html(&files);
    files.add("summary.txt", text);
    files.add("index.html", page);
    Ok(CaseFolder { files, critical })
}
