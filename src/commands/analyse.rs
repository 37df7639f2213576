//! `gallop analyse CASE --out DIR` (SPEC §10): everything for one case as CSV, JSON and SVG
//! files plus a `summary.txt`, written all-or-nothing.

use super::analysis::CaseAnalysis;
use crate::assemblers;
use crate::cli::AssemblerChoice;
use crate::output_dir::OutputDir;
use crate::plot::{Plot, Series, Stroke};
use crate::report::{CriticalReport, SweepRow};
use anyhow::Result;
use gallop_model::analysis::WindPoint;
use gallop_model::modes::{ModeShape, mode_shape};
use gallop_model::stability::{Analysis, HopfPoint};
use gallop_model::trial;
use gallop_model::{Case, Matrices};
use std::path::Path;

/// Samples along the span in mode-shape files.
const MODE_POINTS: usize = 201;

/// Writes the analysis of one case into `out`, or of several into sub-folders of `out` named
/// after their files with an index `summary.txt`; nothing is written unless every case
/// succeeds.
pub fn run(cases: &[Case], out: &Path, choice: Option<AssemblerChoice>) -> Result<()> {
    if let [case] = cases {
        return analyse_case(case, choice)?.0.commit(out);
    }
    let mut folders = Vec::with_capacity(cases.len());
    let mut index = String::from(
        "gallop analyse: critical speeds of every case (details in each folder's summary.txt)\n\n",
    );
    for case in cases {
        let name = folder_name(case);
        let (files, report) = analyse_case(case, choice)?;
        index += &format!("== {name}\n{}\n", report.table());
        folders.push((name, files));
    }
    let mut top = OutputDir::new();
    top.add("summary.txt", index);
    for (name, files) in folders {
        files.commit(&out.join(&name))?;
    }
    top.commit(out)
}

/// The sub-folder of a case: its file's stem.
fn folder_name(case: &Case) -> String {
    case.path
        .as_ref()
        .and_then(|p| p.file_stem())
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "case".into())
}

/// Every file of the analysis of one case, and its critical-speed report.
fn analyse_case(
    case: &Case,
    choice: Option<AssemblerChoice>,
) -> Result<(OutputDir, CriticalReport)> {
    let assembler = assemblers::choose(&case.trial, choice)?;
    let analysis = CaseAnalysis::new(case, assembler.as_ref())?;
    let with = analysis.analyse(true)?;
    let without = analysis.analyse(false)?;
    let points = analysis.path.points();
    let report = CriticalReport::new(case, assembler.name(), &with, &without);

    let mut files = OutputDir::new();
    files.add("path.csv", path_csv(case, points)?);
    files.add(
        "sweep.csv",
        SweepRow::csv(&SweepRow::rows(points, &with.sweep))?,
    );
    files.add(
        "sweep_no_circulatory.csv",
        SweepRow::csv(&SweepRow::rows(points, &without.sweep))?,
    );
    files.add("critical.json", serde_json::to_string_pretty(&report)?);
    let circulatory = circulatory_table(case, points, analysis.path.grid_matrices());
    files.add("circulatory.csv", circulatory.csv()?);

    files.add(
        "swing.svg",
        path_plot(points, "Swing of the cable plane", "phi (deg)", |p| {
            p.state.phi.to_degrees()
        })
        .to_svg()?,
    );
    files.add(
        "tension.svg",
        path_plot(points, "Prestress", "T (N)", |p| p.state.tension).to_svg()?,
    );
    files.add("max_re.svg", max_re_plot(&with, &without).to_svg()?);
    files.add("circulatory.svg", circulatory.plot().to_svg()?);

    let mut modes_csv = String::from("point,wind,kind,s,v_re,v_im,w_re,w_im,theta_re,theta_im\n");
    for (i, h) in with.critical.iter().enumerate() {
        let point = analysis.path.point_at(h.wind)?;
        let shape = mode_shape(&case.trial, &point.inputs, &h.mode, MODE_POINTS)?;
        append_mode_csv(&mut modes_csv, i + 1, h, &shape);
        files.add(
            &format!("mode_{}_{}.svg", i + 1, h.kind.as_str()),
            mode_plot(h, &shape).to_svg()?,
        );
    }
    files.add("modes.csv", modes_csv);
    let complete = super::complete::add_files(&mut files, case, assembler.name(), &with, &without)?;
    let summary = summary(case, assembler.name(), points, &report, &complete, &files);
    files.add("summary.txt", summary);
    Ok((files, report))
}

