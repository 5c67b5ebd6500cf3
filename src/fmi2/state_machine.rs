//! The FMI 2.0 co-simulation state machine as one table: which call is legal in which state
//! (FMI 2.0.4, section 4.2.4, "Co-Simulation" columns). Every export checks its call here first;
//! an illegal call returns fmi2Error and logs "fmi2Xxx: Illegal call sequence".
//!
//! Escalation: any call of an instance that returns fmi2Error moves that instance to `Error`
//! (only debugging reads, FMU-state restore, Reset and FreeInstance remain); fmi2Fatal moves it
//! to `Fatal`. The layer never returns fmi2Fatal (instances share nothing, so one instance's
//! failure cannot corrupt another). No call is asynchronous, so `StepInProgress` and
//! `StepCanceled` are never entered; they are in the table for completeness.

/// States of one instance ("start and end" is the absence of an instance).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum State {
    StartAndEnd = 0,
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 3,
    StepInProgress = 4,
    StepFailed = 5,
    StepCanceled = 6,
    Terminated = 7,
    Error = 8,
    Fatal = 9,
}

impl State {
    pub const ALL: [State; 10] = [
        State::StartAndEnd,
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    const fn bit(self) -> u16 {
        1 << self as u8
    }

    pub fn from_u8(b: u8) -> Option<State> {
        State::ALL.get(b as usize).copied()
    }

    pub fn name(self) -> &'static str {
        match self {
            State::StartAndEnd => "StartAndEnd",
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepInProgress => "StepInProgress",
            State::StepFailed => "StepFailed",
            State::StepCanceled => "StepCanceled",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }
}

/// Every function of the FMI 2.0 common and co-simulation interfaces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Call {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use State as S;

const fn mask(states: &[State]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    m
}

const EVERY_INSTANCE_STATE: u16 = mask(&[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
/// FreeInstance, Reset and the FMU-state functions.
const NOT_BUSY: u16 = mask(&[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
/// Getting values (in Error and after a failed step for debugging only).
const READABLE: u16 = mask(&[
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
    S::Error,
]);
const SETTABLE: u16 = mask(&[S::Instantiated, S::InitializationMode, S::StepComplete]);
const STATUS: u16 = mask(&[
    S::StepComplete,
    S::StepInProgress,
    S::StepFailed,
    S::StepCanceled,
    S::Terminated,
]);

/// (call, C name, states in which it is legal): the single source of truth.
pub const TABLE: [(Call, &str, u16); 34] = [
    (
        Call::GetTypesPlatform,
        "fmi2GetTypesPlatform",
        EVERY_INSTANCE_STATE | S::StartAndEnd.bit(),
    ),
    (
        Call::GetVersion,
        "fmi2GetVersion",
        EVERY_INSTANCE_STATE | S::StartAndEnd.bit(),
    ),
    (
        Call::SetDebugLogging,
        "fmi2SetDebugLogging",
        EVERY_INSTANCE_STATE,
    ),
    (Call::Instantiate, "fmi2Instantiate", S::StartAndEnd.bit()),
    (Call::FreeInstance, "fmi2FreeInstance", NOT_BUSY),
    (
        Call::SetupExperiment,
        "fmi2SetupExperiment",
        S::Instantiated.bit(),
    ),
    (
        Call::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        S::Instantiated.bit(),
    ),
    (
        Call::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        S::InitializationMode.bit(),
    ),
    (
        Call::Terminate,
        "fmi2Terminate",
        mask(&[S::StepComplete, S::StepFailed, S::StepCanceled]),
    ),
    (Call::Reset, "fmi2Reset", NOT_BUSY),
    (Call::GetReal, "fmi2GetReal", READABLE),
    (Call::GetInteger, "fmi2GetInteger", READABLE),
    (Call::GetBoolean, "fmi2GetBoolean", READABLE),
    (Call::GetString, "fmi2GetString", READABLE),
    (Call::SetReal, "fmi2SetReal", SETTABLE),
    (Call::SetInteger, "fmi2SetInteger", SETTABLE),
    (Call::SetBoolean, "fmi2SetBoolean", SETTABLE),
    (Call::SetString, "fmi2SetString", SETTABLE),
    (Call::GetFMUstate, "fmi2GetFMUstate", NOT_BUSY),
    (Call::SetFMUstate, "fmi2SetFMUstate", NOT_BUSY),
    (Call::FreeFMUstate, "fmi2FreeFMUstate", NOT_BUSY),
    (
        Call::SerializedFMUstateSize,
        "fmi2SerializedFMUstateSize",
        NOT_BUSY,
    ),
    (Call::SerializeFMUstate, "fmi2SerializeFMUstate", NOT_BUSY),
    (
        Call::DeSerializeFMUstate,
        "fmi2DeSerializeFMUstate",
        NOT_BUSY,
    ),
    (
        Call::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        READABLE,
    ),
    (
        Call::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        SETTABLE,
    ),
    (
        Call::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        mask(&[
            S::StepComplete,
            S::StepFailed,
            S::StepCanceled,
            S::Terminated,
            S::Error,
        ]),
    ),
    (Call::DoStep, "fmi2DoStep", S::StepComplete.bit()),
    (Call::CancelStep, "fmi2CancelStep", S::StepInProgress.bit()),
    (Call::GetStatus, "fmi2GetStatus", STATUS),
    (Call::GetRealStatus, "fmi2GetRealStatus", STATUS),
    (Call::GetIntegerStatus, "fmi2GetIntegerStatus", STATUS),
    (Call::GetBooleanStatus, "fmi2GetBooleanStatus", STATUS),
    (Call::GetStringStatus, "fmi2GetStringStatus", STATUS),
];

impl Call {
    /// The C function name.
    pub fn name(self) -> &'static str {
        TABLE[self as usize].1
    }

    /// Is this call legal in `state`?
    pub fn allowed_in(self, state: State) -> bool {
        TABLE[self as usize].2 & state.bit() != 0
    }

    /// Every call, in table order.
    pub fn all() -> impl Iterator<Item = Call> {
        TABLE.iter().map(|t| t.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_indexed_by_call() {
        for (i, (call, name, _)) in TABLE.iter().enumerate() {
            assert_eq!(*call as usize, i, "{name} out of order");
            assert!(name.starts_with("fmi2"));
        }
    }

    /// Hand-written key cells, independent of the masks above.
    #[test]
    fn key_cells() {
        assert!(Call::DoStep.allowed_in(S::StepComplete));
        assert!(!Call::DoStep.allowed_in(S::StepFailed));
        assert!(!Call::DoStep.allowed_in(S::InitializationMode));
        assert!(!Call::GetReal.allowed_in(S::Instantiated));
        assert!(Call::GetReal.allowed_in(S::Error));
        assert!(!Call::SetReal.allowed_in(S::Terminated));
        assert!(Call::SetFMUstate.allowed_in(S::Error));
        assert!(!Call::SetupExperiment.allowed_in(S::InitializationMode));
        assert!(!Call::Terminate.allowed_in(S::Instantiated));
        assert!(Call::Reset.allowed_in(S::Error));
        assert!(!Call::Reset.allowed_in(S::Fatal));
        assert!(!Call::CancelStep.allowed_in(S::StepComplete));
        assert!(!Call::GetStatus.allowed_in(S::Error));
        assert!(Call::GetStatus.allowed_in(S::StepFailed));
        for c in Call::all() {
            assert!(!c.allowed_in(S::Fatal), "{} legal in Fatal", c.name());
        }
    }
}
