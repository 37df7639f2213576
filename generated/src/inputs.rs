//! The runtime inputs of every Galerkin kernel (SPEC §5–6), shared by the generated kernels and
//! the quadrature reference assembler: the two share *inputs*, never formulas.

/// Largest index `j` of a symmetric in-plane function `sym<j>` whose Irvine root a
/// [`KernelInputs`] carries.
pub const MAX_SYM_INDEX: usize = 8;

/// Linearised aerodynamic coefficients of Appendix B (SPEC §4), at one wind speed.
///
/// `c2*` act on the in-plane equation (along `abar2`), `c3*` on the out-of-plane equation
/// (along `abar3`); `*th` multiply the twist `theta` (N/m per rad), `*v`, `*w` the velocities
/// `v̇`, `ẇ` (N s/m²).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroCoefficients {
    /// `c_{2θ}` (N/m per rad).
    pub c2th: f64,
    /// `c_{2v}` (N s/m²).
    pub c2v: f64,
    /// `c_{2w}` (N s/m²).
    pub c2w: f64,
    /// `c_{3θ}` (N/m per rad).
    pub c3th: f64,
    /// `c_{3v}` (N s/m²).
    pub c3v: f64,
    /// `c_{3w}` (N s/m²).
    pub c3w: f64,
}

/// Everything a Galerkin kernel needs at one wind speed (SPEC §3, §5, §6), in SI units.
///
/// The trial functions are fixed by the kernel (or the assembler); their runtime roots are
/// carried here: `sym_roots[j - 1]` is the Irvine root `b` of `sym<j>` (SPEC §5), and entries
/// for indices a trial set does not use may hold anything finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KernelInputs {
    /// Span (chord length) `l` (m).
    pub span: f64,
    /// Mass per unit length `m`, ice included (kg/m).
    pub mass: f64,
    /// Prestress `T` of the reference state (N).
    pub tension: f64,
    /// Axial stiffness `EA` (N).
    pub ea: f64,
    /// Bending stiffness `EI` (N m²).
    pub ei: f64,
    /// Torsional stiffness `GJ` (N m²).
    pub gj: f64,
    /// Curvature `kappa = p / T` of the reference state (1/m).
    pub kappa: f64,
    /// Modal structural damping ratio `xi` of every mode (-).
    pub damping: f64,
    /// Aerodynamic coefficients of Appendix B at this wind speed.
    pub aero: AeroCoefficients,
    /// Irvine roots `b_j`, `j = 1..=MAX_SYM_INDEX` (-), of `tan(b/2) = b/2 − (4/λ²)(b/2)³`.
    pub sym_roots: [f64; MAX_SYM_INDEX],
}
