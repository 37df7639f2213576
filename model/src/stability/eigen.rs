//! State matrix, eigenvalues and eigenvectors (docs/model.md §7).

use super::{Circulatory, StabilityError};
use crate::assembler::Matrices;
use crate::extrapolate::BackwardDifferences;
use crate::validate::all_finite;
use nalgebra::allocator::Allocator;
use nalgebra::{
    Complex, Const, DMatrix, DVector, DefaultAllocator, Dim, DimMin, LU, OMatrix, OVector, SMatrix,
    Schur,
};
use std::cmp::Ordering;

/// A `match` of `$coords` (the number `m + n` of generalised coordinates) over
/// [`STATIC_DIMENSIONS`] that evaluates `$body!(N, 2N)` with literal sizes, else `$fallback`:
/// the one dispatch from a run-time size to the stack-only code paths.
macro_rules! by_static_dimension {
    ($coords:expr, $body:ident, $fallback:expr) => {
        match $coords {
            2 => $body!(2, 4),
            3 => $body!(3, 6),
            4 => $body!(4, 8),
            5 => $body!(5, 10),
            6 => $body!(6, 12),
            7 => $body!(7, 14),
            8 => $body!(8, 16),
            9 => $body!(9, 18),
            10 => $body!(10, 20),
            11 => $body!(11, 22),
            12 => $body!(12, 24),
            13 => $body!(13, 26),
            14 => $body!(14, 28),
            15 => $body!(15, 30),
            16 => $body!(16, 32),
            _ => $fallback,
        }
    };
}

/// The spectrum of a state matrix (1/s), sorted by decreasing real part, ties by decreasing
/// imaginary part (docs/model.md §7, docs/cli.md `gallop sweep`).
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenvalues {
    /// All eigenvalues (1/s), in that order.
    pub values: Vec<Complex<f64>>,
}

impl Eigenvalues {
    /// Sorts `values` (1/s) by decreasing real part, ties by decreasing imaginary part, the
    /// order of docs/model.md §7 and docs/cli.md.
    pub fn from_unsorted(mut values: Vec<Complex<f64>>) -> Self {
        sort_spectrum(&mut values);
        Self { values }
    }

    /// `max Re lambda` (1/s); `-inf` for an empty spectrum. Stable when negative (docs/model.md §2).
    pub fn max_re(&self) -> f64 {
        self.values.first().map_or(f64::NEG_INFINITY, |l| l.re)
    }

    /// The eigenvalue with the largest real part (1/s; the one with `Im ≥ 0` of a pair): its
    /// `|Im|` is the `frequency` of a critical point (docs/model.md §7).
    pub fn leading(&self) -> Option<Complex<f64>> {
        self.values.first().copied()
    }

    /// The members with `Im lambda ≥ 0` (1/s): one per complex pair and every real eigenvalue,
    /// in the order of `values`; these are the members tracked along a sweep (docs/model.md §7).
    pub fn upper_half(&self) -> impl Iterator<Item = Complex<f64>> + '_ {
        self.values.iter().copied().filter(|l| l.im >= 0.0)
    }
}

fn by_decreasing_real_part(a: &Complex<f64>, b: &Complex<f64>) -> Ordering {
    b.re.total_cmp(&a.re).then_with(|| b.im.total_cmp(&a.im))
}

/// Sorts eigenvalues (1/s) into the order of docs/model.md §7, docs/cli.md without allocating: two values equal
/// under [`by_decreasing_real_part`] are bit-for-bit equal (`total_cmp`), so an unstable sort
/// gives the same order as a stable one.
fn sort_spectrum(values: &mut [Complex<f64>]) {
    values.sort_unstable_by(by_decreasing_real_part);
}

/// Checks that `M`, `C`, `K`, `H` are finite and of one square size `m + n > 0`.
fn check_matrices(matrices: &Matrices) -> Result<usize, StabilityError> {
    let n = matrices.m.nrows();
    if n == 0 {
        return Err(StabilityError::Empty);
    }
    let named = [
        ("M", &matrices.m),
        ("C", &matrices.c),
        ("K", &matrices.k),
        ("H", &matrices.h),
    ];
    for (name, matrix) in named {
        if matrix.nrows() != n || matrix.ncols() != n {
            return Err(StabilityError::DimensionMismatch {
                matrix: name,
                rows: matrix.nrows(),
                cols: matrix.ncols(),
                expected: n,
            });
        }
    }
    // One pass over all four; only where it finds an entry that is not finite does the
    // search that names the first run.
    if !all_finite(named.iter().flat_map(|(_, m)| m.as_slice().iter().copied())) {
        for (name, matrix) in named {
            check_finite(name, matrix)?;
        }
    }
    Ok(n)
}

/// The first entry, column by column, of the `rows × cols` matrix `entry(i, j)` that is not
/// finite, as an error naming `name`.
fn first_not_finite(
    name: &'static str,
    rows: usize,
    cols: usize,
    entry: impl Fn(usize, usize) -> f64,
) -> Result<(), StabilityError> {
    for col in 0..cols {
        for row in 0..rows {
            let value = entry(row, col);
            if !value.is_finite() {
                return Err(StabilityError::NotFinite {
                    matrix: name,
                    row,
                    col,
                    value,
                });
            }
        }
    }
    Ok(())
}

fn check_finite(name: &'static str, matrix: &DMatrix<f64>) -> Result<(), StabilityError> {
    // One pass over the storage; the entry at fault is then looked for in order.
    if all_finite(matrix.as_slice().iter().copied()) {
        return Ok(());
    }
    first_not_finite(name, matrix.nrows(), matrix.ncols(), |i, j| matrix[(i, j)])
}

/// The state matrix of docs/model.md §7 for `x = (q, q̇)` (1/s units on the `q̇` rows):
/// `A = [[0, I], [−M⁻¹(K + H), −M⁻¹ C]]`, or with `H` dropped when `circulatory` is
/// [`Circulatory::Neglected`].
///
/// `M` is factorised by LU with partial pivoting; it counts as singular when its smallest
/// pivot is below `n · eps` times its largest (error [`StabilityError::SingularMassMatrix`]).
pub fn state_matrix(
    matrices: &Matrices,
    circulatory: Circulatory,
) -> Result<DMatrix<f64>, StabilityError> {
    let n = check_matrices(matrices)?;
    macro_rules! copied_static {
        ($n:literal, $s:literal) => {{
            let mut lower = SMatrix::<f64, $n, $s>::zeros();
            static_rows_into::<$n, $s>(matrices, RowsOut::one(circulatory, lower.as_mut_slice()))?;
            Ok(DMatrix::from_fn($s, $s, |i, j| state_entry(&lower, i, j)))
        }};
    }
    by_static_dimension!(
        n,
        copied_static,
        dynamic_state_matrix(matrices, n, circulatory)
    )
}

/// [`state_matrix`] on the heap for any `n = m + n` (the fallback of the static sizes).
fn dynamic_state_matrix(
    matrices: &Matrices,
    n: usize,
    circulatory: Circulatory,
) -> Result<DMatrix<f64>, StabilityError> {
    let mut lower = vec![0.0; 2 * n * n];
    dynamic_rows_into(matrices, RowsOut::one(circulatory, &mut lower))?;
    Ok(dynamic_from_rows(n, &lower))
}

/// The `2n × 2n` state matrix `[[0, I], lower]` of `n` coordinates from its `q̇` rows
/// (`lower`, column-major `n × 2n`).
fn dynamic_from_rows(n: usize, lower: &[f64]) -> DMatrix<f64> {
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, 2 * n))
        .copy_from(&nalgebra::DMatrixView::from_slice(lower, n, 2 * n));
    a
}

/// The `q̇` rows of the state matrices of docs/model.md §7 for the settings of `H` of one
/// set of matrices, `M⁻¹ [−(K + H), −C]` with `H` kept and `M⁻¹ [−K, −C]` with it neglected:
/// what [`spectrum_of_rows_into`] takes the spectrum of. Both settings share `M` and `C`, so
/// filling both checks the matrices, splits them into blocks and factorises `M` once, and
/// solves for `C` once; the rows of each setting are those it has alone, to the last bit
/// (docs/model.md §7), and so are its eigenvalues. Its buffers allocate only while they
/// grow.
#[derive(Debug, Clone, Default)]
pub struct StateRows {
    /// The number `m + n` of coordinates of the matrices last filled from.
    coords: usize,
    /// The rows with `H` kept and neglected (column-major `n × 2n`), empty where not asked.
    rows: [Vec<f64>; 2],
}

impl StateRows {
    /// The rows of `matrices` for each setting of `settings` (the others left empty):
    /// the same checks and errors as [`state_matrix`].
    pub fn fill(
        &mut self,
        matrices: &Matrices,
        settings: &[Circulatory],
    ) -> Result<(), StabilityError> {
        self.coords = 0;
        for rows in &mut self.rows {
            rows.clear();
        }
        let n = check_matrices(matrices)?;
        let [kept, neglected] = &mut self.rows;
        let mut out = RowsOut {
            kept: None,
            neglected: None,
        };
        for setting in settings {
            let rows = if setting.is_kept() {
                &mut *kept
            } else {
                &mut *neglected
            };
            rows.resize(2 * n * n, 0.0);
        }
        if !kept.is_empty() {
            out.kept = Some(kept.as_mut_slice());
        }
        if !neglected.is_empty() {
            out.neglected = Some(neglected.as_mut_slice());
        }
        macro_rules! on_stack {
            ($n:literal, $s:literal) => {
                static_rows_into::<$n, $s>(matrices, out)
            };
        }
        by_static_dimension!(n, on_stack, dynamic_rows_into(matrices, out))?;
        self.coords = n;
        Ok(())
    }

    /// The number `m + n` of coordinates of the rows (0 before a [`Self::fill`] succeeds).
    pub fn coords(&self) -> usize {
        self.coords
    }

    /// The rows of `circulatory` (column-major `n × 2n`), empty where the last
    /// [`Self::fill`] did not ask for it or failed.
    fn of(&self, circulatory: Circulatory) -> &[f64] {
        &self.rows[usize::from(!circulatory.is_kept())]
    }
}

/// Where the rows of each setting of `H` go (column-major `n × 2n` for `n` coordinates);
/// `None` for a setting not asked for.
struct RowsOut<'a> {
    kept: Option<&'a mut [f64]>,
    neglected: Option<&'a mut [f64]>,
}

impl<'a> RowsOut<'a> {
    /// The rows of the one setting `circulatory` into `rows`.
    fn one(circulatory: Circulatory, rows: &'a mut [f64]) -> Self {
        if circulatory.is_kept() {
            RowsOut {
                kept: Some(rows),
                neglected: None,
            }
        } else {
            RowsOut {
                kept: None,
                neglected: Some(rows),
            }
        }
    }
}

/// [`StateRows::fill`] on the heap for any `n = m + n` (the fallback of the static sizes):
/// one LU of the whole `M` for every setting asked.
fn dynamic_rows_into(matrices: &Matrices, out: RowsOut<'_>) -> Result<(), StabilityError> {
    let n = matrices.m.nrows();
    let lu = matrices.m.clone().lu();
    let pivots = lu.u().diagonal().map(f64::abs);
    if is_singular(pivots.max(), pivots.min(), n) {
        return Err(StabilityError::SingularMassMatrix);
    }
    for (circulatory, rows) in [
        (Circulatory::Kept, out.kept),
        (Circulatory::Neglected, out.neglected),
    ] {
        let Some(rows) = rows else {
            continue;
        };
        let stiffness = if circulatory.is_kept() {
            &matrices.k + &matrices.h
        } else {
            matrices.k.clone()
        };
        let mut rhs = DMatrix::zeros(n, 2 * n);
        rhs.view_mut((0, 0), (n, n)).copy_from(&(-stiffness));
        rhs.view_mut((0, n), (n, n)).copy_from(&(-&matrices.c));
        if !lu.solve_mut(&mut rhs) {
            return Err(StabilityError::SingularMassMatrix);
        }
        rows.copy_from_slice(rhs.as_slice());
    }
    Ok(())
}

