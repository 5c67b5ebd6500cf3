//! The C types of FMI 2.0 (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), defined here so that no
//! user needs libclang. Enumerations that cross the ABI *into* the FMU (`fmi2Type`,
//! `fmi2StatusKind`) are plain `c_int`s: a C caller may pass any integer, and a Rust `enum` holding
//! an undeclared value would be undefined behaviour. A C enum is an `int` on every platform FMI 2.0
//! supports, so the ABI is the same. The type names equal the C names so that the generated header
//! (`build.rs`, cbindgen) refers to the official typedefs.
#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// Opaque instance pointer (`void*`).
pub type fmi2Component = *mut c_void;
/// Opaque pointer to the importer's environment, passed back to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
/// `fmi2True` = 1, `fmi2False` = 0; any non-zero value counts as true on input.
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

/// `fmi2Status` (C enum: fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending).
pub type fmi2Status = c_int;
pub const FMI2_OK: fmi2Status = 0;
pub const FMI2_WARNING: fmi2Status = 1;
pub const FMI2_DISCARD: fmi2Status = 2;
pub const FMI2_ERROR: fmi2Status = 3;
pub const FMI2_FATAL: fmi2Status = 4;
pub const FMI2_PENDING: fmi2Status = 5;

/// `fmi2Type` (C enum: fmi2ModelExchange = 0, fmi2CoSimulation = 1).
pub type fmi2Type = c_int;
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// `fmi2StatusKind` (C enum: fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime,
/// fmi2Terminated).
pub type fmi2StatusKind = c_int;
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: C-variadic; always called with the format "%s" and the message as the
/// one variadic argument, so a '%' inside a message is never interpreted.
pub type fmi2CallbackLogger = Option<LoggerFn>;
/// The non-null logger function pointer.
pub type LoggerFn = unsafe extern "C" fn(
    env: fmi2ComponentEnvironment,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    ...
);
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished =
    Option<unsafe extern "C" fn(env: fmi2ComponentEnvironment, status: fmi2Status)>;

/// `fmi2CallbackFunctions`; copied at instantiation (the importer's struct may go away).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2TypesPlatform` string.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version` string.
pub const VERSION: &std::ffi::CStr = c"2.0";
