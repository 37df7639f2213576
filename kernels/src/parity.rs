//! Parity about mid-span (docs/model.md §6): every trial function is even or odd under
//! `s → l − s`, and functions of opposite parity never couple in any Galerkin matrix.

/// Parity of a function `f` of the arc coordinate about mid-span `s = l/2`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Parity {
    /// `f(l − s) = f(s)`.
    Even,
    /// `f(l − s) = −f(s)`.
    Odd,
}

impl Parity {
    /// The parity of a product of a function of parity `self` with one of parity `other`.
    pub fn times(self, other: Parity) -> Parity {
        if self == other {
            Parity::Even
        } else {
            Parity::Odd
        }
    }

    /// The parity of the derivative `df/ds` of a function of parity `self`.
    pub fn derivative(self) -> Parity {
        match self {
            Parity::Even => Parity::Odd,
            Parity::Odd => Parity::Even,
        }
    }

    /// `"even"` or `"odd"`, as the description language writes it.
    pub fn as_str(self) -> &'static str {
        match self {
            Parity::Even => "even",
            Parity::Odd => "odd",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Parity::{Even, Odd};

    // Protects the algebra of parities the generator and the reference rely on.
    #[test]
    fn products_and_derivatives_follow_the_sign_rules() {
        assert_eq!(Even.times(Even), Even);
        assert_eq!(Odd.times(Odd), Even);
        assert_eq!(Even.times(Odd), Odd);
        assert_eq!(Even.derivative(), Odd);
        assert_eq!(Odd.derivative(), Even);
    }
}
