//! Aeroelastic stability of the complete model (docs/model.md §8, paper §6.1 and Fig. 5): eq. (7) with
//! the aerodynamic forces (25) (no aerodynamic couple), inertia `m` on `u, v, w` and `J1` on
//! `theta`, viscous damping `c_v = 2 xi omega_v m`, `c_w = 2 xi omega_w m`, `c_u = c_theta = 0`
//! (the reduced model condenses `u` and `theta` statically, so they carry no damping of their
//! own), `omega_v`, `omega_w` the frequencies of the first in-plane and first out-of-plane
//! function of the compared Galerkin set at each wind speed's reference state.
//!
//! # Which eigenvalue
//! The complete model has thousands of eigenvalues; with uniform viscous damping every
//! in-plane mode (axial and mesh modes included) has about the same aerodynamic damping, so
//! `max Re lambda` over the whole spectrum says nothing about the mode the Galerkin model
//! describes, and a dense solver's real parts of the high-frequency mesh modes are not to be
//! trusted anyway. The harness therefore follows *one* branch: the one that continues the
//! compared Galerkin critical mode (docs/model.md §8):
//! 1. at the Galerkin critical wind `U_G`, the Galerkin mode `q` is expanded on the mesh
//!    (`v = Σ q_j phi_vj`, `w = Σ q_k phi_wk`, `theta = Σ q_k phi_thk`, `u` from eq. (18));
//! 2. shift-invert Arnoldi on the linearised quadratic problem, shift `sigma` = the Galerkin
//!    eigenvalue, gives the complete eigenvalues nearest it; the candidate whose shape
//!    correlates best with the Galerkin mode (mass-weighted MAC) is taken, then polished by
//!    Newton's method on `det T(lambda) = 0` (nonlinear inverse iteration), with
//!    `T(lambda) = lambda² M + lambda C + K + H`;
//! 3. the branch is continued in `U` from the nearest evaluated wind (shift = its eigenvalue,
//!    shape = its eigenvector), a bracket of `Re lambda = 0` is found by steps of 1 % of
//!    `U_G`, and refined by the secant method safeguarded by bisection of
//!    `gallop_model::solve` to `1e-8 U` (docs/model.md §7).
//!
//! High-frequency axial and mesh modes are never candidates: they are far from the shift and
//! uncorrelated with the Galerkin shape.

use super::band::C64;
use super::fem::{Dofs, FeMatrices, Field, Fields};
use super::mesh::Grid;
use super::shift_invert::eigenpair_near;
use super::{CompleteError, boundary_layer_length, physics_at};
use gallop_model::Assembler;
use gallop_model::analysis::CaseAnalysis;
use gallop_model::path::{WindPoint, at_wind};
use gallop_model::solve::{self, Sample, Tolerance};
use gallop_model::stability::{Circulatory, CrossingKind, HopfPoint};
use gallop_model::trial::{ClosedFormTwist, InPlane, TrialFunction, omega, phi_v, phi_w};
use gallop_model::validate::InvalidValue;
use gallop_model::{AeroCoefficients, Case};

/// Relative bracket width of the refined critical speed (docs/model.md §7).
const WIND_TOLERANCE: f64 = 1e-8;
/// Bracketing step, as a fraction of the Galerkin critical speed.
const BRACKET_STEP: f64 = 0.01;
/// Most bracketing steps (each 1 % of `U_G`) before giving up.
const MAX_BRACKET_STEPS: usize = 60;
/// Smallest MAC accepted between consecutive points of the followed branch.
const MIN_CONTINUATION_MAC: f64 = 0.8;

/// Settings of a complete-model critical-speed computation (docs/model.md §8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalOptions {
    /// The mesh.
    pub grid: Grid,
    /// Polar inertia `J1` (kg m).
    pub polar_inertia: f64,
    /// The twist terms `c2th`, `c3th` kept, or neglected ("circulatory matrix neglected").
    pub circulatory: Circulatory,
}

impl CriticalOptions {
    /// The settings of docs/model.md §8 for `case`: the default [`Grid`], the cable's polar
    /// inertia ([`gallop_model::Cable::polar_inertia`]), `H` kept.
    pub fn for_case(case: &Case) -> Self {
        CriticalOptions {
            grid: Grid::default(),
            polar_inertia: case.cable.polar_inertia().value,
            circulatory: Circulatory::Kept,
        }
    }
}