/// Entry `(i, j)` of the state matrix `[[0, I], lower]` of `N` coordinates.
fn state_entry<const N: usize, const S: usize>(
    lower: &SMatrix<f64, N, S>,
    i: usize,
    j: usize,
) -> f64 {
    if i >= N {
        lower[(i - N, j)]
    } else if j == N + i {
        1.0
    } else {
        0.0
    }
}

/// The `q̇` rows of [`StateRows`] for every setting of `out` on the stack, solved by the
/// coordinate blocks ([`coordinate_blocks`], of the couplings of every setting asked): `M`
/// is block diagonal like the other matrices, so each block's coordinates are solved by an
/// LU (partial pivoting) of its own block of `M`, and the rows are exact zeros between
/// blocks. Partial pivoting never looks outside a block (the other entries of its columns
/// are zeros), so the pivots are those of one LU of the whole `M`, and the singularity test
/// of docs/model.md §7 is made on them all together. A block that only `H` couples is, for
/// the setting without `H`, two blocks solved together: the eliminations between them
/// multiply and add exact zeros, so its rows are those of its own split, to the last bit
/// (only an exact zero between the two may carry the other sign).
/// The caller has checked `matrices` ([`check_matrices`]) and that they are `N × N`; the
/// rows of `out` are `N × S` and zero on entry.
fn static_rows_into<const N: usize, const S: usize>(
    matrices: &Matrices,
    mut out: RowsOut<'_>,
) -> Result<(), StabilityError>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    debug_assert_eq!(S, 2 * N);
    let mut labels = [0; N];
    coordinate_blocks(matrices, &out, &mut labels);
    let mut pivots = Pivots::default();
    let solved = if labels.iter().all(|&label| label == 0) {
        // One block: the fixed-size solve of the whole.
        let all: [usize; N] = std::array::from_fn(|i| i);
        solve_fixed_block::<N, S>(matrices, &all, &mut out, &mut pivots)
    } else {
        for_each_block(&labels, |block| {
            solve_block(matrices, block, &mut out, &mut pivots)
                .then_some(())
                .ok_or(())
        })
        .is_ok()
    };
    if !solved || is_singular(pivots.largest, pivots.smallest, N) {
        return Err(StabilityError::SingularMassMatrix);
    }
    Ok(())
}

/// The largest and smallest `|pivot|` of LU factorisations of blocks of `M`.
#[derive(Debug, Clone, Copy)]
struct Pivots {
    largest: f64,
    smallest: f64,
}

impl Default for Pivots {
    fn default() -> Self {
        Pivots {
            largest: 0.0,
            smallest: f64::INFINITY,
        }
    }
}

/// [`solve_fixed_block`] for a block of any size up to 16 coordinates (false beyond).
fn solve_block(
    matrices: &Matrices,
    block: &[usize],
    out: &mut RowsOut<'_>,
    pivots: &mut Pivots,
) -> bool {
    macro_rules! solve {
        ($b:literal, $t:literal) => {
            solve_fixed_block::<$b, $t>(matrices, block, out, pivots)
        };
    }
    match block.len() {
        1 => solve!(1, 2),
        size => by_static_dimension!(size, solve, false),
    }
}

/// Solves the coordinates `block` (`B` of them, ascending) of `M X = [−(K + H), −C]` and
/// `M X = [−K, −C]`, for the settings of `out` (`T = 2B` right-hand columns each), by one LU
/// with partial pivoting of their block of `M`, the columns of `−C` solved once; writes `X`
/// into the rows and columns of those coordinates of each setting's rows in `out`, and
/// records the pivots; false where the block is exactly singular.
fn solve_fixed_block<const B: usize, const T: usize>(
    matrices: &Matrices,
    block: &[usize],
    out: &mut RowsOut<'_>,
    pivots: &mut Pivots,
) -> bool
where
    Const<B>: DimMin<Const<B>, Output = Const<B>>,
{
    debug_assert_eq!((block.len(), T), (B, 2 * B));
    let n = matrices.m.nrows();
    // The first setting asked, with `−C`; the other, where both are, has its stiffness alone.
    let first = if out.kept.is_some() {
        Circulatory::Kept
    } else {
        Circulatory::Neglected
    };
    let both = out.kept.is_some() && out.neglected.is_some();
    let mut rhs = SMatrix::<f64, B, T>::zeros();
    let mut other = SMatrix::<f64, B, B>::zeros();
    for (c, &j) in block.iter().enumerate() {
        for (r, &i) in block.iter().enumerate() {
            rhs[(r, c)] = -stiffness(matrices, first, i, j);
            rhs[(r, B + c)] = -matrices.c[(i, j)];
            if both {
                other[(r, c)] = -matrices.k[(i, j)];
            }
        }
    }
    let solved = if B == 2 {
        let m = &matrices.m;
        let mass = [
            [m[(block[0], block[0])], m[(block[0], block[1])]],
            [m[(block[1], block[0])], m[(block[1], block[1])]],
        ];
        TwoByTwoLu::new(mass, pivots).is_some_and(|lu| {
            lu.solve(rhs.as_mut_slice());
            if both {
                lu.solve(other.as_mut_slice());
            }
            true
        })
    } else {
        let mass = SMatrix::<f64, B, B>::from_fn(|r, c| matrices.m[(block[r], block[c])]);
        let lu = mass.lu();
        let diagonal = lu.u().diagonal().map(f64::abs);
        pivots.largest = pivots.largest.max(diagonal.max());
        pivots.smallest = pivots.smallest.min(diagonal.min());
        lu.solve_mut(&mut rhs) && (!both || lu.solve_mut(&mut other))
    };
    if !solved {
        return false;
    }
    let (first_rows, second_rows) = if first.is_kept() {
        (out.kept.as_deref_mut(), out.neglected.as_deref_mut())
    } else {
        (out.neglected.as_deref_mut(), None)
    };
    if let Some(rows) = first_rows {
        scatter(rows, n, block, |r, c| rhs[(r, c)], |r, c| rhs[(r, B + c)]);
    }
    if let Some(rows) = second_rows {
        scatter(rows, n, block, |r, c| other[(r, c)], |r, c| rhs[(r, B + c)]);
    }
    true
}

/// Writes the solution of a block of coordinates, `stiffness_part` (`M⁻¹` times the
/// stiffness) and `damping_part` (`M⁻¹` times `−C`) at the block's `(row, column)`, into the
/// rows and columns of those coordinates of `rows` (column-major `n × 2n`).
fn scatter(
    rows: &mut [f64],
    n: usize,
    block: &[usize],
    stiffness_part: impl Fn(usize, usize) -> f64,
    damping_part: impl Fn(usize, usize) -> f64,
) {
    for (c, &j) in block.iter().enumerate() {
        for (r, &i) in block.iter().enumerate() {
            rows[i + n * j] = stiffness_part(r, c);
            rows[i + n * (n + j)] = damping_part(r, c);
        }
    }
}

/// The LU with partial pivoting of a 2×2 matrix as nalgebra's `LU` computes it, with the
/// same operations in the same order (so the same numbers to the last bit: the row of the
/// larger `|m_i0|` first, the multiplier by the reciprocal of the pivot), without its generic
/// machinery.
#[derive(Debug, Clone, Copy)]
struct TwoByTwoLu {
    /// Whether the rows are swapped.
    swap: bool,
    u00: f64,
    u01: f64,
    u11: f64,
    /// The multiplier of the first row taken from the second.
    l: f64,
}

impl TwoByTwoLu {
    /// The factors of `m` (rows), its pivots recorded; `None` where a pivot is exactly zero.
    fn new(m: [[f64; 2]; 2], pivots: &mut Pivots) -> Option<Self> {
        let [[m00, m01], [m10, m11]] = m;
        // Row `first` holds the pivot of the first column (the first of equal magnitudes).
        let swap = m10.abs() > m00.abs();
        let (u00, u01, l, m11) = if swap {
            (m10, m11, m00, m01)
        } else {
            (m00, m01, m10, m11)
        };
        if u00 == 0.0 {
            // nalgebra leaves such a column as it is; its solve then fails on the zero pivot.
            pivots.largest = pivots.largest.max(m11.abs());
            pivots.smallest = 0.0;
            return None;
        }
        let l = l * (1.0 / u00);
        let u11 = -u01 * l + m11;
        pivots.largest = pivots.largest.max(u00.abs().max(u11.abs()));
        pivots.smallest = pivots.smallest.min(u00.abs().min(u11.abs()));
        (u11 != 0.0).then_some(TwoByTwoLu {
            swap,
            u00,
            u01,
            u11,
            l,
        })
    }

    /// Solves `m X = B` in place for `B` in `rhs` (two rows, column-major), by forward and
    /// back substitution as nalgebra's solve does.
    fn solve(&self, rhs: &mut [f64]) {
        for column in rhs.chunks_exact_mut(2) {
            let (b0, b1) = if self.swap {
                (column[1], column[0])
            } else {
                (column[0], column[1])
            };
            let b1 = -b0 * self.l + b1;
            let x1 = b1 / self.u11;
            column[0] = (-x1 * self.u01 + b0) / self.u00;
            column[1] = x1;
        }
    }
}

/// `K + H` at `(i, j)`, or `K` alone when `circulatory` is [`Circulatory::Neglected`].
fn stiffness(matrices: &Matrices, circulatory: Circulatory, i: usize, j: usize) -> f64 {
    if circulatory.is_kept() {
        matrices.k[(i, j)] + matrices.h[(i, j)]
    } else {
        matrices.k[(i, j)]
    }
}

/// The blocks ([`blocks`]) of the coordinates of `matrices`: `i — j` wherever `M`, `C` or
/// the stiffness ([`stiffness`]) of a setting of `out` couples them. The state matrix of each
/// setting is block diagonal with them (coordinate and velocity of each block together): its
/// `q̇` rows are `M⁻¹` times those matrices, and `M⁻¹` is block diagonal with `M`.
fn coordinate_blocks(matrices: &Matrices, out: &RowsOut<'_>, labels: &mut [usize]) {
    let (kept, neglected) = (out.kept.is_some(), out.neglected.is_some());
    let coupled = |i: usize, j: usize| {
        let any = matrices.m[(i, j)] != 0.0
            || matrices.c[(i, j)] != 0.0
            || (kept && stiffness(matrices, Circulatory::Kept, i, j) != 0.0)
            || (neglected && matrices.k[(i, j)] != 0.0);
        if any { 1.0 } else { 0.0 }
    };
    blocks(matrices.m.nrows(), &coupled, labels);
}

/// The singularity test of docs/model.md §7 on the LU pivots of an `n × n` mass matrix: the smallest
/// `|pivot|` at most `n · eps` times the largest.
fn is_singular(largest: f64, smallest: f64, n: usize) -> bool {
    largest <= 0.0 || smallest <= (n as f64) * f64::EPSILON * largest
}

/// The eigenvalues of the state matrix of `matrices` (docs/model.md §7), sorted by decreasing real
/// part (1/s).
pub fn eigenvalues(
    matrices: &Matrices,
    circulatory: Circulatory,
) -> Result<Eigenvalues, StabilityError> {
    let mut values = Vec::with_capacity(2 * matrices.dim());
    spectrum_into(
        matrices,
        circulatory,
        &mut values,
        &mut SpectrumHistory::default(),
    )?;
    Ok(Eigenvalues { values })
}

