//! DoStep arguments, the sample clock under variable communication steps, and the get/set rules
//! (misuse of the API: unknown value references, wrong types, fixed parameters after
//! initialization, bounds, NULL pointers, nvr = 0).

use crate::common::*;

#[test]
fn do_step_checks_the_communication_point_and_the_step_size() {
    let res = Resources::probe(1);
    let fresh = || {
        let f = Fmu::new(api(), &res);
        assert_eq!(f.setup(0.0, Some(0.01)), OK);
        assert_eq!(f.enter(), OK);
        assert_eq!(f.exit(), OK);
        assert_eq!(f.step(0.0, 1e-3), OK);
        f
    };
    let cases: [(f64, f64, &str); 7] = [
        (
            2e-3,
            1e-3,
            "currentCommunicationPoint = 0.002 s but the FMU is at t = 0.001 s",
        ),
        (0.0, 1e-3, "but the FMU is at t = 0.001 s"),
        (1e-3, 0.0, "communicationStepSize = 0 s must be positive"),
        (
            1e-3,
            -1e-3,
            "communicationStepSize = -0.001 s must be positive",
        ),
        (1e-3, f64::NAN, "communicationStepSize = NaN"),
        (
            f64::NAN,
            1e-3,
            "currentCommunicationPoint = NaN is not finite",
        ),
        (1e-3, 0.05, "goes beyond stopTime = 0.01 s"),
    ];
    for (t, h, msg) in cases {
        let f = fresh();
        assert_eq!(f.step(t, h), ERROR, "DoStep({t}, {h})");
        assert!(
            f.last_text().contains(msg),
            "DoStep({t}, {h}): {}",
            f.last_text()
        );
    }
    // without a stop time: a step the control clock cannot represent, or one that would run
    // more than MAX_TICKS_PER_STEP ticks (the probe's period is 1 ms), is refused with a reason
    for (t0, h, msg) in [
        (1e-3, 1e300, "out of the control clock's range"),
        (1e-3, 1e13, "out of the control clock's range"),
        (1e-3, 1000.5, "spans 1000500 control ticks"),
    ] {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        assert_eq!(f.step(0.0, 1e-3), OK);
        assert_eq!(f.step(t0, h), ERROR, "DoStep({t0}, {h})");
        assert!(
            f.last_text().contains(msg),
            "DoStep({t0}, {h}): {}",
            f.last_text()
        );
    }
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.step(0.0, 999.0), OK, "{:?}", f.errors());
    // within tolerance: a master that computes t = n·h instead of accumulating
    let f = fresh();
    assert_eq!(f.step(1e-3 * (1.0 + 1e-12), 1e-3), OK);
    // up to the stop time exactly
    let f = fresh();
    let mut t = 1e-3;
    for _ in 0..9 {
        assert_eq!(f.step(t, 1e-3), OK, "{:?}", f.errors());
        t += 1e-3;
    }
}

/// Runs the probe over [0, T) with the given communication steps, inputs from `probe_input`
/// at every communication point; returns (time, y and acc) at every communication point.
fn run_partition(res: &Resources, steps: &[f64]) -> Vec<(f64, Vec<f64>)> {
    let f = Fmu::new(api(), res);
    f.init(0.0);
    let u: Vec<u32> = (1..=2).map(|i| res.vr(&format!("u[{i}]"))).collect();
    let outs = [
        res.vr("y[1]"),
        res.vr("y[2]"),
        res.vr("acc"),
        res.vr("ticks"),
    ];
    let mut t = 0.0;
    let mut rows = Vec::new();
    for &h in steps {
        let vals: Vec<f64> = (0..2).map(|i| probe_input(t, i)).collect();
        assert_eq!(f.set_reals(&u, &vals), OK);
        assert_eq!(f.step(t, h), OK);
        t += h;
        rows.push((
            t,
            f.reals(&outs[..3])
                .into_iter()
                .chain([f.get_ints(&[outs[3]]).1[0] as f64])
                .collect(),
        ));
    }
    rows
}

