//! Embedding gallop's kernels in a crate of one's own.
//!
//! The in-plane motion of a sagged cable is usually expanded in Irvine's symmetric modes
//! (`sym<j>`) and antisymmetric sines (`anti<j>`). This crate replaces the symmetric ones by
//! polynomial "bubbles" `4^j u^j (1 − u)^j`, `u = s/l` (the first is the parabola of the sag
//! itself), a family the gallop workspace does not know. [`assembler!`](gallop_macros::assembler)
//! compiles the Galerkin kernels of the description below in this crate, in exact closed form;
//! the tests check them against the same description evaluated by quadrature
//! (`gallop_codegen::verify::verify_source`) and this crate's small stability analysis
//! ([`first_loss`]) against gallop's critical speed for the standard set.
//!
//! The matrices are those of gallop's standard description (positive convention
//! `M q'' + C q' + (K + H) q = 0`, structural damping `2 xi sqrt(M_ii K_ii)` on the diagonal);
//! only the trial family differs.
//!
//! One caution for families of one's own: that damping rule is *modal* only where the trial
//! functions are orthogonal in `M` and `K` (Irvine's modes and the sines are). Two bubbles are
//! not: with `{bubble1, bubble2, anti1; w1, w2}` the symmetric in-plane mode near 2.32 rad/s
//! keeps a damping ratio of about 0.27 % instead of the cable's 0.44 %, and this sample cable
//! then "gallops" from 3.86 m/s instead of 6.3 m/s. Hence each kernel here holds one bubble;
//! a basis of several would need the damping written in its own modal form.

use gallop_kernels::{ErasedKernel, KernelInputs};
use gallop_model::Case;
use nalgebra::DMatrix;

gallop_macros::assembler! {
    description {
        coordinate s from 0 to l;
        parameter l = span in m, positive;
        parameter m = mass in kg/m, positive;
        parameter T = tension in N, positive;
        parameter EA = ea in N, positive;
        parameter EI = ei in N m^2, positive;
        parameter GJ = gj in N m^2, positive;
        parameter kappa = kappa in 1/m, positive;
        parameter xi = damping in 1;
        parameter c2th = aero.c2th in N/m;
        parameter c2v = aero.c2v in N s/m^2;
        parameter c2w = aero.c2w in N s/m^2;
        parameter c3th = aero.c3th in N/m;
        parameter c3v = aero.c3v in N s/m^2;
        parameter c3w = aero.c3w in N s/m^2;

        // The new family: polynomial bubbles, even about mid-span, zero at the supports.
        family bubble[j in 1..=4]: in_plane {
            parity even;
            let u = s/l;
            phi = 4^j*u^j*(1 - u)^j;
        }

        family anti[j in 1..=4]: in_plane {
            parity odd;
            phi = sin(2*j*pi*s/l);
        }

        // Out-of-plane sines with their slave twist, as in gallop's standard description.
        family w[k in 1..=4]: out_of_plane {
            if odd(k) { parity even; } else { parity odd; }
            phi = sin(k*pi*s/l);
            let a = k*pi/l;
            let r = EI/GJ;
            let q = kappa*sqrt(r);
            let P = -(1 + r)*kappa*a^2/(a^2 + q^2);
            let G = a*sqrt(r)*(kappa^2 - a^2)/(a^2 + q^2);
            if odd(k) {
                let C1 = -G/expm1(-q*l);
                let C2 = C1;
            } else {
                let C1 = G/(1 + exp(-q*l));
                let C2 = -C1;
            }
            theta = P*sin(a*s) + C1*exp(-q*s) + C2*exp(-q*(l - s));
        }

        entry M[i in in_plane, j in in_plane] = m*int(phi[i]*phi[j]);
        entry M[i in out_of_plane, j in out_of_plane] = m*int(phi[i]*phi[j]);
        entry K[i in in_plane, j in in_plane] = T*int(d(phi[i])*d(phi[j])) + EA*kappa^2/l*int(phi[i])*int(phi[j]);
        entry K[i in out_of_plane, j in out_of_plane] = T*int(d(phi[i])*d(phi[j]));
        entry C[i in in_plane, j in in_plane] = -c2v*int(phi[i]*phi[j]);
        entry C[i in in_plane, j in out_of_plane] = -c2w*int(phi[i]*phi[j]);
        entry C[i in out_of_plane, j in in_plane] = -c3v*int(phi[i]*phi[j]);
        entry C[i in out_of_plane, j in out_of_plane] = -c3w*int(phi[i]*phi[j]);
        entry H[i in in_plane, j in out_of_plane] = -c2th*int(phi[i]*theta[j]);
        entry H[i in out_of_plane, j in out_of_plane] = -c3th*int(phi[i]*theta[j]);
        entry C[i, i] += 2*xi*sqrt(M[i, i]*K[i, i]);
    }
    kernel bubble1_w1 = [bubble1; w1];
    kernel bubble1_anti1_w1to2 = [bubble1, anti1; w1, w2];
}

