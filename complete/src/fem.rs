//! The C¹ Hermite-cubic Ritz discretisation of the complete equations (7)–(8) (docs/model.md §8): the
//! element matrices of the beam energy derived in [`super`], their assembly into band matrices
//! over a graded mesh, the essential conditions `u = v = w = 0` at the ends, and evaluation of
//! the fields of a solution vector.
//!
//! Every field (`u, v, w, theta`) is a C¹ piecewise cubic with a value and a slope (d/ds) at
//! each node. `v` and `w` need C¹ (their energy has second derivatives); `u` and `theta` only
//! need C⁰, and C¹ is a conforming subspace of their energy space, so the Ritz method still
//! converges (and gives the same number of dofs per field, which keeps the code short).
//! Element integrals use 4-point Gauss–Legendre quadrature, exact for the degree-6 products of
//! two cubics, since `T` and `kappa` are constant.

use super::band::{Band, C64};
use gallop_kernels::AeroCoefficients;

/// A field of the complete model (paper §2): tangential `u`, normal `v`, binormal `w`
/// displacements (m) and twist `theta` (rad).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// Tangential displacement `u` (m).
    U,
    /// Normal (in-plane) displacement `v` (m).
    V,
    /// Binormal (out-of-plane) displacement `w` (m).
    W,
    /// Twist `theta` (rad).
    Theta,
}

/// Which fields a discretisation carries (docs/model.md §8): without wind the in-plane `(u, v)` and
/// out-of-plane `(w, theta)` blocks of eq. (7) decouple.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fields {
    /// `u, v` only.
    InPlane,
    /// `w, theta` only.
    OutOfPlane,
    /// All four, coupled by the aerodynamic forces.
    All,
}

impl Fields {
    /// The fields carried, in the node-major order of the dofs.
    pub fn list(self) -> &'static [Field] {
        match self {
            Fields::InPlane => &[Field::U, Field::V],
            Fields::OutOfPlane => &[Field::W, Field::Theta],
            Fields::All => &[Field::U, Field::V, Field::W, Field::Theta],
        }
    }
}

/// The physical coefficients of eq. (7) at one reference state (docs/model.md §8), SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Physics {
    /// Prestress `T` (N).
    pub tension: f64,
    /// Curvature `kappa` (1/m).
    pub kappa: f64,
    /// Axial stiffness `EA` (N).
    pub ea: f64,
    /// Bending stiffness `EI2 = EI3 = EI` (N m²).
    pub ei: f64,
    /// Torsional stiffness `GJ` (N m²).
    pub gj: f64,
    /// Mass per unit length `m` on `u, v, w` (kg/m).
    pub mass: f64,
    /// Polar inertia `J1` on `theta` (kg m).
    pub polar_inertia: f64,
    /// Viscous damping `c_u, c_v, c_w, c_theta` (N s/m², N s/m², N s/m², N s) of eq. (7).
    pub damping: [f64; 4],
    /// Linearised aerodynamic coefficients of eq. (25) (docs/model.md §4).
    pub aero: AeroCoefficients,
}

/// The numbering of the free dofs of a mesh (docs/model.md §8): node-major, for each node each carried
/// field's value then slope; the values of `u, v, w` at the two end nodes are fixed (essential
/// conditions of (8)) and have no number.
#[derive(Debug, Clone, PartialEq)]
pub struct Dofs {
    /// Node abscissae (m).
    pub nodes: Vec<f64>,
    /// The carried fields.
    pub fields: Fields,
    /// `index[(node · nf + field) · 2 + derivative]`: the free dof, or `None` if fixed.
    index: Vec<Option<usize>>,
    /// Number of free dofs.
    count: usize,
}