/// `path.csv`: the reference state and the trial-function frequencies along the grid.
fn path_csv(case: &Case, points: &[WindPoint]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let functions = case.trial.functions();
    let mut header: Vec<String> = [
        "wind", "phi_deg", "tension", "load", "kappa", "sag", "lambda2", "delta", "tau",
    ]
    .map(String::from)
    .to_vec();
    header.extend(functions.iter().map(|f| format!("omega_{f}")));
    w.write_record(&header)?;
    for p in points {
        let s = &p.state;
        let mut rec: Vec<String> = [
            s.wind,
            s.phi.to_degrees(),
            s.tension,
            s.load,
            s.kappa,
            s.sag,
            s.lambda2,
            s.delta,
            s.tau,
        ]
        .iter()
        .map(f64::to_string)
        .collect();
        rec.extend(
            functions
                .iter()
                .map(|&f| trial::omega(f, &p.inputs).to_string()),
        );
        w.write_record(&rec)?;
    }
    Ok(String::from_utf8(
        w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?,
    )?)
}

fn path_plot(points: &[WindPoint], title: &str, y: &str, f: impl Fn(&WindPoint) -> f64) -> Plot {
    Plot {
        title: title.into(),
        x_label: "wind speed U (m/s)".into(),
        y_label: y.into(),
        series: vec![Series::new(
            y,
            points.iter().map(|p| (p.state.wind, f(p))).collect(),
            Stroke::Solid,
        )],
        zero_line: false,
    }
}

fn max_re_plot(with: &Analysis, without: &Analysis) -> Plot {
    let curve = |a: &Analysis| {
        a.sweep
            .iter()
            .map(|s| (s.wind, s.max_re))
            .collect::<Vec<_>>()
    };
    Plot {
        title: "Largest real part of the eigenvalues".into(),
        x_label: "wind speed U (m/s)".into(),
        y_label: "max Re lambda (1/s)".into(),
        series: vec![
            Series::new("with circulatory matrix H", curve(with), Stroke::Solid),
            Series::new("H neglected", curve(without), Stroke::Dashed),
        ],
        zero_line: true,
    }
}

/// The non-zero columns of `H` (the out-of-plane columns: `H_vw`, `H_ww`, SPEC §6) along the
/// grid; for a {1; 1} set these are Appendix C's `h12`, `h22` in this project's sign.
struct CirculatoryTable {
    names: Vec<String>,
    winds: Vec<f64>,
    values: Vec<Vec<f64>>,
}

fn circulatory_table(case: &Case, points: &[WindPoint], matrices: &[Matrices]) -> CirculatoryTable {
    let functions = case.trial.functions();
    let m = case.trial.in_plane.len();
    let dim = functions.len();
    let entries: Vec<(usize, usize)> = (0..dim)
        .flat_map(|r| (m..dim).map(move |c| (r, c)))
        .collect();
    let names = entries
        .iter()
        .map(|&(r, c)| {
            if dim < 10 {
                format!("h{}{} H[{},{}]", r + 1, c + 1, functions[r], functions[c])
            } else {
                format!("H[{},{}]", functions[r], functions[c])
            }
        })
        .collect();
    let values = matrices
        .iter()
        .map(|mats| entries.iter().map(|&(r, c)| mats.h[(r, c)]).collect())
        .collect();
    CirculatoryTable {
        names,
        winds: points.iter().map(|p| p.state.wind).collect(),
        values,
    }
}

impl CirculatoryTable {
    fn csv(&self) -> Result<String> {
        let mut w = csv::Writer::from_writer(Vec::new());
        let header: Vec<String> = std::iter::once("wind".to_string())
            .chain(
                self.names
                    .iter()
                    .map(|n| n.split(' ').next_back().unwrap_or(n).to_string()),
            )
            .collect();
        w.write_record(&header)?;
        for (u, row) in self.winds.iter().zip(&self.values) {
            w.write_record(std::iter::once(u.to_string()).chain(row.iter().map(f64::to_string)))?;
        }
        Ok(String::from_utf8(
            w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?,
        )?)
    }

