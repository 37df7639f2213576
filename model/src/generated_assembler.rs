//! The generated kernels behind the [`Assembler`] trait (docs/model.md §6): a trial set matches a
//! catalogue kernel when it holds the same functions in any order; rows and columns are then
//! permuted from the kernel's order to the case file's.

use crate::assembler::{AssembleError, Assembler, Matrices};
use crate::trial::{InPlane, TrialSet};
use crate::validate;
use gallop_kernels::{CATALOGUE, KernelEntry, KernelInputs};
use nalgebra::DMatrix;

/// Largest `m + n` whose reordering uses a stack buffer (every catalogue kernel; a larger one
/// would use the heap).
const MAX_DIM: usize = 16;

/// A generated, unrolled kernel of the catalogue for one trial set.
#[derive(Debug, Clone)]
pub struct GeneratedAssembler {
    trial: TrialSet,
    entry: &'static KernelEntry,
    /// `order[i]`: the kernel's row of the trial set's row `i`.
    order: Vec<usize>,
    /// Whether `order` is the identity (the trial set lists its functions in the kernel's
    /// order), so that no reordering is needed.
    in_kernel_order: bool,
}

fn in_plane_names(trial: &TrialSet) -> Vec<String> {
    trial.in_plane.iter().map(InPlane::to_string).collect()
}

impl GeneratedAssembler {
    /// The kernel for `trial`, or an error naming the nearest catalogue sets and how to
    /// generate the missing kernel.
    pub fn new(trial: &TrialSet) -> Result<Self, AssembleError> {
        let names = in_plane_names(trial);
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let entry = gallop_kernels::find_kernel(&refs, &trial.out_of_plane).ok_or_else(|| AssembleError::Unsupported {
            assembler: "generated".into(),
            trial: trial.to_string(),
            reason: format!(
                "no catalogue kernel holds it (nearest: {}); add a line for it to codegen/catalogue.toml and run `cargo run -p gallop-codegen --bin regen`, compile one into your crate with `gallop_macros::assembler!`, or use --assembler reference",
                nearest(trial).join(", ")
            ),
        })?;
        let m = trial.in_plane.len();
        let mut order = Vec::with_capacity(trial.len());
        for name in &names {
            order.push(entry.in_plane.iter().position(|n| n == name).unwrap_or(0));
        }
        for k in &trial.out_of_plane {
            order.push(
                m + entry
                    .out_of_plane
                    .iter()
                    .position(|kk| kk == k)
                    .unwrap_or(0),
            );
        }
        let in_kernel_order = order.iter().enumerate().all(|(i, &k)| i == k);
        Ok(Self {
            trial: trial.clone(),
            entry,
            order,
            in_kernel_order,
        })
    }

    /// True when the catalogue has a kernel for `trial`.
    pub fn has_kernel(trial: &TrialSet) -> bool {
        Self::new(trial).is_ok()
    }

    /// The catalogue entry in use.
    pub fn entry(&self) -> &'static KernelEntry {
        self.entry
    }

    /// Turns `matrix`, which holds the transpose of a kernel output (kernel order), into
    /// that output in the trial set's order: entry `(i, j)` becomes the kernel's
    /// `(order[i], order[j])`, i.e. the stored `(order[j], order[i])`.
    /// `scratch` holds `n²` entries.
    fn reorder_transposed(&self, matrix: &mut DMatrix<f64>, scratch: &mut [f64]) {
        let n = self.order.len();
        let kernel = scratch;
        kernel.copy_from_slice(matrix.as_slice());
        for (j, &kj) in self.order.iter().enumerate() {
            for (i, &ki) in self.order.iter().enumerate() {
                // Column-major storage: the stored (row kj, column ki) is at ki * n + kj.
                matrix[(i, j)] = kernel[ki * n + kj];
            }
        }
    }
}

