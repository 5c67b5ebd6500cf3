//! Several instances in one process, and several differently named copies of the library:
//! no shared mutable state.

use crate::common::*;

#[test]
fn two_instances_with_different_parameters_are_independent() {
    let res = Resources::gravity_pd();
    let kp1 = res.vr("Kp[2]");
    let solo = |kp: f64| {
        let f = Fmu::new(api(), &res);
        assert_eq!(f.set_reals(&[kp1], &[kp]), OK);
        f.init(0.0);
        run_gravity_pd(&f, &res, 0.0, 40, 1e-3)
    };
    let (ref_a, ref_b) = (solo(800.0), solo(50.0));
    assert!(!bits_eq(&ref_a, &ref_b), "the parameter matters");
    // interleaved in one process
    let a = Fmu::new(api(), &res);
    let b = Fmu::new(api(), &res);
    assert_eq!(a.set_reals(&[kp1], &[800.0]), OK);
    assert_eq!(b.set_reals(&[kp1], &[50.0]), OK);
    a.init(0.0);
    b.init(0.0);
    let (mut out_a, mut out_b) = (Vec::new(), Vec::new());
    let mut t = 0.0;
    for _ in 0..40 {
        out_a.extend(run_gravity_pd(&a, &res, t, 1, 1e-3));
        out_b.extend(run_gravity_pd(&b, &res, t, 1, 1e-3));
        t += 1e-3;
    }
    assert!(bits_eq(&out_a, &ref_a));
    assert!(bits_eq(&out_b, &ref_b));
}

#[test]
fn differently_named_copies_of_the_library_in_one_process() {
    let dir = scratch("copies");
    let res = Resources::probe(2);
    let reference = {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        run_probe(&f, &res, 0.0, 30, 1e-3)
    };
    let copies: Vec<Api> = ["Fmi2ProbeA.so", "Fmi2ProbeB.so"]
        .iter()
        .map(|n| {
            let p = dir.join(n);
            std::fs::copy(library_path(), &p).unwrap();
            Api::load(&p)
        })
        .collect();
    let fmus: Vec<Fmu> = copies.iter().map(|a| Fmu::new(a, &res)).collect();
    for f in &fmus {
        f.init(0.0);
    }
    let mut outs = vec![Vec::new(); 2];
    let mut t = 0.0;
    for _ in 0..30 {
        for (f, o) in fmus.iter().zip(outs.iter_mut()) {
            o.extend(run_probe(f, &res, t, 1, 1e-3));
        }
        t += 1e-3;
    }
    for o in &outs {
        assert!(bits_eq(o, &reference));
    }
}

#[test]
fn instances_stepped_in_parallel_threads_equal_sequential_runs() {
    let res = Resources::probe(4);
    let run = |gain: f64| {
        let f = Fmu::new(api(), &res);
        assert_eq!(f.set_reals(&[res.vr("gain")], &[gain]), OK);
        f.init(0.0);
        run_probe(&f, &res, 0.0, 200, 1e-3)
    };
    let gains = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0];
    let sequential: Vec<Vec<f64>> = gains.iter().map(|&g| run(g)).collect();
    let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = gains.iter().map(|&g| s.spawn(move || run(g))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (a, b) in sequential.iter().zip(&parallel) {
        assert!(bits_eq(a, b));
    }
}
