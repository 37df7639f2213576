//! Eigenvalues of a two-coordinate state block from estimates of them (docs/model.md §7):
//! the roots of its characteristic quartic by Newton's method, accepted only when
//! inclusion disks certify that each holds exactly one root.
//!
//! A diagonal block of the state matrix for two coordinates is `[[0, I], [P, Q]]` (`P`, `Q`
//! the 2×2 rows of `M⁻¹ [−(K + H), −C]`), and its eigenvalues are the roots of
//! `det(λ² I − λ Q − P)`, a monic quartic whose coefficients are a few products of the
//! entries. Along a sweep the previous wind's eigenvalues lie close to the next wind's, and a
//! few Newton steps from them reach every root to rounding; that is several times cheaper
//! than the QR iteration on the 4×4 block ([`super::hqr`]).
//!
//! Nothing is taken on trust. With the four approximations `z_i` (the complex ones with their
//! conjugates) and the monic quartic `p`, every root of `p` lies in the union of the disks
//! `|z − z_i| ≤ 4 |W_i|`, `W_i = p(z_i) / ∏_{j≠i} (z_i − z_j)`, and a disk disjoint from the
//! others holds exactly one root (Gerschgorin's theorem for the matrix `diag(z) − W 1ᵀ`,
//! whose characteristic polynomial is `p`: L. Elsner, *Numer. Math.* 21, 1973; C. Carstensen,
//! *Linear Algebra Appl.* 156, 1991). The `z_i` are the last points of Newton's method, where
//! `p` is already within its rounding of zero, and the roots given are one step further. They
//! are accepted when the four disks, widened by the rounding of `p(z_i)`, are pairwise
//! disjoint and each root given is within [`ACCEPTED_DISTANCE`] of the largest magnitude of
//! the root in its disk (radius plus last step); otherwise (estimates that lead two
//! approximations to one root, a pair about to turn real, a near-double root, two modes of
//! nearly equal frequency) the caller takes the QR iteration.

use nalgebra::Complex;

/// Most Newton steps spent on one root.
const MAX_STEPS: usize = 12;

/// How many units of rounding `eps` of `Σ |a_k| |z|^k` the computed `p(z)` may be off: the
/// Horner evaluation of a quartic rounds by `γ₈ ≈ 4 eps` of it in real arithmetic (Higham,
/// *Accuracy and Stability of Numerical Algorithms*, §5.1), somewhat more in complex, and each
/// coefficient by about `2 eps` of the magnitudes it was summed from.
const RESIDUAL_UNITS: f64 = 8.0;

/// The largest distance accepted from a root given to the root in its disk (the disk's
/// radius plus the last step), relative to the largest magnitude: inside the
/// `1e-12 max|lambda|` to which the spectra agree with a general eigenvalue solver
/// (docs/verification.md).
const ACCEPTED_DISTANCE: f64 = 5e-13;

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

    /// `p(z)` and `p'(z)` by Horner's rule.
    fn value_and_slope(&self, z: Complex<f64>) -> (Complex<f64>, Complex<f64>) {
        let mut value = z + self.a[3];
        let mut slope = Complex::new(1.0, 0.0);
        for &a in self.a[..3].iter().rev() {
            slope = slope * z + value;
            value = value * z + a;
        }
        (value, slope)
    }

    /// The bound on the rounding of the computed `p(z)`: [`RESIDUAL_UNITS`] rounding units of
    /// `Σ size[k] |z|^k + |z|⁴`, which also covers the rounding of the coefficients.
    fn rounding(&self, z: Complex<f64>) -> f64 {
        let r = magnitude(z);
        let sum = self.size.iter().rev().fold(1.0, |sum, &s| sum * r + s);
        RESIDUAL_UNITS * f64::EPSILON * sum
    }

    /// Newton's method from each of `starts` (at most four) until `p` is within its rounding
    /// of zero (measured at the start's magnitude, which moves by far less than the margin of
    /// [`RESIDUAL_UNITS`]); their last points in the first places, or `None` where that
    /// takes more than [`MAX_STEPS`] steps or `p'` vanishes. The iterations run side by side,
    /// one step of each in turn, so that their chains of dependent multiplications and
    /// divisions overlap.
    fn roots_from(&self, starts: &[Complex<f64>]) -> Option<[Newton; 4]> {
        let mut found = [Newton::UNSET; 4];
        let mut rounding = [0.0; 4];
        for ((newton, bound), &start) in found.iter_mut().zip(&mut rounding).zip(starts) {
            newton.at = start;
            *bound = self.rounding(start).powi(2);
        }
        let mut done = [false; 4];
        for _ in 0..MAX_STEPS {
            for (k, newton) in found.iter_mut().enumerate().take(starts.len()) {
                if done[k] {
                    continue;
                }
                let (value, slope) = self.value_and_slope(newton.at);
                let step = value / slope;
                if !(step.re.is_finite() && step.im.is_finite()) {
                    return None;
                }
                if value.norm_sqr() <= rounding[k] {
                    (newton.value, newton.step, done[k]) = (value, step, true);
                } else {
                    newton.at -= step;
                }
            }
            if done[..starts.len()].iter().all(|&d| d) {
                return Some(found);
            }
        }
        None
    }
}

