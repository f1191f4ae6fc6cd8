//! Fuzz target: the Euler sequence parser on arbitrary strings (see fuzz/src/checks.rs).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../src/checks.rs"]
mod checks;

fuzz_target!(|data: &[u8]| {
    checks::check_euler_parse(data);
});
