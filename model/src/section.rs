//! Aerodynamic sections (docs/model.md §1): drag and lift curves `C_D(alpha)`, `C_L(alpha)` against the
//! angle of attack `alpha` measured from the section's own reference axis.
//!
//! The angle of attack of eq. (21) is `gamma`, zero at no wind, and `alpha = gamma + theta0`;
//! derivatives `'` are with respect to `gamma`, which equal those with respect to `alpha`.

use crate::spline::CubicSpline;
use std::path::Path;
use thiserror::Error;

/// The header a section table must have, exactly and in this order (docs/model.md §1, docs/case-files.md).
pub const TABLE_HEADER: [&str; 3] = ["alpha_deg", "cd", "cl"];

/// One coefficient curve of an analytic section (docs/model.md §1, docs/case-files.md).
#[derive(Debug, Clone, PartialEq)]
pub enum Curve {
    /// `sum_k c_k alpha^k`, `alpha` in radians, ascending powers.
    Polynomial(Vec<f64>),
    /// `sum_{k≥0} a_k cos(k alpha) + sum_{k≥1} b_k sin(k alpha)` (docs/cli.md): `cos[i]` is
    /// `a_i` (`k = 0..`), `sin[i]` is `b_{i+1}` (`k = 1..`).
    Fourier {
        /// Cosine coefficients `a_0, a_1, …`.
        cos: Vec<f64>,
        /// Sine coefficients `b_1, b_2, …`.
        sin: Vec<f64>,
    },
}

/// A measured table `alpha_deg, cd, cl`, interpolated by natural C² cubic splines (docs/model.md §1).
#[derive(Debug, Clone, PartialEq)]
pub struct TableSection {
    /// Drag against `alpha` (rad).
    pub drag: CubicSpline,
    /// Lift against `alpha` (rad).
    pub lift: CubicSpline,
    /// Where the table came from, for messages.
    pub source: String,
}

/// The curves of a section.
#[derive(Debug, Clone, PartialEq)]
pub enum SectionCurves {
    /// Drag and lift each as a polynomial or a Fourier series.
    Analytic {
        /// `C_D(alpha)`.
        drag: Curve,
        /// `C_L(alpha)`.
        lift: Curve,
    },
    /// A measured table.
    Table(TableSection),
}

/// An aerodynamic section with its rotation `theta0` at no wind (docs/model.md §1).
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// The section's name (`"CS1-like"` …), shown in reports.
    pub name: String,
    /// Rotation `theta0` of the section's reference axis at no wind (rad).
    pub theta0: f64,
    /// The coefficient curves.
    pub curves: SectionCurves,
}

/// Drag and lift and their derivatives at one angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionValues {
    /// `c_d`.
    pub cd: f64,
    /// `c_d' = dc_d/dgamma` (per rad).
    pub cd_prime: f64,
    /// `c_l`.
    pub cl: f64,
    /// `c_l' = dc_l/dgamma` (per rad).
    pub cl_prime: f64,
    /// `c_d'' = d²c_d/dgamma²` (per rad²), for the derivatives of the state and of the
    /// Appendix B coefficients (sensitivities, folds).
    pub cd_second: f64,
    /// `c_l'' = d²c_l/dgamma²` (per rad²).
    pub cl_second: f64,
}

impl SectionValues {
    /// The values of the two curves' `[value, slope, curvature]` at one angle.
    fn of(drag: [f64; 3], lift: [f64; 3]) -> Self {
        SectionValues {
            cd: drag[0],
            cd_prime: drag[1],
            cd_second: drag[2],
            cl: lift[0],
            cl_prime: lift[1],
            cl_second: lift[2],
        }
    }
}

/// An error building or evaluating a section.
#[derive(Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum SectionError {
    /// The angle lies outside a measured table.
    #[error(
        "angle of attack {alpha_deg:.3}° is outside the table {table} ({}° to {}°)",
        crate::validate::number(*min_deg),
        crate::validate::number(*max_deg)
    )]
    OutsideTable {
        /// The angle asked for (degrees).
        alpha_deg: f64,
        /// The table's file.
        table: String,
        /// Its first angle (degrees).
        min_deg: f64,
        /// Its last angle (degrees).
        max_deg: f64,
    },
    /// A table file could not be read or is malformed.
    #[error("section table {table}: {message}")]
    Table {
        /// The table's file.
        table: String,
        /// What is wrong, naming the line or value.
        message: String,
    },
    /// `theta0` outside the angles of a table: the angle of attack at no wind has no data.
    #[error(
        "`section.theta0_deg` is {}: it must lie within the angles of the table {table} ({}° to {}°), since it is the angle of attack at no wind",
        crate::validate::number(*theta0_deg),
        crate::validate::number(*min_deg),
        crate::validate::number(*max_deg)
    )]
    Theta0OutsideTable {
        /// `theta0` (degrees).
        theta0_deg: f64,
        /// The table's file.
        table: String,
        /// Its first angle (degrees).
        min_deg: f64,
        /// Its last angle (degrees).
        max_deg: f64,
    },
    /// A coefficient is not a finite number.
    #[error("`{field}` holds {value}, which is not a finite number")]
    NotFinite {
        /// The field.
        field: String,
        /// Its value.
        value: f64,
    },
    /// A curve with no coefficients.
    #[error("`{field}` has no coefficients")]
    EmptyCurve {
        /// The field.
        field: String,
    },
    /// A drag coefficient that is not positive somewhere (drag always opposes the relative
    /// wind, docs/model.md §1).
    #[error(
        "`{field}` gives C_D = {} at alpha = {}°, but a drag coefficient must be positive at every angle of attack",
        crate::validate::number(*value),
        crate::validate::number(*alpha_deg)
    )]
    NegativeDrag {
        /// The field.
        field: String,
        /// The angle (degrees) of the smallest value found.
        alpha_deg: f64,
        /// That value.
        value: f64,
    },
}

