//! The model along the equilibrium path: from a case and a wind speed to the reference state,
//! the Appendix B coefficients and the kernel inputs there ([`WindPoint`]), and the Galerkin
//! matrices along a wind grid, assembled once ([`PathMatrices`]).

use crate::aero::{self, AeroCoefficients};
use crate::assembler::{Assembler, Matrices};
use crate::case::Case;
use crate::continuation::{self, Equilibria, EquilibriumPath};
use crate::error::ModelError;
use crate::inputs::{Roots, kernel_inputs};
use crate::state::{self, ReferenceState, StateError};
use crate::trial::{InPlane, TrialSet};
use gallop_kernels::{KernelInputs, MAX_SYM_INDEX};

/// Everything the model knows at one wind speed of the equilibrium path.
#[derive(Debug, Clone, PartialEq)]
pub struct WindPoint {
    /// The reference state on the branch followed (docs/model.md §3).
    pub state: ReferenceState,
    /// Appendix B coefficients there (docs/model.md §4).
    pub aero: AeroCoefficients,
    /// The kernel inputs there (docs/model.md §5–6).
    pub inputs: KernelInputs,
    /// Every swing `phi` (rad) of the connected path at this wind, in path order (more than one
    /// only where the path folds back over `U`).
    pub equilibria: Vec<f64>,
}

/// The model at wind `wind` on the swing `phi` (an equilibrium of the path), with the Irvine
/// roots `roots` asks for; `equilibria` are every swing of the path at this wind.
pub fn point_on(
    case: &Case,
    wind: f64,
    phi: f64,
    equilibria: Vec<f64>,
    roots: Roots<'_>,
) -> Result<WindPoint, ModelError> {
    let state = state::state_at(case, wind, phi)?;
    let aero = aero::coefficients(&case.section, &case.air, &case.cable, wind, phi)
        .map_err(|source| StateError::Section { wind, source })?;
    let inputs = kernel_inputs(case, &state, &aero, roots)?;
    Ok(WindPoint {
        state,
        aero,
        inputs,
        equilibria,
    })
}

