//! The runtime inputs of every Galerkin kernel (docs/model.md §5–6), shared by the generated kernels and
//! the quadrature reference assembler: the two share *inputs*, never formulas.

/// Largest index `j` of a symmetric in-plane function `sym<j>` whose Irvine root a
/// [`KernelInputs`] carries.
pub const MAX_SYM_INDEX: usize = 8;

/// Linearised aerodynamic coefficients of Appendix B (docs/model.md §4), at one wind speed.
///
/// `c2*` act on the in-plane equation (along `abar2`), `c3*` on the out-of-plane equation
/// (along `abar3`); `*th` multiply the twist `theta` (N/m per rad), `*v`, `*w` the velocities
/// `v̇`, `ẇ` (N s/m²).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct AeroCoefficients {
    /// `c_{2θ}` (N/m per rad).
    pub c2th: f64,
    /// `c_{2v}` (N s/m²).
    pub c2v: f64,
    /// `c_{2w}` (N s/m²).
    pub c2w: f64,
    /// `c_{3θ}` (N/m per rad).
    pub c3th: f64,
    /// `c_{3v}` (N s/m²).
    pub c3v: f64,
    /// `c_{3w}` (N s/m²).
    pub c3w: f64,
}

/// Everything a Galerkin kernel needs at one wind speed (docs/model.md §3, §5, §6), in SI units.
///
/// The trial functions are fixed by the kernel (or the assembler); their runtime roots are
/// carried here: `sym_roots[j - 1]` is the Irvine root `b` of `sym<j>` (docs/model.md §5), and entries
/// for indices a trial set does not use may hold anything finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KernelInputs {
    /// Span (chord length) `l` (m).
    pub span: f64,
    /// Mass per unit length `m`, ice included (kg/m).
    pub mass: f64,
    /// Prestress `T` of the reference state (N).
    pub tension: f64,
    /// Axial stiffness `EA` (N).
    pub ea: f64,
    /// Bending stiffness `EI` (N m²).
    pub ei: f64,
    /// Torsional stiffness `GJ` (N m²).
    pub gj: f64,
    /// Curvature `kappa = p / T` of the reference state (1/m).
    pub kappa: f64,
    /// Modal structural damping ratio `xi` of every mode (-).
    pub damping: f64,
    /// Aerodynamic coefficients of Appendix B at this wind speed.
    pub aero: AeroCoefficients,
    /// Irvine roots `b_j`, `j = 1..=MAX_SYM_INDEX` (-), of `tan(b/2) = b/2 − (4/λ²)(b/2)³`.
    pub sym_roots: [f64; MAX_SYM_INDEX],
}

/// One field of [`KernelInputs`] as a description names it (`span`, `aero.c2th`,
/// `sym_roots`), with the length of the indexed ones: the list the generator checks every
/// `parameter … = field` of a description against (docs/generator.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputField {
    /// The dotted path of the field.
    pub path: &'static str,
    /// `Some(len)` for an array field, `None` for a scalar.
    pub len: Option<usize>,
}

