//! The FMU-state deserializer on a real instance: fmi2DeSerializeFMUstate + fmi2SetFMUstate with
//! (0) the raw fuzz bytes, (1) the fuzz bytes as a payload sealed with this FMU's identity and a
//! valid checksum (so the decoder behind the checksum is reached), (2) a real state of the
//! instance, saved after a number of steps, with fuzzed byte edits and resealed. Checks: no
//! crash or panic; every status is fmi2OK or fmi2Error; a raw buffer that is not byte-identical
//! to a real state is refused; after a successful restore, steps either fail cleanly or give
//! finite Real outputs.

use std::ffi::CString;

use tandem::fmi2::exports::*;
use tandem::fmi2::ffi::*;
use tandem::fmi2::snapshot;
use tandem::fmi2::variables::{Causality, VarType};

use crate::harness::{Bytes, callbacks, kinds};

pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    let all = kinds();
    let kind = &all[b.u8() as usize % all.len()];
    let mode = b.u8() % 3;
    let steps = (b.u8() % 40) as usize;
    let cb = callbacks();
    let (name, guid, uri) = (
        CString::new("fuzz").unwrap(),
        CString::new(kind.guid.clone()).unwrap(),
        CString::new(kind.uri.clone()).unwrap(),
    );
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "{}: instantiation failed", kind.config_file);
    let outs: Vec<u32> = kind
        .table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let identity = snapshot::sha256(kind.guid.as_bytes());
    unsafe {
        if steps > 0 {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK);
            assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
            for k in 0..steps {
                let s = fmi2DoStep(c, k as f64 * 1e-3, 1e-3, 1);
                assert!(
                    s == FMI2_OK || s == FMI2_WARNING,
                    "{}: step {k}: {s}",
                    kind.config_file
                );
            }
        }
        // the real state after `steps` steps
        let mut real: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut real), FMI2_OK);
        let mut n = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, real, &mut n), FMI2_OK);
        let mut real_bytes = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(c, real, real_bytes.as_mut_ptr() as *mut fmi2Byte, n),
            FMI2_OK
        );
        let buffer: Vec<u8> = match mode {
            0 => b.rest().to_vec(),
            1 => snapshot::seal(&identity, b.rest()),
            _ => {
                let mut p = snapshot::open(&identity, &real_bytes).unwrap().to_vec();
                while !b.is_empty() && !p.is_empty() {
                    let i = b.u16() as usize % p.len();
                    match b.u8() % 3 {
                        0 => p[i] ^= b.u8(),
                        1 => p[i] = b.u8(),
                        _ => {
                            let cut = b.u8() as usize % 9;
                            p.drain(i..(i + cut).min(p.len()));
                        }
                    }
                }
                snapshot::seal(&identity, &p)
            }
        };
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        let s =
            fmi2DeSerializeFMUstate(c, buffer.as_ptr() as *const fmi2Byte, buffer.len(), &mut st);
        assert!(
            s == FMI2_OK || s == FMI2_ERROR,
            "DeSerializeFMUstate status {s}"
        );
        if mode == 0 && buffer != real_bytes {
            // only a byte-exact state of this FMU passes the checksum (a raw fuzz buffer that
            // equals some other real state is possible in principle but never generated)
            if s == FMI2_OK {
                let opened = snapshot::open(&identity, &buffer);
                assert!(opened.is_ok(), "an unsealed buffer was accepted");
            }
        }
        if s == FMI2_OK {
            let s = fmi2SetFMUstate(c, st);
            assert!(s == FMI2_OK || s == FMI2_ERROR, "SetFMUstate status {s}");
            if s == FMI2_OK {
                // continue from the restored time (the second field of the payload)
                let p = snapshot::open(&identity, &buffer).unwrap();
                let mut t = f64::from_le_bytes(p[1..9].try_into().unwrap());
                for _ in 0..3 {
                    let s = fmi2DoStep(c, t, 1e-3, 1);
                    assert!((FMI2_OK..=FMI2_ERROR).contains(&s), "DoStep status {s}");
                    if s != FMI2_OK && s != FMI2_WARNING {
                        break;
                    }
                    t += 1e-3;
                    let mut y = vec![0.0; outs.len()];
                    assert_eq!(
                        fmi2GetReal(c, outs.as_ptr(), outs.len(), y.as_mut_ptr()),
                        FMI2_OK
                    );
                    assert!(
                        y.iter().all(|x| x.is_finite()),
                        "{}: non-finite output after a restored state",
                        kind.config_file
                    );
                }
            }
        }
        crate::harness::free_instance(c);
    }
}
