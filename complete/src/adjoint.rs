//! The non-self-adjointness check of docs/model.md §8 (paper §6.1): the reduced model with the
//! neglected term put back, loaded by an end torque, and the out-of-plane displacement the
//! torque then causes.
//!
//! Static equations (no load along the span):
//! ```text
//! T w'' + (EI + GJ) kappa theta'' = 0                       (16)₃ with the term put back
//! GJ theta'' − EI kappa² theta + (EI + GJ) kappa w'' = 0    (16)₄
//! w = 0 at s = 0, l;   GJ (theta' + kappa w') = 0 at s = 0,  = M0 at s = l.
//! ```
//! The first gives `w'' = −c theta''`, `c = (EI + GJ) kappa / T` (m), so with `w = 0` at the
//! ends `w = −c (theta − theta(0) − Δ s/l)`, `Δ = theta(l) − theta(0)`; the second becomes
//! `GJ* theta'' − EI kappa² theta = 0`, `GJ* = GJ − (EI + GJ)² kappa² / T`, so
//! `theta = A e^{−q s} + B e^{−q (l − s)}`, `q = kappa sqrt(EI/GJ*)` (decaying exponentials:
//! no overflow for any `q l`). The two torque conditions,
//! `(1 − kappa c) theta' + kappa c Δ / l = 0` at `s = 0` and `= M0/GJ` at `s = l`, fix `A`, `B`.
//! The ratios `w_max / (theta_max d)` and `w_max / (theta_max l)` do not depend on `M0`.

use super::CompleteError;
use gallop_model::validate::InvalidValue;
use gallop_model::{Case, ReferenceState};

/// Samples of the span on which `w_max`, `theta_max` are taken.
const SAMPLES: usize = 20_001;

/// The result of the non-self-adjointness check (docs/model.md §8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfAdjointness {
    /// End torque `M0` applied at `s = l` (N m).
    pub torque: f64,
    /// Largest `|w|` (m).
    pub w_max: f64,
    /// Largest `|theta|` (rad).
    pub theta_max: f64,
    /// `w_max / (theta_max d)`, `d` the state's sag (-): docs/model.md §8's `self_adjointness_ratio`.
    pub ratio_sag: f64,
    /// `w_max / (theta_max l)` (-): docs/model.md §8's `self_adjointness_ratio_span` (the paper's
    /// normalisation).
    pub ratio_span: f64,
}

/// The torqued reduced model's solution: `theta` amplitudes and the constants of `w`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TorquedSolution {
    a: f64,
    b: f64,
    q: f64,
    c: f64,
    l: f64,
}

impl TorquedSolution {
    /// `[w, theta]` at `s` (m).
    pub(crate) fn at(&self, s: f64) -> [f64; 2] {
        let theta = |s: f64| self.a * (-self.q * s).exp() + self.b * (-self.q * (self.l - s)).exp();
        let (t0, tl) = (theta(0.0), theta(self.l));
        let th = theta(s);
        [-self.c * (th - t0 - (tl - t0) * s / self.l), th]
    }
}

/// Solves the torqued reduced model (module docs) for torque `m0` (N m).
pub(crate) fn torqued_solution(
    case: &Case,
    state: &ReferenceState,
    m0: f64,
) -> Result<TorquedSolution, CompleteError> {
    let (ei, gj, l) = (case.cable.ei, case.cable.gj, case.cable.span);
    let (t, kappa) = (state.tension, state.kappa);
    let c = (ei + gj) * kappa / t;
    let gj_star = gj - (ei + gj) * c * kappa;
    if gj_star.is_nan() || gj_star <= 0.0 {
        return Err(InvalidValue::new(
            "GJ − (EI + GJ)² kappa² / T",
            gj_star,
            "it must be positive for the torqued reduced model to have a bounded solution",
        )
        .into());
    }
    let q = kappa * (ei / gj_star).sqrt();
    let e = (-q * l).exp();
    let one_minus_e = -(-q * l).exp_m1();
    let (k1, k2) = (1.0 - kappa * c, kappa * c * one_minus_e / l);
    // Rows: conditions at s = 0 and s = l on (A, B).
    let (a11, a12) = (-k1 * q - k2, k1 * q * e + k2);
    let (a21, a22) = (-k1 * q * e - k2, k1 * q + k2);
    let det = a11 * a22 - a12 * a21;
    if !(det.abs() > 0.0 && det.is_finite()) {
        return Err(CompleteError::Singular {
            what: "torque boundary-condition system of the self-adjointness check",
        });
    }
    let rhs = m0 / gj;
    Ok(TorquedSolution {
        a: -a12 * rhs / det,
        b: a11 * rhs / det,
        q,
        c,
        l,
    })
}