/// The sorted eigenvalues (1/s) of the state matrix of `matrices` (docs/model.md §7) written into
/// `values` (cleared first), the same numbers as [`eigenvalues`] and as [`eigenvalues_of`] of
/// [`state_matrix`]. For `m + n ≤ 16` (state dimension up to 32, [`STATIC_DIMENSIONS`])
/// everything is on the stack, block by block (the coordinates that `M`, `C`, `K + H`
/// couple): each block's rows of `M⁻¹ [−(K + H), −C]` from its own block of `M`, and the
/// spectrum of each block's coordinates and velocities, so a set of both parities costs two
/// half-size solves and spectra, and once `values` holds `2(m + n)` entries nothing is
/// allocated.
///
/// `history` holds the spectra of the blocks of the previous call (its state matrix at a
/// nearby wind, along a sweep) and receives this call's: a block of two, three, four or eight
/// coordinates whose block of the previous call had the same place and size starts from those
/// eigenvalues, by an iteration on the roots of its characteristic polynomial, and keeps them only
/// where inclusion disks certify them (docs/model.md §7); any other block, or an uncertified
/// one, takes the QR iteration, its first sweep towards each eigenvalue shifted by an
/// estimate where the block had the same place and size. Estimates from anywhere give the
/// same spectrum to rounding; close ones only make it cheaper.
pub fn spectrum_into(
    matrices: &Matrices,
    circulatory: Circulatory,
    values: &mut Vec<Complex<f64>>,
    history: &mut SpectrumHistory,
) -> Result<(), StabilityError> {
    let n = check_matrices(matrices)?;
    history.begin();
    macro_rules! on_stack {
        ($n:literal, $s:literal) => {{
            let mut lower = SMatrix::<f64, $n, $s>::zeros();
            static_rows_into::<$n, $s>(matrices, RowsOut::one(circulatory, lower.as_mut_slice()))?;
            static_spectrum_into::<$n, $s>(&lower, values, history)
        }};
    }
    by_static_dimension!(n, on_stack, {
        let a = dynamic_state_matrix(matrices, n, circulatory)?;
        dynamic_spectrum_into(&a, values, history)
    })?;
    finish_spectrum(values, history)
}

/// [`spectrum_into`] for the setting `circulatory` of the rows `rows` last filled
/// ([`StateRows::fill`]; [`StabilityError::Empty`] where they do not hold that setting):
/// the same numbers, without checking, splitting and factorising the matrices again.
pub fn spectrum_of_rows_into(
    rows: &StateRows,
    circulatory: Circulatory,
    values: &mut Vec<Complex<f64>>,
    history: &mut SpectrumHistory,
) -> Result<(), StabilityError> {
    let (n, lower) = (rows.coords, rows.of(circulatory));
    if n == 0 || lower.len() != 2 * n * n {
        return Err(StabilityError::Empty);
    }
    history.begin();
    macro_rules! on_stack {
        ($n:literal, $s:literal) => {
            static_spectrum_into::<$n, $s>(
                &SMatrix::<f64, $n, $s>::from_column_slice(lower),
                values,
                history,
            )
        };
    }
    by_static_dimension!(n, on_stack, {
        let a = dynamic_from_rows(n, lower);
        dynamic_spectrum_into(&a, values, history)
    })?;
    finish_spectrum(values, history)
}

/// The unsorted spectrum of [`spectrum_into`] of the state matrix `a` on the heap (the
/// fallback of the static sizes).
fn dynamic_spectrum_into(
    a: &DMatrix<f64>,
    values: &mut Vec<Complex<f64>>,
    history: &mut SpectrumHistory,
) -> Result<(), StabilityError> {
    check_finite("A", a)?;
    values.clear();
    append_eigenvalues(a.nrows(), |i, j| a[(i, j)], values, Some(history))
}

/// The end of [`spectrum_into`]: the unsorted `values` checked, kept in `history`, sorted.
fn finish_spectrum(
    values: &mut [Complex<f64>],
    history: &mut SpectrumHistory,
) -> Result<(), StabilityError> {
    check_spectrum(values)?;
    history.finish();
    history.sort(values);
    Ok(())
}

/// The unsorted spectrum of [`spectrum_into`] for `N` coordinates (state dimension `S = 2N`)
/// from the `q̇` rows `lower` of its state matrix, on the stack. Kept out of line: each size
/// has its own (large) stack frame, so that a call of one size touches only the memory its
/// own matrices need.
///
/// The diagonal blocks of `A = [[0, I], [P, Q]]` are found on its coordinates alone: each
/// coordinate `i` is joined to its velocity `N + i` by the identity, so contracting those
/// pairs leaves the graph `i — j` wherever `P` or `Q` couples them, and each block of that
/// graph, its coordinates then its velocities, is a block of [`blocks`] on all of `A`, in the
/// same order and with the same members.
#[inline(never)]
fn static_spectrum_into<const N: usize, const S: usize>(
    lower: &SMatrix<f64, N, S>,
    values: &mut Vec<Complex<f64>>,
    history: &mut SpectrumHistory,
) -> Result<(), StabilityError> {
    if !all_finite(lower.as_slice().iter().copied()) {
        first_not_finite("A", S, S, |i, j| state_entry(lower, i, j))?;
    }
    values.clear();
    let mut labels = [0; N];
    let coupled = |i: usize, j: usize| {
        let any = lower[(i, j)] != 0.0 || lower[(i, N + j)] != 0.0;
        if any { 1.0 } else { 0.0 }
    };
    blocks(N, &coupled, &mut labels);
    let entry = |i: usize, j: usize| state_entry(lower, i, j);
    // The spectrum of the block of `A` at the indices `state` (coordinates, then velocities).
    let mut block_spectrum = |state: &[usize]| {
        let first = values.len();
        let found =
            block_eigenvalues_into(state, &entry, BlockForm::State, values, Some(&*history))?;
        history.record(state[0], &values[first..], found);
        Ok(())
    };
    if labels.iter().all(|&label| label == 0) {
        // One block: all of `A`, in its own order.
        return block_spectrum(&std::array::from_fn::<usize, S, _>(|i| i));
    }
    for_each_block(&labels, |block| {
        with_indices(2 * block.len(), |state| {
            for (k, &i) in block.iter().enumerate() {
                state[k] = i;
                state[block.len() + k] = N + i;
            }
            block_spectrum(state)
        })
    })
}

/// The eigenvalues of the diagonal blocks of the last state matrix whose spectrum
/// [`spectrum_into`] computed, block by block in the order they were solved, and how each
/// moved over the spectra before: the estimates for the next call's blocks, extrapolated by
/// Newton's backward differences (the polynomial through the last five spectra, or fewer
/// while the block has been followed for fewer; along a sweep's even grid that leaves an
/// error of the fifth order in the step). Empty at first (every block then takes the QR
/// iteration); it allocates only while its buffers grow to the size of a spectrum.
#[derive(Debug, Clone, Default)]
pub struct SpectrumHistory {
    /// The last spectrum's blocks, in order: the first index of each (in the matrix it was
    /// split from) and its size.
    blocks: Vec<(usize, usize)>,
    /// Their eigenvalues, block after block.
    values: Vec<Complex<f64>>,
    /// The backward differences of each eigenvalue over the spectra before, as long as its
    /// block was polished from them (member by member, in the same places).
    differences: Vec<Differences>,
    /// The same for the spectrum being computed.
    next_blocks: Vec<(usize, usize)>,
    next_values: Vec<Complex<f64>>,
    next_differences: Vec<Differences>,
    /// Where in `values` the block at the place of the next one to be recorded starts.
    read: usize,
    /// How many blocks of the spectrum being computed, and of the last one, came from
    /// their estimates (polished), and how many the QR iteration put in their places
    /// (followed).
    next_polished: usize,
    polished: usize,
    next_followed: usize,
    followed: usize,
    /// The permutation that sorted the last spectrum (its `k`-th value was the unsorted
    /// `order[k]`), and room for the values it puts in order ([`Self::sort`]).
    order: Vec<usize>,
    sorted: Vec<Complex<f64>>,
}

/// The backward differences of one eigenvalue over the spectra before.
type Differences = BackwardDifferences<Complex<f64>>;

impl SpectrumHistory {
    /// Starts recording a spectrum.
    fn begin(&mut self) {
        self.next_blocks.clear();
        self.next_values.clear();
        self.next_differences.clear();
        self.read = 0;
        self.next_polished = 0;
        self.next_followed = 0;
    }

    /// How many blocks the last spectrum was split into.
    pub fn blocks(&self) -> usize {
        self.blocks.len()
    }

    /// How many blocks of the last spectrum were polished from their estimates (certified
    /// roots of their characteristic polynomial) rather than computed by the QR iteration.
    pub fn polished_blocks(&self) -> usize {
        self.polished
    }

    /// How many blocks of the last spectrum the QR iteration, shifted by their estimates,
    /// put in the places of those estimates, so that their differences go on.
    pub fn followed_blocks(&self) -> usize {
        self.followed
    }

    /// Where the last spectrum's block at the place of the next one to be recorded lies in
    /// `values` and `differences`, if it began at `first` with `size` members too.
    fn last_block(&self, first: usize, size: usize) -> Option<std::ops::Range<usize>> {
        let &(old_first, old_size) = self.blocks.get(self.next_blocks.len())?;
        let range = self.read..self.read + size;
        ((old_first, old_size) == (first, size) && range.end <= self.values.len()).then_some(range)
    }

    /// The estimates of the eigenvalues of the next block of `N`, which begins at `first`:
    /// the last spectrum's, each extrapolated by its differences.
    fn estimates<const N: usize>(&self, first: usize) -> Option<[Complex<f64>; N]> {
        let range = self.last_block(first, N)?;
        let (values, differences) = (&self.values[range.clone()], &self.differences[range]);
        Some(std::array::from_fn(|i| {
            differences[i].extrapolate(values[i])
        }))
    }

    /// Records the eigenvalues of the next block, which began at `first` and were `found`
    /// from its estimates or not: their differences follow from the last spectrum's members in
    /// the same places, where those were its estimates' sources (polished or followed) and
    /// each is on the same side of the real axis (a complex pair's members stay in order),
    /// else they start afresh.
    fn record(&mut self, first: usize, block_values: &[Complex<f64>], found: Found) {
        let size = block_values.len();
        let last = self
            .last_block(first, size)
            .map(|range| (&self.values[range.clone()], &self.differences[range]));
        match last {
            Some((last, differences))
                if found != Found::Afresh
                    && last
                        .iter()
                        .zip(block_values)
                        .all(|(a, b)| (a.im == 0.0 && b.im == 0.0) || a.im * b.im > 0.0) =>
            {
                self.next_differences.extend(
                    block_values
                        .iter()
                        .zip(last)
                        .zip(differences)
                        .map(|((&b, &a), d)| d.after(a, b)),
                );
            }
            _ => self
                .next_differences
                .extend(std::iter::repeat_n(Differences::default(), size)),
        }
        self.next_polished += usize::from(found == Found::Polished);
        self.next_followed += usize::from(found == Found::Followed);
        if let Some(&(_, old_size)) = self.blocks.get(self.next_blocks.len()) {
            self.read += old_size;
        }
        self.next_blocks.push((first, size));
        self.next_values.extend_from_slice(block_values);
    }

    /// Keeps the spectrum recorded since [`Self::begin`] as the estimates of the next.
    fn finish(&mut self) {
        std::mem::swap(&mut self.blocks, &mut self.next_blocks);
        std::mem::swap(&mut self.values, &mut self.next_values);
        std::mem::swap(&mut self.differences, &mut self.next_differences);
        self.polished = self.next_polished;
        self.followed = self.next_followed;
    }

    /// Sorts the spectrum `values` just recorded ([`sort_spectrum`]'s order and result). The
    /// unsorted values come in the places of the last spectrum's, and along a sweep they
    /// keep their order from wind to wind: the last spectrum's permutation is tried first,
    /// and only where it does not sort them are they sorted afresh.
    fn sort(&mut self, values: &mut [Complex<f64>]) {
        let in_order = |sorted: &[Complex<f64>]| {
            sorted.is_sorted_by(|a, b| by_decreasing_real_part(a, b).is_le())
        };
        let permuted = |order: &[usize], sorted: &mut Vec<Complex<f64>>| {
            sorted.clear();
            sorted.extend(order.iter().map(|&i| values[i]));
        };
        let kept = self.order.len() == values.len() && {
            permuted(&self.order, &mut self.sorted);
            in_order(&self.sorted)
        };
        if !kept {
            self.order.clear();
            self.order.extend(0..values.len());
            self.order
                .sort_unstable_by(|&i, &j| by_decreasing_real_part(&values[i], &values[j]));
            permuted(&self.order, &mut self.sorted);
        }
        values.copy_from_slice(&self.sorted);
    }

