//! Stability analysis (docs/model.md §7) on synthetic matrices, independent of the physics.

use gallop_model::Matrices;
use gallop_model::stability::{
    Circulatory, Complex, CrossingKind, StabilityError, eigenpair, eigenvalue_derivative,
    eigenvalues, state_matrix,
};
use nalgebra::{DMatrix, DVector};

const KEPT: Circulatory = Circulatory::Kept;
const NEGLECTED: Circulatory = Circulatory::Neglected;

/// A test's closure of owned matrices as the fill-in closure the engine takes.
fn filling<E>(
    mut matrices_at: impl FnMut(f64) -> Result<Matrices, E>,
) -> impl FnMut(f64, &mut Matrices) -> Result<(), E> {
    move |wind, out| {
        *out = matrices_at(wind)?;
        Ok(())
    }
}

/// The engine's sweep over owned matrices.
fn sweep<E: From<StabilityError>>(
    winds: &[f64],
    circulatory: Circulatory,
    matrices_at: impl FnMut(f64) -> Result<Matrices, E>,
) -> Result<Vec<gallop_model::stability::SweepPoint>, E> {
    gallop_model::stability::sweep(winds, circulatory, filling(matrices_at))
}

/// The engine's refinement over owned matrices.
fn critical_speeds<E: From<StabilityError>>(
    points: &[gallop_model::stability::SweepPoint],
    circulatory: Circulatory,
    matrices_at: impl FnMut(f64) -> Result<Matrices, E>,
) -> Result<gallop_model::stability::Crossings, E> {
    gallop_model::stability::critical_speeds(points, circulatory, filling(matrices_at))
}

/// A sweep and its refined crossings on synthetic matrices.
#[derive(Debug)]
struct Analysis {
    sweep: Vec<gallop_model::stability::SweepPoint>,
    critical: Vec<gallop_model::stability::HopfPoint>,
    branches: Vec<gallop_model::stability::HopfPoint>,
}

/// A sweep and its crossings, as a case's analysis makes them on one leg of the path.
fn analyse<E: From<StabilityError>>(
    winds: &[f64],
    circulatory: Circulatory,
    mut matrices_at: impl FnMut(f64) -> Result<Matrices, E>,
) -> Result<Analysis, E> {
    let sweep = sweep(winds, circulatory, &mut matrices_at)?;
    let crossings = critical_speeds(&sweep, circulatory, &mut matrices_at)?;
    Ok(Analysis {
        sweep,
        critical: crossings.critical,
        branches: crossings.branches,
    })
}

/// The error type a caller would bring: its own failures plus the stability module's.
#[derive(Debug)]
enum CallerError {
    Stability(StabilityError),
    Assembly { wind: f64 },
}

impl From<StabilityError> for CallerError {
    fn from(e: StabilityError) -> Self {
        CallerError::Stability(e)
    }
}

const XI: f64 = 0.0044;
const MASS: [f64; 2] = [1.0, 2.0];
const OMEGA: [f64; 2] = [1.4, 2.8];

/// The wind grid `from + i step`, `i = 0 ..= (to − from)/step` (docs/model.md §10).
fn grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    let count = ((to - from) / step + 1e-9).floor() as usize;
    (0..=count).map(|i| from + i as f64 * step).collect()
}

/// Modal damping `2 xi m w` of mode `i` (N s/m).
fn modal_damping(i: usize) -> f64 {
    2.0 * XI * MASS[i] * OMEGA[i]
}

/// `C_ii(U) = c0 − a U + b U²` with zeros at `u1`, `u2` (so `b = c0 / (u1 u2)`).
fn damping_with_zeros(c0: f64, u1: f64, u2: f64, wind: f64) -> f64 {
    c0 * (wind - u1) * (wind - u2) / (u1 * u2)
}

