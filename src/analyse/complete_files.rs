//! The complete-model files of `gallop analyse` (docs/cli.md): `complete.json`, the plots of
//! the paper's Figs. 3–5, and the complete critical speed against `J1`.

use crate::assemblers::AssemblerKind;
use crate::output::{csv_number, csv_text, header, json_text};
use crate::output_dir::OutputDir;
use crate::plot::{Plot, Series, Stroke};
use crate::reports::complete::CompleteReport;
use anyhow::Result;
use gallop_complete::band::C64;
use gallop_complete::study::{CompleteStudy, PolarInertiaSweep};
use gallop_complete::{CompleteCritical, NormalModes, Profile, StaticResponse};
use gallop_model::Case;
use gallop_model::analysis::Analysis;

/// Adds the complete-model files of `case` to `files` (`complete.json`, the plots of the
/// paper's Figs. 3–5 and the critical speed against `J1`, docs/model.md §8) and returns the lines of
/// `summary.txt` about them. A failure of the check is reported in those lines, not as an
/// error, so that the rest of the analysis is still written.
pub fn add_files(
    files: &mut OutputDir,
    case: &Case,
    assembler: AssemblerKind,
    with: &Analysis,
    without: &Analysis,
) -> Result<String> {
    let study = match CompleteStudy::new(case, 0.0, None, with, without) {
        Ok(study) => study,
        Err(e) => {
            return Ok(format!(
                "complete model (docs/model.md §8): the check failed: {e:#}\n"
            ));
        }
    };
    let report = CompleteReport::new(&study, case, assembler);
    files.add("complete.json", json_text(&report)?);
    if let Ok(statics) = &study.statics {
        add_static_plots(files, statics)?;
    }
    if let Ok(modes) = &study.modes {
        add_mode_plots(files, modes)?;
    }
    if let Some(c) = study.runs[0].ok() {
        add_critical_mode_plots(files, c)?;
    }
    let sweep = PolarInertiaSweep::compute(case, &study, with.first_hopf_loss())?;
    files.add("complete_polar_inertia.csv", sweep_csv(&sweep)?);
    files.add("complete_critical_vs_j1.svg", sweep_plot(&sweep).to_svg()?);
    Ok(summary(&report, &sweep))
}

/// `summary.txt`'s complete-model section.
fn summary(report: &CompleteReport, sweep: &PolarInertiaSweep) -> String {
    let mut out = String::from("\ncomplete model (docs/model.md §8; details in complete.json):\n");
    for line in report.table().lines().skip(1) {
        out += &format!("  {line}\n");
    }
    out += &format!("  {}\n", sweep_description(sweep));
    out
}

/// Dots for the complete model, a line for the reduced one (paper Figs. 3–5), `y` scaled by
/// [`readable`].
fn compared_plot(title: String, name: &str, unit: &str, complete: Series, reduced: Series) -> Plot {
    readable(
        Plot {
            title,
            x_label: "s (m)".into(),
            y_label: String::new(),
            series: vec![complete, reduced],
            zero_line: true,
        },
        name,
        unit,
    )
}

/// Largest `|y|` below which [`readable`] rescales a plot.
const SMALL_VALUES: f64 = 1e-2;

/// `plot` with its `y` values multiplied by `10^-k` when they are all below
/// [`SMALL_VALUES`] (`10^k` the power of ten of the largest), so the axis labels show digits,
/// and the y-axis label `name (×1e{k} unit)` or `name (unit)`.
fn readable(mut plot: Plot, name: &str, unit: &str) -> Plot {
    let largest = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .map(|p| p.1.abs())
        .filter(|y| y.is_finite())
        .fold(0.0_f64, f64::max);
    if largest == 0.0 || largest >= SMALL_VALUES {
        plot.y_label = format!("{name} ({unit})");
        return plot;
    }
    let k = largest.log10().floor() as i32;
    let factor = 10f64.powi(-k);
    for p in plot.series.iter_mut().flat_map(|s| s.points.iter_mut()) {
        p.1 *= factor;
    }
    plot.y_label = format!("{name} (×1e{k} {unit})");
    plot
}

/// `(s, field)` pairs of a profile.
fn along(p: &Profile, field: impl Fn(&Profile) -> &[f64]) -> Vec<(f64, f64)> {
    p.s.iter().copied().zip(field(p).iter().copied()).collect()
}

/// The three fields of a profile with their names and units.
type FieldOf = fn(&Profile) -> &[f64];
const FIELDS: [(&str, &str, FieldOf); 3] = [
    ("w", "m", |p| &p.w),
    ("theta", "rad", |p| &p.theta),
    ("kappa2", "1/m", |p| &p.kappa2),
];

/// Paper Fig. 3: `complete_static_{w,theta,kappa2}.svg`.
fn add_static_plots(files: &mut OutputDir, s: &StaticResponse) -> Result<()> {
    for (name, unit, field) in FIELDS {
        let plot = compared_plot(
            format!("Static response to b3 = {:.4} N/m: {name}", s.load),
            name,
            unit,
            Series::new("complete model", along(&s.complete, field), Stroke::Dots),
            Series::new("reduced model", along(&s.reduced, field), Stroke::Solid),
        );
        files.add(&format!("complete_static_{name}.svg"), plot.to_svg()?);
    }
    Ok(())
}

