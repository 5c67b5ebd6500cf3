//! FMU states edited and sealed again with a valid checksum: each field is checked as the call
//! that sets it checks it, and a refused state changes nothing in the instance.

use tandem::fmi2::snapshot;
use tandem::fmi2::variables::Causality;

use crate::common::*;
use crate::support::*;

// byte offsets in the payload (see `Instance::encode_state`)
const TIME: usize = 1;
const LAST: usize = 9;
const START: usize = 17;
const STOP: usize = 25;
const TOL: usize = 34;
const REALS: usize = 52;

/// An edit of a state payload.
type Edit = Box<dyn Fn(&mut Vec<u8>)>;

fn put(p: &mut [u8], at: usize, x: f64) {
    p[at..at + 8].copy_from_slice(&x.to_le_bytes());
}

/// `bytes` with `edit` applied to its payload, sealed again with this FMU's identity.
fn forged(res: &Resources, bytes: &[u8], edit: &dyn Fn(&mut Vec<u8>)) -> Vec<u8> {
    let mut p = payload(res, bytes);
    edit(&mut p);
    snapshot::seal(&identity(res), &p)
}

/// Offset in the payload of the model's own bytes.
fn model_offset(p: &[u8]) -> usize {
    p.len() - model_state(p).len()
}

/// GravityPD after a few steps, its serialized state, and the outputs and steps that follow.
fn running(res: &Resources) -> (Fmu<'static>, Vec<u8>, Vec<f64>) {
    let reference = Fmu::new(api(), res);
    reference.init(0.0);
    let expected = drive(&reference, res, 0, 6);
    let f = Fmu::new(api(), res);
    f.init(0.0);
    drive(&f, res, 0, 3);
    let bytes = serialized(&f);
    (f, bytes, expected[expected.len() / 2..].to_vec())
}

/// A refused state: fmi2Error naming the cause; the values and the model state are those before;
/// restoring a genuine state then continues bit-identically.
#[track_caller]
fn assert_refused(
    f: &Fmu,
    res: &Resources,
    status: i32,
    cause: &str,
    good: &[u8],
    expected: &[f64],
) {
    assert_eq!(status, ERROR, "{cause}");
    let text = f.last_text();
    assert!(
        text.contains("the saved state is refused") || text.contains("rejected the saved state"),
        "{text}"
    );
    assert!(text.contains(cause), "'{cause}' not in: {text}");
    let before = payload(res, good);
    assert_eq!(
        payload(res, &serialized(f))[1..],
        before[1..],
        "{cause}: the instance changed"
    );
    let (st, s) = f.deserialize(good);
    assert_eq!(st, OK, "{:?}", f.errors());
    assert_eq!(f.set_state(s), OK, "{:?}", f.errors());
    assert!(
        bits_eq(&drive(f, res, 3, 3), expected),
        "{cause}: continuation differs"
    );
}

