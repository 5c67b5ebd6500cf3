//! Every exported function in every reachable state, through the C ABI.
//!
//! Each cell gets a fresh probe instance driven into the state, then the function is called with
//! arguments that are valid, so the state is the only reason a call can fail. The status is
//! checked against (a) the library's state table plus the function's normal result and (b) a list
//! of key cells written by hand from the FMI 2.0 standard, independent of the table. Illegal
//! calls must log "<name>: Illegal call sequence". StepInProgress, StepCanceled and Fatal cannot
//! be reached (no asynchronous steps; the layer never returns fmi2Fatal).

use std::ffi::c_char;

use tandem::fmi2::ffi::*;
use tandem::fmi2::state_machine::{Call, State};

use crate::common::*;

const REACHABLE: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
];

struct Cell<'a> {
    fmu: Fmu<'a>,
    /// a state saved in Instantiated, and its serialization
    saved: fmi2FMUstate,
    bytes: Vec<u8>,
    res: &'a Resources,
}

fn drive<'a>(res: &'a Resources, target: State) -> Cell<'a> {
    let fmu = Fmu::new(api(), res);
    let saved = fmu.get_state();
    let bytes = fmu.serialize(saved);
    if target != State::Instantiated {
        assert_eq!(fmu.setup(0.0, None), OK);
        assert_eq!(fmu.enter(), OK);
    }
    if target == State::StepFailed {
        assert_eq!(
            fmu.set_ints(&[res.vr("mode")], &[tandem::fmi2::probe::MODE_DISCARD]),
            OK
        );
    }
    if matches!(
        target,
        State::StepComplete | State::StepFailed | State::Terminated | State::Error
    ) {
        assert_eq!(fmu.exit(), OK);
    }
    match target {
        State::StepFailed => assert_eq!(fmu.step(0.0, 1e-3), DISCARD),
        State::Terminated => assert_eq!(fmu.terminate(), OK),
        State::Error => assert_eq!(fmu.step(5.0, 1e-3), ERROR, "wrong communication point"),
        _ => {}
    }
    fmu.clear_lines();
    Cell {
        fmu,
        saved,
        bytes,
        res,
    }
}

/// Calls `call` with valid arguments; returns the status (FreeInstance: the status of a GetReal
/// on the freed handle).
fn invoke(cell: &mut Cell<'_>, call: Call) -> i32 {
    let f = &cell.fmu;
    let a = f.api;
    let c = f.c;
    let res = cell.res;
    let y1 = [res.vr("y[1]")];
    let u1 = [res.vr("u[1]")];
    unsafe {
        match call {
            Call::GetTypesPlatform | Call::GetVersion | Call::Instantiate => {
                unreachable!("instance-less")
            }
            Call::SetDebugLogging => (a.set_debug_logging)(c, 1, 0, std::ptr::null()),
            Call::FreeInstance => {
                cell.fmu.free();
                let mut v = 0.0;
                (a.get_real)(c, y1.as_ptr(), 1, &mut v)
            }
            Call::SetupExperiment => f.setup(0.0, None),
            Call::EnterInitializationMode => f.enter(),
            Call::ExitInitializationMode => f.exit(),
            Call::Terminate => f.terminate(),
            Call::Reset => f.reset(),
            Call::GetReal => f.get_reals(&y1).0,
            Call::GetInteger => f.get_ints(&[res.vr("ticks")]).0,
            Call::GetBoolean => f.get_bools(&[res.vr("flag_out")]).0,
            Call::GetString => f.get_strings(&[res.vr("label")]).0,
            Call::SetReal => f.set_reals(&u1, &[0.25]),
            Call::SetInteger => f.set_ints(&[res.vr("mode")], &[0]),
            Call::SetBoolean => f.set_bools(&[res.vr("flag")], &[1]),
            Call::SetString => f.set_strings(&[res.vr("label")], &["new label"]),
            Call::GetFMUstate => {
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                (a.get_fmu_state)(c, &mut s)
            }
            Call::SetFMUstate => f.set_state(cell.saved),
            Call::FreeFMUstate => {
                let mut s = cell.saved;
                f.free_state(&mut s)
            }
            Call::SerializedFMUstateSize => {
                let mut n = 0usize;
                (a.serialized_size)(c, cell.saved, &mut n)
            }
            Call::SerializeFMUstate => {
                let mut buf = vec![0u8; cell.bytes.len()];
                (a.serialize)(c, cell.saved, buf.as_mut_ptr() as *mut c_char, buf.len())
            }
            Call::DeSerializeFMUstate => f.deserialize(&cell.bytes).0,
            Call::GetDirectionalDerivative => {
                let (known, mut out) = ([1.0], [0.0]);
                (a.get_directional_derivative)(
                    c,
                    y1.as_ptr(),
                    1,
                    u1.as_ptr(),
                    1,
                    known.as_ptr(),
                    out.as_mut_ptr(),
                )
            }
            Call::SetRealInputDerivatives => {
                (a.set_real_input_derivatives)(c, u1.as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr())
            }
            Call::GetRealOutputDerivatives => {
                let mut out = [0.0];
                (a.get_real_output_derivatives)(c, y1.as_ptr(), 1, [1].as_ptr(), out.as_mut_ptr())
            }
            Call::DoStep => f.step(0.0, 1e-3),
            Call::CancelStep => (a.cancel_step)(c),
            Call::GetStatus => {
                let mut v = -1;
                (a.get_status)(c, FMI2_DO_STEP_STATUS, &mut v)
            }
            Call::GetRealStatus => {
                let mut v = f64::NAN;
                (a.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, &mut v)
            }
            Call::GetIntegerStatus => {
                let mut v = -1;
                (a.get_integer_status)(c, FMI2_DO_STEP_STATUS, &mut v)
            }
            Call::GetBooleanStatus => {
                let mut v = -1;
                (a.get_boolean_status)(c, FMI2_TERMINATED, &mut v)
            }
            Call::GetStringStatus => {
                let mut v: fmi2String = std::ptr::null();
                (a.get_string_status)(c, FMI2_PENDING_STATUS, &mut v)
            }
        }
    }
}