/// The complete model's critical mode along the span (docs/model.md §7's normalisation: the largest
/// modulus among all samples of `v`, `w`, `theta` is `1 + 0i`), next to the Galerkin mode
/// expanded on the same abscissae and scaled to best fit it (paper Fig. 5).
#[derive(Debug, Clone, PartialEq)]
pub struct CriticalModeShape {
    /// Abscissae (m): the mesh nodes.
    pub s: Vec<f64>,
    /// `v(s)` of the complete mode.
    pub v: Vec<C64>,
    /// `w(s)` of the complete mode.
    pub w: Vec<C64>,
    /// `theta(s)` of the complete mode.
    pub theta: Vec<C64>,
    /// `v(s)` of the Galerkin mode at the Galerkin critical speed, fitted to the complete one.
    pub v_galerkin: Vec<C64>,
    /// `w(s)` of the Galerkin mode, same factor.
    pub w_galerkin: Vec<C64>,
    /// `theta(s)` of the Galerkin mode, same factor.
    pub theta_galerkin: Vec<C64>,
}

/// The complete model's first critical speed on the branch that continues the Galerkin mode
/// (docs/model.md §8).
#[derive(Debug, Clone, PartialEq)]
pub struct CompleteCritical {
    /// Critical wind speed of the complete model (m/s).
    pub wind: f64,
    /// `loses` (`Re lambda` from − to + with increasing wind) or `regains`.
    pub kind: CrossingKind,
    /// The crossing eigenvalue (1/s).
    pub eigenvalue: C64,
    /// `|Im lambda|` there (rad/s).
    pub frequency: f64,
    /// The Galerkin critical speed it is compared with (m/s).
    pub galerkin_wind: f64,
    /// The Galerkin frequency there (rad/s).
    pub galerkin_frequency: f64,
    /// `wind / galerkin_wind − 1` (-).
    pub relative_difference: f64,
    /// Mass-weighted MAC between the complete eigenvector at the Galerkin critical speed and
    /// the Galerkin mode expanded on the mesh (-): near 1 on the right branch.
    pub galerkin_mac: f64,
    /// The polar inertia used (kg m).
    pub polar_inertia: f64,
    /// Whether `H` was kept.
    pub circulatory: Circulatory,
    /// Mesh nodes and free dofs of the four-field problem.
    pub nodes: usize,
    /// Free dofs.
    pub dofs: usize,
    /// Wind speeds at which the complete eigenvalue was computed.
    pub evaluations: usize,
    /// The critical mode.
    pub mode: CriticalModeShape,
}

/// The four-field complete model at one wind point of the path.
struct WindModel {
    dofs: Dofs,
    matrices: FeMatrices,
}

/// One evaluated point of the followed branch.
#[derive(Debug, Clone)]
struct BranchPoint {
    wind: f64,
    lambda: C64,
    x: Vec<C64>,
}

/// The whole computation's context.
struct Follower<'a> {
    case: &'a Case,
    options: CriticalOptions,
    galerkin: &'a HopfPoint,
    evaluated: Vec<BranchPoint>,
}

/// The first critical speed of the complete model of `case` on the branch that continues the
/// Galerkin critical point `galerkin` (from `gallop_model::stability::critical_speeds` for the
/// case's trial set, with or without `H` as `options.with_circulatory`) (docs/model.md §8).
pub fn critical_speed(
    case: &Case,
    galerkin: &HopfPoint,
    options: &CriticalOptions,
) -> Result<CompleteCritical, CompleteError> {
    check_inputs(case, galerkin, options)?;
    let mut follower = Follower {
        case,
        options: *options,
        galerkin,
        evaluated: Vec::new(),
    };
    let (start, mac) = follower.start()?;
    let (low, high) = follower.bracket(start)?;
    let kind = if low.lambda.re < 0.0 {
        CrossingKind::Loses
    } else {
        CrossingKind::Regains
    };
    let crossing = follower.refine(low, high)?;
    let point = at_wind(case, crossing.wind)?;
    let model = follower.model_at(&point)?;
    let mode = follower.mode_shape(&model, &crossing.x, &point)?;
    Ok(CompleteCritical {
        wind: crossing.wind,
        kind,
        eigenvalue: crossing.lambda,
        frequency: crossing.lambda.im.abs(),
        galerkin_wind: galerkin.wind,
        galerkin_frequency: galerkin.frequency,
        relative_difference: crossing.wind / galerkin.wind - 1.0,
        galerkin_mac: mac,
        polar_inertia: options.polar_inertia,
        circulatory: options.circulatory,
        nodes: model.dofs.nodes.len(),
        dofs: model.dofs.len(),
        evaluations: follower.evaluated.len(),
        mode,
    })
}