impl Curve {
    /// Value and derivative with respect to `alpha` (rad) at `alpha`.
    pub fn value_and_slope(&self, alpha: f64) -> (f64, f64) {
        let [value, slope, _] = self.derivatives(alpha);
        (value, slope)
    }

    /// `[value, first, second derivative]` with respect to `alpha` (rad) at `alpha`.
    pub fn derivatives(&self, alpha: f64) -> [f64; 3] {
        match self {
            Curve::Polynomial(c) => {
                // Horner for the value and both derivatives together.
                let (mut value, mut slope, mut curvature) = (0.0, 0.0, 0.0);
                for &ck in c.iter().rev() {
                    curvature = curvature * alpha + 2.0 * slope;
                    slope = slope * alpha + value;
                    value = value * alpha + ck;
                }
                [value, slope, curvature]
            }
            Curve::Fourier { cos, sin } => {
                let mut sums = [0.0; 3];
                for (k, harmonic) in Harmonics::new(alpha)
                    .take(fourier_order(cos, sin))
                    .enumerate()
                {
                    add_harmonic(cos, sin, k, harmonic, &mut sums);
                }
                sums
            }
        }
    }
}

/// `[value, first, second derivative]` of both curves at `alpha` (rad); two Fourier curves
/// share one sequence of harmonics (one `sin_cos` for both), with the sums of
/// [`Curve::derivatives`] term for term.
fn pair_derivatives(drag: &Curve, lift: &Curve, alpha: f64) -> ([f64; 3], [f64; 3]) {
    fourier_pair_derivatives(drag, lift, alpha)
        .unwrap_or_else(|| (drag.derivatives(alpha), lift.derivatives(alpha)))
}

/// The value and the first `D − 1` derivatives of two Fourier curves at `alpha` (rad), from
/// one sequence of harmonics; `None` unless both curves are Fourier series.
fn fourier_pair_derivatives<const D: usize>(
    drag: &Curve,
    lift: &Curve,
    alpha: f64,
) -> Option<([f64; D], [f64; D])> {
    let (
        Curve::Fourier {
            cos: drag_cos,
            sin: drag_sin,
        },
        Curve::Fourier {
            cos: lift_cos,
            sin: lift_sin,
        },
    ) = (drag, lift)
    else {
        return None;
    };
    let (drag_order, lift_order) = (
        fourier_order(drag_cos, drag_sin),
        fourier_order(lift_cos, lift_sin),
    );
    let (mut drag_sums, mut lift_sums) = ([0.0; D], [0.0; D]);
    for (k, harmonic) in Harmonics::new(alpha)
        .take(drag_order.max(lift_order))
        .enumerate()
    {
        if k < drag_order {
            add_harmonic(drag_cos, drag_sin, k, harmonic, &mut drag_sums);
        }
        if k < lift_order {
            add_harmonic(lift_cos, lift_sin, k, harmonic, &mut lift_sums);
        }
    }
    Some((drag_sums, lift_sums))
}

/// The number of harmonics `k = 0, 1, …` a Fourier curve with these coefficients uses.
fn fourier_order(cos: &[f64], sin: &[f64]) -> usize {
    cos.len().max(sin.len() + 1)
}

/// Adds harmonic `k`, `(sin k alpha, cos k alpha)`, of the Fourier curve `cos`, `sin` to its
/// `[value, first, second, … derivative]` sums: the `d`-th derivative of `a cos(k alpha)` is
/// `a k^d` times `cos, −sin, −cos, sin` (`d = 0, 1, 2, 3`, then again), that of `b sin(k alpha)`
/// `b k^d` times `sin, cos, −sin, −cos`; `a k^d` is formed as `((a k) k) …`.
fn add_harmonic<const D: usize>(
    cos: &[f64],
    sin: &[f64],
    k: usize,
    (s, c): (f64, f64),
    sums: &mut [f64; D],
) {
    // Exact for every index a curve can have; the signed conversion is one instruction.
    let kf = k as i64 as f64;
    if let Some(&a) = cos.get(k) {
        let mut factor = a;
        for (d, sum) in sums.iter_mut().enumerate() {
            match d % 4 {
                0 => *sum += factor * c,
                1 => *sum -= factor * s,
                2 => *sum -= factor * c,
                _ => *sum += factor * s,
            }
            factor *= kf;
        }
    }
    if let Some(&b) = k.checked_sub(1).and_then(|i| sin.get(i)) {
        let mut factor = b;
        for (d, sum) in sums.iter_mut().enumerate() {
            match d % 4 {
                0 => *sum += factor * s,
                1 => *sum += factor * c,
                2 => *sum -= factor * s,
                _ => *sum -= factor * c,
            }
            factor *= kf;
        }
    }
}