/// The band matrices of the discretised eq. (7) in the positive convention
/// `M ẍ + C ẋ + (K + H) x = f` (docs/model.md §8; §6's convention), over the free dofs.
#[derive(Debug, Clone, PartialEq)]
pub struct FeMatrices {
    /// Stiffness `K` of the beam energy (symmetric positive definite).
    pub k: Band,
    /// Mass `M`: `m` on `u, v, w`, `J1` on `theta`.
    pub m: Band,
    /// Damping `C`: structural `c_u … c_theta` minus the aerodynamic `c2v … c3w` terms.
    pub c: Band,
    /// Circulatory `H`: minus the aerodynamic `c2th`, `c3th` terms.
    pub h: Band,
}

/// Gauss–Legendre points on `[0, 1]` and weights (4 points, exact to degree 7).
const GAUSS: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// The four Hermite cubics on an element of length `h` (m) at `xi ∈ [0, 1]`, with their first
/// and second derivatives with respect to `s`: `[value, d/ds, d²/ds²]` of
/// (left value, left slope, right value, right slope).
pub fn hermite(h: f64, xi: f64) -> [[f64; 4]; 3] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        [
            1.0 - 3.0 * x2 + 2.0 * x3,
            h * (xi - 2.0 * x2 + x3),
            3.0 * x2 - 2.0 * x3,
            h * (x3 - x2),
        ],
        [
            6.0 * (x2 - xi) / h,
            1.0 - 4.0 * xi + 3.0 * x2,
            6.0 * (xi - x2) / h,
            3.0 * x2 - 2.0 * xi,
        ],
        [
            (12.0 * xi - 6.0) / (h * h),
            (6.0 * xi - 4.0) / h,
            (6.0 - 12.0 * xi) / (h * h),
            (6.0 * xi - 2.0) / h,
        ],
    ]
}

impl Dofs {
    /// Numbers the dofs of `fields` on `nodes` (m), fixing `u, v, w` at both ends.
    pub fn new(nodes: Vec<f64>, fields: Fields) -> Dofs {
        let list = fields.list();
        let last = nodes.len() - 1;
        let mut index = Vec::with_capacity(nodes.len() * list.len() * 2);
        let mut count = 0;
        for node in 0..nodes.len() {
            for &field in list {
                for derivative in 0..2 {
                    let fixed =
                        derivative == 0 && field != Field::Theta && (node == 0 || node == last);
                    if fixed {
                        index.push(None);
                    } else {
                        index.push(Some(count));
                        count += 1;
                    }
                }
            }
        }
        Dofs {
            nodes,
            fields,
            index,
            count,
        }
    }

    /// Number of free dofs.
    pub fn len(&self) -> usize {
        self.count
    }

