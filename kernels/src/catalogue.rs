//! The catalogue's entries (docs/generator.md): each generated kernel of the catalogue with
//! its trial set and its type-erased entry point, so a caller can pick a kernel by trial set
//! at run time.

use crate::inputs::KernelInputs;

/// A type-erased kernel: `(inputs, M, C, K, H)` with each matrix written row-major into a
/// slice of at least `N²` entries (docs/model.md §6), so a dynamic assembler can call any kernel.
pub type ErasedKernel = fn(&KernelInputs, &mut [f64], &mut [f64], &mut [f64], &mut [f64]);

/// A type-erased derivative kernel: `(inputs, tangent, M, C, K, H, dM, dC, dK, dH)`, the
/// matrices and their directional derivatives along `tangent`, each row-major into a slice of
/// at least `N²` entries.
pub type ErasedTangentKernel = fn(
    &KernelInputs,
    &KernelInputs,
    &mut [f64],
    &mut [f64],
    &mut [f64],
    &mut [f64],
    &mut [f64],
    &mut [f64],
    &mut [f64],
    &mut [f64],
);

/// One kernel of the catalogue (`codegen/catalogue.toml`): its name, its trial set and its
/// type-erased entry point.
#[derive(Debug, Clone, Copy)]
pub struct KernelEntry {
    /// The kernel's function name (also its file name under `src/kernels/`).
    pub name: &'static str,
    /// In-plane functions in row order (`"sym1"`, `"anti1"`, …), docs/model.md §5.
    pub in_plane: &'static [&'static str],
    /// Out-of-plane indices `k` of `w<k>`, in row order after the in-plane ones.
    pub out_of_plane: &'static [u32],
    /// The kernel, type-erased.
    pub kernel: ErasedKernel,
    /// The kernel with its directional derivatives, type-erased.
    pub tangent: ErasedTangentKernel,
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

    /// True when the kernel holds exactly these functions, in any order (docs/model.md §5 trial sets).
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

/// The catalogue kernel holding exactly these functions in any order (docs/model.md §5), if
/// any. `in_plane` are names `sym<j>`, `anti<j>`; `out_of_plane` the indices `k` of `w<k>`.
pub fn find_kernel(in_plane: &[&str], out_of_plane: &[u32]) -> Option<&'static KernelEntry> {
    crate::generated::CATALOGUE
        .iter()
        .find(|e| e.matches(in_plane, out_of_plane))
}
