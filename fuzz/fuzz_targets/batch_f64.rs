//! Fuzz target: `check_batch_f64` (see fuzz/src/checks.rs): the float64 compose kernel,
//! AVX2 path against the core's compensated product, bit for bit.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_batch_f64(data);
});
