//! The documents `gallop` prints and writes (docs/cli.md), one module per document: its types
//! (the JSON keys, a contract with scripts outside the project: add to them, never rename or
//! drop), its readable table and, where it has rows, its CSV.

pub mod assemble;
pub mod complete;
pub mod critical;
pub mod state;
pub mod study;
pub mod summary;
pub mod sweep;

use gallop_model::{AeroCoefficients, Case};
use serde::Serialize;

/// Appendix B coefficients (docs/model.md §4).
#[derive(Debug, Serialize)]
pub struct CoefficientsReport {
    /// `c_{2θ}` (N/m per rad).
    pub c2th: f64,
    /// `c_{2v}` (N s/m²).
    pub c2v: f64,
    /// `c_{2w}` (N s/m²).
    pub c2w: f64,
    /// `c_{3θ}` (N/m per rad).
    pub c3th: f64,
    /// `c_{3v}` (N s/m²).
    pub c3v: f64,
    /// `c_{3w}` (N s/m²).
    pub c3w: f64,
}

impl From<&AeroCoefficients> for CoefficientsReport {
    fn from(a: &AeroCoefficients) -> Self {
        Self {
            c2th: a.c2th,
            c2v: a.c2v,
            c2w: a.c2w,
            c3th: a.c3th,
            c3v: a.c3v,
            c3w: a.c3w,
        }
    }
}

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
