//! The exported C ABI: every function of the FMI 2.0 common and co-simulation interfaces with
//! the signature of `fmi2FunctionTypes.h`. Each is a thin shell: catch panics (a panic across
//! `extern "C"` would abort the host), check pointers, check the call against the state table,
//! convert arguments, and call the safe [`Instance`] method; a returned fmi2Error moves the
//! instance to the Error state.
//!
//! The component pointer is a small, never-freed [`Handle`] that owns the instance: after
//! `fmi2FreeInstance` it is marked freed (16 bytes stay allocated), so a second FreeInstance or
//! any later call with the stale pointer is detected and returns fmi2Error instead of touching
//! freed memory.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::Status;
use super::ffi::*;
use super::instance::{Instance, InstantiateArgs, MAX_NVR, StatusAnswer};
use super::state_machine::{Call, State};
use crate::fmus::REGISTRY;

const MAGIC_LIVE: u64 = 0x7461_6e64_656d_4c56; // "tandemLV"
const MAGIC_FREED: u64 = 0x7461_6e64_656d_4644; // "tandemFD"

/// What an `fmi2Component` points to.
#[repr(C)]
pub struct Handle {
    magic: u64,
    inner: Option<Box<Instance>>,
}

/// The handle behind `c`, if it is one of ours and not freed.
unsafe fn handle<'a>(c: fmi2Component) -> Option<&'a mut Handle> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Handle>() != 0 {
        return None;
    }
    // SAFETY: FMI requires `c` to be a pointer returned by fmi2Instantiate; handles are never
    // deallocated, so even a stale pointer refers to readable memory.
    let h = unsafe { &mut *(c as *mut Handle) };
    (h.magic == MAGIC_LIVE && h.inner.is_some()).then_some(h)
}

fn escalate(inst: &mut Instance, status: Status) {
    match status {
        Status::Error if inst.state != State::Fatal => inst.state = State::Error,
        Status::Fatal => inst.state = State::Fatal,
        _ => {}
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on the instance behind `c` if `call` is legal in its state.
fn with(c: fmi2Component, call: Call, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: see `handle`.
        let Some(h) = (unsafe { handle(c) }) else {
            return Status::Error;
        };
        let inst = h.inner.as_deref_mut().expect("live handle");
        if !call.allowed_in(inst.state) {
            inst.log.error(format_args!(
                "{}: Illegal call sequence (the instance is in state {})",
                call.name(),
                inst.state.name()
            ));
            escalate(inst, Status::Error);
            return Status::Error;
        }
        let status = match catch_unwind(AssertUnwindSafe(|| f(inst))) {
            Ok(s) => s,
            Err(p) => {
                inst.log.error(format_args!(
                    "{}: internal error (panic: {}); the instance must be reset",
                    call.name(),
                    panic_text(&*p)
                ));
                Status::Error
            }
        };
        escalate(inst, status);
        status
    }));
    r.unwrap_or(Status::Error).to_c()
}

/// `p[..n]`, or None if `p` is NULL while `n > 0`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the caller passes an array of n elements (FMI contract).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as in `slice`.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A NUL-terminated C string as UTF-8 (None for NULL or invalid UTF-8).
unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: FMI strings are NUL-terminated.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

fn check_nvr(inst: &Instance, call: Call, n: usize) -> Result<(), Status> {
    if n > MAX_NVR {
        return Err(inst.error(call, format_args!("nvr = {n} exceeds {MAX_NVR}")));
    }
    Ok(())
}

fn null_arg(inst: &Instance, call: Call, what: &str, n: usize) -> Status {
    inst.error(call, format_args!("{what} is NULL with nvr = {n}"))
}

