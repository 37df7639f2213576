//! Where the sample cable of gallop's `examples/cs2-d3.toml` first gallops, with Irvine's
//! first symmetric mode (gallop's catalogue kernel) and with this crate's polynomial bubbles.

use gallop_embedding_example::{BUBBLE1_ANTI1_W1TO2, BUBBLE1_W1, Kernel, first_loss};
use std::process::ExitCode;

fn main() -> ExitCode {
    let case = match gallop_model::Case::from_toml_str(
        include_str!("../../cs2-d3.toml"),
        std::path::Path::new("."),
        "cs2-d3.toml",
    ) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("embedding: {e}");
            return ExitCode::FAILURE;
        }
    };
    let irvine =
        gallop_kernels::find_kernel(&["sym1"], &[1]).expect("{sym1; w1} is in the catalogue");
    let sets = [
        (
            "{sym1; w1} (gallop's catalogue)",
            Kernel {
                assemble: irvine.kernel,
                dim: 2,
            },
        ),
        ("{bubble1; w1}", BUBBLE1_W1),
        ("{bubble1, anti1; w1, w2}", BUBBLE1_ANTI1_W1TO2),
    ];
    let winds: Vec<f64> = (0..=60).map(|i| 0.25 * f64::from(i)).collect();
    println!("first loss of stability of cs2-d3 (m/s), with H and without:");
    for (label, kernel) in sets {
        let with = first_loss(kernel, &case, &winds, true);
        let without = first_loss(kernel, &case, &winds, false);
        match (with, without) {
            (Ok(a), Ok(b)) => println!("  {label:<36} {} {}", show(a), show(b)),
            (Err(e), _) | (_, Err(e)) => {
                eprintln!("embedding: {label}: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}

fn show(u: Option<f64>) -> String {
    u.map_or_else(|| "stable to 15 m/s".into(), |u| format!("{u:.6}"))
}
