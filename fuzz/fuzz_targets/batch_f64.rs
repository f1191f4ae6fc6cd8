//! Fuzz target: `check_batch::<f64>` (see fuzz/src/checks.rs): every float64 batch
//! kernel against the scalar methods, on the portable and the SIMD backend.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_batch::<f64>(data);
});
