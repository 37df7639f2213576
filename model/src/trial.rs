//! Trial functions of SPEC §5: the eigenfunctions of the Hamiltonian problem (`c_ij = 0`).
//!
//! Contents: the Irvine roots of the symmetric in-plane modes ([`irvine_root`]), the
//! frequencies at the reference state ([`omega`]), the functions with their first and second
//! derivatives ([`phi_v`], [`phi_w`], [`ClosedFormTwist`]), their parity about mid-span
//! ([`Parity`]) and the lowest-frequency trial set ([`TrialSet::first_by_frequency`]).
//!
//! Every function is evaluated in the centred coordinate `x = s − l/2`, so that its parity
//! about mid-span holds exactly in floating point (SPEC §6).

use gallop_kernels::{KernelInputs, MAX_SYM_INDEX};
use std::f64::consts::PI;
use std::fmt;
use thiserror::Error;

/// Largest index accepted for any trial function (`sym<j>`, `anti<j>`, `w<k>`).
pub const MAX_INDEX: u32 = 8;

/// An in-plane trial function (SPEC §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum InPlane {
    /// `sym<j>`: Irvine's symmetric mode `cos(b (s/l − 1/2)) − cos(b/2)`, `j ≥ 1`.
    Sym(u32),
    /// `anti<j>`: antisymmetric mode `sin(2 j pi s / l)`, `j ≥ 1`.
    Anti(u32),
}

/// Any trial function, with its out-of-plane twist slave when it is `w<k>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TrialFunction {
    /// An in-plane function.
    InPlane(InPlane),
    /// `w<k>`: out-of-plane `sin(k pi s / l)` with its slave twist (SPEC §5), `k ≥ 1`.
    OutOfPlane(u32),
}

/// A trial set: in-plane functions then out-of-plane functions, in the case file's order
/// (SPEC §5). Fixed for a whole analysis.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct TrialSet {
    /// In-plane functions, in order (the first `m` rows of the matrices).
    pub in_plane: Vec<InPlane>,
    /// Out-of-plane indices `k` of `w<k>`, in order (the last `n` rows).
    pub out_of_plane: Vec<u32>,
}

/// An invalid trial function name or trial set.
#[derive(Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum TrialError {
    /// A name that is not `sym<j>`, `anti<j>` or `w<k>`.
    #[error("unknown trial function `{name}` in `{field}`: expected {expected}")]
    UnknownName {
        /// The case-file field (`galerkin.in_plane` …).
        field: String,
        /// What was written.
        name: String,
        /// What is accepted there.
        expected: &'static str,
    },
    /// An index outside `1..=MAX_INDEX`.
    #[error("trial function index {index} in `{field}` is outside 1..={max}")]
    IndexOutOfRange {
        /// The case-file field.
        field: String,
        /// The index written.
        index: i64,
        /// The largest accepted index.
        max: u32,
    },
    /// The same function twice.
    #[error("trial function `{name}` appears twice in `{field}`")]
    Duplicate {
        /// The case-file field.
        field: String,
        /// The repeated function.
        name: String,
    },
    /// An empty plane.
    #[error("`{field}` must name at least one trial function")]
    Empty {
        /// The case-file field.
        field: String,
    },
    /// The Irvine root could not be bracketed (it always can for finite positive `lambda²`).
    #[error("the Irvine root of sym{index} could not be found for lambda² = {lambda2}")]
    Root {
        /// `j` of `sym<j>`.
        index: u32,
        /// Irvine's parameter.
        lambda2: f64,
    },
    /// A physical input of a trial function that is not finite or out of its range.
    #[error("`{field}` is {value}, which is not {expected}")]
    BadInput {
        /// What the value is (`kappa`, `tension`, `lambda²` …).
        field: &'static str,
        /// The value given.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// A trial-set size outside `1..=MAX_INDEX`.
    #[error(
        "a trial set needs 1..={max} functions in each plane, not {count} in the {plane} plane"
    )]
    SetSize {
        /// `in-plane` or `out-of-plane`.
        plane: &'static str,
        /// The number asked for.
        count: usize,
        /// The largest accepted number.
        max: u32,
    },
}