/// `(sin k alpha, cos k alpha)` for `k = 0, 1, 2, …`: one `sin_cos(alpha)`, then each harmonic
/// from the one before by the rotation `(s, c) ← (s cos alpha + c sin alpha, c cos alpha −
/// s sin alpha)`, restarted from an exact `sin_cos(k alpha)` every [`Harmonics::RESTART`]
/// harmonics so that the rounding of the recurrence (about one ulp per step) stays below
/// `RESTART` ulp at every order.
struct Harmonics {
    alpha: f64,
    k: usize,
    /// `(sin k alpha, cos k alpha)` of the next harmonic.
    next: (f64, f64),
    /// `(sin alpha, cos alpha)`.
    step: (f64, f64),
}

impl Harmonics {
    const RESTART: usize = 16;

    fn new(alpha: f64) -> Self {
        Harmonics {
            alpha,
            k: 0,
            next: (0.0, 1.0),
            step: alpha.sin_cos(),
        }
    }
}

impl Iterator for Harmonics {
    type Item = (f64, f64);

    fn next(&mut self) -> Option<(f64, f64)> {
        let current = self.next;
        self.k += 1;
        let (s, c) = current;
        let (s1, c1) = self.step;
        self.next = if self.k.is_multiple_of(Self::RESTART) {
            (self.k as f64 * self.alpha).sin_cos()
        } else {
            (s * c1 + c * s1, c * c1 - s * s1)
        };
        Some(current)
    }
}

impl Section {
    /// A section with polynomial drag and lift (ascending powers of `alpha` in rad, docs/cli.md's
    /// `{ polynomial = [...] }`) and rotation `theta0` (rad).
    pub fn polynomial(name: &str, drag: &[f64], lift: &[f64], theta0: f64) -> Self {
        Self {
            name: name.into(),
            theta0,
            curves: SectionCurves::Analytic {
                drag: Curve::Polynomial(drag.to_vec()),
                lift: Curve::Polynomial(lift.to_vec()),
            },
        }
    }

    /// The illustrative `CS1-like` section of docs/model.md §1 (not the Yu et al. wind-tunnel data):
    /// `C_D = 1.20 + 0.60 alpha²`, `C_L = −1.60 alpha + 2.00 alpha³`, `theta0 = 0`.
    pub fn cs1_like() -> Self {
        Self {
            name: "CS1-like".into(),
            theta0: 0.0,
            curves: SectionCurves::Analytic {
                drag: Curve::Polynomial(vec![1.20, 0.0, 0.60]),
                lift: Curve::Polynomial(vec![0.0, -1.60, 0.0, 2.00]),
            },
        }
    }

    /// The illustrative `CS2-like` section of docs/model.md §1 (not Tunstall's wind-tunnel data):
    /// `C_D = 1.10 + 0.10 cos 2alpha + 0.05 cos 4alpha`, `C_L = −0.45 sin 2alpha + 0.35 sin 4alpha`,
    /// `theta0 = −44.4°`.
    pub fn cs2_like() -> Self {
        Self {
            name: "CS2-like".into(),
            theta0: (-44.4f64).to_radians(),
            curves: SectionCurves::Analytic {
                drag: Curve::Fourier {
                    cos: vec![1.10, 0.0, 0.10, 0.0, 0.05],
                    sin: vec![],
                },
                lift: Curve::Fourier {
                    cos: vec![],
                    sin: vec![0.0, -0.45, 0.0, 0.35],
                },
            },
        }
    }

    /// True for the two illustrative sections of docs/model.md §1, which reports must label as such.
    pub fn is_illustrative(&self) -> bool {
        matches!(self.name.as_str(), "CS1-like" | "CS2-like")
    }

    /// `C_D, C_L` and their slopes at the section angle `alpha` (rad).
    pub fn at_alpha(&self, alpha: f64) -> Result<SectionValues, SectionError> {
        match &self.curves {
            SectionCurves::Analytic { drag, lift } => {
                let (drag, lift) = pair_derivatives(drag, lift, alpha);
                Ok(SectionValues::of(drag, lift))
            }
            SectionCurves::Table(t) => t.at_alpha(alpha),
        }
    }