/// The (up to three) catalogue sets closest to `trial`: fewest functions added or missing.
fn nearest(trial: &TrialSet) -> Vec<String> {
    let names = in_plane_names(trial);
    let mut scored: Vec<(usize, String)> = CATALOGUE
        .iter()
        .map(|e| {
            let missing = names
                .iter()
                .filter(|n| !e.in_plane.contains(&n.as_str()))
                .count()
                + trial
                    .out_of_plane
                    .iter()
                    .filter(|k| !e.out_of_plane.contains(k))
                    .count();
            let extra = e
                .in_plane
                .iter()
                .filter(|n| !names.iter().any(|m| m == *n))
                .count()
                + e.out_of_plane
                    .iter()
                    .filter(|k| !trial.out_of_plane.contains(k))
                    .count();
            let outs: Vec<String> = e.out_of_plane.iter().map(|k| format!("w{k}")).collect();
            (
                missing + extra,
                format!("{{{}; {}}}", e.in_plane.join(", "), outs.join(", ")),
            )
        })
        .collect();
    scored.sort();
    scored.into_iter().take(3).map(|(_, s)| s).collect()
}

impl Assembler for GeneratedAssembler {
    fn name(&self) -> &str {
        "generated"
    }

    fn trial(&self) -> &TrialSet {
        &self.trial
    }

    fn assemble_into(
        &self,
        inputs: &KernelInputs,
        out: &mut Matrices,
    ) -> Result<(), AssembleError> {
        self.check(inputs)?;
        let n = self.order.len();
        out.ensure_size(n);
        // The kernel writes every entry of its four row-major `n × n` outputs straight into
        // the column-major storage of `out`, which then holds their transposes; one in-place
        // pass per matrix turns them round and into the trial set's order (no
        // buffer to clear per call).
        self.entry
            .assemble_row_major(
                inputs,
                out.m.as_mut_slice(),
                out.c.as_mut_slice(),
                out.k.as_mut_slice(),
                out.h.as_mut_slice(),
            )
            .map_err(|e| AssembleError::Unsupported {
                assembler: "generated".into(),
                trial: self.trial.to_string(),
                reason: e.to_string(),
            })?;
        self.to_trial_order(out);
        Ok(())
    }

    fn assemble_tangent_into(
        &self,
        inputs: &KernelInputs,
        tangent: &KernelInputs,
        out: &mut Matrices,
        d_out: &mut Matrices,
    ) -> Option<Result<(), AssembleError>> {
        Some((|| {
            self.check(inputs)?;
            let n = self.order.len();
            out.ensure_size(n);
            d_out.ensure_size(n);
            // As in `assemble_into`: row-major outputs into column-major storage, then one
            // pass per matrix; the derivative kernel writes every entry of all eight.
            (self.entry.tangent)(
                inputs,
                tangent,
                out.m.as_mut_slice(),
                out.c.as_mut_slice(),
                out.k.as_mut_slice(),
                out.h.as_mut_slice(),
                d_out.m.as_mut_slice(),
                d_out.c.as_mut_slice(),
                d_out.k.as_mut_slice(),
                d_out.h.as_mut_slice(),
            );
            self.to_trial_order(out);
            self.to_trial_order(d_out);
            Ok(())
        })())
    }
}

impl GeneratedAssembler {
    /// The inputs as the kernels need them (and the Irvine root of every `sym<j>` used).
    fn check(&self, inputs: &KernelInputs) -> Result<(), AssembleError> {
        validate::kernel_inputs(inputs)?;
        for p in &self.trial.in_plane {
            if let InPlane::Sym(j) = p {
                validate::sym_root(inputs, *j)?;
            }
        }
        Ok(())
    }

    /// Turns matrices holding the transposes of kernel outputs (kernel order) into those
    /// outputs in the trial set's order.
    fn to_trial_order(&self, out: &mut Matrices) {
        if self.in_kernel_order {
            for matrix in [&mut out.m, &mut out.c, &mut out.k, &mut out.h] {
                matrix.transpose_mut();
            }
            return;
        }
        let n = self.order.len();
        let mut on_stack = [0.0f64; MAX_DIM * MAX_DIM];
        let mut on_heap = Vec::new();
        let scratch = if n <= MAX_DIM {
            &mut on_stack[..n * n]
        } else {
            on_heap.resize(n * n, 0.0);
            &mut on_heap[..]
        };
        for matrix in [&mut out.m, &mut out.c, &mut out.k, &mut out.h] {
            self.reorder_transposed(matrix, scratch);
        }
    }
}
