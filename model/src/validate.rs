//! The one validation of values in `gallop-model`: every rule a number must obey, each a
//! function here returning the one error type [`InvalidValue`], which names the field, shows
//! the value and says what it must be (docs/case-files.md, docs/cli.md "Errors").
//!
//! The case file ([`crate::case`]), its variants ([`crate::case::Case::replace`], used by
//! `study` and `map`), the kernel inputs every assembler checks ([`kernel_inputs`]) and the
//! complete model all go through these rules, so a value is accepted or refused the same way
//! wherever it comes from.

use gallop_kernels::{KernelInputs, MAX_SYM_INDEX};
use thiserror::Error;

/// A value that breaks its rule: one sentence naming the field, the value and the rule.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("`{field}` is {value}: {reason}")]
pub struct InvalidValue {
    /// The field at fault, as the user wrote it (`cable.mass`, `--sag`) or as the kernel
    /// inputs name it (`kernel input kappa`).
    pub field: String,
    /// The value, as [`number`] prints it (or as written, for text).
    pub value: String,
    /// What it must be, as a clause: "it must be positive".
    pub reason: String,
}

impl InvalidValue {
    /// The error for `field` holding the number `value`.
    pub fn new(field: impl Into<String>, value: f64, reason: impl Into<String>) -> Self {
        InvalidValue {
            field: field.into(),
            value: number(value),
            reason: reason.into(),
        }
    }

    /// The error for `field` holding the text `value` (shown quoted).
    pub fn text(field: impl Into<String>, value: &str, reason: impl Into<String>) -> Self {
        InvalidValue {
            field: field.into(),
            value: format!("{value:?}"),
            reason: reason.into(),
        }
    }
}

/// `value` printed for a message: as written when it is short (`267`, `0.0044`, `-44.4`),
/// else to 10 significant digits, in fixed notation between 1e-4 and 1e12 and in scientific
/// notation outside (`1e-308`, not 309 digits).
pub fn number(value: f64) -> String {
    let plain = format!("{value}");
    if !value.is_finite() || plain.len() <= 12 {
        return plain;
    }
    let magnitude = value.abs();
    if (1e-4..1e12).contains(&magnitude) {
        let decimals = (9 - magnitude.log10().floor() as i32).max(0) as usize;
        let fixed = format!("{value:.decimals$}");
        return if fixed.contains('.') {
            fixed
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_string()
        } else {
            fixed
        };
    }
    let scientific = format!("{value:.9e}");
    match scientific.split_once('e') {
        Some((mantissa, exponent)) if mantissa.contains('.') => {
            let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
            format!("{mantissa}e{exponent}")
        }
        _ => scientific,
    }
}

/// `value` if it is finite.
pub fn finite(field: &str, value: f64) -> Result<f64, InvalidValue> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(InvalidValue::new(
            field,
            value,
            "it must be a finite number",
        ))
    }
}

/// `value` if it is finite and `> 0`.
pub fn positive(field: &str, value: f64) -> Result<f64, InvalidValue> {
    if finite(field, value)? > 0.0 {
        Ok(value)
    } else {
        Err(InvalidValue::new(field, value, "it must be positive"))
    }
}

/// The rule of [`damping_ratio`]: `0 ≤ value < 1` (NaN fails).
fn is_damping_ratio(value: f64) -> bool {
    (0.0..1.0).contains(&value)
}

/// `value` if it is finite and `≥ 0`.
pub fn non_negative(field: &str, value: f64) -> Result<f64, InvalidValue> {
    if finite(field, value)? >= 0.0 {
        Ok(value)
    } else {
        Err(InvalidValue::new(field, value, "it must be at least 0"))
    }
}

/// `value` if it is a damping ratio: finite, `0 ≤ value < 1` (docs/model.md §6).
pub fn damping_ratio(field: &str, value: f64) -> Result<f64, InvalidValue> {
    if is_damping_ratio(finite(field, value)?) {
        Ok(value)
    } else {
        Err(InvalidValue::new(
            field,
            value,
            "it must be a damping ratio, at least 0 and less than 1",
        ))
    }
}

