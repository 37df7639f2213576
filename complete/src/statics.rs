//! Static out-of-plane response to a uniform binormal load `b3` (docs/model.md §8, paper Fig. 3):
//! eq. (7)₃,₄ with the time terms zero, complete vs reduced.
//!
//! The reduced model (docs/model.md §8) is `T w'' + b3 = 0`, `w = 0` at the ends, and the condensed
//! twist of docs/model.md §5 with `phi_w''` replaced by `w'' = −b3/T`:
//! `GJ theta'' − EI kappa² theta = (EI + GJ) kappa b3 / T`, `theta' + kappa w' = 0` at the
//! ends. In closed form, with `x = s − l/2` and `q = kappa sqrt(EI/GJ)`:
//! `w = b3 s (l − s) / (2T)`,
//! `theta = −(EI + GJ) b3 / (EI kappa T) + A cosh(q x)`, `A = kappa b3 l / (2 T q sinh(q l/2))`,
//! the `cosh/sinh` ratio evaluated as `(e^{q(|x| − l/2)} + e^{−q(|x| + l/2)}) / (1 − e^{−q l})`
//! (no overflow, `expm1` for small `q l`), and `kappa2 = −w'' + kappa theta = b3/T + kappa theta`.

use super::band::{BandLu, C64};
use super::fem::Field;
use super::{CompleteError, CompleteModel};
use gallop_model::validate::InvalidValue;
use gallop_model::{Case, ReferenceState};

/// Fields along the span (docs/model.md §8 `static` and mode shapes): abscissae `s` (m) and `w` (m),
/// `theta` (rad), `kappa2 = −w'' + kappa theta` (1/m) there.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Abscissae (m): the mesh nodes, dense at the supports.
    pub s: Vec<f64>,
    /// Binormal displacement `w` (m, or normalised for a mode).
    pub w: Vec<f64>,
    /// Twist `theta` (rad, or normalised like `w`).
    pub theta: Vec<f64>,
    /// Out-of-plane bending `kappa2` (1/m, or normalised like `w`).
    pub kappa2: Vec<f64>,
}

impl Profile {
    /// The profile `[w, theta, kappa2] = fields(s)` at the abscissae `s` (m).
    pub fn from_fn(s: &[f64], fields: impl Fn(f64) -> [f64; 3]) -> Profile {
        let mut p = Profile {
            s: s.to_vec(),
            w: Vec::with_capacity(s.len()),
            theta: Vec::with_capacity(s.len()),
            kappa2: Vec::with_capacity(s.len()),
        };
        for &si in s {
            let [w, theta, kappa2] = fields(si);
            p.w.push(w);
            p.theta.push(theta);
            p.kappa2.push(kappa2);
        }
        p
    }
}

/// How closely the complete and reduced profiles agree away from the supports (docs/model.md §8):
/// `max |complete − reduced| / max |reduced|` over `margin ≤ s ≤ l − margin`, per field (-).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agreement {
    /// Distance from each support excluded from the comparison (m).
    pub margin: f64,
    /// For `w` (-).
    pub w: f64,
    /// For `theta` (-).
    pub theta: f64,
    /// For `kappa2` (-).
    pub kappa2: f64,
}

/// The bending boundary layer at `s = 0` (docs/model.md §8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayer {
    /// The expected decay length `sqrt(EI/T)` (m).
    pub expected: f64,
    /// The decay length of `kappa2_complete − kappa2_reduced` (m), measured from its values
    /// `g1, g2, g3` at `0.5, 1.5, 2.5 sqrt(EI/T)` from the support as
    /// `sqrt(EI/T) / ln((g1 − g2)/(g2 − g3))`, which cancels the slowly varying part of the gap
    /// (the models' difference away from the supports); `None` where the gap does not decay
    /// monotonically there, so that no decay length can be measured.
    pub measured: Option<f64>,
    /// `|kappa2_complete(0)| / max |kappa2_reduced|` (-): zero in the limit (eq. (8)).
    pub complete_at_support: f64,
    /// `|kappa2_reduced(0)| / max |kappa2_reduced|` (-): the reduced model does not vanish.
    pub reduced_at_support: f64,
}

