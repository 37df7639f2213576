//! The documents `gallop` prints and writes (docs/cli.md), one module per document: its types
//! (the JSON keys, a contract with scripts outside the project: add to them, never rename or
//! drop), its readable table and, where it has rows, its CSV.

pub mod assemble;
pub mod complete;
pub mod critical;
pub mod map;
pub mod state;
pub mod study;
pub mod summary;
pub mod sweep;

use gallop_model::Case;
use serde::Serialize;

/// The section shown with every report, labelled illustrative where it is (docs/model.md §1).
#[derive(Debug, Serialize)]
pub struct SectionReport {
    /// The section's name.
    pub name: String,
    /// `theta0` (degrees).
    pub theta0_deg: f64,
    /// True for the illustrative `CS1-like` / `CS2-like` sections of docs/model.md §1.
    pub illustrative: bool,
}

impl SectionReport {
    /// The report of the case's section.
    pub fn of(case: &Case) -> Self {
        Self {
            name: case.section.name.clone(),
            theta0_deg: case.section.theta0.to_degrees(),
            illustrative: case.section.is_illustrative(),
        }
    }
}

impl SectionReport {
    /// `" (illustrative section)"` for the illustrative sections, else nothing: the label
    /// tables add after the section's name (docs/model.md §1).
    pub fn illustrative_label(&self) -> &'static str {
        if self.illustrative {
            " (illustrative section, not wind-tunnel data)"
        } else {
            ""
        }
    }
}
