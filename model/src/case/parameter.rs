//! The numbers of a case that studies and maps vary (docs/cli.md `study`, `map`).

use super::{Case, CaseError, theta0_deg};
use std::fmt;

/// A number of a case that a study or a map may vary (docs/cli.md `study`, `map --vary`),
/// named as on the command line; values in the units of the case file (`theta0_deg` in
/// degrees).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
pub enum Parameter {
    /// `cable.sag`, the midspan sag with no wind `d0` (m).
    #[serde(rename = "sag")]
    Sag,
    /// `cable.damping`, the modal damping ratio `xi` (-).
    #[serde(rename = "damping")]
    Damping,
    /// `section.theta0_deg`, the section's rotation at no wind (degrees).
    #[serde(rename = "theta0_deg")]
    Theta0Deg,
    /// `cable.mass`, the mass per unit length `m` (kg/m).
    #[serde(rename = "mass")]
    Mass,
    /// `cable.span`, the span `l` (m).
    #[serde(rename = "span")]
    Span,
    /// `cable.EA` (N).
    #[serde(rename = "EA")]
    Ea,
    /// `cable.EI` (N m²).
    #[serde(rename = "EI")]
    Ei,
    /// `cable.GJ` (N m²).
    #[serde(rename = "GJ")]
    Gj,
    /// `cable.diameter` `D` (m).
    #[serde(rename = "diameter")]
    Diameter,
    /// `air.density` `rho_a` (kg/m³).
    #[serde(rename = "density")]
    Density,
}

impl Parameter {
    /// Every parameter, in the order of docs/cli.md.
    pub const ALL: [Parameter; 10] = [
        Parameter::Sag,
        Parameter::Damping,
        Parameter::Theta0Deg,
        Parameter::Mass,
        Parameter::Span,
        Parameter::Ea,
        Parameter::Ei,
        Parameter::Gj,
        Parameter::Diameter,
        Parameter::Density,
    ];

    /// The command-line name (`sag`, `theta0_deg`, `EA`, …).
    pub fn name(self) -> &'static str {
        match self {
            Parameter::Sag => "sag",
            Parameter::Damping => "damping",
            Parameter::Theta0Deg => "theta0_deg",
            Parameter::Mass => "mass",
            Parameter::Span => "span",
            Parameter::Ea => "EA",
            Parameter::Ei => "EI",
            Parameter::Gj => "GJ",
            Parameter::Diameter => "diameter",
            Parameter::Density => "density",
        }
    }

    /// The case-file field it sets (`cable.sag`, `section.theta0_deg`, `air.density`).
    pub fn field(self) -> &'static str {
        match self {
            Parameter::Sag => "cable.sag",
            Parameter::Damping => "cable.damping",
            Parameter::Theta0Deg => "section.theta0_deg",
            Parameter::Mass => "cable.mass",
            Parameter::Span => "cable.span",
            Parameter::Ea => "cable.EA",
            Parameter::Ei => "cable.EI",
            Parameter::Gj => "cable.GJ",
            Parameter::Diameter => "cable.diameter",
            Parameter::Density => "air.density",
        }
    }

    /// Its unit, for tables and plots (`m`, `deg`, `-` …).
    pub fn unit(self) -> &'static str {
        match self {
            Parameter::Sag | Parameter::Span | Parameter::Diameter => "m",
            Parameter::Damping => "-",
            Parameter::Theta0Deg => "deg",
            Parameter::Mass => "kg/m",
            Parameter::Ea => "N",
            Parameter::Ei | Parameter::Gj => "N m²",
            Parameter::Density => "kg/m³",
        }
    }

    /// Its value in `case`, in the units above.
    pub fn value(self, case: &Case) -> f64 {
        let c = &case.cable;
        match self {
            Parameter::Sag => c.sag,
            Parameter::Damping => c.damping,
            Parameter::Theta0Deg => case.section.theta0.to_degrees(),
            Parameter::Mass => c.mass,
            Parameter::Span => c.span,
            Parameter::Ea => c.ea,
            Parameter::Ei => c.ei,
            Parameter::Gj => c.gj,
            Parameter::Diameter => c.diameter,
            Parameter::Density => case.air.density,
        }
    }

    /// Sets it in `case` (`theta0_deg` checked here, since it is stored in radians; the rest
    /// by [`Case::validate`]).
    pub(super) fn set(self, case: &mut Case, value: f64) -> Result<(), CaseError> {
        let c = &mut case.cable;
        match self {
            Parameter::Sag => c.sag = value,
            Parameter::Damping => c.damping = value,
            Parameter::Theta0Deg => {
                case.section.theta0 = theta0_deg(self.field(), value)?.to_radians();
            }
            Parameter::Mass => c.mass = value,
            Parameter::Span => c.span = value,
            Parameter::Ea => c.ea = value,
            Parameter::Ei => c.ei = value,
            Parameter::Gj => c.gj = value,
            Parameter::Diameter => c.diameter = value,
            Parameter::Density => case.air.density = value,
        }
        Ok(())
    }
}

impl std::str::FromStr for Parameter {
    type Err = String;

    /// The parameter of a command-line name; the error lists the names.
    fn from_str(name: &str) -> Result<Self, String> {
        Parameter::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Parameter::ALL.iter().map(|p| p.name()).collect();
                format!(
                    "`{name}` is not a parameter; expected one of {}",
                    names.join(", ")
                )
            })
    }
}

impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