/// The first Galerkin loss of stability by a Hopf bifurcation of `case` on its wind grid, with
/// `assembler` and `H` kept or neglected (docs/model.md §7): the point a complete-model
/// computation continues. `None` when stability is never lost on the grid.
pub fn galerkin_critical(
    case: &Case,
    assembler: &dyn Assembler,
    circulatory: Circulatory,
) -> Result<Option<HopfPoint>, CompleteError> {
    let analysis =
        CaseAnalysis::new(case, assembler).and_then(|a| a.analyse(circulatory, &|| {}))?;
    Ok(analysis.first_hopf_loss().cloned())
}

/// Checks the Galerkin point and the options.
fn check_inputs(
    case: &Case,
    galerkin: &HopfPoint,
    options: &CriticalOptions,
) -> Result<(), CompleteError> {
    options.grid.validate()?;
    let bad = |field, value, reason| Err(InvalidValue::new(field, value, reason).into());
    if !(options.polar_inertia.is_finite() && options.polar_inertia > 0.0) {
        return bad(
            "polar inertia J1",
            options.polar_inertia,
            "it must be a finite positive number (kg m)",
        );
    }
    if !(galerkin.wind.is_finite() && galerkin.wind > 0.0) {
        return bad(
            "Galerkin critical wind",
            galerkin.wind,
            "it must be a finite positive wind speed (m/s)",
        );
    }
    if galerkin.eigenvalue.im <= 0.0 {
        return bad(
            "Galerkin critical frequency",
            galerkin.eigenvalue.im,
            "it must be positive: the complete model follows an oscillatory (Hopf) branch",
        );
    }
    let expected = case.trial.len();
    if galerkin.mode.len() != expected {
        return bad(
            "Galerkin critical mode length",
            galerkin.mode.len() as f64,
            "it must be the number of trial functions of the case",
        );
    }
    if case.trial.in_plane.is_empty() || case.trial.out_of_plane.is_empty() {
        return bad(
            "trial set size",
            expected as f64,
            "it must hold at least one in-plane and one out-of-plane function (they fix c_v and c_w)",
        );
    }
    Ok(())
}

