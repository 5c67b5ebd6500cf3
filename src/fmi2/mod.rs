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
//!
//! # Adding a model
//!
//! 1. Write `src/fmus/my_model.rs` with a struct that keeps its variable handles and its
//!    preallocated workspace, and implement [`Model`] for it:
//!
//! ```ignore
//! use crate::fmi2::{BuildContext, Experiment, Logger, Model, ModelInfo, SampledClock, StateReader,
//!                   StateWriter, StepOutcome, Values, Var, VarVec, VariableBuilder};
//!
//! #[derive(serde::Deserialize)]
//! #[serde(deny_unknown_fields)]
//! struct Config { urdf: String, arms: usize }
//!
//! pub struct MyModel { q: VarVec<f64>, tau: VarVec<f64>, k: VarVec<f64>, ts: Var<f64>,
//!                      clock: SampledClock, q_now: Vec<f64> }
//!
//! impl Model for MyModel {
//!     fn build(ctx: &BuildContext<'_>, vars: &mut VariableBuilder) -> Result<Self, String> {
//!         let cfg: Config = ctx.config()?;                       // config.toml minus `model`/`identifier`
//!         let robot = crate::dynamics::parse_urdf(&ctx.read_text(&cfg.urdf)?).map_err(|e| e.to_string())?;
//!         let n = robot.nv;
//!         let q = vars.real_vec("arm1.q", n).input().start(0.0).unit("rad")
//!             .description("measured joint angle").add()?;      // arm1.q[1] .. arm1.q[n]
//!         let tau = vars.real_vec("arm1.tau", n).output().discrete()
//!             .initial(crate::fmi2::Initial::Exact).start(0.0).unit("N.m")
//!             .description("joint torque").add()?;
//!         let k = vars.real_vec("K", n).parameter().tunable().start(100.0).min(0.0)
//!             .unit("N.m/rad").description("joint stiffness").add()?;
//!         let ts = vars.real("Ts").parameter().start(1e-3).min(1e-6).unit("s")
//!             .description("control period").add()?;
//!         Ok(MyModel { q, tau, k, ts, clock: SampledClock::new(0.0, 1e-3)?, q_now: vec![0.0; n] })
//!     }
//!     fn info(&self) -> ModelInfo { ModelInfo { description: "...".into(), can_handle_variable_step: true, ..Default::default() } }
//!     fn exit_initialization(&mut self, v: &mut Values, e: &Experiment, _log: &Logger) -> Result<(), String> {
//!         self.clock = SampledClock::new(e.start_time, v.get(self.ts)).map_err(|m| format!("parameter 'Ts': {m}"))?;
//!         Ok(())
//!     }
//!     fn do_step(&mut self, v: &mut Values, t: f64, h: f64, _log: &Logger) -> StepOutcome {
//!         self.q_now.copy_from_slice(v.slice(self.q));            // read inputs into the workspace
//!         let ticks = match self.clock.due(t, h) { Ok(k) => k, Err(m) => return StepOutcome::Error(m) };
//!         for _tick in ticks { /* control law at t0 + k·Ts */ }
//!         for (i, tau) in v.slice_mut(self.tau).iter_mut().enumerate() { *tau = -self.q_now[i]; }
//!         StepOutcome::Ok
//!     }
//!     fn save_state(&self, w: &mut StateWriter) { self.clock.save(w); }
//!     fn load_state(&mut self, _v: &Values, r: &mut StateReader<'_>) -> Result<(), String> { self.clock.load(r) }
//! }
//! ```
//! 2. Register it in [`crate::fmus::REGISTRY`]: `ModelEntry::of::<my_model::MyModel>("MyModel")`.
//! 3. Add `configs/MyModel.toml` with `model = "MyModel"` and the model's keys; resource paths
//!    in it are relative to the FMU's `resources/` folder (the packager resolves them against the
//!    repository root and copies every file the model reads through `ctx.read_text`).
//! 4. `cargo run --release --bin fmu-package -- --all --out build/fmus` writes the FMU and
//!    `modelDescription/MyModel.xml`; the Python tests validate every configured FMU.

pub mod checks;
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
pub use model::{
    BuildContext, DefaultExperiment, Experiment, Model, ModelEntry, ModelInfo, StepOutcome,
};
pub use snapshot::{StateReader, StateWriter};
pub use variables::{
    Causality, Changes, Initial, Values, Var, VarVec, Variability, VariableBuilder, VariableTable,
};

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
