//! The check of a compiled kernel against the description reference
//! ([`crate::description_reference`]) at seeded points of the parameter box and at
//! near-singular points (docs/verification.md §1–2): `regen --verify` runs it on every catalogue
//! kernel, and a crate that compiles its own kernels with `assembler!` runs it in one call,
//! [`verify_source`], on the `NAME_source()` the macro emits beside each kernel.
//!
//! The measure is the one of every agreement test of this project: per matrix, the largest
//! `|kernel − reference|` over the largest `|reference|` entry of that matrix (the absolute
//! difference where the reference matrix is zero).

use crate::description_reference::DescriptionReference;
use crate::error::Diagnostic;
use crate::ir::{KernelSpec, MATRICES, Model};
use crate::parse::MacroInput;
use crate::{STANDARD_DESCRIPTION, STANDARD_DESCRIPTION_PATH, load_model};
use gallop_kernels::{AeroCoefficients, ErasedKernel, KernelInputs, MAX_SYM_INDEX};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// The agreement every kernel must reach: `1e-10` of its matrix's largest entry.
pub const TOLERANCE: f64 = 1e-10;

/// How many points and which seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerifyOptions {
    /// Points per kernel: the near-singular points of [`near_singular_points`] first (as many
    /// as fit), then seeded points of the box.
    pub points: usize,
    /// Seed of the box points (ChaCha8).
    pub seed: u64,
}

impl Default for VerifyOptions {
    fn default() -> Self {
        VerifyOptions {
            points: 100,
            seed: 2026,
        }
    }
}

/// The worst disagreement of one matrix over the points.
#[derive(Debug, Clone, PartialEq)]
pub struct Worst {
    /// `|kernel − reference| / max |reference|` (absolute where the reference is zero).
    pub error: f64,
    /// Row of the worst entry.
    pub row: usize,
    /// Column of the worst entry.
    pub col: usize,
    /// The point (index into the points checked) and what it is.
    pub point: usize,
    /// The kernel's entry there.
    pub kernel: f64,
    /// The reference's entry there.
    pub reference: f64,
}

/// The outcome of checking one kernel.
#[derive(Debug, Clone, PartialEq)]
pub struct KernelCheck {
    /// The kernel's name.
    pub kernel: String,
    /// `(m, n)`.
    pub size: (usize, usize),
    /// The points checked.
    pub points: Vec<Point>,
    /// Per matrix (`M, C, K, H`), the worst entry.
    pub worst: [Worst; 4],
}

impl KernelCheck {
    /// The largest error over the four matrices.
    pub fn worst_error(&self) -> f64 {
        self.worst.iter().map(|w| w.error).fold(0.0, f64::max)
    }

    /// True when every matrix is within [`TOLERANCE`].
    pub fn passes(&self) -> bool {
        self.worst_error() <= TOLERANCE
    }

    /// `M[0, 1]: kernel … reference … (error …) at <point>` for the worst matrix.
    pub fn describe_worst(&self) -> String {
        let (mi, w) = self
            .worst
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.error.total_cmp(&b.1.error))
            .expect("four matrices");
        format!(
            "{}[{}, {}]: kernel {:e}, reference {:e} (error {:.2e} of the largest entry) at {}",
            MATRICES[mi], w.row, w.col, w.kernel, w.reference, w.error, self.points[w.point].label
        )
    }
}

/// One point of the check: its inputs and what it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// `box #12`, `q l = 1e-6`, ….
    pub label: String,
    /// The inputs.
    pub inputs: KernelInputs,
}