    fn plot(&self) -> Plot {
        let series = self
            .names
            .iter()
            .enumerate()
            .filter(|(j, _)| self.values.iter().any(|r| r[*j] != 0.0))
            .map(|(j, name)| {
                Series::new(
                    name.clone(),
                    self.winds
                        .iter()
                        .zip(&self.values)
                        .map(|(&u, r)| (u, r[j]))
                        .collect(),
                    Stroke::Solid,
                )
            })
            .collect();
        Plot {
            title: "Circulatory matrix H (twist coupling), SPEC §6 sign".into(),
            x_label: "wind speed U (m/s)".into(),
            y_label: "H entry (N/m)".into(),
            series,
            zero_line: true,
        }
    }
}

fn append_mode_csv(out: &mut String, index: usize, h: &HopfPoint, shape: &ModeShape) {
    for i in 0..shape.s.len() {
        let (v, w, t) = (shape.v[i], shape.w[i], shape.theta[i]);
        out.push_str(&format!(
            "{index},{},{},{},{},{},{},{},{},{}\n",
            h.wind,
            h.kind.as_str(),
            shape.s[i],
            v.re,
            v.im,
            w.re,
            w.im,
            t.re,
            t.im
        ));
    }
}

fn mode_plot(h: &HopfPoint, shape: &ModeShape) -> Plot {
    let curve = |f: &dyn Fn(usize) -> f64| {
        (0..shape.s.len())
            .map(|i| (shape.s[i], f(i)))
            .collect::<Vec<_>>()
    };
    Plot {
        title: format!(
            "Critical mode at U = {:.4} m/s ({}), {:.4} rad/s",
            h.wind,
            h.kind.as_str(),
            h.frequency
        ),
        x_label: "s (m)".into(),
        y_label: "normalised amplitude (v, w: m; theta: rad)".into(),
        series: vec![
            Series::new("Re v", curve(&|i| shape.v[i].re), Stroke::Solid),
            Series::new("Im v", curve(&|i| shape.v[i].im), Stroke::Dashed),
            Series::new("Re w", curve(&|i| shape.w[i].re), Stroke::Solid),
            Series::new("Im w", curve(&|i| shape.w[i].im), Stroke::Dashed),
            Series::new("Re theta", curve(&|i| shape.theta[i].re), Stroke::Solid),
            Series::new("Im theta", curve(&|i| shape.theta[i].im), Stroke::Dashed),
        ],
        zero_line: true,
    }
}

fn summary(
    case: &Case,
    assembler: &str,
    points: &[WindPoint],
    report: &CriticalReport,
    complete: &str,
    files: &OutputDir,
) -> String {
    let mut out = String::new();
    let source = case
        .path
        .as_ref()
        .map(|p| p.display().to_string())
        .unwrap_or_else(|| "(in memory)".into());
    out += &format!("gallop analyse {source}\n\n");
    let c = &case.cable;
    out += &format!(
        "cable: span {} m, sag {} m, mass {} kg/m, EA {} N, EI {} N m², GJ {} N m², D {} m, damping {}\n",
        c.span, c.sag, c.mass, c.ea, c.ei, c.gj, c.diameter, c.damping
    );
    out += &format!("trial set {}  ({} assembler)\n", case.trial, assembler);
    if let (Some(first), Some(last)) = (points.first(), points.last()) {
        out += &format!(
            "wind grid {} to {} m/s ({} points); swing {:.3}° to {:.3}°; tension {:.1} to {:.1} N\n",
            first.state.wind,
            last.state.wind,
            points.len(),
            first.state.phi.to_degrees(),
            last.state.phi.to_degrees(),
            first.state.tension,
            last.state.tension
        );
    }
    out.push('\n');
    out += &report.table();
    let mut warnings: Vec<&String> = points.iter().flat_map(|p| &p.state.warnings).collect();
    warnings.dedup();
    if let Some(w) = warnings.first() {
        out += &format!("\nwarnings ({} wind speeds): {w}\n", warnings.len());
    }
    if points.iter().any(|p| p.equilibria.len() > 1) {
        out += "\nthe equilibrium path folds back over U: where several equilibria exist, the one a slowly rising wind reaches is analysed (see `gallop state`).\n";
    }
    out += complete;
    let names: Vec<&str> = files.names().collect();
    out += &format!("\nfiles: {}, summary.txt\n", names.join(", "));
    out
}
