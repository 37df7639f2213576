//! `gallop sweep` (docs/cli.md): the spectrum at every wind speed of the grid, as a whole
//! document ([`SweepRow::csv`], [`SweepRow::table`]) or written row by row as the analysis
//! goes ([`SweepWriter`]), byte for byte the same.

use crate::output::{csv_number, csv_text};
use anyhow::Result;
use gallop_model::analysis::{AnalysedPoint, Analysis};
use serde::Serialize;
use std::io::Write;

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
    /// The row of one point of a sweep.
    pub fn of(a: &AnalysedPoint) -> SweepRow {
        SweepRow {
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
        }
    }

    /// The rows of an analysis's sweep, in path order.
    pub fn rows(analysis: &Analysis) -> Vec<SweepRow> {
        analysis.sweep.iter().map(SweepRow::of).collect()
    }

    /// The CSV header for rows of `count` eigenvalues: `wind,phi_deg,tension,max_re,re1,im1,…`.
    fn csv_header(count: usize) -> Vec<String> {
        let mut header: Vec<String> = ["wind", "phi_deg", "tension", "max_re"]
            .map(String::from)
            .to_vec();
        for i in 1..=count {
            header.push(format!("re{i}"));
            header.push(format!("im{i}"));
        }
        header
    }

    /// The cells of the row's CSV record.
    fn csv_cells(&self) -> impl Iterator<Item = String> + '_ {
        [self.wind, self.phi_deg, self.tension, self.max_re]
            .into_iter()
            .chain(self.eigenvalues.iter().flatten().copied())
            .map(|v| csv_number(Some(v)))
    }

    /// The rows as CSV: `wind,phi_deg,tension,max_re,re1,im1,re2,im2,…`.
    pub fn csv(rows: &[SweepRow]) -> Result<String> {
        let count = rows.first().map_or(0, |r| r.eigenvalues.len());
        csv_text(
            &Self::csv_header(count),
            rows.iter().map(SweepRow::csv_cells),
        )
    }

    /// The heading line of the readable table.
    fn table_heading() -> String {
        format!(
            "{:>8} {:>11} {:>12} {:>14}  leading eigenvalue\n",
            "U (m/s)", "phi (deg)", "T (N)", "max Re (1/s)"
        )
    }

    /// The row's line of the readable table.
    fn table_line(&self) -> String {
        let lead = self
            .eigenvalues
            .first()
            .map(|e| format!("{:.6e} {:+.6}i", e[0], e[1]))
            .unwrap_or_default();
        format!(
            "{:>8.3} {:>11.5} {:>12.3} {:>14.6e}  {lead}\n",
            self.wind, self.phi_deg, self.tension, self.max_re
        )
    }

    /// The rows as a readable table: wind, swing, tension, `max Re lambda` and the leading
    /// eigenvalue.
    pub fn table(rows: &[SweepRow]) -> String {
        let mut out = Self::table_heading();
        for r in rows {
            out += &r.table_line();
        }
        out
    }
}

/// The documents of `gallop sweep`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepFormat {
    /// [`SweepRow::table`].
    Table,
    /// The JSON array of the rows, as [`crate::output::json_text`] prints it.
    Json,
    /// [`SweepRow::csv`].
    Csv,
}

/// Writes a `gallop sweep` document to `out` one row at a time: the bytes of the whole
/// document ([`SweepRow::table`], [`SweepRow::csv`] or the JSON array) once [`Self::finish`]
/// has run, however many rows, each row written as it is given and not kept.
pub struct SweepWriter<W: Write> {
    format: SweepFormat,
    sink: Sink<W>,
    rows: usize,
}

/// Where a [`SweepWriter`] writes: the output itself, or a CSV writer that owns it (made at
/// the first row, whose eigenvalues set the header).
enum Sink<W: Write> {
    Plain(W),
    Csv(Box<csv::Writer<W>>),
    /// Only while the output moves from one to the other.
    Moving,
}

impl<W: Write> SweepWriter<W> {
    /// A document in `format` to `out`; nothing is written before the first row (or
    /// [`Self::finish`]).
    pub fn new(out: W, format: SweepFormat) -> Self {
        Self {
            format,
            sink: Sink::Plain(out),
            rows: 0,
        }
    }