/// canHandleVariableCommunicationStepSize="true" is honest: with inputs that change only at
/// multiples of 5 ms, any partition of time into steps that contains those points gives
/// bit-identical outputs at every common point, including steps that are not multiples of the
/// 1 ms control period.
#[test]
fn variable_communication_steps_give_identical_results() {
    let res = Resources::probe(2);
    let fixed = run_partition(&res, &vec![1e-3; 200]);
    // 5 ms blocks split irregularly: 0.3 + 1.2 + 0.5 + 2.0 + 1.0, then 5.0, then 2.5 + 2.5, ...
    let patterns: [&[f64]; 4] = [
        &[0.3e-3, 1.2e-3, 0.5e-3, 2.0e-3, 1.0e-3],
        &[5e-3],
        &[2.5e-3, 2.5e-3],
        &[0.7e-3, 0.7e-3, 0.7e-3, 2.9e-3],
    ];
    let mut steps = Vec::new();
    for b in 0..40 {
        steps.extend_from_slice(patterns[b % 4]);
    }
    let var = run_partition(&res, &steps);
    let mut compared = 0;
    for k in 1..=40 {
        let t_block = k as f64 * 5e-3;
        let a = fixed
            .iter()
            .find(|(t, _)| (t - t_block).abs() < 1e-9)
            .unwrap();
        let b = var
            .iter()
            .find(|(t, _)| (t - t_block).abs() < 1e-9)
            .unwrap();
        assert!(
            bits_eq(&a.1, &b.1),
            "at t = {t_block}: {:?} vs {:?}",
            a.1,
            b.1
        );
        assert_eq!(a.1[3], (k * 5) as f64, "ticks at t = {t_block}");
        compared += 1;
    }
    assert_eq!(compared, 40);
    // steps of 0.3 ms: every tick still runs exactly once
    let odd = run_partition(&res, &vec![0.3e-3; 100]);
    let (t_end, last) = odd.last().unwrap();
    assert_eq!(
        last[3],
        (t_end / 1e-3 - 1e-6).ceil(),
        "ticks after {t_end} s"
    );
}

#[test]
fn gravity_pd_variable_steps_match_fixed_steps() {
    let res = Resources::gravity_pd();
    let run = |steps: &[f64]| {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        let vec = |name: &str| {
            (1..=7)
                .map(|i| res.vr(&format!("{name}[{i}]")))
                .collect::<Vec<u32>>()
        };
        let (q, tau) = (vec("q"), vec("tau"));
        let mut t = 0.0_f64;
        let mut rows = Vec::new();
        for &h in steps {
            let block = (t / 5e-3 + 1e-9).floor();
            let qs: Vec<f64> = (0..7).map(|i| 0.1 * (block + i as f64).sin()).collect();
            assert_eq!(f.set_reals(&q, &qs), OK);
            assert_eq!(f.step(t, h), OK);
            t += h;
            rows.push((t, f.reals(&tau)));
        }
        rows
    };
    let fixed = run(&vec![1e-3; 50]);
    let var = run(&[
        0.4e-3, 4.6e-3, 5e-3, 1.5e-3, 3.5e-3, 2.2e-3, 0.3e-3, 2.5e-3, 5e-3, 5e-3, 5e-3, 5e-3, 5e-3,
        5e-3,
    ]);
    for k in 1..=10 {
        let tb = k as f64 * 5e-3;
        let a = &fixed.iter().find(|(t, _)| (t - tb).abs() < 1e-9).unwrap().1;
        let b = &var.iter().find(|(t, _)| (t - tb).abs() < 1e-9).unwrap().1;
        assert!(bits_eq(a, b), "t = {tb}");
    }
}

