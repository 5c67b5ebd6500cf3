//! One FMU instance in safe Rust: every FMI call as a method that takes checked slices and
//! returns a [`Status`]. The C shells in [`super::exports`] convert pointers, check the state
//! machine and catch panics; everything else happens here.

use std::collections::HashMap;
use std::ffi::CString;

use super::Status;
use super::checks::{self, Num, OutputGuard};
use super::ffi::fmi2CallbackFunctions;
use super::logger::{Logger, c_string};
use super::model::{Experiment, Model, ModelEntry, StepOutcome};
use super::resources::{
    Built, build_from_cache, build_from_dir, read_config, resource_dir_from_uri,
};
use super::snapshot::{self, StateReader, StateWriter};
use super::state_machine::{Call, State};
use super::variables::{
    Causality, Changes, Scalar, SetPhase, Values, VarType, Variable, VariableTable,
};

pub use super::checks::{COMM_POINT_ABS_TOL, COMM_POINT_REL_TOL};
/// Largest `nvr` accepted in one call (an absurd count is a caller bug, not a request).
pub const MAX_NVR: usize = 1 << 26;

/// A saved FMU state: the sealed bytes of [`snapshot`] (also what serialization hands out).
pub struct SavedState {
    pub bytes: Vec<u8>,
}

/// Arguments of `fmi2Instantiate`, already converted from C.
pub struct InstantiateArgs<'a> {
    pub instance_name: Option<&'a str>,
    pub fmu_type: i32,
    pub guid: Option<&'a str>,
    pub resource_location: Option<&'a [u8]>,
    pub callbacks: fmi2CallbackFunctions,
    pub logging_on: bool,
}

/// One instance.
pub struct Instance {
    pub(crate) log: Logger,
    pub(crate) state: State,
    config_text: String,
    registry: &'static [ModelEntry],
    built: Built,
    /// SHA-256 of the GUID: ties saved states to this FMU type and configuration
    identity: [u8; 32],
    values: Values,
    experiment: Experiment,
    /// current communication point, s
    time: f64,
    last_successful_time: f64,
    /// a value was set since calculated initial values were last computed
    initial_dirty: bool,
    /// what get/set need of each variable, by value reference (packed for the per-step calls)
    access: Vec<Access>,
    /// the Real outputs, checked finite after every call that computes them (restored if not)
    outputs: OutputGuard,
    /// strings handed out by the last fmi2GetString (valid until the next one)
    string_out: Vec<CString>,
    /// live FMU states, by address
    states: HashMap<usize, Box<SavedState>>,
    /// scratch for tunable changes
    changes: Changes,
}

/// One variable as the get/set loops read it: a few bytes instead of the whole [`Variable`]
/// (the table's GUID pins it, so it survives fmi2Reset).
#[derive(Clone, Copy, Debug)]
struct Access {
    /// index in the store of its type
    index: u32,
    ty: VarType,
    /// bit p set: in phase p the variable may be set with no value check (inputs; a parameter's
    /// bounds are checked on the full path)
    plain_set: u8,
    /// not an input: setting it during stepping is a tunable change
    tunable: bool,
}

impl Access {
    fn of(v: &Variable) -> Access {
        let phases = [
            SetPhase::Instantiated,
            SetPhase::Initialization,
            SetPhase::Stepping,
        ];
        let plain = v.causality != Causality::Parameter;
        Access {
            index: v.index,
            ty: v.ty,
            plain_set: phases
                .iter()
                .filter(|&&p| plain && v.settable_in(p))
                .fold(0, |bits, &p| bits | phase_bit(p)),
            tunable: v.causality != Causality::Input,
        }
    }
}

fn phase_bit(p: SetPhase) -> u8 {
    1 << p as u8
}

fn model(built: &mut Built) -> &mut dyn Model {
    built.model.as_mut()
}

