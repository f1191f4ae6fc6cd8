//! Fuzz target: `check_matrix` (see fuzz/src/checks.rs), in f32 and f64.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_matrix::<f64>(data);
    checks::check_matrix::<f32>(data);
});