impl fmt::Display for InPlane {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InPlane::Sym(j) => write!(f, "sym{j}"),
            InPlane::Anti(j) => write!(f, "anti{j}"),
        }
    }
}

impl fmt::Display for TrialFunction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrialFunction::InPlane(p) => p.fmt(f),
            TrialFunction::OutOfPlane(k) => write!(f, "w{k}"),
        }
    }
}

impl fmt::Display for TrialSet {
    /// `{sym1, anti1; w1, w2}`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ins: Vec<String> = self.in_plane.iter().map(|p| p.to_string()).collect();
        let outs: Vec<String> = self.out_of_plane.iter().map(|k| format!("w{k}")).collect();
        write!(f, "{{{}; {}}}", ins.join(", "), outs.join(", "))
    }
}

impl TrialSet {
    /// Number of generalised coordinates `m + n`.
    pub fn len(&self) -> usize {
        self.in_plane.len() + self.out_of_plane.len()
    }

    /// True when the set has no functions at all.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Every function in matrix order (in-plane first).
    pub fn functions(&self) -> Vec<TrialFunction> {
        self.in_plane
            .iter()
            .map(|&p| TrialFunction::InPlane(p))
            .chain(
                self.out_of_plane
                    .iter()
                    .map(|&k| TrialFunction::OutOfPlane(k)),
            )
            .collect()
    }

    /// Names in matrix order (`"sym1"`, `"w1"`, …), as SPEC §10's `trial` key.
    pub fn names(&self) -> Vec<String> {
        self.functions().iter().map(|f| f.to_string()).collect()
    }
}

impl InPlane {
    /// Parses `sym<j>` or `anti<j>` (SPEC §5); `field` names the case-file field in errors.
    pub fn parse(name: &str, field: &str) -> Result<InPlane, TrialError> {
        let unknown = || TrialError::UnknownName {
            field: field.to_string(),
            name: name.to_string(),
            expected: "sym<j> or anti<j> with j = 1..=8",
        };
        let (make, digits): (fn(u32) -> InPlane, &str) = if let Some(d) = name.strip_prefix("sym") {
            (InPlane::Sym, d)
        } else if let Some(d) = name.strip_prefix("anti") {
            (InPlane::Anti, d)
        } else {
            return Err(unknown());
        };
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(unknown());
        }
        let index: i64 = digits.parse().map_err(|_| unknown())?;
        Ok(make(checked_index(index, field)?))
    }
}

/// An index in `1..=MAX_INDEX`, or the error naming `field`.
fn checked_index(index: i64, field: &str) -> Result<u32, TrialError> {
    if (1..=MAX_INDEX as i64).contains(&index) {
        Ok(index as u32)
    } else {
        Err(TrialError::IndexOutOfRange {
            field: field.to_string(),
            index,
            max: MAX_INDEX,
        })
    }
}

impl TrialSet {
    /// Builds a set from the case-file fields `galerkin.in_plane` (names `sym<j>`, `anti<j>`)
    /// and `galerkin.out_of_plane` (indices `k` of `w<k>`) (SPEC §5, §10): each plane
    /// non-empty, no repeats, indices in `1..=MAX_INDEX`.
    pub fn from_case_fields(
        in_plane: &[String],
        out_of_plane: &[i64],
    ) -> Result<TrialSet, TrialError> {
        const IN: &str = "galerkin.in_plane";
        const OUT: &str = "galerkin.out_of_plane";
        if in_plane.is_empty() {
            return Err(TrialError::Empty { field: IN.into() });
        }
        if out_of_plane.is_empty() {
            return Err(TrialError::Empty { field: OUT.into() });
        }
        let mut set = TrialSet {
            in_plane: Vec::new(),
            out_of_plane: Vec::new(),
        };
        for name in in_plane {
            let f = InPlane::parse(name, IN)?;
            if set.in_plane.contains(&f) {
                return Err(TrialError::Duplicate {
                    field: IN.into(),
                    name: f.to_string(),
                });
            }
            set.in_plane.push(f);
        }
        for &k in out_of_plane {
            let k = checked_index(k, OUT)?;
            if set.out_of_plane.contains(&k) {
                return Err(TrialError::Duplicate {
                    field: OUT.into(),
                    name: format!("w{k}"),
                });
            }
            set.out_of_plane.push(k);
        }
        Ok(set)
    }