/// The non-self-adjointness check of docs/model.md §8 for `case` at `state`, torque 1 N m at `s = l`.
pub fn self_adjointness(
    case: &Case,
    state: &ReferenceState,
) -> Result<SelfAdjointness, CompleteError> {
    let torque = 1.0;
    let solution = torqued_solution(case, state, torque)?;
    let l = case.cable.span;
    let (mut w_max, mut theta_max) = (0.0_f64, 0.0_f64);
    for i in 0..SAMPLES {
        let [w, th] = solution.at(l * i as f64 / (SAMPLES - 1) as f64);
        w_max = w_max.max(w.abs());
        theta_max = theta_max.max(th.abs());
    }
    Ok(SelfAdjointness {
        torque,
        w_max,
        theta_max,
        ratio_sag: w_max / (theta_max * state.sag),
        ratio_span: w_max / (theta_max * l),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use gallop_model::continuation::equilibria_at;
    use gallop_model::state::state_at;

    // Protects the closed form of the torqued reduced model: central differences of it must
    // satisfy both ODEs inside the span and the torque conditions at the ends.
    #[test]
    fn torqued_solution_satisfies_its_equations_and_end_torques() {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/cs1-basic.toml");
        let case = Case::from_path(&path).expect("case");
        let state =
            state_at(&case, 0.0, equilibria_at(&case, 0.0).expect("path").phi[0]).expect("state");
        let (ei, gj, l) = (case.cable.ei, case.cable.gj, case.cable.span);
        let (t, kappa) = (state.tension, state.kappa);
        let m0 = 3.0;
        let sol = torqued_solution(&case, &state, m0).expect("solution");
        let h = 0.5;
        let d = |s: f64, i: usize| {
            let [a, b, c] = [s - h, s, s + h].map(|x| sol.at(x)[i]);
            ((c - a) / (2.0 * h), (a - 2.0 * b + c) / (h * h))
        };
        for s in [10.0, 80.0, 200.0] {
            let (_, w2) = d(s, 0);
            let (_, th2) = d(s, 1);
            let th = sol.at(s)[1];
            let r3 = t * w2 + (ei + gj) * kappa * th2;
            let r4 = gj * th2 - ei * kappa * kappa * th + (ei + gj) * kappa * w2;
            assert!(r3.abs() < 1e-6 * (t * w2.abs() + 1e-3), "r3 {r3}");
            assert!(r4.abs() < 1e-5 * gj * th2.abs().max(1e-6), "r4 {r4}");
        }
        let torque = |s: f64| {
            let one_sided = |x: f64, i: usize| {
                let e = 1e-4;
                (sol.at(x + e)[i] - sol.at(x - e)[i]) / (2.0 * e)
            };
            gj * (one_sided(s, 1) + kappa * one_sided(s, 0))
        };
        assert!(torque(0.0).abs() < 1e-6 * m0);
        assert!((torque(l) - m0).abs() < 1e-6 * m0);
        assert!(sol.at(0.0)[0].abs() < 1e-15 && sol.at(l)[0].abs() < 1e-12);
    }
}