/// The status of a legal call with valid arguments.
fn legal_result(call: Call) -> i32 {
    match call {
        Call::GetDirectionalDerivative
        | Call::SetRealInputDerivatives
        | Call::GetRealOutputDerivatives
        | Call::CancelStep => ERROR,
        Call::GetStatus | Call::GetIntegerStatus | Call::GetStringStatus => DISCARD,
        Call::FreeInstance => ERROR, // the follow-up GetReal on the freed handle
        _ => OK,
    }
}

/// Key cells written from the standard's table (FMI 2.0.4 section 4.2.4), independent of the
/// library's table.
fn hand_written() -> Vec<(Call, State, i32)> {
    use Call as C;
    use State as S;
    vec![
        (C::SetupExperiment, S::Instantiated, OK),
        (C::SetupExperiment, S::InitializationMode, ERROR),
        (C::SetupExperiment, S::StepComplete, ERROR),
        (C::EnterInitializationMode, S::Instantiated, OK),
        (C::EnterInitializationMode, S::StepComplete, ERROR),
        (C::ExitInitializationMode, S::Instantiated, ERROR),
        (C::ExitInitializationMode, S::InitializationMode, OK),
        (C::DoStep, S::Instantiated, ERROR),
        (C::DoStep, S::InitializationMode, ERROR),
        (C::DoStep, S::StepComplete, OK),
        (C::DoStep, S::StepFailed, ERROR),
        (C::DoStep, S::Terminated, ERROR),
        (C::DoStep, S::Error, ERROR),
        (C::GetReal, S::Instantiated, ERROR),
        (C::GetReal, S::InitializationMode, OK),
        (C::GetReal, S::StepFailed, OK),
        (C::GetReal, S::Terminated, OK),
        (C::GetReal, S::Error, OK),
        (C::SetReal, S::Instantiated, OK),
        (C::SetReal, S::StepComplete, OK),
        (C::SetReal, S::StepFailed, ERROR),
        (C::SetReal, S::Terminated, ERROR),
        (C::SetReal, S::Error, ERROR),
        (C::Terminate, S::Instantiated, ERROR),
        (C::Terminate, S::StepComplete, OK),
        (C::Terminate, S::StepFailed, OK),
        (C::Terminate, S::Terminated, ERROR),
        (C::Reset, S::Terminated, OK),
        (C::Reset, S::Error, OK),
        (C::SetFMUstate, S::Error, OK),
        (C::GetFMUstate, S::Instantiated, OK),
        (C::DeSerializeFMUstate, S::Terminated, OK),
        (C::GetStatus, S::Instantiated, ERROR),
        (C::GetStatus, S::StepComplete, DISCARD),
        (C::GetRealStatus, S::StepFailed, OK),
        (C::GetRealStatus, S::Error, ERROR),
        (C::GetBooleanStatus, S::Terminated, OK),
        (C::CancelStep, S::StepComplete, ERROR),
        (C::GetDirectionalDerivative, S::StepComplete, ERROR),
        (C::SetRealInputDerivatives, S::Instantiated, ERROR),
        (C::SetDebugLogging, S::Error, OK),
        (C::FreeInstance, S::Error, ERROR),
    ]
}

