//! Eigenvalues of a state block of a few coordinates from estimates of them (docs/model.md
//! §7): iterations on the roots of its characteristic polynomial, accepted only where
//! inclusion disks certify each root to the accuracy of the QR iteration.
//!
//! A diagonal block of the state matrix for `C` coordinates is `[[0, I], [P, Q]]` (`P`, `Q`
//! the `C × C` rows of `M⁻¹ [−(K + H), −C]`), and its eigenvalues are the roots of the monic
//! polynomial `p(λ) = det R(λ)` of degree `2C`, `R(λ) = λ² I − λ Q − P`. Along a sweep the
//! previous wind's eigenvalues lie close to the next wind's, and an iteration from them
//! reaches every root in a step or two; that is several times cheaper than the QR iteration
//! on the `2C × 2C` block ([`super::hqr`]).
//!
//! Nothing is taken on trust. With `2C` approximations `z_i` (the complex ones with their
//! conjugates) and the monic `p`, every root of `p` lies in the union of the disks
//! `|z − z_i| ≤ 2C |W_i|`, `W_i = p(z_i) / ∏_{j≠i} (z_i − z_j)`, and a disk disjoint from the
//! others holds exactly one root (Gerschgorin's theorem for the matrix `diag(z) − W 1ᵀ`,
//! whose characteristic polynomial is `p`: L. Elsner, *Numer. Math.* 21, 1973; C. Carstensen,
//! *Linear Algebra Appl.* 156, 1991). The disks are widened by the rounding of the computed
//! `p(z_i)`, and the roots given must lie within [`ACCEPTED_DISTANCE`] of the largest
//! magnitude of the roots in their disks; otherwise (estimates that lead two approximations
//! to one root, a pair about to turn real, a near-double root, two modes of nearly equal
//! frequency) the caller takes the QR iteration.
//!
//! The disks are taken at the points themselves (the estimates, at first), and the root in
//! each is bounded after one Weierstrass step `z_i − W_i`, which needs no derivative of `p`:
//! with `e_j = z_j − ζ_j` (`ζ_j` the root in disk `j`), `p(z_i) = e_i ∏_{j≠i} (z_i − z_j +
//! e_j)`, so `W_i = e_i ∏_{j≠i} (1 + e_j / (z_i − z_j))` and the step lands within `r_i
//! (∏_{j≠i} (1 + r_j / |z_i − z_j|) − 1) ≤ r_i ((1 + r / δ_i)^{2C−1} − 1)` of `ζ_i` (`r_j`
//! the disks' radii, `r` the largest, `δ_i` the distance from `z_i` to the nearest other
//! point), plus the rounding of the computed `W_i`. Each root given is the point or the point
//! one step on, whichever has the smaller bound; where a bound is too large, every point
//! takes its step (the Durand–Kerner iteration, quadratic at simple roots) and the disks are
//! taken again, unless every `p(z_i)` is within its rounding of zero already.
//!
//! `p(z)` and a bound on its rounding come from
//!
//! - **two coordinates** ([`Quartic`]): the quartic's coefficients, a few products of the
//!   entries, by Horner's rule;
//! - **more coordinates** ([`Pencil`]): the LU factorisation of `R(z)` (the coefficients are
//!   never formed: they are sums of products far larger than themselves, and their rounding
//!   would swamp the residuals).

use nalgebra::Complex;

/// Most evaluations of `p` at each point spent on the roots of one block.
const MAX_STEPS: usize = 12;

/// How many units of rounding `eps` of `Σ |a_k| |z|^k` the computed quartic `p(z)` may be
/// off: the Horner evaluation of a quartic rounds by `γ₈ ≈ 4 eps` of it in real arithmetic
/// (Higham, *Accuracy and Stability of Numerical Algorithms*, §5.1), somewhat more in
/// complex, and each coefficient by about `2 eps` of the magnitudes it was summed from.
const RESIDUAL_UNITS: f64 = 8.0;

/// How many units of rounding `eps` the backward errors of the LU factorisation of
/// [`Pencil::evaluate`] count for `C` coordinates: Gaussian elimination on `C × C` matrices
/// is backward stable with `|E| ≤ γ_C |L̂| |Û|` (Higham, *Accuracy and Stability of Numerical
/// Algorithms*, Theorem 9.3; `γ_C ≈ C eps` in real arithmetic, about `2√2` times that in
/// complex); forming `R(z)` adds a few units of its entries' magnitudes. `4 C` covers that
/// with a margin.
fn determinant_units<const C: usize>() -> f64 {
    4.0 * C as f64
}

/// The largest distance accepted from a root given to the root in its disk, relative to
/// the largest magnitude: inside the `1e-12 max|lambda|` to which the spectra agree with a
/// general eigenvalue solver (docs/verification.md).
const ACCEPTED_DISTANCE: f64 = 5e-13;

/// The eigenvalues of the `S × S` state block `block` (`block[row][column]`, the form
/// `[[0, I], [P, Q]]` of `C = S / 2` coordinates) appended to `out` (a complex pair as
/// `(re, +im)` then `(re, −im)`, like [`super::hqr::eigenvalues`]), polished from
/// `estimates` (its `S` eigenvalues at a nearby wind: complex ones in conjugate pairs); false,
/// with `out` unchanged, where the block is not of that form, the estimates are not `S`
/// closed under conjugation, or the roots reached are not certified (module docs).
pub(crate) fn eigenvalues_from<const C: usize, const S: usize>(
    block: &[[f64; S]; S],
    estimates: &[Complex<f64>],
    out: &mut Vec<Complex<f64>>,
) -> bool {
    const { assert!(C >= 2 && S == 2 * C) };
    let is_velocity_row = |(j, row): (usize, &[f64; S])| {
        (row.iter().enumerate()).all(|(k, &x)| x == if k == C + j { 1.0 } else { 0.0 })
    };
    if !block[..C].iter().enumerate().all(is_velocity_row) {
        return false;
    }
    let p: [[f64; C]; C] = std::array::from_fn(|j| std::array::from_fn(|k| block[C + j][k]));
    let q: [[f64; C]; C] = std::array::from_fn(|j| std::array::from_fn(|k| block[C + j][C + k]));
    eigenvalues_of_parts::<C, S>(&p, &q, estimates, out)
}