    /// Writes raw bytes to the output.
    fn write(&mut self, bytes: &[u8]) -> Result<()> {
        match &mut self.sink {
            Sink::Plain(out) => out.write_all(bytes)?,
            Sink::Csv(_) => anyhow::bail!("internal: raw bytes written into a CSV document"),
            Sink::Moving => anyhow::bail!("internal: the sweep's output was lost"),
        }
        Ok(())
    }

    /// Writes one row, in path order.
    pub fn row(&mut self, row: &SweepRow) -> Result<()> {
        let first = self.rows == 0;
        self.rows += 1;
        match self.format {
            SweepFormat::Table => {
                if first {
                    self.write(SweepRow::table_heading().as_bytes())?;
                }
                self.write(row.table_line().as_bytes())?;
            }
            SweepFormat::Json => {
                // The row as an element of the pretty-printed array: `[row]` pretty-printed
                // without its opening `[\n` and closing `\n]`.
                let one = serde_json::to_string_pretty(std::slice::from_ref(row))?;
                let element = one
                    .strip_prefix("[\n")
                    .and_then(|rest| rest.strip_suffix("\n]"))
                    .ok_or_else(|| anyhow::anyhow!("cannot write a row of the JSON array"))?;
                self.write(if first { b"[\n" } else { b",\n" })?;
                self.write(element.as_bytes())?;
            }
            SweepFormat::Csv => {
                if first && let Sink::Plain(out) = std::mem::replace(&mut self.sink, Sink::Moving) {
                    let mut csv = csv::Writer::from_writer(out);
                    csv.write_record(SweepRow::csv_header(row.eigenvalues.len()))?;
                    self.sink = Sink::Csv(Box::new(csv));
                }
                match &mut self.sink {
                    Sink::Csv(csv) => csv.write_record(row.csv_cells())?,
                    _ => anyhow::bail!("internal: a CSV row without its document"),
                }
            }
        }
        Ok(())
    }

    /// Ends the document and flushes it; returns the output.
    pub fn finish(mut self) -> Result<W> {
        match self.format {
            SweepFormat::Table if self.rows == 0 => {
                self.write(SweepRow::table_heading().as_bytes())?
            }
            SweepFormat::Json => self.write(if self.rows == 0 { b"[]\n" } else { b"\n]\n" })?,
            SweepFormat::Csv if self.rows == 0 => self.write(SweepRow::csv(&[])?.as_bytes())?,
            _ => {}
        }
        let mut out = match self.sink {
            Sink::Plain(out) => out,
            Sink::Csv(csv) => csv
                .into_inner()
                .map_err(|e| anyhow::anyhow!("cannot finish a CSV document: {e}"))?,
            Sink::Moving => anyhow::bail!("internal: the sweep's output was lost"),
        };
        out.flush()?;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::json_text;

    fn rows(count: usize, eigenvalues: usize) -> Vec<SweepRow> {
        (0..count)
            .map(|i| SweepRow {
                wind: 0.1 * i as f64,
                phi_deg: -0.5 * i as f64,
                tension: 58278.75 + i as f64,
                max_re: -1e-3 + 1e-4 * i as f64,
                eigenvalues: (0..eigenvalues)
                    .map(|j| [-(j as f64) / 3.0, 2.0 - j as f64])
                    .collect(),
            })
            .collect()
    }

    fn streamed(rows: &[SweepRow], format: SweepFormat) -> String {
        let mut writer = SweepWriter::new(Vec::new(), format);
        for row in rows {
            writer.row(row).expect("a row");
        }
        String::from_utf8(writer.finish().expect("the end")).expect("UTF-8")
    }

    // Protects `gallop sweep`'s documents when written row by row: the same bytes as the
    // whole document, with no row, one row and many rows, in every format.
    #[test]
    fn rows_written_one_by_one_make_the_whole_document() {
        for (count, eigenvalues) in [(0, 4), (1, 4), (257, 4), (3, 0)] {
            let rows = rows(count, eigenvalues);
            assert_eq!(
                streamed(&rows, SweepFormat::Json),
                json_text(&rows).expect("JSON"),
                "{count} rows"
            );
            assert_eq!(
                streamed(&rows, SweepFormat::Csv),
                SweepRow::csv(&rows).expect("CSV"),
                "{count} rows"
            );
            assert_eq!(
                streamed(&rows, SweepFormat::Table),
                SweepRow::table(&rows),
                "{count} rows"
            );
        }
    }
}