/// A 2-dof system: `M = diag(m)`, `K = diag(m w²) + k12` coupling, `C = diag(c11(U), c22(U))`,
/// `H = [[0, h U], [−h U, 0]]`.
fn two_dof(c11: f64, c22: f64, k12: f64, h: f64, wind: f64) -> Matrices {
    let mut out = Matrices::zeros(2);
    for i in 0..2 {
        out.m[(i, i)] = MASS[i];
        out.k[(i, i)] = MASS[i] * OMEGA[i] * OMEGA[i];
    }
    out.k[(0, 1)] = k12;
    out.k[(1, 0)] = k12;
    out.c[(0, 0)] = c11;
    out.c[(1, 1)] = c22;
    out.h[(0, 1)] = h * wind;
    out.h[(1, 0)] = -h * wind;
    out
}

/// Stability lost at 3.8 and regained at 16.2 m/s by mode 1 (mode 2 stays damped).
const LOSS: f64 = 3.8;
const REGAIN: f64 = 16.2;

fn falling_damping(k12: f64, h: f64, wind: f64) -> Matrices {
    let c11 = damping_with_zeros(modal_damping(0), LOSS, REGAIN, wind);
    two_dof(c11, modal_damping(1), k12, h, wind)
}

fn ok_falling_damping(k12: f64, h: f64) -> impl FnMut(f64) -> Result<Matrices, CallerError> {
    move |wind| Ok(falling_damping(k12, h, wind))
}