#[test]
fn every_function_in_every_state() {
    let res = Resources::probe(2);
    let key = hand_written();
    let mut checked_key = 0;
    let mut cells = 0;
    for state in REACHABLE {
        for call in Call::all() {
            if matches!(
                call,
                Call::GetTypesPlatform | Call::GetVersion | Call::Instantiate
            ) {
                continue;
            }
            let mut cell = drive(&res, state);
            let status = invoke(&mut cell, call);
            let legal = call.allowed_in(state);
            let expected = if legal { legal_result(call) } else { ERROR };
            assert_eq!(
                status,
                expected,
                "{} in {}: status {status}, expected {expected}; log {:?}",
                call.name(),
                state.name(),
                cell.fmu.lines()
            );
            if call != Call::FreeInstance {
                let illegal_logged = cell.fmu.lines().iter().any(|l| {
                    l.text
                        == format!(
                            "{}: Illegal call sequence (the instance is in state {})",
                            call.name(),
                            state.name()
                        )
                });
                assert_eq!(
                    illegal_logged,
                    !legal,
                    "{} in {}: log {:?}",
                    call.name(),
                    state.name(),
                    cell.fmu.lines()
                );
                if legal && expected == ERROR {
                    assert!(
                        cell.fmu.last_text().contains("not supported") || call == Call::CancelStep,
                        "{}: {:?}",
                        call.name(),
                        cell.fmu.lines()
                    );
                }
            }
            if let Some(&(_, _, want)) = key.iter().find(|(c, s, _)| *c == call && *s == state) {
                assert_eq!(
                    status,
                    want,
                    "hand-written cell {} in {}",
                    call.name(),
                    state.name()
                );
                checked_key += 1;
            }
            cells += 1;
        }
    }
    assert_eq!(
        checked_key,
        key.len(),
        "every hand-written cell was exercised"
    );
    assert_eq!(cells, 31 * REACHABLE.len());
}

#[test]
fn instance_less_functions() {
    let a = api();
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr((a.get_types_platform)())
                .to_str()
                .unwrap(),
            "default"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr((a.get_version)())
                .to_str()
                .unwrap(),
            "2.0"
        );
    }
}

#[test]
fn null_component_is_rejected_everywhere() {
    let a = api();
    let n = std::ptr::null_mut();
    let vr = [0u32];
    let mut x = 0.0;
    unsafe {
        assert_eq!((a.do_step)(n, 0.0, 1e-3, 0), ERROR);
        assert_eq!((a.get_real)(n, vr.as_ptr(), 1, &mut x), ERROR);
        assert_eq!((a.reset)(n), ERROR);
        assert_eq!((a.set_debug_logging)(n, 1, 0, std::ptr::null()), ERROR);
        (a.free_instance)(n);
    }
}

#[test]
fn an_error_moves_the_instance_to_the_error_state() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e-3), OK);
    // an illegal call ...
    assert_eq!(f.setup(0.0, None), ERROR);
    assert!(f.last_text().contains(
        "fmi2SetupExperiment: Illegal call sequence (the instance is in state StepComplete)"
    ));
    // ... leaves only the Error-state calls
    assert_eq!(f.step(1e-3, 1e-3), ERROR);
    assert!(
        f.last_text()
            .contains("fmi2DoStep: Illegal call sequence (the instance is in state Error)"),
        "{}",
        f.last_text()
    );
    assert_eq!(
        f.get_reals(&[res.vr("y[1]")]).0,
        OK,
        "values stay readable for debugging"
    );
    assert_eq!(f.reset(), OK);
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e-3), OK);
}

#[test]
fn discard_reports_the_last_successful_time() {
    let res = Resources::probe(1);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    for k in 0..3 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK);
    }
    assert_eq!(
        f.set_ints(&[res.vr("mode")], &[tandem::fmi2::probe::MODE_DISCARD]),
        OK
    );
    assert_eq!(f.step(3e-3, 1e-3), DISCARD);
    let line = f
        .lines()
        .into_iter()
        .find(|l| l.status == DISCARD)
        .expect("discard logged");
    assert_eq!(line.category, "logStatusDiscard");
    let mut t = f64::NAN;
    let mut terminated = -1;
    unsafe {
        assert_eq!(
            (f.api.get_real_status)(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
            OK
        );
        assert_eq!(
            (f.api.get_boolean_status)(f.c, FMI2_TERMINATED, &mut terminated),
            OK
        );
        assert_eq!(
            (f.api.get_real_status)(f.c, 42, &mut t),
            ERROR,
            "unknown status kind"
        );
    }
    assert_eq!(t, 3e-3);
    assert_eq!(terminated, 0);
}