/// The static response to a uniform `b3`, complete vs reduced (docs/model.md §8, paper Fig. 3).
#[derive(Debug, Clone, PartialEq)]
pub struct StaticResponse {
    /// The uniform binormal load `b3` (N/m).
    pub load: f64,
    /// The complete model's fields at the mesh nodes.
    pub complete: Profile,
    /// The reduced model's fields at the same abscissae.
    pub reduced: Profile,
    /// Agreement away from the supports (margin 2 m, docs/model.md §8).
    pub agreement: Agreement,
    /// The boundary layer at the support.
    pub layer: BoundaryLayer,
}

/// The distance from the supports beyond which docs/model.md §8 states the agreement (m).
pub const AGREEMENT_MARGIN: f64 = 2.0;

/// The drag per unit length `½ rho_a U² D c_d` (N/m) at the state's wind `U` and angle of
/// attack `gamma = −phi` (docs/model.md §8: the default load `b3` of the static response; it is applied
/// as a uniform binormal load on the reference state). Zero at `U = 0`.
pub fn drag_load(case: &Case, state: &ReferenceState) -> Result<f64, CompleteError> {
    let c = case.section.at_gamma(-state.phi)?;
    let u = state.wind;
    Ok(0.5 * case.air.density * u * u * case.cable.diameter * c.cd)
}

/// The reduced model's `(w, theta, kappa2)` at `s` (m) under uniform `b3` (N/m) (see the
/// module docs), for tension `t` (N), curvature `kappa` (1/m), span `l` (m), `ei`, `gj` (N m²).
pub fn reduced_static(b3: f64, t: f64, kappa: f64, l: f64, ei: f64, gj: f64, s: f64) -> [f64; 3] {
    let q = kappa * (ei / gj).sqrt();
    let x = (s - 0.5 * l).abs();
    let ratio = ((q * (x - 0.5 * l)).exp() + (-q * (x + 0.5 * l)).exp()) / -(-q * l).exp_m1();
    let theta = -(ei + gj) * b3 / (ei * kappa * t) + kappa * b3 * l / (2.0 * t * q) * ratio;
    let w = b3 * s * (l - s) / (2.0 * t);
    [w, theta, b3 / t + kappa * theta]
}

impl CompleteModel {
    /// The complete model's static solution vector under uniform `b3` (N/m): `K x = f`.
    fn static_solution(&self, b3: f64) -> Result<Vec<C64>, CompleteError> {
        let one = C64::new(1.0, 0.0);
        let lu = BandLu::factor(&[(one, &self.matrices.k)]).ok_or(CompleteError::Singular {
            what: "out-of-plane stiffness matrix",
        })?;
        Ok(lu.solve_real(&self.dofs.uniform_binormal_load(b3)))
    }

    /// `(w, theta, kappa2)` of the complete solution `x` at `s` (m), second derivatives from
    /// the element containing `s`.
    fn complete_fields_at(&self, x: &[C64], s: f64) -> [f64; 3] {
        let w = self.dofs.eval(x, Field::W, s);
        let th = self.dofs.eval(x, Field::Theta, s);
        [w[0].re, th[0].re, -w[2].re + self.state.kappa * th[0].re]
    }

    /// The complete model's fields at the mesh nodes (`kappa2` averaged over the two elements
    /// at an interior node).
    pub(crate) fn profile_of(&self, x: &[C64]) -> Profile {
        let mut p = Profile {
            s: self.dofs.nodes.clone(),
            w: Vec::new(),
            theta: Vec::new(),
            kappa2: Vec::new(),
        };
        for i in 0..self.dofs.nodes.len() {
            let w = self.dofs.eval_at_node(x, Field::W, i);
            let th = self.dofs.eval_at_node(x, Field::Theta, i);
            p.w.push(w[0].re);
            p.theta.push(th[0].re);
            p.kappa2.push(-w[2].re + self.state.kappa * th[0].re);
        }
        p
    }