impl Follower<'_> {
    /// The four-field model at a wind point.
    fn model_at(&self, point: &WindPoint) -> Result<WindModel, CompleteError> {
        wind_model(self.case, &self.options, point)
    }

    /// The Galerkin mode `q` at `point` expanded on the mesh of `model`.
    fn galerkin_vector(
        &self,
        model: &WindModel,
        point: &WindPoint,
    ) -> Result<Vec<C64>, CompleteError> {
        let trial = &self.case.trial;
        let q = &self.galerkin.mode;
        let m = trial.in_plane.len();
        let twists = trial
            .out_of_plane
            .iter()
            .map(|&k| ClosedFormTwist::new(k, &point.inputs))
            .collect::<Result<Vec<_>, _>>()?;
        let nodes = &model.dofs.nodes;
        let zero = C64::new(0.0, 0.0);
        let mut fields = vec![[[zero; 2]; 4]; nodes.len()];
        for (i, &s) in nodes.iter().enumerate() {
            for (j, &p) in trial.in_plane.iter().enumerate() {
                let f = in_plane_values(p, &point.inputs, s);
                fields[i][1][0] += q[j] * f[0];
                fields[i][1][1] += q[j] * f[1];
            }
            for (j, (&k, twist)) in trial.out_of_plane.iter().zip(&twists).enumerate() {
                let w = phi_w(k, &point.inputs, s);
                let th = twist.eval(s);
                fields[i][2][0] += q[m + j] * w[0];
                fields[i][2][1] += q[m + j] * w[1];
                fields[i][3][0] += q[m + j] * th[0];
                fields[i][3][1] += q[m + j] * th[1];
            }
        }
        // u = kappa (∫_0^s v − (s/l) ∫_0^l v), u' = kappa (v − ∫_0^l v / l) (eq. (18)), with
        // the trapezoidal rule on the nodes (a start vector only).
        let kappa = point.state.kappa;
        let mut integral = vec![zero; nodes.len()];
        for i in 1..nodes.len() {
            let h = nodes[i] - nodes[i - 1];
            integral[i] = integral[i - 1] + (fields[i][1][0] + fields[i - 1][1][0]) * (0.5 * h);
        }
        let l = nodes[nodes.len() - 1];
        let total = integral[nodes.len() - 1];
        for (i, &s) in nodes.iter().enumerate() {
            fields[i][0][0] = (integral[i] - total * (s / l)) * kappa;
            fields[i][0][1] = (fields[i][1][0] - total / l) * kappa;
        }
        let mut x = vec![zero; model.dofs.len()];
        for (i, node) in fields.iter().enumerate() {
            for (f, field) in [Field::U, Field::V, Field::W, Field::Theta]
                .into_iter()
                .enumerate()
            {
                for (d, &value) in node[f].iter().enumerate() {
                    if let Some(k) = model.dofs.dof(i, field, d) {
                        x[k] = value;
                    }
                }
            }
        }
        Ok(x)
    }

    /// The complete eigenpair at the Galerkin critical wind that continues the Galerkin mode,
    /// and its MAC with it.
    fn start(&mut self) -> Result<(BranchPoint, f64), CompleteError> {
        let wind = self.galerkin.wind;
        let point = at_wind(self.case, wind)?;
        let model = self.model_at(&point)?;
        let reference = self.galerkin_vector(&model, &point)?;
        let (lambda, x, mac) =
            eigenpair_near(&model.matrices, self.galerkin.eigenvalue, &reference)?;
        let found = BranchPoint { wind, lambda, x };
        self.evaluated.push(found.clone());
        Ok((found, mac))
    }

    /// The branch's eigenpair at `wind`, continued from the nearest evaluated point.
    fn evaluate(&mut self, wind: f64) -> Result<BranchPoint, CompleteError> {
        let nearest = self
            .evaluated
            .iter()
            .min_by(|a, b| (a.wind - wind).abs().total_cmp(&(b.wind - wind).abs()))
            .cloned()
            .ok_or_else(|| CompleteError::NoConvergence {
                what: "branch continuation (no start point)".into(),
            })?;
        let point = at_wind(self.case, wind)?;
        let model = self.model_at(&point)?;
        let (lambda, x, mac) = eigenpair_near(&model.matrices, nearest.lambda, &nearest.x)?;
        if mac < MIN_CONTINUATION_MAC {
            return Err(CompleteError::ModeNotFound {
                what: format!(
                    "the complete-model branch could not be continued from {} to {wind} m/s: \
                     the best candidate's shape correlation is only {mac:.3}",
                    nearest.wind
                ),
            });
        }
        let found = BranchPoint { wind, lambda, x };
        self.evaluated.push(found.clone());
        Ok(found)
    }

    /// Two points of the branch with `Re lambda` of opposite signs, in increasing wind, found by
    /// steps of 1 % of the Galerkin critical speed from it.
    fn bracket(&mut self, start: BranchPoint) -> Result<(BranchPoint, BranchPoint), CompleteError> {
        let step = BRACKET_STEP * start.wind;
        let direction = if start.lambda.re < 0.0 { 1.0 } else { -1.0 };
        let mut previous = start;
        for _ in 0..MAX_BRACKET_STEPS {
            let wind = previous.wind + direction * step;
            if wind <= 0.0 {
                break;
            }
            let next = self.evaluate(wind)?;
            if (next.lambda.re < 0.0) != (previous.lambda.re < 0.0) {
                return Ok(if direction > 0.0 {
                    (previous, next)
                } else {
                    (next, previous)
                });
            }
            previous = next;
        }
        Err(CompleteError::ModeNotFound {
            what: format!(
                "the complete-model branch continuing the Galerkin mode does not cross \
                 Re lambda = 0 within {}% of the Galerkin critical speed {} m/s",
                (BRACKET_STEP * MAX_BRACKET_STEPS as f64 * 100.0).round(),
                self.galerkin.wind
            ),
        })
    }

    /// The zero of `Re lambda(U)` inside the bracket `(low, high)` (in wind order), by the
    /// secant method safeguarded by bisection of `gallop_model::solve`, to `1e-8 U`.
    fn refine(
        &mut self,
        low: BranchPoint,
        high: BranchPoint,
    ) -> Result<BranchPoint, CompleteError> {
        let sample = |point: BranchPoint| Sample {
            x: point.wind,
            value: point.lambda.re,
            slope: None,
            value_tolerance: f64::INFINITY,
            data: point,
        };
        let refined = solve::refine(
            sample(low),
            sample(high),
            None,
            Tolerance::relative(WIND_TOLERANCE, 1e-6),
            |wind, _, _| self.evaluate(wind).map(sample),
        )?;
        Ok(refined.data)
    }

    /// The complete critical mode at the nodes with the Galerkin mode fitted to it.
    fn mode_shape(
        &self,
        model: &WindModel,
        x: &[C64],
        point: &WindPoint,
    ) -> Result<CriticalModeShape, CompleteError> {
        let sample = |x: &[C64], field| {
            (0..model.dofs.nodes.len())
                .map(|i| model.dofs.eval_at_node(x, field, i)[0])
                .collect::<Vec<C64>>()
        };
        let (mut v, mut w, mut theta) = (
            sample(x, Field::V),
            sample(x, Field::W),
            sample(x, Field::Theta),
        );
        let largest = v
            .iter()
            .chain(&w)
            .chain(&theta)
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(C64::new(1.0, 0.0));
        for z in v.iter_mut().chain(&mut w).chain(&mut theta) {
            *z /= largest;
        }
        let g = self.galerkin_vector(model, point)?;
        let (mut gv, mut gw, mut gt) = (
            sample(&g, Field::V),
            sample(&g, Field::W),
            sample(&g, Field::Theta),
        );
        let num: C64 = gv
            .iter()
            .zip(&v)
            .chain(gw.iter().zip(&w))
            .chain(gt.iter().zip(&theta))
            .map(|(a, b)| a.conj() * b)
            .sum();
        let den: f64 = gv.iter().chain(&gw).chain(&gt).map(|a| a.norm_sqr()).sum();
        let fit = num / den;
        for z in gv.iter_mut().chain(&mut gw).chain(&mut gt) {
            *z *= fit;
        }
        Ok(CriticalModeShape {
            s: model.dofs.nodes.clone(),
            v,
            w,
            theta,
            v_galerkin: gv,
            w_galerkin: gw,
            theta_galerkin: gt,
        })
    }
}