#[test]
fn set_rules_by_state_causality_and_variability() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    // Instantiated: parameters with initial=exact and inputs
    assert_eq!(f.set_reals(&[res.vr("Ts")], &[2e-3]), OK);
    assert_eq!(
        f.set_reals(&[res.vr("y[1]")], &[1.0]),
        OK,
        "output with initial=exact"
    );
    assert_eq!(
        f.set_reals(&[res.vr("y0")], &[1.0]),
        ERROR,
        "calculated output"
    );
    assert!(
        f.last_text().contains("cannot set 'y0'"),
        "{}",
        f.last_text()
    );
    let f = Fmu::new(api(), &res);
    assert_eq!(
        f.set_reals(&[res.vr("gain2")], &[1.0]),
        ERROR,
        "calculated parameter"
    );
    let f = Fmu::new(api(), &res);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    // calculated values follow the parameters in initialization mode
    assert_eq!(
        f.set_reals(&[res.vr("gain"), res.vr("offset[1]")], &[3.0, 0.5]),
        OK
    );
    assert_eq!(f.reals(&[res.vr("gain2"), res.vr("y0")]), vec![6.0, 1.5]);
    assert_eq!(f.exit(), OK);
    assert_eq!(f.set_reals(&[res.vr("gain")], &[2.0]), OK, "tunable");
    assert_eq!(
        f.reals(&[res.vr("gain2")]),
        vec![4.0],
        "calculated parameter updated by tunables_changed"
    );
    assert_eq!(f.set_strings(&[res.vr("label")], &["tuned"]), OK);
    assert_eq!(f.step(0.0, 1e-3), OK);
    assert_eq!(
        f.get_strings(&[res.vr("echo")]).1,
        vec!["tuned".to_string()]
    );
    assert_eq!(
        f.set_reals(&[res.vr("Ts")], &[5e-3]),
        ERROR,
        "fixed parameter after initialization"
    );
    assert!(
        f.last_text().contains(
            "cannot set 'Ts' (causality=parameter, variability=fixed) in state StepComplete"
        ),
        "{}",
        f.last_text()
    );
}

#[test]
fn rejected_tunables_leave_the_accepted_values_in_force() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.set_reals(&[res.vr("gain")], &[2.0]), OK);
    assert_eq!(f.step(0.0, 1e-3), OK);
    // the model rejects gain = 0 (together with an input in the same call: all or nothing)
    assert_eq!(
        f.set_reals(&[res.vr("u[1]"), res.vr("gain")], &[9.0, 0.0]),
        ERROR
    );
    let e = f.last_text();
    assert!(
        e.contains(
            "parameter 'gain' = 0 must be nonzero; the values accepted before stay in force"
        ),
        "{e}"
    );
    assert_eq!(
        f.reals(&[res.vr("gain"), res.vr("gain2"), res.vr("u[1]")]),
        vec![2.0, 4.0, 0.0]
    );
    // the layer rejects values out of the declared bounds and NaN, naming value and bound
    for (x, msg) in [
        (11.0, "'gain' = 11 is above its maximum 10"),
        (-11.0, "'gain' = -11 is below its minimum -10"),
        (f64::NAN, "'gain' = NaN rejected"),
    ] {
        let g = Fmu::new(api(), &res);
        assert_eq!(g.set_reals(&[res.vr("gain")], &[x]), ERROR);
        assert!(g.last_text().contains(msg), "{}", g.last_text());
        assert_eq!(
            g.setup(0.0, None),
            ERROR,
            "an error leaves the instance in the Error state"
        );
    }
    // rejected at initialization
    let g = Fmu::new(api(), &res);
    assert_eq!(g.set_reals(&[res.vr("gain")], &[0.0]), OK);
    assert_eq!(g.setup(0.0, None), OK);
    assert_eq!(g.enter(), OK);
    assert_eq!(g.exit(), ERROR);
    assert!(
        g.last_text()
            .contains("fmi2ExitInitializationMode: parameter 'gain' = 0 must be nonzero"),
        "{}",
        g.last_text()
    );
}

