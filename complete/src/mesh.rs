//! The graded mesh of the complete-model solver (docs/model.md §8): elements clustered at both
//! supports to resolve the bending boundary layers, whose decay length is `sqrt(EI/T)`
//! (≈ 0.29 m on the 267 m sample cable).

use super::CompleteError;

/// How the span is divided into Hermite elements (docs/model.md §8): starting at each support with an
/// element of `first_element` boundary-layer lengths `sqrt(EI/T)`, each next element is
/// `growth` times longer, until the elements reach `max_element` times the span; the middle is
/// uniform. The mesh is symmetric about mid-span, so the parity of the modes is kept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Length of the element at each support, in boundary-layer lengths `sqrt(EI/T)` (-).
    pub first_element: f64,
    /// Ratio of the lengths of consecutive elements in the graded zones (-), `> 1`.
    pub growth: f64,
    /// Largest element length, as a fraction of the span (-).
    pub max_element: f64,
}

impl Default for Grid {
    /// The grid used unless another is asked for: first element `sqrt(EI/T)/16`, growth 1.2,
    /// largest element `l/128`.
    fn default() -> Self {
        Grid {
            first_element: 0.0625,
            growth: 1.2,
            max_element: 1.0 / 128.0,
        }
    }
}

/// Most elements a mesh may have (a guard against a mistyped grid).
pub const MAX_ELEMENTS: usize = 200_000;

impl Grid {
    /// The next finer grid of a convergence study: half the first and largest element and the
    /// square root of the growth, so every element is split in about two.
    pub fn refined(&self) -> Grid {
        Grid {
            first_element: 0.5 * self.first_element,
            growth: self.growth.sqrt(),
            max_element: 0.5 * self.max_element,
        }
    }

    /// Checks the three parameters, naming the one at fault.
    pub fn validate(&self) -> Result<(), CompleteError> {
        let bad = |field: &'static str, value: f64, reason: &'static str| {
            Err(CompleteError::BadGrid {
                field,
                value,
                reason,
            })
        };
        if !(self.first_element.is_finite() && self.first_element > 0.0) {
            return bad(
                "first_element",
                self.first_element,
                "a finite positive number",
            );
        }
        if !(self.growth.is_finite() && self.growth > 1.0) {
            return bad("growth", self.growth, "a finite number above 1");
        }
        if !(self.max_element.is_finite() && self.max_element > 0.0 && self.max_element <= 0.5) {
            return bad("max_element", self.max_element, "a number in (0, 0.5]");
        }
        Ok(())
    }

    /// The node abscissae `0 = s_0 < … < s_N = l` (m) for span `span` (m) and boundary-layer
    /// length `layer` = `sqrt(EI/T)` (m).
    pub fn nodes(&self, span: f64, layer: f64) -> Result<Vec<f64>, CompleteError> {
        self.validate()?;
        let half = 0.5 * span;
        let h_max = (self.max_element * span).min(half);
        let mut sizes = Vec::new();
        let mut h = (self.first_element * layer).min(h_max);
        let mut covered = 0.0;
        while h < h_max && covered + h < half {
            sizes.push(h);
            covered += h;
            h *= self.growth;
            if sizes.len() > MAX_ELEMENTS {
                return Err(CompleteError::TooManyElements {
                    limit: MAX_ELEMENTS,
                });
            }
        }
        let rest = half - covered;
        let uniform = (rest / h_max).ceil().max(1.0);
        if uniform > MAX_ELEMENTS as f64 {
            return Err(CompleteError::TooManyElements {
                limit: MAX_ELEMENTS,
            });
        }
        let uniform = uniform as usize;
        sizes.extend(std::iter::repeat_n(rest / uniform as f64, uniform));
        let mut nodes = Vec::with_capacity(2 * sizes.len() + 1);
        nodes.push(0.0);
        let mut s = 0.0;
        for &h in &sizes {
            s += h;
            nodes.push(s);
        }
        // Mid-span exactly, then the mirror image.
        let mid = nodes.len() - 1;
        nodes[mid] = half;
        for i in (0..mid).rev() {
            nodes.push(span - nodes[i]);
        }
        let last = nodes.len() - 1;
        nodes[last] = span;
        Ok(nodes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the mesh: symmetric, increasing, first element as asked, ends exactly at 0 and l.
    #[test]
    fn graded_mesh_is_symmetric_and_starts_with_the_asked_element() {
        let grid = Grid::default();
        let (span, layer) = (267.0, 0.29);
        let nodes = grid.nodes(span, layer).expect("valid grid");
        assert_eq!(nodes[0], 0.0);
        assert_eq!(*nodes.last().expect("nodes"), span);
        assert!((nodes[1] - grid.first_element * layer).abs() < 1e-15);
        let n = nodes.len();
        for i in 0..n {
            assert!((nodes[i] + nodes[n - 1 - i] - span).abs() < 1e-9);
            if i > 0 {
                assert!(nodes[i] > nodes[i - 1]);
            }
        }
        let largest = nodes.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        assert!(largest <= span / 128.0 + 1e-12);
    }

    // Protects the grid checks: a growth ≤ 1 would never reach the interior size.
    #[test]
    fn a_growth_of_one_is_refused_naming_the_field() {
        let grid = Grid {
            growth: 1.0,
            ..Grid::default()
        };
        let message = grid.nodes(267.0, 0.29).expect_err("refused").to_string();
        assert!(message.contains("growth"), "{message}");
    }
}