// -------------------------------------------------------------------- common functions

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    VERSION.as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let call = Call::SetDebugLogging;
    with(c, call, |inst| {
        if let Err(s) = check_nvr(inst, call, nCategories) {
            return s;
        }
        // SAFETY: FMI contract.
        let Some(cats) = (unsafe { slice(categories, nCategories) }) else {
            return inst.error(
                call,
                format_args!("categories is NULL with nCategories = {nCategories}"),
            );
        };
        let mut names = Vec::with_capacity(cats.len());
        for (i, &p) in cats.iter().enumerate() {
            // SAFETY: FMI contract.
            match unsafe { c_str(p) } {
                Some(s) => names.push(s),
                None => {
                    return inst.error(call, format_args!("categories[{i}] is NULL or not UTF-8"));
                }
            }
        }
        inst.set_debug_logging(loggingOn != 0, &names)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, points to the importer's callback struct (copied here).
        let callbacks = unsafe { *functions };
        if callbacks.logger.is_none() {
            return std::ptr::null_mut();
        }
        // SAFETY: NUL-terminated strings by FMI contract (NULL checked).
        let resource = (!fmuResourceLocation.is_null())
            .then(|| unsafe { CStr::from_ptr(fmuResourceLocation) }.to_bytes());
        let args = InstantiateArgs {
            // SAFETY: as above.
            instance_name: unsafe { c_str(instanceName) },
            fmu_type: fmuType,
            guid: unsafe { c_str(fmuGUID) },
            resource_location: resource,
            callbacks,
            logging_on: loggingOn != 0,
        };
        match Instance::instantiate(args, REGISTRY) {
            Some(inst) => Box::into_raw(Box::new(Handle {
                magic: MAGIC_LIVE,
                inner: Some(Box::new(inst)),
            })) as fmi2Component,
            None => std::ptr::null_mut(),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: see `handle`.
        let Some(h) = (unsafe { handle(c) }) else {
            return;
        };
        if let Some(inst) = h.inner.take() {
            if !Call::FreeInstance.allowed_in(inst.state) {
                inst.log.error(format_args!(
                    "fmi2FreeInstance: Illegal call sequence (state {}); freed anyway",
                    inst.state.name()
                ));
            }
            drop(inst);
        }
        h.magic = MAGIC_FREED;
    }));
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with(c, Call::SetupExperiment, |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, Call::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with(c, Call::ExitInitializationMode, |inst| {
        inst.exit_initialization_mode()
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with(c, Call::Terminate, |inst| inst.terminate())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with(c, Call::Reset, |inst| inst.reset())
}

// -------------------------------------------------------------------- get / set

/// Shared shell of the numeric getters.
fn get_values<T: super::variables::Scalar, C>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut C,
    conv: impl Fn(&T) -> C,
) -> fmi2Status {
    with(c, call, |inst| {
        if let Err(s) = check_nvr(inst, call, nvr) {
            return s;
        }
        // SAFETY: FMI contract (arrays of nvr elements).
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null_arg(inst, call, "vr", nvr);
        };
        let Some(out) = (unsafe { slice_mut(value, nvr) }) else {
            return null_arg(inst, call, "value", nvr);
        };
        inst.get::<T, C>(call, vrs, out, conv)
    })
}