    /// [`Self::finish`], the spectrum kept as the estimates of the next as it is (no
    /// differences: the next matrix need not be one step on along an even grid).
    fn finish_held(&mut self) {
        self.finish();
        self.differences.fill(Differences::default());
    }
}

/// The numbers `m + n` of generalised coordinates whose state matrix and spectrum have a
/// fixed-size, stack-only path ([`spectrum_into`], [`state_matrix`], [`eigenvalues_of`]);
/// other sizes take nalgebra's dynamic matrices.
pub const STATIC_DIMENSIONS: std::ops::RangeInclusive<usize> = 2..=16;

/// The eigenvalues (1/s) of a real square matrix `a` (e.g. the state matrix of docs/model.md §7 from
/// [`state_matrix`]), sorted by decreasing real part: those of the diagonal blocks that `a`
/// splits into, by [`eigenvalues_into`].
pub fn eigenvalues_of(a: &DMatrix<f64>) -> Result<Eigenvalues, StabilityError> {
    spectrum_of_matrix(a, None)
}

/// [`eigenvalues_of`] `a`, each block polished from the eigenvalues `held` keeps of the
/// matrix before (where that matrix had the same block and is close by: the iterates of a
/// refinement), else by the QR iteration; `held` then keeps `a`'s. The estimates are those
/// eigenvalues themselves, never extrapolated, since the matrices need not lie on an even
/// grid. Polished blocks are certified to the accuracy of the QR iteration (docs/model.md §7),
/// so the spectrum is the same, to that accuracy, whatever came before.
pub(crate) fn eigenvalues_held(
    a: &DMatrix<f64>,
    held: &mut SpectrumHistory,
) -> Result<Eigenvalues, StabilityError> {
    spectrum_of_matrix(a, Some(held))
}

/// The sorted spectrum of the square matrix `a`: [`eigenvalues_of`] without `held`,
/// [`eigenvalues_held`] with it.
fn spectrum_of_matrix(
    a: &DMatrix<f64>,
    mut held: Option<&mut SpectrumHistory>,
) -> Result<Eigenvalues, StabilityError> {
    check_finite("A", a)?;
    if a.nrows() != a.ncols() {
        return Err(StabilityError::DimensionMismatch {
            matrix: "A",
            rows: a.nrows(),
            cols: a.ncols(),
            expected: a.nrows(),
        });
    }
    let mut values = Vec::with_capacity(a.nrows());
    if let Some(held) = held.as_deref_mut() {
        held.begin();
    }
    append_eigenvalues(
        a.nrows(),
        |i, j| a[(i, j)],
        &mut values,
        held.as_deref_mut(),
    )?;
    check_spectrum(&values)?;
    if let Some(held) = held {
        held.finish_held();
    }
    Ok(Eigenvalues::from_unsorted(values))
}

/// Largest block whose spectrum [`eigenvalues_into`] computes on the stack by the QR
/// iteration (the state matrices of up to 8 + 8 coordinates); larger ones go to nalgebra.
pub const STACK_DIMENSION: usize = 32;

/// Scratch of `len` indices for `body`, on the stack up to [`STACK_DIMENSION`].
fn with_indices<R>(len: usize, body: impl FnOnce(&mut [usize]) -> R) -> R {
    if len <= STACK_DIMENSION {
        body(&mut [0; STACK_DIMENSION][..len])
    } else {
        body(&mut vec![0; len])
    }
}

/// A `match` of a block size over `1..=STACK_DIMENSION` that evaluates `$body!(N)` with a
/// literal size, else `$fallback`: the dispatch to the fixed-size QR iteration.
macro_rules! by_block_size {
    ($size:expr, $body:ident, $fallback:expr, [$($n:literal)*]) => {
        match $size {
            $($n => $body!($n),)*
            _ => $fallback,
        }
    };
    ($size:expr, $body:ident, $fallback:expr) => {
        by_block_size!($size, $body, $fallback, [
            1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32
        ])
    };
}

/// [`by_block_size!`] over the even sizes `2..=STACK_DIMENSION`, those of a state matrix's
/// blocks (each coordinate with its velocity); other sizes take `$fallback`.
macro_rules! by_state_block_size {
    ($size:expr, $body:ident, $fallback:expr) => {
        by_block_size!($size, $body, $fallback, [2 4 6 8 10 12 14 16 18 20 22 24 26 28 30 32])
    };
}

/// The blocks of the real `n × n` matrix `entry(i, j)`: `labels[i]` (for `i < n`) is the
/// smallest index of the block of `i`, the connected component of `i` in the graph with an
/// edge `i — j` wherever `entry(i, j)` or `entry(j, i)` is not zero. In the basis ordered by
/// blocks the matrix is block diagonal (its other entries are exact zeros), so its
/// eigenvalues are those of the blocks. The Galerkin matrices never couple trial functions of
/// different parity about midspan (docs/model.md §6), so a set with both parities splits into
/// at least two blocks.
fn blocks(n: usize, entry: &impl Fn(usize, usize) -> f64, labels: &mut [usize]) {
    for (i, label) in labels.iter_mut().enumerate().take(n) {
        *label = i;
    }
    // Union by smallest root; with n ≤ a few dozen a plain scan is as fast as anything.
    let root = |labels: &[usize], mut i: usize| {
        while labels[i] != i {
            i = labels[i];
        }
        i
    };
    for i in 0..n {
        for j in i + 1..n {
            if entry(i, j) != 0.0 || entry(j, i) != 0.0 {
                let (a, b) = (root(labels, i), root(labels, j));
                if a != b {
                    let (low, high) = (a.min(b), a.max(b));
                    labels[high] = low;
                }
            }
        }
    }
    for i in 0..n {
        labels[i] = root(labels, i);
    }
}

/// The unsorted eigenvalues (1/s) of the real `n × n` matrix `entry(i, j)` into `values`
/// (cleared first): the matrix is split into its diagonal blocks and the
/// eigenvalues of each are computed by balancing, Hessenberg reduction and the double-shift
/// QR iteration ([`super::hqr`]) on the stack.
pub fn eigenvalues_into(
    n: usize,
    entry: impl Fn(usize, usize) -> f64,
    values: &mut Vec<Complex<f64>>,
) -> Result<(), StabilityError> {
    values.clear();
    append_eigenvalues(n, entry, values, None)
}

/// [`eigenvalues_into`] without clearing `values` first: the eigenvalues are appended, each
/// block's from its estimates in `history` where it can ([`spectrum_into`]), and recorded
/// there.
fn append_eigenvalues(
    n: usize,
    entry: impl Fn(usize, usize) -> f64,
    values: &mut Vec<Complex<f64>>,
    mut history: Option<&mut SpectrumHistory>,
) -> Result<(), StabilityError> {
    with_indices(n, |labels| {
        blocks(n, &entry, labels);
        for_each_block(labels, |block| {
            let first = values.len();
            let found = block_eigenvalues_into(
                block,
                &entry,
                BlockForm::Unknown,
                values,
                history.as_deref(),
            )?;
            if let Some(history) = history.as_deref_mut() {
                history.record(block[0], &values[first..], found);
            }
            Ok(())
        })
    })
}

/// Calls `body` with the members of each block of `labels` (as [`blocks`] writes them), in
/// increasing order, the blocks in the order of their smallest members; stops at its first
/// error.
fn for_each_block<E>(
    labels: &[usize],
    mut body: impl FnMut(&[usize]) -> Result<(), E>,
) -> Result<(), E> {
    with_indices(labels.len(), |block| {
        for start in 0..labels.len() {
            if labels[start] != start {
                continue;
            }
            let mut size = 0;
            for (i, &label) in labels.iter().enumerate() {
                if label == start {
                    block[size] = i;
                    size += 1;
                }
            }
            body(&block[..size])?;
        }
        Ok(())
    })
}

/// How the eigenvalues of a block were found, which decides what the history keeps of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Found {
    /// Polished from their estimates: certified roots of the block's characteristic
    /// polynomial, member by member in the places of the estimates.
    Polished,
    /// By the QR iteration shifted by the estimates, then put in the places of the
    /// estimates each is nearest ([`follow_estimates`]).
    Followed,
    /// Without estimates, or not matched to them.
    Afresh,
}

/// What the caller of [`block_eigenvalues_into`] knows of a block's form.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BlockForm {
    /// A block of a state matrix `[[0, I], [P, Q]]`, its coordinates then their velocities
    /// (as [`static_spectrum_into`] splits one): `[[0, I], [P_b, Q_b]]` itself.
    State,
    /// Anything: a state block only where its first half of rows is found to be `[0, I]`.
    Unknown,
}

/// `(P_b, Q_b)` of the state block `[[0, I], [P_b, Q_b]]` of `C` coordinates whose indices
/// in the matrix `entry` are `block` (its coordinates, then their velocities): its last `C`
/// rows.
fn lower_rows<const C: usize>(
    block: &[usize],
    entry: &impl Fn(usize, usize) -> f64,
) -> ([[f64; C]; C], [[f64; C]; C]) {
    let row =
        |j: usize, offset: usize| std::array::from_fn(|k| entry(block[C + j], block[offset + k]));
    (
        std::array::from_fn(|j| row(j, 0)),
        std::array::from_fn(|j| row(j, C)),
    )
}

/// The eigenvalues of the block `entry(block[r], block[c])` (of the `form` given) appended
/// to `values`: for a state block of two, three, four or eight coordinates with estimates in
/// `history`, from them where the roots are certified ([`super::polish`]; the sizes of the
/// verification's trial sets); else by the fixed-size QR iteration up to
/// [`STACK_DIMENSION`] (its first sweep towards each eigenvalue shifted by an estimate, where
/// there are estimates), by nalgebra's real Schur decomposition beyond it or should the
/// iteration not converge.
fn block_eigenvalues_into(
    block: &[usize],
    entry: &impl Fn(usize, usize) -> f64,
    form: BlockForm,
    values: &mut Vec<Complex<f64>>,
    history: Option<&SpectrumHistory>,
) -> Result<Found, StabilityError> {
    let size = block.len();
    let first = values.len();
    macro_rules! polished {
        ($c:literal, $s:literal) => {
            size == $s
                && history
                    .and_then(|h| h.estimates::<$s>(block[0]))
                    .is_some_and(|estimates| match form {
                        BlockForm::State => {
                            let (p, q) = lower_rows::<$c>(block, entry);
                            super::polish::eigenvalues_of_parts::<$c, $s>(
                                &p, &q, &estimates, values,
                            )
                        }
                        BlockForm::Unknown => super::polish::eigenvalues_from::<$c, $s>(
                            &gathered::<$s>(block, entry),
                            &estimates,
                            values,
                        ),
                    })
        };
    }
    if polished!(2, 4) || polished!(3, 6) || polished!(4, 8) || polished!(8, 16) {
        return Ok(Found::Polished);
    }
    macro_rules! fixed {
        ($n:literal) => {
            fixed_size_eigenvalues::<$n>(
                block,
                entry,
                history.and_then(|h| h.estimates::<$n>(block[0])),
                values,
            )
        };
    }
    if let Some(found) = by_block_size!(size, fixed, None) {
        return Ok(found);
    }
    values.truncate(first);
    let matrix = DMatrix::from_fn(size, size, |r, c| entry(block[r], block[c]));
    schur_eigenvalues(&matrix, values).map(|()| Found::Afresh)
}

