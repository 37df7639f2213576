//! Eigenvalues of a small real matrix without eigenvectors (docs/model.md §7): balancing by
//! powers of two, Householder reduction to upper Hessenberg form, and the Francis
//! double-shift QR iteration on the Hessenberg matrix, deflating 1×1 and 2×2 blocks as they
//! split off — the classical algorithm of Wilkinson and Reinsch (*Handbook for Automatic
//! Computation* II, 1971: `balance`, `orthes`, `hqr`). Only the active window of the
//! Hessenberg matrix is updated and no transformation is accumulated, which is what makes it
//! several times cheaper than a full real Schur decomposition of the same matrix. Given
//! estimates of the eigenvalues (a nearby matrix's), the first sweep towards each is shifted
//! by one of them ([`eigenvalues_near`]), which saves sweeps and changes nothing else.
//!
//! The matrix is a fixed-size array `[[f64; N]; N]` on the stack, overwritten.

// The algorithm is written with explicit row and column indices, as it is published: the
// loops run over windows of rows and columns (`k..=last`, `l..=rows`) of one array.
#![allow(clippy::needless_range_loop)]

use nalgebra::Complex;

/// Most double-shift QR sweeps spent on one eigenvalue (or pair) before giving up; an
/// exceptional shift is taken after 10 and 20.
const SWEEPS_PER_EIGENVALUE: usize = 30;

/// The range of `|p| + |q| + |r|` (the first column of a bulge) in which the Householder
/// vector is used as it is: its squares and the product `s p` stay far inside the range of
/// doubles, so the classical rescaling to `|p| + |q| + |r| = 1` (a division per step) is
/// needed only outside it. Scaling changes nothing else: the reflector is the same for any
/// multiple of `(p, q, r)`.
const SAFE_SCALE: (f64, f64) = (1e-120, 1e120);

/// Why [`eigenvalues`] gave no spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HqrFailure {
    /// The QR iteration did not split off an eigenvalue within its budget of
    /// sweeps per eigenvalue.
    NoConvergence,
}

/// The eigenvalues of the `N × N` matrix `a` (`a[row][column]`, overwritten), appended to
/// `out` in the order they deflate (unsorted). A complex pair is appended as `(re, +im)` then
/// `(re, −im)`. The size is a constant so that each size is compiled on its own, with its
/// loops unrolled and its bounds known.
pub fn eigenvalues<const N: usize>(
    a: &mut [[f64; N]; N],
    out: &mut Vec<Complex<f64>>,
) -> Result<(), HqrFailure> {
    eigenvalues_near(a, &[], out)
}

/// [`eigenvalues`], the first sweep towards each eigenvalue (or pair) shifted by one of
/// `estimates` (`N` of them, complex ones in conjugate pairs, e.g. the eigenvalues of the
/// same block at a nearby wind; ignored unless there are `N`): the unused estimate nearest
/// the eigenvalues of the trailing 2×2 block, with its conjugate. A shift at an eigenvalue
/// makes that sweep split it off (nearly) at once, and the later sweeps take the usual
/// shifts; the shifts decide only how fast the iteration converges, not how accurate its
/// eigenvalues are, so poor estimates cost sweeps and nothing else.
pub fn eigenvalues_near<const N: usize>(
    a: &mut [[f64; N]; N],
    estimates: &[Complex<f64>],
    out: &mut Vec<Complex<f64>>,
) -> Result<(), HqrFailure> {
    counted_sweeps(a, estimates, out).map(|_| ())
}

/// [`eigenvalues_near`], returning the number of double-shift sweeps it took.
fn counted_sweeps<const N: usize>(
    a: &mut [[f64; N]; N],
    estimates: &[Complex<f64>],
    out: &mut Vec<Complex<f64>>,
) -> Result<usize, HqrFailure> {
    if N == 0 {
        return Ok(0);
    }
    balance(a);
    hessenberg(a);
    let mut hints = ShiftHints::<N>::new(estimates);
    hqr(a, &mut hints, out)
}

/// The estimates [`eigenvalues_near`] shifts by: the members with `Im ≥ 0` (one per
/// conjugate pair), each used once.
struct ShiftHints<const N: usize> {
    members: [Complex<f64>; N],
    count: usize,
}

impl<const N: usize> ShiftHints<N> {
    fn new(estimates: &[Complex<f64>]) -> Self {
        let mut hints = ShiftHints {
            members: [Complex::new(0.0, 0.0); N],
            count: 0,
        };
        if estimates.len() == N {
            for z in estimates
                .iter()
                .filter(|z| z.im >= 0.0 && z.re.is_finite() && z.im.is_finite())
            {
                hints.members[hints.count] = *z;
                hints.count += 1;
            }
        }
        hints
    }

