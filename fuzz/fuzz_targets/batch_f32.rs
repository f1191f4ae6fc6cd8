//! Fuzz target: `check_batch::<f32>` (see fuzz/src/checks.rs): every float32 batch
//! kernel against the scalar methods, on the portable and the SIMD backend.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_batch::<f32>(data);
});
