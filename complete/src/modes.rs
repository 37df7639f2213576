//! Normal modes of the complete model's out-of-plane block (docs/model.md §8, paper Fig. 4): the first
//! two w-dominated modes, chosen by shape, against the reduced model, and the near-uniform
//! twist mode near `kappa sqrt(EI/J1)`.
//!
//! `K x = omega² M x` is solved by Arnoldi on `K⁻¹ M` (banded LU of `K`), whose largest
//! eigenvalues `1/omega²` are the lowest modes. A mode is *w-dominated* when `w` holds more
//! than half its kinetic energy (`m ∫ w²` against `J1 ∫ theta²`); its *shape* is its number of
//! half-waves (sign changes of `w` plus one). Mode `k` of the comparison is the lowest
//! w-dominated mode with `k` half-waves; the twist mode is the lowest mode that is not
//! w-dominated. The reduced model's mode `k` is `w = sin(k pi s/l)` with its slave twist
//! (docs/model.md §5) at `omega_k = (k pi/l) sqrt(T/m)`.

use super::arnoldi::{RitzPair, arnoldi, dot};
use super::band::{BandLu, C64};
use super::fem::{Field, Fields, Physics};
use super::statics::{Agreement, Profile, agreement, max_abs};
use super::{CompleteError, CompleteModel};
use gallop_model::AeroCoefficients;
use gallop_model::trial::{ClosedFormTwist, TrialFunction, omega, phi_w};

/// Krylov steps of the modal search.
const MODAL_STEPS: usize = 60;

/// One complete-model mode (docs/model.md §8).
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    /// Circular frequency `omega` (rad/s).
    pub omega: f64,
    /// Share of the kinetic energy carried by `w` (-).
    pub w_share: f64,
    /// Number of half-waves of `w` (-).
    pub half_waves: usize,
    /// The complete mode at the mesh nodes, scaled to best fit the reduced `w` (or to
    /// max |theta| = 1 for the twist mode).
    pub complete: Profile,
    /// The reduced model's mode `sin(k pi s/l)` with its slave twist (absent for the twist
    /// mode).
    pub reduced: Option<Profile>,
    /// Agreement of the shapes away from the supports (absent for the twist mode).
    pub agreement: Option<Agreement>,
}

/// The out-of-plane normal modes, complete vs reduced (docs/model.md §8).
#[derive(Debug, Clone, PartialEq)]
pub struct NormalModes {
    /// The first two w-dominated frequencies of the complete model (rad/s).
    pub omega_complete: [f64; 2],
    /// The reduced model's `(k pi/l) sqrt(T/m)`, `k = 1, 2` (rad/s).
    pub omega_reduced: [f64; 2],
    /// `omega_complete / omega_reduced − 1` (-).
    pub relative_difference: [f64; 2],
    /// The twist mode's frequency (rad/s), or why it was not found.
    pub omega_twist: Result<f64, String>,
    /// `kappa sqrt(EI/J1)` (rad/s), the twist mode's estimate of docs/model.md §8.
    pub omega_twist_estimate: f64,
    /// The two w-dominated modes.
    pub shapes: [ModeShape; 2],
    /// The twist mode, or why it was not found.
    pub twist: Result<ModeShape, String>,
    /// Every converged mode found, `(omega (rad/s), w share (-), half-waves)`, by frequency.
    pub spectrum: Vec<(f64, f64, usize)>,
}

/// A converged real mode: frequency and real shape vector.
struct RealMode {
    omega: f64,
    x: Vec<C64>,
    w_share: f64,
    half_waves: usize,
}

impl CompleteModel {
    /// The first two w-dominated out-of-plane modes and the twist mode (docs/model.md §8).
    pub fn normal_modes(&self) -> Result<NormalModes, CompleteError> {
        let modes = self.lowest_modes()?;
        let pick = |k: usize| {
            modes
                .iter()
                .find(|m| m.w_share > 0.5 && m.half_waves == k)
                .ok_or_else(|| CompleteError::ModeNotFound {
                    what: format!(
                        "no w-dominated out-of-plane mode with {k} half-wave(s) among the \
                         {} lowest complete-model modes",
                        modes.len()
                    ),
                })
        };
        let first = pick(1)?;
        let second = pick(2)?;
        let estimate = self.state.kappa * (self.inputs.ei / self.polar_inertia).sqrt();
        let twist = match modes.iter().find(|m| m.w_share <= 0.5) {
            Some(m) => Ok(self.twist_shape(m)),
            None => self.twist_near(estimate),
        };
        let reduced = [1, 2].map(|k| omega(TrialFunction::OutOfPlane(k), &self.inputs));
        let shapes = [
            self.compared_shape(first, 1)?,
            self.compared_shape(second, 2)?,
        ];
        let omega_complete = [first.omega, second.omega];
        Ok(NormalModes {
            omega_complete,
            omega_reduced: reduced,
            relative_difference: [0, 1].map(|i| omega_complete[i] / reduced[i] - 1.0),
            omega_twist: twist.as_ref().map(|t| t.omega).map_err(Clone::clone),
            omega_twist_estimate: estimate,
            shapes,
            twist,
            spectrum: modes
                .iter()
                .map(|m| (m.omega, m.w_share, m.half_waves))
                .collect(),
        })
    }