/// A row-major kernel and its size `N`.
#[derive(Debug, Clone, Copy)]
pub struct Kernel {
    /// The `NAME_row_major` entry point of a generated kernel.
    pub assemble: ErasedKernel,
    /// `N = m + n`.
    pub dim: usize,
}

/// The two kernels of this crate.
pub const BUBBLE1_W1: Kernel = Kernel {
    assemble: bubble1_w1_row_major,
    dim: 2,
};

/// `{bubble1, anti1; w1, w2}`.
pub const BUBBLE1_ANTI1_W1TO2: Kernel = Kernel {
    assemble: bubble1_anti1_w1to2_row_major,
    dim: 4,
};

/// The state matrix `A = [[0, I], [−M⁻¹(K + H), −M⁻¹C]]` of `kernel` at `inputs`, with or
/// without the circulatory matrix `H`; `None` when `M` is singular.
pub fn state_matrix(kernel: Kernel, inputs: &KernelInputs, with_h: bool) -> Option<DMatrix<f64>> {
    let n = kernel.dim;
    let mut parts = [
        vec![0.0; n * n],
        vec![0.0; n * n],
        vec![0.0; n * n],
        vec![0.0; n * n],
    ];
    let [m, c, k, h] = &mut parts;
    (kernel.assemble)(inputs, m, c, k, h);
    let [m, c, k, h] = parts.map(|v| DMatrix::from_row_slice(n, n, &v));
    let stiffness = if with_h { k + h } else { k };
    let m_inv = m.try_inverse()?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-&m_inv * stiffness));
    a.view_mut((n, n), (n, n)).copy_from(&(-&m_inv * c));
    Some(a)
}

/// The largest real part of the eigenvalues of the state matrix (1/s).
pub fn growth_rate(kernel: Kernel, inputs: &KernelInputs, with_h: bool) -> Option<f64> {
    let a = state_matrix(kernel, inputs, with_h)?;
    a.complex_eigenvalues()
        .iter()
        .map(|l| l.re)
        .reduce(f64::max)
}

/// Why [`first_loss`] found no speed.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    /// The model could not be evaluated at a wind speed.
    Model(String),
    /// The mass matrix was singular at a wind speed.
    SingularMass(f64),
}

impl std::fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AnalysisError::Model(e) => write!(f, "{e}"),
            AnalysisError::SingularMass(u) => write!(f, "the mass matrix is singular at {u} m/s"),
        }
    }
}

impl std::error::Error for AnalysisError {}

/// The growth rate of `kernel` for `case` at wind `wind` (m/s), on gallop's equilibrium
/// path (reference state, Appendix B coefficients, Irvine roots from `gallop-model`).
pub fn growth_rate_at(
    kernel: Kernel,
    case: &Case,
    wind: f64,
    with_h: bool,
) -> Result<f64, AnalysisError> {
    let point =
        gallop_model::path::at_wind(case, wind).map_err(|e| AnalysisError::Model(e.to_string()))?;
    growth_rate(kernel, &point.inputs, with_h).ok_or(AnalysisError::SingularMass(wind))
}

/// The first wind speed of `winds` (increasing) past which the equilibrium is unstable,
/// bisected to `1e-8` m/s between the grid points that bracket it; `None` when it stays stable.
pub fn first_loss(
    kernel: Kernel,
    case: &Case,
    winds: &[f64],
    with_h: bool,
) -> Result<Option<f64>, AnalysisError> {
    let rate = |u: f64| growth_rate_at(kernel, case, u, with_h);
    let mut previous: Option<(f64, f64)> = None;
    for &u in winds {
        let g = rate(u)?;
        if let Some((u0, g0)) = previous
            && g0 < 0.0
            && g >= 0.0
        {
            let (mut lo, mut hi) = (u0, u);
            while hi - lo > 1e-8 {
                let mid = 0.5 * (lo + hi);
                if rate(mid)? < 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Ok(Some(0.5 * (lo + hi)));
        }
        previous = Some((u, g));
    }
    Ok(None)
}
