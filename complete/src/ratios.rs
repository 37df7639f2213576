//! The validity of quasi-static twist (docs/model.md §8): `J1 omega² / (EI kappa²)` for each
//! out-of-plane function of the trial set, and a warning when it exceeds 0.1.
//!
//! The condensation of eq. (19) drops `J1 thetä` against `EI kappa² theta` in eq. (16)₄; for a
//! motion at `omega` their ratio is `J1 omega² / (EI kappa²)`. The paper's
//! `(omega_v/omega_th)² = T J1 / (GJ m)` compares with the shaft's torsional frequency instead,
//! and does not measure what the condensation neglects.

use super::CompleteError;
use gallop_model::inputs::Roots;
use gallop_model::trial::{TrialFunction, omega};
use gallop_model::{AeroCoefficients, Case, ReferenceState};

/// Above this ratio quasi-static twist is doubtful and a warning is issued (docs/model.md §8).
pub const TWIST_INERTIA_WARNING: f64 = 0.1;

/// `J1 omega² / (EI kappa²)` per out-of-plane function (docs/model.md §8).
#[derive(Debug, Clone, PartialEq)]
pub struct TwistInertiaRatios {
    /// The polar inertia used (kg m).
    pub polar_inertia: f64,
    /// The functions, `w<k>` names in the trial set's order.
    pub names: Vec<String>,
    /// Their frequencies `(k pi/l) sqrt(T/m)` (rad/s).
    pub omega: Vec<f64>,
    /// `J1 omega² / (EI kappa²)` (-), in the same order.
    pub ratio: Vec<f64>,
    /// One sentence per ratio above [`TWIST_INERTIA_WARNING`].
    pub warnings: Vec<String>,
}

/// The ratios for the out-of-plane functions of `case`'s trial set at `state` (docs/model.md
/// §8), with the cable's polar inertia ([`gallop_model::Cable::polar_inertia`]).
pub fn twist_inertia_ratios(
    case: &Case,
    state: &ReferenceState,
) -> Result<TwistInertiaRatios, CompleteError> {
    let j1 = case.cable.polar_inertia().value;
    let inputs = gallop_model::inputs::kernel_inputs(
        case,
        state,
        &AeroCoefficients::default(),
        Roots::all(),
    )?;
    let bending = case.cable.ei * state.kappa * state.kappa;
    let mut out = TwistInertiaRatios {
        polar_inertia: j1,
        names: Vec::new(),
        omega: Vec::new(),
        ratio: Vec::new(),
        warnings: Vec::new(),
    };
    for &k in &case.trial.out_of_plane {
        let w = omega(TrialFunction::OutOfPlane(k), &inputs);
        let ratio = j1 * w * w / bending;
        if ratio > TWIST_INERTIA_WARNING {
            out.warnings.push(format!(
                "for w{k} the twist-inertia ratio J1 omega²/(EI kappa²) = {ratio:.3} exceeds \
                 {TWIST_INERTIA_WARNING}, so the quasi-static twist of the reduced model \
                 (eq. (19)) may not hold; compare with the complete model"
            ));
        }
        out.names.push(format!("w{k}"));
        out.omega.push(w);
        out.ratio.push(ratio);
    }
    Ok(out)
}