    /// `c_d, c_l` and their `gamma`-derivatives at the angle of attack `gamma` of eq. (21)
    /// (rad): `alpha = gamma + theta0` (docs/model.md §1).
    pub fn at_gamma(&self, gamma: f64) -> Result<SectionValues, SectionError> {
        self.at_alpha(self.alpha_of(gamma))
    }

    /// The section angle `alpha = gamma + theta0` (rad) of the angle of attack `gamma` of
    /// eq. (21) (docs/model.md §1).
    fn alpha_of(&self, gamma: f64) -> f64 {
        gamma + self.theta0
    }

    /// [`Self::at_gamma`], the same numbers, and where both curves are Fourier series their
    /// jet there (`None` otherwise), from which [`Self::at_gamma_near`] takes the values at a
    /// nearby angle.
    pub(crate) fn jet_at_gamma(
        &self,
        gamma: f64,
    ) -> Result<(SectionValues, Option<SectionJet>), SectionError> {
        let alpha = self.alpha_of(gamma);
        if let SectionCurves::Analytic { drag, lift } = &self.curves
            && let Some((d, l)) = fourier_pair_derivatives::<JET_ORDERS>(drag, lift, alpha)
        {
            let values = SectionValues::of([d[0], d[1], d[2]], [l[0], l[1], l[2]]);
            let jet = SectionJet {
                alpha,
                drag: d,
                lift: l,
            };
            return Ok((values, Some(jet)));
        }
        Ok((self.at_alpha(alpha)?, None))
    }

    /// [`Self::at_gamma`] at `gamma` (rad), by Taylor's formula from `jet` (a jet of this
    /// section's curves, [`Self::jet_at_gamma`]) where the angles are so close that the
    /// formula's remainder lies below the rounding of summing the series at `gamma` itself
    /// ([`SectionJet::values_at`]); else evaluated there.
    pub(crate) fn at_gamma_near(
        &self,
        gamma: f64,
        jet: Option<&SectionJet>,
    ) -> Result<SectionValues, SectionError> {
        let alpha = self.alpha_of(gamma);
        if let (Some(jet), SectionCurves::Analytic { drag, lift }) = (jet, &self.curves)
            && let Some(values) = jet.values_at(alpha, drag, lift)
        {
            return Ok(values);
        }
        self.at_alpha(alpha)
    }
}

/// How many of a curve's derivatives a [`SectionJet`] holds, its value included: up to the
/// fourth.
const JET_ORDERS: usize = 5;

/// The values and derivatives up to the fourth of an analytic section's two Fourier curves
/// at one angle `alpha` (rad). Near `alpha` their values, slopes and curvatures follow by
/// Taylor's formula, whose remainder after the fourth derivative a bound on the fifth
/// controls ([`remainder_fits`]); along a path Newton's last evaluation of the swing leaves
/// the landed swing about `1e-9` rad away, where that remainder is some `1e-25` of the
/// curvature's size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SectionJet {
    alpha: f64,
    /// `C_D` and its first four derivatives at `alpha`.
    drag: [f64; JET_ORDERS],
    /// The same of `C_L`.
    lift: [f64; JET_ORDERS],
}

impl SectionJet {
    /// The values at `alpha` (rad) of the curves `drag`, `lift` this jet was taken of, by
    /// Taylor's formula from the jet's angle, where its remainder lies below the rounding of
    /// summing the series at `alpha` ([`remainder_fits`]); else `None`.
    fn values_at(&self, alpha: f64, drag: &Curve, lift: &Curve) -> Option<SectionValues> {
        let step = alpha - self.alpha;
        let exact = |curve: &Curve| match curve {
            Curve::Fourier { cos, sin } => remainder_fits(fourier_order(cos, sin), step),
            Curve::Polynomial(_) => false,
        };
        (exact(drag) && exact(lift))
            .then(|| SectionValues::of(taylor(&self.drag, step), taylor(&self.lift, step)))
    }
}

/// Whether Taylor's formula through the fourth derivative, with step `step` (rad), gives the
/// value, slope and curvature of a Fourier curve of `order` harmonics (`k ≤ K = order − 1`)
/// within half a unit roundoff `eps/2` of the sizes `M_d = Σ k^d (|a_k| + |b_k|)` that
/// summing its series rounds by (`d = 0, 1, 2`).
///
/// The remainder of the `d`-th derivative is at most `M₅ h^(5−d) / (5−d)!` (`h = |step|`),
/// and `M₅ ≤ K⁴ M₁`, `M₁ ≤ M₂`, `M₁ ≤ K M₀` (`1 ≤ k ≤ K` in every term that counts). With
/// `x = K h ≤ 1` the three conditions follow from `K⁴ h³ ≤ 3 eps`: the curvature's is
/// `K⁴ h³ / 6 ≤ eps/2`, and the slope's `x⁴ / 24` and the value's `x⁵ / 120` are smaller.
fn remainder_fits(order: usize, step: f64) -> bool {
    let k = order.saturating_sub(1) as f64;
    let (h, k2) = (step.abs(), k * k);
    k * h <= 1.0 && k2 * k2 * h * h * h <= 3.0 * f64::EPSILON
}

