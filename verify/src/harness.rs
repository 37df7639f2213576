//! What the agreement tests share: the bridge from a `KernelEntry` (catalogue or
//! `assembler!`) to the quadrature reference of docs/model.md §6
//! ([`gallop_reference::ReferenceAssembler`]), seeded sampling of the parameter box of
//! docs/verification.md, and pinned inputs of the sample cable. Irvine roots come from
//! `gallop_model::trial::irvine_roots`; no formula of docs/model.md §5–6 is written here.
//!
//! These helpers serve tests: on a failure (a kernel that cannot run, a point outside the
//! box) they panic with a message, which is how a test reports it.

use gallop_kernels::{AeroCoefficients, KernelEntry, KernelInputs};
use gallop_model::trial::{TrialSet, irvine_roots};
use gallop_model::{Assembler, Matrices};
use gallop_reference::ReferenceAssembler;

/// The trial set of `entry`, in the entry's row order.
pub fn trial_of(entry: &KernelEntry) -> TrialSet {
    let in_plane: Vec<String> = entry.in_plane.iter().map(|s| s.to_string()).collect();
    let out_of_plane: Vec<i64> = entry.out_of_plane.iter().map(|&k| i64::from(k)).collect();
    TrialSet::from_case_fields(&in_plane, &out_of_plane).expect("a valid trial set")
}

/// Runs a kernel through its type-erased entry point: `M, C, K, H` row-major.
pub fn kernel_matrices(entry: &KernelEntry, inputs: &KernelInputs) -> [Vec<f64>; 4] {
    let n = entry.dim();
    let mut out: [Vec<f64>; 4] = std::array::from_fn(|_| vec![f64::NAN; n * n]);
    let [m, c, k, h] = &mut out;
    entry
        .assemble_row_major(inputs, m, c, k, h)
        .expect("slices of N² entries");
    out
}

/// `M, C, K, H` row-major, from matrices of the model's `Assembler` trait.
pub fn row_major(mats: &Matrices) -> [Vec<f64>; 4] {
    let n = mats.dim();
    [&mats.m, &mats.c, &mats.k, &mats.h].map(|mat| {
        (0..n)
            .flat_map(|i| (0..n).map(move |j| mat[(i, j)]))
            .collect()
    })
}

/// `M, C, K, H` of docs/model.md §6 for `entry`'s trial set by the quadrature reference (default
/// tolerance 1e-13), row-major in the entry's order.
pub fn reference_matrices(entry: &KernelEntry, inputs: &KernelInputs) -> [Vec<f64>; 4] {
    let reference = ReferenceAssembler::new(trial_of(entry))
        .assemble(inputs)
        .expect("the reference assembles every point the tests use");
    row_major(&reference)
}

/// Largest `|a − b|` over a matrix relative to its largest `|b|` (the criterion of docs/verification.md §2).
/// Any non-finite value counts as an infinite error.
pub fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    if a.iter().chain(b).any(|x| !x.is_finite()) {
        return f64::INFINITY;
    }
    let scale = b.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
    let err = a
        .iter()
        .zip(b)
        .fold(0.0_f64, |e, (x, y)| e.max((x - y).abs()));
    if scale == 0.0 { err } else { err / scale }
}

/// A seeded SplitMix64 generator (no dependency).
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Log-uniform in [lo, hi).
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
    }
}

/// Kernel inputs of a cable at no-wind-like state `(l, d0, m, EA, EI, GJ)` with the given
/// aerodynamic coefficients: `T = m g l²/(8 d0)`, `kappa = 8 d0/l²`, roots for `lambda²`.
pub fn cable_inputs(
    l: f64,
    d0: f64,
    mass: f64,
    ea: f64,
    ei: f64,
    gj: f64,
    aero: AeroCoefficients,
) -> KernelInputs {
    let tension = mass * 9.81 * l * l / (8.0 * d0);
    let kappa = 8.0 * d0 / (l * l);
    let lambda2 = ea * (kappa * l).powi(2) / tension;
    KernelInputs {
        span: l,
        mass,
        tension,
        ea,
        ei,
        gj,
        kappa,
        damping: 0.0044,
        aero,
        sym_roots: irvine_roots(lambda2).expect("lambda² of a box point is finite and positive"),
    }
}

/// A random point of the parameter box (docs/verification.md §2) (aerodynamic coefficients of the size `½ rho U² D`
/// gives for `U ≤ 40`, `D ≤ 0.05`).
pub fn random_inputs(rng: &mut Rng) -> KernelInputs {
    let l = rng.log_range(50.0, 1000.0);
    let d0 = l * rng.range(0.005, 0.08);
    let mut coefficient = |scale: f64| rng.range(-scale, scale);
    let aero = AeroCoefficients {
        c2th: coefficient(50.0),
        c2v: coefficient(1.0),
        c2w: coefficient(1.0),
        c3th: coefficient(50.0),
        c3v: coefficient(1.0),
        c3w: coefficient(1.0),
    };
    let mass = rng.range(0.3, 5.0);
    let ea = rng.log_range(1e6, 1e9);
    let ei = rng.log_range(10.0, 1e5);
    let gj = rng.log_range(10.0, 1e5);
    cable_inputs(l, d0, mass, ea, ei, gj, aero)
}

/// `lambda²` (-) of the sample cable at U = 7.3 m/s, CS1-like, as the independent values of
/// `tests/reference/cs1-basic.json` give it.
pub const SAMPLE_LAMBDA2: f64 = 40.03473632877593;

/// `b_1` (-) of the sample cable as `tests/reference/cs1-basic.json` gives it.
pub const SAMPLE_B1: f64 = 6.312560667347222;

/// The sample cable of the paper at U = 7.3 m/s, CS1-like (values of
/// `tests/reference/cs1-basic.json`; `b_1` pinned to the file's, the roots beyond it from its
/// `lambda²`).
pub fn sample_cable_inputs() -> KernelInputs {
    let mut sym_roots = irvine_roots(SAMPLE_LAMBDA2).expect("lambda² of the sample cable");
    sym_roots[0] = SAMPLE_B1;
    KernelInputs {
        span: 267.0,
        mass: 1.8,
        tension: 25398.379736486604,
        ea: 29.7e6,
        ei: 2100.0,
        gj: 159.0,
        kappa: 0.0006929980400360037,
        damping: 0.0044,
        aero: AeroCoefficients {
            c2th: -1.4387042975987725,
            c2v: 0.04581991153857183,
            c2w: -0.0032394331129572906,
            c3th: -0.15945956585534873,
            c3v: 0.04383820683948181,
            c3w: -0.3009563466072213,
        },
        sym_roots,
    }
}