/// Checks the row-major `kernel` (the `NAME_row_major` of a generated kernel) against the
/// description reference of `spec` in `model`.
pub fn verify_kernel(
    model: &Model,
    spec: &KernelSpec,
    kernel: ErasedKernel,
    options: &VerifyOptions,
) -> Result<KernelCheck, Diagnostic> {
    let reference = DescriptionReference::of_spec(model, spec.clone())?;
    let n = spec.dim();
    let points = points(options);
    let mut worst: [Worst; 4] = std::array::from_fn(|_| Worst {
        error: 0.0,
        row: 0,
        col: 0,
        point: 0,
        kernel: 0.0,
        reference: 0.0,
    });
    let mut generated: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; n * n]);
    for (pi, point) in points.iter().enumerate() {
        let expected = reference
            .assemble(&point.inputs)
            .map_err(|e| Diagnostic::plain(format!("at {}: {e}", point.label)))?;
        for g in &mut generated {
            g.fill(0.0);
        }
        let [m, c, k, h] = &mut generated;
        kernel(&point.inputs, m, c, k, h);
        for (mi, w) in worst.iter_mut().enumerate() {
            let (got, want) = (&generated[mi], &expected.entries[mi]);
            let scale = want.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for (e, (g, r)) in got.iter().zip(want).enumerate() {
                let diff = (g - r).abs();
                let error = if scale > 0.0 { diff / scale } else { diff };
                if error.is_nan() || error > w.error {
                    *w = Worst {
                        error: if error.is_nan() { f64::INFINITY } else { error },
                        row: e / n,
                        col: e % n,
                        point: pi,
                        kernel: *g,
                        reference: *r,
                    };
                }
            }
        }
    }
    Ok(KernelCheck {
        kernel: spec.name.clone(),
        size: (spec.in_plane_count, n - spec.in_plane_count),
        points,
        worst,
    })
}

/// Checks a kernel compiled by `assembler!` in another crate: `source` is the kernel's
/// `NAME_source()` (the macro input of that kernel: its description and its `kernel` line),
/// `kernel` its `NAME_row_major`.
pub fn verify_source(
    source: &str,
    kernel: ErasedKernel,
    options: &VerifyOptions,
) -> Result<KernelCheck, Diagnostic> {
    let input: MacroInput = syn::parse_str(source)?;
    let model = match input.description {
        Some(d) => crate::ir::resolve(d)?,
        None => load_model(STANDARD_DESCRIPTION).map_err(|d| {
            Diagnostic::plain(format!(
                "the standard description {STANDARD_DESCRIPTION_PATH} is invalid: {}",
                d.message
            ))
        })?,
    };
    let [request] = input.kernels.as_slice() else {
        return Err(Diagnostic::plain(
            "a kernel source holds exactly one `kernel` line",
        ));
    };
    let spec = crate::ir::resolve_request(&model, request)?;
    verify_kernel(&model, &spec, kernel, options)
}

/// The points of a check: [`near_singular_points`] first (at most `points` of them), then
/// seeded box points up to `points` in all.
pub fn points(options: &VerifyOptions) -> Vec<Point> {
    let mut out: Vec<Point> = near_singular_points()
        .into_iter()
        .take(options.points)
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let mut i = 0;
    while out.len() < options.points {
        out.push(Point {
            label: format!("box point #{i} (seed {})", options.seed),
            inputs: box_point(&mut rng),
        });
        i += 1;
    }
    out
}

/// The interval the Irvine root `b_j` sweeps as `lambda²` goes from 0 to infinity
/// (docs/model.md §5): from `(2j − 1) pi` up to twice the `j`-th positive root of
/// `tan x = x`, just below `(2j + 1) pi`.
fn root_interval(j: usize) -> (f64, f64) {
    let x = (j as f64 + 0.5) * PI;
    // tan x = x near (j + 1/2) pi: x − 1/x − 2/(3 x³), three terms of its expansion.
    let root = x - 1.0 / x - 2.0 / (3.0 * x.powi(3));
    ((2 * j - 1) as f64 * PI, 2.0 * root)
}

fn log_uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    rng.random_range(lo.ln()..hi.ln()).exp()
}

/// A point of the parameter box (docs/verification.md §2) as kernel inputs: the cable data
/// log-uniform, the no-wind tension and curvature of its sag, each Irvine root drawn from the
/// interval it sweeps over every `lambda²` (a kernel is a function of its inputs, and the
/// reference evaluates the same formula of the roots), and aerodynamic coefficients of the
/// size a wind of 0–40 m/s gives.
pub fn box_point(rng: &mut ChaCha8Rng) -> KernelInputs {
    let span = log_uniform(rng, 50.0, 1000.0);
    let sag = span * log_uniform(rng, 0.005, 0.08);
    let mass = log_uniform(rng, 0.3, 5.0);
    let wind = rng.random_range(0.0..40.0);
    let (q2, q4) = (0.5 * 1.225 * wind * wind * 0.03, 0.25 * 1.225 * wind * 0.03);
    let mut f = || rng.random_range(-3.0..3.0);
    let aero = AeroCoefficients {
        c2th: q2 * f(),
        c2v: q4 * f(),
        c2w: q4 * f(),
        c3th: q2 * f(),
        c3v: q4 * f(),
        c3w: q4 * f(),
    };
    let mut sym_roots = [0.0; MAX_SYM_INDEX];
    for (j, b) in sym_roots.iter_mut().enumerate() {
        let (lo, hi) = root_interval(j + 1);
        *b = rng.random_range(lo..hi);
    }
    KernelInputs {
        span,
        mass,
        tension: mass * 9.81 * span * span / (8.0 * sag),
        ea: log_uniform(rng, 1e6, 1e9),
        ei: log_uniform(rng, 10.0, 1e5),
        gj: log_uniform(rng, 10.0, 1e5),
        kappa: 8.0 * sag / (span * span),
        damping: rng.random_range(0.0..0.05),
        aero,
        sym_roots,
    }
}

