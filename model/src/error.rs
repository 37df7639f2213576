//! The error type of `gallop-model`: every failure on user input is a value, never a panic.
//!
//! Each module owns its own error enum; [`ModelError`] gathers them so callers can use `?`.

use thiserror::Error;

/// Any error of the model crate. Each message is one sentence naming the field or value at
/// fault.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A case file or one of its fields is wrong.
    #[error(transparent)]
    Case(#[from] crate::case::CaseError),
    /// An aerodynamic section could not be built or evaluated.
    #[error(transparent)]
    Section(#[from] crate::section::SectionError),
    /// The reference state at some wind speed does not exist or was not found.
    #[error(transparent)]
    State(#[from] crate::state::StateError),
    /// A trial function or trial set is invalid.
    #[error(transparent)]
    Trial(#[from] crate::trial::TrialError),
    /// An assembler failed.
    #[error(transparent)]
    Assemble(#[from] crate::assembler::AssembleError),
    /// The stability analysis failed.
    #[error(transparent)]
    Stability(#[from] crate::stability::StabilityError),
}
