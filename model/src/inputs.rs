//! Building [`KernelInputs`] from a case and its reference state (docs/model.md §5–6).

use crate::aero::AeroCoefficients;
use crate::case::Case;
use crate::state::ReferenceState;
use crate::trial::{TrialError, irvine_root};
use crate::validate::{self, InvalidValue};
use gallop_kernels::{KernelInputs, MAX_SYM_INDEX};

/// The indices `j` of every `sym<j>` a [`KernelInputs`] carries a root for.
const ALL_SYM: [u32; MAX_SYM_INDEX] = [1, 2, 3, 4, 5, 6, 7, 8];

/// Which Irvine roots [`kernel_inputs`] computes, and where it starts them.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Roots<'a> {
    /// The indices `j` of the `sym<j>` whose roots are wanted; `None`: all of `1..=8`. Every
    /// other entry of `sym_roots[j − 1]` holds `(2j − 1) pi`, the `lambda² → 0` limit of
    /// `b_j` (finite, as [`KernelInputs`] asks, but not a root: only kernels of a set without
    /// `sym<j>` may be given such inputs).
    pub only: Option<&'a [u32]>,
    /// The roots at a nearby state (a sweep's previous wind), to start each search from.
    pub warm: Option<&'a [f64; MAX_SYM_INDEX]>,
}

impl<'a> Roots<'a> {
    /// Every root, each searched from its bracket.
    pub fn all() -> Self {
        Roots::default()
    }

    /// The roots of `sym<j>` for `j` in `used` only.
    pub fn only(used: &'a [u32]) -> Self {
        Roots {
            only: Some(used),
            warm: None,
        }
    }

    /// The same roots, each started from `warm[j − 1]`.
    pub fn warm_from(self, warm: Option<&'a [f64; MAX_SYM_INDEX]>) -> Self {
        Roots { warm, ..self }
    }
}

/// The kernel inputs at one reference state (docs/model.md §3, §5, §6): cable data of `case`
/// (SI), `T` and `kappa` of `state`, the Appendix B coefficients `aero`, and the Irvine roots
/// for the state's `lambda²` that `roots` asks for.
///
/// Errors: an input an assembler cannot use (checked by [`validate::kernel_inputs`]), an
/// index of `roots.only` outside `1..=8`, or a `lambda²` with no roots.
pub fn kernel_inputs(
    case: &Case,
    state: &ReferenceState,
    aero: &AeroCoefficients,
    roots: Roots<'_>,
) -> Result<KernelInputs, TrialError> {
    let cable = &case.cable;
    let mut inputs = KernelInputs {
        span: cable.span,
        mass: cable.mass,
        tension: state.tension,
        ea: cable.ea,
        ei: cable.ei,
        gj: cable.gj,
        kappa: state.kappa,
        damping: cable.damping,
        aero: *aero,
        sym_roots: std::array::from_fn(|i| (2 * i + 1) as f64 * std::f64::consts::PI),
    };
    validate::kernel_inputs(&inputs)?;
    for &j in roots.only.unwrap_or(&ALL_SYM) {
        let index = (j as usize)
            .checked_sub(1)
            .filter(|&i| i < MAX_SYM_INDEX)
            .ok_or_else(|| {
                InvalidValue::new(
                    "index j of a sym<j> whose Irvine root is asked for",
                    f64::from(j),
                    "it must be an integer from 1 to 8",
                )
            })?;
        let warm = roots.warm.map(|w| w[index]).filter(|b| b.is_finite());
        inputs.sym_roots[index] = irvine_root(j, state.lambda2, warm)?;
    }
    Ok(inputs)
}