/// [`eigenvalues_from`] for the state block `[[0, I], [P, Q]]` given by its rows `p` and `q`
/// (`p[j][k]`, `q[j][k]`; `C × C` each), the same numbers.
pub(crate) fn eigenvalues_of_parts<const C: usize, const S: usize>(
    p: &[[f64; C]; C],
    q: &[[f64; C]; C],
    estimates: &[Complex<f64>],
    out: &mut Vec<Complex<f64>>,
) -> bool {
    const { assert!(C >= 2 && S == 2 * C) };
    let (p, q) = (*p, *q);
    // The members with Im ≥ 0 stand for their pairs: complex pairs and real roots.
    let mut starts = [Complex::new(0.0, 0.0); S];
    let mut upper = 0;
    for estimate in estimates.iter().filter(|z| z.im >= 0.0) {
        if upper == S {
            return false;
        }
        starts[upper] = *estimate;
        upper += 1;
    }
    let roots = if C == 2 {
        let quartic = Quartic::of_block(
            [[p[0][0], p[0][1]], [p[1][0], p[1][1]]],
            [[q[0][0], q[0][1]], [q[1][0], q[1][1]]],
        );
        certified_roots::<S>(&quartic, &starts[..upper])
    } else {
        certified_roots::<S>(&Pencil::new(p, q), &starts[..upper])
    };
    let Some(roots) = roots else {
        return false;
    };
    // Each complex root was found from its member with Im ≥ 0 and followed by its
    // conjugate; write that member first, whichever half the iteration ended in.
    let mut k = 0;
    while k < S {
        let Root { value, real } = roots[k];
        if real {
            out.push(Complex::new(value.re, 0.0));
            k += 1;
        } else {
            let upper = Complex::new(value.re, value.im.abs());
            out.extend([upper, upper.conj()]);
            k += 2;
        }
    }
    true
}

/// A certified root, and whether it is one of a real point (else of a complex point that
/// its conjugate follows).
#[derive(Debug, Clone, Copy)]
struct Root {
    value: Complex<f64>,
    real: bool,
}

/// `p(z)` of a block with a bound on its rounding.
trait CharacteristicPolynomial {
    /// `p(at)` and the bound on its rounding.
    fn evaluate(&self, at: Complex<f64>) -> Evaluation;
}

/// `p` at one point, with a bound on the rounding of the computed value.
#[derive(Debug, Clone, Copy)]
struct Evaluation {
    at: Complex<f64>,
    value: Complex<f64>,
    rounding: f64,
}

impl Evaluation {
    /// A placeholder at the origin.
    const UNSET: Evaluation = Evaluation {
        at: Complex::new(0.0, 0.0),
        value: Complex::new(0.0, 0.0),
        rounding: 0.0,
    };

    /// The same at the conjugate point (`p` is real).
    fn conj(self) -> Self {
        Evaluation {
            at: self.at.conj(),
            value: self.value.conj(),
            ..self
        }
    }

    /// The same on the real line (imaginary parts, rounding there, zero).
    fn on_real_line(self) -> Self {
        Evaluation {
            at: Complex::new(self.at.re, 0.0),
            value: Complex::new(self.value.re, 0.0),
            ..self
        }
    }
}

/// The `S` members of the points evaluated in `upper`, which were reached from `starts` (the
/// estimates with Im ≥ 0): one started on the real line is put on it (the iteration from
/// real points stays real; only the sign of a zero may differ) and stands alone, any other
/// is followed by its conjugate. With them, which members follow their conjugates: the
/// conjugates placed here, at which everything computed at the member before holds
/// conjugated (`p` is real). `None` where they are not `S`.
fn with_conjugates<const S: usize>(
    upper: &[Evaluation],
    starts: &[Complex<f64>],
) -> Option<([Evaluation; S], [bool; S])> {
    let mut members = [Evaluation::UNSET; S];
    let mut follows = [false; S];
    let mut count = 0;
    for (&reached, start) in upper.iter().zip(starts) {
        let member = if start.im == 0.0 {
            reached.on_real_line()
        } else {
            reached
        };
        *members.get_mut(count)? = member;
        count += 1;
        if member.at.im != 0.0 {
            *members.get_mut(count)? = member.conj();
            follows[count] = true;
            count += 1;
        }
    }
    (count == S).then_some((members, follows))
}

/// [`with_conjugates`] where every one of the `S / 2` points evaluated (first in `found`)
/// was reached from a start of a complex pair: each followed by its conjugate. `None` where
/// one reached the real line (then they are not `S`).
fn pairs_with_conjugates<const S: usize>(
    found: &[Evaluation; S],
) -> Option<([Evaluation; S], [bool; S])> {
    let mut members = [Evaluation::UNSET; S];
    for (pair, &reached) in members.chunks_exact_mut(2).zip(found) {
        if reached.at.im == 0.0 {
            return None;
        }
        pair[0] = reached;
        pair[1] = reached.conj();
    }
    Some((members, std::array::from_fn(|i| i % 2 == 1)))
}

/// The Durand–Kerner iteration on the roots of `polynomial` from `starts` (at most `S`, the
/// points with Im ≥ 0): the roots with their conjugates ([`with_conjugates`]), each the point
/// or the point one Weierstrass step on, once the inclusion disks at the points are disjoint
/// and bound every root given within [`ACCEPTED_DISTANCE`] of the largest magnitude (module
/// docs). `None` where that takes more than [`MAX_STEPS`] evaluations or a value is not
/// finite.
fn certified_roots<const S: usize>(
    polynomial: &impl CharacteristicPolynomial,
    starts: &[Complex<f64>],
) -> Option<[Root; S]> {
    // Lightly damped modes: every start one of a complex pair, so that which members
    // follow their conjugates is known before the iteration (and compiled in).
    if 2 * starts.len() == S && starts.iter().all(|z| z.im != 0.0) {
        iterate_roots::<S, true>(polynomial, starts)
    } else {
        iterate_roots::<S, false>(polynomial, starts)
    }
}

