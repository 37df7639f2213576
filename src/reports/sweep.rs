//! `gallop sweep` (docs/cli.md): the spectrum at every wind speed of the grid.

use crate::output::{csv_number, csv_text};
use anyhow::Result;
use gallop_model::analysis::Analysis;
use serde::Serialize;

/// One row of `gallop sweep` (docs/cli.md).
#[derive(Debug, Serialize)]
pub struct SweepRow {
    /// Wind speed (m/s).
    pub wind: f64,
    /// Swing (degrees).
    pub phi_deg: f64,
    /// Prestress `T` (N).
    pub tension: f64,
    /// `max Re lambda` (1/s).
    pub max_re: f64,
    /// Every eigenvalue `[re, im]` (1/s), sorted by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
}

impl SweepRow {
    /// The rows of an analysis's sweep, in path order.
    pub fn rows(analysis: &Analysis) -> Vec<SweepRow> {
        analysis
            .sweep
            .iter()
            .map(|a| SweepRow {
                wind: a.spectrum.wind,
                phi_deg: a.point.state.phi.to_degrees(),
                tension: a.point.state.tension,
                max_re: a.spectrum.max_re,
                eigenvalues: a
                    .spectrum
                    .eigenvalues
                    .iter()
                    .map(|z| [z.re, z.im])
                    .collect(),
            })
            .collect()
    }

    /// The rows as CSV: `wind,phi_deg,tension,max_re,re1,im1,re2,im2,…`.
    pub fn csv(rows: &[SweepRow]) -> Result<String> {
        let count = rows.first().map_or(0, |r| r.eigenvalues.len());
        let mut header: Vec<String> = ["wind", "phi_deg", "tension", "max_re"]
            .map(String::from)
            .to_vec();
        for i in 1..=count {
            header.push(format!("re{i}"));
            header.push(format!("im{i}"));
        }
        csv_text(
            &header,
            rows.iter().map(|r| {
                [r.wind, r.phi_deg, r.tension, r.max_re]
                    .into_iter()
                    .chain(r.eigenvalues.iter().flatten().copied())
                    .map(|v| csv_number(Some(v)))
            }),
        )
    }

    /// The rows as a readable table: wind, swing, tension, `max Re lambda` and the leading
    /// eigenvalue.
    pub fn table(rows: &[SweepRow]) -> String {
        let mut out = format!(
            "{:>8} {:>11} {:>12} {:>14}  leading eigenvalue\n",
            "U (m/s)", "phi (deg)", "T (N)", "max Re (1/s)"
        );
        for r in rows {
            let lead = r
                .eigenvalues
                .first()
                .map(|e| format!("{:.6e} {:+.6}i", e[0], e[1]))
                .unwrap_or_default();
            out += &format!(
                "{:>8.3} {:>11.5} {:>12.3} {:>14.6e}  {lead}\n",
                r.wind, r.phi_deg, r.tension, r.max_re
            );
        }
        out
    }
}
