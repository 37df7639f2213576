//! Validation of [`KernelInputs`] before any assembler evaluates them, shared by the generated
//! kernels and the quadrature reference (SPEC §1, §3): every field finite; span, mass, tension, `EA`, `EI`, `GJ`, `kappa` positive;
//! `0 ≤ damping < 1`; the Irvine roots of the `sym<j>` actually used finite.

use crate::assembler::AssembleError;
use gallop_kernels::KernelInputs;

/// `Err(BadInput)` naming `field` unless `value` is finite and strictly positive.
pub fn positive(field: &'static str, value: f64) -> Result<(), AssembleError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(AssembleError::BadInput { field, value })
    }
}

/// `Err(BadInput)` naming `field` unless `value` is finite.
pub fn finite(field: &'static str, value: f64) -> Result<(), AssembleError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(AssembleError::BadInput { field, value })
    }
}

/// The fields the twist BVP of SPEC §5 reads: span, `EI`, `GJ`, `kappa`, all positive.
pub fn twist_fields(inputs: &KernelInputs) -> Result<(), AssembleError> {
    positive("span", inputs.span)?;
    positive("ei", inputs.ei)?;
    positive("gj", inputs.gj)?;
    positive("kappa", inputs.kappa)
}

/// Every scalar field of `inputs` (not the Irvine roots, which [`sym_root`] checks per use).
pub fn all_fields(inputs: &KernelInputs) -> Result<(), AssembleError> {
    twist_fields(inputs)?;
    positive("mass", inputs.mass)?;
    positive("tension", inputs.tension)?;
    positive("ea", inputs.ea)?;
    finite("damping", inputs.damping)?;
    if !(0.0..1.0).contains(&inputs.damping) {
        return Err(AssembleError::BadInput {
            field: "damping",
            value: inputs.damping,
        });
    }
    let a = &inputs.aero;
    finite("aero.c2th", a.c2th)?;
    finite("aero.c2v", a.c2v)?;
    finite("aero.c2w", a.c2w)?;
    finite("aero.c3th", a.c3th)?;
    finite("aero.c3v", a.c3v)?;
    finite("aero.c3w", a.c3w)
}

/// The field names of `sym_roots[j − 1]`, so an error can name the entry at fault.
const SYM_ROOT_FIELDS: [&str; 8] = [
    "sym_roots[0]",
    "sym_roots[1]",
    "sym_roots[2]",
    "sym_roots[3]",
    "sym_roots[4]",
    "sym_roots[5]",
    "sym_roots[6]",
    "sym_roots[7]",
];

/// The Irvine root `b` of `sym<j>` (`1 ≤ j ≤ 8`, checked by the caller), if finite.
pub fn sym_root(inputs: &KernelInputs, j: u32) -> Result<f64, AssembleError> {
    let idx = (j as usize)
        .saturating_sub(1)
        .min(SYM_ROOT_FIELDS.len() - 1);
    let b = inputs.sym_roots[idx];
    finite(SYM_ROOT_FIELDS[idx], b)?;
    Ok(b)
}