    /// The paper's basic trial set {sym1; w1} (SPEC §5), the case-file default.
    pub fn basic() -> TrialSet {
        TrialSet {
            in_plane: vec![InPlane::Sym(1)],
            out_of_plane: vec![1],
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Irvine roots (SPEC §5)
// ---------------------------------------------------------------------------------------------

/// Irvine's function of `x = b/2` (SPEC §5): `g(x) = sin x − cos x (x − 4x³/lambda²)`, the
/// pole-free form of `tan(b/2) = b/2 − (4/lambda²)(b/2)³`.
fn irvine_function(x: f64, lambda2: f64) -> f64 {
    x.sin() - x.cos() * (x - 4.0 * x * x * x / lambda2)
}

/// The `j`-th root `b_j` (-) of Irvine's equation `tan(b/2) = b/2 − (4/lambda²)(b/2)³`
/// (SPEC §5), `b_j ∈ ((2j−1)pi, (2j+1)pi)`, for Irvine's parameter `lambda2` (-).
///
/// Solved for `x = b/2` as `sin x − cos x (x − 4x³/lambda²) = 0` on the closed bracket
/// `[(2j−1)pi/2, (2j+1)pi/2]`, where `sin x` changes sign and `cos x` vanishes at both ends,
/// by Brent's method, then bisection down to adjacent doubles: the result is within about an
/// ulp of a sign change of the evaluated function. As `lambda² → 0`, `b_j → (2j−1)pi` (from
/// above, by about `lambda²/(2 ((2j−1)pi/2)³)`); as `lambda² → ∞`, `tan x = x`.
/// At `lambda² = 4pi²`, `b_1 = 2pi` (the first cross-over).
///
/// Errors: `j` outside `1..=MAX_INDEX`, or `lambda2` not a finite positive number.
pub fn irvine_root(j: u32, lambda2: f64) -> Result<f64, TrialError> {
    let j = checked_index(i64::from(j), "irvine_root j")?;
    if !(lambda2.is_finite() && lambda2 > 0.0) {
        return Err(TrialError::BadInput {
            field: "lambda²",
            value: lambda2,
            expected: "a finite positive number",
        });
    }
    let lo = f64::from(2 * j - 1) * PI / 2.0;
    let hi = f64::from(2 * j + 1) * PI / 2.0;
    let g = |x: f64| irvine_function(x, lambda2);
    let x = bracketed_root(g, lo, hi).ok_or(TrialError::Root { index: j, lambda2 })?;
    Ok(2.0 * x)
}

/// The Irvine roots `b_1..b_8` (-) for `lambda2` (SPEC §5), as [`KernelInputs::sym_roots`]
/// carries them.
pub fn irvine_roots(lambda2: f64) -> Result<[f64; MAX_SYM_INDEX], TrialError> {
    let mut roots = [0.0; MAX_SYM_INDEX];
    for (i, b) in roots.iter_mut().enumerate() {
        *b = irvine_root(i as u32 + 1, lambda2)?;
    }
    Ok(roots)
}

/// A root of `f` in `[lo, hi]`, where `f(lo)`, `f(hi)` have opposite signs: Brent's method
/// (inverse quadratic interpolation safeguarded by bisection), then bisection of the final
/// bracket until its ends are adjacent doubles. `None` when the ends do not bracket a root.
fn bracketed_root(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> Option<f64> {
    let (flo, fhi) = (f(lo), f(hi));
    if flo == 0.0 {
        return Some(lo);
    }
    if fhi == 0.0 {
        return Some(hi);
    }
    if !(flo.is_finite() && fhi.is_finite()) || flo.signum() == fhi.signum() {
        return None;
    }
    let (b, fb, c, fc) = brent(&f, (lo, flo), (hi, fhi))?;
    Some(bisect_to_adjacent(&f, (b, fb), (c, fc)))
}

/// Brent's zeroin on the bracket `(a, fa)`, `(b, fb)`; returns the final best point and the
/// other end of the bracket, each with its value, once the bracket is below `4 eps |b|`.
fn brent(
    f: &impl Fn(f64) -> f64,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
) -> Option<(f64, f64, f64, f64)> {
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            (c, fc) = (a, fa);
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, fa) = (b, fb);
            (b, fb) = (c, fc);
            (c, fc) = (a, fa);
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + f64::MIN_POSITIVE;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Some((b, fb, c, fc));
        }
        if e.abs() < tol || fa.abs() <= fb.abs() {
            d = m;
            e = m;
        } else {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * m * s, 1.0 - s)
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0)),
                    (qq - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
        if !fb.is_finite() {
            return None;
        }
    }
    None
}

