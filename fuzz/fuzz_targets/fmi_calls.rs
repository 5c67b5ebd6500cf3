//! cargo-fuzz target; the logic and its checks are in fuzz/logic/fmi_calls.rs (shared with the
//! regression test tests/reliability/fuzz_regressions.rs).
#![no_main]

#[path = "../logic/harness.rs"]
mod harness;
#[path = "../logic/fmi_calls.rs"]
mod fmi_calls;

libfuzzer_sys::fuzz_target!(|data: &[u8]| fmi_calls::run(data));
