//! Fuzz target: `gallop_verify::fuzzing::description` on arbitrary bytes (scripts/fuzz).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| gallop_verify::fuzzing::description(data));
