//! What the agreement tests share: the bridge from a `KernelEntry` (catalogue or
//! `assembler!`) to the quadrature reference of docs/model.md §6
//! ([`gallop_reference::ReferenceAssembler`]), seeded sampling of the parameter box of
//! docs/verification.md, and pinned inputs of the sample cable. Irvine roots come from
//! `gallop_model::trial::irvine_roots`; no formula of docs/model.md §5–6 is written here.
//!
//! These helpers serve tests: on a failure (a kernel that cannot run, a point outside the
//! box) they panic with a message, which is how a test reports it.

use gallop_kernels::{AeroCoefficients, KernelEntry, KernelInputs};
use gallop_model::section::{Curve, Section, SectionCurves};
use gallop_model::trial::{TrialSet, irvine_roots};
use gallop_model::{Air, Assembler, Cable, Case, Matrices, WindGrid};
use gallop_reference::ReferenceAssembler;
use rand::{Rng as _, SeedableRng};
use rand_chacha::ChaCha8Rng;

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

/// A source of the parameter box's draws: uniform numbers in [0, 1), from which the ranges
/// and choices follow. [`Rng`] is the seeded one; a property test supplies its own numbers
/// ([`Uniforms`]), so that a failing case shrinks parameter by parameter.
pub trait Draws {
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64;

    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Log-uniform in [lo, hi).
    fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
    }

    /// One of `items`, uniformly.
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        let i = (self.uniform() * items.len() as f64) as usize;
        &items[i.min(items.len() - 1)]
    }
}

/// A seeded generator of the parameter box's random draws (ChaCha8).
pub struct Rng(ChaCha8Rng);

impl Rng {
    /// The generator of seed `seed`: the same draws on every machine and run.
    pub fn seeded(seed: u64) -> Self {
        Rng(ChaCha8Rng::seed_from_u64(seed))
    }
}

impl Draws for Rng {
    fn uniform(&mut self) -> f64 {
        self.0.random::<f64>()
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.0.random_range(0..items.len())]
    }
}

/// Draws from a given list of numbers in [0, 1), in order (0.5 once the list is used up): the
/// draws of a property test.
pub struct Uniforms<'a>(pub std::slice::Iter<'a, f64>);

impl Draws for Uniforms<'_> {
    fn uniform(&mut self) -> f64 {
        self.0.next().copied().unwrap_or(0.5)
    }
}

/// How many uniform numbers [`random_case`] draws.
pub const CASE_DRAWS: usize = 17;

/// The trial sets the random cases draw from: the paper's two basic sets and catalogue sets
/// up to (4, 4), each in the catalogue (so the generated kernels run).
pub const RANDOM_TRIAL_SETS: [(&[&str], &[i64]); 5] = [
    (&["sym1"], &[1]),
    (&["anti1"], &[2]),
    (&["sym1", "anti1"], &[1, 2]),
    (&["sym1", "anti1", "sym2"], &[1, 2, 3]),
    (&["sym1", "anti1", "sym2", "anti2"], &[1, 2, 3, 4]),
];

/// A random valid case of the parameter box (docs/verification.md §2): span log-uniform in
/// 50–1000 m, sag 0.5–8 % of it, mass 0.3–5 kg/m, `EA` 1e6–1e9 N, `EI` and `GJ` 10–1e5 N m²
/// (log-uniform), diameter 10–50 mm, damping 0–2 %, `theta0` in ±90°, a random Fourier
/// section (drag `a0 + a2 cos 2α + a4 cos 4α` with `a0` 0.8–1.4, `|a2| ≤ 0.3`, `|a4| ≤ 0.1`,
/// so always positive; lift `b2 sin 2α + b4 sin 4α` with `|b2| ≤ 1.2`, `|b4| ≤ 0.6`), one of
/// [`RANDOM_TRIAL_SETS`], and a wind grid from 0 to 10–40 m/s with a step of 0.05–0.5 m/s.
pub fn random_case(rng: &mut impl Draws) -> Case {
    let span = rng.log_range(50.0, 1000.0);
    let cable = Cable {
        span,
        sag: span * rng.range(0.005, 0.08),
        mass: rng.range(0.3, 5.0),
        ea: rng.log_range(1e6, 1e9),
        ei: rng.log_range(10.0, 1e5),
        gj: rng.log_range(10.0, 1e5),
        diameter: rng.range(0.01, 0.05),
        damping: rng.range(0.0, 0.02),
        polar_inertia: None,
    };
    let drag = Curve::Fourier {
        cos: vec![
            rng.range(0.8, 1.4),
            0.0,
            rng.range(-0.3, 0.3),
            0.0,
            rng.range(-0.1, 0.1),
        ],
        sin: vec![],
    };
    let lift = Curve::Fourier {
        cos: vec![],
        sin: vec![0.0, rng.range(-1.2, 1.2), 0.0, rng.range(-0.6, 0.6)],
    };
    let section = Section {
        name: "random Fourier section".into(),
        theta0: rng.range(-90.0, 90.0).to_radians(),
        curves: SectionCurves::Analytic { drag, lift },
    };
    let (in_plane, out_of_plane) = *rng.pick(&RANDOM_TRIAL_SETS);
    let in_plane: Vec<String> = in_plane.iter().map(|s| s.to_string()).collect();
    let trial = TrialSet::from_case_fields(&in_plane, out_of_plane).expect("a catalogue set");
    let wind = WindGrid {
        from: 0.0,
        to: rng.range(10.0, 40.0),
        step: rng.range(0.05, 0.5),
    };
    Case {
        cable,
        air: Air::default(),
        section,
        trial,
        wind,
        path: None,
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