/// The model at each wind of `winds` (increasing), on the first equilibrium the path reaches
/// there (the one a slowly rising wind meets; docs/model.md §3.1).
pub fn path(case: &Case, winds: &[f64]) -> Result<Vec<WindPoint>, ModelError> {
    continuation::follow(case, winds)?
        .into_iter()
        .map(|Equilibria { wind, phi }| {
            let first = *phi.first().ok_or(StateError::NoConvergence {
                wind,
                what: "equilibrium path",
            })?;
            point_on(case, wind, first, phi, Roots::all())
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
/// (docs/model.md §7), built for speed: the path is traced once ([`continuation::trace_path`]
/// up to the grid's largest wind); the grid's wind points and their matrices are computed once,
/// with the Irvine roots of the functions the assembler uses only, each warm-started from the
/// previous wind ([`Roots`]). A wind off the grid (a refinement) is landed on the
/// same traced path by [`continuation::first_equilibrium_on`]: the first segment in path order
/// that holds it, bracketed by that segment's monotone end points, so it lands on the branch
/// [`at_wind`] (which re-traces from `U = 0`) would give, folds included; its roots are
/// warm-started from the nearest grid point's.
pub struct PathMatrices<'a> {
    case: &'a Case,
    assembler: &'a dyn Assembler,
    path: EquilibriumPath,
    sym_used: Vec<u32>,
    points: Vec<WindPoint>,
    matrices: Vec<Matrices>,
}

impl<'a> PathMatrices<'a> {
    /// The path of `case` at `winds` (increasing), assembled by `assembler`.
    pub fn new(
        case: &'a Case,
        assembler: &'a dyn Assembler,
        winds: &[f64],
    ) -> Result<Self, ModelError> {
        for &wind in winds {
            state::check_wind(wind)?;
        }
        let max_wind = winds.iter().copied().fold(0.0, f64::max);
        let path = continuation::trace_path(case, max_wind)?;
        let sym_used = used_sym_indices(assembler.trial());
        let mut points = Vec::with_capacity(winds.len());
        let mut warm: Option<[f64; MAX_SYM_INDEX]> = None;
        for Equilibria { wind, phi } in continuation::follow_on(case, &path, winds)? {
            let first = *phi.first().ok_or(StateError::NoConvergence {
                wind,
                what: "equilibrium path",
            })?;
            let roots = Roots::only(&sym_used).warm_from(warm.as_ref());
            let point = point_on(case, wind, first, phi, roots)?;
            warm = Some(point.inputs.sym_roots);
            points.push(point);
        }
        let matrices = points
            .iter()
            .map(|p| assembler.assemble(&p.inputs))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            case,
            assembler,
            path,
            sym_used,
            points,
            matrices,
        })
    }

    /// The wind points of the grid. Their `inputs.sym_roots` hold the Irvine roots of the
    /// assembler's `sym<j>` only; see [`Roots::only`] for the other entries.
    pub fn points(&self) -> &[WindPoint] {
        &self.points
    }

    /// The matrices at each wind point of the grid, in the order of [`Self::points`]
    /// (assembled once, when the path was built).
    pub fn grid_matrices(&self) -> &[Matrices] {
        &self.matrices
    }

    /// The index of the grid point at exactly `wind`, if any.
    fn grid_index(&self, wind: f64) -> Result<usize, usize> {
        self.points
            .binary_search_by(|p| p.state.wind.total_cmp(&wind))
    }

    /// The wind point at `wind`: the grid's when it is on the grid, else a new one on the
    /// traced path (see [`PathMatrices`]).
    pub fn point_at(&self, wind: f64) -> Result<WindPoint, ModelError> {
        match self.grid_index(wind) {
            Ok(i) => Ok(self.points[i].clone()),
            Err(i) => self.off_grid_point(wind, i),
        }
    }

    /// A wind point off the grid, `insert_at` being where `wind` would sit in the grid: landed
    /// on the traced path, roots warm-started from the nearer grid neighbour.
    fn off_grid_point(&self, wind: f64, insert_at: usize) -> Result<WindPoint, ModelError> {
        let Some(phi) = continuation::first_equilibrium_on(self.case, &self.path, wind)? else {
            // Beyond the traced path: follow it from `U = 0` as a plain query would.
            return at_wind(self.case, wind);
        };
        let warm = self
            .nearest_grid_point(wind, insert_at)
            .map(|p| p.inputs.sym_roots);
        let roots = Roots::only(&self.sym_used).warm_from(warm.as_ref());
        point_on(self.case, wind, phi, vec![phi], roots)
    }

    /// The grid point nearest `wind` among its two neighbours at `insert_at − 1`, `insert_at`.
    fn nearest_grid_point(&self, wind: f64, insert_at: usize) -> Option<&WindPoint> {
        let below = insert_at.checked_sub(1).and_then(|i| self.points.get(i));
        let above = self.points.get(insert_at);
        match (below, above) {
            (Some(b), Some(a)) if (a.state.wind - wind) < (wind - b.state.wind) => Some(a),
            (Some(b), _) => Some(b),
            (None, a) => a,
        }
    }

    /// The matrices at `wind` written into `out` (resized when its size differs), the form
    /// [`crate::stability::sweep`] asks for: on the grid a copy of the stored matrices, which
    /// allocates nothing once `out` has their size; off the grid a new wind point on the
    /// traced path (see [`PathMatrices`]) is computed and assembled into `out`.
    pub fn matrices_at(&self, wind: f64, out: &mut Matrices) -> Result<(), ModelError> {
        match self.grid_index(wind) {
            Ok(i) => {
                out.copy_from(&self.matrices[i]);
                Ok(())
            }
            Err(i) => {
                let point = self.off_grid_point(wind, i)?;
                Ok(self.assembler.assemble_into(&point.inputs, out)?)
            }
        }
    }
}

/// The indices `j` of the `sym<j>` of a trial set (docs/model.md §5), in its order.
pub fn used_sym_indices(trial: &TrialSet) -> Vec<u32> {
    trial
        .in_plane
        .iter()
        .filter_map(|p| match p {
            InPlane::Sym(j) => Some(*j),
            InPlane::Anti(_) => None,
        })
        .collect()
}