    /// True when there are no free dofs.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.nodes.len() - 1
    }

    /// Position of `field` in the carried list, if carried.
    fn field_slot(&self, field: Field) -> Option<usize> {
        self.fields.list().iter().position(|&f| f == field)
    }

    /// The free dof of `(node, field, derivative)`, `None` if fixed or not carried.
    pub fn dof(&self, node: usize, field: Field, derivative: usize) -> Option<usize> {
        let nf = self.fields.list().len();
        let slot = self.field_slot(field)?;
        self.index[(node * nf + slot) * 2 + derivative]
    }

    /// The dofs of element `e`, in the local order (node, field, derivative).
    fn element_dofs(&self, e: usize) -> Vec<Option<usize>> {
        let nf = self.fields.list().len();
        let start = e * nf * 2;
        self.index[start..start + 4 * nf].to_vec()
    }

    /// Half-bandwidth of the assembled matrices: the largest index difference inside one
    /// element.
    pub fn bandwidth(&self) -> usize {
        (0..self.elements())
            .map(|e| {
                let d: Vec<usize> = self.element_dofs(e).into_iter().flatten().collect();
                match (d.iter().min(), d.iter().max()) {
                    (Some(a), Some(b)) => b - a,
                    _ => 0,
                }
            })
            .max()
            .unwrap_or(0)
    }

    /// Local row vectors `[value, d/ds, d²/ds²]` of `field` over the `4 nf` element dofs at
    /// `xi` on element `e` of length `h`, or zeros when the field is not carried.
    fn operators(&self, field: Field, h: f64, xi: f64) -> [Vec<f64>; 3] {
        let nf = self.fields.list().len();
        let mut rows = [vec![0.0; 4 * nf], vec![0.0; 4 * nf], vec![0.0; 4 * nf]];
        if let Some(slot) = self.field_slot(field) {
            let shapes = hermite(h, xi);
            for (order, row) in rows.iter_mut().enumerate() {
                for node in 0..2 {
                    for derivative in 0..2 {
                        row[node * 2 * nf + 2 * slot + derivative] =
                            shapes[order][2 * node + derivative];
                    }
                }
            }
        }
        rows
    }

    /// Assembles `K, M, C, H` of eq. (7) for `physics` (docs/model.md §8, energy of [`super`]).
    pub fn assemble(&self, physics: &Physics) -> FeMatrices {
        let n = self.count;
        let bw = self.bandwidth();
        let mut out = FeMatrices {
            k: Band::zeros(n, bw, bw),
            m: Band::zeros(n, bw, bw),
            c: Band::zeros(n, bw, bw),
            h: Band::zeros(n, bw, bw),
        };
        let nloc = 4 * self.fields.list().len();
        for e in 0..self.elements() {
            let h = self.nodes[e + 1] - self.nodes[e];
            let mut local = [
                vec![0.0; nloc * nloc],
                vec![0.0; nloc * nloc],
                vec![0.0; nloc * nloc],
                vec![0.0; nloc * nloc],
            ];
            for &(xi, weight) in &GAUSS {
                self.add_point(physics, h, xi, weight * h, &mut local);
            }
            let dofs = self.element_dofs(e);
            for (a, da) in dofs.iter().enumerate() {
                let Some(i) = *da else { continue };
                for (b, db) in dofs.iter().enumerate() {
                    let Some(j) = *db else { continue };
                    let at = a * nloc + b;
                    out.k.add(i, j, local[0][at]);
                    out.m.add(i, j, local[1][at]);
                    out.c.add(i, j, local[2][at]);
                    out.h.add(i, j, local[3][at]);
                }
            }
        }
        out
    }

    /// Adds the integrand of `K, M, C, H` at one quadrature point (weight `dw`, m) to the
    /// element matrices `local` (row-major `nloc × nloc`).
    fn add_point(&self, p: &Physics, h: f64, xi: f64, dw: f64, local: &mut [Vec<f64>; 4]) {
        let [u, du, _] = self.operators(Field::U, h, xi);
        let [v, dv, ddv] = self.operators(Field::V, h, xi);
        let [w, dw_, ddw] = self.operators(Field::W, h, xi);
        let [th, dth, _] = self.operators(Field::Theta, h, xi);
        let k = p.kappa;
        let combine = |a: &[f64], ca: f64, b: &[f64], cb: f64| -> Vec<f64> {
            a.iter().zip(b).map(|(x, y)| ca * x + cb * y).collect()
        };
        // Strains of paper eq. (2)-(3) and the prestress rotations.
        let strain = combine(&du, 1.0, &v, -k); // u' − kappa v
        let bend3 = combine(&ddv, 1.0, &du, k); // v'' + (kappa u)'
        let turn3 = combine(&dv, 1.0, &u, k); // v' + kappa u
        let torsion = combine(&dth, 1.0, &dw_, k); // theta' + kappa w'
        let bend2 = combine(&ddw, -1.0, &th, k); // −w'' + kappa theta
        let stiffness: [(&[f64], f64); 6] = [
            (&strain, p.ea),
            (&bend3, p.ei),
            (&turn3, p.tension),
            (&torsion, p.gj),
            (&bend2, p.ei),
            (&dw_, p.tension),
        ];
        let a = &p.aero;
        let [cu, cv, cw, cth] = p.damping;
        let nloc = u.len();
        let outer = |target: &mut Vec<f64>, left: &[f64], right: &[f64], scale: f64| {
            if scale == 0.0 {
                return;
            }
            for (i, &l) in left.iter().enumerate() {
                if l == 0.0 {
                    continue;
                }
                for (j, &r) in right.iter().enumerate() {
                    target[i * nloc + j] += scale * l * r;
                }
            }
        };
        for (row, coefficient) in stiffness {
            outer(&mut local[0], row, row, coefficient * dw);
        }
        outer(&mut local[1], &u, &u, p.mass * dw);
        outer(&mut local[1], &v, &v, p.mass * dw);
        outer(&mut local[1], &w, &w, p.mass * dw);
        outer(&mut local[1], &th, &th, p.polar_inertia * dw);
        outer(&mut local[2], &u, &u, cu * dw);
        outer(&mut local[2], &v, &v, (cv - a.c2v) * dw);
        outer(&mut local[2], &v, &w, -a.c2w * dw);
        outer(&mut local[2], &w, &v, -a.c3v * dw);
        outer(&mut local[2], &w, &w, (cw - a.c3w) * dw);
        outer(&mut local[2], &th, &th, cth * dw);
        outer(&mut local[3], &v, &th, -a.c2th * dw);
        outer(&mut local[3], &w, &th, -a.c3th * dw);
    }

    /// The load vector `∫ b3 N_w ds` of a uniform binormal load `b3` (N/m).
    pub fn uniform_binormal_load(&self, b3: f64) -> Vec<f64> {
        let mut f = vec![0.0; self.count];
        let nloc = 4 * self.fields.list().len();
        for e in 0..self.elements() {
            let h = self.nodes[e + 1] - self.nodes[e];
            let dofs = self.element_dofs(e);
            for &(xi, weight) in &GAUSS {
                let [w, _, _] = self.operators(Field::W, h, xi);
                for a in 0..nloc {
                    if let Some(i) = dofs[a] {
                        f[i] += b3 * w[a] * weight * h;
                    }
                }
            }
        }
        f
    }

    /// `[value, d/ds, d²/ds²]` of `field` of the solution `x` on element `e` at `xi ∈ [0, 1]`
    /// (the second derivative is the element's own: it jumps between elements).
    pub fn eval_on(&self, x: &[C64], field: Field, e: usize, xi: f64) -> [C64; 3] {
        let h = self.nodes[e + 1] - self.nodes[e];
        let shapes = hermite(h, xi);
        let mut out = [C64::new(0.0, 0.0); 3];
        for node in 0..2 {
            for derivative in 0..2 {
                if let Some(i) = self.dof(e + node, field, derivative) {
                    for (order, value) in out.iter_mut().enumerate() {
                        *value += x[i] * shapes[order][2 * node + derivative];
                    }
                }
            }
        }
        out
    }

    /// `[value, d/ds, d²/ds²]` of `field` of `x` at `s` (m); at a node the element to the
    /// right is used (to the left at `s = l`).
    pub fn eval(&self, x: &[C64], field: Field, s: f64) -> [C64; 3] {
        let e = self
            .nodes
            .partition_point(|&node| node <= s)
            .saturating_sub(1)
            .min(self.elements() - 1);
        let h = self.nodes[e + 1] - self.nodes[e];
        let xi = ((s - self.nodes[e]) / h).clamp(0.0, 1.0);
        self.eval_on(x, field, e, xi)
    }

    /// `[value, d/ds, d²/ds²]` of `field` of `x` at node `i`, the second derivative averaged
    /// over the two elements meeting there (one-sided at the ends).
    pub fn eval_at_node(&self, x: &[C64], field: Field, i: usize) -> [C64; 3] {
        let last = self.elements();
        if i == 0 {
            return self.eval_on(x, field, 0, 0.0);
        }
        if i == last {
            return self.eval_on(x, field, last - 1, 1.0);
        }
        let left = self.eval_on(x, field, i - 1, 1.0);
        let right = self.eval_on(x, field, i, 0.0);
        [right[0], right[1], (left[2] + right[2]) * 0.5]
    }
}
