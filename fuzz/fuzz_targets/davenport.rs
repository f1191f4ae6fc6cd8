//! Fuzz target: `check_davenport` (see fuzz/src/checks.rs), in f32 and f64.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_davenport::<f64>(data);
    checks::check_davenport::<f32>(data);
});