/// `[value, slope, curvature]` at `step` (rad) from the value and derivatives `jet` by
/// Taylor's formula through the fourth derivative, nested as in Horner's rule.
fn taylor(jet: &[f64; JET_ORDERS], step: f64) -> [f64; 3] {
    let [f0, f1, f2, f3, f4] = *jet;
    let h = step;
    [
        f0 + h * (f1 + h / 2.0 * (f2 + h / 3.0 * (f3 + h / 4.0 * f4))),
        f1 + h * (f2 + h / 2.0 * (f3 + h / 3.0 * f4)),
        f2 + h * (f3 + h / 2.0 * f4),
    ]
}

impl TableSection {
    /// Drag, lift and slopes at `alpha` (rad); outside the table's range is an error.
    pub fn at_alpha(&self, alpha: f64) -> Result<SectionValues, SectionError> {
        let (lo, hi) = self.drag.range();
        if !(alpha >= lo && alpha <= hi) {
            return Err(SectionError::OutsideTable {
                alpha_deg: alpha.to_degrees(),
                table: self.source.clone(),
                min_deg: lo.to_degrees(),
                max_deg: hi.to_degrees(),
            });
        }
        Ok(SectionValues::of(
            self.drag.derivatives(alpha),
            self.lift.derivatives(alpha),
        ))
    }
}

impl Curve {
    /// Checks the curve (docs/model.md §1, docs/case-files.md): at least one coefficient, every coefficient finite.
    /// `field` is the curve's dotted case-file name (`section.drag`); errors name the exact
    /// coefficient, e.g. `section.drag.fourier.cos[2]` or `section.lift.polynomial[0]`.
    pub fn validate(&self, field: &str) -> Result<(), SectionError> {
        match self {
            Curve::Polynomial(c) => {
                let field = format!("{field}.polynomial");
                if c.is_empty() {
                    return Err(SectionError::EmptyCurve { field });
                }
                check_finite_coefficients(c, &field)
            }
            Curve::Fourier { cos, sin } => {
                let field = format!("{field}.fourier");
                if cos.is_empty() && sin.is_empty() {
                    return Err(SectionError::EmptyCurve { field });
                }
                check_finite_coefficients(cos, &format!("{field}.cos"))?;
                check_finite_coefficients(sin, &format!("{field}.sin"))
            }
        }
    }
}

/// Angles (per full turn) at which a Fourier drag curve is checked to be positive.
const DRAG_SAMPLES: usize = 3600;

/// A Fourier drag curve, periodic, must be positive at every angle: its smallest value on a
/// 0.1° grid over the full turn. (A polynomial is a fit over the angles it was made for, which
/// the case does not state, so it is not checked here.)
fn positive_fourier_drag(drag: &Curve) -> Result<(), SectionError> {
    if !matches!(drag, Curve::Fourier { .. }) {
        return Ok(());
    }
    let (alpha_deg, value) = (0..DRAG_SAMPLES)
        .map(|i| {
            let alpha_deg = -180.0 + 360.0 * i as f64 / DRAG_SAMPLES as f64;
            (alpha_deg, drag.value_and_slope(alpha_deg.to_radians()).0)
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0.0, 1.0));
    if value > 0.0 {
        return Ok(());
    }
    Err(SectionError::NegativeDrag {
        field: "section.drag".into(),
        alpha_deg,
        value,
    })
}

/// The first non-finite coefficient of `coefficients`, as an error naming `field[i]`.
fn check_finite_coefficients(coefficients: &[f64], field: &str) -> Result<(), SectionError> {
    match coefficients.iter().position(|c| !c.is_finite()) {
        Some(i) => Err(SectionError::NotFinite {
            field: format!("{field}[{i}]"),
            value: coefficients[i],
        }),
        None => Ok(()),
    }
}

impl Section {
    /// Checks an analytic section's curves ([`Section::validate_curves`]) and its angle
    /// ([`Section::validate_angle`]); errors name the case-file field
    /// (`section.drag.fourier.cos[2]`, `section.theta0_deg`).
    pub fn validate(&self) -> Result<(), SectionError> {
        self.validate_angle()?;
        self.validate_curves()
    }

    /// Checks that `theta0` (rad) is finite and, for a table, within its angles (the angle of
    /// attack at no wind).
    pub fn validate_angle(&self) -> Result<(), SectionError> {
        if !self.theta0.is_finite() {
            return Err(SectionError::NotFinite {
                field: "section.theta0_deg".into(),
                value: self.theta0.to_degrees(),
            });
        }
        match &self.curves {
            SectionCurves::Analytic { .. } => Ok(()),
            SectionCurves::Table(table) => {
                let (low, high) = table.drag.range();
                if (low..=high).contains(&self.theta0) {
                    Ok(())
                } else {
                    Err(SectionError::Theta0OutsideTable {
                        theta0_deg: self.theta0.to_degrees(),
                        table: table.source.clone(),
                        min_deg: low.to_degrees(),
                        max_deg: high.to_degrees(),
                    })
                }
            }
        }
    }

