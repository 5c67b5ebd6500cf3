//! cargo-fuzz target; the logic and its checks are in fuzz/logic/config_loader.rs (shared with the
//! regression test tests/reliability/fuzz_regressions.rs).
#![no_main]

#[path = "../logic/harness.rs"]
mod harness;
#[path = "../logic/config_loader.rs"]
mod config_loader;

libfuzzer_sys::fuzz_target!(|data: &[u8]| config_loader::run(data));
