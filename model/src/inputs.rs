//! Building [`KernelInputs`] from a case and its reference state (SPEC §5–6).
//!
//! OWNER: trial/aero helper.

use crate::aero::AeroCoefficients;
use crate::case::Case;
use crate::state::ReferenceState;
use crate::trial::TrialError;
use gallop_generated::KernelInputs;

/// The kernel inputs at one reference state: cable data, `T`, `kappa`, Appendix B
/// coefficients and the Irvine roots `b_1..b_8` for the state's `lambda²`.
pub fn kernel_inputs(
    case: &Case,
    state: &ReferenceState,
    aero: &AeroCoefficients,
) -> Result<KernelInputs, TrialError> {
    todo!("{:?} {:?} {:?}", case.cable.span, state.wind, aero)
}
