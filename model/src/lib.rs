//! `gallop-model`: the physics of docs/model.md §1–7.
//!
//! The data flow is one-directional:
//! case file → [`case::Case`] → reference state ([`state`], [`continuation`]) →
//! Appendix B coefficients ([`aero`]) → [`KernelInputs`] ([`inputs`]) → an [`Assembler`]
//! ([`assembler`]) → matrices `M, C, K, H` → [`stability`]; [`analysis`] runs it along the
//! path of a case, [`sensitivity`] differentiates its crossings in the case's parameters, and
//! [`map`] continues them in one parameter.

pub mod aero;
pub mod analysis;
pub mod arclength;
pub mod assembler;
pub mod bounded_read;
pub mod case;
pub mod continuation;
pub mod error;
mod extrapolate;
pub mod generated_assembler;
pub mod inputs;
pub mod map;
pub mod modes;
pub mod numbers;
pub mod path;
pub mod section;
pub mod sensitivity;
pub mod solve;
pub mod spline;
pub mod stability;
pub mod state;
pub mod trial;
pub mod validate;

pub use assembler::{Assembler, Matrices};
pub use case::{Air, Cable, Case, Parameter, PolarInertia, WindGrid};
pub use error::ModelError;
pub use gallop_kernels::{AeroCoefficients, KernelInputs, MAX_SYM_INDEX};
pub use generated_assembler::GeneratedAssembler;
pub use section::Section;
pub use state::ReferenceState;
pub use trial::{InPlane, TrialFunction, TrialSet};
