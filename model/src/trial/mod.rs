//! Trial functions of docs/model.md §5: the eigenfunctions of the Hamiltonian problem
//! (`c_ij = 0`).
//!
//! This module names them ([`InPlane`], [`TrialFunction`], [`TrialSet`], their case-file
//! spelling, their parity about mid-span and the lowest-frequency set
//! [`TrialSet::first_by_frequency`]); its private parts find the Irvine roots of the symmetric
//! in-plane modes (`irvine`), give frequencies and values along the span (`functions`) and the
//! closed-form slave twist (`twist`).

mod functions;
mod irvine;
mod twist;

pub use functions::{omega, phi_v, phi_w, sym_root};
pub use irvine::{irvine_residual, irvine_root, irvine_roots, irvine_slope};
pub use twist::ClosedFormTwist;

use crate::validate::InvalidValue;
use gallop_kernels::MAX_SYM_INDEX;
use std::f64::consts::PI;
use std::fmt;
use thiserror::Error;

/// Largest index accepted for any trial function (`sym<j>`, `anti<j>`, `w<k>`).
pub const MAX_INDEX: u32 = 8;

/// An in-plane trial function (docs/model.md §5).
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
    /// `w<k>`: out-of-plane `sin(k pi s / l)` with its slave twist (docs/model.md §5), `k ≥ 1`.
    OutOfPlane(u32),
}

/// A trial set: in-plane functions then out-of-plane functions, in the case file's order
/// (docs/model.md §5). Fixed for a whole analysis.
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
    /// More functions in one plane than any assembler takes.
    #[error("`{field}` names {count} trial functions, but at most {max} per plane are supported")]
    TooMany {
        /// The case-file field.
        field: String,
        /// How many it names.
        count: usize,
        /// [`MAX_PER_PLANE`].
        max: usize,
    },
    /// The Irvine root could not be bracketed (it always can for finite positive `lambda²`).
    #[error(
        "the Irvine root of sym{index} could not be found for lambda² = {}",
        crate::validate::number(*lambda2)
    )]
    Root {
        /// `j` of `sym<j>`.
        index: u32,
        /// Irvine's parameter.
        lambda2: f64,
    },
    /// A physical input of a trial function that is not finite or out of its range.
    #[error(transparent)]
    BadInput(InvalidValue),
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

    /// Names in matrix order (`"sym1"`, `"w1"`, …), as docs/cli.md's `trial` key.
    pub fn names(&self) -> Vec<String> {
        self.functions().iter().map(|f| f.to_string()).collect()
    }
}

impl InPlane {
    /// Parses `sym<j>` or `anti<j>` (docs/model.md §5); `field` names the case-file field in errors.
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
pub(crate) fn checked_index(index: i64, field: &str) -> Result<u32, TrialError> {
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

/// Most trial functions per plane: the size of the largest Galerkin sets the assemblers take
/// (the catalogue's and the reference's `(8, 8)`).
pub const MAX_PER_PLANE: usize = 8;

impl TrialSet {
    /// Builds a set from the case-file fields `galerkin.in_plane` (names `sym<j>`, `anti<j>`)
    /// and `galerkin.out_of_plane` (indices `k` of `w<k>`) (docs/model.md §5, docs/case-files.md): each plane
    /// non-empty, at most [`MAX_PER_PLANE`] functions each, no repeats, indices in
    /// `1..=MAX_INDEX`.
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
        for (field, count) in [(IN, in_plane.len()), (OUT, out_of_plane.len())] {
            if count > MAX_PER_PLANE {
                return Err(TrialError::TooMany {
                    field: field.into(),
                    count,
                    max: MAX_PER_PLANE,
                });
            }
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

    /// The paper's basic trial set {sym1; w1} (docs/model.md §5), the case-file default.
    pub fn basic() -> TrialSet {
        TrialSet {
            in_plane: vec![InPlane::Sym(1)],
            out_of_plane: vec![1],
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Parity and trial-set helpers (docs/model.md §5, §6)
// ---------------------------------------------------------------------------------------------

pub use gallop_kernels::Parity;

impl InPlane {
    /// Parity about mid-span (docs/model.md §6): `sym<j>` even, `anti<j>` odd.
    pub fn parity(&self) -> Parity {
        match self {
            InPlane::Sym(_) => Parity::Even,
            InPlane::Anti(_) => Parity::Odd,
        }
    }
}

impl TrialFunction {
    /// Parity about mid-span (docs/model.md §6): `sym<j>` even, `anti<j>` odd, `w<k>` (and its twist)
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
    /// "First `m`, first `n`" (docs/model.md §5): the `m` lowest-frequency in-plane functions at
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