    /// Checks an analytic section's curves (docs/model.md §1; a Fourier drag curve positive
    /// at every angle). Tables were checked when read ([`TableSection::from_csv_path`]).
    pub fn validate_curves(&self) -> Result<(), SectionError> {
        match &self.curves {
            SectionCurves::Analytic { drag, lift } => {
                drag.validate("section.drag")?;
                lift.validate("section.lift")?;
                positive_fourier_drag(drag)
            }
            SectionCurves::Table(_) => Ok(()),
        }
    }
}

/// One parsed row of a section table: `alpha` (rad), `C_D`, `C_L`.
type TableRow = (f64, f64, f64);

impl TableSection {
    /// Reads a measured section table (docs/model.md §1, docs/case-files.md): CSV with the header exactly
    /// `alpha_deg,cd,cl`, at least two rows, every cell a finite number, `cd` positive, `alpha_deg` (degrees)
    /// strictly increasing; `alpha` is stored in radians and each curve interpolated by a
    /// natural C² cubic spline. `label` names the table in messages (and in
    /// [`TableSection::source`]); each error is one sentence naming it, the line and the value.
    pub fn from_csv_path(path: &Path, label: &str) -> Result<TableSection, SectionError> {
        if path.is_dir() {
            return Err(SectionError::Table {
                table: label.to_string(),
                message: "is a directory, not a CSV file".to_string(),
            });
        }
        let text = crate::bounded_read::read_text(path, crate::bounded_read::TABLE_LIMIT).map_err(
            |e| SectionError::Table {
                table: label.to_string(),
                message: e.describe("a section table"),
            },
        )?;
        Self::from_csv_text(&text, label)
    }

