//! `gallop-verify`: the independent verification harness of `gallop` (DESIGN.md): a quadrature
//! reference assembler whose twist comes from a numerical boundary-value solve, sharing
//! *inputs* (`KernelInputs`) with the generated kernels and never formulas.

pub mod basis;
pub mod chebyshev;
pub mod complete;
pub mod integrate;
pub mod parity;
pub mod reference;
pub mod twist;
pub use gallop_model::validate;

pub use integrate::{integrate, integrate_on_panels};
pub use reference::{DEFAULT_TOLERANCE, ReferenceAssembler};
pub use twist::{TwistSolution, twist_bvp};