/// [`certified_roots`]; `PAIRS` where every start is one of a complex pair (`S / 2` of
/// them, Im > 0). The certificate's steps are inlined into it, so that for pairs which
/// members follow their conjugates is a constant there.
fn iterate_roots<const S: usize, const PAIRS: bool>(
    polynomial: &impl CharacteristicPolynomial,
    starts: &[Complex<f64>],
) -> Option<[Root; S]> {
    let mut at = [Complex::new(0.0, 0.0); S];
    at[..starts.len()].copy_from_slice(starts);
    for _ in 0..MAX_STEPS {
        let mut found = [Evaluation::UNSET; S];
        for (point, &z) in found.iter_mut().zip(&at).take(starts.len()) {
            *point = polynomial.evaluate(z);
            if !(point.value.re.is_finite() && point.value.im.is_finite()) {
                return None;
            }
        }
        let (members, follows) = if PAIRS {
            pairs_with_conjugates::<S>(&found)?
        } else {
            with_conjugates::<S>(&found[..starts.len()], starts)?
        };
        let points = members.map(|m| m.at);
        let corrections = weierstrass_corrections(&members, &points, &follows)?;
        if let Some(roots) = bounded_roots(&members, &points, &follows, &corrections) {
            return Some(roots);
        }
        // Where every value is within its rounding of zero, further steps cannot shrink
        // the disks (a near-double root, say).
        if (members.iter().zip(&corrections)).all(|(m, c)| c.value_size <= m.rounding) {
            return None;
        }
        // The members with Im ≥ 0 stand for the points: each takes its step.
        let upper = (0..S).filter(|&i| !follows[i]);
        for (z, i) in at.iter_mut().zip(upper).take(starts.len()) {
            *z = points[i] - corrections[i].step;
        }
    }
    None
}

/// The Weierstrass correction at one member, `W_i = p(z_i) / ∏_{j≠i} (z_i − z_j)` as
/// computed, with the magnitudes it was computed from.
#[derive(Debug, Clone, Copy)]
struct Correction {
    step: Complex<f64>,
    /// `|p(z_i)|` as computed.
    value_size: f64,
    /// `|∏_{j≠i} (z_i − z_j)|` as computed.
    product_size: f64,
}

/// The [`Correction`] at each of `members` (at the points `at`; a member that `follows` its
/// conjugate, as [`with_conjugates`] places them, has its conjugate's, conjugated); `None` where one
/// is not finite (two points coincide).
#[inline(always)]
fn weierstrass_corrections<const S: usize>(
    members: &[Evaluation; S],
    at: &[Complex<f64>; S],
    follows: &[bool; S],
) -> Option<[Correction; S]> {
    let mut corrections = [Correction {
        step: Complex::new(0.0, 0.0),
        value_size: 0.0,
        product_size: 0.0,
    }; S];
    for i in 0..S {
        if follows[i] {
            let partner = corrections[i - 1];
            corrections[i] = Correction {
                step: partner.step.conj(),
                ..partner
            };
            continue;
        }
        let mut product = Complex::new(1.0, 0.0);
        for (j, other) in at.iter().enumerate() {
            if j != i {
                product *= at[i] - other;
            }
        }
        let step = members[i].value / product;
        // At a real point `W` is real (`p` is, and the points are closed under
        // conjugation): its computed imaginary part is rounding.
        let step = if at[i].im == 0.0 {
            Complex::new(step.re, 0.0)
        } else {
            step
        };
        if !(step.re.is_finite() && step.im.is_finite()) {
            return None;
        }
        corrections[i] = Correction {
            step,
            value_size: magnitude(members[i].value),
            product_size: magnitude(product),
        };
    }
    Some(corrections)
}

/// The root given for each of `members` (at the points `at`: the point, or the point one
/// Weierstrass step on, whichever has the smaller bound), if the inclusion disks at the
/// points are disjoint and every bound is within [`ACCEPTED_DISTANCE`] of the largest
/// magnitude (module docs). A member that follows its conjugate has its conjugate's bound, so
/// it takes the conjugate root.
#[inline(always)]
fn bounded_roots<const S: usize>(
    members: &[Evaluation; S],
    at: &[Complex<f64>; S],
    follows: &[bool; S],
    corrections: &[Correction; S],
) -> Option<[Root; S]> {
    let radius = inclusion_radii(members, at, follows, corrections)?;
    let accepted = ACCEPTED_DISTANCE * largest_magnitude(at);
    let largest_radius = radius.iter().copied().fold(0.0, f64::max);
    // The relative rounding of a computed `W_i` beyond that of `p(z_i)`: its product and
    // the complex division.
    let relative = product_rounding::<S>() + 8.0 * f64::EPSILON;
    let mut roots = [Root {
        value: Complex::new(0.0, 0.0),
        real: false,
    }; S];
    for (i, member) in members.iter().enumerate() {
        if follows[i] {
            roots[i] = Root {
                value: roots[i - 1].value.conj(),
                real: false,
            };
            continue;
        }
        // `(1 + r / δ_i)^{S−1} − 1 ≥ ∏_{j≠i} (1 + r_j / |z_i − z_j|) − 1` (`r` the largest
        // radius, `δ_i` the distance to the nearest other point), without cancellation.
        let nearest = (0..S)
            .filter(|&j| j != i)
            .map(|j| (at[i] - at[j]).norm_sqr())
            .fold(f64::INFINITY, f64::min)
            .sqrt();
        let ratio = largest_radius / nearest;
        let mut growth = 0.0;
        for _ in 1..S {
            growth += (1.0 + growth) * ratio;
        }
        let Correction {
            step,
            value_size,
            product_size,
        } = corrections[i];
        let rounding_share = member.rounding / product_size;
        // `|z_i| ≤ |Re z_i| + |Im z_i|` for the rounding of the subtraction.
        let step_rounding = rounding_share
            + 2.0 * relative * (value_size / product_size + rounding_share)
            + 2.0 * f64::EPSILON * l1(member.at);
        let stepped = radius[i] * growth + step_rounding;
        let (root, bound) = if stepped < radius[i] {
            (member.at - step, stepped)
        } else {
            (member.at, radius[i])
        };
        // NaN fails too.
        if bound.is_nan() || bound > accepted {
            return None;
        }
        roots[i] = Root {
            value: root,
            real: member.at.im == 0.0,
        };
    }
    Some(roots)
}

/// A bound on the relative rounding of each computed `∏_{j≠i} (z_i − z_j)`: `S − 1`
/// differences that round by `eps` and `S − 2` complex products that round by `√5 eps`
/// (Brent, Percival and Zimmermann, *Math. Comp.* 76, 2007), so at most `(S − 1 + √5 (S −
/// 2)) eps < 4 S eps` to first order.
fn product_rounding<const S: usize>() -> f64 {
    4.0 * S as f64 * f64::EPSILON
}