    /// [`TableSection::from_csv_path`] of the table's text.
    pub fn from_csv_text(text: &str, label: &str) -> Result<TableSection, SectionError> {
        let table_error = |message: String| SectionError::Table {
            table: label.to_string(),
            message,
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        check_header(&mut reader).map_err(table_error)?;
        let rows = read_rows(&mut reader).map_err(table_error)?;
        if rows.len() < 2 {
            return Err(table_error(match rows.len() {
                1 => "it has 1 data row, but a table needs at least 2".to_string(),
                n => format!("it has {n} data rows, but a table needs at least 2"),
            }));
        }
        let alpha: Vec<f64> = rows.iter().map(|r| r.0).collect();
        let cd: Vec<f64> = rows.iter().map(|r| r.1).collect();
        let cl: Vec<f64> = rows.iter().map(|r| r.2).collect();
        let spline_error = |e: crate::spline::SplineError| table_error(e.to_string());
        Ok(TableSection {
            drag: CubicSpline::natural(alpha.clone(), cd).map_err(spline_error)?,
            lift: CubicSpline::natural(alpha, cl).map_err(spline_error)?,
            source: label.to_string(),
        })
    }
}

/// Checks that the header is exactly [`TABLE_HEADER`]; the message names what was found.
fn check_header<R: std::io::Read>(reader: &mut csv::Reader<R>) -> Result<(), String> {
    let header = reader
        .headers()
        .map_err(|e| format!("line 1: the header cannot be read ({e})"))?;
    let found: Vec<&str> = header.iter().collect();
    if found != TABLE_HEADER {
        return Err(format!(
            "line 1: the header is `{}`, but it must be exactly `{}`",
            found.join(","),
            TABLE_HEADER.join(",")
        ));
    }
    Ok(())
}

/// Reads every data row, checking numbers and the order of `alpha_deg`.
fn read_rows<R: std::io::Read>(reader: &mut csv::Reader<R>) -> Result<Vec<TableRow>, String> {
    let mut rows: Vec<TableRow> = Vec::new();
    let mut previous_alpha_deg: Option<f64> = None;
    for record in reader.records() {
        let record = record.map_err(describe_csv_error)?;
        let line = record.position().map_or(0, |p| p.line());
        let cells = parse_row(&record, line)?;
        if let Some(previous) = previous_alpha_deg
            && cells[0] <= previous
        {
            return Err(format!(
                "line {line}: alpha_deg = {} is not greater than the previous row's {previous}, but alpha_deg must be strictly increasing",
                cells[0]
            ));
        }
        previous_alpha_deg = Some(cells[0]);
        if cells[1] <= 0.0 {
            return Err(format!(
                "line {line}: cd = {} at alpha_deg = {}, but a drag coefficient must be positive at every angle of attack",
                cells[1], cells[0]
            ));
        }
        rows.push((cells[0].to_radians(), cells[1], cells[2]));
    }
    Ok(rows)
}

/// The three cells of one row as finite numbers (`alpha_deg` still in degrees).
fn parse_row(record: &csv::StringRecord, line: u64) -> Result<[f64; 3], String> {
    let mut cells = [0.0; 3];
    for (column, (cell, value)) in TABLE_HEADER.iter().zip(cells.iter_mut()).enumerate() {
        let text = record.get(column).unwrap_or("");
        let parsed: f64 = text
            .parse()
            .map_err(|_| format!("line {line}: {cell} = `{text}` is not a number"))?;
        if !parsed.is_finite() {
            return Err(format!(
                "line {line}: {cell} = `{text}` is not a finite number"
            ));
        }
        *value = parsed;
    }
    Ok(cells)
}

/// A CSV reader error (e.g. a row with the wrong number of cells) as a message with its line.
fn describe_csv_error(error: csv::Error) -> String {
    match error.kind() {
        csv::ErrorKind::UnequalLengths {
            pos,
            expected_len,
            len,
        } => format!(
            "line {}: the row has {len} cell(s), but the header has {expected_len}",
            pos.as_ref().map_or(0, |p| p.line())
        ),
        _ => match error.position() {
            Some(p) => format!("line {}: {error}", p.line()),
            None => error.to_string(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonics_by_rotation_agree_with_direct_sines_and_cosines() {
        let mut worst: f64 = 0.0;
        for i in 0..400 {
            let alpha = -7.0 + 14.0 * (i as f64 + 0.37) / 400.0;
            for (k, (s, c)) in Harmonics::new(alpha).take(200).enumerate() {
                let ka = k as f64 * alpha;
                let (ds, dc) = ka.sin_cos();
                // The direct value carries the rounding of `k alpha` (half an ulp of it), the
                // recurrence that of its last restart's `k alpha` and about an ulp per step.
                let allowed = f64::EPSILON * ka.abs() + 32.0 * f64::EPSILON;
                worst = worst.max((s - ds).abs().max((c - dc).abs()) / allowed);
            }
        }
        assert!(worst <= 1.0, "worst {worst} of the allowed difference");
        assert!(worst > 0.0, "the recurrence is not the direct evaluation");
    }

    #[test]
    fn fourier_curves_match_their_term_by_term_derivatives() {
        let curve = Curve::Fourier {
            cos: vec![1.10, 0.3, 0.10, -0.2, 0.05],
            sin: vec![0.7, -0.45, 0.0, 0.35, 0.01, -0.02],
        };
        let Curve::Fourier { cos, sin } = &curve else {
            unreachable!()
        };
        for i in 0..100 {
            let alpha = -3.2 + 6.4 * i as f64 / 99.0;
            let mut direct = [0.0; 3];
            for (k, &a) in cos.iter().enumerate() {
                let (kf, (s, c)) = (k as f64, (k as f64 * alpha).sin_cos());
                direct[0] += a * c;
                direct[1] -= a * kf * s;
                direct[2] -= a * kf * kf * c;
            }
            for (i, &b) in sin.iter().enumerate() {
                let kf = (i + 1) as f64;
                let (s, c) = (kf * alpha).sin_cos();
                direct[0] += b * s;
                direct[1] += b * kf * c;
                direct[2] -= b * kf * kf * s;
            }
            let got = curve.derivatives(alpha);
            for (g, d) in got.iter().zip(direct) {
                assert!(
                    (g - d).abs() < 1e-14 * (1.0 + d.abs()),
                    "{alpha}: {g} vs {d}"
                );
            }
        }
    }

    // Protects the shared harmonics of drag and lift: both curves of a section come out
    // exactly (bit for bit) as each evaluated alone, whichever has more harmonics, and a
    // polynomial beside a Fourier curve is evaluated alone.
    #[test]
    fn drag_and_lift_together_are_each_curve_alone() {
        let short = Curve::Fourier {
            cos: vec![1.10, 0.3],
            sin: vec![],
        };
        let long = Curve::Fourier {
            cos: vec![0.2, -0.1, 0.05],
            sin: vec![0.7, -0.45, 0.0, 0.35, 0.01, -0.02],
        };
        let polynomial = Curve::Polynomial(vec![0.1, -2.0, 0.5]);
        for (drag, lift) in [(&short, &long), (&long, &short), (&long, &polynomial)] {
            for i in 0..50 {
                let alpha = -3.2 + 6.4 * i as f64 / 49.0;
                let together = pair_derivatives(drag, lift, alpha);
                assert_eq!(together, (drag.derivatives(alpha), lift.derivatives(alpha)));
            }
        }
    }

    /// `M_d = Σ k^d (|a_k| + |b_k|)` of a Fourier curve, the size its `d`-th derivative's
    /// series is summed from.
    fn size(curve: &Curve, d: i32) -> f64 {
        let Curve::Fourier { cos, sin } = curve else {
            unreachable!()
        };
        let cosines = cos
            .iter()
            .enumerate()
            .map(|(k, a)| a.abs() * (k as f64).powi(d));
        let sines = sin
            .iter()
            .enumerate()
            .map(|(i, b)| b.abs() * ((i + 1) as f64).powi(d));
        cosines.chain(sines).sum()
    }

    fn fourier_section(theta0: f64) -> Section {
        Section {
            name: "jet".into(),
            theta0,
            curves: SectionCurves::Analytic {
                drag: Curve::Fourier {
                    cos: vec![1.10, 0.3, 0.10, -0.2, 0.05],
                    sin: vec![0.02],
                },
                lift: Curve::Fourier {
                    cos: vec![0.1],
                    sin: vec![0.7, -0.45, 0.0, 0.35, 0.01, -0.02],
                },
            },
        }
    }

    // Protects the jet's derivatives: the value, slope and curvature are the numbers of
    // `at_gamma` bit for bit (the swing residual is computed from them), and the third and
    // fourth derivatives those of the series differentiated term by term.
    #[test]
    fn jets_hold_the_series_and_its_derivatives_to_the_fourth() {
        let section = fourier_section(0.4);
        let SectionCurves::Analytic { drag, lift } = &section.curves else {
            unreachable!()
        };
        for i in 0..60 {
            let gamma = -1.5 + 3.0 * i as f64 / 59.0;
            let (values, jet) = section.jet_at_gamma(gamma).unwrap();
            assert_eq!(values, section.at_gamma(gamma).unwrap());
            let jet = jet.expect("two Fourier curves have a jet");
            for (curve, got) in [(drag, jet.drag), (lift, jet.lift)] {
                let Curve::Fourier { cos, sin } = curve else {
                    unreachable!()
                };
                let alpha = gamma + section.theta0;
                let (mut third, mut fourth) = (0.0, 0.0);
                for (k, &a) in cos.iter().enumerate() {
                    let (kf, (s, c)) = (k as f64, (k as f64 * alpha).sin_cos());
                    third += a * kf.powi(3) * s;
                    fourth += a * kf.powi(4) * c;
                }
                for (i, &b) in sin.iter().enumerate() {
                    let kf = (i + 1) as f64;
                    let (s, c) = (kf * alpha).sin_cos();
                    third -= b * kf.powi(3) * c;
                    fourth += b * kf.powi(4) * s;
                }
                assert!((got[3] - third).abs() <= 1e-13 * size(curve, 3), "{gamma}");
                assert!((got[4] - fourth).abs() <= 1e-13 * size(curve, 4), "{gamma}");
            }
        }
    }

    // Protects the values taken from a jet: within the reach `remainder_fits` allows they
    // agree with the series summed at the angle itself to a few units of its rounding (a
    // Taylor polynomial one degree shorter misses the curvature by about 1e-12 at a step of
    // 1e-7); at the jet's own angle they are its numbers; beyond the reach, or for
    // polynomial curves, the series is summed.
    #[test]
    fn values_near_a_jet_agree_with_the_series_there() {
        let section = fourier_section(-0.775);
        let SectionCurves::Analytic { drag, lift } = &section.curves else {
            unreachable!()
        };
        let mut taken = 0;
        for i in 0..40 {
            let gamma = -1.2 + 2.4 * i as f64 / 39.0;
            let (at_jet, jet) = section.jet_at_gamma(gamma).unwrap();
            let jet = jet.unwrap();
            assert_eq!(section.at_gamma_near(gamma, Some(&jet)).unwrap(), at_jet);
            for step in [1e-13, -3e-11, 2e-9, -1e-8, 4e-7, -2e-6] {
                let near = section.at_gamma_near(gamma + step, Some(&jet)).unwrap();
                let direct = section.at_gamma(gamma + step).unwrap();
                let alpha = gamma + step + section.theta0;
                let from_jet = jet.values_at(alpha, drag, lift).is_some();
                taken += usize::from(from_jet);
                let pairs = [
                    (near.cd, direct.cd, size(drag, 0)),
                    (near.cd_prime, direct.cd_prime, size(drag, 1)),
                    (near.cd_second, direct.cd_second, size(drag, 2)),
                    (near.cl, direct.cl, size(lift, 0)),
                    (near.cl_prime, direct.cl_prime, size(lift, 1)),
                    (near.cl_second, direct.cl_second, size(lift, 2)),
                ];
                for (got, want, scale) in pairs {
                    assert!(
                        (got - want).abs() <= 4.0 * f64::EPSILON * scale,
                        "gamma {gamma} step {step}: {got} vs {want}"
                    );
                }
                if !from_jet {
                    assert_eq!(near, direct);
                }
            }
            let far = gamma + 1e-3;
            assert!(jet.values_at(far + section.theta0, drag, lift).is_none());
            assert_eq!(
                section.at_gamma_near(far, Some(&jet)).unwrap(),
                section.at_gamma(far).unwrap()
            );
        }
        // Harmonics up to k = 6 reach about 8e-7 rad: every step but the largest is taken.
        assert_eq!(taken, 40 * 5);
        let polynomial = Section::cs1_like();
        let (_, none) = polynomial.jet_at_gamma(0.1).unwrap();
        assert!(none.is_none());
    }
}
