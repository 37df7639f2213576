//! Choosing the Galerkin assembler for a trial set (docs/cli.md `--assembler`): a generated
//! kernel when the catalogue holds the set (in any order), the quadrature reference otherwise.

use anyhow::Result;
use gallop_model::{Assembler, GeneratedAssembler, TrialSet};
use gallop_reference::ReferenceAssembler;
use serde::Serialize;

/// Which Galerkin assembler computes the matrices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum AssemblerKind {
    /// A generated, unrolled kernel from the catalogue (fast, exact closed forms).
    Generated,
    /// The quadrature reference assembler (slow, independent; any trial set of `m, n ≤ 8`).
    Reference,
}

impl std::fmt::Display for AssemblerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            AssemblerKind::Generated => "generated",
            AssemblerKind::Reference => "reference",
        })
    }
}

/// The assembler chosen for a trial set.
pub struct Chosen {
    /// The assembler.
    pub assembler: Box<dyn Assembler + Send + Sync>,
    /// Which one it is.
    pub kind: AssemblerKind,
    /// A note for the user when the default fell back to the reference (no catalogue kernel).
    pub note: Option<String>,
}

/// The kind of assembler [`choose`] picks for `trial` when none is asked for: the generated
/// kernel when the catalogue has one, the reference otherwise.
pub fn default_kind(trial: &TrialSet) -> AssemblerKind {
    if GeneratedAssembler::has_kernel(trial) {
        AssemblerKind::Generated
    } else {
        AssemblerKind::Reference
    }
}

/// The assembler for `trial`: the one asked for, or by default [`default_kind`] (with a note
/// when that is the reference). An explicit `generated` for a set outside the catalogue is an
/// error naming the nearest sets.
pub fn choose(trial: &TrialSet, asked: Option<AssemblerKind>) -> Result<Chosen> {
    let kind = asked.unwrap_or_else(|| default_kind(trial));
    let note = (asked.is_none() && kind == AssemblerKind::Reference).then(|| {
        format!(
            "no generated kernel for the trial set {trial}; using the quadrature reference assembler"
        )
    });
    let assembler: Box<dyn Assembler + Send + Sync> = match kind {
        AssemblerKind::Reference => Box::new(ReferenceAssembler::new(trial.clone())),
        AssemblerKind::Generated => Box::new(GeneratedAssembler::new(trial)?),
    };
    Ok(Chosen {
        assembler,
        kind,
        note,
    })
}