fn set_values<T: super::variables::Scalar, C: Copy>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const C,
    conv: impl Fn(C) -> T,
) -> fmi2Status {
    with(c, call, |inst| {
        if let Err(s) = check_nvr(inst, call, nvr) {
            return s;
        }
        // SAFETY: FMI contract (arrays of nvr elements).
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null_arg(inst, call, "vr", nvr);
        };
        let Some(vals) = (unsafe { slice(value, nvr) }) else {
            return null_arg(inst, call, "value", nvr);
        };
        inst.set::<T>(call, vrs, |i| conv(vals[i]))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values::<f64, f64>(c, Call::GetReal, vr, nvr, value, |x| *x)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values::<i32, i32>(c, Call::GetInteger, vr, nvr, value, |x| *x)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values::<bool, fmi2Boolean>(c, Call::GetBoolean, vr, nvr, value, |x| *x as fmi2Boolean)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let call = Call::GetString;
    with(c, call, |inst| {
        if let Err(s) = check_nvr(inst, call, nvr) {
            return s;
        }
        // SAFETY: FMI contract.
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null_arg(inst, call, "vr", nvr);
        };
        let Some(out) = (unsafe { slice_mut(value, nvr) }) else {
            return null_arg(inst, call, "value", nvr);
        };
        inst.get_string(vrs, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values::<f64, f64>(c, Call::SetReal, vr, nvr, value, |x| x)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values::<i32, i32>(c, Call::SetInteger, vr, nvr, value, |x| x)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values::<bool, fmi2Boolean>(c, Call::SetBoolean, vr, nvr, value, |x| x != 0)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let call = Call::SetString;
    with(c, call, |inst| {
        if let Err(s) = check_nvr(inst, call, nvr) {
            return s;
        }
        // SAFETY: FMI contract.
        let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
            return null_arg(inst, call, "vr", nvr);
        };
        let Some(ptrs) = (unsafe { slice(value, nvr) }) else {
            return null_arg(inst, call, "value", nvr);
        };
        let mut strings = Vec::with_capacity(nvr);
        for (i, &p) in ptrs.iter().enumerate() {
            // SAFETY: FMI contract.
            match unsafe { c_str(p) } {
                Some(s) => strings.push(s.to_string()),
                None => return inst.error(call, format_args!("value[{i}] is NULL or not UTF-8")),
            }
        }
        inst.set::<String>(call, vrs, |i| strings[i].clone())
    })
}

// -------------------------------------------------------------------- FMU state

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let call = Call::GetFMUstate;
    with(c, call, |inst| {
        if FMUstate.is_null() {
            return inst.error(call, format_args!("FMUstate is NULL"));
        }
        // SAFETY: non-null out-pointer.
        let existing = unsafe { *FMUstate } as usize;
        match inst.get_fmu_state(existing) {
            Ok(addr) => {
                unsafe { *FMUstate = addr as fmi2FMUstate };
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with(c, Call::SetFMUstate, |inst| {
        inst.set_fmu_state(FMUstate as usize)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let call = Call::FreeFMUstate;
    with(c, call, |inst| {
        if FMUstate.is_null() {
            return inst.error(call, format_args!("FMUstate is NULL"));
        }
        // SAFETY: non-null in/out pointer.
        let status = inst.free_fmu_state(unsafe { *FMUstate } as usize);
        if status == Status::Ok {
            unsafe { *FMUstate = std::ptr::null_mut() };
        }
        status
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let call = Call::SerializedFMUstateSize;
    with(c, call, |inst| {
        if size.is_null() {
            return inst.error(call, format_args!("size is NULL"));
        }
        match inst.serialized_size(FMUstate as usize) {
            Ok(n) => {
                // SAFETY: non-null out-pointer.
                unsafe { *size = n };
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let call = Call::SerializeFMUstate;
    with(c, call, |inst| {
        // SAFETY: FMI contract (buffer of `size` bytes).
        let Some(out) = (unsafe { slice_mut(serializedState as *mut u8, size) }) else {
            return inst.error(
                call,
                format_args!("serializedState is NULL with size = {size}"),
            );
        };
        inst.serialize(FMUstate as usize, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let call = Call::DeSerializeFMUstate;
    with(c, call, |inst| {
        if FMUstate.is_null() {
            return inst.error(call, format_args!("FMUstate is NULL"));
        }
        // SAFETY: FMI contract (buffer of `size` bytes).
        let Some(bytes) = (unsafe { slice(serializedState as *const u8, size) }) else {
            return inst.error(
                call,
                format_args!("serializedState is NULL with size = {size}"),
            );
        };
        let existing = unsafe { *FMUstate } as usize;
        match inst.deserialize(bytes, existing) {
            Ok(addr) => {
                unsafe { *FMUstate = addr as fmi2FMUstate };
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

// -------------------------------------------------------------------- unsupported

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    let call = Call::GetDirectionalDerivative;
    with(c, call, |inst| {
        inst.error(
            call,
            format_args!("not supported (providesDirectionalDerivative=\"false\")"),
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    let call = Call::SetRealInputDerivatives;
    with(c, call, |inst| {
        inst.error(
            call,
            format_args!("not supported (canInterpolateInputs=\"false\": inputs are held constant over a step)"),
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    let call = Call::GetRealOutputDerivatives;
    with(c, call, |inst| {
        inst.error(
            call,
            format_args!("not supported (maxOutputDerivativeOrder=\"0\")"),
        )
    })
}

// -------------------------------------------------------------------- stepping

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with(c, Call::DoStep, |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Legal only in StepInProgress, which this FMU never enters: the table rejects every call.
    let call = Call::CancelStep;
    with(c, call, |inst| {
        inst.error(
            call,
            format_args!("no asynchronous step to cancel (canRunAsynchronuously=\"false\")"),
        )
    })
}

/// Shared shell of the status queries.
fn status_query<T>(
    c: fmi2Component,
    call: Call,
    s: fmi2StatusKind,
    value: *mut T,
    write: impl Fn(StatusAnswer) -> Option<T>,
) -> fmi2Status {
    with(c, call, |inst| {
        if value.is_null() {
            return inst.error(call, format_args!("value is NULL"));
        }
        match inst.status_kind(call, s) {
            Err(st) => st,
            Ok(answer) => match write(answer) {
                Some(v) => {
                    // SAFETY: non-null out-pointer.
                    unsafe { *value = v };
                    Status::Ok
                }
                None => {
                    inst.log.discard(format_args!(
                        "{}: status kind {s} is not available (this FMU never runs an asynchronous step)",
                        call.name()
                    ));
                    Status::Discard
                }
            },
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_query(c, Call::GetStatus, s, value, |_| None)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_query(c, Call::GetRealStatus, s, value, |a| match a {
        StatusAnswer::Real(x) => Some(x),
        _ => None,
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_query(c, Call::GetIntegerStatus, s, value, |_| None)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_query(c, Call::GetBooleanStatus, s, value, |a| match a {
        StatusAnswer::Boolean(b) => Some(b as fmi2Boolean),
        _ => None,
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_query(c, Call::GetStringStatus, s, value, |_| None)
}