/// The radii of the inclusion disks (module docs) at `members` (at the points `at`), from
/// their values, the bounds on their rounding and their `corrections`, if each is finite and
/// the disks are pairwise disjoint. A member that follows its conjugate has its radius (`p`
/// is real).
#[inline(always)]
fn inclusion_radii<const S: usize>(
    members: &[Evaluation; S],
    at: &[Complex<f64>; S],
    follows: &[bool; S],
    corrections: &[Correction; S],
) -> Option<[f64; S]> {
    let mut radius = [0.0; S];
    let widening = 1.0 + 2.0 * product_rounding::<S>();
    for i in 0..S {
        if follows[i] {
            radius[i] = radius[i - 1];
            continue;
        }
        let Correction {
            value_size,
            product_size,
            ..
        } = corrections[i];
        let r = S as f64 * (value_size + members[i].rounding) * widening / product_size;
        // NaN (a zero product) fails too.
        if !r.is_finite() {
            return None;
        }
        radius[i] = r;
    }
    let disjoint = (0..S)
        .all(|i| (i + 1..S).all(|j| (at[i] - at[j]).norm_sqr() > (radius[i] + radius[j]).powi(2)));
    disjoint.then_some(radius)
}

/// The largest magnitude of the points `at`.
fn largest_magnitude(at: &[Complex<f64>]) -> f64 {
    at.iter().map(|z| z.norm_sqr()).fold(0.0, f64::max).sqrt()
}

/// The monic characteristic quartic of a two-coordinate state block,
/// `λ⁴ + a[3] λ³ + a[2] λ² + a[1] λ + a[0]`, with the bound `size[k] ≥ |a[k]|` on the
/// magnitudes that each coefficient was summed from (its rounding is relative to them).
#[derive(Debug, Clone, Copy)]
struct Quartic {
    a: [f64; 4],
    size: [f64; 4],
}

impl Quartic {
    /// `det(λ² I − λ Q − P)` for the block `[[0, I], [P, Q]]`.
    fn of_block(p: [[f64; 2]; 2], q: [[f64; 2]; 2]) -> Self {
        let [[p11, p12], [p21, p22]] = p;
        let [[q11, q12], [q21, q22]] = q;
        let a = [
            p11 * p22 - p12 * p21,
            q11 * p22 + q22 * p11 - q12 * p21 - p12 * q21,
            q11 * q22 - p11 - p22 - q12 * q21,
            -(q11 + q22),
        ];
        let size = [
            (p11 * p22).abs() + (p12 * p21).abs(),
            (q11 * p22).abs() + (q22 * p11).abs() + (q12 * p21).abs() + (p12 * q21).abs(),
            (q11 * q22).abs() + p11.abs() + p22.abs() + (q12 * q21).abs(),
            q11.abs() + q22.abs(),
        ];
        Self { a, size }
    }

    /// The bound on the rounding of the computed `p(z)`: [`RESIDUAL_UNITS`] rounding units of
    /// `Σ size[k] |z|^k + |z|⁴`, which also covers the rounding of the coefficients.
    fn rounding(&self, z: Complex<f64>) -> f64 {
        let r = magnitude(z);
        let sum = self.size.iter().rev().fold(1.0, |sum, &s| sum * r + s);
        RESIDUAL_UNITS * f64::EPSILON * sum
    }
}

impl CharacteristicPolynomial for Quartic {
    /// `p(z)` by Horner's rule.
    fn evaluate(&self, z: Complex<f64>) -> Evaluation {
        let value = (self.a[..3].iter().rev()).fold(z + self.a[3], |value, &a| value * z + a);
        Evaluation {
            at: z,
            value,
            rounding: self.rounding(z),
        }
    }
}

/// `det(λ² I − λ Q − P)` of a state block `[[0, I], [P, Q]]` of `C` coordinates, evaluated
/// through the LU factorisation of `R(λ) = λ² I − λ Q − P`.
#[derive(Debug, Clone, Copy)]
struct Pencil<const C: usize> {
    p: [[f64; C]; C],
    q: [[f64; C]; C],
    /// `‖P‖_F` and `‖Q‖_F`, for the rounding of `R(z)` and `R'(z)`.
    p_norm: f64,
    q_norm: f64,
}

impl<const C: usize> Pencil<C> {
    fn new(p: [[f64; C]; C], q: [[f64; C]; C]) -> Self {
        let frobenius = |m: &[[f64; C]; C]| m.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
        Self {
            p_norm: frobenius(&p),
            q_norm: frobenius(&q),
            p,
            q,
        }
    }
}

impl<const C: usize> CharacteristicPolynomial for Pencil<C> {
    /// `p(z) = det R(z)` as the signed product of the pivots of `R(z) = L U` (partial
    /// pivoting), with a bound on its rounding.
    ///
    /// The computed factors are exact for `R + E`, `‖E‖_F ≤ u (ρ + ‖L̂‖_F ‖Û‖_F)` (`u` =
    /// [`determinant_units`] `eps`; `ρ = |z|² √C + |z| ‖Q‖_F + ‖P‖_F` bounds the entries'
    /// magnitudes). To first order then `|Δp| ≤ ‖adj R‖_F ‖E‖_F`, plus `C u` of the product
    /// of the pivots' magnitudes. The norm of the adjugate comes from the rows: `‖adj R‖_F² =
    /// e_{C−1}(σ²) ≤ e_{C−1}(‖r_1‖², …, ‖r_C‖²)` (Cauchy–Binet, and Hadamard's inequality for
    /// each set of `C − 1` rows), `adj R` being `Λ^{C−1} R` up to signs and order. A pivot that
    /// vanishes gives a value that is not finite.
    fn evaluate(&self, z: Complex<f64>) -> Evaluation {
        let zero = Complex::new(0.0, 0.0);
        let z2 = z * z;
        // `R(z)` and the squared norms of its rows.
        let mut lu = [[zero; C]; C];
        let mut rows = [0.0; C];
        for (j, (row, (p_row, q_row))) in lu.iter_mut().zip(self.p.iter().zip(&self.q)).enumerate()
        {
            for (x, (&p, &q)) in row.iter_mut().zip(p_row.iter().zip(q_row)) {
                *x = Complex::new(-(z.re * q) - p, -(z.im * q));
            }
            row[j] += z2;
            rows[j] = row.iter().map(|x| x.norm_sqr()).sum();
        }
        let mut det = Complex::new(1.0, 0.0);
        // `∏ |u_ii|²`, for the rounding of the product.
        let mut det_size = 1.0;
        for col in 0..C {
            let mut pivot = col;
            let mut largest = l1(lu[col][col]);
            for (row, entries) in lu.iter().enumerate().skip(col + 1) {
                let size = l1(entries[col]);
                if size > largest {
                    (pivot, largest) = (row, size);
                }
            }
            if pivot != col {
                lu.swap(pivot, col);
                det = -det;
            }
            let head = lu[col][col];
            det *= head;
            let head_size = head.norm_sqr();
            det_size *= head_size;
            let scale = head_size.recip();
            let inverse = Complex::new(head.re * scale, -head.im * scale);
            let (upper, lower) = lu.split_at_mut(col + 1);
            let head_row = &upper[col];
            for row in lower {
                let factor = row[col] * inverse;
                row[col] = factor;
                for (x, &u) in row[col + 1..].iter_mut().zip(&head_row[col + 1..]) {
                    *x -= factor * u;
                }
            }
        }
        // `‖L̂‖_F²` and `‖Û‖_F²`.
        let (mut l, mut u) = (C as f64, 0.0);
        for (j, row) in lu.iter().enumerate() {
            for (k, x) in row.iter().enumerate() {
                if k < j {
                    l += x.norm_sqr();
                } else {
                    u += x.norm_sqr();
                }
            }
        }
        let unit = determinant_units::<C>() * f64::EPSILON;
        let r = magnitude(z);
        let entries = r * r * (C as f64).sqrt() + r * self.q_norm + self.p_norm;
        let e = unit * (entries + (l * u).sqrt());
        let adjugate = elementary_symmetric(&rows)[C - 1].sqrt();
        Evaluation {
            at: z,
            value: det,
            rounding: adjugate * e + unit * C as f64 * det_size.sqrt(),
        }
    }
}

