//! FMU states: get/set and serialize/deserialize continue bit-identically; truncated,
//! corrupted, foreign and stale buffers or pointers are rejected with fmi2Error.

use tandem::fmi2::ffi::fmi2FMUstate;

use crate::common::*;

#[test]
fn get_set_round_trip_continues_bit_identically() {
    let res = Resources::probe(3);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    run_probe(&f, &res, 0.0, 37, 1e-3);
    let s = f.get_state();
    let t = 37e-3_f64;
    // the state is saved after 37 steps; the next 50 steps are recorded twice
    let t1 = (0..37).fold(0.0, |t, _| t + 1e-3);
    let first = run_probe(&f, &res, t1, 50, 1e-3);
    assert_eq!(f.set_state(s), OK, "{:?}", f.errors());
    let second = run_probe(&f, &res, t1, 50, 1e-3);
    assert!(
        bits_eq(&first, &second),
        "continuation after SetFMUstate differs"
    );
    assert!((t1 - t).abs() < 1e-15);
    // overwriting an existing state in place keeps the pointer
    let mut same = s;
    assert_eq!(unsafe { (f.api.get_fmu_state)(f.c, &mut same) }, OK);
    assert_eq!(same, s);
    let mut s = s;
    assert_eq!(f.free_state(&mut s), OK);
    assert!(s.is_null(), "FreeFMUstate sets the pointer to NULL");
}

#[test]
fn gravity_pd_state_round_trip() {
    let res = Resources::gravity_pd();
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    run_gravity_pd(&f, &res, 0.0, 20, 1e-3);
    let t1 = (0..20).fold(0.0, |t, _| t + 1e-3);
    let s = f.get_state();
    let bytes = f.serialize(s);
    let a = run_gravity_pd(&f, &res, t1, 30, 1e-3);
    assert_eq!(f.set_state(s), OK);
    let b = run_gravity_pd(&f, &res, t1, 30, 1e-3);
    assert!(bits_eq(&a, &b));
    // a second instance continues from the serialized bytes
    let g = Fmu::new(api(), &res);
    let (st, restored) = g.deserialize(&bytes);
    assert_eq!(st, OK, "{:?}", g.errors());
    assert_eq!(g.set_state(restored), OK);
    let c = run_gravity_pd(&g, &res, t1, 30, 1e-3);
    assert!(bits_eq(&a, &c));
}

#[test]
fn serialize_deserialize_into_a_fresh_instance() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.set_reals(&[res.vr("gain")], &[2.5]), OK);
    run_probe(&f, &res, 0.0, 23, 1e-3);
    let t1 = (0..23).fold(0.0, |t, _| t + 1e-3);
    let s = f.get_state();
    let bytes = f.serialize(s);
    let expected = run_probe(&f, &res, t1, 40, 1e-3);

    let g = Fmu::new(api(), &res); // still in Instantiated
    let (st, restored) = g.deserialize(&bytes);
    assert_eq!(st, OK);
    assert_eq!(g.set_state(restored), OK, "{:?}", g.errors());
    assert_eq!(
        g.reals(&[res.vr("gain")]),
        vec![2.5],
        "parameters are part of the state"
    );
    let got = run_probe(&g, &res, t1, 40, 1e-3);
    assert!(bits_eq(&expected, &got));
    // serializing the restored state gives the same bytes
    assert_eq!(g.serialize(restored), bytes);
}