/// The eigenvalues of the `N × N` block `entry(block[r], block[c])` by the fixed-size QR
/// iteration appended to `values`, shifted by `estimates` where there are some
/// ([`super::hqr::eigenvalues_near`]) and then in their places where they match them
/// ([`follow_estimates`]); `None` where it does not converge. Out of line, so that each size
/// has a stack frame of its own size.
#[inline(never)]
fn fixed_size_eigenvalues<const N: usize>(
    block: &[usize],
    entry: &impl Fn(usize, usize) -> f64,
    estimates: Option<[Complex<f64>; N]>,
    values: &mut Vec<Complex<f64>>,
) -> Option<Found> {
    let mut a = gathered::<N>(block, entry);
    let first = values.len();
    let Some(estimates) = estimates else {
        super::hqr::eigenvalues(&mut a, values).ok()?;
        return Some(Found::Afresh);
    };
    super::hqr::eigenvalues_near(&mut a, &estimates, values).ok()?;
    Some(if follow_estimates(&mut values[first..], &estimates) {
        Found::Followed
    } else {
        Found::Afresh
    })
}

/// Puts the `N` eigenvalues `values` of a block in the places of their `estimates` (`N` of
/// them): the eigenvalue nearest each estimate in its place, where each is nearer its
/// estimate than half the distance from that estimate to any other, so that no two
/// estimates could claim it; true then, else `values` stay as they are.
fn follow_estimates<const N: usize>(
    values: &mut [Complex<f64>],
    estimates: &[Complex<f64>; N],
) -> bool {
    if values.len() != N {
        return false;
    }
    let mut source = [0; N];
    let mut taken = [false; N];
    for (i, estimate) in estimates.iter().enumerate() {
        // Each distance once (the first of equal ones wins, as `min_by` keeps it).
        let Some((nearest, distance)) = (0..N)
            .filter(|&j| !taken[j])
            .map(|j| (j, (values[j] - estimate).norm_sqr()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
        else {
            return false;
        };
        let separation = (0..N)
            .filter(|&k| k != i)
            .map(|k| (estimates[k] - estimate).norm_sqr())
            .fold(f64::INFINITY, f64::min);
        // `|d| < |sep| / 2`, in squares; fails for NaN.
        let unambiguous = 4.0 * distance < separation;
        if !unambiguous {
            return false;
        }
        taken[nearest] = true;
        source[i] = nearest;
    }
    let found: [Complex<f64>; N] = std::array::from_fn(|j| values[j]);
    for (value, &j) in values.iter_mut().zip(&source) {
        *value = found[j];
    }
    true
}

/// The `N × N` block `entry(block[r], block[c])` (`block.len() == N`) as an array of rows.
fn gathered<const N: usize>(
    block: &[usize],
    entry: &impl Fn(usize, usize) -> f64,
) -> [[f64; N]; N] {
    let mut a = [[0.0; N]; N];
    for (row, &i) in a.iter_mut().zip(block) {
        for (x, &j) in row.iter_mut().zip(block) {
            *x = entry(i, j);
        }
    }
    a
}

/// How far two spectra (1/s) are apart: the largest distance from a member of `ours` to the
/// nearest member of `theirs` not yet matched, each matched once (greedy, in the order of
/// `ours`); infinite where their lengths differ. For comparing eigenvalue solvers.
pub fn spectrum_distance(ours: &[Complex<f64>], theirs: &[Complex<f64>]) -> f64 {
    if ours.len() != theirs.len() {
        return f64::INFINITY;
    }
    let mut used = vec![false; theirs.len()];
    let mut worst: f64 = 0.0;
    for a in ours {
        let nearest = theirs
            .iter()
            .enumerate()
            .filter(|(k, _)| !used[*k])
            .map(|(k, b)| (k, (a - b).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1));
        if let Some((k, d)) = nearest {
            used[k] = true;
            worst = worst.max(d);
        }
    }
    worst
}

/// The error of a Schur decomposition that did not converge or gave a non-finite eigenvalue.
fn schur_failed() -> StabilityError {
    StabilityError::NoConvergence {
        what: "Schur decomposition of the state matrix",
    }
}

/// Most QR sweeps of the Schur decomposition of an `n × n` matrix.
fn schur_iterations(n: usize) -> usize {
    1000 * n.max(1)
}

/// Refuses a spectrum with a NaN or infinite eigenvalue.
fn check_spectrum(values: &[Complex<f64>]) -> Result<(), StabilityError> {
    if !all_finite(values.iter().flat_map(|l| [l.re, l.im])) {
        return Err(schur_failed());
    }
    Ok(())
}

/// The unsorted eigenvalues of `a` (1/s) appended to `values`, by nalgebra's real Schur
/// decomposition (the fallback of [`eigenvalues_into`]; it allocates).
fn schur_eigenvalues(
    a: &DMatrix<f64>,
    values: &mut Vec<Complex<f64>>,
) -> Result<(), StabilityError> {
    let n = a.nrows();
    let t = Schur::try_new(a.clone(), f64::EPSILON, schur_iterations(n))
        .ok_or_else(schur_failed)?
        .unpack()
        .1;
    quasi_triangular_eigenvalues(n, |i, j| t[(i, j)], values);
    Ok(())
}

/// Eigenvalues of a real quasi-upper-triangular `n × n` matrix `t(i, j)` (1×1 and 2×2
/// diagonal blocks), appended to `out`.
fn quasi_triangular_eigenvalues(
    n: usize,
    t: impl Fn(usize, usize) -> f64,
    out: &mut Vec<Complex<f64>>,
) {
    let mut i = 0;
    while i < n {
        if i + 1 < n && t(i + 1, i) != 0.0 {
            let (l1, l2) = block_eigenvalues(t(i, i), t(i, i + 1), t(i + 1, i), t(i + 1, i + 1));
            out.push(l1);
            out.push(l2);
            i += 2;
        } else {
            out.push(Complex::new(t(i, i), 0.0));
            i += 1;
        }
    }
}

/// Eigenvalues of the 2×2 block `[[a, b], [c, d]]`: `(a + d)/2 ± sqrt(((a − d)/2)² + b c)`.
fn block_eigenvalues(a: f64, b: f64, c: f64, d: f64) -> (Complex<f64>, Complex<f64>) {
    let mean = 0.5 * (a + d);
    let half_diff = 0.5 * (a - d);
    let discriminant = half_diff * half_diff + b * c;
    if discriminant < 0.0 {
        let im = (-discriminant).sqrt();
        (Complex::new(mean, im), Complex::new(mean, -im))
    } else {
        // Real pair: the larger-magnitude root first, the other from the product, to avoid
        // cancellation.
        let root = discriminant.sqrt();
        let big = mean + root.copysign(mean);
        let determinant = a * d - b * c;
        let small = if big != 0.0 { determinant / big } else { 0.0 };
        (Complex::new(big, 0.0), Complex::new(small, 0.0))
    }
}

/// An eigenvalue with its right and left eigenvectors (docs/model.md §7): `A x = lambda x`,
/// `y^H A = lambda y^H`, both of unit 2-norm.
#[derive(Debug, Clone, PartialEq)]
pub struct Eigenpair {
    /// The eigenvalue (1/s), polished by the two-sided Rayleigh quotient `y^H A x / y^H x`.
    pub value: Complex<f64>,
    /// Right eigenvector `x` (state components `(q, q̇)`).
    pub right: DVector<Complex<f64>>,
    /// Left eigenvector `y`.
    pub left: DVector<Complex<f64>>,
}

impl Eigenpair {
    /// The critical mode of docs/model.md §7: the first `dofs` (`= m + n`) components of the right
    /// eigenvector, scaled so that the component of largest modulus is `1 + 0i`.
    pub fn mode(&self, dofs: usize) -> Vec<Complex<f64>> {
        let q: Vec<Complex<f64>> = self.right.iter().take(dofs).copied().collect();
        let pivot = q
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(Complex::new(1.0, 0.0));
        if pivot.norm() == 0.0 {
            return q;
        }
        q.into_iter().map(|c| c / pivot).collect()
    }
}

/// Most inverse-iteration steps per eigenvector.
const INVERSE_ITERATIONS: usize = 8;

/// Right and left eigenvectors of `a` for the eigenvalue nearest `estimate` (1/s), by inverse
/// iteration with the complex shifted matrix `A − mu I` (nalgebra's complex LU), `mu` the
/// estimate nudged by `1e-12 ‖A‖` so that the factorisation is not exactly singular.
/// The eigenvalue is then polished by the two-sided Rayleigh quotient.
///
/// Where `a` splits into diagonal blocks (as for [`eigenvalues_of`]: e.g. the two parities of a
/// trial set), the iteration runs on the block whose first step grows most, i.e. the block
/// that the iteration on the whole matrix converges to, and the eigenvectors are zero outside
/// it (the whole matrix's iteration leaves there only components that shrink by `1e-12 ‖A‖` a
/// step). Blocks of an even number of rows up to 32 (a state matrix's: coordinates with their
/// velocities) are iterated on the stack.
pub fn eigenpair(a: &DMatrix<f64>, estimate: Complex<f64>) -> Result<Eigenpair, StabilityError> {
    check_finite("A", a)?;
    let n = a.nrows();
    if a.ncols() != n {
        return Err(StabilityError::DimensionMismatch {
            matrix: "A",
            rows: n,
            cols: a.ncols(),
            expected: n,
        });
    }
    let scale = a.norm().max(f64::MIN_POSITIVE);
    let start = DVector::from_fn(n, |i, _| Complex::new(1.0, 0.5 / (i as f64 + 1.0)));
    let shift = Shift {
        estimate,
        nudge: Complex::new(1e-12 * scale, 1e-12 * scale),
        scale,
        start_norm: start.norm(),
    };
    let mut labels = vec![0; n];
    blocks(n, &|i, j| a[(i, j)], &mut labels);
    let mut nearest: Option<(Vec<usize>, f64)> = None;
    if labels.iter().any(|&label| label != 0) {
        for_each_block(&labels, |block| {
            macro_rules! growth {
                ($b:literal) => {
                    first_step_growth(a, block, Const::<$b>, &shift)
                };
            }
            let growth = by_state_block_size!(block.len(), growth, {
                first_step_growth(a, block, nalgebra::Dyn(block.len()), &shift)
            })?;
            if nearest
                .as_ref()
                .is_none_or(|(_, largest)| growth > *largest)
            {
                nearest = Some((block.to_vec(), growth));
            }
            Ok(())
        })?;
    }
    let block = nearest.map_or_else(|| (0..n).collect(), |(block, _)| block);
    macro_rules! pair {
        ($b:literal) => {
            block_eigenpair(a, &block, Const::<$b>, &shift)
        };
    }
    by_state_block_size!(block.len(), pair, {
        block_eigenpair(a, &block, nalgebra::Dyn(block.len()), &shift)
    })
}

/// The shift of [`eigenpair`]'s inverse iteration: `estimate + nudge` for the right
/// eigenvector, `conj(estimate) + nudge` for the left; `scale` is `‖A‖` (Frobenius);
/// `start_norm` the norm of the whole matrix's starting vector ([`starting_vector`]).
struct Shift {
    estimate: Complex<f64>,
    nudge: Complex<f64>,
    scale: f64,
    start_norm: f64,
}

/// A complex square matrix of dimension `D` (a literal size on the stack, or [`nalgebra::Dyn`]).
type BlockMatrix<D> = OMatrix<Complex<f64>, D, D>;
type BlockVector<D> = OVector<Complex<f64>, D>;

/// The entries of `a` at the rows and columns `block` (of dimension `dim`), as complex numbers.
fn block_matrix<D: Dim>(a: &DMatrix<f64>, block: &[usize], dim: D) -> BlockMatrix<D>
where
    DefaultAllocator: Allocator<D, D>,
{
    BlockMatrix::from_fn_generic(dim, dim, |k, l| Complex::new(a[(block[k], block[l])], 0.0))
}

/// The vector inverse iteration starts from, at the indices `block` of the whole matrix's:
/// `(1 + 0.5 i / (i + 1)) / norm` at index `i` (`norm` that of the whole vector, so that a
/// matrix of one block starts from a unit vector), not orthogonal to any eigenvector in
/// practice.
fn starting_vector<D: Dim>(block: &[usize], dim: D, norm: f64) -> BlockVector<D>
where
    DefaultAllocator: Allocator<D>,
{
    BlockVector::from_fn_generic(dim, nalgebra::U1, |k, _| {
        Complex::new(1.0, 0.5 / (block[k] as f64 + 1.0)) / Complex::new(norm, 0.0)
    })
}

/// The LU factorisation of `A − mu I` for inverse iteration.
struct ShiftedLu<D: DimMin<D, Output = D>>(LU<Complex<f64>, D, D>)
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>;

impl<D: DimMin<D, Output = D>> ShiftedLu<D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    fn new(a: &BlockMatrix<D>, mu: Complex<f64>) -> Self {
        let mut shifted = a.clone();
        for i in 0..shifted.nrows() {
            shifted[(i, i)] -= mu;
        }
        ShiftedLu(shifted.lu())
    }

    /// `(A − mu I)⁻¹ x`, unnormalised (an error where it is not finite and non-zero).
    fn step(&self, x: &BlockVector<D>) -> Result<BlockVector<D>, StabilityError> {
        let mut next = x.clone();
        let norm = if self.0.solve_mut(&mut next) {
            next.norm()
        } else {
            f64::NAN
        };
        if !norm.is_finite() || norm == 0.0 {
            return Err(StabilityError::NoConvergence {
                what: "inverse iteration for an eigenvector",
            });
        }
        Ok(next)
    }
}

/// `‖(A_b − mu I)⁻¹ x_b‖` for the block `block` of `a` (dimension `dim`) and the starting
/// vector's entries there: how much of the whole matrix's first inverse-iteration step falls in
/// that block.
fn first_step_growth<D: DimMin<D, Output = D>>(
    a: &DMatrix<f64>,
    block: &[usize],
    dim: D,
    shift: &Shift,
) -> Result<f64, StabilityError>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let lu = ShiftedLu::new(&block_matrix(a, block, dim), shift.estimate + shift.nudge);
    Ok(lu
        .step(&starting_vector(block, dim, shift.start_norm))?
        .norm())
}