/// `e_0 … e_{N−1}` of the `N` numbers `x`: `e_k` the sum of the products of every `k` of
/// them (`e_N`, their product, is left out).
fn elementary_symmetric<const N: usize>(x: &[f64; N]) -> [f64; N] {
    let mut e = [0.0; N];
    e[0] = 1.0;
    for &xi in x {
        for k in (1..N).rev() {
            e[k] += e[k - 1] * xi;
        }
    }
    e
}

/// `|re| + |im|`, the pivot size of the LU factorisation.
fn l1(z: Complex<f64>) -> f64 {
    z.re.abs() + z.im.abs()
}

/// `|z|` by a square root of `|z|²`, without the guard against overflow of `hypot`: the
/// quantities here are far inside the range of doubles, and a square that overflows only
/// fails the certificate.
fn magnitude(z: Complex<f64>) -> f64 {
    z.norm_sqr().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The state block `[[0, I], [P, Q]]` of `C` coordinates.
    fn state_block<const C: usize, const S: usize>(
        p: [[f64; C]; C],
        q: [[f64; C]; C],
    ) -> [[f64; S]; S] {
        let mut a = [[0.0; S]; S];
        for j in 0..C {
            a[j][C + j] = 1.0;
            a[C + j][..C].copy_from_slice(&p[j]);
            a[C + j][C..].copy_from_slice(&q[j]);
        }
        a
    }

    /// Its eigenvalues by the QR iteration.
    fn by_qr<const S: usize>(mut a: [[f64; S]; S]) -> Vec<Complex<f64>> {
        let mut out = Vec::new();
        super::super::hqr::eigenvalues(&mut a, &mut out).expect("QR");
        out
    }

    fn distance(ours: &[Complex<f64>], theirs: &[Complex<f64>]) -> f64 {
        super::super::eigen::spectrum_distance(ours, theirs)
    }

    /// A lightly damped, coupled pair of modes like a cable's (1/s²; 1/s).
    fn cable_like() -> [[f64; 4]; 4] {
        let (p, q) = cable_like_parts();
        state_block::<2, 4>(p, q)
    }

    /// Its `P` and `Q`.
    fn cable_like_parts() -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
        ([[-4.0, 0.3], [-2.5, -160.0]], [[-0.02, 0.01], [0.4, -0.11]])
    }

    /// Protects the fast path's answer: from estimates a grid step off (relative 1e-3),
    /// two complex pairs come out as the QR iteration's, to rounding.
    #[test]
    fn complex_pairs_come_out_as_the_qr_iterations() {
        let a = cable_like();
        let exact = by_qr(a);
        let estimates: Vec<_> = exact.iter().map(|z| z * (1.0 + 1e-3)).collect();
        let mut ours = Vec::new();
        assert!(eigenvalues_from::<2, 4>(&a, &estimates, &mut ours));
        let scale = exact.iter().map(|z| z.norm()).fold(0.0, f64::max);
        assert!(
            distance(&ours, &exact) <= 1e-14 * scale,
            "{ours:?} vs {exact:?}"
        );
        for pair in ours.chunks(2) {
            assert!(pair[0].im > 0.0 && pair[1] == pair[0].conj(), "{ours:?}");
        }
    }

    /// Protects the iteration compiled for complex pairs: from starts that are all of complex
    /// pairs it gives the general iteration's roots bit for bit, certified or refused alike
    /// (close starts, starts a step off, both pairs started at one root), for the quartic and
    /// for the determinant of four coordinates.
    #[test]
    fn the_iteration_for_pairs_is_the_general_one() {
        fn both<const S: usize>(
            polynomial: &impl CharacteristicPolynomial,
            starts: &[Complex<f64>],
        ) -> (Option<[Root; S]>, Option<[Root; S]>) {
            (
                iterate_roots::<S, true>(polynomial, starts),
                iterate_roots::<S, false>(polynomial, starts),
            )
        }
        fn same<const S: usize>(found: (Option<[Root; S]>, Option<[Root; S]>)) -> Option<bool> {
            match found {
                (Some(a), Some(b)) => {
                    assert!(
                        a.iter()
                            .zip(&b)
                            .all(|(x, y)| x.value == y.value && x.real == y.real)
                    );
                    Some(true)
                }
                (None, None) => Some(false),
                _ => None,
            }
        }
        let (p, q) = cable_like_parts();
        let upper: Vec<_> = by_qr(cable_like())
            .into_iter()
            .filter(|z| z.im > 0.0)
            .collect();
        let quartic = Quartic::of_block(p, q);
        for off in [1e-9, 1e-3] {
            let starts: Vec<_> = upper.iter().map(|z| z * (1.0 + off)).collect();
            assert_eq!(same(both::<4>(&quartic, &starts)), Some(true), "{off}");
        }
        let doubled = [upper[0], upper[0]];
        assert_eq!(same(both::<4>(&quartic, &doubled)), Some(false));
        let (p, q) = modes([2.3, 4.7, 7.1, 12.9], 0.03);
        let block = state_block::<4, 8>(p, q);
        let upper: Vec<_> = by_qr(block).into_iter().filter(|z| z.im > 0.0).collect();
        assert_eq!(upper.len(), 4);
        let starts: Vec<_> = upper.iter().map(|z| z * (1.0 + 1e-6)).collect();
        assert_eq!(same(both::<8>(&Pencil::new(p, q), &starts)), Some(true));
    }

    /// Protects the certificate: estimates that lead two approximations to one root, too few
    /// estimates, and a block not of the state form are refused, leaving `out` as it was.
    #[test]
    fn uncertified_roots_are_refused() {
        let a = cable_like();
        let exact = by_qr(a);
        let upper: Vec<_> = exact.iter().copied().filter(|z| z.im > 0.0).collect();
        let mut out = vec![Complex::new(7.0, 0.0)];
        // Both pairs started at the same root.
        let doubled = [upper[0], upper[0].conj(), upper[0], upper[0].conj()];
        assert!(!eigenvalues_from::<2, 4>(&a, &doubled, &mut out));
        // One pair only.
        assert!(!eigenvalues_from::<2, 4>(&a, &doubled[..2], &mut out));
        // Complex pairs estimated by real values (Newton then stays on the real line).
        let real = [upper[0], upper[0], upper[1], upper[1].conj()].map(|z| Complex::new(z.re, 0.0));
        assert!(!eigenvalues_from::<2, 4>(&a, &real, &mut out));
        let mut general = a;
        general[0][0] = 1e-300;
        assert!(!eigenvalues_from::<2, 4>(&general, &exact, &mut out));
        assert_eq!(out, [Complex::new(7.0, 0.0)]);
    }

    /// Protects the refusal at a double root, where the QR iteration must decide: the point
    /// where a pair turns real is not certified from estimates on either side.
    #[test]
    fn a_double_root_goes_to_the_qr_iteration() {
        // Decoupled: λ² + 2λ + 1 has the double root −1; the other mode is far.
        let a = state_block::<2, 4>([[-1.0, 0.0], [0.0, -100.0]], [[-2.0, 0.0], [0.0, -0.1]]);
        let others = by_qr(a);
        let far: Vec<_> = others.iter().copied().filter(|z| z.norm() > 5.0).collect();
        let mut out = Vec::new();
        let complex = [Complex::new(-1.0, 1e-3), Complex::new(-1.0, -1e-3)];
        let real = [Complex::new(-1.01, 0.0), Complex::new(-0.99, 0.0)];
        for near in [complex, real] {
            let estimates = [near[0], near[1], far[0], far[1]];
            assert!(
                !eigenvalues_from::<2, 4>(&a, &estimates, &mut out),
                "{out:?}"
            );
        }
        assert!(out.is_empty());
    }

    /// `C` lightly damped, coupled cable-like modes (1/s², 1/s), `frequencies` in rad/s,
    /// with couplings `coupling` of the stiffnesses and damping.
    fn modes<const C: usize>(
        frequencies: [f64; C],
        coupling: f64,
    ) -> ([[f64; C]; C], [[f64; C]; C]) {
        let mut p = [[0.0; C]; C];
        let mut q = [[0.0; C]; C];
        for j in 0..C {
            for k in 0..C {
                let mix = coupling * (1.0 + (j * C + k) as f64 * 0.37).sin();
                p[j][k] = mix * frequencies[j] * frequencies[k];
                q[j][k] = 0.1 * mix;
            }
            p[j][j] = -frequencies[j] * frequencies[j];
            q[j][j] = -0.02 * frequencies[j] + 0.004 * j as f64;
        }
        (p, q)
    }

    /// Protects the LU path's answer: from estimates as a sweep's (relative 3e-10) and far
    /// worse ones (1e-4, which take more steps), the eight eigenvalues of a block of four
    /// coordinates come out as the QR iteration's, to rounding, in the places of the
    /// estimates.
    #[test]
    fn four_coordinate_blocks_come_out_as_the_qr_iterations() {
        let (p, q) = modes([2.3, 4.7, 7.1, 12.9], 0.03);
        let a = state_block::<4, 8>(p, q);
        let exact = by_qr(a);
        let scale = exact.iter().map(|z| z.norm()).fold(0.0, f64::max);
        for off in [3e-10, 1e-6, 1e-4] {
            let estimates: Vec<_> = exact
                .iter()
                .map(|z| z * Complex::new(1.0 + off, if z.im > 0.0 { off } else { -off }))
                .collect();
            let mut ours = Vec::new();
            assert!(eigenvalues_from::<4, 8>(&a, &estimates, &mut ours), "{off}");
            assert!(
                distance(&ours, &exact) <= 1e-14 * scale,
                "{off}: {ours:?} vs {exact:?}"
            );
            for (found, estimate) in ours.iter().zip(&estimates) {
                assert!((found - estimate).norm() <= 2.0 * off * scale, "{ours:?}");
            }
        }
    }

    /// Protects the evaluation: `p(z)` through the LU factorisation is `∏ (z − λ_i)` over the
    /// QR iteration's eigenvalues.
    #[test]
    fn lu_values_are_the_characteristic_polynomials() {
        let (p, q) = modes([1.1, 3.0, 5.5, 9.0], 0.08);
        let pencil = Pencil::new(p, q);
        let exact = by_qr(state_block::<4, 8>(p, q));
        for z in [
            Complex::new(0.3, 2.0),
            Complex::new(-0.5, 4.1),
            Complex::new(1.0, -7.0),
            Complex::new(2.5, 0.0),
        ] {
            let point = pencil.evaluate(z);
            let product: Complex<f64> = exact.iter().map(|l| z - l).product();
            assert!(
                (point.value - product).norm() <= 1e-11 * product.norm(),
                "{z}"
            );
        }
    }

    /// A double-double number `hi + lo` (|lo| ≤ ulp(hi)/2), for references about 1e-32
    /// accurate: error-free sums and products (Knuth's two-sum, the fused multiply-add).
    #[derive(Debug, Clone, Copy)]
    struct Dd(f64, f64);

    impl Dd {
        fn sum(a: f64, b: f64) -> Dd {
            let s = a + b;
            let v = s - a;
            Dd(s, (a - (s - v)) + (b - v))
        }
        fn add(self, o: Dd) -> Dd {
            let Dd(s, e) = Dd::sum(self.0, o.0);
            let e = e + self.1 + o.1;
            Dd::sum(s, e)
        }
        fn neg(self) -> Dd {
            Dd(-self.0, -self.1)
        }
        fn mul(self, o: Dd) -> Dd {
            let p = self.0 * o.0;
            let e = self.0.mul_add(o.0, -p) + (self.0 * o.1 + self.1 * o.0);
            Dd::sum(p, e)
        }
        fn div(self, o: Dd) -> Dd {
            let q = self.0 / o.0;
            let r = self.add(o.mul(Dd(q, 0.0)).neg());
            let q2 = r.0 / o.0;
            let r2 = r.add(o.mul(Dd(q2, 0.0)).neg());
            Dd::sum(q, q2).add(Dd(r2.0 / o.0, 0.0))
        }
    }

    /// A complex double-double.
    #[derive(Debug, Clone, Copy)]
    struct Cdd(Dd, Dd);

    impl Cdd {
        fn of(z: Complex<f64>) -> Cdd {
            Cdd(Dd(z.re, 0.0), Dd(z.im, 0.0))
        }
        fn add(self, o: Cdd) -> Cdd {
            Cdd(self.0.add(o.0), self.1.add(o.1))
        }
        fn sub(self, o: Cdd) -> Cdd {
            Cdd(self.0.add(o.0.neg()), self.1.add(o.1.neg()))
        }
        fn mul(self, o: Cdd) -> Cdd {
            Cdd(
                self.0.mul(o.0).add(self.1.mul(o.1).neg()),
                self.0.mul(o.1).add(self.1.mul(o.0)),
            )
        }
        fn div(self, o: Cdd) -> Cdd {
            let norm = o.0.mul(o.0).add(o.1.mul(o.1));
            let n = self.mul(Cdd(o.0, o.1.neg()));
            Cdd(n.0.div(norm), n.1.div(norm))
        }
        fn value(self) -> Complex<f64> {
            Complex::new(self.0.0 + self.0.1, self.1.0 + self.1.1)
        }
    }

    /// `det(z² I − z Q − P)` in double-double arithmetic (elimination without pivoting,
    /// exact enough at these sizes).
    fn reference_det<const C: usize>(p: &[[f64; C]; C], q: &[[f64; C]; C], z: Cdd) -> Cdd {
        let zero = Cdd(Dd(0.0, 0.0), Dd(0.0, 0.0));
        let mut r = [[zero; C]; C];
        for j in 0..C {
            for k in 0..C {
                let entry = z
                    .mul(Cdd::of(Complex::new(q[j][k], 0.0)))
                    .add(Cdd::of(Complex::new(p[j][k], 0.0)));
                r[j][k] = zero.sub(entry);
            }
            r[j][j] = r[j][j].add(z.mul(z));
        }
        let mut det = Cdd::of(Complex::new(1.0, 0.0));
        for col in 0..C {
            det = det.mul(r[col][col]);
            let head = r[col];
            for row in r.iter_mut().skip(col + 1) {
                let factor = row[col].div(head[col]);
                for (x, &u) in row.iter_mut().zip(&head).skip(col + 1) {
                    *x = x.sub(factor.mul(u));
                }
            }
        }
        det
    }

    /// Protects the rounding bound: next to each root of random blocks of four and of eight
    /// coordinates, where the bound matters, the computed determinant is within its bound of
    /// a double-double evaluation; and the bound is not vacuous.
    #[test]
    fn lu_rounding_bounds_cover_the_rounding() {
        let four = worst_rounding_against_the_bound::<4, 8>();
        let eight = worst_rounding_against_the_bound::<8, 16>();
        eprintln!("worst error / bound: four coordinates {four:e}, eight {eight:e}");
        assert!(four <= 1.0 && eight <= 1.0);
    }

    /// Uniform numbers in `[0, 1)` from a xorshift generator seeded with `seed` (not zero).
    fn uniform_from(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// `C` increasing frequencies (rad/s) a random gap of 0.3 to 5.3 apart from a random
    /// first one from 0.5 to 5.5, like a cable's modes of one parity.
    fn spread_frequencies<const C: usize>(uniform: &mut impl FnMut() -> f64) -> [f64; C] {
        let mut frequency = 0.5 + 5.0 * uniform();
        std::array::from_fn(|_| {
            let this = frequency;
            frequency += 0.3 + 5.0 * uniform();
            this
        })
    }

    /// The largest ratio of the error of the computed determinant to its bound next to each
    /// root of 200 random blocks of `C` coordinates (`S = 2 C`), asserting that the bound is
    /// not vacuous.
    fn worst_rounding_against_the_bound<const C: usize, const S: usize>() -> f64 {
        let mut uniform = uniform_from(0x2545_f491_4f6c_dd1d_u64);
        let mut worst = 0.0_f64;
        let mut checked = 0;
        for _ in 0..200 {
            let frequencies = spread_frequencies::<C>(&mut uniform);
            let (p, q) = modes::<C>(frequencies, 0.1 * uniform());
            let pencil = Pencil::new(p, q);
            let roots = by_qr(state_block::<C, S>(p, q));
            for (i, &root) in roots.iter().enumerate() {
                let z = root * (1.0 + 1e-9 * uniform());
                let point = pencil.evaluate(z);
                let exact = reference_det(&p, &q, Cdd::of(z)).value();
                worst = worst.max((point.value - exact).norm() / point.rounding);
                // Not vacuous: as a root displacement (`|Δp| / |p'|`, `p'` at the root the
                // product of its distances to the others), the bound is far below the 1e-12
                // that the spectra promise.
                let slope: f64 = (roots.iter().enumerate())
                    .filter(|&(j, _)| j != i)
                    .map(|(_, other)| (root - other).norm())
                    .product();
                assert!(point.rounding <= 1e-10 * slope * z.norm(), "{z}");
                checked += 1;
            }
        }
        assert_eq!(checked, 200 * S);
        worst
    }

    /// Protects the bound on the stepped roots: from estimates off by 1e-9 to 1e-3 (which
    /// the certificate takes after zero to several steps), every block of four and of eight
    /// coordinates that is certified has its roots within [`ACCEPTED_DISTANCE`] of the
    /// largest magnitude of the QR iteration's (itself within 1e-14 of it); and the
    /// certificate is not vacuous: every block of four coordinates is certified from
    /// estimates up to 1e-6 off (a sweep's are about 3e-10), three in four of eight, and at
    /// least half of either from worse ones.
    #[test]
    fn certified_roots_are_within_the_accepted_distance() {
        assert_certified_roots_within_the_accepted_distance::<4, 8>(1.0);
        // At degree 16 some roots of random blocks are too ill-conditioned as roots of `p`
        // for the accepted distance, and rightly go to the QR iteration.
        assert_certified_roots_within_the_accepted_distance::<8, 16>(0.75);
    }

    /// [`certified_roots_are_within_the_accepted_distance`] for 300 random blocks of `C`
    /// coordinates (`S = 2 C`), of which at least the share `certified_when_close` of those
    /// with estimates up to 1e-6 off must be certified.
    fn assert_certified_roots_within_the_accepted_distance<const C: usize, const S: usize>(
        certified_when_close: f64,
    ) {
        let mut uniform = uniform_from(0x9e37_79b9_7f4a_7c15_u64);
        let (mut certified, mut tried) = ([0; 2], [0; 2]);
        for _ in 0..300 {
            let frequencies = spread_frequencies::<C>(&mut uniform);
            let (p, q) = modes::<C>(frequencies, 0.1 * uniform());
            let a = state_block::<C, S>(p, q);
            let exact = by_qr(a);
            let scale = exact.iter().map(|z| z.norm()).fold(0.0, f64::max);
            let off = 10f64.powf(-9.0 + 6.0 * uniform());
            let mut estimates = Vec::new();
            for z in exact.iter().filter(|z| z.im >= 0.0) {
                let angle = std::f64::consts::TAU * uniform();
                let moved = z + Complex::from_polar(off * z.norm(), angle);
                if z.im == 0.0 {
                    estimates.push(Complex::new(moved.re, 0.0));
                } else {
                    estimates.extend([moved, moved.conj()]);
                }
            }
            let mut ours = Vec::new();
            let close = off <= 1e-6;
            tried[usize::from(close)] += 1;
            if eigenvalues_from::<C, S>(&a, &estimates, &mut ours) {
                certified[usize::from(close)] += 1;
                let limit = (ACCEPTED_DISTANCE + 1e-14) * scale;
                assert!(
                    distance(&ours, &exact) <= limit,
                    "{off:e}: {ours:?} vs {exact:?}"
                );
            }
        }
        eprintln!("{C} coordinates: certified {certified:?} of {tried:?} (off > 1e-6, ≤ 1e-6)");
        assert!(certified[1] as f64 >= certified_when_close * tried[1] as f64);
        assert!(certified[0] >= tried[0] / 2);
    }

    /// Polishes `a`'s eigenvalues (all real) from estimates `1 + relative` times them and
    /// checks they come out exactly real, within `1e-14` of the largest magnitude `largest`
    /// of the QR iteration's.
    fn assert_real_roots_stay_real<const C: usize, const S: usize>(
        a: [[f64; S]; S],
        relative: f64,
        largest: f64,
    ) {
        let exact = by_qr(a);
        assert!(exact.iter().all(|z| z.im == 0.0), "{exact:?}");
        let estimates: Vec<_> = exact.iter().map(|z| z * (1.0 + relative)).collect();
        let mut ours = Vec::new();
        assert!(eigenvalues_from::<C, S>(&a, &estimates, &mut ours));
        assert!(ours.iter().all(|z| z.im == 0.0), "{ours:?}");
        assert!(distance(&ours, &exact) <= 1e-14 * largest);
    }

    /// Protects real roots: overdamped blocks of two coordinates (four real eigenvalues, the
    /// quartic path, estimates 1 % off) and of three (six, the LU path, 1e-8 off) keep them
    /// exactly real.
    #[test]
    fn real_roots_stay_real() {
        let two = state_block::<2, 4>([[-2.0, 0.0], [0.5, -6.0]], [[-5.0, 0.2], [0.0, -9.0]]);
        assert_real_roots_stay_real::<2, 4>(two, 1e-2, 9.0);
        let p = [[-2.0, 0.1, 0.0], [0.3, -6.0, 0.2], [0.0, 0.1, -12.0]];
        let q = [[-5.0, 0.2, 0.0], [0.0, -9.0, 0.1], [0.1, 0.0, -14.0]];
        assert_real_roots_stay_real::<3, 6>(state_block::<3, 6>(p, q), 1e-8, 14.0);
    }

    /// Protects the LU path's certificate: estimates that lead two approximations to one
    /// root, too few estimates, a block not of the state form, and a double root (two equal,
    /// uncoupled modes) are refused, leaving `out` as it was.
    #[test]
    fn uncertified_lu_roots_are_refused() {
        let (p, q) = modes([2.3, 4.7, 7.1, 12.9], 0.03);
        let a = state_block::<4, 8>(p, q);
        let exact = by_qr(a);
        let upper: Vec<_> = exact.iter().copied().filter(|z| z.im > 0.0).collect();
        let mut out = vec![Complex::new(7.0, 0.0)];
        let doubled: Vec<_> = [upper[0], upper[0], upper[2], upper[3]]
            .iter()
            .flat_map(|z| [*z, z.conj()])
            .collect();
        assert!(!eigenvalues_from::<4, 8>(&a, &doubled, &mut out));
        assert!(!eigenvalues_from::<4, 8>(&a, &exact[..6], &mut out));
        let mut general = a;
        general[1][0] = 1e-300;
        assert!(!eigenvalues_from::<4, 8>(&general, &exact, &mut out));
        let (mut p, mut q) = modes([3.0, 3.0, 7.1, 12.9], 0.0);
        q[1][1] = q[0][0];
        p[1][1] = p[0][0];
        let double = state_block::<4, 8>(p, q);
        let near: Vec<_> = by_qr(double).iter().map(|z| z * (1.0 + 1e-9)).collect();
        assert!(!eigenvalues_from::<4, 8>(&double, &near, &mut out));
        assert_eq!(out, [Complex::new(7.0, 0.0)]);
    }
}
