//! cargo-fuzz target; the logic and its checks are in fuzz/logic/fmu_state.rs (shared with the
//! regression test tests/reliability/fuzz_regressions.rs).
#![no_main]

#[path = "../logic/harness.rs"]
mod harness;
#[path = "../logic/fmu_state.rs"]
mod fmu_state;

libfuzzer_sys::fuzz_target!(|data: &[u8]| fmu_state::run(data));
