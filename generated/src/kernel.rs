//! The output type of every generated kernel and its catalogue entry (SPEC §6).

use crate::inputs::KernelInputs;
use nalgebra::SMatrix;

/// The Galerkin matrices of one generated kernel, in the *positive* convention of SPEC §6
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
/// (SPEC §6), each once; every other entry must already be zero. Implemented by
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

/// Four row-major `N × N` slices (the layout of [`ErasedKernel`]), zeroed when the sink is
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
    /// `n²`: callers go through [`KernelEntry::assemble_row_major`], which checks first.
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

/// A type-erased kernel: `(inputs, M, C, K, H)` with each matrix written row-major into a
/// slice of at least `N²` entries (SPEC §6), so a dynamic assembler can call any kernel.
pub type ErasedKernel = fn(&KernelInputs, &mut [f64], &mut [f64], &mut [f64], &mut [f64]);

/// One kernel of the catalogue (`generated/catalogue.toml`): its name, its trial set and its
/// type-erased entry point.
#[derive(Debug, Clone, Copy)]
pub struct KernelEntry {
    /// The kernel's function name (also its file name under `src/kernels/`).
    pub name: &'static str,
    /// In-plane functions in row order (`"sym1"`, `"anti1"`, …), SPEC §5.
    pub in_plane: &'static [&'static str],
    /// Out-of-plane indices `k` of `w<k>`, in row order after the in-plane ones.
    pub out_of_plane: &'static [u32],
    /// The kernel, type-erased.
    pub kernel: ErasedKernel,
}

/// The slices given to [`KernelEntry::assemble_row_major`] are too short for the kernel.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SliceTooShort {
    /// Entries needed in each slice (`N²`).
    pub needed: usize,
    /// The length of the shortest slice given.
    pub given: usize,
}

impl std::fmt::Display for SliceTooShort {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "each matrix slice needs {} entries but one has only {}",
            self.needed, self.given
        )
    }
}

impl std::error::Error for SliceTooShort {}

impl KernelEntry {
    /// `N = m + n`, the number of generalised coordinates.
    pub fn dim(&self) -> usize {
        self.in_plane.len() + self.out_of_plane.len()
    }

    /// True when the kernel holds exactly these functions, in any order (SPEC §5 trial sets).
    pub fn matches(&self, in_plane: &[&str], out_of_plane: &[u32]) -> bool {
        same_elements(self.in_plane, in_plane) && same_elements(self.out_of_plane, out_of_plane)
    }

    /// Runs the kernel into row-major slices of at least `N²` entries each.
    pub fn assemble_row_major(
        &self,
        inputs: &KernelInputs,
        m: &mut [f64],
        c: &mut [f64],
        k: &mut [f64],
        h: &mut [f64],
    ) -> Result<(), SliceTooShort> {
        let needed = self.dim() * self.dim();
        let given = m.len().min(c.len()).min(k.len()).min(h.len());
        if given < needed {
            return Err(SliceTooShort { needed, given });
        }
        (self.kernel)(inputs, m, c, k, h);
        Ok(())
    }
}

/// Same elements, any order, no repeats assumed (trial sets have none).
fn same_elements<T: PartialEq>(a: &[T], b: &[T]) -> bool {
    a.len() == b.len() && a.iter().all(|x| b.contains(x))
}
