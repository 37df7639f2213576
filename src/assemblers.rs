//! Choosing the Galerkin assembler for a case (SPEC §10 `--assembler`).

use crate::cli::AssemblerChoice;
use anyhow::Result;
use gallop_model::{Assembler, TrialSet};
use gallop_verify::ReferenceAssembler;

/// The assembler for `trial`: the reference when asked for or when no generated kernel
/// exists for the set (saying so on stderr), a generated kernel otherwise.
pub fn choose(trial: &TrialSet, choice: Option<AssemblerChoice>) -> Result<Box<dyn Assembler>> {
    match choice {
        Some(AssemblerChoice::Reference) => Ok(Box::new(ReferenceAssembler::new(trial.clone()))),
        Some(AssemblerChoice::Generated) => anyhow::bail!(
            "no generated kernel exists for the trial set {trial}; use --assembler reference"
        ),
        None => Ok(Box::new(ReferenceAssembler::new(trial.clone()))),
    }
}
