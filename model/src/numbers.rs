//! The numbers of a case as the model's equations use them (SI units, `theta0` in rad), of a
//! number type `D`: plain `f64` for values, or a dual number whose derivative part is the
//! change along one direction of the inputs, for the derivatives of the state by the implicit
//! function theorem (docs/model.md §7, sensitivities).

use crate::case::{Case, Parameter};
use num_dual::{Dual64, DualNum};

/// The numbers of [`Case`] the equations of docs/model.md §3–6 read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseNumbers<D> {
    /// Span `l` (m).
    pub span: D,
    /// No-wind sag `d0` (m).
    pub sag: D,
    /// Mass per unit length `m` (kg/m).
    pub mass: D,
    /// `EA` (N).
    pub ea: D,
    /// `EI` (N m²).
    pub ei: D,
    /// `GJ` (N m²).
    pub gj: D,
    /// Diameter `D` (m).
    pub diameter: D,
    /// Damping ratio `xi` (-).
    pub damping: D,
    /// Air density `rho_a` (kg/m³).
    pub density: D,
    /// Gravity `g` (m/s²).
    pub gravity: D,
    /// `theta0` (rad).
    pub theta0: D,
}

impl CaseNumbers<f64> {
    /// The case's numbers.
    pub fn of(case: &Case) -> Self {
        let c = &case.cable;
        CaseNumbers {
            span: c.span,
            sag: c.sag,
            mass: c.mass,
            ea: c.ea,
            ei: c.ei,
            gj: c.gj,
            diameter: c.diameter,
            damping: c.damping,
            density: case.air.density,
            gravity: case.air.gravity,
            theta0: case.section.theta0,
        }
    }
}

impl CaseNumbers<Dual64> {
    /// The case's numbers with derivative parts along `parameter` (one unit of it: 1 m of sag,
    /// 1 degree of `theta0`, …; `None`: no parameter moves, the direction is the wind's).
    pub fn along(case: &Case, parameter: Option<Parameter>) -> Self {
        let n = CaseNumbers::of(case);
        let at = |value: f64, p: Parameter, per_unit: f64| {
            Dual64::new(value, if parameter == Some(p) { per_unit } else { 0.0 })
        };
        CaseNumbers {
            span: at(n.span, Parameter::Span, 1.0),
            sag: at(n.sag, Parameter::Sag, 1.0),
            mass: at(n.mass, Parameter::Mass, 1.0),
            ea: at(n.ea, Parameter::Ea, 1.0),
            ei: at(n.ei, Parameter::Ei, 1.0),
            gj: at(n.gj, Parameter::Gj, 1.0),
            diameter: at(n.diameter, Parameter::Diameter, 1.0),
            damping: at(n.damping, Parameter::Damping, 1.0),
            density: at(n.density, Parameter::Density, 1.0),
            gravity: Dual64::from(n.gravity),
            theta0: at(n.theta0, Parameter::Theta0Deg, std::f64::consts::PI / 180.0),
        }
    }
}

impl<D: DualNum<Primitive = f64> + Copy> CaseNumbers<D> {
    /// The no-wind tension `T0 = m g l² / (8 d0)` (N) (docs/model.md §3.3).
    pub fn no_wind_tension(&self) -> D {
        self.mass * self.gravity * self.span * self.span / (self.sag * 8.0)
    }

    /// The no-wind geometric stretch `e0 = (8/3)(d0/l)²` and strain `tau0 = T0/EA` (-) that fix
    /// the unstretched length (docs/model.md §3.3).
    pub fn no_wind_stretch_and_strain(&self) -> (D, D) {
        let ratio = self.sag / self.span;
        (
            ratio * ratio * (8.0 / 3.0),
            self.no_wind_tension() / self.ea,
        )
    }

    /// `½ rho_a U² D` (N/m) at wind `wind` (m/s).
    pub fn dynamic_load(&self, wind: D) -> D {
        self.density * wind * wind * self.diameter * 0.5
    }
}