    /// The complete model's `(w, theta, kappa2)` under uniform `b3` (N/m) at the abscissae `s`
    /// (m) (each element's own second derivative inside it), for grid-convergence studies.
    pub fn static_fields_at(&self, b3: f64, s: &[f64]) -> Result<Profile, CompleteError> {
        let x = self.static_solution(b3)?;
        let mut p = Profile {
            s: s.to_vec(),
            w: Vec::new(),
            theta: Vec::new(),
            kappa2: Vec::new(),
        };
        for &point in s {
            let [w, th, k2] = self.complete_fields_at(&x, point);
            p.w.push(w);
            p.theta.push(th);
            p.kappa2.push(k2);
        }
        Ok(p)
    }

    /// The static response to a uniform binormal load `b3` (N/m, non-zero) on the model's
    /// reference state, complete vs reduced (docs/model.md §8, paper Fig. 3).
    pub fn static_response(&self, b3: f64) -> Result<StaticResponse, CompleteError> {
        if !(b3.is_finite() && b3 != 0.0) {
            return Err(InvalidValue::new(
                "static load b3",
                b3,
                "it must be a finite non-zero load (N/m); at zero wind the default drag load is zero",
            )
            .into());
        }
        let x = self.static_solution(b3)?;
        let complete = self.profile_of(&x);
        let (t, kappa, l) = (self.state.tension, self.state.kappa, self.span);
        let (ei, gj) = (self.inputs.ei, self.inputs.gj);
        let reduced_at = |s: f64| reduced_static(b3, t, kappa, l, ei, gj, s);
        let reduced = Profile::from_fn(&complete.s, reduced_at);
        let finite = |p: &Profile| {
            [&p.w, &p.theta, &p.kappa2]
                .iter()
                .all(|v| v.iter().all(|x| x.is_finite()))
        };
        if !(finite(&complete) && finite(&reduced)) {
            return Err(InvalidValue::new(
                "static load b3",
                b3,
                "it is too large: the static response to it is not finite in double precision",
            )
            .into());
        }
        let agreement = agreement(&complete, &reduced, l, AGREEMENT_MARGIN);
        let expected = (ei / t).sqrt();
        let gap = |s: f64| self.complete_fields_at(&x, s)[2] - reduced_at(s)[2];
        let k2_scale = max_abs(&reduced.kappa2);
        let layer = BoundaryLayer {
            expected,
            measured: decay_length(gap, expected),
            complete_at_support: complete.kappa2[0].abs() / k2_scale,
            reduced_at_support: reduced.kappa2[0].abs() / k2_scale,
        };
        Ok(StaticResponse {
            load: b3,
            complete,
            reduced,
            agreement,
            layer,
        })
    }
}

/// The decay length (m) of `a e^{−s/L} + c` sampled by `gap` at `0.5, 1.5, 2.5 × layer` (m);
/// `None` where the samples do not decay like that (the ratio of their differences not above
/// 1).
fn decay_length(gap: impl Fn(f64) -> f64, layer: f64) -> Option<f64> {
    let [g1, g2, g3] = [0.5, 1.5, 2.5].map(|k| gap(k * layer));
    let length = layer / ((g1 - g2) / (g2 - g3)).ln();
    (length.is_finite() && length > 0.0).then_some(length)
}

/// Largest absolute value of a slice.
pub(crate) fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |a, &b| a.max(b.abs()))
}

