//! Branch tracking along the sweep (docs/model.md §7): each eigenvalue with `Im ≥ 0` at one wind is
//! matched to one at the previous wind by an optimal assignment (Hungarian algorithm) on the
//! distance to a linear prediction of each branch.

use super::{Complex, TrackedEigenvalue};

/// One branch seen at an earlier wind: its id, the wind (m/s) and its value there (1/s).
#[derive(Debug, Clone, Copy)]
struct Seen {
    branch: usize,
    wind: f64,
    value: Complex<f64>,
}

/// Hands out branch ids along a sweep, one wind speed after the other.
///
/// Every buffer is kept between winds, so once [`BranchTracker::reserve`] has sized them for
/// the spectrum, [`BranchTracker::track_into`] allocates nothing.
#[derive(Debug, Default)]
pub(crate) struct BranchTracker {
    /// Branches seen at the previous wind, in the order of their members there (the rows of
    /// the assignment).
    previous: Vec<Seen>,
    /// Branches seen two winds back, for the linear prediction.
    before_previous: Vec<Seen>,
    /// Each previous branch's prediction at the current wind (1/s).
    predictions: Vec<Complex<f64>>,
    /// The row-major cost matrix of the assignment.
    cost: Vec<f64>,
    /// Workspace of the assignment.
    assignment: Assignment,
    next_id: usize,
    /// The most members per wind the buffers have been sized for by [`Self::reserve`]
    /// (buffers are cleared, swapped and refilled but never shrunk, so that room lasts).
    reserved: usize,
}

impl BranchTracker {
    /// Sizes every buffer for `members` members per wind (at most the state dimension), so
    /// that tracking then allocates nothing.
    pub(crate) fn reserve(&mut self, members: usize) {
        if members <= self.reserved {
            return;
        }
        self.reserved = members;
        reserve_len(&mut self.previous, members);
        reserve_len(&mut self.before_previous, members);
        reserve_len(&mut self.predictions, members);
        reserve_len(&mut self.cost, members * members);
        self.assignment.reserve(members, members);
    }

    /// Assigns ids to the members `upper` (eigenvalues with `Im ≥ 0`) found at `wind`,
    /// written to `tracked` in the order of `upper`.
    ///
    /// Each branch of the previous wind predicts its value here by linear extrapolation
    /// through its last two values (or keeps its last value); the assignment minimising the
    /// total distance `|lambda − prediction|` pairs branches and members. Members left over
    /// (the count changes where a complex pair splits into two real eigenvalues) open new
    /// branches; branches left over end.
    pub(crate) fn track_into(
        &mut self,
        wind: f64,
        upper: &[Complex<f64>],
        tracked: &mut Vec<TrackedEigenvalue>,
    ) {
        self.predictions.clear();
        for index in 0..self.previous.len() {
            let prediction = self.predict(index, wind);
            self.predictions.push(prediction);
        }
        if !self.assignment.assign_nearest(&self.predictions, upper) {
            self.cost.clear();
            for p in &self.predictions {
                self.cost.extend(upper.iter().map(|l| (l - p).norm()));
            }
            self.assignment
                .assign_columns(&self.cost, self.predictions.len(), upper.len());
        }
        tracked.clear();
        for (column, value) in upper.iter().enumerate() {
            let branch = match self.assignment.owner[column] {
                Some(row) => self.previous[row].branch,
                None => self.fresh_id(),
            };
            tracked.push(TrackedEigenvalue {
                branch,
                value: *value,
            });
        }
        self.advance(wind, tracked);
    }

    fn fresh_id(&mut self) -> usize {
        let id = self.next_id;
        self.next_id += 1;
        id
    }

    /// The prediction at `wind` of the branch at `index` of the previous wind.
    fn predict(&self, index: usize, wind: f64) -> Complex<f64> {
        let Seen {
            branch,
            wind: u1,
            value: l1,
        } = self.previous[index];
        match self.before_previous.iter().find(|s| s.branch == branch) {
            Some(&Seen {
                wind: u0,
                value: l0,
                ..
            }) if u1 != u0 => l1 + (l1 - l0) * ((wind - u1) / (u1 - u0)),
            _ => l1,
        }
    }

    fn advance(&mut self, wind: f64, tracked: &[TrackedEigenvalue]) {
        std::mem::swap(&mut self.before_previous, &mut self.previous);
        self.previous.clear();
        self.previous.extend(tracked.iter().map(|t| Seen {
            branch: t.branch,
            wind,
            value: t.value,
        }));
    }
}

/// Makes room in `buffer` for `len` elements without changing its contents.
fn reserve_len<T>(buffer: &mut Vec<T>, len: usize) {
    buffer.reserve(len.saturating_sub(buffer.len()));
}