#[test]
fn forged_times_tolerance_outputs_and_parameters_are_refused() {
    let res = packaged("GravityPD.toml");
    let tau1 = res.table.by_name("tau[1]").unwrap().index as usize;
    let kp1 = res.table.by_name("Kp[1]").unwrap().index as usize;
    assert_eq!(
        res.table.by_name("Kp[1]").unwrap().causality,
        Causality::Parameter
    );
    let real_at = |i: usize| REALS + 8 * i;
    let cases: Vec<(&str, Edit)> = vec![
        (
            "time = NaN s is not a finite time",
            Box::new(|p| {
                put(p, TIME, f64::NAN);
                put(p, LAST, f64::NAN)
            }),
        ),
        (
            "time = inf s is not a finite time",
            Box::new(|p| {
                put(p, TIME, f64::INFINITY);
                put(p, LAST, f64::INFINITY)
            }),
        ),
        (
            "time = -1 s is not a finite time at or after startTime",
            Box::new(|p| {
                put(p, TIME, -1.0);
                put(p, LAST, -1.0)
            }),
        ),
        (
            "lastSuccessfulTime = NaN s differs",
            Box::new(|p| put(p, LAST, f64::NAN)),
        ),
        (
            "lastSuccessfulTime = 7 s differs",
            Box::new(|p| put(p, LAST, 7.0)),
        ),
        (
            "startTime = inf is not finite",
            Box::new(|p| put(p, START, f64::INFINITY)),
        ),
        (
            "stopTime = NaN s is before startTime",
            Box::new(|p| {
                p[STOP] = 1;
                put(p, STOP + 1, f64::NAN)
            }),
        ),
        (
            "stopTime = -1 s is before startTime",
            Box::new(|p| {
                p[STOP] = 1;
                put(p, STOP + 1, -1.0)
            }),
        ),
        (
            "is beyond stopTime = 0.001 s",
            Box::new(|p| {
                p[STOP] = 1;
                put(p, STOP + 1, 1e-3)
            }),
        ),
        (
            "tolerance = -1 must be positive",
            Box::new(|p| {
                p[TOL] = 1;
                put(p, TOL + 1, -1.0)
            }),
        ),
        (
            "tolerance = NaN must be positive",
            Box::new(|p| {
                p[TOL] = 1;
                put(p, TOL + 1, f64::NAN)
            }),
        ),
        (
            "the non-finite output 'tau[1]' = NaN",
            Box::new(move |p| put(p, real_at(tau1), f64::NAN)),
        ),
        (
            "the non-finite output 'tau[1]' = -inf",
            Box::new(move |p| put(p, real_at(tau1), f64::NEG_INFINITY)),
        ),
        (
            "parameter 'Kp[1]' = -1 is below its minimum 0",
            Box::new(move |p| put(p, real_at(kp1), -1.0)),
        ),
    ];
    for (cause, edit) in &cases {
        let (f, good, expected) = running(&res);
        let bad = forged(&res, &good, edit.as_ref());
        let (status, _) = f.deserialize(&bad);
        assert_refused(&f, &res, status, cause, &good, &expected);
    }
    // the model's part: a NaN torque held by the controller
    let (f, good, expected) = running(&res);
    let bad = forged(&res, &good, &|p| {
        // clock (t0, period, next tick), fault flag, then the held torques
        let at = model_offset(p) + 24 + 1 + 8;
        put(p, at, f64::NAN)
    });
    let (st, s) = f.deserialize(&bad);
    assert_eq!(
        st, OK,
        "the model's bytes are checked when the state is set"
    );
    assert_refused(
        &f,
        &res,
        f.set_state(s),
        "the saved torque[1] = NaN is not finite",
        &good,
        &expected,
    );
}

#[test]
fn forged_plant_states_are_refused() {
    let res = packaged("MultiArmPlant.toml");
    let reference = Fmu::new(api(), &res);
    reference.init(0.0);
    let all = drive(&reference, &res, 0, 6);
    let expected = all[all.len() / 2..].to_vec();
    // arm 1: q then dq (8 + 8 nv bytes each), arm 2 alike, then the object's position and rotation
    let nv = vec_vrs(&res, "arm1.q").len();
    let arm = 2 * (8 + 8 * nv);
    let cases: [(&str, Edit); 3] = [
        (
            "the saved arm1.q[1] = NaN is not finite",
            Box::new(|p| {
                let at = model_offset(p) + 8;
                put(p, at, f64::NAN)
            }),
        ),
        (
            "the saved object velocity[2] = inf is not finite",
            Box::new(move |p| {
                let at = model_offset(p) + 2 * arm + (8 + 24) + (8 + 72) + 8 + 8;
                put(p, at, f64::INFINITY)
            }),
        ),
        (
            "the saved object rotation is not a rotation",
            Box::new(move |p| {
                let at = model_offset(p) + 2 * arm + (8 + 24) + 8;
                for i in 0..9 {
                    let x = f64::from_le_bytes(p[at + 8 * i..at + 8 * i + 8].try_into().unwrap());
                    put(p, at + 8 * i, 2.0 * x)
                }
            }),
        ),
    ];
    for (cause, edit) in &cases {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        drive(&f, &res, 0, 3);
        let good = serialized(&f);
        let (st, s) = f.deserialize(&forged(&res, &good, edit.as_ref()));
        assert_eq!(st, OK, "{cause}: {:?}", f.errors());
        assert_refused(&f, &res, f.set_state(s), cause, &good, &expected);
    }
}