/// [`eigenpair`] within the block `block` of `a` (dimension `dim`): the eigenvectors are zero
/// outside it.
fn block_eigenpair<D: DimMin<D, Output = D>>(
    a: &DMatrix<f64>,
    block: &[usize],
    dim: D,
    shift: &Shift,
) -> Result<Eigenpair, StabilityError>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let matrix = block_matrix(a, block, dim);
    let start = starting_vector(block, dim, shift.start_norm);
    let right = inverse_iteration(&matrix, shift.estimate + shift.nudge, &start, shift.scale)?;
    let adjoint = matrix.adjoint();
    let left = inverse_iteration(
        &adjoint,
        shift.estimate.conj() + shift.nudge,
        &start,
        shift.scale,
    )?;
    let value = rayleigh_quotient(&matrix, &right, &left);
    let embed = |x: &BlockVector<D>| {
        let mut full = DVector::zeros(a.nrows());
        for (&i, &component) in block.iter().zip(x.iter()) {
            full[i] = component;
        }
        full
    };
    Ok(Eigenpair {
        value,
        right: embed(&right),
        left: embed(&left),
    })
}

/// The eigenvector of `a` for the eigenvalue nearest `mu`, of unit norm: at most
/// [`INVERSE_ITERATIONS`] solves with `a − mu I` from `start`, until the residual is below
/// `1e-14 scale`.
fn inverse_iteration<D: DimMin<D, Output = D>>(
    a: &BlockMatrix<D>,
    mu: Complex<f64>,
    start: &BlockVector<D>,
    scale: f64,
) -> Result<BlockVector<D>, StabilityError>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let lu = ShiftedLu::new(a, mu);
    let mut x = lu.step(start)?;
    for _ in 1..INVERSE_ITERATIONS {
        x /= Complex::new(x.norm(), 0.0);
        if residual(a, &x) <= 1e-14 * scale {
            return Ok(x);
        }
        x = lu.step(&x)?;
    }
    x /= Complex::new(x.norm(), 0.0);
    Ok(x)
}

/// `‖A x − (x^H A x) x‖` for a unit vector `x`.
fn residual<D: Dim>(a: &BlockMatrix<D>, x: &BlockVector<D>) -> f64
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let ax = a * x;
    let lambda = x.dotc(&ax);
    (ax - x * lambda).norm()
}

/// `y^H A x / y^H x`, or `x^H A x` where `y^H x` is negligible (defective eigenvalue).
fn rayleigh_quotient<D: Dim>(
    a: &BlockMatrix<D>,
    right: &BlockVector<D>,
    left: &BlockVector<D>,
) -> Complex<f64>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let ax = a * right;
    let overlap = left.dotc(right);
    if overlap.norm() > 1e-8 {
        left.dotc(&ax) / overlap
    } else {
        right.dotc(&ax)
    }
}