/// Bisects the bracket `(b, fb)`, `(c, fc)` (values of opposite signs, or one zero) until no
/// double lies strictly between its ends; returns the end with the smaller `|f|`.
fn bisect_to_adjacent(
    f: &impl Fn(f64) -> f64,
    (mut b, mut fb): (f64, f64),
    (mut c, mut fc): (f64, f64),
) -> f64 {
    while fb != 0.0 && fc != 0.0 {
        let mid = 0.5 * (b + c);
        if mid == b || mid == c {
            break;
        }
        let fm = f(mid);
        if fm.signum() == fb.signum() {
            (b, fb) = (mid, fm);
        } else {
            (c, fc) = (mid, fm);
        }
    }
    if fb.abs() <= fc.abs() { b } else { c }
}

// ---------------------------------------------------------------------------------------------
// Frequencies and evaluation (SPEC §5)
// ---------------------------------------------------------------------------------------------

/// The Irvine root `b_j` (-) of `sym<j>` carried by `inputs`, or `None` when `j` is outside
/// `1..=MAX_SYM_INDEX`.
pub fn sym_root(inputs: &KernelInputs, j: u32) -> Option<f64> {
    let index = usize::try_from(j).ok()?.checked_sub(1)?;
    inputs.sym_roots.get(index).copied()
}

/// The circular frequency `omega` (rad/s) of trial function `f` at the reference state of
/// `inputs`, at `U = 0` of the aerodynamic problem (SPEC §5), with `c = sqrt(T/m)`:
/// `sym<j>`: `(b_j/l) c`; `anti<j>`: `(2 j pi/l) c`; `w<k>`: `(k pi/l) c`.
/// `NaN` for `sym<j>` with `j` outside `1..=MAX_SYM_INDEX` (no root carried).
pub fn omega(f: TrialFunction, inputs: &KernelInputs) -> f64 {
    let wave_speed = (inputs.tension / inputs.mass).sqrt();
    let b = match f {
        TrialFunction::InPlane(InPlane::Sym(j)) => sym_root(inputs, j).unwrap_or(f64::NAN),
        TrialFunction::InPlane(InPlane::Anti(j)) => 2.0 * f64::from(j) * PI,
        TrialFunction::OutOfPlane(k) => f64::from(k) * PI,
    };
    b / inputs.span * wave_speed
}

/// `(−1)^n` as a float.
fn alternating(n: u32) -> f64 {
    if n.is_multiple_of(2) { 1.0 } else { -1.0 }
}

