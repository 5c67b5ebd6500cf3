//! Random sequences of FMI calls with random arguments against the exported C ABI (the rlib's
//! `fmi2*` functions, the same code the cdylib exports): random value references and counts,
//! NULL pointers, wrong buffer sizes, random times and step sizes, FMU-state handling with
//! stale, foreign and corrupted states, Free twice. Checks: nothing crashes or panics (the
//! libFuzzer panic hook turns even a caught panic into a crash); every status is a defined one
//! and never fmi2Fatal; a call the state table forbids returns fmi2Error; the state follows a
//! shadow copy of the FMI 2.0 state machine; after an fmi2OK/fmi2Warning DoStep every Real
//! output is finite; a corrupted serialized state is refused.

use std::collections::HashMap;
use std::ffi::{CString, c_char};

use tandem::fmi2::exports::*;
use tandem::fmi2::ffi::*;
use tandem::fmi2::state_machine::{Call, State};
use tandem::fmi2::variables::{Causality, VarType};

use crate::harness::{Bytes, Kind, callbacks, kinds};

const OK: i32 = FMI2_OK;
const WARNING: i32 = FMI2_WARNING;
const DISCARD: i32 = FMI2_DISCARD;
const ERROR: i32 = FMI2_ERROR;

struct Shadow<'k> {
    kind: &'k Kind,
    c: fmi2Component,
    state: State,
    /// current time as far as the shadow knows (None after a restore of unknown time)
    time: f64,
    /// live FMU states: pointer → (machine state, time) when saved
    saved: HashMap<usize, (State, f64)>,
    /// serialized states we produced, with their machine state and time
    blobs: Vec<(Vec<u8>, State, f64)>,
    reals_out: Vec<u32>,
}

fn check_status(call: Call, s: i32) {
    assert!(
        (OK..=ERROR).contains(&s),
        "{}: status {s} is not a defined one (or is fmi2Fatal)",
        call.name()
    );
}

impl Shadow<'_> {
    /// Applies the result of `call` to the shadow machine, after the generic checks.
    fn after(&mut self, call: Call, s: i32) {
        check_status(call, s);
        if !call.allowed_in(self.state) {
            assert_eq!(
                s,
                ERROR,
                "{} in {} must be refused",
                call.name(),
                self.state.name()
            );
        }
        if s == ERROR {
            self.state = State::Error;
            return;
        }
        match (call, s) {
            (Call::EnterInitializationMode, OK) => self.state = State::InitializationMode,
            (Call::ExitInitializationMode, OK) => self.state = State::StepComplete,
            (Call::DoStep, OK | WARNING) => self.state = State::StepComplete,
            (Call::DoStep, DISCARD) => self.state = State::StepFailed,
            (Call::Terminate, OK) => self.state = State::Terminated,
            (Call::Reset, OK) => {
                self.state = State::Instantiated;
                self.time = 0.0;
            }
            _ => {}
        }
    }

    fn check_outputs_finite(&self) {
        let mut y = vec![0.0; self.reals_out.len()];
        let s = unsafe { fmi2GetReal(self.c, self.reals_out.as_ptr(), y.len(), y.as_mut_ptr()) };
        assert_eq!(s, OK, "GetReal of the outputs after a successful DoStep");
        for (v, x) in self.reals_out.iter().zip(&y) {
            assert!(
                x.is_finite(),
                "{}: output vr {v} = {x} after a successful DoStep",
                self.kind.config_file
            );
        }
    }
}

/// A value reference: usually a real one of the wanted type, sometimes any or a wild one.
fn pick_vr(b: &mut Bytes, kind: &Kind, ty: VarType) -> u32 {
    let n = kind.table.variables.len() as u32;
    match b.u8() % 8 {
        0 => b.u32(),
        1 => n + (b.u8() as u32),
        2 => b.u16() as u32 % n.max(1),
        _ => {
            let of_type: Vec<u32> = kind
                .table
                .variables
                .iter()
                .filter(|v| v.ty == ty)
                .map(|v| v.vr)
                .collect();
            if of_type.is_empty() {
                0
            } else {
                of_type[b.u16() as usize % of_type.len()]
            }
        }
    }
}

