//! Fuzz target: `check_batch_f32` (see fuzz/src/checks.rs): the float32 batch kernels,
//! AVX2 path against the portable one.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_batch_f32(data);
});
