//! Reliability and security of the FMUs (issue 7), through the C ABI of the built cdylib
//! (`target/<profile>/deps/libtandem.so`, loaded with libloading as an importer would):
//! non-finite and absurd inputs, invalid parameters, API misuse, hostile resources (in child
//! processes under an address-space limit, a timeout and strace), the fuzz targets' regression
//! inputs, parallel instances and a 1e6-step endurance run.
//!
//! Run: `cargo test --release --test reliability` (needs `cc`; `strace` is installed with
//! apt-get when missing and the test runs as root).

#[path = "../fmi2/common.rs"]
mod common;

// the fuzz targets' logic, run on their seeds and regression inputs by fuzz_regressions
#[path = "../../fuzz/logic/config_loader.rs"]
mod config_loader;
#[path = "../../fuzz/logic/fmi_calls.rs"]
mod fmi_calls;
#[path = "../../fuzz/logic/fmu_state.rs"]
mod fmu_state;
#[path = "../../fuzz/logic/harness.rs"]
mod harness;

mod bounded;
mod child;
mod endurance;
mod forged;
mod fuzz_regressions;
mod hostile;
mod misuse;
mod nonfinite;
mod params;
mod persistent;
mod ranges;
mod support;
