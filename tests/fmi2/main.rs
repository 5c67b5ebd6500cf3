//! Integration tests of the FMI 2.0 layer through the C ABI of the built cdylib
//! (`target/<profile>/libtandem.so`, loaded with libloading), plus the generated C header
//! against the official FMI headers.
//!
//! Run: `cargo test --release --test fmi2` (needs `cc`, `nm`, and a Python with fmpy for the
//! official headers: `$TANDEM_PYTHON`, `$VIRTUAL_ENV`, `<repo>/.venv` or `python3`).

mod common;
mod description;
mod fmu_state;
mod gravity_pd;
mod header;
mod instances;
mod logging;
mod multi_arm;
mod multi_point;
mod reset;
mod resources;
mod state_table;
mod stepping;
