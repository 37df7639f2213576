//! The `Assembler` trait and the Galerkin matrices it produces (docs/model.md §6).

use crate::trial::TrialSet;
use crate::validate::InvalidValue;
use gallop_kernels::KernelInputs;
use nalgebra::DMatrix;
use thiserror::Error;

/// The Galerkin matrices of eq. (28) in this project's *positive* convention (docs/model.md §6):
/// `M q̈ + C q̇ + (K + H) q = 0`, with `M`, `K` positive definite.
///
/// Rows and columns follow the trial set's order: in-plane functions first, each plane as
/// listed. `C` includes the modal structural damping `2 xi sqrt(M_ii K_ii)` on its diagonal;
/// `H` (the circulatory matrix) is kept separate so analyses can drop it.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// Mass matrix `M` (kg, per unit generalised coordinate).
    pub m: DMatrix<f64>,
    /// Damping matrix `C`, aerodynamic plus structural (N s/m).
    pub c: DMatrix<f64>,
    /// Structural stiffness matrix `K` (N/m).
    pub k: DMatrix<f64>,
    /// Circulatory (twist) matrix `H` (N/m).
    pub h: DMatrix<f64>,
}

impl Matrices {
    /// Zero matrices of size `n × n`.
    pub fn zeros(n: usize) -> Self {
        Self {
            m: DMatrix::zeros(n, n),
            c: DMatrix::zeros(n, n),
            k: DMatrix::zeros(n, n),
            h: DMatrix::zeros(n, n),
        }
    }

    /// The number of generalised coordinates `m + n`.
    pub fn dim(&self) -> usize {
        self.m.nrows()
    }

    /// Makes all four matrices `n × n` zeros unless they already are `n × n` (then they are
    /// left as they are, no allocation): what an [`Assembler::assemble_into`] does first.
    pub fn ensure_size(&mut self, n: usize) {
        if [&self.m, &self.c, &self.k, &self.h]
            .iter()
            .any(|x| x.shape() != (n, n))
        {
            *self = Matrices::zeros(n);
        }
    }

    /// Makes `self` a copy of `other` (docs/model.md §6 matrices), reusing its storage: no
    /// allocation when both already have the same size (a sweep's per-wind loop).
    pub fn copy_from(&mut self, other: &Matrices) {
        let pairs = [
            (&mut self.m, &other.m),
            (&mut self.c, &other.c),
            (&mut self.k, &other.k),
            (&mut self.h, &other.h),
        ];
        for (mine, theirs) in pairs {
            if mine.shape() == theirs.shape() {
                mine.copy_from(theirs);
            } else {
                mine.clone_from(theirs);
            }
        }
    }
}

/// An error of an assembler.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum AssembleError {
    /// The assembler cannot provide this trial set.
    #[error("the {assembler} assembler cannot provide the trial set {trial}: {reason}")]
    Unsupported {
        /// Which assembler.
        assembler: String,
        /// The trial set, as written in a case file.
        trial: String,
        /// Why, and what to do instead.
        reason: String,
    },
    /// An input was not finite or out of range.
    #[error(transparent)]
    BadInput(#[from] InvalidValue),
    /// A numerical procedure of the assembler did not converge.
    #[error("the {assembler} assembler did not converge: {what}")]
    NoConvergence {
        /// Which assembler.
        assembler: String,
        /// What did not converge.
        what: String,
    },
}

/// Something that turns [`KernelInputs`] into the Galerkin [`Matrices`] of one fixed trial set
/// (docs/model.md §6): the quadrature reference (`gallop-verify`) or a generated kernel.
pub trait Assembler {
    /// A short name for reports (`"reference"`, `"generated"`).
    fn name(&self) -> &str;

    /// The trial set this assembler was built for; rows and columns follow its order.
    fn trial(&self) -> &TrialSet;

    /// Assembles into `out`, which must already have the size of the trial set (no
    /// allocation needed in a sweep loop).
    fn assemble_into(&self, inputs: &KernelInputs, out: &mut Matrices)
    -> Result<(), AssembleError>;

    /// The matrices at `inputs` into `out` and their exact directional derivatives along
    /// `tangent` (a rate of every input) into `d_out`, both sized for the trial set, where
    /// this assembler has them (the generated kernels' derivative kernels, docs/generator.md);
    /// `None` where it does not, and a caller differentiates otherwise.
    fn assemble_tangent_into(
        &self,
        inputs: &KernelInputs,
        tangent: &KernelInputs,
        out: &mut Matrices,
        d_out: &mut Matrices,
    ) -> Option<Result<(), AssembleError>> {
        let _ = (inputs, tangent, out, d_out);
        None
    }

    /// Assembles into fresh matrices.
    fn assemble(&self, inputs: &KernelInputs) -> Result<Matrices, AssembleError> {
        let mut out = Matrices::zeros(self.trial().len());
        self.assemble_into(inputs, &mut out)?;
        Ok(out)
    }
}