/// The last point of Newton's method on a root: `p(at)` within its rounding of zero, and the
/// step from there, which gives the root its last digits (`at − step`).
#[derive(Debug, Clone, Copy)]
struct Newton {
    at: Complex<f64>,
    value: Complex<f64>,
    step: Complex<f64>,
}

impl Newton {
    /// A placeholder at the origin, before Newton's method has run.
    const UNSET: Newton = Newton {
        at: Complex::new(0.0, 0.0),
        value: Complex::new(0.0, 0.0),
        step: Complex::new(0.0, 0.0),
    };

    /// The same at the conjugate point (`p` is real).
    fn conj(self) -> Self {
        Newton {
            at: self.at.conj(),
            value: self.value.conj(),
            step: self.step.conj(),
        }
    }

    /// The root it gives.
    fn root(&self) -> Complex<f64> {
        self.at - self.step
    }
}

/// The eigenvalues of the 4×4 state block `block` (`block[row][column]`, the form
/// `[[0, I], [P, Q]]`) appended to `out` (a complex pair as `(re, +im)` then `(re, −im)`,
/// like [`super::hqr::eigenvalues`]), polished from `estimates` (its four eigenvalues at a
/// nearby wind: complex ones in conjugate pairs); false, with `out` unchanged, where the
/// block is not of that form, the estimates are not four closed under conjugation, or the
/// roots reached are not certified (module docs).
pub(crate) fn eigenvalues_from(
    block: &[[f64; 4]; 4],
    estimates: &[Complex<f64>],
    out: &mut Vec<Complex<f64>>,
) -> bool {
    let velocity_rows = [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    if block[..2] != velocity_rows {
        return false;
    }
    let quartic = Quartic::of_block(
        [[block[2][0], block[2][1]], [block[3][0], block[3][1]]],
        [[block[2][2], block[2][3]], [block[3][2], block[3][3]]],
    );
    // The members with Im ≥ 0 stand for their pairs: two complex pairs, a pair and two
    // real roots, or four real roots.
    let mut starts = [Complex::new(0.0, 0.0); 4];
    let mut upper = 0;
    for estimate in estimates.iter().filter(|z| z.im >= 0.0) {
        if upper == 4 {
            return false;
        }
        starts[upper] = *estimate;
        upper += 1;
    }
    let Some(newton) = quartic.roots_from(&starts[..upper]) else {
        return false;
    };
    let mut found = [Newton::UNSET; 4];
    let mut count = 0;
    for (mut f, start) in newton.into_iter().zip(starts).take(upper) {
        if start.im == 0.0 {
            // Newton from a real point stays real; only the sign of a zero may differ.
            f.at.im = 0.0;
            f.step.im = 0.0;
        }
        let members = if f.at.im == 0.0 { 1 } else { 2 };
        if count + members > 4 {
            return false;
        }
        found[count] = f;
        if members == 2 {
            found[count + 1] = f.conj();
        }
        count += members;
    }
    if count != 4 || !certified(&quartic, &found) {
        return false;
    }
    // Each complex root was found from its member with Im ≥ 0 and followed by its
    // conjugate; write that member first, whichever half Newton ended in.
    let mut k = 0;
    while k < 4 {
        let root = found[k].root();
        if found[k].at.im == 0.0 {
            out.push(Complex::new(root.re, 0.0));
            k += 1;
        } else {
            let upper = Complex::new(root.re, root.im.abs());
            out.extend([upper, upper.conj()]);
            k += 2;
        }
    }
    true
}

/// Whether the inclusion disks (module docs) of the last points of Newton's method,
/// widened by the rounding of `p` there, are pairwise disjoint, and each root they give is
/// within [`ACCEPTED_DISTANCE`] times the largest magnitude of the root its disk holds (the
/// disk's radius plus the last step). A member that follows its conjugate has its radius
/// (`p` is real).
fn certified(quartic: &Quartic, found: &[Newton; 4]) -> bool {
    let largest = found
        .iter()
        .map(|f| f.at.norm_sqr())
        .fold(0.0, f64::max)
        .sqrt();
    let mut radius = [0.0; 4];
    for (i, f) in found.iter().enumerate() {
        if i > 0 && f.at.im != 0.0 && f.at == found[i - 1].at.conj() {
            radius[i] = radius[i - 1];
            continue;
        }
        let mut product = Complex::new(1.0, 0.0);
        for (j, other) in found.iter().enumerate() {
            if j != i {
                product *= f.at - other.at;
            }
        }
        let r = 4.0 * (magnitude(f.value) + quartic.rounding(f.at)) / magnitude(product);
        // NaN (a zero product) fails too.
        if r.is_nan() || r + magnitude(f.step) > ACCEPTED_DISTANCE * largest {
            return false;
        }
        radius[i] = r;
    }
    (0..4).all(|i| {
        (i + 1..4).all(|j| (found[i].at - found[j].at).norm_sqr() > (radius[i] + radius[j]).powi(2))
    })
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

    /// The block `[[0, I], [P, Q]]`.
    fn block(p: [[f64; 2]; 2], q: [[f64; 2]; 2]) -> [[f64; 4]; 4] {
        [
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [p[0][0], p[0][1], q[0][0], q[0][1]],
            [p[1][0], p[1][1], q[1][0], q[1][1]],
        ]
    }

    /// Its eigenvalues by the QR iteration.
    fn by_qr(mut a: [[f64; 4]; 4]) -> Vec<Complex<f64>> {
        let mut out = Vec::new();
        super::super::hqr::eigenvalues(&mut a, &mut out).expect("QR");
        out
    }

    fn distance(ours: &[Complex<f64>], theirs: &[Complex<f64>]) -> f64 {
        super::super::eigen::spectrum_distance(ours, theirs)
    }

    /// A lightly damped, coupled pair of modes like a cable's (1/s²; 1/s).
    fn cable_like() -> [[f64; 4]; 4] {
        block([[-4.0, 0.3], [-2.5, -160.0]], [[-0.02, 0.01], [0.4, -0.11]])
    }

    /// Protects the fast path's answer: from estimates a grid step off (relative 1e-3),
    /// two complex pairs come out as the QR iteration's, to rounding.
    #[test]
    fn complex_pairs_come_out_as_the_qr_iterations() {
        let a = cable_like();
        let exact = by_qr(a);
        let estimates: Vec<_> = exact.iter().map(|z| z * (1.0 + 1e-3)).collect();
        let mut ours = Vec::new();
        assert!(eigenvalues_from(&a, &estimates, &mut ours));
        let scale = exact.iter().map(|z| z.norm()).fold(0.0, f64::max);
        assert!(
            distance(&ours, &exact) <= 1e-14 * scale,
            "{ours:?} vs {exact:?}"
        );
        for pair in ours.chunks(2) {
            assert!(pair[0].im > 0.0 && pair[1] == pair[0].conj(), "{ours:?}");
        }
    }

    /// Protects real roots: an overdamped block's four real eigenvalues stay exactly real.
    #[test]
    fn real_roots_stay_real() {
        let a = block([[-2.0, 0.0], [0.5, -6.0]], [[-5.0, 0.2], [0.0, -9.0]]);
        let exact = by_qr(a);
        assert!(exact.iter().all(|z| z.im == 0.0), "{exact:?}");
        let estimates: Vec<_> = exact.iter().map(|z| z * 1.01).collect();
        let mut ours = Vec::new();
        assert!(eigenvalues_from(&a, &estimates, &mut ours));
        assert!(ours.iter().all(|z| z.im == 0.0));
        assert!(distance(&ours, &exact) <= 1e-14 * 9.0);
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
        assert!(!eigenvalues_from(&a, &doubled, &mut out));
        // One pair only.
        assert!(!eigenvalues_from(&a, &doubled[..2], &mut out));
        // Complex pairs estimated by real values (Newton then stays on the real line).
        let real = [upper[0], upper[0], upper[1], upper[1].conj()].map(|z| Complex::new(z.re, 0.0));
        assert!(!eigenvalues_from(&a, &real, &mut out));
        let mut general = a;
        general[0][0] = 1e-300;
        assert!(!eigenvalues_from(&general, &exact, &mut out));
        assert_eq!(out, [Complex::new(7.0, 0.0)]);
    }

    /// Protects the refusal at a double root, where the QR iteration must decide: the point
    /// where a pair turns real is not certified from estimates on either side.
    #[test]
    fn a_double_root_goes_to_the_qr_iteration() {
        // Decoupled: λ² + 2λ + 1 has the double root −1; the other mode is far.
        let a = block([[-1.0, 0.0], [0.0, -100.0]], [[-2.0, 0.0], [0.0, -0.1]]);
        let others = by_qr(a);
        let far: Vec<_> = others.iter().copied().filter(|z| z.norm() > 5.0).collect();
        let mut out = Vec::new();
        let complex = [Complex::new(-1.0, 1e-3), Complex::new(-1.0, -1e-3)];
        let real = [Complex::new(-1.01, 0.0), Complex::new(-0.99, 0.0)];
        for near in [complex, real] {
            let estimates = [near[0], near[1], far[0], far[1]];
            assert!(!eigenvalues_from(&a, &estimates, &mut out), "{out:?}");
        }
        assert!(out.is_empty());
    }
}