fn run(winds: &[f64], with_circulatory: Circulatory, k12: f64, h: f64) -> Analysis {
    analyse(winds, with_circulatory, ok_falling_damping(k12, h)).expect("analysis succeeds")
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Monic quartic `det(lambda² I + lambda C' + S') = lambda⁴ + a3 lambda³ + … + a0` with
/// `C' = M⁻¹ C`, `S' = M⁻¹ (K + H)` for a 2-dof system with diagonal `M`.
fn quartic(mat: &Matrices, with_circulatory: Circulatory) -> [f64; 4] {
    let s = if with_circulatory.is_kept() {
        &mat.k + &mat.h
    } else {
        mat.k.clone()
    };
    let (m1, m2) = (mat.m[(0, 0)], mat.m[(1, 1)]);
    let c = |i: usize, j: usize| mat.c[(i, j)] / [m1, m2][i];
    let k = |i: usize, j: usize| s[(i, j)] / [m1, m2][i];
    let a3 = c(0, 0) + c(1, 1);
    let a2 = k(0, 0) + k(1, 1) + c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
    let a1 = c(0, 0) * k(1, 1) + c(1, 1) * k(0, 0) - c(0, 1) * k(1, 0) - k(0, 1) * c(1, 0);
    let a0 = k(0, 0) * k(1, 1) - k(0, 1) * k(1, 0);
    [a0, a1, a2, a3]
}

/// Hurwitz determinant `Delta3 = a3 a2 a1 − a1² − a3² a0`: zero where a pair `± i w`
/// exists (`w² = a1 / a3`).
fn hurwitz(mat: &Matrices, with_circulatory: Circulatory) -> f64 {
    let [a0, a1, a2, a3] = quartic(mat, with_circulatory);
    a3 * a2 * a1 - a1 * a1 - a3 * a3 * a0
}

/// The zero of `Delta3(U)` in `[lo, hi]` by plain bisection: the independent reference.
fn hurwitz_zero(mut lo: f64, mut hi: f64, k12: f64, h: f64, with_circulatory: Circulatory) -> f64 {
    let f = |u: f64| hurwitz(&falling_damping(k12, h, u), with_circulatory);
    let f_lo = f(lo);
    assert!(
        f_lo * f(hi) < 0.0,
        "Hurwitz bracket [{lo}, {hi}] holds no sign change"
    );
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid == lo || mid == hi {
            break;
        }
        if (f(mid) > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

// Protects the state matrix and eigenvalues: a modal system has −xi w ± i w sqrt(1 − xi²).
#[test]
fn diagonal_system_has_exact_modal_eigenvalues() {
    let mat = two_dof(modal_damping(0), modal_damping(1), 0.0, 0.0, 0.0);
    let spectrum = eigenvalues(&mat, KEPT).expect("eigenvalues");
    assert_eq!(spectrum.values.len(), 4);
    let mut expected = Vec::new();
    for w in OMEGA {
        let re = -XI * w;
        let im = w * (1.0 - XI * XI).sqrt();
        expected.push(Complex::new(re, im));
        expected.push(Complex::new(re, -im));
    }
    // Sorted by decreasing real part: mode 1 (w = 1.4) first, Im > 0 before Im < 0.
    for (got, want) in spectrum.values.iter().zip(&expected) {
        let error = (got - want).norm() / want.norm();
        assert!(
            error < 1e-12,
            "got {got}, want {want}, relative error {error:e}"
        );
    }
    assert_eq!(spectrum.max_re(), spectrum.values[0].re);
}

// Protects refinement against an independent reference (Hurwitz bisection) with coupling.
#[test]
fn coupled_system_loses_and_regains_at_the_hurwitz_zeros() {
    let (k12, h) = (0.2, 0.0);
    let winds = grid(0.0, 25.0, 0.1);
    let analysis = run(&winds, KEPT, k12, h);
    let kinds: Vec<CrossingKind> = analysis.critical.iter().map(|c| c.kind).collect();
    assert_eq!(kinds, vec![CrossingKind::Loses, CrossingKind::Regains]);
    let references = [
        hurwitz_zero(LOSS - 0.5, LOSS + 0.5, k12, h, KEPT),
        hurwitz_zero(REGAIN - 0.5, REGAIN + 0.5, k12, h, KEPT),
    ];
    for (point, reference) in analysis.critical.iter().zip(references) {
        let error = relative(point.wind, reference);
        assert!(
            error < 1e-8,
            "refined {} vs Hurwitz {reference}: {error:e}",
            point.wind
        );
        assert!(point.max_re.abs() < 1e-10, "max_re {:e}", point.max_re);
        // At the crossing the pair is ± i w with w² = a1 / a3.
        let [_, a1, _, a3] = quartic(&falling_damping(k12, h, reference), KEPT);
        let w = (a1 / a3).sqrt();
        assert!(
            relative(point.frequency, w) < 1e-8,
            "{} vs {w}",
            point.frequency
        );
    }
    // The coupling really moved the speeds off the decoupled zeros.
    assert!(relative(references[0], LOSS) > 1e-6);
}

// Protects refinement against the closed form: decoupled, Re lambda = −C11/(2 m1) = 0.
#[test]
fn decoupled_system_crosses_at_the_zeros_of_its_damping() {
    let analysis = run(&grid(0.0, 25.0, 0.1), KEPT, 0.0, 0.0);
    let winds: Vec<f64> = analysis.critical.iter().map(|c| c.wind).collect();
    assert_eq!(winds.len(), 2, "critical: {winds:?}");
    assert!(relative(winds[0], LOSS) < 1e-8, "{} vs {LOSS}", winds[0]);
    assert!(
        relative(winds[1], REGAIN) < 1e-8,
        "{} vs {REGAIN}",
        winds[1]
    );
    for point in &analysis.critical {
        assert!(point.max_re.abs() < 1e-10);
        // d Re lambda / dU = −C11'(U) / (2 m1), from the eigenvectors.
        let c0 = modal_damping(0);
        let slope = -c0 * (2.0 * point.wind - LOSS - REGAIN) / (LOSS * REGAIN) / (2.0 * MASS[0]);
        let got = point.re_slope.expect("simple eigenvalue has a slope");
        assert!(relative(got, slope) < 1e-7, "slope {got} vs {slope}");
        // The mode is mode 1 alone: (1, 0).
        assert_eq!(point.mode.len(), 2);
        assert_eq!(point.mode[0], Complex::new(1.0, 0.0));
        assert!(point.mode[1].norm() < 1e-12, "{}", point.mode[1]);
    }
}

// Protects grid independence: halving the sweep step moves no refined speed by > 1e-9.
#[test]
fn halving_the_step_does_not_move_the_critical_speeds() {
    let (k12, h) = (0.2, 0.05);
    let coarse = run(&grid(0.0, 25.0, 0.1), KEPT, k12, h);
    let fine = run(&grid(0.0, 25.0, 0.05), KEPT, k12, h);
    assert_eq!(coarse.critical.len(), 2);
    assert_eq!(fine.critical.len(), 2);
    for (c, f) in coarse.critical.iter().zip(&fine.critical) {
        assert_eq!(c.kind, f.kind);
        let shift = relative(c.wind, f.wind);
        assert!(shift < 1e-9, "{} vs {}: {shift:e}", c.wind, f.wind);
    }
}

/// Both modes lose damping: mode 1 unstable on (3.8, 16.2), mode 2 on (10, 20).
fn two_unstable_branches(wind: f64) -> Matrices {
    let c11 = damping_with_zeros(modal_damping(0), LOSS, REGAIN, wind);
    let c22 = damping_with_zeros(modal_damping(1), 10.0, 20.0, wind);
    two_dof(c11, c22, 0.0, 0.0, wind)
}

// Protects the split between branch crossings and changes of stability of the equilibrium.
#[test]
fn branches_report_every_crossing_and_critical_only_stability_changes() {
    let winds = grid(0.0, 25.0, 0.1);
    let analysis: Analysis = analyse(&winds, KEPT, |u| {
        Ok::<_, CallerError>(two_unstable_branches(u))
    })
    .expect("analysis succeeds");
    let branch_winds: Vec<f64> = analysis.branches.iter().map(|b| b.wind).collect();
    let expected = [LOSS, 10.0, REGAIN, 20.0];
    assert_eq!(branch_winds.len(), 4, "branches at {branch_winds:?}");
    for (got, want) in branch_winds.iter().zip(expected) {
        assert!(relative(*got, want) < 1e-8, "{got} vs {want}");
    }
    let kinds: Vec<CrossingKind> = analysis.branches.iter().map(|b| b.kind).collect();
    use CrossingKind::{Loses, Regains};
    assert_eq!(kinds, vec![Loses, Loses, Regains, Regains]);
    // Mode 1 (w = 1.4) crosses at 3.8 and 16.2, mode 2 (w = 2.8) at 10 and 20.
    let ids: Vec<Option<usize>> = analysis.branches.iter().map(|b| b.branch).collect();
    assert_eq!(ids[0], ids[2]);
    assert_eq!(ids[1], ids[3]);
    assert_ne!(ids[0], ids[1]);
    assert!(relative(analysis.branches[1].frequency, OMEGA[1]) < 1e-3);
    // While mode 1 is unstable, mode 2's crossing leaves max_re positive.
    assert!(analysis.branches[1].max_re > 1e-4);
    let critical: Vec<(f64, CrossingKind)> =
        analysis.critical.iter().map(|c| (c.wind, c.kind)).collect();
    assert_eq!(critical.len(), 2, "critical: {critical:?}");
    assert!(relative(critical[0].0, LOSS) < 1e-8 && critical[0].1 == Loses);
    assert!(relative(critical[1].0, 20.0) < 1e-8 && critical[1].1 == Regains);
    assert_eq!(analysis.critical[1].branch, ids[1]);
    assert!(relative(analysis.critical[1].frequency, OMEGA[1]) < 1e-3);
}

// Protects the `with_circulatory` switch: H matters when non-zero and only then.
#[test]
fn dropping_h_changes_results_only_when_h_is_nonzero() {
    let winds = grid(0.0, 25.0, 0.1);
    let kept = run(&winds, KEPT, 0.2, 0.05);
    let dropped = run(&winds, NEGLECTED, 0.2, 0.05);
    assert_eq!(kept.critical.len(), 2);
    assert_eq!(dropped.critical.len(), 2);
    let shift = relative(kept.critical[0].wind, dropped.critical[0].wind);
    assert!(shift > 1e-4, "H = 0.05 U moved the loss by only {shift:e}");
    // The version without H matches the Hurwitz zero of the system without H.
    let reference = hurwitz_zero(LOSS - 0.5, LOSS + 0.5, 0.2, 0.05, NEGLECTED);
    assert!(relative(dropped.critical[0].wind, reference) < 1e-8);
    let reference = hurwitz_zero(LOSS - 0.5, LOSS + 0.5, 0.2, 0.05, KEPT);
    assert!(relative(kept.critical[0].wind, reference) < 1e-8);
    // With H = 0 both analyses are identical.
    let kept = run(&winds, KEPT, 0.2, 0.0);
    let dropped = run(&winds, NEGLECTED, 0.2, 0.0);
    assert_eq!(kept.sweep, dropped.sweep);
    assert_eq!(kept.critical, dropped.critical);
    assert_eq!(kept.branches, dropped.branches);
}

/// A 3-dof non-symmetric system with coupled damping, stiffness and circulatory terms.
fn three_dof() -> Matrices {
    let mut mat = Matrices::zeros(3);
    mat.m = DMatrix::from_row_slice(3, 3, &[2.0, 0.1, 0.0, 0.1, 1.5, 0.2, 0.0, 0.2, 1.0]);
    mat.k = DMatrix::from_row_slice(3, 3, &[4.0, -0.5, 0.1, -0.5, 9.0, 0.3, 0.1, 0.3, 16.0]);
    mat.c = DMatrix::from_row_slice(
        3,
        3,
        &[0.05, 0.02, -0.01, 0.0, 0.08, 0.03, 0.01, -0.02, 0.1],
    );
    mat.h = DMatrix::from_row_slice(3, 3, &[0.0, 0.7, 0.0, -0.4, 0.0, 0.2, 0.3, 0.0, 0.0]);
    mat
}

// Protects eigenvectors: A x = lambda x and y^H A = lambda y^H; the mode is normalised.
#[test]
fn eigenvectors_satisfy_both_eigen_equations() {
    let mat = three_dof();
    let a = state_matrix(&mat, KEPT).expect("state matrix");
    let scale = a.norm();
    let ac = a.map(|x| Complex::new(x, 0.0));
    let spectrum = eigenvalues(&mat, KEPT).expect("eigenvalues");
    for &lambda in &spectrum.values {
        let pair = eigenpair(&a, lambda).expect("eigenpair");
        let right = (&ac * &pair.right - &pair.right * pair.value).norm();
        let left = (pair.left.adjoint() * &ac - pair.left.adjoint() * pair.value).norm();
        assert!(
            right < 1e-10 * scale,
            "right residual {right:e} at {lambda}"
        );
        assert!(left < 1e-10 * scale, "left residual {left:e} at {lambda}");
        assert!((pair.value - lambda).norm() < 1e-10 * scale);
        let mode = pair.mode(3);
        let largest = mode.iter().map(|c| c.norm()).fold(0.0, f64::max);
        assert!((largest - 1.0).abs() < 1e-15, "max |q| = {largest}");
        assert!(mode.contains(&Complex::new(1.0, 0.0)));
        // The q part of the state vector is a multiple of the mode.
        let q = DVector::from_iterator(3, pair.right.iter().take(3).copied());
        let ratio = q[0] / mode[0];
        assert!((q - DVector::from_vec(mode) * ratio).norm() < 1e-12);
    }
}

// Protects dlambda/dU: eigenvector perturbation agrees with a difference of eigenvalues.
#[test]
fn eigenvalue_derivative_matches_difference_of_eigenvalues() {
    let at = |u: f64| {
        let mut mat = three_dof();
        mat.c[(0, 0)] -= 0.01 * u;
        mat.h[(0, 1)] += 0.2 * u;
        state_matrix(&mat, KEPT).expect("state matrix")
    };
    let (u, h) = (1.3, 1e-4);
    let a = at(u);
    let da = (at(u + h) - at(u - h)) / (2.0 * h);
    let lambda = eigenvalues_at(&a)[0];
    let pair = eigenpair(&a, lambda).expect("eigenpair");
    let derivative = eigenvalue_derivative(&pair, &da).expect("simple eigenvalue");
    let nearest = |values: Vec<Complex<f64>>| {
        values
            .into_iter()
            .min_by(|x, y| (x - lambda).norm().total_cmp(&(y - lambda).norm()))
            .expect("non-empty")
    };
    let difference =
        (nearest(eigenvalues_at(&at(u + h))) - nearest(eigenvalues_at(&at(u - h)))) / (2.0 * h);
    let error = (derivative - difference).norm() / difference.norm();
    assert!(error < 1e-6, "{derivative} vs {difference}: {error:e}");
}

fn eigenvalues_at(a: &DMatrix<f64>) -> Vec<Complex<f64>> {
    gallop_model::stability::eigenvalues_of(a)
        .expect("eigenvalues")
        .values
}

// Protects user-input handling: a singular mass matrix is an error naming the wind speed.
#[test]
fn singular_mass_is_an_error_not_a_panic() {
    let mut mat = falling_damping(0.2, 0.0, 1.0);
    mat.m[(1, 1)] = 0.0;
    assert!(matches!(
        eigenvalues(&mat, KEPT),
        Err(StabilityError::SingularMassMatrix)
    ));
    let winds = grid(0.0, 2.0, 0.5);
    let result = sweep(&winds, KEPT, |u| {
        let mut m = falling_damping(0.2, 0.0, u);
        if u >= 1.0 {
            m.m[(1, 1)] = 0.0;
        }
        Ok::<_, CallerError>(m)
    });
    match result {
        Err(CallerError::Stability(StabilityError::SingularMass { wind })) => {
            assert_eq!(wind, 1.0);
        }
        other => panic!("expected a singular mass error at 1 m/s, got {other:?}"),
    }
    let mut mat = falling_damping(0.2, 0.0, 1.0);
    mat.c[(0, 1)] = f64::NAN;
    let message = eigenvalues(&mat, KEPT)
        .expect_err("NaN refused")
        .to_string();
    assert!(message.contains("matrix C"), "{message}");
}

// Protects error propagation: the caller's error comes back, from the sweep and from refinement.
#[test]
fn closure_errors_come_back_unchanged() {
    let winds = grid(0.0, 25.0, 0.1);
    let failing_at_grid = sweep(&winds, KEPT, |u| {
        if u > 7.0 {
            Err(CallerError::Assembly { wind: u })
        } else {
            Ok(falling_damping(0.2, 0.0, u))
        }
    });
    match failing_at_grid {
        Err(CallerError::Assembly { wind }) => assert!(wind > 7.0 && wind < 7.2),
        other => panic!("expected the caller's error, got {other:?}"),
    }
    // Off the grid only: the sweep succeeds, the refinement of the loss at 3.8 fails.
    let on_grid = |u: f64| ((u * 10.0).round() - u * 10.0).abs() < 1e-9;
    let mut matrices = |u: f64| {
        if !on_grid(u) && u > 3.0 && u < 4.0 {
            Err(CallerError::Assembly { wind: u })
        } else {
            Ok(falling_damping(0.2, 0.0, u))
        }
    };
    let points = sweep(&winds, KEPT, &mut matrices).expect("grid points succeed");
    match critical_speeds(&points, KEPT, &mut matrices) {
        Err(CallerError::Assembly { wind }) => assert!(wind > 3.7 && wind < 3.9, "{wind}"),
        other => panic!("expected the caller's error, got {other:?}"),
    }
}

// Protects the cost contract: the sweep calls the closure once per wind, refinement a few
// times: per crossing a first point from the cubic through the branch's values at four grid
// winds, a Newton step, and the point that closes the bracket, each three calls (`dA/dU` by
// central differences), so at most eight calls per crossing (nine or more from the secant).
#[test]
fn sweep_calls_once_per_wind_and_refinement_only_a_few_times() {
    let winds = grid(0.0, 25.0, 0.1);
    let mut calls = 0usize;
    let points = sweep(&winds, KEPT, |u: f64| {
        calls += 1;
        Ok::<_, CallerError>(falling_damping(0.2, 0.05, u))
    })
    .expect("sweep");
    assert_eq!(points.len(), 251);
    assert_eq!(calls, 251);
    let mut refinement_calls = 0usize;
    let crossings = critical_speeds(&points, KEPT, |u| {
        refinement_calls += 1;
        Ok::<_, CallerError>(falling_damping(0.2, 0.05, u))
    })
    .expect("crossings");
    assert_eq!(crossings.branches.len(), 2);
    let per_crossing = refinement_calls as f64 / crossings.branches.len() as f64;
    assert!(
        per_crossing <= 8.0,
        "{refinement_calls} calls for 2 crossings"
    );
    println!("refinement: {refinement_calls} closure calls for 2 crossings");
}

// Protects branch ids: tracked members are the Im ≥ 0 half, ids stable along the sweep.
#[test]
fn tracked_members_are_the_upper_half_with_stable_ids() {
    let winds = grid(0.0, 25.0, 0.1);
    let points = sweep(&winds, KEPT, ok_falling_damping(0.2, 0.05)).expect("sweep");
    let low_frequency_id = |point: &gallop_model::stability::SweepPoint| {
        point
            .tracked
            .iter()
            .min_by(|a, b| a.value.im.total_cmp(&b.value.im))
            .map(|t| t.branch)
            .expect("two members")
    };
    let first_id = low_frequency_id(&points[0]);
    for point in &points {
        assert_eq!(point.tracked.len(), 2);
        assert!(point.tracked.iter().all(|t| t.value.im >= 0.0));
        let mut ids: Vec<usize> = point.tracked.iter().map(|t| t.branch).collect();
        ids.sort_unstable();
        assert_eq!(ids, vec![0, 1]);
        // The low-frequency branch (≈ 1.4 rad/s) keeps the id it had at U = 0.
        assert_eq!(low_frequency_id(point), first_id, "at {} m/s", point.wind);
        assert_eq!(point.max_re, point.eigenvalues[0].re);
    }
}

// Protects the grid check: a decreasing or empty wind grid is refused with an error.
#[test]
fn bad_wind_grids_are_refused() {
    let result = sweep(&[0.0, 1.0, 0.5], KEPT, ok_falling_damping(0.0, 0.0));
    assert!(matches!(
        result,
        Err(CallerError::Stability(StabilityError::BadWindGrid {
            index: 2,
            ..
        }))
    ));
    let result = sweep(&[], KEPT, ok_falling_damping(0.0, 0.0));
    assert!(matches!(
        result,
        Err(CallerError::Stability(StabilityError::EmptyWindGrid))
    ));
}

/// Mode 1's stiffness falls linearly, `K11(U) = m1 w1² (1 − U / U_div)`: a real eigenvalue
/// crosses zero at `U_div` (a divergence, not a Hopf point).
fn softening(wind: f64) -> Matrices {
    let mut mat = two_dof(modal_damping(0), modal_damping(1), 0.0, 0.0, wind);
    mat.k[(0, 0)] *= 1.0 - wind / DIVERGENCE;
    mat
}

const DIVERGENCE: f64 = 7.25;

// Protects the fallback on max Re lambda: a real eigenvalue crossing zero is still critical.
#[test]
fn divergence_is_critical_with_zero_frequency_and_no_branch() {
    let winds = grid(0.0, 10.0, 0.1);
    let analysis =
        analyse(&winds, KEPT, |u| Ok::<_, CallerError>(softening(u))).expect("analysis succeeds");
    assert!(analysis.branches.is_empty(), "{:?}", analysis.branches);
    assert_eq!(analysis.critical.len(), 1, "{:?}", analysis.critical);
    let point = &analysis.critical[0];
    assert_eq!(point.kind, CrossingKind::Loses);
    assert_eq!(point.branch, None);
    assert!(relative(point.wind, DIVERGENCE) < 1e-8, "{}", point.wind);
    assert!(point.max_re.abs() < 1e-10, "{:e}", point.max_re);
    assert_eq!(point.frequency, 0.0);
    assert!(point.mode[1].norm() < 1e-12);
}

/// An 8-dof system with full coupling in M, K, C and H (deterministic pseudo-random), whose
/// third mode loses its damping as `c (1 − U/6)(1 − U/14)`.
fn eight_dof(wind: f64) -> Matrices {
    let n = 8;
    let pseudo = |i: usize, j: usize, seed: f64| ((i * 7 + j * 13) as f64 * seed).sin();
    let mut mat = Matrices::zeros(n);
    for i in 0..n {
        for j in 0..n {
            let sym = pseudo(i.min(j), i.max(j), 0.37);
            mat.m[(i, j)] = if i == j {
                1.0 + 0.1 * i as f64
            } else {
                0.02 * sym
            };
            let w = 1.0 + 0.45 * i as f64;
            mat.k[(i, j)] = if i == j { w * w } else { 0.05 * sym };
            mat.c[(i, j)] = if i == j {
                2.0 * XI * w
            } else {
                0.001 * pseudo(i, j, 0.71)
            };
            mat.h[(i, j)] = 0.002 * wind * pseudo(i, j, 1.13);
        }
    }
    mat.c[(2, 2)] *= 4.0 * (1.0 - wind / 6.0) * (1.0 - wind / 14.0);
    mat
}

// Protects the analysis of a larger coupled system: refined zeros are sign changes of max_re.
#[test]
fn eight_dof_crossings_are_true_sign_changes_of_max_re() {
    let coarse = analyse(&grid(0.0, 20.0, 0.1), KEPT, |u| {
        Ok::<_, CallerError>(eight_dof(u))
    })
    .expect("analysis succeeds");
    let fine = analyse(&grid(0.0, 20.0, 0.05), KEPT, |u| {
        Ok::<_, CallerError>(eight_dof(u))
    })
    .expect("analysis succeeds");
    let kinds: Vec<CrossingKind> = coarse.critical.iter().map(|c| c.kind).collect();
    assert_eq!(kinds, vec![CrossingKind::Loses, CrossingKind::Regains]);
    assert_eq!(coarse.critical.len(), fine.critical.len());
    for (point, finer) in coarse.critical.iter().zip(&fine.critical) {
        assert!(point.max_re.abs() < 1e-10, "{:e}", point.max_re);
        assert!(relative(point.wind, finer.wind) < 1e-9);
        assert_eq!(point.mode.len(), 8);
        // Independently of the refinement: max_re changes sign across U* ± 1e-8 U*.
        let offset = 1e-8 * point.wind;
        let before = eigenvalues(&eight_dof(point.wind - offset), KEPT).expect("eigenvalues");
        let after = eigenvalues(&eight_dof(point.wind + offset), KEPT).expect("eigenvalues");
        let (before, after) = (before.max_re(), after.max_re());
        match point.kind {
            CrossingKind::Loses => assert!(before < 0.0 && after > 0.0, "{before:e} {after:e}"),
            CrossingKind::Regains => assert!(before > 0.0 && after < 0.0, "{before:e} {after:e}"),
        }
    }
    assert_eq!(coarse.sweep[0].tracked.len(), 8);
}