/// The four-field model of `case` at a wind point with `options` (docs/model.md §8).
fn wind_model(
    case: &Case,
    options: &CriticalOptions,
    point: &WindPoint,
) -> Result<WindModel, CompleteError> {
    let c = &case.cable;
    let (Some(&first_in), Some(&first_out)) =
        (case.trial.in_plane.first(), case.trial.out_of_plane.first())
    else {
        return Err(InvalidValue::new(
            "trial set size",
            case.trial.len() as f64,
            "it must hold at least one in-plane and one out-of-plane function (they fix c_v and c_w)",
        )
        .into());
    };
    let first_in = TrialFunction::InPlane(first_in);
    let first_out = TrialFunction::OutOfPlane(first_out);
    let omega_v = omega(first_in, &point.inputs);
    let omega_w = omega(first_out, &point.inputs);
    let cv = 2.0 * c.damping * omega_v * c.mass;
    let cw = 2.0 * c.damping * omega_w * c.mass;
    let mut aero = point.aero;
    if !options.circulatory.is_kept() {
        aero = AeroCoefficients {
            c2th: 0.0,
            c3th: 0.0,
            ..aero
        };
    }
    let physics = physics_at(
        case,
        &point.state,
        options.polar_inertia,
        [0.0, cv, cw, 0.0],
        aero,
    );
    let layer = boundary_layer_length(case, point.state.tension);
    let nodes = options.grid.nodes(c.span, layer)?;
    let dofs = Dofs::new(nodes, Fields::All);
    let matrices = dofs.assemble(&physics);
    Ok(WindModel { dofs, matrices })
}

/// The free dofs and the band matrices `K, M, C, H` of the four-field complete model of `case`
/// at wind `wind` (m/s) on the equilibrium path, with `options` (docs/model.md §8): for checks against
/// other eigenvalue solvers.
pub fn complete_matrices(
    case: &Case,
    wind: f64,
    options: &CriticalOptions,
) -> Result<(Dofs, FeMatrices), CompleteError> {
    let point = at_wind(case, wind)?;
    let model = wind_model(case, options, &point)?;
    Ok((model.dofs, model.matrices))
}

/// `[phi, phi']` of an in-plane trial function at `s` (m).
fn in_plane_values(p: InPlane, inputs: &gallop_model::KernelInputs, s: f64) -> [f64; 2] {
    let [f, f1, _] = phi_v(p, inputs, s);
    [f, f1]
}
