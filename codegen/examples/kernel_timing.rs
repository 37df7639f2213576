//! Time per call of every catalogue kernel at the sample cable (a measurement, not a test):
//! `cargo run --release -p gallop-codegen --example kernel_timing`.

use gallop_generated::{AeroCoefficients, CATALOGUE, KernelInputs};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let mut inputs = KernelInputs {
        span: 267.0,
        mass: 1.8,
        tension: 25398.38,
        ea: 29.7e6,
        ei: 2100.0,
        gj: 159.0,
        kappa: 6.93e-4,
        damping: 0.0044,
        aero: AeroCoefficients {
            c2th: -1.44,
            c2v: 0.046,
            c2w: -0.0032,
            c3th: -0.16,
            c3v: 0.044,
            c3w: -0.30,
        },
        sym_roots: [6.3126, 12.57, 18.85, 25.13, 31.42, 37.70, 43.98, 50.27],
    };
    println!("{:<40} {:>4} {:>12}", "kernel", "N", "ns per call");
    for entry in CATALOGUE {
        let n = entry.dim();
        let (mut m, mut c, mut k, mut h) = (
            vec![0.0; n * n],
            vec![0.0; n * n],
            vec![0.0; n * n],
            vec![0.0; n * n],
        );
        let calls = 20_000;
        let start = Instant::now();
        for i in 0..calls {
            inputs.aero.c2v = 0.046 + 1e-9 * i as f64;
            (entry.kernel)(black_box(&inputs), &mut m, &mut c, &mut k, &mut h);
            black_box(&m);
        }
        let ns = start.elapsed().as_secs_f64() * 1e9 / calls as f64;
        println!("{:<40} {:>4} {:>12.0}", entry.name, n, ns);
    }
}