/// Paper Fig. 4: `complete_mode_{1,2}_{w,theta,kappa2}.svg`.
fn add_mode_plots(files: &mut OutputDir, modes: &NormalModes) -> Result<()> {
    for (k, shape) in modes.shapes.iter().enumerate() {
        let Some(reduced) = &shape.reduced else {
            continue;
        };
        for (name, _, field) in FIELDS {
            let plot = compared_plot(
                format!(
                    "Out-of-plane mode {}: {name}; complete {:.5} rad/s, reduced {:.5} rad/s",
                    k + 1,
                    modes.omega_complete[k],
                    modes.omega_reduced[k]
                ),
                name,
                "normalised",
                Series::new(
                    "complete model",
                    along(&shape.complete, field),
                    Stroke::Dots,
                ),
                Series::new("reduced model", along(reduced, field), Stroke::Solid),
            );
            files.add(
                &format!("complete_mode_{}_{name}.svg", k + 1),
                plot.to_svg()?,
            );
        }
    }
    Ok(())
}

/// Paper Fig. 5: `complete_critical_mode_{v,w,theta}.svg`, real and imaginary parts.
fn add_critical_mode_plots(files: &mut OutputDir, c: &CompleteCritical) -> Result<()> {
    let m = &c.mode;
    let fields: [(&str, &[C64], &[C64]); 3] = [
        ("v", &m.v, &m.v_galerkin),
        ("w", &m.w, &m.w_galerkin),
        ("theta", &m.theta, &m.theta_galerkin),
    ];
    for (name, complete, galerkin) in fields {
        let part = |z: &[C64], f: fn(&C64) -> f64| {
            m.s.iter().copied().zip(z.iter().map(f)).collect::<Vec<_>>()
        };
        let plot = Plot {
            title: format!(
                "Critical mode, {name}: complete at {:.4} m/s, Galerkin at {:.4} m/s",
                c.wind, c.galerkin_wind
            ),
            x_label: "s (m)".into(),
            y_label: String::new(),
            series: vec![
                Series::new("Re, complete", part(complete, |z| z.re), Stroke::Dots),
                Series::new("Re, Galerkin", part(galerkin, |z| z.re), Stroke::Solid),
                Series::new("Im, complete", part(complete, |z| z.im), Stroke::Dots),
                Series::new("Im, Galerkin", part(galerkin, |z| z.im), Stroke::Dashed),
            ],
            zero_line: true,
        };
        let plot = readable(plot, name, "normalised");
        files.add(
            &format!("complete_critical_mode_{name}.svg"),
            plot.to_svg()?,
        );
    }
    Ok(())
}

/// `complete_polar_inertia.csv`: `j1_factor,polar_inertia,wind,relative_difference,
/// frequency,error`.
fn sweep_csv(sweep: &PolarInertiaSweep) -> Result<String> {
    csv_text(
        &header(&[
            "j1_factor",
            "polar_inertia",
            "wind",
            "relative_difference",
            "frequency",
            "error",
        ]),
        sweep.points.iter().map(|(factor, j1, outcome)| {
            let ok = outcome.as_ref().ok();
            [
                csv_number(Some(*factor)),
                csv_number(Some(*j1)),
                csv_number(ok.map(|c| c.wind)),
                csv_number(ok.map(|c| c.relative_difference)),
                csv_number(ok.map(|c| c.frequency)),
                outcome.as_ref().err().cloned().unwrap_or_default(),
            ]
        }),
    )
}

/// One sentence for `summary.txt`.
fn sweep_description(sweep: &PolarInertiaSweep) -> String {
    let Some(g) = sweep.galerkin else {
        return "critical speed against J1: not computed (the Galerkin analysis never \
                loses stability on the case's wind grid)"
            .into();
    };
    let done: Vec<String> = sweep
        .points
        .iter()
        .filter_map(|(f, _, o)| o.as_ref().ok().map(|c| format!("{f} J1: {:.4}", c.wind)))
        .collect();
    let mut text = format!(
        "critical speed against J1 (Galerkin {g:.4} m/s): {}",
        done.join(", ")
    );
    if let Some(j) = sweep.twist_crossing {
        text += &format!(
            "; kappa sqrt(EI/J1) equals the Galerkin critical frequency at J1 = {j:.3e} kg m, \
             where the followed branch is ill-defined"
        );
    }
    let failed = sweep.failed();
    if !failed.is_empty() {
        text += &format!(
            "; skipped (computation failed) at J1 = {}",
            failed
                .iter()
                .map(|j| format!("{j:.3e}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    text
}

/// `complete_critical_vs_j1.svg`: complete as dots, the Galerkin value as a dashed line.
fn sweep_plot(sweep: &PolarInertiaSweep) -> Plot {
    let done: Vec<(f64, f64)> = sweep
        .points
        .iter()
        .filter_map(|(_, j1, o)| o.as_ref().ok().map(|c| (*j1, c.wind)))
        .collect();
    let (low, high) = done
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let mut series = vec![Series::new("complete model", done, Stroke::Dots)];
    if let (Some(g), Some(first), Some(last)) =
        (sweep.galerkin, sweep.points.first(), sweep.points.last())
    {
        series.push(Series::new(
            "Galerkin (quasi-static twist)",
            vec![(first.1, g), (last.1, g)],
            Stroke::Dashed,
        ));
    }
    if let (Some(j), true) = (sweep.twist_crossing, low < high) {
        series.push(Series::new(
            "J1 where kappa sqrt(EI/J1) = Galerkin frequency",
            vec![(j, low), (j, high)],
            Stroke::Solid,
        ));
    }
    let failed = sweep.failed();
    let title = if failed.is_empty() {
        "Complete model's critical speed against J1 (H kept)".to_string()
    } else {
        format!(
            "Critical speed against J1; {} point(s) skipped (computation failed)",
            failed.len()
        )
    };
    Plot {
        title,
        x_label: "polar inertia J1 (kg m)".into(),
        y_label: "critical wind speed (m/s)".into(),
        series,
        zero_line: false,
    }
}
