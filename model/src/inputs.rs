//! Building [`KernelInputs`] from a case and its reference state (SPEC §5–6).

use crate::aero::AeroCoefficients;
use crate::case::Case;
use crate::state::ReferenceState;
use crate::trial::{TrialError, irvine_root, irvine_roots};
use gallop_kernels::{KernelInputs, MAX_SYM_INDEX};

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
    check_fields(case, state, aero)?;
    Ok(inputs_with_roots(
        case,
        state,
        aero,
        irvine_roots(state.lambda2)?,
    ))
}

/// [`kernel_inputs`] for the fast path of a sweep (issue 5): the same checks and fields, but
/// the Irvine roots only of the `sym<j>` with `j` in `sym_used` (each `1..=MAX_SYM_INDEX`),
/// each warm-started from `warm[j − 1]` (the root at a nearby wind) by
/// [`irvine_root_near`]. Every other entry `sym_roots[j − 1]` holds `(2j − 1) pi`, the
/// `lambda² → 0` limit of `b_j` (finite, as [`KernelInputs`] asks, but not a root: only
/// kernels of a set without `sym<j>` may be given these inputs).
///
/// Errors: those of [`kernel_inputs`], or an index of `sym_used` out of range.
pub fn kernel_inputs_warm(
    case: &Case,
    state: &ReferenceState,
    aero: &AeroCoefficients,
    sym_used: &[u32],
    warm: Option<&[f64; MAX_SYM_INDEX]>,
) -> Result<KernelInputs, TrialError> {
    check_fields(case, state, aero)?;
    let mut roots: [f64; MAX_SYM_INDEX] =
        std::array::from_fn(|i| (2 * i + 1) as f64 * std::f64::consts::PI);
    for &j in sym_used {
        let index = (j as usize).wrapping_sub(1);
        if index >= MAX_SYM_INDEX {
            return Err(TrialError::BadInput {
                field: "index j of a sym<j> whose Irvine root is asked for",
                value: f64::from(j),
                expected: "an integer from 1 to 8",
            });
        }
        roots[index] = irvine_root_near(j, state.lambda2, warm.map(|w| w[index]))?;
    }
    Ok(inputs_with_roots(case, state, aero, roots))
}

/// The checks of [`kernel_inputs`] on everything but the roots.
fn check_fields(
    case: &Case,
    state: &ReferenceState,
    aero: &AeroCoefficients,
) -> Result<(), TrialError> {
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
    Ok(())
}

/// The kernel inputs from checked fields and the given roots.
fn inputs_with_roots(
    case: &Case,
    state: &ReferenceState,
    aero: &AeroCoefficients,
    sym_roots: [f64; MAX_SYM_INDEX],
) -> KernelInputs {
    let cable = &case.cable;
    KernelInputs {
        span: cable.span,
        mass: cable.mass,
        tension: state.tension,
        ea: cable.ea,
        ei: cable.ei,
        gj: cable.gj,
        kappa: state.kappa,
        damping: cable.damping,
        aero: *aero,
        sym_roots,
    }
}

/// The Irvine root `b_j` (-) of SPEC §5 for `lambda2`, as [`irvine_root`] defines it, started
/// from `guess` (the root at a nearby `lambda²`) when given: Newton's method on
/// `g(x) = sin x − cos x (x − 4x³/lambda²)`, `x = b/2`, kept strictly inside the root's
/// bracket `((2j−1)pi/2, (2j+1)pi/2)` and stopped when a step is within 2 ulp; if it leaves
/// the bracket or takes more than [`WARM_ITERATIONS`] steps, [`irvine_root`] (Brent's method)
/// decides. Both end within an ulp or two of the same root.
///
/// Errors: those of [`irvine_root`].
pub fn irvine_root_near(j: u32, lambda2: f64, guess: Option<f64>) -> Result<f64, TrialError> {
    let cold = || irvine_root(j, lambda2);
    let Some(guess) = guess.filter(|g| g.is_finite()) else {
        return cold();
    };
    if !(lambda2.is_finite() && lambda2 > 0.0) || j == 0 || j as usize > MAX_SYM_INDEX {
        return cold();
    }
    let lo = f64::from(2 * j - 1) * std::f64::consts::FRAC_PI_2;
    let hi = f64::from(2 * j + 1) * std::f64::consts::FRAC_PI_2;
    let mut x = 0.5 * guess;
    for _ in 0..WARM_ITERATIONS {
        if !(x > lo && x < hi) {
            return cold();
        }
        let (s, c) = x.sin_cos();
        let cubic = x - 4.0 * x * x * x / lambda2;
        let g = s - c * cubic;
        let slope = s * cubic + 12.0 * x * x * c / lambda2;
        let step = g / slope;
        if !step.is_finite() {
            return cold();
        }
        x -= step;
        if step.abs() <= 2.0 * f64::EPSILON * x.abs() {
            return if x > lo && x < hi {
                Ok(2.0 * x)
            } else {
                cold()
            };
        }
    }
    cold()
}

/// Most Newton steps of a warm-started Irvine root before Brent's method takes over.
pub const WARM_ITERATIONS: usize = 12;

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