/// First-order perturbation of a simple eigenvalue (docs/model.md §7):
/// `dlambda = y^H (dA) x / (y^H x)`, e.g. `dlambda/dU` (1/s per m/s) for `dA = dA/dU`.
/// `None` when `|y^H x| < 1e-8` (both unit vectors): the eigenvalue is (nearly) defective
/// and its derivative is not defined.
pub fn eigenvalue_derivative(pair: &Eigenpair, da: &DMatrix<f64>) -> Option<Complex<f64>> {
    let overlap = pair.left.dotc(&pair.right);
    if overlap.norm() < 1e-8 || da.nrows() != pair.right.len() {
        return None;
    }
    let dax = da.map(|x| Complex::new(x, 0.0)) * &pair.right;
    let value = pair.left.dotc(&dax) / overlap;
    (value.re.is_finite() && value.im.is_finite()).then_some(value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Matrices of `n` coordinates like a Galerkin set's: `M` diagonally dominant, `C`, `K`,
    /// `H` of mixed sign and magnitude (a seeded generator, so every run is the same).
    fn random_matrices(n: usize, rng: &mut ChaCha8Rng) -> Matrices {
        let mut entry = |scale: f64| scale * rng.random_range(-1.0..1.0);
        let mut out = Matrices::zeros(n);
        for j in 0..n {
            for i in 0..n {
                out.m[(i, j)] = if i == j { 2.0 + entry(1.0) } else { entry(0.1) };
                out.c[(i, j)] = entry(0.5);
                out.k[(i, j)] = if i == j {
                    50.0 + entry(40.0)
                } else {
                    entry(5.0)
                };
                out.h[(i, j)] = entry(3.0);
            }
        }
        out
    }

    // Protects the finiteness check of the four matrices: an entry that is not finite is
    // refused by the name and place of the first, in whichever matrix, even where a NaN and
    // infinities could cancel in a sum; finite entries whose sum overflows are accepted.
    #[test]
    fn matrices_with_an_entry_not_finite_are_refused_by_name() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let valid = random_matrices(3, &mut rng);
        assert!(matches!(check_matrices(&valid), Ok(3)));
        let at_fault = |matrices: &Matrices| match check_matrices(matrices) {
            Err(StabilityError::NotFinite {
                matrix, row, col, ..
            }) => Some((matrix, row, col)),
            _ => None,
        };
        for (name, value) in [
            ("M", f64::NAN),
            ("C", f64::INFINITY),
            ("K", f64::NEG_INFINITY),
            ("H", f64::NAN),
        ] {
            let mut m = valid.clone();
            let matrix = match name {
                "M" => &mut m.m,
                "C" => &mut m.c,
                "K" => &mut m.k,
                _ => &mut m.h,
            };
            matrix[(2, 1)] = value;
            assert_eq!(at_fault(&m), Some((name, 2, 1)), "{name} {value}");
        }
        let mut opposite = valid.clone();
        opposite.k[(0, 2)] = f64::INFINITY;
        opposite.h[(1, 0)] = f64::NEG_INFINITY;
        assert_eq!(at_fault(&opposite), Some(("K", 0, 2)));
        let mut huge = valid.clone();
        huge.k.fill(f64::MAX);
        huge.h.fill(f64::MAX);
        assert!(matches!(check_matrices(&huge), Ok(3)));
    }

    /// The spectrum from the heap-based state matrix.
    fn dynamic_spectrum(matrices: &Matrices, circulatory: Circulatory) -> Vec<Complex<f64>> {
        let n = check_matrices(matrices).expect("valid matrices");
        let a = dynamic_state_matrix(matrices, n, circulatory).expect("state matrix");
        let mut values = Vec::new();
        eigenvalues_into(2 * n, |i, j| a[(i, j)], &mut values).expect("spectrum");
        sort_spectrum(&mut values);
        values
    }

    /// Zeros the entries of `matrices` that couple coordinates of different families
    /// (`family` per coordinate, e.g. its parity), as the Galerkin matrices of a set with both
    /// parities have.
    fn decouple<T: PartialEq>(matrices: &mut Matrices, family: &[T]) {
        let n = family.len();
        for i in 0..n {
            for j in 0..n {
                if family[i] != family[j] {
                    for m in [
                        &mut matrices.m,
                        &mut matrices.c,
                        &mut matrices.k,
                        &mut matrices.h,
                    ] {
                        m[(i, j)] = 0.0;
                    }
                }
            }
        }
    }

    // Protects the block split: a state matrix whose coordinates fall into two families that
    // nothing couples has the spectrum of the whole matrix — by the QR iteration without the
    // split and by nalgebra's Schur decomposition — to round-off, for every static size.
    #[test]
    fn the_blocks_of_a_decoupled_set_give_the_spectrum_of_the_whole() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for n in 2..=16 {
            for _ in 0..20 {
                let mut matrices = random_matrices(n, &mut rng);
                let parity: Vec<bool> = (0..n).map(|i| (i * 7 + n) % 3 == 0).collect();
                decouple(&mut matrices, &parity);
                for with_h in Circulatory::BOTH {
                    let a = state_matrix(&matrices, with_h).expect("state matrix");
                    let mut labels = vec![0; 2 * n];
                    blocks(2 * n, &|i, j| a[(i, j)], &mut labels);
                    let count = (0..2 * n).filter(|&i| labels[i] == i).count();
                    let families =
                        1 + usize::from(parity.contains(&true) && parity.contains(&false));
                    assert_eq!(count, families, "blocks of n = {n}");

                    let split = eigenvalues_of(&a).expect("spectrum").values;
                    let whole: Vec<usize> = (0..2 * n).collect();
                    let mut unsplit = Vec::new();
                    block_eigenvalues_into(
                        &whole,
                        &|i, j| a[(i, j)],
                        BlockForm::Unknown,
                        &mut unsplit,
                        None,
                    )
                    .map(|_| ())
                    .expect("QR converges");
                    let mut schur = Vec::new();
                    schur_eigenvalues(&a, &mut schur).expect("Schur converges");
                    let scale = split.iter().map(|l| l.norm()).fold(0.0, f64::max);
                    assert!(
                        spectrum_distance(&split, &unsplit) <= 1e-12 * scale,
                        "n = {n}"
                    );
                    assert!(
                        spectrum_distance(&split, &schur) <= 1e-12 * scale,
                        "n = {n}"
                    );
                }
            }
        }
    }

    fn bits(values: &[Complex<f64>]) -> Vec<(u64, u64)> {
        values
            .iter()
            .map(|l| (l.re.to_bits(), l.im.to_bits()))
            .collect()
    }

    /// Asserts that the static path's state matrix equals the dynamic path's, and that its
    /// spectra (by `spectrum_into` and by `eigenvalues_of` of that matrix) are bit for bit the
    /// dynamic path's, with and without H.
    fn assert_static_path_is_the_dynamic_one(matrices: &Matrices) {
        let n = matrices.dim();
        for with_h in Circulatory::BOTH {
            let fast = state_matrix(matrices, with_h).expect("state matrix");
            let slow = dynamic_state_matrix(matrices, n, with_h).expect("state matrix");
            assert_eq!(fast, slow, "state matrix, n = {n}");
            let mut values = Vec::new();
            spectrum_into(
                matrices,
                with_h,
                &mut values,
                &mut SpectrumHistory::default(),
            )
            .expect("spectrum");
            let reference = dynamic_spectrum(matrices, with_h);
            assert_eq!(bits(&values), bits(&reference), "spectrum, n = {n}");
            let of_a = eigenvalues_of(&fast).expect("spectrum").values;
            assert_eq!(bits(&of_a), bits(&reference), "eigenvalues_of, n = {n}");
        }
        assert_shared_rows_are_each_settings_own(matrices);
    }

    /// Asserts that the state rows filled for both settings of `H` at once are, setting by
    /// setting, those of its own state matrix (as numbers), and their spectra bit for bit its
    /// own.
    fn assert_shared_rows_are_each_settings_own(matrices: &Matrices) {
        let n = matrices.dim();
        let mut rows = StateRows::default();
        rows.fill(matrices, &Circulatory::BOTH).expect("rows");
        assert_eq!(rows.coords(), n);
        for with_h in Circulatory::BOTH {
            let own = state_matrix(matrices, with_h).expect("state matrix");
            let shared = dynamic_from_rows(n, rows.of(with_h));
            // Equal as numbers: an exact zero between blocks may carry the other sign.
            assert_eq!(shared, own, "rows {with_h:?}, n = {n}");
            let mut values = Vec::new();
            spectrum_of_rows_into(&rows, with_h, &mut values, &mut SpectrumHistory::default())
                .expect("spectrum");
            let reference = dynamic_spectrum(matrices, with_h);
            assert_eq!(
                bits(&values),
                bits(&reference),
                "spectrum {with_h:?}, n = {n}"
            );
        }
    }

    // Protects the shared solve where only `H` couples two families: the rows without `H`
    // come from LU factors of blocks of `M` that hold both families, and are still bit for
    // bit those of each family's own solve; a setting not filled has no spectrum.
    #[test]
    fn rows_shared_across_blocks_only_h_couples_are_each_settings_own() {
        let mut rng = ChaCha8Rng::seed_from_u64(23);
        for n in 2..=18 {
            for _ in 0..10 {
                let mut matrices = random_matrices(n, &mut rng);
                let h = matrices.h.clone();
                let family: Vec<usize> = (0..n).map(|i| (i * 3 + n) % 2).collect();
                decouple(&mut matrices, &family);
                matrices.h = h;
                let mut labels = vec![0; n];
                coordinate_blocks(
                    &matrices,
                    &RowsOut::one(Circulatory::Neglected, &mut []),
                    &mut labels,
                );
                let apart = (0..n).filter(|&i| labels[i] == i).count();
                assert_eq!(apart, 2, "families without H, n = {n}");
                assert_shared_rows_are_each_settings_own(&matrices);
            }
        }
        let matrices = random_matrices(3, &mut rng);
        let mut rows = StateRows::default();
        rows.fill(&matrices, &[Circulatory::Kept]).expect("rows");
        let mut values = Vec::new();
        let mut history = SpectrumHistory::default();
        assert!(spectrum_of_rows_into(&rows, Circulatory::Kept, &mut values, &mut history).is_ok());
        assert!(matches!(
            spectrum_of_rows_into(&rows, Circulatory::Neglected, &mut values, &mut history),
            Err(StabilityError::Empty)
        ));
    }

    // Protects the 2×2 solve of two-coordinate mass blocks: the solution and the pivots are
    // bit for bit nalgebra's LU with partial pivoting, rows swapped or not, and an exactly
    // singular block is refused.
    #[test]
    fn two_by_two_solves_are_nalgebras_lu_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        let mut swapped = 0;
        for _ in 0..2000 {
            let m: [[f64; 2]; 2] =
                std::array::from_fn(|_| std::array::from_fn(|_| rng.random_range(-3.0..3.0)));
            let rhs: Vec<f64> = (0..8).map(|_| rng.random_range(-5.0..5.0)).collect();
            let mass = SMatrix::<f64, 2, 2>::from_fn(|r, c| m[r][c]);
            let mut expected = SMatrix::<f64, 2, 4>::from_column_slice(&rhs);
            let lu = mass.lu();
            assert!(lu.solve_mut(&mut expected));
            let mut got = rhs.clone();
            let mut pivots = Pivots::default();
            TwoByTwoLu::new(m, &mut pivots)
                .expect("regular")
                .solve(&mut got);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&got), bits(expected.as_slice()), "{m:?}");
            let diagonal = lu.u().diagonal().map(f64::abs);
            assert_eq!(pivots.largest.to_bits(), diagonal.max().to_bits());
            assert_eq!(pivots.smallest.to_bits(), diagonal.min().to_bits());
            swapped += usize::from(m[1][0].abs() > m[0][0].abs());
        }
        assert!(swapped > 500, "{swapped} swapped");
        let mut pivots = Pivots::default();
        assert!(TwoByTwoLu::new([[1.0, 2.0], [2.0, 4.0]], &mut pivots).is_none());
        assert!(TwoByTwoLu::new([[0.0, 2.0], [0.0, 4.0]], &mut pivots).is_none());
    }

    // Protects the static paths: state matrix and spectrum are bit for bit those of the dynamic
    // path for every static size, with and without H, on 20 seeded random sets each.
    #[test]
    fn static_paths_equal_the_dynamic_path_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for n in STATIC_DIMENSIONS {
            for _ in 0..20 {
                assert_static_path_is_the_dynamic_one(&random_matrices(n, &mut rng));
            }
        }
    }

    // Protects the block-by-block static path: where the coordinates fall into families that
    // nothing couples (two parities; also three families), the state matrix solved block by
    // block equals the one solved whole, and its spectrum is bit for bit the dynamic path's.
    #[test]
    fn block_by_block_state_matrices_are_the_whole_ones() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        for n in STATIC_DIMENSIONS {
            for families in [2, 3] {
                for _ in 0..20 {
                    let mut matrices = random_matrices(n, &mut rng);
                    let family: Vec<usize> = (0..n).map(|i| (i * 5 + n) % families).collect();
                    decouple(&mut matrices, &family);
                    assert_static_path_is_the_dynamic_one(&matrices);
                }
            }
        }
    }

    // Protects the singularity test across blocks: it is made on the pivots of all blocks
    // together, as on one LU of the whole mass matrix, so a block tiny beside the other is
    // refused, and an exactly singular block too.
    #[test]
    fn a_singular_block_of_the_mass_matrix_is_refused() {
        let mut matrices = random_matrices(4, &mut ChaCha8Rng::seed_from_u64(17));
        decouple(&mut matrices, &[true, false, true, false]);
        let mut tiny = matrices.clone();
        for i in [1, 3] {
            for j in [1, 3] {
                tiny.m[(i, j)] *= 1e-17;
            }
        }
        let mut singular = matrices.clone();
        for j in [0, 2] {
            singular.m[(2, j)] = singular.m[(0, j)];
        }
        let mut values = Vec::new();
        assert!(
            spectrum_into(
                &matrices,
                Circulatory::Kept,
                &mut values,
                &mut SpectrumHistory::default()
            )
            .is_ok()
        );
        for bad in [&tiny, &singular] {
            assert!(matches!(
                spectrum_into(
                    bad,
                    Circulatory::Kept,
                    &mut values,
                    &mut SpectrumHistory::default()
                ),
                Err(StabilityError::SingularMassMatrix)
            ));
            assert!(matches!(
                dynamic_state_matrix(bad, 4, Circulatory::Kept),
                Err(StabilityError::SingularMassMatrix)
            ));
        }
    }

    // Protects the singular-mass test of the static path: the same error as the dynamic one.
    #[test]
    fn static_path_refuses_a_singular_mass_matrix() {
        let mut matrices = random_matrices(3, &mut ChaCha8Rng::seed_from_u64(7));
        for j in 0..3 {
            matrices.m[(2, j)] = matrices.m[(1, j)];
        }
        let mut values = Vec::new();
        assert!(matches!(
            spectrum_into(
                &matrices,
                Circulatory::Kept,
                &mut values,
                &mut SpectrumHistory::default()
            ),
            Err(StabilityError::SingularMassMatrix)
        ));
        assert!(matches!(
            dynamic_state_matrix(&matrices, 3, Circulatory::Kept),
            Err(StabilityError::SingularMassMatrix)
        ));
    }

    // Protects the matching of QR eigenvalues to their estimates: a permuted spectrum is
    // put back in the estimates' places; one that two estimates could claim is refused and
    // left as it was.
    #[test]
    fn eigenvalues_follow_their_estimates_only_where_unambiguous() {
        let c = |re: f64, im: f64| Complex::new(re, im);
        let estimates = [c(-0.1, 2.0), c(-0.1, -2.0), c(-3.0, 0.0), c(-0.2, 5.0)];
        let mut values = [
            c(-0.2001, 5.001),
            c(-0.1, -2.001),
            c(-3.01, 0.0),
            c(-0.1, 2.001),
        ];
        assert!(follow_estimates(&mut values, &estimates));
        assert_eq!(
            values,
            [
                c(-0.1, 2.001),
                c(-0.1, -2.001),
                c(-3.01, 0.0),
                c(-0.2001, 5.001)
            ]
        );
        // Halfway between the first two estimates' conjugates: either could claim it.
        let mut between = [c(-0.1, 0.1), c(-0.1, -2.0), c(-3.0, 0.0), c(-0.2, 5.0)];
        let before = between;
        assert!(!follow_estimates(&mut between, &estimates));
        assert_eq!(between, before);
        let mut nan = [c(f64::NAN, 0.0), c(-0.1, -2.0), c(-3.0, 0.0), c(-0.2, 5.0)];
        assert!(!follow_estimates(&mut nan, &estimates));
    }

    /// Random matrices of `n` coordinates and a random direction to move them in, both
    /// decoupled by `family`.
    fn start_and_drift(n: usize, family: &[usize], rng: &mut ChaCha8Rng) -> (Matrices, Matrices) {
        let mut start = random_matrices(n, rng);
        decouple(&mut start, family);
        let mut drift = random_matrices(n, rng);
        decouple(&mut drift, family);
        (start, drift)
    }

    // Protects the sort that remembers its permutation: whether the last spectrum's
    // permutation still sorts the values (the same values moved a little), no longer does
    // (two real parts crossed), or belongs to a spectrum of another size, the values come
    // out in the order a fresh sort gives, bit for bit, ties included.
    #[test]
    fn remembered_sort_is_the_fresh_sort() {
        let mut rng = ChaCha8Rng::seed_from_u64(29);
        let mut history = SpectrumHistory::default();
        for len in [4, 4, 8, 8, 8, 3, 16] {
            let mut values: Vec<Complex<f64>> = (0..len)
                .map(|_| Complex::new(rng.random_range(-1.0..1.0), rng.random_range(-9.0..9.0)))
                .collect();
            // A tie in the real part, broken by the imaginary one.
            values[1].re = values[0].re;
            for step in 0..4 {
                let mut expected = values.clone();
                sort_spectrum(&mut expected);
                let mut ours = values.clone();
                history.sort(&mut ours);
                assert_eq!(ours, expected, "{len} values, step {step}");
                // Move them a little; at the third step swap two real parts.
                for v in &mut values {
                    v.re += 1e-9 * rng.random_range(-1.0..1.0);
                }
                if step == 2 {
                    let (a, b) = (values[0].re, values[len - 1].re);
                    (values[0].re, values[len - 1].re) = (b, a);
                }
            }
        }
    }

    // Protects the read of a state block from its lower rows: a block of a state matrix
    // known to be of that form gives the eigenvalues of the general path (which finds the
    // form from its first rows), bit for bit, for every size polished (lightly damped modes
    // of distinct frequencies, lightly coupled, a little away from the estimates).
    #[test]
    fn state_blocks_read_from_their_lower_rows_are_the_general_ones() {
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        for n in [2, 3, 4, 8] {
            let state = |rng: &mut ChaCha8Rng| {
                let mut a = DMatrix::zeros(2 * n, 2 * n);
                for i in 0..n {
                    let omega = 1.0 + i as f64;
                    a[(i, n + i)] = 1.0;
                    a[(n + i, i)] = -omega * omega;
                    a[(n + i, n + i)] = -0.02 * omega;
                    for j in 0..n {
                        a[(n + i, j)] += 0.01 * rng.random_range(-1.0..1.0);
                        a[(n + i, n + j)] += 0.001 * rng.random_range(-1.0..1.0);
                    }
                }
                a
            };
            let a = state(&mut rng);
            let mut history = SpectrumHistory::default();
            eigenvalues_held(&a, &mut history).expect("spectrum");
            let mut next = a.clone();
            let drift = state(&mut rng);
            for i in n..2 * n {
                for j in 0..2 * n {
                    next[(i, j)] += 1e-6 * drift[(i, j)];
                }
            }
            let block: Vec<usize> = (0..2 * n).collect();
            let entry = |i: usize, j: usize| next[(i, j)];
            let mut by_rows = Vec::new();
            let mut general = Vec::new();
            let found = [
                (BlockForm::State, &mut by_rows),
                (BlockForm::Unknown, &mut general),
            ]
            .map(|(form, out)| {
                block_eigenvalues_into(&block, &entry, form, out, Some(&history)).expect("block")
            });
            assert_eq!(found, [Found::Polished; 2], "{n} coordinates");
            assert_eq!(by_rows, general, "{n} coordinates");
        }
    }

    /// `start` with `t` times `drift` added to its `C`, `K` and `H` (the mass stays).
    fn drifted(start: &Matrices, drift: &Matrices, t: f64) -> Matrices {
        let mut matrices = start.clone();
        for (m, d) in [
            (&mut matrices.c, &drift.c),
            (&mut matrices.k, &drift.k),
            (&mut matrices.h, &drift.h),
        ] {
            *m += d * t;
        }
        matrices
    }

    // Protects the history: along a sequence of nearby matrices, each spectrum from the
    // previous one's is the cold spectrum to rounding, with every block warm (a one-family
    // and a two-family set of two-coordinate blocks, a block of four coordinates and two of
    // three, polished; a block of five, followed by the shifted QR iteration); the first
    // call, with an empty history, is the cold one bit for bit; and a history from unrelated
    // matrices still gives the right spectrum.
    #[test]
    fn spectra_from_the_previous_ones_are_the_cold_spectra() {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        // Coordinates, their families, and the blocks polished and followed at each step.
        let sets = [
            (2, vec![0, 0], (1, 0)),
            (4, vec![0, 1, 0, 1], (2, 0)),
            (4, vec![0; 4], (1, 0)),
            (6, vec![0, 1, 0, 1, 0, 1], (2, 0)),
            (5, vec![0; 5], (0, 1)),
        ];
        for (n, family, warm_blocks) in sets {
            let (start, drift) = start_and_drift(n, &family, &mut rng);
            for with_h in Circulatory::BOTH {
                let mut history = SpectrumHistory::default();
                let (mut warm, mut cold) = (Vec::new(), Vec::new());
                for step in 0..40 {
                    let matrices = drifted(&start, &drift, 1e-3 * f64::from(step));
                    spectrum_into(&matrices, with_h, &mut warm, &mut history).expect("warm");
                    spectrum_into(
                        &matrices,
                        with_h,
                        &mut cold,
                        &mut SpectrumHistory::default(),
                    )
                    .expect("cold");
                    let found = (history.polished_blocks(), history.followed_blocks());
                    if step == 0 {
                        assert_eq!(bits(&warm), bits(&cold));
                        assert_eq!(found, (0, 0));
                    } else {
                        let scale = cold.iter().map(|l| l.norm()).fold(0.0, f64::max);
                        assert!(spectrum_distance(&warm, &cold) <= 1e-13 * scale);
                        assert_eq!(found, warm_blocks, "n = {n}, step {step}");
                    }
                }
                // Estimates from other matrices: certified or not, the spectrum is right.
                let other = random_matrices(n, &mut rng);
                spectrum_into(&other, with_h, &mut warm, &mut history).expect("warm");
                spectrum_into(&other, with_h, &mut cold, &mut SpectrumHistory::default())
                    .expect("cold");
                let scale = cold.iter().map(|l| l.norm()).fold(0.0, f64::max);
                assert!(spectrum_distance(&warm, &cold) <= 1e-13 * scale);
            }
        }
    }

    // Protects the held spectra of a refinement: for unevenly spaced nearby matrices (steps
    // shrinking by a thousand, as a refinement's iterates), each spectrum from the one
    // before is the cold spectrum to rounding, with every block polished (two-coordinate
    // blocks of one and two families, four-coordinate and eight-coordinate blocks); the
    // estimates held are the last eigenvalues themselves; the first spectrum is the cold
    // one bit for bit; and a held spectrum of unrelated matrices still gives the right one.
    #[test]
    fn held_spectra_of_nearby_matrices_are_the_cold_spectra() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        let sets = [
            (2, vec![0, 0], 1),
            (4, vec![0, 1, 0, 1], 2),
            (4, vec![0; 4], 1),
            (8, vec![0, 1, 0, 1, 0, 1, 0, 1], 2),
            (8, vec![0; 8], 1),
        ];
        for (n, family, blocks) in sets {
            let (start, drift) = start_and_drift(n, &family, &mut rng);
            for with_h in Circulatory::BOTH {
                let mut held = SpectrumHistory::default();
                for (step, t) in [0.0, 3e-3, 3e-3 + 2e-6, 3e-3 + 2e-6 + 1e-9]
                    .into_iter()
                    .enumerate()
                {
                    let matrices = drifted(&start, &drift, t);
                    let a = state_matrix(&matrices, with_h).expect("state matrix");
                    let warm = eigenvalues_held(&a, &mut held).expect("held").values;
                    let cold = eigenvalues_of(&a).expect("cold").values;
                    if step == 0 {
                        assert_eq!(bits(&warm), bits(&cold));
                        assert_eq!(held.polished_blocks(), 0);
                    } else {
                        let scale = cold.iter().map(|l| l.norm()).fold(0.0, f64::max);
                        assert!(spectrum_distance(&warm, &cold) <= 1e-13 * scale, "n = {n}");
                        assert_eq!(held.polished_blocks(), blocks, "n = {n}, step {step}");
                    }
                    // The estimates of the next are the eigenvalues just found.
                    let estimates: Vec<_> = (held.values.iter().zip(&held.differences))
                        .map(|(&value, differences)| differences.extrapolate(value))
                        .collect();
                    assert_eq!(bits(&estimates), bits(&held.values));
                    assert_eq!(held.blocks(), blocks);
                }
                let other = random_matrices(n, &mut rng);
                let a = state_matrix(&other, with_h).expect("state matrix");
                let warm = eigenvalues_held(&a, &mut held).expect("held").values;
                let cold = eigenvalues_of(&a).expect("cold").values;
                let scale = cold.iter().map(|l| l.norm()).fold(0.0, f64::max);
                assert!(spectrum_distance(&warm, &cold) <= 1e-13 * scale);
            }
        }
    }

    // Protects the fallback: a size outside the static ones (m + n = 17) still gives the
    // dynamic path's spectrum.
    #[test]
    fn sizes_beyond_the_static_ones_take_the_dynamic_path() {
        let matrices = random_matrices(17, &mut ChaCha8Rng::seed_from_u64(9));
        let mut values = Vec::new();
        spectrum_into(
            &matrices,
            Circulatory::Kept,
            &mut values,
            &mut SpectrumHistory::default(),
        )
        .expect("spectrum");
        assert_eq!(values.len(), 34);
        assert_eq!(
            bits(&values),
            bits(&dynamic_spectrum(&matrices, Circulatory::Kept))
        );
    }

    /// The residuals `‖A x − λ x‖` and `‖y^H A − λ y^H‖` of `pair` in `a`.
    fn eigen_residuals(a: &DMatrix<f64>, pair: &Eigenpair) -> (f64, f64) {
        let complex = a.map(|x| Complex::new(x, 0.0));
        let right = (&complex * &pair.right - &pair.right * pair.value).norm();
        let left = (pair.left.adjoint() * &complex - pair.left.adjoint() * pair.value).norm();
        (right, left)
    }

    // Protects the eigenvectors of a split state matrix: for every eigenvalue of sets of one,
    // two and three families (on the stack up to 8 + 8 coordinates, on the heap beyond), the
    // pair satisfies both eigen equations of the whole matrix, its eigenvalue is the spectrum's,
    // and both vectors are unit vectors that vanish outside that eigenvalue's block.
    #[test]
    fn eigenpairs_of_split_state_matrices_live_in_their_blocks() {
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        for n in [2, 3, 4, 5, 8, 11, 16, 17, 20] {
            for families in [1, 2, 3] {
                let mut matrices = random_matrices(n, &mut rng);
                let family: Vec<usize> = (0..n).map(|i| (i * 5 + n) % families).collect();
                decouple(&mut matrices, &family);
                let a = state_matrix(&matrices, Circulatory::Kept).expect("state matrix");
                let scale = a.norm();
                let mut labels = vec![0; 2 * n];
                blocks(2 * n, &|i, j| a[(i, j)], &mut labels);
                let spectrum = eigenvalues_of(&a).expect("spectrum").values;
                for &lambda in &spectrum {
                    let pair = eigenpair(&a, lambda).expect("eigenpair");
                    let (right, left) = eigen_residuals(&a, &pair);
                    assert!(right <= 1e-12 * scale, "n = {n}: right residual {right:e}");
                    assert!(left <= 1e-12 * scale, "n = {n}: left residual {left:e}");
                    assert!((pair.value - lambda).norm() <= 1e-12 * scale, "n = {n}");
                    assert!((pair.right.norm() - 1.0).abs() <= 1e-14);
                    assert!((pair.left.norm() - 1.0).abs() <= 1e-14);
                    // The block: the label of the right vector's largest component.
                    let largest = (0..2 * n)
                        .max_by(|&i, &j| pair.right[i].norm().total_cmp(&pair.right[j].norm()))
                        .expect("non-empty");
                    for i in (0..2 * n).filter(|&i| labels[i] != labels[largest]) {
                        assert_eq!(pair.right[i], Complex::new(0.0, 0.0), "n = {n}");
                        assert_eq!(pair.left[i], Complex::new(0.0, 0.0), "n = {n}");
                    }
                }
            }
        }
    }

    // Protects the choice of block: of two eigenvalues 1e-3 apart in different blocks, the
    // pair is the one nearer the estimate, whichever block it is in, for a general matrix
    // whose blocks have odd sizes (the heap path).
    #[test]
    fn eigenpair_takes_the_block_of_the_nearest_eigenvalue() {
        // Blocks {0, 2} (eigenvalues 1 and 3) and {1} (eigenvalue 3.001).
        let a = DMatrix::from_row_slice(3, 3, &[1.0, 0.0, 0.5, 0.0, 3.001, 0.0, 0.0, 0.0, 3.0]);
        for (estimate, expected, block) in [
            (3.0 + 1e-10, 3.0, &[0, 2][..]),
            (3.001 - 1e-10, 3.001, &[1][..]),
            (1.0 + 1e-10, 1.0, &[0, 2][..]),
        ] {
            let pair = eigenpair(&a, Complex::new(estimate, 0.0)).expect("eigenpair");
            assert!((pair.value - Complex::new(expected, 0.0)).norm() <= 1e-13);
            let (right, left) = eigen_residuals(&a, &pair);
            assert!(right <= 1e-13 && left <= 1e-13, "{right:e} {left:e}");
            for i in (0..3).filter(|i| !block.contains(i)) {
                assert_eq!(pair.right[i], Complex::new(0.0, 0.0));
            }
        }
    }
}