    /// The unused estimate nearest `target`, taken out of the set.
    fn take_nearest(&mut self, target: Complex<f64>) -> Option<Complex<f64>> {
        let members = &self.members[..self.count];
        let nearest = (0..members.len()).min_by(|&i, &j| {
            (members[i] - target)
                .norm_sqr()
                .total_cmp(&(members[j] - target).norm_sqr())
        })?;
        let z = self.members[nearest];
        self.count -= 1;
        self.members.swap(nearest, self.count);
        Some(z)
    }
}

/// Scales rows and columns by powers of two (exact) so that each row and its column have
/// similar norms (Parlett and Reinsch): a similarity transformation that leaves the
/// eigenvalues as they are and makes the QR iteration's rounding relative to the balanced
/// norm.
fn balance<const N: usize>(a: &mut [[f64; N]; N]) {
    let n = N;
    const RADIX: f64 = 2.0;
    const RADIX_SQUARED: f64 = RADIX * RADIX;
    let mut done = false;
    while !done {
        done = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += a[j][i].abs();
                    r += a[i][j].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let sum = c + r;
            let mut f = 1.0;
            let mut g = r / RADIX;
            while c < g {
                f *= RADIX;
                c *= RADIX_SQUARED;
            }
            g = r * RADIX;
            while c > g {
                f /= RADIX;
                c /= RADIX_SQUARED;
            }
            if (c + r) / f < 0.95 * sum {
                done = false;
                let g = 1.0 / f;
                for j in 0..n {
                    a[i][j] *= g;
                }
                for j in 0..n {
                    a[j][i] *= f;
                }
            }
        }
    }
}

/// Reduces `a` to upper Hessenberg form by Householder reflections `P = I − 2 v vᵀ / vᵀv`
/// applied on both sides (an orthogonal similarity); the entries below the subdiagonal are
/// set to exact zeros.
fn hessenberg<const N: usize>(a: &mut [[f64; N]; N]) {
    let n = N;
    let mut v = [0.0f64; N];
    for k in 0..n.saturating_sub(2) {
        // The column below the subdiagonal, scaled by its largest entry against overflow.
        let scale = (k + 1..n).map(|i| a[i][k].abs()).fold(0.0, f64::max);
        if scale == 0.0 || (k + 2..n).all(|i| a[i][k] == 0.0) {
            continue; // already Hessenberg in this column
        }
        let mut norm2 = 0.0;
        for i in k + 1..n {
            v[i] = a[i][k] / scale;
            norm2 += v[i] * v[i];
        }
        let head = v[k + 1];
        let alpha = -norm2.sqrt().copysign(head);
        v[k + 1] = head - alpha;
        // vᵀv = (head − alpha)² + norm2 − head² = 2 (norm2 − head·alpha), so 2 / vᵀv is:
        let factor = 1.0 / (norm2 - head * alpha);
        // Left: rows k+1.., columns k+1.. (column k is set directly below).
        for j in k + 1..n {
            let mut s = 0.0;
            for i in k + 1..n {
                s += v[i] * a[i][j];
            }
            let f = s * factor;
            for i in k + 1..n {
                a[i][j] -= f * v[i];
            }
        }
        a[k + 1][k] = alpha * scale;
        for i in k + 2..n {
            a[i][k] = 0.0;
        }
        // Right: every row, columns k+1...
        for i in 0..n {
            let row = &mut a[i];
            let mut s = 0.0;
            for j in k + 1..n {
                s += row[j] * v[j];
            }
            let f = s * factor;
            for j in k + 1..n {
                row[j] -= f * v[j];
            }
        }
    }
}

/// `|x|` with the sign of `y` (`+|x|` for `y = ±0`), the convention of the QR iteration.
fn sign(x: f64, y: f64) -> f64 {
    if y >= 0.0 { x.abs() } else { -x.abs() }
}

