//! The files of one case's folder from `gallop analyse` (docs/cli.md): the path, the
//! circulatory entries, the critical modes and their plots.

use crate::output::{csv_number, csv_text, header};
use crate::plot::{Panels, Plot, Series, Stroke};
use anyhow::Result;
use gallop_model::analysis::Analysis;
use gallop_model::modes::ModeShape;
use gallop_model::path::WindPoint;
use gallop_model::stability::HopfPoint;
use gallop_model::trial;
use gallop_model::{Case, Matrices};
use nalgebra::Complex;

/// `path.csv`: the reference state and the trial-function frequencies along the grid.
pub fn path_csv(case: &Case, points: &[&WindPoint]) -> Result<String> {
    let functions = case.trial.functions();
    let mut columns: Vec<String> = header(&[
        "wind", "phi_deg", "tension", "load", "kappa", "sag", "lambda2", "delta", "tau",
    ]);
    columns.extend(functions.iter().map(|f| format!("omega_{f}")));
    csv_text(
        &columns,
        points.iter().map(|p| {
            let s = &p.state;
            [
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
            .into_iter()
            .chain(functions.iter().map(|&f| trial::omega(f, &p.inputs)))
            .map(|v| csv_number(Some(v)))
            .collect::<Vec<_>>()
        }),
    )
}

/// A quantity of the reference state against `U`.
pub fn path_plot(
    points: &[&WindPoint],
    title: &str,
    y: &str,
    f: impl Fn(&WindPoint) -> f64,
) -> Plot {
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

/// `max_re.svg`: `max Re lambda` against `U`, with and without `H`.
pub fn max_re_plot(with: &Analysis, without: &Analysis) -> Plot {
    let curve = |a: &Analysis| {
        a.sweep
            .iter()
            .map(|s| (s.spectrum.wind, s.spectrum.max_re))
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

/// The non-zero columns of `H` (the out-of-plane columns: `H_vw`, `H_ww`, docs/model.md §6) along the
/// grid; for a {1; 1} set these are Appendix C's `h12`, `h22` in this project's sign.
pub struct CirculatoryTable {
    names: Vec<String>,
    winds: Vec<f64>,
    values: Vec<Vec<f64>>,
}

pub fn circulatory_table(
    case: &Case,
    points: &[&WindPoint],
    matrices: &[&Matrices],
) -> CirculatoryTable {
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
    /// `circulatory.csv`: `wind` and one column per entry (`H[sym1,w1]`, …).
    pub fn csv(&self) -> Result<String> {
        let columns: Vec<String> = std::iter::once("wind".to_string())
            .chain(
                self.names
                    .iter()
                    .map(|n| n.split(' ').next_back().unwrap_or(n).to_string()),
            )
            .collect();
        csv_text(
            &columns,
            self.winds.iter().zip(&self.values).map(|(u, row)| {
                std::iter::once(*u)
                    .chain(row.iter().copied())
                    .map(|v| csv_number(Some(v)))
                    .collect::<Vec<_>>()
            }),
        )
    }

    /// `circulatory.svg`: the entries that are not zero everywhere, against `U`.
    pub fn plot(&self) -> Plot {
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
            title: "Circulatory matrix H (twist coupling), docs/model.md §6 sign".into(),
            x_label: "wind speed U (m/s)".into(),
            y_label: "H entry (N/m)".into(),
            series,
            zero_line: true,
        }
    }
}

/// `modes.csv`: every critical mode (`index` from 1, with its crossing) along the span.
pub fn modes_csv(modes: &[(usize, &HopfPoint, ModeShape)]) -> Result<String> {
    let columns = header(&[
        "point", "wind", "kind", "s", "v_re", "v_im", "w_re", "w_im", "theta_re", "theta_im",
    ]);
    let rows = modes.iter().flat_map(|(index, h, shape)| {
        (0..shape.s.len()).map(move |i| {
            let (v, w, t) = (shape.v[i], shape.w[i], shape.theta[i]);
            [
                index.to_string(),
                csv_number(Some(h.wind)),
                h.kind.to_string(),
            ]
            .into_iter()
            .chain(
                [shape.s[i], v.re, v.im, w.re, w.im, t.re, t.im]
                    .into_iter()
                    .map(|x| csv_number(Some(x))),
            )
            .collect::<Vec<_>>()
        })
    });
    csv_text(&columns, rows)
}

/// `mode_<i>_<kind>.svg`: the critical mode along the span, `v`, `w` and `theta` each in its
/// own panel (their sizes differ by orders of magnitude, and `theta` is in radians).
pub fn mode_plot(h: &HopfPoint, shape: &ModeShape) -> Panels {
    let panel = |name: &str, unit: &str, values: &[Complex<f64>]| {
        let curve = |part: fn(&Complex<f64>) -> f64| {
            shape
                .s
                .iter()
                .zip(values)
                .map(|(&s, z)| (s, part(z)))
                .collect::<Vec<_>>()
        };
        Plot {
            title: format!("{name} ({unit})"),
            x_label: "s (m)".into(),
            y_label: name.into(),
            series: vec![
                Series::new(format!("Re {name}"), curve(|z| z.re), Stroke::Solid),
                Series::new(format!("Im {name}"), curve(|z| z.im), Stroke::Dashed),
            ],
            zero_line: true,
        }
    };
    Panels {
        title: format!(
            "Critical mode at U = {:.4} m/s ({}), {:.4} rad/s; normalised to largest modulus 1",
            h.wind,
            h.kind.as_str(),
            h.frequency
        ),
        panels: vec![
            panel("v", "in-plane, m", &shape.v),
            panel("w", "out-of-plane, m", &shape.w),
            panel("theta", "twist, rad", &shape.theta),
        ],
    }
}