impl Instance {
    /// fmi2Instantiate. On failure the reason has been logged and `None` is returned.
    pub fn instantiate(
        args: InstantiateArgs<'_>,
        registry: &'static [ModelEntry],
    ) -> Option<Instance> {
        let name = args.instance_name.unwrap_or("");
        let log = Logger::from_callback(
            args.callbacks.logger,
            args.callbacks.componentEnvironment,
            name,
            args.logging_on,
        );
        let fail = |m: String| {
            log.error(format_args!("fmi2Instantiate: {m}"));
        };
        if args.instance_name.is_none_or(str::is_empty) {
            fail("instanceName is NULL or empty".into());
            return None;
        }
        if args.fmu_type != super::ffi::FMI2_CO_SIMULATION {
            fail(format!(
                "fmuType = {} but this FMU supports co-simulation only (fmi2CoSimulation = 1)",
                args.fmu_type
            ));
            return None;
        }
        let Some(guid) = args.guid else {
            fail("fmuGUID is NULL".into());
            return None;
        };
        let built = match resource_dir_from_uri(args.resource_location).and_then(|dir| {
            let text = read_config(&dir)?;
            let built = build_from_dir(&text, &dir, registry)
                .map_err(|e| format!("{}: {e}", dir.join("config.toml").display()))?;
            Ok((text, built))
        }) {
            Ok(b) => b,
            Err(e) => {
                fail(e);
                return None;
            }
        };
        let (config_text, built) = built;
        if built.guid != guid {
            fail(format!(
                "fmuGUID '{guid}' does not match '{}', the GUID of this binary with these resources: the modelDescription.xml, the binary and resources/config.toml come from different builds",
                built.guid
            ));
            return None;
        }
        let inst = Instance::from_built(log, config_text, built, registry);
        inst.log.event(format_args!(
            "fmi2Instantiate: model {} ({} variables), resources loaded",
            inst.built.header.model,
            inst.built.table.variables.len()
        ));
        Some(inst)
    }

    fn from_built(
        log: Logger,
        config_text: String,
        built: Built,
        registry: &'static [ModelEntry],
    ) -> Instance {
        let identity = snapshot::sha256(built.guid.as_bytes());
        let values = built.table.start_values.clone();
        let outputs = OutputGuard::new(&built.table);
        let access = built.table.variables.iter().map(Access::of).collect();
        let n_tunables = built
            .table
            .variables
            .iter()
            .filter(|v| v.settable_in(SetPhase::Stepping))
            .count();
        Instance {
            log,
            state: State::Instantiated,
            config_text,
            registry,
            built,
            identity,
            values,
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            initial_dirty: true,
            access,
            outputs,
            string_out: Vec::new(),
            states: HashMap::new(),
            changes: Changes {
                vrs: Vec::with_capacity(n_tunables),
            },
        }
    }

    /// The variable table (for tests and tools).
    pub fn table(&self) -> &VariableTable {
        &self.built.table
    }

    pub fn guid(&self) -> &str {
        &self.built.guid
    }

    /// Logs an error for `call` and returns `Status::Error`.
    pub(crate) fn error(&self, call: Call, message: std::fmt::Arguments<'_>) -> Status {
        self.log.error(format_args!("{}: {message}", call.name()));
        Status::Error
    }

