//! Everything `gallop` writes as text: stdout through one writer that ends quietly on a closed
//! pipe (`gallop … | head`), JSON documents at full double precision, and the one CSV writer
//! of every table (docs/cli.md).

use anyhow::{Context, Result};
use serde::Serialize;
use std::io::Write;

/// Writes `text` to stdout; a closed pipe ends the output quietly (not an error), any other
/// failure is one.
pub fn emit(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("cannot write to standard output"),
    }
}

/// True when `error` comes from writing to a pipe whose reader has gone (`gallop … | head`):
/// the end of the output, not a failure.
pub fn is_broken_pipe(error: &anyhow::Error) -> bool {
    error.chain().any(|cause| {
        let io = cause.downcast_ref::<std::io::Error>().or_else(|| {
            cause
                .downcast_ref::<csv::Error>()
                .and_then(|e| match e.kind() {
                    csv::ErrorKind::Io(io) => Some(io),
                    _ => None,
                })
        });
        io.is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// One JSON document, pretty-printed and ending in a newline; numbers at full double
/// precision (shortest round-trip).
pub fn json_text<T: Serialize>(value: &T) -> Result<String> {
    let mut text = serde_json::to_string_pretty(value)?;
    text.push('\n');
    Ok(text)
}

/// The JSON document of `value` as [`json_text`] prints it, as a tree of values (keys in
/// their printed order; a non-finite number, which JSON cannot hold, as null).
pub fn json_value<T: Serialize>(value: &T) -> Result<serde_json::Value> {
    Ok(serde_json::to_value(value)?)
}

/// A CSV document: `header`, then one record per row, numbers as [`csv_number`] prints them.
pub fn csv_text<I, R>(header: &[String], rows: I) -> Result<String>
where
    I: IntoIterator<Item = R>,
    R: IntoIterator<Item = String>,
{
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(header)?;
    for row in rows {
        writer.write_record(row)?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| anyhow::anyhow!("cannot finish a CSV document: {e}"))?;
    Ok(String::from_utf8(bytes)?)
}

/// A number in a CSV cell: full double precision (shortest round-trip); an empty cell for
/// `None`.
pub fn csv_number(value: Option<f64>) -> String {
    value.map(|v| v.to_string()).unwrap_or_default()
}

/// The column names `names` as owned strings (for [`csv_text`]'s header).
pub fn header(names: &[&str]) -> Vec<String> {
    names.iter().map(|n| n.to_string()).collect()
}