    /// The twist mode where it is not among the lowest modes: the twist-dominated mode nearest
    /// its estimate `kappa sqrt(EI/J1)` (rad/s), by shift-invert Arnoldi on
    /// `(K − omega_e² M)⁻¹ M`; why it was not found otherwise.
    fn twist_near(&self, estimate: f64) -> Result<ModeShape, String> {
        let not_found = |why: &str| {
            format!(
                "the twist mode is not among the {MODAL_STEPS} lowest complete-model modes, and \
                 near its estimate kappa sqrt(EI/J1) = {estimate:.4} rad/s {why}"
            )
        };
        if !(estimate.is_finite() && estimate > 0.0) {
            return Err(not_found("(not a positive number) it cannot be looked for"));
        }
        let shift = estimate * estimate;
        let pairs = self
            .shifted_ritz_pairs(shift, |i| 1.0 + (0.61 * i as f64).cos())
            .map_err(|e| match e {
                CompleteError::Singular { .. } => not_found("the shifted stiffness is singular"),
                e => not_found(&format!("the search failed: {e}")),
            })?;
        let mass_w = self.w_mass();
        // A Ritz value mu of the shifted operator is 1/(omega² − shift).
        let found: Vec<RealMode> = pairs
            .into_iter()
            .filter(|p| p.residual <= 1e-8 * p.value.norm() && p.value.re != 0.0)
            .filter_map(|p| {
                let omega2 = shift + 1.0 / p.value.re;
                (omega2 > 0.0).then(|| {
                    let value = C64::new(1.0 / omega2, 0.0);
                    self.real_mode(RitzPair { value, ..p }, &mass_w)
                })
            })
            .collect();
        let nearest = |m: &&RealMode| (m.omega - estimate).abs();
        if let Some(m) = found
            .iter()
            .filter(|m| m.w_share <= 0.5)
            .min_by(|a, b| nearest(a).total_cmp(&nearest(b)))
        {
            return Ok(self.twist_shape(m));
        }
        Err(
            match found.iter().min_by(|a, b| a.w_share.total_cmp(&b.w_share)) {
                Some(m) => not_found(&format!(
                    "every mode found is w-dominated (the least, at {:.4} rad/s, still carries \
                     {:.0} % of its kinetic energy in w): the twist is spread over the bending \
                     modes there",
                    m.omega,
                    100.0 * m.w_share
                )),
                None => not_found("no mode converged"),
            },
        )
    }

    /// The converged lowest modes, by increasing frequency.
    /// Ritz pairs of the shift-invert operator `(K − shift M)⁻¹ M` (`shift` in rad²/s²) by
    /// Arnoldi from the start vector `start(i)`: a Ritz value `mu` is `1/(omega² − shift)`.
    fn shifted_ritz_pairs(
        &self,
        shift: f64,
        start: impl Fn(usize) -> f64,
    ) -> Result<Vec<RitzPair>, CompleteError> {
        let lu = BandLu::factor(&[
            (C64::new(1.0, 0.0), &self.matrices.k),
            (C64::new(-shift, 0.0), &self.matrices.m),
        ])
        .ok_or(CompleteError::Singular {
            what: "out-of-plane stiffness matrix",
        })?;
        let start: Vec<C64> = (0..self.dofs.len())
            .map(|i| C64::new(start(i), 0.0))
            .collect();
        arnoldi(
            |x| {
                let mut y = self.matrices.m.mul_vec(x);
                lu.solve_in_place(&mut y);
                y
            },
            &start,
            MODAL_STEPS,
        )
    }