/// An in-plane trial function with its first and second derivatives with respect to `s`
/// (m⁻¹, m⁻²) at `s ∈ [0, l]` (m) (SPEC §5), `[phi, phi', phi'']`, evaluated in the centred
/// coordinate `x = s − l/2`:
/// `sym<j>`: `cos(b x/l) − cos(b/2)` (bounded by 2 for every root `b`);
/// `anti<j>`: `sin(2 j pi s/l) = (−1)^j sin(2 j pi x/l)`.
/// `NaN`s for `sym<j>` with no root in `inputs` (`j` outside `1..=MAX_SYM_INDEX`).
pub fn phi_v(p: InPlane, inputs: &KernelInputs, s: f64) -> [f64; 3] {
    let l = inputs.span;
    let x = s - 0.5 * l;
    match p {
        InPlane::Sym(j) => {
            let b = sym_root(inputs, j).unwrap_or(f64::NAN);
            let beta = b / l;
            let (sn, cs) = (beta * x).sin_cos();
            [cs - (0.5 * b).cos(), -beta * sn, -beta * beta * cs]
        }
        InPlane::Anti(j) => {
            let alpha = 2.0 * f64::from(j) * PI / l;
            let sign = alternating(j);
            let (sn, cs) = (alpha * x).sin_cos();
            [sign * sn, sign * alpha * cs, -sign * alpha * alpha * sn]
        }
    }
}

/// The out-of-plane trial function `w<k>`, `sin(k pi s/l)`, with its first and second
/// derivatives (m⁻¹, m⁻²) at `s ∈ [0, l]` (m) (SPEC §5), `[phi, phi', phi'']`, in the centred
/// symmetric form: odd `k`: `(−1)^((k−1)/2) cos(k pi x/l)`; even `k`:
/// `(−1)^(k/2) sin(k pi x/l)`, `x = s − l/2`.
pub fn phi_w(k: u32, inputs: &KernelInputs, s: f64) -> [f64; 3] {
    sine_mode_centred(k, inputs.span, s - 0.5 * inputs.span)
}

/// `sin(k pi s/l)` and its two derivatives at the centred coordinate `x = s − l/2` (m), written
/// as a cosine (odd `k`) or a sine (even `k`) of `k pi x/l` so that its parity is exact.
fn sine_mode_centred(k: u32, l: f64, x: f64) -> [f64; 3] {
    let a = f64::from(k) * PI / l;
    let (sn, cs) = (a * x).sin_cos();
    if !k.is_multiple_of(2) {
        let sign = alternating((k - 1) / 2);
        [sign * cs, -sign * a * sn, -sign * a * a * cs]
    } else {
        let sign = alternating(k / 2);
        [sign * sn, sign * a * cs, -sign * a * a * sn]
    }
}

// ---------------------------------------------------------------------------------------------
// Closed-form twist (SPEC §5, eq. (19))
// ---------------------------------------------------------------------------------------------