/// `value` if it is finite and within `[low, high]`; `reason` says why when it is not.
pub fn within(
    field: &str,
    value: f64,
    low: f64,
    high: f64,
    reason: &str,
) -> Result<f64, InvalidValue> {
    if (low..=high).contains(&finite(field, value)?) {
        Ok(value)
    } else {
        Err(InvalidValue::new(field, value, reason))
    }
}

/// The largest wind speed (m/s) the model is asked about: three times the speed of sound,
/// far beyond the quasi-steady incompressible aerodynamics of docs/model.md §4 (which end
/// well below 100 m/s), and below the winds at which the continuation of the path in `U`
/// loses its step.
pub const MAX_WIND: f64 = 1000.0;

/// The range of wind speeds the model is asked about, as every refusal of a wind beyond
/// [`MAX_WIND`] states it (here and in the model's own errors).
pub const WIND_RANGE: &str = "from 0 to 1000 m/s (three times the speed of sound, far beyond the model's quasi-steady aerodynamics)";

/// `value` if it is a wind speed the model is asked about (m/s): finite, from 0 to
/// [`MAX_WIND`]; `field` names it (`--wind`, `wind.to`, Python's `wind`).
pub fn wind_speed(field: &str, value: f64) -> Result<f64, InvalidValue> {
    within(
        field,
        value,
        0.0,
        MAX_WIND,
        &format!("it must be {WIND_RANGE}"),
    )
}

/// The largest magnitude (N/m) of a static load `b3` the complete model's check accepts.
pub const MAX_STATIC_LOAD: f64 = 1e6;

/// `value` if it is a static load `b3` of the complete model's check (N/m, docs/model.md §8):
/// finite, non-zero and of magnitude at most [`MAX_STATIC_LOAD`]. The check is linear in the
/// load (its agreements are ratios), so a larger load says nothing more, and no cable carries
/// one (a heavily iced cable in a storm carries tens of N/m).
pub fn static_load(field: &str, value: f64) -> Result<f64, InvalidValue> {
    if value.is_finite() && value != 0.0 && value.abs() <= MAX_STATIC_LOAD {
        Ok(value)
    } else {
        Err(InvalidValue::new(
            field,
            value,
            "it must be a non-zero number of magnitude at most 1e6 N/m",
        ))
    }
}

/// Every scalar field of `inputs` as an assembler needs it (docs/model.md §3–6): span, mass,
/// tension, `EA`, `EI`, `GJ`, `kappa` positive; `0 ≤ damping < 1`; the Appendix B
/// coefficients finite. The Irvine roots are checked where they are used ([`sym_root`]).
/// Allocates nothing unless a value is refused (it runs at every wind of a sweep).
pub fn kernel_inputs(inputs: &KernelInputs) -> Result<(), InvalidValue> {
    if kernel_inputs_hold(inputs) {
        Ok(())
    } else {
        kernel_input_at_fault(inputs)
    }
}

/// The error of [`kernel_inputs`], naming the first field that breaks its rule.
#[cold]
#[inline(never)]
fn kernel_input_at_fault(inputs: &KernelInputs) -> Result<(), InvalidValue> {
    let fields = KernelInputFields::of(inputs);
    for (field, value) in fields.twist.into_iter().chain(fields.positive) {
        positive(field, value)?;
    }
    damping_ratio(fields.damping.0, fields.damping.1)?;
    for (field, value) in fields.aero {
        finite(field, value)?;
    }
    Ok(())
}

/// Whether every rule of [`kernel_inputs`] holds, decided without naming a field so that valid
/// inputs (those of every wind of a sweep) pass without a branch per field: all fields
/// finite ([`all_finite`]), the positive ones positive if their smallest is, the damping a
/// damping ratio.
fn kernel_inputs_hold(inputs: &KernelInputs) -> bool {
    let fields = KernelInputFields::of(inputs);
    let positive = (fields.twist.iter().chain(&fields.positive)).map(|&(_, value)| value);
    let others = (fields.aero.iter().chain([&fields.damping])).map(|&(_, value)| value);
    let smallest = positive.clone().fold(f64::INFINITY, f64::min);
    all_finite(positive.chain(others)) && smallest > 0.0 && is_damping_ratio(fields.damping.1)
}