/// The sample cable of the paper (l = 267 m, sag 3 m, CS2-like coefficients at a moderate
/// wind), the base of the near-singular points.
fn sample() -> KernelInputs {
    let (span, sag, mass) = (267.0, 3.0, 2.0);
    let mut sym_roots = [0.0; MAX_SYM_INDEX];
    for (j, b) in sym_roots.iter_mut().enumerate() {
        let (lo, hi) = root_interval(j + 1);
        *b = lo + 0.37 * (hi - lo);
    }
    KernelInputs {
        span,
        mass,
        tension: mass * 9.81 * span * span / (8.0 * sag),
        ea: 29.7e6,
        ei: 2100.0,
        gj: 159.0,
        kappa: 8.0 * sag / (span * span),
        damping: 0.0044,
        aero: AeroCoefficients {
            c2th: -1.3,
            c2v: -0.04,
            c2w: 0.011,
            c3th: 0.35,
            c3v: -0.009,
            c3w: -0.05,
        },
        sym_roots,
    }
}

/// The hazards of the closed forms (docs/model.md §6): Irvine roots at the ends of their
/// intervals (`b_j → (2j − 1) pi` as `lambda² → 0`, where `sym<j>` meets the sines of odd
/// index), a root at an even multiple of pi (the crossover of `sym` and `anti`), roots
/// `1e-12`…`1e-4` from a multiple of pi (near-equal frequencies), and `q l` of the twist over
/// the box's whole range, 4e-4 (its smallest, where the twist's exponentials nearly cancel) to
/// 64 (its steepest boundary layers).
///
/// Below the box, as `q l → 0`, the twist formula of the standard description cancels in
/// double precision (its `C1, C2 ≈ a sqrt(EI/GJ)/2` against a twist of order `kappa`, a
/// relative error of about `k pi eps / (q l)` at every node), so the description evaluated
/// as written cannot reach 1e-10 there (about 1e-9 at `q l = 1e-6`); the generated kernels
/// integrate it in closed form and stay exact, as the physics reference (`gallop-reference`,
/// which splits off the twist's mean) checks down to `q l = 1e-6`.
pub fn near_singular_points() -> Vec<Point> {
    let point = |label: String, edit: &dyn Fn(&mut KernelInputs)| {
        let mut inputs = sample();
        edit(&mut inputs);
        Point { label, inputs }
    };
    let mut out = Vec::new();
    for rel in [1e-12, 1e-8, 1e-6, 1e-4] {
        out.push(point(format!("b_j = (2j - 1) pi (1 + {rel:e})"), &|i| {
            for (j, b) in i.sym_roots.iter_mut().enumerate() {
                *b = (2 * j + 1) as f64 * PI * (1.0 + rel);
            }
        }));
        out.push(point(format!("b_j = 2j pi (1 - {rel:e})"), &|i| {
            for (j, b) in i.sym_roots.iter_mut().enumerate() {
                *b = (2 * j + 2) as f64 * PI * (1.0 - rel);
            }
        }));
    }
    for ql in [4e-4, 1e-3, 1e-2, 1.0, 10.0, 30.0, 64.0] {
        out.push(point(format!("q l = {ql:e}"), &|i| {
            i.kappa = ql / (i.span * (i.ei / i.gj).sqrt());
        }));
    }
    out.push(point("no wind (aerodynamic coefficients 0)".into(), &|i| {
        i.aero = AeroCoefficients::default();
    }));
    out
}