/// The twist `phi_th` (rad per m of `w`) slave to `w<k>` by static condensation (SPEC §5,
/// paper eq. (19)): the solution of `GJ theta'' − EI kappa² theta + (EI + GJ) kappa phi_w'' = 0`
/// with `theta' + kappa phi_w' = 0` at `s = 0, l`, in SPEC's stable exponential form
/// `phi_th = P sin(a s) + C1 e^{−q s} + C2 e^{−q (l − s)}`, with `a = k pi/l`, `r = EI/GJ`,
/// `q = kappa sqrt(r)`, `P = −(1 + r) kappa a²/(a² + q²)`,
/// `G = a sqrt(r) (kappa² − a²)/(a² + q²)`; odd `k`: `C1 = C2 = G/(1 − e^{−q l})` (by `expm1`),
/// even `k`: `C1 = −C2 = G/(1 + e^{−q l})`.
///
/// The exponentials are evaluated in the centred coordinate `x = s − l/2` as the sum and
/// difference `e^{−q(l/2+x)} ± e^{−q(l/2−x)}`, the difference through `expm1`, so the twist
/// has `w<k>`'s parity exactly, never overflows for any `q l`, and loses nothing as `q l → 0`.
/// At `kappa = 0` exactly the symmetric twist (odd `k`) is infinite (it grows like `1/q`):
/// [`ClosedFormTwist::new`] refuses it; the antisymmetric one (even `k`) has the finite limit
/// `theta ≡ 0`, which the formulas give without special treatment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedFormTwist {
    /// Index `k` of `w<k>`.
    k: u32,
    /// Span `l` (m).
    span: f64,
    /// `q = kappa sqrt(EI/GJ)` (1/m).
    q: f64,
    /// `P` (rad/m).
    p: f64,
    /// `G` (rad/m).
    g: f64,
    /// `C1` (rad/m); `C2 = ±C1` by the parity of `k`.
    c1: f64,
}

impl ClosedFormTwist {
    /// The twist of `w<k>` at the reference state of `inputs` (SPEC §5): needs `k ≥ 1`, a
    /// finite positive span, `EI`, `GJ`, and a finite `kappa ≥ 0`, positive for odd `k`.
    pub fn new(k: u32, inputs: &KernelInputs) -> Result<ClosedFormTwist, TrialError> {
        if k == 0 {
            return Err(TrialError::IndexOutOfRange {
                field: "w<k> of the twist".into(),
                index: 0,
                max: MAX_INDEX,
            });
        }
        positive("span", inputs.span)?;
        positive("EI", inputs.ei)?;
        positive("GJ", inputs.gj)?;
        let kappa = inputs.kappa;
        let symmetric = !k.is_multiple_of(2);
        if !(kappa.is_finite() && kappa >= 0.0) || (symmetric && kappa == 0.0) {
            return Err(TrialError::BadInput {
                field: "kappa",
                value: kappa,
                expected: "a finite positive curvature (the symmetric twist grows like 1/kappa)",
            });
        }
        let l = inputs.span;
        let a = f64::from(k) * PI / l;
        let sqrt_r = (inputs.ei / inputs.gj).sqrt();
        let q = kappa * sqrt_r;
        let denominator = a * a + q * q;
        let p = -(1.0 + sqrt_r * sqrt_r) * kappa * a * a / denominator;
        let g = a * sqrt_r * (kappa - a) * (kappa + a) / denominator;
        let c1 = if symmetric {
            g / -(-q * l).exp_m1()
        } else {
            g / (1.0 + (-q * l).exp())
        };
        Ok(ClosedFormTwist {
            k,
            span: l,
            q,
            p,
            g,
            c1,
        })
    }

    /// `q = kappa sqrt(EI/GJ)` (1/m), the decay rate of the boundary terms.
    pub fn q(&self) -> f64 {
        self.q
    }

    /// `P` (rad/m), the amplitude of the `sin(a s)` term.
    pub fn p(&self) -> f64 {
        self.p
    }

    /// `G = a sqrt(r) (kappa² − a²)/(a² + q²)` (rad/m), which equals `a (P + kappa)/q`.
    pub fn g(&self) -> f64 {
        self.g
    }

    /// `C1` (rad/m), the amplitude of `e^{−q s}`.
    pub fn c1(&self) -> f64 {
        self.c1
    }

    /// `C2` (rad/m), the amplitude of `e^{−q (l − s)}`: `C1` for odd `k`, `−C1` for even `k`.
    pub fn c2(&self) -> f64 {
        if !self.k.is_multiple_of(2) {
            self.c1
        } else {
            -self.c1
        }
    }

