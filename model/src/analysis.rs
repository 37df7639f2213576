//! The wiring of the data flow (DESIGN.md): from a case and a wind speed to the reference
//! state, the Appendix B coefficients and the kernel inputs of that wind speed.

use crate::aero::{self, AeroCoefficients};
use crate::assembler::{Assembler, Matrices};
use crate::case::Case;
use crate::continuation::{self, Equilibria};
use crate::error::ModelError;
use crate::inputs::kernel_inputs;
use crate::state::{self, ReferenceState, StateError};
use gallop_generated::KernelInputs;

/// Everything the model knows at one wind speed of the equilibrium path.
#[derive(Debug, Clone, PartialEq)]
pub struct WindPoint {
    /// The reference state on the branch followed (SPEC §3).
    pub state: ReferenceState,
    /// Appendix B coefficients there (SPEC §4).
    pub aero: AeroCoefficients,
    /// The kernel inputs there (SPEC §5–6).
    pub inputs: KernelInputs,
    /// Every swing `phi` (rad) of the connected path at this wind, in path order (more than one
    /// only where the path folds back over `U`).
    pub equilibria: Vec<f64>,
}

/// The model at wind `wind` on the swing `phi` (an equilibrium of the path).
pub fn point_on(
    case: &Case,
    wind: f64,
    phi: f64,
    equilibria: Vec<f64>,
) -> Result<WindPoint, ModelError> {
    let state = state::state_at(case, wind, phi)?;
    let aero = aero::coefficients(&case.section, &case.air, &case.cable, wind, phi)
        .map_err(|source| StateError::Section { wind, source })?;
    let inputs = kernel_inputs(case, &state, &aero)?;
    Ok(WindPoint {
        state,
        aero,
        inputs,
        equilibria,
    })
}

/// The model at each wind of `winds` (increasing), on the first equilibrium the path reaches
/// there (the one a slowly rising wind meets; SPEC §3.1).
pub fn path(case: &Case, winds: &[f64]) -> Result<Vec<WindPoint>, ModelError> {
    continuation::follow(case, winds)?
        .into_iter()
        .map(|Equilibria { wind, phi }| {
            let first = *phi.first().ok_or(StateError::NoConvergence {
                wind,
                what: "equilibrium path",
            })?;
            point_on(case, wind, first, phi)
        })
        .collect()
}

/// The model at one wind speed, following the path from `U = 0`.
pub fn at_wind(case: &Case, wind: f64) -> Result<WindPoint, ModelError> {
    path(case, &[wind])?.pop().ok_or_else(|| {
        StateError::NoConvergence {
            wind,
            what: "equilibrium path",
        }
        .into()
    })
}

/// The Galerkin matrices along the equilibrium path of a case, for the stability analysis
/// (SPEC §7): the grid's wind points are computed once; a wind off the grid (a refinement)
/// follows the path from `U = 0` again, so it lands on the same branch, never a neighbour.
pub struct PathMatrices<'a> {
    case: &'a Case,
    assembler: &'a dyn Assembler,
    points: Vec<WindPoint>,
}

impl<'a> PathMatrices<'a> {
    /// The path of `case` at `winds` (increasing), assembled by `assembler`.
    pub fn new(
        case: &'a Case,
        assembler: &'a dyn Assembler,
        winds: &[f64],
    ) -> Result<Self, ModelError> {
        Ok(Self {
            case,
            assembler,
            points: path(case, winds)?,
        })
    }

    /// The wind points of the grid.
    pub fn points(&self) -> &[WindPoint] {
        &self.points
    }

    /// The wind point at `wind`: the grid's when it is on the grid, else a new one.
    pub fn point_at(&self, wind: f64) -> Result<WindPoint, ModelError> {
        match self
            .points
            .binary_search_by(|p| p.state.wind.total_cmp(&wind))
        {
            Ok(i) => Ok(self.points[i].clone()),
            Err(_) => at_wind(self.case, wind),
        }
    }

    /// The matrices at `wind`.
    pub fn matrices_at(&self, wind: f64) -> Result<Matrices, ModelError> {
        let inputs = match self
            .points
            .binary_search_by(|p| p.state.wind.total_cmp(&wind))
        {
            Ok(i) => self.points[i].inputs,
            Err(_) => at_wind(self.case, wind)?.inputs,
        };
        Ok(self.assembler.assemble(&inputs)?)
    }
}