impl KernelInputs {
    /// Every field, in declaration order.
    pub const FIELDS: &'static [InputField] = &[
        InputField {
            path: "span",
            len: None,
        },
        InputField {
            path: "mass",
            len: None,
        },
        InputField {
            path: "tension",
            len: None,
        },
        InputField {
            path: "ea",
            len: None,
        },
        InputField {
            path: "ei",
            len: None,
        },
        InputField {
            path: "gj",
            len: None,
        },
        InputField {
            path: "kappa",
            len: None,
        },
        InputField {
            path: "damping",
            len: None,
        },
        InputField {
            path: "aero.c2th",
            len: None,
        },
        InputField {
            path: "aero.c2v",
            len: None,
        },
        InputField {
            path: "aero.c2w",
            len: None,
        },
        InputField {
            path: "aero.c3th",
            len: None,
        },
        InputField {
            path: "aero.c3v",
            len: None,
        },
        InputField {
            path: "aero.c3w",
            len: None,
        },
        InputField {
            path: "sym_roots",
            len: Some(MAX_SYM_INDEX),
        },
    ];

    /// The number of numbers in the inputs: the 14 scalars of [`Self::FIELDS`] and the
    /// [`MAX_SYM_INDEX`] roots.
    pub const COUNT: usize = 14 + MAX_SYM_INDEX;

    /// Every number of the inputs, in the order of [`Self::FIELDS`] (the roots last).
    pub fn to_array(&self) -> [f64; Self::COUNT] {
        let a = &self.aero;
        let mut out = [0.0; Self::COUNT];
        out[..14].copy_from_slice(&[
            self.span,
            self.mass,
            self.tension,
            self.ea,
            self.ei,
            self.gj,
            self.kappa,
            self.damping,
            a.c2th,
            a.c2v,
            a.c2w,
            a.c3th,
            a.c3v,
            a.c3w,
        ]);
        out[14..].copy_from_slice(&self.sym_roots);
        out
    }

    /// The inputs of the numbers `values`, in the order of [`Self::to_array`].
    pub fn from_array(values: &[f64; Self::COUNT]) -> Self {
        let mut sym_roots = [0.0; MAX_SYM_INDEX];
        sym_roots.copy_from_slice(&values[14..]);
        KernelInputs {
            span: values[0],
            mass: values[1],
            tension: values[2],
            ea: values[3],
            ei: values[4],
            gj: values[5],
            kappa: values[6],
            damping: values[7],
            aero: AeroCoefficients {
                c2th: values[8],
                c2v: values[9],
                c2w: values[10],
                c3th: values[11],
                c3v: values[12],
                c3w: values[13],
            },
            sym_roots,
        }
    }

    /// The value of field `path` (one of [`Self::FIELDS`]), entry `index` of an array field
    /// (ignored for scalars); `None` for an unknown field or an index out of range.
    pub fn field(&self, path: &str, index: usize) -> Option<f64> {
        Some(match path {
            "span" => self.span,
            "mass" => self.mass,
            "tension" => self.tension,
            "ea" => self.ea,
            "ei" => self.ei,
            "gj" => self.gj,
            "kappa" => self.kappa,
            "damping" => self.damping,
            "aero.c2th" => self.aero.c2th,
            "aero.c2v" => self.aero.c2v,
            "aero.c2w" => self.aero.c2w,
            "aero.c3th" => self.aero.c3th,
            "aero.c3v" => self.aero.c3v,
            "aero.c3w" => self.aero.c3w,
            "sym_roots" => *self.sym_roots.get(index)?,
            _ => return None,
        })
    }

    /// A mutable reference to field `path`, entry `index` of an array field; `None` as for
    /// [`Self::field`]. Lets a caller perturb one input by name (tangents, differences).
    pub fn field_mut(&mut self, path: &str, index: usize) -> Option<&mut f64> {
        Some(match path {
            "span" => &mut self.span,
            "mass" => &mut self.mass,
            "tension" => &mut self.tension,
            "ea" => &mut self.ea,
            "ei" => &mut self.ei,
            "gj" => &mut self.gj,
            "kappa" => &mut self.kappa,
            "damping" => &mut self.damping,
            "aero.c2th" => &mut self.aero.c2th,
            "aero.c2v" => &mut self.aero.c2v,
            "aero.c2w" => &mut self.aero.c2w,
            "aero.c3th" => &mut self.aero.c3th,
            "aero.c3v" => &mut self.aero.c3v,
            "aero.c3w" => &mut self.aero.c3w,
            "sym_roots" => self.sym_roots.get_mut(index)?,
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Protects the field table: every listed field reads back what was set through it, and
    // the table has one entry per field of the struct (15 scalars and arrays), in the order
    // of the array form.
    #[test]
    fn every_listed_field_reads_and_writes_by_name() {
        let mut inputs = KernelInputs {
            span: 0.0,
            mass: 0.0,
            tension: 0.0,
            ea: 0.0,
            ei: 0.0,
            gj: 0.0,
            kappa: 0.0,
            damping: 0.0,
            aero: AeroCoefficients::default(),
            sym_roots: [0.0; MAX_SYM_INDEX],
        };
        let mut value = 1.0;
        for field in KernelInputs::FIELDS {
            for index in 0..field.len.unwrap_or(1) {
                *inputs.field_mut(field.path, index).expect("known field") = value;
                assert_eq!(
                    inputs.field(field.path, index),
                    Some(value),
                    "{}",
                    field.path
                );
                value += 1.0;
            }
        }
        assert_eq!(value, 1.0 + 14.0 + MAX_SYM_INDEX as f64);
        assert_eq!(inputs.sym_roots[MAX_SYM_INDEX - 1], value - 1.0);
        assert!(inputs.field("sym_roots", MAX_SYM_INDEX).is_none());
        assert!(inputs.field("nope", 0).is_none());
        // The array form lists the same numbers in the table's order.
        let array = inputs.to_array();
        assert!(array.iter().enumerate().all(|(i, &x)| x == 1.0 + i as f64));
        assert_eq!(KernelInputs::from_array(&array), inputs);
    }
}