    fn lowest_modes(&self) -> Result<Vec<RealMode>, CompleteError> {
        let pairs = self.shifted_ritz_pairs(0.0, |i| 1.0 + (0.37 * i as f64).sin())?;
        let mass_w = self.w_mass();
        let mut modes: Vec<RealMode> = pairs
            .into_iter()
            .filter(|p| p.value.re > 0.0 && p.residual <= 1e-8 * p.value.norm())
            .map(|p| self.real_mode(p, &mass_w))
            .collect();
        modes.sort_by(|a, b| a.omega.total_cmp(&b.omega));
        Ok(modes)
    }

    /// The mass matrix of `w` alone (`m ∫ w²`, no `J1`).
    fn w_mass(&self) -> super::band::Band {
        let physics = Physics {
            tension: self.state.tension,
            kappa: self.state.kappa,
            ea: self.inputs.ea,
            ei: self.inputs.ei,
            gj: self.inputs.gj,
            mass: self.inputs.mass,
            polar_inertia: 0.0,
            damping: [0.0; 4],
            aero: AeroCoefficients::default(),
        };
        debug_assert_eq!(self.dofs.fields, Fields::OutOfPlane);
        self.dofs.assemble(&physics).m
    }

    /// A Ritz pair of `K⁻¹ M` as a real mode: `omega = 1/sqrt(value)`, the vector rotated to
    /// be real, its `w` share and half-waves.
    fn real_mode(&self, pair: RitzPair, mass_w: &super::band::Band) -> RealMode {
        let largest = pair
            .vector
            .iter()
            .copied()
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(C64::new(1.0, 0.0));
        let phase = largest.conj() / largest.norm();
        let x: Vec<C64> = pair
            .vector
            .iter()
            .map(|v| C64::new((v * phase).re, 0.0))
            .collect();
        let total = dot(&x, &self.matrices.m.mul_vec(&x)).re;
        let w_part = dot(&x, &mass_w.mul_vec(&x)).re;
        let w: Vec<f64> = (0..self.dofs.nodes.len())
            .map(|i| self.dofs.eval_at_node(&x, Field::W, i)[0].re)
            .collect();
        RealMode {
            omega: 1.0 / pair.value.re.sqrt(),
            half_waves: half_waves(&w),
            w_share: w_part / total,
            x,
        }
    }

    /// The mode `k` compared with the reduced model's: complete scaled by least squares on `w`.
    fn compared_shape(&self, mode: &RealMode, k: u32) -> Result<ModeShape, CompleteError> {
        let twist = ClosedFormTwist::new(k, &self.inputs)?;
        let mut complete = self.profile_of(&mode.x);
        let reduced = Profile::from_fn(&complete.s, |s| {
            let [w, _, w2] = phi_w(k, &self.inputs, s);
            let th = twist.eval(s)[0];
            [w, th, -w2 + self.state.kappa * th]
        });
        let num: f64 = complete.w.iter().zip(&reduced.w).map(|(a, b)| a * b).sum();
        let den: f64 = complete.w.iter().map(|a| a * a).sum();
        scale_profile(&mut complete, num / den);
        Ok(ModeShape {
            omega: mode.omega,
            w_share: mode.w_share,
            half_waves: mode.half_waves,
            agreement: Some(agreement(
                &complete,
                &reduced,
                self.span,
                super::statics::AGREEMENT_MARGIN,
            )),
            complete,
            reduced: Some(reduced),
        })
    }

    /// The twist mode, scaled to max |theta| = 1.
    fn twist_shape(&self, mode: &RealMode) -> ModeShape {
        let mut complete = self.profile_of(&mode.x);
        let scale = max_abs(&complete.theta);
        scale_profile(&mut complete, 1.0 / scale);
        ModeShape {
            omega: mode.omega,
            w_share: mode.w_share,
            half_waves: mode.half_waves,
            complete,
            reduced: None,
            agreement: None,
        }
    }
}

/// Multiplies every field of `p` by `c`.
fn scale_profile(p: &mut Profile, c: f64) {
    for v in p.w.iter_mut().chain(&mut p.theta).chain(&mut p.kappa2) {
        *v *= c;
    }
}

/// Half-waves of a sampled `w`: sign changes (ignoring values below 1e-6 of the largest) + 1.
fn half_waves(w: &[f64]) -> usize {
    let floor = 1e-6 * max_abs(w);
    let mut last = 0.0_f64;
    let mut changes = 0;
    for &v in w.iter().filter(|v| v.abs() > floor) {
        if last != 0.0 && v.signum() != last.signum() {
            changes += 1;
        }
        last = v;
    }
    changes + 1
}