/// The buffers of a minimum-cost assignment (Kuhn–Munkres with potentials), kept between
/// calls so that an assignment of the sizes reserved allocates nothing.
#[derive(Debug, Default)]
pub(crate) struct Assignment {
    /// For each column, the row assigned to it, or `None` if it gets no row.
    pub(crate) owner: Vec<Option<usize>>,
    u: Vec<f64>,
    v: Vec<f64>,
    row_of_col: Vec<usize>,
    way: Vec<usize>,
    min_to: Vec<f64>,
    used: Vec<bool>,
    /// The 0-based column of each row of the last [`Assignment::hungarian`].
    col_of_row: Vec<usize>,
}

impl Assignment {
    /// Sizes the buffers for a `rows × columns` cost matrix (either orientation).
    fn reserve(&mut self, rows: usize, columns: usize) {
        let side = rows.max(columns) + 1;
        reserve_len(&mut self.owner, side);
        for buffer in [&mut self.u, &mut self.v, &mut self.min_to] {
            reserve_len(buffer, side);
        }
        reserve_len(&mut self.row_of_col, side);
        reserve_len(&mut self.way, side);
        reserve_len(&mut self.used, side);
        reserve_len(&mut self.col_of_row, side);
    }

    /// The assignment of the rows `predictions` to the columns `members` under the cost
    /// `|member − prediction|` where it needs no search: when every row has one member
    /// strictly nearest it (the next one at least `1e-12` farther in squared distance, so
    /// that the distances themselves differ too) and those members are distinct and as many
    /// as the smaller side, pairing each row with its nearest reaches the lower bound
    /// `Σ_rows min` of every assignment's cost, and every other assignment exceeds it: it is
    /// the unique minimum that [`Assignment::assign_columns`] would find. Fills
    /// [`Assignment::owner`] and returns true then; returns false (leaving `owner` to be
    /// filled by the full assignment) otherwise.
    pub(crate) fn assign_nearest(
        &mut self,
        predictions: &[Complex<f64>],
        members: &[Complex<f64>],
    ) -> bool {
        let (rows, columns) = (predictions.len(), members.len());
        self.owner.clear();
        self.owner.resize(columns, None);
        if rows > columns {
            return false;
        }
        for (row, p) in predictions.iter().enumerate() {
            let (mut nearest, mut best, mut second) = (0, f64::INFINITY, f64::INFINITY);
            for (column, l) in members.iter().enumerate() {
                let d = (l - p).norm_sqr();
                if d < best {
                    (nearest, best, second) = (column, d, best);
                } else if d < second {
                    second = d;
                }
            }
            let strict = second > best * (1.0 + 1e-12);
            if !strict || self.owner[nearest].is_some() {
                return false;
            }
            self.owner[nearest] = Some(row);
        }
        true
    }

    /// Fills [`Assignment::owner`]: for each of `columns` columns, the row assigned to it by
    /// a minimum-cost assignment of the row-major `rows × columns` matrix `cost`.
    pub(crate) fn assign_columns(&mut self, cost: &[f64], rows: usize, columns: usize) {
        self.owner.clear();
        self.owner.resize(columns, None);
        if rows == 0 || columns == 0 {
            return;
        }
        if rows <= columns {
            self.hungarian(|r, c| cost[r * columns + c], rows, columns);
            for (row, &col) in self.col_of_row.iter().enumerate() {
                self.owner[col] = Some(row);
            }
        } else {
            // The transposed problem: its rows are the columns of `cost`.
            self.hungarian(|r, c| cost[c * columns + r], columns, rows);
            for (col, &row) in self.col_of_row.iter().enumerate() {
                self.owner[col] = Some(row);
            }
        }
    }

    /// Minimum-cost assignment of each of `n` rows to a distinct column of `m ≥ n` columns
    /// (Kuhn–Munkres with potentials, O(n² m)); leaves the column of each row in
    /// `col_of_row`.
    fn hungarian(&mut self, cost: impl Fn(usize, usize) -> f64, n: usize, m: usize) {
        // 1-based arrays; index 0 is the virtual start.
        refill(&mut self.u, n + 1, 0.0);
        refill(&mut self.v, m + 1, 0.0);
        refill(&mut self.row_of_col, m + 1, 0);
        refill(&mut self.way, m + 1, 0);
        let Self {
            u,
            v,
            row_of_col,
            way,
            min_to,
            used,
            col_of_row,
            ..
        } = self;
        for row in 1..=n {
            row_of_col[0] = row;
            let mut col0 = 0;
            refill(min_to, m + 1, f64::INFINITY);
            refill(used, m + 1, false);
            loop {
                used[col0] = true;
                let row0 = row_of_col[col0];
                let mut delta = f64::INFINITY;
                let mut col1 = 0;
                for col in 1..=m {
                    if used[col] {
                        continue;
                    }
                    let reduced = cost(row0 - 1, col - 1) - u[row0] - v[col];
                    if reduced < min_to[col] {
                        min_to[col] = reduced;
                        way[col] = col0;
                    }
                    if min_to[col] < delta {
                        delta = min_to[col];
                        col1 = col;
                    }
                }
                if col1 == 0 {
                    // Only non-finite costs remain: take any free column.
                    col1 = (1..=m).find(|&c| !used[c]).unwrap_or(0);
                    delta = 0.0;
                    if col1 == 0 {
                        break;
                    }
                }
                for col in 0..=m {
                    if used[col] {
                        u[row_of_col[col]] += delta;
                        v[col] -= delta;
                    } else {
                        min_to[col] -= delta;
                    }
                }
                col0 = col1;
                if row_of_col[col0] == 0 {
                    break;
                }
            }
            while col0 != 0 {
                let previous = way[col0];
                row_of_col[col0] = row_of_col[previous];
                col0 = previous;
            }
        }
        refill(col_of_row, n, 0);
        for col in 1..=m {
            if row_of_col[col] != 0 {
                col_of_row[row_of_col[col] - 1] = col - 1;
            }
        }
    }
}