    // ---------------------------------------------------------------- logging

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        let unknown = self.log.set_categories(on, categories);
        if unknown.is_empty() {
            Status::Ok
        } else {
            self.log.warning(format_args!("fmi2SetDebugLogging: unknown log categories {:?} ignored (this FMU has logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll)", unknown));
            Status::Warning
        }
    }

    // ---------------------------------------------------------------- life cycle

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        if let Err(e) = checks::experiment(tolerance, start, stop) {
            return self.error(Call::SetupExperiment, format_args!("{e}"));
        }
        self.experiment = Experiment {
            start_time: start,
            stop_time: stop,
            tolerance,
        };
        self.time = start;
        self.last_successful_time = start;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        self.state = State::InitializationMode;
        self.time = self.experiment.start_time;
        self.initial_dirty = true;
        let experiment = self.experiment;
        model(&mut self.built).experiment_set(&experiment);
        Status::Ok
    }

    fn update_initial_values(&mut self, call: Call) -> Status {
        if self.initial_dirty && matches!(self.state, State::InitializationMode) {
            self.outputs.save(&self.values.real);
            if let Err(e) = model(&mut self.built).calculate_initial_values(&mut self.values) {
                return self.error(call, format_args!("{e}"));
            }
            if let Some(bad) = self.outputs_not_finite() {
                return self.error(call, format_args!("the initial values give {bad}"));
            }
            self.initial_dirty = false;
        }
        Status::Ok
    }

    /// After a call that computed outputs: `None` if all are finite, else puts the previous
    /// outputs back and names the first non-finite one (with a hint for the log line).
    fn outputs_not_finite(&mut self) -> Option<String> {
        let bad = self
            .outputs
            .non_finite(&self.built.table, &self.values.real)?;
        self.outputs.restore(&mut self.values.real);
        Some(format!(
            "{bad}; refusing to deliver it (the outputs keep their previous values)"
        ))
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let call = Call::ExitInitializationMode;
        if self.update_initial_values(call) == Status::Error {
            return Status::Error;
        }
        let experiment = self.experiment;
        self.outputs.save(&self.values.real);
        if let Err(e) =
            self.built
                .model
                .exit_initialization(&mut self.values, &experiment, &self.log)
        {
            return self.error(call, format_args!("{e}"));
        }
        if let Some(bad) = self.outputs_not_finite() {
            return self.error(call, format_args!("initialization gives {bad}"));
        }
        self.time = experiment.start_time;
        self.last_successful_time = experiment.start_time;
        self.state = State::StepComplete;
        self.log.event(format_args!(
            "fmi2ExitInitializationMode: initialized at t = {} s",
            experiment.start_time
        ));
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        self.state = State::Terminated;
        Status::Ok
    }

    /// fmi2Reset: rebuilds the model from the configuration and the resource files read at
    /// instantiation (no disk access), so a rerun is bit-identical to a fresh instance. Log
    /// settings and saved FMU states survive.
    pub fn reset(&mut self) -> Status {
        let call = Call::Reset;
        let files = self.built.files.clone();
        let rebuilt = match build_from_cache(&self.config_text, files, self.registry) {
            Ok(b) => b,
            Err(e) => return self.error(call, format_args!("rebuilding the model failed: {e}")),
        };
        if rebuilt.guid != self.built.guid {
            return self.error(
                call,
                format_args!(
                    "the rebuilt model has another description (GUID {} instead of {})",
                    rebuilt.guid, self.built.guid
                ),
            );
        }
        self.values = rebuilt.table.start_values.clone();
        self.built = rebuilt;
        self.experiment = Experiment::default();
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.initial_dirty = true;
        self.string_out.clear();
        self.state = State::Instantiated;
        self.log.event(format_args!(
            "fmi2Reset: instance reset to its state after instantiation"
        ));
        Status::Ok
    }

    // ---------------------------------------------------------------- get / set

    fn lookup(&self, call: Call, vr: u32, ty: VarType) -> Result<&Variable, Status> {
        match self.built.table.by_vr(vr) {
            None => Err(self.error(
                call,
                format_args!(
                    "unknown value reference {vr} (this FMU has {} variables)",
                    self.built.table.variables.len()
                ),
            )),
            Some(v) if v.ty != ty => Err(self.error(
                call,
                format_args!(
                    "value reference {vr} is the {} variable '{}', not a {} variable",
                    v.ty.name(),
                    v.name,
                    ty.name()
                ),
            )),
            Some(v) => Ok(v),
        }
    }

    /// fmi2GetReal/Integer/Boolean: copies values (converted by `conv`) into `out`.
    pub fn get<T: Scalar, C>(
        &mut self,
        call: Call,
        vrs: &[u32],
        out: &mut [C],
        conv: impl Fn(&T) -> C,
    ) -> Status {
        if self.update_initial_values(call) == Status::Error {
            return Status::Error;
        }
        let store = T::store(&self.values).as_slice();
        for (i, &vr) in vrs.iter().enumerate() {
            let index = match self.access.get(vr as usize) {
                Some(a) if a.ty == T::TYPE => a.index as usize,
                _ => match self.lookup(call, vr, T::TYPE) {
                    Ok(v) => v.index as usize,
                    Err(s) => return s,
                },
            };
            out[i] = conv(&store[index]);
        }
        Status::Ok
    }

    /// fmi2GetString: the returned pointers stay valid until the next fmi2GetString call.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const std::ffi::c_char]) -> Status {
        let call = Call::GetString;
        if self.update_initial_values(call) == Status::Error {
            return Status::Error;
        }
        let mut strings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.lookup(call, vr, VarType::String) {
                Ok(v) => strings.push(c_string(&self.values.string[v.index as usize])),
                Err(s) => return s,
            }
        }
        self.string_out = strings;
        for (o, s) in out.iter_mut().zip(&self.string_out) {
            *o = s.as_ptr();
        }
        Status::Ok
    }

    fn phase(&self) -> SetPhase {
        match self.state {
            State::Instantiated => SetPhase::Instantiated,
            State::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::Stepping,
        }
    }

    /// Checks one value against the variable's rules.
    fn check_set<T: Scalar>(&self, call: Call, v: &Variable, x: &T) -> Result<(), Status> {
        let phase = self.phase();
        if !v.settable_in(phase) {
            let why = match phase {
                SetPhase::Stepping => {
                    "after initialization only inputs and tunable parameters can be set"
                }
                SetPhase::Initialization => {
                    "in initialization mode only inputs and variables with initial=\"exact\" can be set"
                }
                SetPhase::Instantiated => {
                    "before initialization only inputs and variables with initial=\"exact\" or \"approx\" can be set"
                }
            };
            return Err(self.error(
                call,
                format_args!(
                    "cannot set '{}' (causality={}, variability={}) in state {}: {why}",
                    v.name,
                    v.causality.name(),
                    v.variability.name(),
                    self.state.name()
                ),
            ));
        }
        if matches!(v.causality, Causality::Parameter) {
            if let Some(f) = x.as_f64() {
                if f.is_nan() {
                    return Err(
                        self.error(call, format_args!("parameter '{}' = NaN rejected", v.name))
                    );
                }
                if let Some(lo) = v.min.filter(|&lo| f < lo) {
                    return Err(self.error(
                        call,
                        format_args!(
                            "parameter '{}' = {} is below its minimum {}",
                            v.name,
                            Num(f),
                            Num(lo)
                        ),
                    ));
                }
                if let Some(hi) = v.max.filter(|&hi| f > hi) {
                    return Err(self.error(
                        call,
                        format_args!(
                            "parameter '{}' = {} is above its maximum {}",
                            v.name,
                            Num(f),
                            Num(hi)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// fmi2SetReal/Integer/Boolean/String. All-or-nothing: every value is checked before any is
    /// stored; tunable changes during stepping are offered to the model and rolled back if it
    /// rejects them.
    pub fn set<T: Scalar>(
        &mut self,
        call: Call,
        vrs: &[u32],
        value: impl Fn(usize) -> T,
    ) -> Status {
        let mut any_tunable = false;
        let plain = phase_bit(self.phase());
        for (i, &vr) in vrs.iter().enumerate() {
            if let Some(a) = self.access.get(vr as usize) {
                if a.ty == T::TYPE && a.plain_set & plain != 0 {
                    any_tunable |= a.tunable;
                    continue;
                }
            }
            let v = match self.lookup(call, vr, T::TYPE) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = self.check_set(call, v, &value(i)) {
                return s;
            }
            any_tunable |= v.causality != Causality::Input;
        }
        let stepping = self.phase() == SetPhase::Stepping;
        if stepping && any_tunable {
            // keep the whole store to roll back (the model may also update calculated values)
            let old = self.values.clone();
            self.changes.vrs.clear();
            for (i, &vr) in vrs.iter().enumerate() {
                let v = &self.built.table.variables[vr as usize];
                T::store_mut(&mut self.values)[v.index as usize] = value(i);
                if v.causality != Causality::Input {
                    self.changes.vrs.push(vr);
                }
            }
            if let Err(e) = self
                .built
                .model
                .tunables_changed(&mut self.values, &self.changes)
            {
                self.values = old;
                return self.error(
                    call,
                    format_args!("{e}; the values accepted before stay in force"),
                );
            }
            let names: Vec<&str> = self
                .changes
                .vrs
                .iter()
                .map(|&vr| self.built.table.variables[vr as usize].name.as_str())
                .collect();
            self.log.event(format_args!(
                "{}: tunable parameters changed at t = {} s: {}",
                call.name(),
                self.time,
                names.join(", ")
            ));
        } else {
            // plain slices: through the Vecs every store would reload their pointers
            let (store, access) = (
                T::store_mut(&mut self.values).as_mut_slice(),
                self.access.as_slice(),
            );
            for (&vr, i) in vrs.iter().zip(0..) {
                store[access[vr as usize].index as usize] = value(i);
            }
            if !stepping {
                self.initial_dirty = true;
            }
        }
        Status::Ok
    }

    // ---------------------------------------------------------------- stepping

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        let call = Call::DoStep;
        if !(h.is_finite() && h > 0.0) {
            return self.error(
                call,
                format_args!("communicationStepSize = {h} s must be positive and finite"),
            );
        }
        if !t.is_finite() {
            return self.error(
                call,
                format_args!("currentCommunicationPoint = {t} is not finite"),
            );
        }
        let tol = COMM_POINT_REL_TOL * h + COMM_POINT_ABS_TOL * self.time.abs().max(1.0);
        if (t - self.time).abs() > tol {
            return self.error(
                call,
                format_args!(
                    "currentCommunicationPoint = {t} s but the FMU is at t = {} s (difference {:e} s exceeds the tolerance {:e} s); steps must follow each other (restore an FMU state to go back)",
                    self.time,
                    t - self.time,
                    tol
                ),
            );
        }
        if let Some(stop) = self.experiment.stop_time {
            if t + h > stop + tol {
                return self.error(
                    call,
                    format_args!("step to t = {} s goes beyond stopTime = {stop} s", t + h),
                );
            }
        }
        self.outputs.save(&self.values.real);
        let outcome = self.built.model.do_step(&mut self.values, t, h, &self.log);
        let status = match outcome {
            StepOutcome::Ok => Status::Ok,
            StepOutcome::Warning(m) => {
                self.log
                    .warning(format_args!("fmi2DoStep at t = {t} s: {m}"));
                Status::Warning
            }
            StepOutcome::Discard(m) => {
                // a failed step delivers no non-finite output either
                let _ = self.outputs_not_finite();
                self.log
                    .discard(format_args!("fmi2DoStep at t = {t} s: step discarded: {m}"));
                // the FMU stays at its time (t is within the tolerance of it)
                self.last_successful_time = self.time;
                self.state = State::StepFailed;
                return Status::Discard;
            }
            StepOutcome::Error(m) => {
                let _ = self.outputs_not_finite();
                return self.error(call, format_args!("at t = {t} s: {m}"));
            }
        };
        if let Some(bad) = self.outputs_not_finite() {
            return self.error(call, format_args!("at t = {t} s the model produced {bad}"));
        }
        self.time = t + h;
        self.last_successful_time = self.time;
        status
    }

    /// fmi2GetStatus family. `kind` is the raw fmi2StatusKind.
    pub fn status_kind(&self, call: Call, kind: i32) -> Result<StatusAnswer, Status> {
        use super::ffi::*;
        match kind {
            FMI2_DO_STEP_STATUS
            | FMI2_PENDING_STATUS
            | FMI2_LAST_SUCCESSFUL_TIME
            | FMI2_TERMINATED => {}
            k => return Err(self.error(call, format_args!("unknown fmi2StatusKind {k}"))),
        }
        Ok(match (call, kind) {
            (Call::GetRealStatus, FMI2_LAST_SUCCESSFUL_TIME) => {
                StatusAnswer::Real(self.last_successful_time)
            }
            (Call::GetBooleanStatus, FMI2_TERMINATED) => StatusAnswer::Boolean(false),
            _ => StatusAnswer::NotAvailable,
        })
    }

    // ---------------------------------------------------------------- FMU state

    fn encode_state(&self) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.u8(self.state as u8);
        w.f64(self.time);
        w.f64(self.last_successful_time);
        w.f64(self.experiment.start_time);
        w.bool(self.experiment.stop_time.is_some());
        w.f64(self.experiment.stop_time.unwrap_or(0.0));
        w.bool(self.experiment.tolerance.is_some());
        w.f64(self.experiment.tolerance.unwrap_or(0.0));
        w.bool(self.initial_dirty);
        let v = &self.values;
        w.f64s(&v.real);
        w.u64(v.integer.len() as u64);
        v.integer.iter().for_each(|&x| w.i32(x));
        w.u64(v.boolean.len() as u64);
        v.boolean.iter().for_each(|&x| w.bool(x));
        w.u64(v.string.len() as u64);
        v.string.iter().for_each(|s| w.str(s));
        let mut m = StateWriter::new();
        self.built.model.save_state(&mut m);
        w.bytes(&m.into_bytes());
        snapshot::seal(&self.identity, &w.into_bytes())
    }

    /// Checks a sealed state completely (framing, checksum, every field against the table)
    /// without changing the instance.
    fn decode_state<'b>(&self, bytes: &'b [u8]) -> Result<DecodedState<'b>, String> {
        let payload = snapshot::open(&self.identity, bytes)?;
        let mut r = StateReader::new(payload);
        let state = State::from_u8(r.u8()?).ok_or("FMU state corrupted: unknown machine state")?;
        if matches!(
            state,
            State::StartAndEnd | State::StepInProgress | State::Fatal
        ) {
            return Err(format!(
                "FMU state corrupted: machine state {} cannot be restored",
                state.name()
            ));
        }
        let time = r.f64()?;
        let last_successful_time = r.f64()?;
        let start_time = r.f64()?;
        let stop = (r.bool()?, r.f64()?);
        let tol = (r.bool()?, r.f64()?);
        let initial_dirty = r.bool()?;
        let t = &self.built.table.start_values;
        let mut values = Values {
            real: vec![0.0; t.real.len()],
            ..Values::default()
        };
        r.f64s_into(&mut values.real)?;
        let expect = |n: usize, want: usize, what: &str| -> Result<(), String> {
            if n != want {
                Err(format!(
                    "FMU state does not fit: {n} {what} values stored, {want} expected"
                ))
            } else {
                Ok(())
            }
        };
        let n = r.len_prefix(4)?;
        expect(n, t.integer.len(), "Integer")?;
        values.integer = (0..n).map(|_| r.i32()).collect::<Result<_, _>>()?;
        let n = r.len_prefix(1)?;
        expect(n, t.boolean.len(), "Boolean")?;
        values.boolean = (0..n).map(|_| r.bool()).collect::<Result<_, _>>()?;
        let n = r.len_prefix(8)?;
        expect(n, t.string.len(), "String")?;
        values.string = (0..n).map(|_| r.string()).collect::<Result<_, _>>()?;
        let model = r.bytes()?;
        r.finish()?;
        let experiment = Experiment {
            start_time,
            stop_time: stop.0.then_some(stop.1),
            tolerance: tol.0.then_some(tol.1),
        };
        // the meaning, checked as the calls that built the state check it: a state (from a file,
        // or forged with a valid checksum) must not smuggle in what they would refuse (found by
        // fuzzing: a negative torque limit made a clamp panic in the next step)
        let refused = |e: String| format!("the saved state is refused: {e}");
        checks::restored_times(time, last_successful_time, &experiment).map_err(refused)?;
        checks::parameters_within_bounds(&self.built.table, &values).map_err(refused)?;
        if let Some(bad) = self.outputs.non_finite(&self.built.table, &values.real) {
            return Err(refused(format!("it holds {bad}")));
        }
        Ok(DecodedState {
            state,
            time,
            last_successful_time,
            experiment,
            initial_dirty,
            values,
            model,
        })
    }

    /// fmi2GetFMUstate: `existing` = the state to overwrite (must be one of ours) or null.
    pub fn get_fmu_state(&mut self, existing: usize) -> Result<usize, Status> {
        let bytes = self.encode_state();
        if existing != 0 {
            match self.states.get_mut(&existing) {
                Some(s) => {
                    s.bytes = bytes;
                    return Ok(existing);
                }
                None => {
                    return Err(self.error(
                        Call::GetFMUstate,
                        format_args!(
                            "*FMUstate = {existing:#x} is not an FMU state of this instance (pass NULL for a new one)"
                        ),
                    ));
                }
            }
        }
        Ok(self.insert_state(bytes))
    }

    fn insert_state(&mut self, bytes: Vec<u8>) -> usize {
        let b = Box::new(SavedState { bytes });
        let addr = &*b as *const SavedState as usize;
        self.states.insert(addr, b);
        addr
    }

    fn saved(&self, call: Call, addr: usize) -> Result<&SavedState, Status> {
        match self.states.get(&addr) {
            Some(s) => Ok(s),
            None if addr == 0 => Err(self.error(call, format_args!("FMUstate is NULL"))),
            None => Err(self.error(call, format_args!("FMUstate {addr:#x} is not a live FMU state of this instance (freed already, or from another instance)"))),
        }
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&mut self, addr: usize) -> Status {
        let call = Call::SetFMUstate;
        let bytes = match self.saved(call, addr) {
            Ok(s) => s.bytes.clone(),
            Err(st) => return st,
        };
        self.restore(call, &bytes)
    }

    fn restore(&mut self, call: Call, bytes: &[u8]) -> Status {
        let d = match self.decode_state(bytes) {
            Ok(d) => d,
            Err(e) => return self.error(call, format_args!("{e}")),
        };
        // the model checks its own part; on a refusal it gets its current state back, as it
        // may have taken part of the refused one
        let mut current = StateWriter::new();
        self.built.model.save_state(&mut current);
        let mut r = StateReader::new(d.model);
        let loaded = self
            .built
            .model
            .load_state(&d.values, &mut r)
            .and_then(|_| r.finish());
        if let Err(e) = loaded {
            let current = current.into_bytes();
            if let Err(back) = self
                .built
                .model
                .load_state(&self.values, &mut StateReader::new(&current))
            {
                self.state = State::Fatal;
                return self.error(call, format_args!("the model rejected the saved state ({e}) and could not take its own state back: {back}"));
            }
            return self.error(
                call,
                format_args!("the model rejected the saved state: {e}"),
            );
        }
        self.values = d.values;
        self.state = d.state;
        self.time = d.time;
        self.last_successful_time = d.last_successful_time;
        self.experiment = d.experiment;
        self.initial_dirty = d.initial_dirty;
        self.log.event(format_args!(
            "{}: restored the state at t = {} s ({})",
            call.name(),
            d.time,
            d.state.name()
        ));
        Status::Ok
    }

    /// fmi2FreeFMUstate: `addr` 0 is ignored; an unknown address is an error (double free).
    pub fn free_fmu_state(&mut self, addr: usize) -> Status {
        if addr == 0 {
            return Status::Ok;
        }
        match self.states.remove(&addr) {
            Some(_) => Status::Ok,
            None => self.error(
                Call::FreeFMUstate,
                format_args!(
                    "FMUstate {addr:#x} is not a live FMU state of this instance (freed twice?)"
                ),
            ),
        }
    }

    pub fn serialized_size(&self, addr: usize) -> Result<usize, Status> {
        self.saved(Call::SerializedFMUstateSize, addr)
            .map(|s| s.bytes.len())
    }

    pub fn serialize(&self, addr: usize, out: &mut [u8]) -> Status {
        let call = Call::SerializeFMUstate;
        let s = match self.saved(call, addr) {
            Ok(s) => s,
            Err(st) => return st,
        };
        if out.len() != s.bytes.len() {
            return self.error(
                call,
                format_args!(
                    "size = {} but the state needs {} bytes (ask fmi2SerializedFMUstateSize)",
                    out.len(),
                    s.bytes.len()
                ),
            );
        }
        out.copy_from_slice(&s.bytes);
        Status::Ok
    }

    /// fmi2DeSerializeFMUstate: validates the buffer completely before creating a state.
    pub fn deserialize(&mut self, bytes: &[u8], existing: usize) -> Result<usize, Status> {
        let call = Call::DeSerializeFMUstate;
        if let Err(e) = self.decode_state(bytes) {
            return Err(self.error(call, format_args!("{e}")));
        }
        if let Some(s) = self.states.get_mut(&existing) {
            s.bytes = bytes.to_vec();
            return Ok(existing);
        }
        Ok(self.insert_state(bytes.to_vec()))
    }

    /// Number of live FMU states (tests).
    pub fn live_states(&self) -> usize {
        self.states.len()
    }
}

/// What a status query returns.
pub enum StatusAnswer {
    Real(f64),
    Boolean(bool),
    /// fmi2Discard: the information does not exist (no asynchronous step)
    NotAvailable,
}

struct DecodedState<'b> {
    state: State,
    time: f64,
    last_successful_time: f64,
    experiment: Experiment,
    initial_dirty: bool,
    values: Values,
    model: &'b [u8],
}
