//! The generated assembler writes its kernel's output straight into the caller's matrices and
//! turns it round in place: in the kernel's order and permuted.

use gallop_model::path::at_wind;
use gallop_model::{Assembler, Case, GeneratedAssembler, InPlane, Matrices, TrialSet};
use std::path::Path;

fn sample_cable() -> Case {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/cs2-d3.toml");
    Case::from_path(&path).expect("example case")
}

fn set(in_plane: &[InPlane], out_of_plane: &[u32]) -> TrialSet {
    TrialSet {
        in_plane: in_plane.to_vec(),
        out_of_plane: out_of_plane.to_vec(),
    }
}

/// The four matrices, named, for comparisons.
fn named(m: &Matrices) -> [(&'static str, &nalgebra::DMatrix<f64>); 4] {
    [("M", &m.m), ("C", &m.c), ("K", &m.k), ("H", &m.h)]
}

// Protects the reordering: a permuted trial set gets exactly the kernel-order matrices with
// rows and columns permuted, including the non-symmetric C and H (a transposition or index
// slip shows there), and a reused buffer of another size is resized.
#[test]
fn permuted_sets_get_the_permuted_kernel_matrices() {
    use InPlane::{Anti, Sym};
    let case = sample_cable();
    let inputs = at_wind(&case, 8.7).expect("wind point").inputs;
    let kernel_order = set(&[Sym(1), Anti(1), Sym(2), Anti(2)], &[1, 2, 3, 4]);
    let permuted = set(&[Anti(2), Sym(1), Sym(2), Anti(1)], &[3, 1, 4, 2]);
    // Row i of `permuted` is row `order[i]` of `kernel_order`.
    let order = [3, 0, 2, 1, 6, 4, 7, 5];
    let plain = GeneratedAssembler::new(&kernel_order)
        .expect("catalogue set")
        .assemble(&inputs)
        .expect("assembly");
    let mut reordered = Matrices::zeros(3);
    GeneratedAssembler::new(&permuted)
        .expect("catalogue set")
        .assemble_into(&inputs, &mut reordered)
        .expect("assembly");
    assert_ne!(
        plain.c,
        plain.c.transpose(),
        "C should not be symmetric here"
    );
    for ((name, p), (_, r)) in named(&plain).into_iter().zip(named(&reordered)) {
        for i in 0..8 {
            for j in 0..8 {
                assert_eq!(r[(i, j)], p[(order[i], order[j])], "{name}[({i}, {j})]");
            }
        }
    }
}

// Protects the in-place transposition of the kernel-order path: entry (i, j) of the trial
// set's matrices is the kernel's row-major entry i·n + j.
#[test]
fn kernel_order_sets_get_the_kernel_row_major_output() {
    let case = sample_cable();
    let inputs = at_wind(&case, 8.7).expect("wind point").inputs;
    let trial = set(&[InPlane::Sym(1), InPlane::Anti(1)], &[1, 2]);
    let assembler = GeneratedAssembler::new(&trial).expect("catalogue set");
    let matrices = assembler.assemble(&inputs).expect("assembly");
    assert_ne!(
        matrices.h,
        matrices.h.transpose(),
        "H should not be symmetric here"
    );
    let n = 4;
    let (mut m, mut c, mut k, mut h) = (vec![0.0; 16], vec![0.0; 16], vec![0.0; 16], vec![0.0; 16]);
    assembler
        .entry()
        .assemble_row_major(&inputs, &mut m, &mut c, &mut k, &mut h)
        .expect("slices long enough");
    for ((name, ours), raw) in named(&matrices).into_iter().zip([&m, &c, &k, &h]) {
        for i in 0..n {
            for j in 0..n {
                assert_eq!(ours[(i, j)], raw[i * n + j], "{name}[({i}, {j})]");
            }
        }
    }
}

/// The generated assembler without its derivative kernel, so that the sensitivities
/// differentiate it by differences.
struct WithoutTangent(GeneratedAssembler);

impl Assembler for WithoutTangent {
    fn name(&self) -> &str {
        "generated, differenced"
    }
    fn trial(&self) -> &TrialSet {
        self.0.trial()
    }
    fn assemble_into(
        &self,
        inputs: &gallop_kernels::KernelInputs,
        out: &mut Matrices,
    ) -> Result<(), gallop_model::assembler::AssembleError> {
        self.0.assemble_into(inputs, out)
    }
}

// Protects the exact derivatives behind the sensitivities: for a permuted trial set, the
// generated assembler's derivative kernel (rows and columns put in the trial set's order as
// for the values) gives the fourth-order difference of the same assembler along a tangent of
// every input to 1e-8 of each matrix, and its values are the assembly's.
#[test]
fn derivatives_of_a_permuted_set_equal_its_differences() {
    use InPlane::{Anti, Sym};
    let case = sample_cable();
    let inputs = at_wind(&case, 8.7).expect("wind point").inputs;
    let x = inputs.to_array();
    let tangent = gallop_kernels::KernelInputs::from_array(&std::array::from_fn(|i| {
        let rate = if i % 3 == 0 { 0.7 } else { -0.4 };
        rate * 1e-2 * x[i]
    }));
    let permuted = set(&[Anti(2), Sym(1), Sym(2), Anti(1)], &[3, 1, 4, 2]);
    let exact = GeneratedAssembler::new(&permuted).expect("catalogue set");
    let differenced = WithoutTangent(exact.clone());
    let mut scratch: [Matrices; 4] = std::array::from_fn(|_| Matrices::zeros(0));
    let (mut d_exact, mut d_difference) = (Matrices::zeros(0), Matrices::zeros(0));
    use gallop_model::sensitivity::matrices_tangent;
    matrices_tangent(&exact, &inputs, &tangent, &mut scratch, &mut d_exact).expect("exact");
    let values = scratch[0].clone();
    matrices_tangent(
        &differenced,
        &inputs,
        &tangent,
        &mut scratch,
        &mut d_difference,
    )
    .expect("difference");
    let plain = exact.assemble(&inputs).expect("assembly");
    for ((name, e), (_, d)) in named(&d_exact).into_iter().zip(named(&d_difference)) {
        let scale = d.amax();
        assert!(scale > 0.0, "{name} moves along the tangent");
        let err = (e - d).amax() / scale;
        assert!(err < 1e-8, "{name}: exact vs difference {err:e}");
    }
    for ((name, v), (_, p)) in named(&values).into_iter().zip(named(&plain)) {
        assert!((v - p).amax() <= 1e-14 * p.amax(), "{name}: values");
    }
}
