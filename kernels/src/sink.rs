//! Where a kernel writes its matrices (docs/model.md §6): the typed output [`KernelMatrices`]
//! and the [`EntrySink`] every generated kernel writes its nonzero entries through.

use nalgebra::SMatrix;

/// The Galerkin matrices of one generated kernel, in the *positive* convention of docs/model.md §6
/// (`M q̈ + C q̇ + (K + H) q = 0`), `N = m + n`, rows and columns in the kernel's trial order
/// (in-plane first). `c` includes the modal structural damping `2 xi sqrt(M_ii K_ii)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KernelMatrices<const N: usize> {
    /// Mass matrix `M` (kg).
    pub m: SMatrix<f64, N, N>,
    /// Damping matrix `C`, aerodynamic plus structural (N s/m).
    pub c: SMatrix<f64, N, N>,
    /// Structural stiffness matrix `K` (N/m).
    pub k: SMatrix<f64, N, N>,
    /// Circulatory (twist) matrix `H` (N/m).
    pub h: SMatrix<f64, N, N>,
}

impl<const N: usize> KernelMatrices<N> {
    /// All four matrices zero.
    pub fn zeros() -> Self {
        Self {
            m: SMatrix::zeros(),
            c: SMatrix::zeros(),
            k: SMatrix::zeros(),
            h: SMatrix::zeros(),
        }
    }
}

/// Where a generated kernel writes the structurally nonzero entries of `M, C, K, H`
/// (docs/model.md §6), each once; every other entry must already be zero. Implemented by
/// [`KernelMatrices`] (the typed kernels) and [`RowMajorSink`] (the type-erased entry points),
/// so a kernel writes straight into its caller's storage without an intermediate copy.
pub trait EntrySink {
    /// `M[i, j] = value`.
    fn m(&mut self, i: usize, j: usize, value: f64);
    /// `C[i, j] = value`.
    fn c(&mut self, i: usize, j: usize, value: f64);
    /// `K[i, j] = value`.
    fn k(&mut self, i: usize, j: usize, value: f64);
    /// `H[i, j] = value`.
    fn h(&mut self, i: usize, j: usize, value: f64);
}

impl<const N: usize> EntrySink for KernelMatrices<N> {
    fn m(&mut self, i: usize, j: usize, value: f64) {
        self.m[(i, j)] = value;
    }
    fn c(&mut self, i: usize, j: usize, value: f64) {
        self.c[(i, j)] = value;
    }
    fn k(&mut self, i: usize, j: usize, value: f64) {
        self.k[(i, j)] = value;
    }
    fn h(&mut self, i: usize, j: usize, value: f64) {
        self.h[(i, j)] = value;
    }
}

/// Four row-major `N × N` slices (the layout of [`crate::ErasedKernel`]), zeroed when the sink is
/// made, that a kernel writes its nonzero entries into.
#[derive(Debug)]
pub struct RowMajorSink<'a> {
    n: usize,
    m: &'a mut [f64],
    c: &'a mut [f64],
    k: &'a mut [f64],
    h: &'a mut [f64],
}

impl<'a> RowMajorSink<'a> {
    /// The first `n²` entries of each slice, set to zero. Panics when a slice is shorter than
    /// `n²`: callers go through [`crate::KernelEntry::assemble_row_major`], which checks first.
    pub fn new(
        n: usize,
        m: &'a mut [f64],
        c: &'a mut [f64],
        k: &'a mut [f64],
        h: &'a mut [f64],
    ) -> Self {
        let len = n * n;
        let (m, c, k, h) = (&mut m[..len], &mut c[..len], &mut k[..len], &mut h[..len]);
        for slice in [&mut *m, &mut *c, &mut *k, &mut *h] {
            slice.fill(0.0);
        }
        Self { n, m, c, k, h }
    }
}

impl EntrySink for RowMajorSink<'_> {
    fn m(&mut self, i: usize, j: usize, value: f64) {
        self.m[i * self.n + j] = value;
    }
    fn c(&mut self, i: usize, j: usize, value: f64) {
        self.c[i * self.n + j] = value;
    }
    fn k(&mut self, i: usize, j: usize, value: f64) {
        self.k[i * self.n + j] = value;
    }
    fn h(&mut self, i: usize, j: usize, value: f64) {
        self.h[i * self.n + j] = value;
    }
}