#[test]
fn truncated_corrupted_and_foreign_buffers_are_rejected() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    run_probe(&f, &res, 0.0, 5, 1e-3);
    let bytes = f.serialize(f.get_state());
    for n in 0..bytes.len() {
        let (st, p) = f.deserialize(&bytes[..n]);
        assert_eq!(st, ERROR, "truncated to {n} bytes accepted");
        assert!(p.is_null());
    }
    for i in 0..bytes.len() {
        let mut bad = bytes.clone();
        bad[i] ^= 0x01;
        assert_eq!(
            f.deserialize(&bad).0,
            ERROR,
            "bit flip at byte {i} accepted"
        );
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(f.deserialize(&longer).0, ERROR);
    let garbage: Vec<u8> = (0..4096u32)
        .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    assert_eq!(f.deserialize(&garbage).0, ERROR);
    // a state of another configuration (n = 3) is foreign
    let other = Resources::probe(3);
    let g = Fmu::new(api(), &other);
    let foreign = g.serialize(g.get_state());
    assert_eq!(f.deserialize(&foreign).0, ERROR);
    assert!(
        f.last_text().contains("another FMU or configuration"),
        "{}",
        f.last_text()
    );
    // a GravityPD state too
    let gp = Resources::gravity_pd();
    let h = Fmu::new(api(), &gp);
    assert_eq!(f.deserialize(&h.serialize(h.get_state())).0, ERROR);
    // the rejections left the instance in Error; an intact buffer still restores it
    let (st, p) = f.deserialize(&bytes);
    assert_eq!(st, OK);
    assert_eq!(f.set_state(p), OK);
    assert_eq!(f.step(5e-3, 1e-3), OK, "stepping resumes after restoring");
    // NULL buffer with size > 0
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { (f.api.deserialize)(f.c, std::ptr::null(), 10, &mut s) },
        ERROR
    );
}

#[test]
fn stale_and_foreign_state_pointers_are_rejected() {
    let res = Resources::probe(1);
    let f = Fmu::new(api(), &res);
    let g = Fmu::new(api(), &res);
    let mut s = f.get_state();
    let keep = s;
    assert_eq!(g.set_state(keep), ERROR, "a state of another instance");
    assert!(
        g.last_text()
            .contains("not a live FMU state of this instance")
    );
    assert_eq!(f.free_state(&mut s), OK);
    let mut again = keep;
    assert_eq!(f.free_state(&mut again), ERROR, "freed twice");
    assert!(f.last_text().contains("freed twice"), "{}", f.last_text());
    assert_eq!(f.set_state(keep), ERROR, "use after free");
    let mut null: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(f.free_state(&mut null), OK, "freeing NULL is ignored");
    let mut n = 0usize;
    assert_eq!(unsafe { (f.api.serialized_size)(f.c, keep, &mut n) }, ERROR);
    // wrong buffer size
    let h = Fmu::new(api(), &res);
    let st = h.get_state();
    let mut size = 0usize;
    assert_eq!(unsafe { (h.api.serialized_size)(h.c, st, &mut size) }, OK);
    let mut buf = vec![0u8; size - 1];
    assert_eq!(
        unsafe { (h.api.serialize)(h.c, st, buf.as_mut_ptr() as *mut _, size - 1) },
        ERROR
    );
    // GetFMUstate with a non-null pointer that is not ours
    let j = Fmu::new(api(), &res);
    let mut bogus = 0x1000 as fmi2FMUstate;
    assert_eq!(unsafe { (j.api.get_fmu_state)(j.c, &mut bogus) }, ERROR);
}

#[test]
fn restoring_recovers_from_the_error_state_and_survives_reset() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    run_probe(&f, &res, 0.0, 10, 1e-3);
    let t1 = (0..10).fold(0.0, |t, _| t + 1e-3);
    let s = f.get_state();
    let expected = run_probe(&f, &res, t1, 10, 1e-3);
    assert_eq!(f.step(99.0, 1e-3), ERROR); // now in Error
    assert_eq!(f.set_state(s), OK);
    assert!(bits_eq(&run_probe(&f, &res, t1, 10, 1e-3), &expected));
    assert_eq!(f.reset(), OK);
    assert_eq!(f.set_state(s), OK, "saved states survive Reset");
    assert!(bits_eq(&run_probe(&f, &res, t1, 10, 1e-3), &expected));
}