/// nvr, the value references, and whether to pass NULL instead of either array.
fn pick_vrs(b: &mut Bytes, kind: &Kind, ty: VarType) -> (Vec<u32>, bool, bool) {
    let n = (b.u8() % 9) as usize;
    let vrs = (0..n).map(|_| pick_vr(b, kind, ty)).collect();
    let flags = b.u8();
    (vrs, flags & 0x10 != 0, flags & 0x20 != 0)
}

fn ptr_or_null<T>(v: &[T], null: bool) -> *const T {
    if null { std::ptr::null() } else { v.as_ptr() }
}

pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    // the probe model is left out: its "panic" mode is a deliberate panic
    let all: Vec<&Kind> = kinds()
        .iter()
        .filter(|k| !k.config_text.contains("Fmi2Probe"))
        .collect();
    let kind = all[b.u8() as usize % all.len()];
    let cb = callbacks();
    let name = CString::new("fuzz").unwrap();
    let guid = CString::new(if b.u8() % 16 == 0 {
        "{wrong}"
    } else {
        kind.guid.as_str()
    })
    .unwrap();
    let uri = CString::new(kind.uri.clone()).unwrap();
    let logging = b.bool() as i32;
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            logging,
        )
    };
    if c.is_null() {
        assert!(
            guid.as_bytes() == b"{wrong}",
            "{}: instantiation failed",
            kind.config_file
        );
        return;
    }
    let reals_out = kind
        .table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut sh = Shadow {
        kind,
        c,
        state: State::Instantiated,
        time: 0.0,
        saved: HashMap::new(),
        blobs: Vec::new(),
        reals_out,
    };
    let mut freed = false;
    for _ in 0..48 {
        if b.is_empty() {
            break;
        }
        let op = b.u8() % 26;
        unsafe {
            match op {
                0 => {
                    let (tol, start, stop) =
                        (b.f64(), if b.bool() { 0.0 } else { b.f64() }, b.f64());
                    let (td, sd) = (b.bool() as i32, b.bool() as i32);
                    let s = fmi2SetupExperiment(c, td, tol, start, sd, stop);
                    sh.after(Call::SetupExperiment, s);
                    if s == OK && start.is_finite() {
                        sh.time = start;
                    }
                }
                1 => sh.after(
                    Call::EnterInitializationMode,
                    fmi2EnterInitializationMode(c),
                ),
                2 => sh.after(Call::ExitInitializationMode, fmi2ExitInitializationMode(c)),
                3 => sh.after(Call::Terminate, fmi2Terminate(c)),
                4 => sh.after(Call::Reset, fmi2Reset(c)),
                5..=8 => {
                    // mostly well-formed steps, sometimes wild ones
                    let t = if b.u8() % 4 == 0 { b.f64() } else { sh.time };
                    let h = match b.u8() % 5 {
                        // a long but legal step (up to MAX_TICKS_PER_STEP ticks) only costs time
                        // (seconds under ASan, which then counts as a hang): those become 5 ms;
                        // steps the clock refuses (h ≥ 1000 s at 1 ms) are still passed on
                        0 => match b.f64() {
                            h if h > 0.01 && h < 1000.0 => 5e-3,
                            h => h,
                        },
                        1 => 0.3e-3,
                        2 => 5e-3,
                        _ => 1e-3,
                    };
                    let was = sh.state;
                    let s = fmi2DoStep(c, t, h, b.bool() as i32);
                    sh.after(Call::DoStep, s);
                    if was == State::StepComplete && (s == OK || s == WARNING) {
                        sh.time = t + h;
                        sh.check_outputs_finite();
                    }
                }
                9 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::Real);
                    let mut out = vec![0.0; vrs.len()];
                    let p = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    sh.after(
                        Call::GetReal,
                        fmi2GetReal(c, ptr_or_null(&vrs, null_vr), vrs.len(), p),
                    );
                }
                10 | 11 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::Real);
                    let vals: Vec<f64> = (0..vrs.len()).map(|_| b.f64()).collect();
                    sh.after(
                        Call::SetReal,
                        fmi2SetReal(
                            c,
                            ptr_or_null(&vrs, null_vr),
                            vrs.len(),
                            ptr_or_null(&vals, null_val),
                        ),
                    );
                }
                12 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::Integer);
                    let mut out = vec![0; vrs.len()];
                    let p = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    sh.after(
                        Call::GetInteger,
                        fmi2GetInteger(c, ptr_or_null(&vrs, null_vr), vrs.len(), p),
                    );
                }
                13 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::Integer);
                    let vals: Vec<i32> = (0..vrs.len())
                        .map(|_| {
                            if b.bool() {
                                b.u8() as i32 % 4
                            } else {
                                b.u32() as i32
                            }
                        })
                        .collect();
                    sh.after(
                        Call::SetInteger,
                        fmi2SetInteger(
                            c,
                            ptr_or_null(&vrs, null_vr),
                            vrs.len(),
                            ptr_or_null(&vals, null_val),
                        ),
                    );
                }
                14 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::Boolean);
                    let mut out = vec![0; vrs.len()];
                    let p = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    sh.after(
                        Call::GetBoolean,
                        fmi2GetBoolean(c, ptr_or_null(&vrs, null_vr), vrs.len(), p),
                    );
                }
                15 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::Boolean);
                    let vals: Vec<i32> = (0..vrs.len()).map(|_| b.u8() as i32 - 1).collect();
                    sh.after(
                        Call::SetBoolean,
                        fmi2SetBoolean(
                            c,
                            ptr_or_null(&vrs, null_vr),
                            vrs.len(),
                            ptr_or_null(&vals, null_val),
                        ),
                    );
                }
                16 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::String);
                    let mut out = vec![std::ptr::null(); vrs.len()];
                    let p = if null_val {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let s = fmi2GetString(c, ptr_or_null(&vrs, null_vr), vrs.len(), p);
                    sh.after(Call::GetString, s);
                    if s == OK {
                        for q in out {
                            assert!(!q.is_null());
                            let _ = std::ffi::CStr::from_ptr(q).to_bytes().len();
                        }
                    }
                }
                17 => {
                    let (vrs, null_vr, null_val) = pick_vrs(&mut b, kind, VarType::String);
                    let owned: Vec<CString> = (0..vrs.len())
                        .map(|_| {
                            let len = b.u8() as usize % 16;
                            CString::new(b.take(len).iter().map(|&x| x.max(1)).collect::<Vec<u8>>())
                                .unwrap()
                        })
                        .collect();
                    let mut ptrs: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
                    if !ptrs.is_empty() && b.u8() % 8 == 0 {
                        ptrs[0] = std::ptr::null();
                    }
                    sh.after(
                        Call::SetString,
                        fmi2SetString(
                            c,
                            ptr_or_null(&vrs, null_vr),
                            vrs.len(),
                            ptr_or_null(&ptrs, null_val),
                        ),
                    );
                }
                18 => {
                    // GetFMUstate: a new one, or overwrite a live one, or a wild pointer
                    let mut p: fmi2FMUstate = match b.u8() % 4 {
                        0 => sh
                            .saved
                            .keys()
                            .next()
                            .map_or(std::ptr::null_mut(), |&k| k as fmi2FMUstate),
                        1 => (b.u32() as usize & !7) as fmi2FMUstate,
                        _ => std::ptr::null_mut(),
                    };
                    let before = p as usize;
                    let s = fmi2GetFMUstate(c, &mut p);
                    let known = before == 0 || sh.saved.contains_key(&before);
                    if !known {
                        check_status(Call::GetFMUstate, s);
                        assert_eq!(
                            s, ERROR,
                            "GetFMUstate with a foreign *FMUstate must be refused"
                        );
                        sh.state = State::Error;
                    } else {
                        let state_now = sh.state;
                        sh.after(Call::GetFMUstate, s);
                        if s == OK {
                            sh.saved.insert(p as usize, (state_now, sh.time));
                        }
                    }
                }
                19 => {
                    // SetFMUstate: a live one, a freed one, or a wild pointer
                    let keys: Vec<usize> = sh.saved.keys().copied().collect();
                    let p = match b.u8() % 4 {
                        0 => (b.u32() as usize & !7) as fmi2FMUstate,
                        _ if !keys.is_empty() => keys[b.u8() as usize % keys.len()] as fmi2FMUstate,
                        _ => std::ptr::null_mut(),
                    };
                    let s = fmi2SetFMUstate(c, p);
                    let live = sh.saved.get(&(p as usize)).copied();
                    let allowed = Call::SetFMUstate.allowed_in(sh.state);
                    sh.after(Call::SetFMUstate, s);
                    match live {
                        Some((st, t)) if allowed => {
                            assert_eq!(s, OK, "SetFMUstate of a live state");
                            sh.state = st;
                            sh.time = t;
                        }
                        None => assert_eq!(
                            s, ERROR,
                            "SetFMUstate of a pointer that is not a live state"
                        ),
                        _ => {}
                    }
                }
                20 => {
                    let keys: Vec<usize> = sh.saved.keys().copied().collect();
                    let mut p = if keys.is_empty() || b.u8() % 4 == 0 {
                        (b.u32() as usize & !7) as fmi2FMUstate
                    } else {
                        keys[b.u8() as usize % keys.len()] as fmi2FMUstate
                    };
                    let before = p as usize;
                    let s = fmi2FreeFMUstate(c, &mut p);
                    check_status(Call::FreeFMUstate, s);
                    if sh.saved.remove(&before).is_some() {
                        assert_eq!(s, OK);
                        assert!(p.is_null(), "FreeFMUstate sets the pointer to NULL");
                    } else if before != 0 {
                        assert_eq!(s, ERROR, "freeing a pointer that is not a live state");
                        sh.state = State::Error;
                    }
                }
                21 => {
                    // serialize a live state (sometimes with a wrong size), or deserialize ours,
                    // corrupted or not
                    let keys: Vec<usize> = sh.saved.keys().copied().collect();
                    if b.bool() && !keys.is_empty() {
                        let k = keys[b.u8() as usize % keys.len()];
                        let mut n = 0usize;
                        let s = fmi2SerializedFMUstateSize(c, k as fmi2FMUstate, &mut n);
                        sh.after(Call::SerializedFMUstateSize, s);
                        if s == OK {
                            let wrong = b.u8() % 4 == 0;
                            let size = if wrong {
                                n.saturating_sub(1 + b.u8() as usize % 8)
                            } else {
                                n
                            };
                            let mut buf = vec![0u8; size.max(1)];
                            let s = fmi2SerializeFMUstate(
                                c,
                                k as fmi2FMUstate,
                                buf.as_mut_ptr() as *mut fmi2Byte,
                                size,
                            );
                            sh.after(Call::SerializeFMUstate, s);
                            if wrong && s != ERROR && size != n {
                                panic!(
                                    "SerializeFMUstate accepted size {size} for a state of {n} bytes"
                                );
                            }
                            if s == OK {
                                let (st, t) = sh.saved[&k];
                                sh.blobs.push((buf[..size].to_vec(), st, t));
                            }
                        }
                    } else if !sh.blobs.is_empty() {
                        let (mut bytes, st, t) = sh.blobs[b.u8() as usize % sh.blobs.len()].clone();
                        let corrupt = b.u8() % 3 == 0 && !bytes.is_empty();
                        if corrupt {
                            let i = b.u16() as usize % bytes.len();
                            bytes[i] ^= 1 << (b.u8() % 8);
                        }
                        let mut p: fmi2FMUstate = std::ptr::null_mut();
                        let allowed = Call::DeSerializeFMUstate.allowed_in(sh.state);
                        let s = fmi2DeSerializeFMUstate(
                            c,
                            bytes.as_ptr() as *const fmi2Byte,
                            bytes.len(),
                            &mut p,
                        );
                        sh.after(Call::DeSerializeFMUstate, s);
                        if corrupt {
                            assert_eq!(s, ERROR, "a corrupted state was accepted");
                        } else if allowed {
                            assert_eq!(s, OK, "our own serialized state was refused");
                            sh.saved.insert(p as usize, (st, t));
                        }
                    }
                }
                22 => {
                    let n = (b.u8() % 4) as usize;
                    let owned: Vec<CString> = (0..n)
                        .map(|_| {
                            let pick = [
                                "logEvents",
                                "logAll",
                                "logStatusWarning",
                                "nonsense",
                                "%s%n",
                            ];
                            CString::new(pick[b.u8() as usize % pick.len()]).unwrap()
                        })
                        .collect();
                    let ptrs: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
                    let null = b.u8() % 8 == 0 && n > 0;
                    sh.after(
                        Call::SetDebugLogging,
                        fmi2SetDebugLogging(c, b.bool() as i32, n, ptr_or_null(&ptrs, null)),
                    );
                }
                23 => {
                    let kind_s = (b.u8() % 6) as i32 - 1;
                    let (mut st, mut r, mut i, mut bo, mut str_) = (0, 0.0, 0, 0, std::ptr::null());
                    let s = match b.u8() % 5 {
                        0 => (Call::GetStatus, fmi2GetStatus(c, kind_s, &mut st)),
                        1 => (Call::GetRealStatus, fmi2GetRealStatus(c, kind_s, &mut r)),
                        2 => (
                            Call::GetIntegerStatus,
                            fmi2GetIntegerStatus(c, kind_s, &mut i),
                        ),
                        3 => (
                            Call::GetBooleanStatus,
                            fmi2GetBooleanStatus(c, kind_s, &mut bo),
                        ),
                        _ => (
                            Call::GetStringStatus,
                            fmi2GetStringStatus(c, kind_s, &mut str_),
                        ),
                    };
                    sh.after(s.0, s.1);
                }
                24 => match b.u8() % 4 {
                    0 => sh.after(Call::CancelStep, fmi2CancelStep(c)),
                    1 => {
                        let (u, k, dv, mut out) = ([0u32], [0u32], [1.0], [0.0]);
                        sh.after(
                            Call::GetDirectionalDerivative,
                            fmi2GetDirectionalDerivative(
                                c,
                                u.as_ptr(),
                                1,
                                k.as_ptr(),
                                1,
                                dv.as_ptr(),
                                out.as_mut_ptr(),
                            ),
                        );
                    }
                    2 => sh.after(
                        Call::SetRealInputDerivatives,
                        fmi2SetRealInputDerivatives(
                            c,
                            [0u32].as_ptr(),
                            1,
                            [1].as_ptr(),
                            [0.0].as_ptr(),
                        ),
                    ),
                    _ => sh.after(
                        Call::GetRealOutputDerivatives,
                        fmi2GetRealOutputDerivatives(
                            c,
                            [0u32].as_ptr(),
                            1,
                            [1].as_ptr(),
                            [0.0].as_mut_ptr(),
                        ),
                    ),
                },
                _ => {
                    // FreeInstance (twice sometimes), then calls on the freed handle
                    crate::harness::free_instance(c);
                    if b.bool() {
                        crate::harness::free_instance(c);
                    }
                    let mut y = 0.0;
                    assert_eq!(
                        fmi2GetReal(c, [0u32].as_ptr(), 1, &mut y),
                        ERROR,
                        "a freed handle answers fmi2Error"
                    );
                    assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), ERROR);
                    freed = true;
                    break;
                }
            }
        }
    }
    if !freed {
        crate::harness::free_instance(c);
    }
}
