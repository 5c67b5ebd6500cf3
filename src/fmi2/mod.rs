//! Generic FMI 2.0 co-simulation layer: the C ABI, the state machine, the variable table, the
//! model description, FMU states, and the packager's building blocks.
//!
//! One cdylib (`libtandem.so`) serves every FMU: `resources/config.toml` of each FMU names its
//! model kind (`model = "GravityPD"`), which `fmi2Instantiate` looks up in the registry
//! [`crate::fmus::REGISTRY`]. A model implements [`Model`]; nothing in this module is specific
//! to any model. There is no global mutable state: every instance owns its logger, values,
//! model and saved states, so many instances (and several differently named copies of the
//! library) can live in one process.
//!
//! Modules: [`ffi`] (C types), [`exports`] (the `fmi2*` symbols), [`instance`] (safe Rust
//! behind them), [`state_machine`] (the call × state table), [`variables`] (declarations,
//! handles, the value store), [`units`], [`description`] (modelDescription.xml, GUID,
//! documentation), [`snapshot`] (FMU-state byte format), [`clock`] (sample clock for
//! controllers), [`model`] (the hooks), [`resources`] (resource URI and model loading),
//! [`logger`], [`package`] (writing .fmu files), [`probe`] (a model that exercises every
//! feature of the layer, used by its tests).

pub mod clock;
pub mod description;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod model;
pub mod package;
pub mod probe;
pub mod resources;
pub mod snapshot;
pub mod state_machine;
pub mod units;
pub mod variables;

pub use clock::SampledClock;
pub use logger::{Category, Logger};
pub use model::{BuildContext, DefaultExperiment, Experiment, Model, ModelEntry, ModelInfo, StepOutcome};
pub use snapshot::{StateReader, StateWriter};
pub use variables::{Changes, Causality, Initial, Values, Var, VarVec, Variability, VariableBuilder, VariableTable};

/// Status of an FMI call (fmi2Pending is never returned: no call is asynchronous).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Status {
    /// The C value (`fmi2Status`).
    pub fn to_c(self) -> ffi::fmi2Status {
        match self {
            Status::Ok => ffi::FMI2_OK,
            Status::Warning => ffi::FMI2_WARNING,
            Status::Discard => ffi::FMI2_DISCARD,
            Status::Error => ffi::FMI2_ERROR,
            Status::Fatal => ffi::FMI2_FATAL,
        }
    }
}
