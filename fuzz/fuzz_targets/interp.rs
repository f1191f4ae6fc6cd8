//! Fuzz target: `check_interp` (see fuzz/src/checks.rs), in f32 and f64.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_interp::<f64>(data);
    checks::check_interp::<f32>(data);
});