#[test]
fn unknown_references_wrong_types_null_pointers_and_empty_calls() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    let n = res.table.variables.len() as u32;
    let a = f.api;
    unsafe {
        // nvr = 0 with NULL pointers is a no-op
        assert_eq!(
            (a.get_real)(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!((a.set_real)(f.c, std::ptr::null(), 0, std::ptr::null()), OK);
        assert_eq!(
            (a.get_string)(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
    }
    let g = Fmu::new(api(), &res);
    g.init(0.0);
    assert_eq!(g.get_reals(&[n + 7]).0, ERROR);
    assert!(
        g.last_text()
            .contains(&format!("unknown value reference {}", n + 7)),
        "{}",
        g.last_text()
    );
    let g = Fmu::new(api(), &res);
    g.init(0.0);
    assert_eq!(g.get_reals(&[res.vr("ticks")]).0, ERROR);
    assert!(
        g.last_text()
            .contains("is the Integer variable 'ticks', not a Real variable"),
        "{}",
        g.last_text()
    );
    let g = Fmu::new(api(), &res);
    g.init(0.0);
    let mut x = [0.0];
    assert_eq!(
        unsafe { (a.get_real)(g.c, std::ptr::null(), 1, x.as_mut_ptr()) },
        ERROR
    );
    assert!(g.last_text().contains("vr is NULL with nvr = 1"));
    let g = Fmu::new(api(), &res);
    g.init(0.0);
    let vr = [res.vr("u[1]")];
    assert_eq!(
        unsafe { (a.set_real)(g.c, vr.as_ptr(), 1, std::ptr::null()) },
        ERROR
    );
    assert!(g.last_text().contains("value is NULL with nvr = 1"));
    let g = Fmu::new(api(), &res);
    g.init(0.0);
    let ptrs = [std::ptr::null::<std::ffi::c_char>()];
    let vr = [res.vr("label")];
    assert_eq!(
        unsafe { (a.set_string)(g.c, vr.as_ptr(), 1, ptrs.as_ptr()) },
        ERROR
    );
    assert!(g.last_text().contains("value[0] is NULL"));
    // Booleans: any non-zero is true, read back as 1
    let g = Fmu::new(api(), &res);
    g.init(0.0);
    assert_eq!(g.set_bools(&[res.vr("flag")], &[42]), OK);
    assert_eq!(g.step(0.0, 1e-3), OK);
    assert_eq!(g.get_bools(&[res.vr("flag_out")]).1, vec![1]);
    // a free twice does not crash, and a freed handle answers fmi2Error
    let mut h = Fmu::new(api(), &res);
    let c = h.c;
    h.free();
    unsafe { (a.free_instance)(c) };
    let mut y = 0.0;
    assert_eq!(
        unsafe { (a.get_real)(c, [0u32].as_ptr(), 1, &mut y) },
        ERROR
    );
}

/// An output that initialization computes non-finite (the probe's y0 = gain·offset[1] with
/// offset[1] = inf, which the set call accepts) is refused by fmi2GetReal in initialization mode
/// and by fmi2ExitInitializationMode, as after a step: fmi2Error naming it, and the outputs keep
/// finite values.
#[test]
fn non_finite_initial_outputs_are_refused_like_after_a_step() {
    let res = Resources::probe(1);
    let (offset, y0) = (res.vr("offset[1]"), res.vr("y0"));
    for read_first in [true, false] {
        let f = Fmu::new(api(), &res);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(f.enter(), OK);
        // the largest finite offset times gain 2 overflows (inf itself is above the declared max)
        assert_eq!(f.set_reals(&[res.vr("gain")], &[2.0]), OK);
        assert_eq!(f.set_reals(&[offset], &[f64::MAX]), OK);
        if read_first {
            let (st, _) = f.get_reals(&[y0]);
            assert_eq!(st, ERROR);
            assert!(
                f.last_text().contains(
                    "fmi2GetReal: the initial values give the non-finite output 'y0' = inf"
                ),
                "{}",
                f.last_text()
            );
        } else {
            assert_eq!(f.exit(), ERROR);
            assert!(f.last_text().contains("fmi2ExitInitializationMode: the initial values give the non-finite output 'y0' = inf"), "{}", f.last_text());
        }
        let (st, y) = f.get_reals(&[y0]);
        assert_eq!(st, OK);
        assert!(y[0].is_finite(), "y0 = {} after the refusal", y[0]);
    }
}
