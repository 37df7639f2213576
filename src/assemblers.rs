//! Choosing the Galerkin assembler for a case (SPEC §10 `--assembler`, issue 4): a generated
//! kernel when the catalogue holds the trial set, the quadrature reference otherwise.

use crate::cli::AssemblerChoice;
use anyhow::Result;
use gallop_model::{Assembler, GeneratedAssembler, TrialSet};
use gallop_reference::ReferenceAssembler;

/// The assembler for `trial`: the one asked for, or by default the generated kernel when the
/// catalogue has one and the reference otherwise (saying so on stderr). An explicit
/// `generated` for a set outside the catalogue is an error naming the nearest sets.
pub fn choose(trial: &TrialSet, choice: Option<AssemblerChoice>) -> Result<Box<dyn Assembler>> {
    Ok(match choice {
        Some(AssemblerChoice::Reference) => Box::new(ReferenceAssembler::new(trial.clone())),
        Some(AssemblerChoice::Generated) => Box::new(GeneratedAssembler::new(trial)?),
        None => match GeneratedAssembler::new(trial) {
            Ok(generated) => Box::new(generated),
            Err(_) => {
                eprintln!(
                    "gallop: note: no generated kernel for the trial set {trial}; using the quadrature reference assembler"
                );
                Box::new(ReferenceAssembler::new(trial.clone()))
            }
        },
    })
}