/// Sets `buffer` to `len` copies of `value`, reusing its storage.
fn refill<T: Clone>(buffer: &mut Vec<T>, len: usize, value: T) {
    buffer.clear();
    buffer.resize(len, value);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The owner of each column of the row-major `rows × columns` matrix `cost`.
    fn assign_columns(cost: &[f64], rows: usize, columns: usize) -> Vec<Option<usize>> {
        let mut assignment = Assignment::default();
        assignment.assign_columns(cost, rows, columns);
        assignment.owner
    }

    // Protects the shortcut of the assignment: wherever the strictly nearest pairing is
    // taken, it is the optimum, and it is taken often enough to matter.
    #[test]
    fn the_nearest_pairing_when_taken_is_the_optimal_assignment() {
        // Seeded points in the upper half-plane, predictions near some members: wherever the
        // shortcut takes the pairing, it is the assignment the Hungarian algorithm finds.
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut uniform = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut taken, mut declined) = (0, 0);
        for trial in 0..4000 {
            let (rows, columns) = (1 + trial % 5, 1 + (trial / 5) % 6);
            let members: Vec<Complex<f64>> = (0..columns)
                .map(|_| Complex::new(uniform() - 0.5, uniform()))
                .collect();
            let spread = [0.01, 0.3, 1.0][trial % 3];
            let predictions: Vec<Complex<f64>> = (0..rows)
                .map(|r| {
                    let base = members[r % columns];
                    base + Complex::new(spread * (uniform() - 0.5), spread * (uniform() - 0.5))
                })
                .collect();
            let mut shortcut = Assignment::default();
            if shortcut.assign_nearest(&predictions, &members) {
                taken += 1;
                let cost: Vec<f64> = predictions
                    .iter()
                    .flat_map(|p| members.iter().map(move |l| (l - p).norm()))
                    .collect();
                assert_eq!(
                    shortcut.owner,
                    assign_columns(&cost, rows, columns),
                    "trial {trial}"
                );
            } else {
                declined += 1;
            }
        }
        assert!(
            taken > 1000 && declined > 500,
            "taken {taken}, declined {declined}"
        );
    }

    // Protects the assignment: the optimum is not the greedy choice here.
    #[test]
    fn hungarian_beats_greedy() {
        // Greedy takes (0,0) at cost 1 and then (1,1) at cost 10: total 11; optimum is 2+2.
        let cost = [1.0, 2.0, 2.0, 10.0];
        assert_eq!(assign_columns(&cost, 2, 2), vec![Some(1), Some(0)]);
    }

    // Protects rectangular assignment: more members than branches leaves one unassigned.
    #[test]
    fn extra_member_gets_no_row() {
        let cost = [5.0, 0.1, 3.0];
        assert_eq!(assign_columns(&cost, 1, 3), vec![None, Some(0), None]);
        let cost = [5.0, 0.1, 3.0];
        assert_eq!(assign_columns(&cost, 3, 1), vec![Some(1)]);
    }

    // Protects the reuse of the buffers: a second, smaller assignment on the same workspace
    // gives the answer a fresh one gives (no state left over from the first).
    #[test]
    fn a_reused_assignment_forgets_the_previous_one() {
        let mut assignment = Assignment::default();
        assignment.assign_columns(&[1.0, 2.0, 2.0, 10.0], 2, 2);
        assignment.assign_columns(&[5.0, 0.1, 3.0], 3, 1);
        assert_eq!(assignment.owner, vec![Some(1)]);
    }

    // Protects tracking through a crossing of frequencies: linear prediction keeps ids.
    #[test]
    fn branches_keep_ids_through_a_frequency_crossing() {
        let mut tracker = BranchTracker::default();
        let mut ids_at_end = Vec::new();
        for step in 0..=10 {
            let u = step as f64;
            // Branch a: Im rises 1.0 → 2.0; branch b: Im falls 2.05 → 1.05; they pass each
            // other near u = 5 with a small real-part difference.
            let a = Complex::new(-0.01, 1.0 + 0.1 * u);
            let b = Complex::new(-0.02, 2.05 - 0.1 * u);
            let mut tracked = Vec::new();
            tracker.track_into(u, &[a, b], &mut tracked);
            ids_at_end = tracked.iter().map(|t| t.branch).collect();
        }
        assert_eq!(ids_at_end, vec![0, 1]);
    }
}
