//! Branch tracking along the sweep (SPEC §7): each eigenvalue with `Im ≥ 0` at one wind is
//! matched to one at the previous wind by an optimal assignment (Hungarian algorithm) on the
//! distance to a linear prediction of each branch.

use super::{Complex, TrackedEigenvalue};
use std::collections::HashMap;

/// Hands out branch ids along a sweep, one wind speed after the other.
#[derive(Debug, Default)]
pub(crate) struct BranchTracker {
    /// Branches seen at the previous wind: id → (wind, value).
    previous: HashMap<usize, (f64, Complex<f64>)>,
    /// Branches seen two winds back, for the linear prediction.
    before_previous: HashMap<usize, (f64, Complex<f64>)>,
    /// Order of the ids at the previous wind (the rows of the assignment).
    previous_order: Vec<usize>,
    next_id: usize,
}

impl BranchTracker {
    /// Assigns ids to the members `upper` (eigenvalues with `Im ≥ 0`) found at `wind`.
    ///
    /// Each branch of the previous wind predicts its value here by linear extrapolation
    /// through its last two values (or keeps its last value); the assignment minimising the
    /// total distance `|lambda − prediction|` pairs branches and members. Members left over
    /// (the count changes where a complex pair splits into two real eigenvalues) open new
    /// branches; branches left over end.
    pub(crate) fn track(&mut self, wind: f64, upper: &[Complex<f64>]) -> Vec<TrackedEigenvalue> {
        let predictions: Vec<Complex<f64>> = self
            .previous_order
            .iter()
            .map(|id| self.predict(*id, wind))
            .collect();
        let cost: Vec<Vec<f64>> = predictions
            .iter()
            .map(|p| upper.iter().map(|l| (l - p).norm()).collect())
            .collect();
        let owner = assign_columns(&cost, upper.len());
        let tracked: Vec<TrackedEigenvalue> = upper
            .iter()
            .zip(owner)
            .map(|(value, row)| {
                let branch = match row {
                    Some(row) => self.previous_order[row],
                    None => self.fresh_id(),
                };
                TrackedEigenvalue {
                    branch,
                    value: *value,
                }
            })
            .collect();
        self.advance(wind, &tracked);
        tracked
    }

    fn fresh_id(&mut self) -> usize {
        let id = self.next_id;
        self.next_id += 1;
        id
    }

    fn predict(&self, id: usize, wind: f64) -> Complex<f64> {
        let Some(&(u1, l1)) = self.previous.get(&id) else {
            return Complex::new(0.0, 0.0);
        };
        match self.before_previous.get(&id) {
            Some(&(u0, l0)) if u1 != u0 => l1 + (l1 - l0) * ((wind - u1) / (u1 - u0)),
            _ => l1,
        }
    }

    fn advance(&mut self, wind: f64, tracked: &[TrackedEigenvalue]) {
        self.before_previous = std::mem::take(&mut self.previous);
        self.previous = tracked
            .iter()
            .map(|t| (t.branch, (wind, t.value)))
            .collect();
        self.previous_order = tracked.iter().map(|t| t.branch).collect();
    }
}

/// For each of `columns` columns, the row assigned to it by a minimum-cost assignment of the
/// rectangular `cost` matrix (rows × columns), or `None` if it gets no row.
pub(crate) fn assign_columns(cost: &[Vec<f64>], columns: usize) -> Vec<Option<usize>> {
    let rows = cost.len();
    let mut owner = vec![None; columns];
    if rows == 0 || columns == 0 {
        return owner;
    }
    if rows <= columns {
        for (row, col) in hungarian(cost, rows, columns).into_iter().enumerate() {
            owner[col] = Some(row);
        }
    } else {
        let transposed: Vec<Vec<f64>> = (0..columns)
            .map(|c| (0..rows).map(|r| cost[r][c]).collect())
            .collect();
        for (col, row) in hungarian(&transposed, columns, rows)
            .into_iter()
            .enumerate()
        {
            owner[col] = Some(row);
        }
    }
    owner
}

/// Minimum-cost assignment of each of `n` rows to a distinct column of `m ≥ n` columns
/// (Kuhn–Munkres with potentials, O(n² m)); returns the column of each row.
fn hungarian(cost: &[Vec<f64>], n: usize, m: usize) -> Vec<usize> {
    // 1-based arrays; index 0 is the virtual start.
    let mut u = vec![0.0; n + 1];
    let mut v = vec![0.0; m + 1];
    let mut row_of_col = vec![0usize; m + 1];
    let mut way = vec![0usize; m + 1];
    for row in 1..=n {
        row_of_col[0] = row;
        let mut col0 = 0;
        let mut min_to = vec![f64::INFINITY; m + 1];
        let mut used = vec![false; m + 1];
        loop {
            used[col0] = true;
            let row0 = row_of_col[col0];
            let mut delta = f64::INFINITY;
            let mut col1 = 0;
            for col in 1..=m {
                if used[col] {
                    continue;
                }
                let reduced = cost[row0 - 1][col - 1] - u[row0] - v[col];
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
    let mut col_of_row = vec![0; n];
    for col in 1..=m {
        if row_of_col[col] != 0 {
            col_of_row[row_of_col[col] - 1] = col - 1;
        }
    }
    col_of_row
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the assignment: the optimum is not the greedy choice here.
    #[test]
    fn hungarian_beats_greedy() {
        // Greedy takes (0,0) at cost 1 and then (1,1) at cost 10: total 11; optimum is 2+2.
        let cost = vec![vec![1.0, 2.0], vec![2.0, 10.0]];
        assert_eq!(assign_columns(&cost, 2), vec![Some(1), Some(0)]);
    }

    // Protects rectangular assignment: more members than branches leaves one unassigned.
    #[test]
    fn extra_member_gets_no_row() {
        let cost = vec![vec![5.0, 0.1, 3.0]];
        assert_eq!(assign_columns(&cost, 3), vec![None, Some(0), None]);
        let cost = vec![vec![5.0], vec![0.1], vec![3.0]];
        assert_eq!(assign_columns(&cost, 1), vec![Some(1)]);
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
            let tracked = tracker.track(u, &[a, b]);
            ids_at_end = tracked.iter().map(|t| t.branch).collect();
        }
        assert_eq!(ids_at_end, vec![0, 1]);
    }
}