    /// `[theta, theta', theta'']` (rad/m, rad/m², rad/m³ per m of `w`) at `s` (m); the
    /// physical range is `s ∈ [0, l]`, outside it this is the closed form's continuation.
    pub fn eval(&self, s: f64) -> [f64; 3] {
        let l = self.span;
        let x = s - 0.5 * l;
        let u = x.abs();
        let near = (-self.q * (0.5 * l - u)).exp();
        let far_over_near = (-2.0 * self.q * u).exp();
        // e^{−q(l/2+x)} + e^{−q(l/2−x)} and e^{−q(l/2+x)} − e^{−q(l/2−x)}.
        let sum = near * (1.0 + far_over_near);
        let diff = x.signum() * near * (-2.0 * self.q * u).exp_m1();
        let [f, f1, f2] = sine_mode_centred(self.k, l, x);
        let (even_part, odd_part) = if !self.k.is_multiple_of(2) {
            (sum, diff)
        } else {
            (diff, sum)
        };
        let (c, q) = (self.c1, self.q);
        [
            self.p * f + c * even_part,
            self.p * f1 - q * c * odd_part,
            self.p * f2 + q * q * c * even_part,
        ]
    }
}

/// `Ok` when `value` is finite and positive, else the error naming `field`.
fn positive(field: &'static str, value: f64) -> Result<(), TrialError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(TrialError::BadInput {
            field,
            value,
            expected: "a finite positive number",
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Parity and trial-set helpers (SPEC §5, §6)
// ---------------------------------------------------------------------------------------------

pub use gallop_kernels::Parity;

impl InPlane {
    /// Parity about mid-span (SPEC §6): `sym<j>` even, `anti<j>` odd.
    pub fn parity(&self) -> Parity {
        match self {
            InPlane::Sym(_) => Parity::Even,
            InPlane::Anti(_) => Parity::Odd,
        }
    }
}

impl TrialFunction {
    /// Parity about mid-span (SPEC §6): `sym<j>` even, `anti<j>` odd, `w<k>` (and its twist)
    /// even for odd `k`, odd for even `k`.
    pub fn parity(&self) -> Parity {
        match self {
            TrialFunction::InPlane(p) => p.parity(),
            TrialFunction::OutOfPlane(k) if !k.is_multiple_of(2) => Parity::Even,
            TrialFunction::OutOfPlane(_) => Parity::Odd,
        }
    }
}

impl TrialSet {
    /// "First `m`, first `n`" (SPEC §5): the `m` lowest-frequency in-plane functions at
    /// `U = 0` for Irvine's parameter `lambda2` (-), `sym<j>` (`b_j`) and `anti<j>` (`2 j pi`)
    /// interleaved by frequency (ties: `sym` first), in increasing frequency, and `w1..wn`.
    /// `m, n ∈ 1..=MAX_INDEX`.
    pub fn first_by_frequency(m: usize, n: usize, lambda2: f64) -> Result<TrialSet, TrialError> {
        check_set_size("in-plane", m)?;
        check_set_size("out-of-plane", n)?;
        let roots = irvine_roots(lambda2)?;
        let mut candidates: Vec<(f64, u8, InPlane)> = Vec::with_capacity(2 * MAX_SYM_INDEX);
        for (i, &b) in roots.iter().enumerate() {
            let j = i as u32 + 1;
            candidates.push((b, 0, InPlane::Sym(j)));
            candidates.push((2.0 * f64::from(j) * PI, 1, InPlane::Anti(j)));
        }
        candidates.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        Ok(TrialSet {
            in_plane: candidates.iter().take(m).map(|c| c.2).collect(),
            out_of_plane: (1..=n as u32).collect(),
        })
    }
}

/// `Ok` when a plane asks for `1..=MAX_INDEX` functions.
fn check_set_size(plane: &'static str, count: usize) -> Result<(), TrialError> {
    if (1..=MAX_INDEX as usize).contains(&count) {
        Ok(())
    } else {
        Err(TrialError::SetSize {
            plane,
            count,
            max: MAX_INDEX,
        })
    }
}
