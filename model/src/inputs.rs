//! Building [`KernelInputs`] from a case and its reference state (SPEC §5–6).

use crate::aero::AeroCoefficients;
use crate::case::Case;
use crate::state::ReferenceState;
use crate::trial::{TrialError, irvine_roots};
use gallop_generated::KernelInputs;

/// The kernel inputs at one reference state (SPEC §3, §5, §6): cable data of `case` (SI),
/// `T` and `kappa` of `state`, the Appendix B coefficients `aero`, and the Irvine roots
/// `b_1..b_8` for the state's `lambda²` ([`irvine_roots`]).
///
/// Errors: any non-finite input, or a non-positive span, mass, stiffness, tension, curvature
/// or `lambda²`, or a negative damping ratio, named in one sentence.
pub fn kernel_inputs(
    case: &Case,
    state: &ReferenceState,
    aero: &AeroCoefficients,
) -> Result<KernelInputs, TrialError> {
    let cable = &case.cable;
    positive("cable.span", cable.span)?;
    positive("cable.mass", cable.mass)?;
    positive("cable.EA", cable.ea)?;
    positive("cable.EI", cable.ei)?;
    positive("cable.GJ", cable.gj)?;
    non_negative("cable.damping", cable.damping)?;
    positive("reference-state tension", state.tension)?;
    positive("reference-state curvature kappa", state.kappa)?;
    for (field, value) in [
        ("Appendix B coefficient c2th", aero.c2th),
        ("Appendix B coefficient c2v", aero.c2v),
        ("Appendix B coefficient c2w", aero.c2w),
        ("Appendix B coefficient c3th", aero.c3th),
        ("Appendix B coefficient c3v", aero.c3v),
        ("Appendix B coefficient c3w", aero.c3w),
    ] {
        finite(field, value)?;
    }
    Ok(KernelInputs {
        span: cable.span,
        mass: cable.mass,
        tension: state.tension,
        ea: cable.ea,
        ei: cable.ei,
        gj: cable.gj,
        kappa: state.kappa,
        damping: cable.damping,
        aero: *aero,
        sym_roots: irvine_roots(state.lambda2)?,
    })
}

/// `Ok` when `value` is finite and positive, else the error naming `field`.
fn positive(field: &'static str, value: f64) -> Result<(), TrialError> {
    check(field, value, value > 0.0, "a finite positive number")
}

/// `Ok` when `value` is finite and not negative, else the error naming `field`.
fn non_negative(field: &'static str, value: f64) -> Result<(), TrialError> {
    check(field, value, value >= 0.0, "a finite number ≥ 0")
}

/// `Ok` when `value` is finite, else the error naming `field`.
fn finite(field: &'static str, value: f64) -> Result<(), TrialError> {
    check(field, value, true, "a finite number")
}

/// `Ok` when `value` is finite and `ok` holds, else [`TrialError::BadInput`].
fn check(
    field: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), TrialError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(TrialError::BadInput {
            field,
            value,
            expected,
        })
    }
}