/// Whether every one of `values` is finite, the one test that the per-wind checks of kernel
/// inputs, Galerkin matrices and state matrices make before they look for the value to
/// name. Their sum decides it at the cost of the additions (it is finite only if each value
/// is: a NaN or an infinity spoils it); only where the sum is not (a value at fault, or
/// finite values whose sum overflows) is each value looked at.
pub(crate) fn all_finite<I>(values: I) -> bool
where
    I: IntoIterator<Item = f64>,
    I::IntoIter: Clone,
{
    let values = values.into_iter();
    values.clone().sum::<f64>().is_finite() || values.fold(true, |all, x| all & x.is_finite())
}

/// The scalar fields of [`KernelInputs`] by the rule [`kernel_inputs`] checks them under, each
/// with the name its error gives, in the order they are checked: the one list of them.
struct KernelInputFields {
    /// What the slave twist reads ([`twist_fields`]): span, `EI`, `GJ`, `kappa`, positive.
    twist: [(&'static str, f64); 4],
    /// Mass, tension, `EA`: positive.
    positive: [(&'static str, f64); 3],
    /// The damping ratio.
    damping: (&'static str, f64),
    /// The Appendix B coefficients: finite.
    aero: [(&'static str, f64); 6],
}

impl KernelInputFields {
    fn of(inputs: &KernelInputs) -> Self {
        let a = &inputs.aero;
        KernelInputFields {
            twist: [
                ("kernel input span", inputs.span),
                ("kernel input ei", inputs.ei),
                ("kernel input gj", inputs.gj),
                ("kernel input kappa", inputs.kappa),
            ],
            positive: [
                ("kernel input mass", inputs.mass),
                ("kernel input tension", inputs.tension),
                ("kernel input ea", inputs.ea),
            ],
            damping: ("kernel input damping", inputs.damping),
            aero: [
                ("kernel input aero.c2th", a.c2th),
                ("kernel input aero.c2v", a.c2v),
                ("kernel input aero.c2w", a.c2w),
                ("kernel input aero.c3th", a.c3th),
                ("kernel input aero.c3v", a.c3v),
                ("kernel input aero.c3w", a.c3w),
            ],
        }
    }
}

/// The fields the slave twist of docs/model.md §5 reads: span, `EI`, `GJ`, `kappa`, all
/// positive.
pub fn twist_fields(inputs: &KernelInputs) -> Result<(), InvalidValue> {
    for (field, value) in KernelInputFields::of(inputs).twist {
        positive(field, value)?;
    }
    Ok(())
}

/// The Irvine root `b` of `sym<j>` carried by `inputs` (docs/model.md §5), if `j` is in
/// `1..=MAX_SYM_INDEX` and the root is finite and positive.
pub fn sym_root(inputs: &KernelInputs, j: u32) -> Result<f64, InvalidValue> {
    let field = || format!("kernel input sym_roots[{}]", j.saturating_sub(1));
    let index = (j as usize)
        .checked_sub(1)
        .filter(|&i| i < MAX_SYM_INDEX)
        .ok_or_else(|| {
            InvalidValue::new(
                field(),
                f64::from(j),
                format!("sym<j> needs 1 ≤ j ≤ {MAX_SYM_INDEX}"),
            )
        })?;
    let b = inputs.sym_roots[index];
    if b.is_finite() && b > 0.0 {
        Ok(b)
    } else {
        Err(InvalidValue::new(field(), b, "it must be positive"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn valid_kernel_inputs() -> KernelInputs {
        KernelInputs {
            span: 267.0,
            mass: 2.0,
            tension: 5.0e4,
            ea: 29.7e6,
            ei: 2100.0,
            gj: 159.0,
            kappa: 1e-3,
            damping: 0.0044,
            aero: gallop_kernels::AeroCoefficients {
                c2th: 1.0,
                c2v: -0.5,
                c2w: 0.1,
                c3th: 0.2,
                c3v: 0.3,
                c3w: -0.4,
            },
            sym_roots: [7.0; MAX_SYM_INDEX],
        }
    }

    // Protects the fast path of `kernel_inputs`: breaking any one field, by every kind of
    // bad value its rule refuses, is refused, and the error names that field; valid inputs,
    // including the edges of the rules, pass.
    #[test]
    fn kernel_inputs_refuse_each_bad_field_by_name() {
        type Field = (&'static str, fn(&mut KernelInputs) -> &mut f64);
        let positive: [Field; 7] = [
            ("span", |i| &mut i.span),
            ("ei", |i| &mut i.ei),
            ("gj", |i| &mut i.gj),
            ("kappa", |i| &mut i.kappa),
            ("mass", |i| &mut i.mass),
            ("tension", |i| &mut i.tension),
            ("ea", |i| &mut i.ea),
        ];
        let finite: [Field; 6] = [
            ("aero.c2th", |i| &mut i.aero.c2th),
            ("aero.c2v", |i| &mut i.aero.c2v),
            ("aero.c2w", |i| &mut i.aero.c2w),
            ("aero.c3th", |i| &mut i.aero.c3th),
            ("aero.c3v", |i| &mut i.aero.c3v),
            ("aero.c3w", |i| &mut i.aero.c3w),
        ];
        let damping: Field = ("damping", |i| &mut i.damping);
        let cases = (positive
            .iter()
            .map(|f| (f, &[0.0, -1.0, f64::NAN, f64::INFINITY][..])))
        .chain(
            finite
                .iter()
                .map(|f| (f, &[f64::NAN, f64::INFINITY, f64::NEG_INFINITY][..])),
        )
        .chain([(&damping, &[-1e-9, 1.0, f64::NAN, f64::INFINITY][..])]);
        let mut refused = 0;
        for ((name, field), bad) in cases {
            for &value in bad {
                let mut inputs = valid_kernel_inputs();
                *field(&mut inputs) = value;
                let error = kernel_inputs(&inputs).expect_err(name);
                assert_eq!(error.field, format!("kernel input {name}"), "{value}");
                refused += 1;
            }
        }
        assert_eq!(refused, 7 * 4 + 6 * 3 + 4);
        let mut edges = valid_kernel_inputs();
        edges.damping = 0.0;
        edges.aero.c2v = 0.0;
        edges.kappa = f64::MIN_POSITIVE;
        assert_eq!(kernel_inputs(&valid_kernel_inputs()), Ok(()));
        assert_eq!(kernel_inputs(&edges), Ok(()));
        // Valid values whose sum overflows pass: `all_finite` then looks at each one.
        let mut huge = valid_kernel_inputs();
        huge.ea = f64::MAX;
        huge.tension = f64::MAX;
        assert!(kernel_inputs_hold(&huge));
        assert_eq!(kernel_inputs(&huge), Ok(()));
    }

    // Protects the messages' numbers: short values as written, long ones to 10 digits.
    #[test]
    fn numbers_in_messages_are_readable() {
        assert_eq!(number(267.0), "267");
        assert_eq!(number(-44.4), "-44.4");
        assert_eq!(number(1e-308), "1e-308");
        assert_eq!(number(0.1 + 0.2), "0.3");
        assert_eq!(number(123456.789012345), "123456.789");
        assert_eq!(number(-1.234567890123e-7), "-1.23456789e-7");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(f64::NEG_INFINITY), "-inf");
    }

    // Protects the rules and their sentences.
    #[test]
    fn rules_name_the_field_and_say_what_it_must_be() {
        assert_eq!(positive("cable.mass", 2.0), Ok(2.0));
        let e = positive("cable.mass", -1.0).expect_err("negative");
        assert_eq!(e.to_string(), "`cable.mass` is -1: it must be positive");
        let e = finite("air.density", f64::INFINITY).expect_err("infinite");
        assert_eq!(
            e.to_string(),
            "`air.density` is inf: it must be a finite number"
        );
        assert_eq!(damping_ratio("cable.damping", 0.0), Ok(0.0));
        assert!(damping_ratio("cable.damping", 1.0).is_err());
        assert!(non_negative("wind.from", -0.5).is_err());
        assert!(within("x", 2.0, 0.0, 1.0, "it must be in [0, 1]").is_err());
    }
}