/// The Francis double-shift QR iteration on the upper Hessenberg `a`, eigenvalues only,
/// the first sweep towards each eigenvalue shifted by `hints` where it has some; the number
/// of sweeps it took.
#[allow(clippy::many_single_char_names)]
fn hqr<const N: usize>(
    a: &mut [[f64; N]; N],
    hints: &mut ShiftHints<N>,
    out: &mut Vec<Complex<f64>>,
) -> Result<usize, HqrFailure> {
    let n = N;
    let mut norm = 0.0;
    for i in 0..n {
        for j in i.saturating_sub(1)..n {
            norm += a[i][j].abs();
        }
    }
    // `nn` is the last row of the active window; it is signed because a 2×2 deflation at the
    // top takes it below 0.
    let mut nn = n as isize - 1;
    let mut shift_total = 0.0;
    // Whether no sweep has been spent since the last eigenvalue split off.
    let mut fresh = true;
    let mut total_sweeps = 0;
    while nn >= 0 {
        let mut sweeps = 0;
        loop {
            let last = nn as usize;
            // The smallest `l` such that the subdiagonal entries l..=last are not negligible.
            let mut l = last;
            while l > 0 {
                let mut s = a[l - 1][l - 1].abs() + a[l][l].abs();
                if s == 0.0 {
                    s = norm;
                }
                if a[l][l - 1].abs() <= f64::EPSILON * s {
                    a[l][l - 1] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = a[last][last];
            if l == last {
                // A 1×1 block split off.
                out.push(Complex::new(x + shift_total, 0.0));
                nn -= 1;
                fresh = true;
            } else {
                let mut y = a[last - 1][last - 1];
                let mut w = a[last][last - 1] * a[last - 1][last];
                if l == last - 1 {
                    // A 2×2 block split off: a real pair or a complex pair.
                    let p = 0.5 * (y - x);
                    let q = p * p + w;
                    let mut z = q.abs().sqrt();
                    x += shift_total;
                    if q >= 0.0 {
                        z = p + sign(z, p);
                        let first = x + z;
                        let second = if z != 0.0 { x - w / z } else { first };
                        out.push(Complex::new(first, 0.0));
                        out.push(Complex::new(second, 0.0));
                    } else {
                        out.push(Complex::new(x + p, z));
                        out.push(Complex::new(x + p, -z));
                    }
                    nn -= 2;
                    fresh = true;
                } else {
                    if sweeps == SWEEPS_PER_EIGENVALUE {
                        return Err(HqrFailure::NoConvergence);
                    }
                    if sweeps == 10 || sweeps == 20 {
                        // Exceptional shift.
                        shift_total += x;
                        for i in 0..last + 1 {
                            a[i][i] -= x;
                        }
                        let s = a[last][last - 1].abs() + a[last - 1][last - 2].abs();
                        x = 0.75 * s;
                        y = x;
                        w = -0.4375 * s * s;
                    } else if fresh {
                        // The trailing 2×2 block's eigenvalues are `x + p ± sqrt(q)`.
                        let p = 0.5 * (y - x);
                        let q = p * p + w;
                        let target = Complex::new(x + p + shift_total, (-q).max(0.0).sqrt());
                        if let Some(z) = hints.take_nearest(target) {
                            // The double shift at `z` and its conjugate (twice at a real `z`):
                            // `x + y = 2 Re z` and `x y − w = |z|²`.
                            x = z.re - shift_total;
                            y = x;
                            w = -(z.im * z.im);
                        }
                    }
                    fresh = false;
                    sweeps += 1;
                    total_sweeps += 1;
                    // Two consecutive small subdiagonal entries: where the bulge starts.
                    let (mut p, mut q, mut r);
                    let mut m = last - 2;
                    loop {
                        let z = a[m][m];
                        let r0 = x - z;
                        let s0 = y - z;
                        p = (r0 * s0 - w) / a[m + 1][m] + a[m][m + 1];
                        q = a[m + 1][m + 1] - z - r0 - s0;
                        r = a[m + 2][m + 1];
                        let scale = p.abs() + q.abs() + r.abs();
                        if !(SAFE_SCALE.0..=SAFE_SCALE.1).contains(&scale) {
                            let inverse = 1.0 / scale;
                            p *= inverse;
                            q *= inverse;
                            r *= inverse;
                        }
                        if m == l {
                            break;
                        }
                        let u = a[m][m - 1].abs() * (q.abs() + r.abs());
                        let v = p.abs() * (a[m - 1][m - 1].abs() + z.abs() + a[m + 1][m + 1].abs());
                        if u <= f64::EPSILON * v {
                            break;
                        }
                        m -= 1;
                    }
                    for i in m..last - 1 {
                        a[i + 2][i] = 0.0;
                        if i != m {
                            a[i + 2][i - 1] = 0.0;
                        }
                    }
                    // The double-shift sweep: chase the bulge from row m down to `last`.
                    for k in m..last {
                        if k != m {
                            p = a[k][k - 1];
                            q = a[k + 1][k - 1];
                            r = if k + 1 != last { a[k + 2][k - 1] } else { 0.0 };
                            x = p.abs() + q.abs() + r.abs();
                            if x != 0.0 && !(SAFE_SCALE.0..=SAFE_SCALE.1).contains(&x) {
                                let inverse = 1.0 / x;
                                p *= inverse;
                                q *= inverse;
                                r *= inverse;
                            } else {
                                // Used as it is: `x` is the factor it was divided by.
                                x = 1.0;
                            }
                        }
                        let s = sign((p * p + q * q + r * r).sqrt(), p);
                        if s == 0.0 {
                            continue;
                        }
                        if k == m {
                            if l != m {
                                a[k][k - 1] = -a[k][k - 1];
                            }
                        } else {
                            a[k][k - 1] = -s * x;
                        }
                        p += s;
                        // `1/s` and `1/p` from one division (`|p| ≥ |s|` after `p += s`,
                        // both within the safe range, so `s p` neither overflows nor
                        // underflows).
                        let inverse_sp = 1.0 / (s * p);
                        let inverse_s = p * inverse_sp;
                        x = p * inverse_s;
                        y = q * inverse_s;
                        let z = r * inverse_s;
                        let inverse_p = s * inverse_sp;
                        q *= inverse_p;
                        r *= inverse_p;
                        // The reflector on rows k, k+1 (and k+2 but at the window's last
                        // row), columns k..=last, then on those columns, rows l..=k+3; the
                        // test for the last row is made once per step, not per entry, and
                        // the ranges are exclusive (cheaper to iterate than inclusive ones).
                        let rows = last.min(k + 3);
                        if k + 1 != last {
                            for j in k..last + 1 {
                                let p = a[k][j] + q * a[k + 1][j] + r * a[k + 2][j];
                                a[k + 2][j] -= p * z;
                                a[k + 1][j] -= p * y;
                                a[k][j] -= p * x;
                            }
                            for i in l..rows + 1 {
                                let p = x * a[i][k] + y * a[i][k + 1] + z * a[i][k + 2];
                                a[i][k + 2] -= p * r;
                                a[i][k + 1] -= p * q;
                                a[i][k] -= p;
                            }
                        } else {
                            for j in k..last + 1 {
                                let p = a[k][j] + q * a[k + 1][j];
                                a[k + 1][j] -= p * y;
                                a[k][j] -= p * x;
                            }
                            for i in l..rows + 1 {
                                let p = x * a[i][k] + y * a[i][k + 1];
                                a[i][k + 1] -= p * q;
                                a[i][k] -= p;
                            }
                        }
                    }
                }
            }
            // Go on while the active window (rows l..=nn) is larger than 2×2.
            if nn < 0 || l + 1 >= nn as usize {
                break;
            }
        }
    }
    Ok(total_sweeps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn spectrum<const N: usize>(mut a: [[f64; N]; N]) -> Vec<Complex<f64>> {
        let mut out = Vec::new();
        eigenvalues(&mut a, &mut out).expect("converges");
        out.sort_by(|x, y| y.re.total_cmp(&x.re).then(y.im.total_cmp(&x.im)));
        out
    }

    #[test]
    fn a_rotation_has_the_pair_plus_minus_i() {
        let l = spectrum([[0.0, -1.0], [1.0, 0.0]]);
        assert_eq!(l, vec![Complex::new(0.0, 1.0), Complex::new(0.0, -1.0)]);
    }

    #[test]
    fn huge_and_tiny_matrices_have_the_scaled_spectrum() {
        // Outside the safe range the bulge is rescaled: the spectrum of 2^±400 A is that of
        // A times 2^±400 (an exact scaling) to round-off.
        let base = [
            [1.0, -1.0, 11.0, -10.0],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        let reference = spectrum(base);
        for exponent in [400, -400] {
            let factor = 2f64.powi(exponent);
            let scaled = base.map(|row| row.map(|x| x * factor));
            for (a, b) in spectrum(scaled).iter().zip(&reference) {
                assert!((a / factor - b).norm() < 1e-13, "2^{exponent}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn a_triangular_matrix_has_its_diagonal() {
        let l = spectrum([[3.0, 1.0, 7.0], [0.0, -2.0, 5.0], [0.0, 0.0, 0.5]]);
        let re: Vec<f64> = l.iter().map(|z| z.re).collect();
        assert_eq!(re, vec![3.0, 0.5, -2.0]);
        assert!(l.iter().all(|z| z.im == 0.0));
    }

    #[test]
    fn a_companion_matrix_has_the_roots_of_its_polynomial() {
        // (x − 1)(x − 2)(x² + 2x + 5): roots 2, 1, −1 ± 2i; x⁴ − x³ + x² − 11x + 10.
        let l = spectrum([
            [1.0, -1.0, 11.0, -10.0],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ]);
        let expected = [
            Complex::new(2.0, 0.0),
            Complex::new(1.0, 0.0),
            Complex::new(-1.0, 2.0),
            Complex::new(-1.0, -2.0),
        ];
        for (a, b) in l.iter().zip(expected) {
            assert!((a - b).norm() < 1e-13, "{a} vs {b}");
        }
    }

    /// A non-normal `N × N` matrix of mixed signs and magnitudes from `seed`, its entries a
    /// fixed sequence (Weyl's, by the golden ratio).
    fn scrambled<const N: usize>(seed: f64) -> [[f64; N]; N] {
        let mut t = seed;
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                t = (t + 0.618_033_988_749_894_9).fract();
                let diagonal = if i == j {
                    3.0 * (i as f64 - 0.4 * N as f64)
                } else {
                    0.0
                };
                diagonal + 4.0 * t - 2.0
            })
        })
    }

    fn distance(ours: &[Complex<f64>], theirs: &[Complex<f64>]) -> f64 {
        super::super::eigen::spectrum_distance(ours, theirs)
    }

    // Protects the shifts from estimates: exact, nearby, far and wrongly many estimates give
    // the eigenvalues of the unshifted iteration to rounding, and estimates near the
    // eigenvalues save sweeps.
    #[test]
    fn shifts_from_estimates_change_the_sweeps_not_the_eigenvalues() {
        fn check<const N: usize>(seed: f64) -> (usize, usize) {
            let a = scrambled::<N>(seed);
            let mut plain = Vec::new();
            let cold = counted_sweeps(&mut a.clone(), &[], &mut plain).expect("converges");
            let scale = plain.iter().map(|z| z.norm()).fold(0.0, f64::max);
            let nearby: Vec<_> = plain.iter().map(|z| z * (1.0 + 1e-9)).collect();
            let far: Vec<_> = plain.iter().map(|z| -z * 3.0 + 1.0).collect();
            let mut warm_sweeps = usize::MAX;
            for estimates in [&plain[..], &nearby, &far, &plain[1..]] {
                let mut shifted = Vec::new();
                let sweeps =
                    counted_sweeps(&mut a.clone(), estimates, &mut shifted).expect("converges");
                assert!(
                    distance(&shifted, &plain) <= 1e-13 * scale,
                    "N = {N}: {shifted:?} vs {plain:?}"
                );
                if estimates.len() == N && estimates[0] == nearby[0] {
                    warm_sweeps = sweeps;
                }
            }
            (cold, warm_sweeps)
        }
        let mut totals = (0, 0);
        for seed in [0.1, 0.27, 0.5, 0.83] {
            for (cold, warm) in [check::<6>(seed), check::<8>(seed), check::<12>(seed)] {
                totals = (totals.0 + cold, totals.1 + warm);
            }
        }
        assert!(
            totals.1 * 4 < totals.0 * 3,
            "sweeps cold {} vs warm {}",
            totals.0,
            totals.1
        );
    }

    #[test]
    fn the_characteristic_polynomial_vanishes_at_each_eigenvalue() {
        // A non-normal 6×6 matrix: det(A − lambda I), evaluated by nalgebra's complex LU,
        // is tiny against the product of the norms.
        const N: usize = 6;
        let n = N;
        let entry =
            |i: usize, j: usize| ((i * 7 + j * 3) % 11) as f64 - 5.0 + f64::from(u8::from(i == j));
        let a = DMatrix::from_fn(n, n, entry);
        let mut array = [[0.0; N]; N];
        for (i, row) in array.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = entry(i, j);
            }
        }
        let mut out = Vec::new();
        eigenvalues(&mut array, &mut out).unwrap();
        assert_eq!(out.len(), n);
        let complex = a.map(|x| Complex::new(x, 0.0));
        for l in out {
            let shifted = &complex - DMatrix::from_diagonal_element(n, n, l);
            let det = shifted.lu().determinant().norm();
            let scale = (a.norm() + l.norm()).powi(n as i32);
            assert!(det < 1e-11 * scale, "det {det:e} at {l}");
        }
    }
}