/// `max |a − b| / max |b|` over the points with `margin ≤ s ≤ l − margin`.
fn relative_gap(s: &[f64], a: &[f64], b: &[f64], l: f64, margin: f64) -> f64 {
    let gap = s
        .iter()
        .zip(a.iter().zip(b))
        .filter(|(s, _)| **s >= margin && **s <= l - margin)
        .fold(0.0_f64, |m, (_, (x, y))| m.max((x - y).abs()));
    gap / max_abs(b)
}

/// The [`Agreement`] of two profiles on the same abscissae.
pub(crate) fn agreement(complete: &Profile, reduced: &Profile, l: f64, margin: f64) -> Agreement {
    let s = &complete.s;
    Agreement {
        margin,
        w: relative_gap(s, &complete.w, &reduced.w, l, margin),
        theta: relative_gap(s, &complete.theta, &reduced.theta, l, margin),
        kappa2: relative_gap(s, &complete.kappa2, &reduced.kappa2, l, margin),
    }
}

/// How much the static response changes when the grid is refined once ([`super::Grid::refined`]):
/// `max |fine − coarse| / max |fine|` per field over the coarse mesh's nodes (docs/model.md §8: "show
/// grid convergence").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticConvergence {
    /// Nodes of the coarse and the refined mesh.
    pub points: [usize; 2],
    /// Relative change of `w` (-).
    pub w: f64,
    /// Relative change of `theta` (-).
    pub theta: f64,
    /// Relative change of `kappa2` (-).
    pub kappa2: f64,
}

/// The [`StaticConvergence`] of `model` under uniform `b3` (N/m): `model` against the same
/// case and state on `model.grid.refined()`.
pub fn static_convergence(
    case: &Case,
    model: &CompleteModel,
    b3: f64,
) -> Result<StaticConvergence, CompleteError> {
    let fine = CompleteModel::with_polar_inertia(
        case,
        &model.state,
        model.grid.refined(),
        model.polar_inertia,
    )?;
    let s = model.nodes().to_vec();
    let a = model.static_fields_at(b3, &s)?;
    let b = fine.static_fields_at(b3, &s)?;
    let change = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .fold(0.0_f64, |m, (p, q)| m.max((p - q).abs()))
            / max_abs(y)
    };
    Ok(StaticConvergence {
        points: [model.nodes().len(), fine.nodes().len()],
        w: change(&a.w, &b.w),
        theta: change(&a.theta, &b.theta),
        kappa2: change(&a.kappa2, &b.kappa2),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the reduced static closed form: w'' = −b3/T, the twist ODE of docs/model.md §5 with
    // phi_w'' → w'', and theta' + kappa w' = 0 at both ends (central differences).
    #[test]
    fn reduced_static_solves_its_equations() {
        let (b3, t, kappa, l, ei, gj) = (2.0, 25_000.0, 7e-4, 267.0, 2100.0, 159.0);
        let f = |s: f64| reduced_static(b3, t, kappa, l, ei, gj, s);
        let h = 0.25;
        for s in [20.0, 133.5, 250.0] {
            let [a, b, c] = [s - h, s, s + h].map(f);
            let w2 = (a[0] - 2.0 * b[0] + c[0]) / (h * h);
            let th2 = (a[1] - 2.0 * b[1] + c[1]) / (h * h);
            assert!((w2 + b3 / t).abs() < 1e-9);
            let r = gj * th2 - ei * kappa * kappa * b[1] + (ei + gj) * kappa * w2;
            assert!(r.abs() < 1e-6 * (ei + gj) * kappa * b3 / t, "residual {r}");
            assert!((b[2] - (b3 / t + kappa * b[1])).abs() < 1e-15);
        }
        for s in [0.0, l] {
            let e = 1e-4;
            let [a, c] = [s - e, s + e].map(f);
            let slope = |i: usize| (c[i] - a[i]) / (2.0 * e);
            assert!((slope(1) + kappa * slope(0)).abs() < 1e-6 * kappa * b3 * l / t);
        }
    }
}
