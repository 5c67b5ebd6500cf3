//! The MultiPointImpedance FMUs (planar3 and iiwa14 configurations) through the C ABI: no
//! allocation in the step loop, tunable impedances validated and rolled back, non-finite inputs,
//! parameters rejected at initialization, FMU-state round trips and step-size independence.

#![allow(clippy::type_complexity)] // the case tables read best inline

use tandem::fmi2::exports as abi;
use tandem::fmi2::ffi::{FMI2_CO_SIMULATION, fmi2Component};
use tandem::fmi2::variables::{Causality, Start, VarType};

use crate::common::*;
use crate::gravity_pd::{COUNTING, THREAD_ALLOCATIONS};

fn resources(name: &str, config: &str, urdf: &str) -> Resources {
    let text = std::fs::read_to_string(repo().join("configs").join(config)).unwrap();
    let bytes = std::fs::read(repo().join(urdf)).unwrap();
    Resources::custom(name, &text, &[(urdf, &bytes)])
}

fn planar() -> Resources {
    resources(
        "mp-planar",
        "MultiPointImpedance.toml",
        "models/planar3.urdf",
    )
}

fn iiwa() -> Resources {
    resources(
        "mp-iiwa",
        "MultiPointImpedance_iiwa14.toml",
        "models/iiwa14.urdf",
    )
}

/// Value references of `base[1]..base[n]`.
fn vec_vrs(res: &Resources, base: &str) -> Vec<u32> {
    (1..)
        .map_while(|i| res.table.by_name(&format!("{base}[{i}]")).map(|v| v.vr))
        .collect()
}

fn start_real(res: &Resources, name: &str) -> f64 {
    match &res.table.by_name(name).unwrap().start {
        Some(Start::Real(x)) => *x,
        s => panic!("{name}: start {s:?}"),
    }
}

/// Value references of every output of one type.
fn outputs(res: &Resources, ty: VarType) -> Vec<u32> {
    res.table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == ty)
        .map(|v| v.vr)
        .collect()
}

/// Joint inputs at tick k: a small motion about the start posture (q, q̇).
fn joint_inputs(q0: &[f64], k: usize, h: f64, q: &mut [f64], dq: &mut [f64]) {
    let t = k as f64 * h;
    for i in 0..q0.len() {
        let w = 3.0 + i as f64;
        q[i] = q0[i] + 0.02 * (w * t + i as f64).sin();
        dq[i] = 0.02 * w * (w * t + i as f64).cos();
    }
}

/// Steps `n` communication steps of `h` from step index k0 with the joint inputs above; returns
/// every Real, Integer and Boolean output after each step (Integer/Boolean as f64).
fn drive(f: &Fmu, res: &Resources, k0: usize, n: usize, h: f64) -> Vec<f64> {
    let (qv, dqv) = (vec_vrs(res, "q"), vec_vrs(res, "dq"));
    let q0: Vec<f64> = (1..=qv.len())
        .map(|i| start_real(res, &format!("q[{i}]")))
        .collect();
    let (mut q, mut dq) = (vec![0.0; q0.len()], vec![0.0; q0.len()]);
    let (reals, ints, bools) = (
        outputs(res, VarType::Real),
        outputs(res, VarType::Integer),
        outputs(res, VarType::Boolean),
    );
    let mut out = Vec::new();
    for k in k0..k0 + n {
        joint_inputs(&q0, k, h, &mut q, &mut dq);
        assert_eq!(f.set_reals(&qv, &q), OK);
        assert_eq!(f.set_reals(&dqv, &dq), OK);
        assert_eq!(f.step(k as f64 * h, h), OK, "{:?}", f.errors());
        out.extend(f.reals(&reals));
        out.extend(f.get_ints(&ints).1.iter().map(|&x| x as f64));
        out.extend(f.get_bools(&bools).1.iter().map(|&x| x as f64));
    }
    out
}

/// Allocations counted on this thread during `steps` rounds of SetReal(q, q̇), DoStep and
/// Get(Real, Integer, Boolean outputs), all through the exported `fmi2*` functions, after
/// initialization with the given parameters; and the allocations of one tunable SetReal (a
/// positive control: the layer clones the value store there). Also returns the last outputs.
fn step_loop_allocations(
    res: &Resources,
    steps: usize,
    ints: &[(&str, i32)],
) -> (usize, usize, Vec<f64>) {
    let cb = Callbacks::new();
    let (name, guid, uri) = (cstr("alloc"), cstr(&res.guid), cstr(&res.uri));
    // SAFETY: valid NUL-terminated strings and callbacks that outlive the instance.
    let c: fmi2Component = unsafe {
        abi::fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb.functions,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "{:?}", cb.lines());
    let iv: Vec<u32> = ints.iter().map(|(n, _)| res.vr(n)).collect();
    let ix: Vec<i32> = ints.iter().map(|(_, x)| *x).collect();
    // SAFETY: arrays of the stated lengths, a live instance.
    unsafe {
        assert_eq!(abi::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(abi::fmi2EnterInitializationMode(c), OK);
        assert_eq!(
            abi::fmi2SetInteger(c, iv.as_ptr(), iv.len(), ix.as_ptr()),
            OK
        );
        assert_eq!(abi::fmi2ExitInitializationMode(c), OK, "{:?}", cb.lines());
    }
    let (qv, dqv) = (vec_vrs(res, "q"), vec_vrs(res, "dq"));
    let m = qv.len();
    let inputs: Vec<u32> = qv.iter().chain(&dqv).copied().collect();
    let q0: Vec<f64> = (1..=m)
        .map(|i| start_real(res, &format!("q[{i}]")))
        .collect();
    let (reals, ints, bools) = (
        outputs(res, VarType::Real),
        outputs(res, VarType::Integer),
        outputs(res, VarType::Boolean),
    );
    let mut values = vec![0.0; 2 * m];
    let (mut yr, mut yi, mut yb) = (
        vec![0.0; reals.len()],
        vec![0; ints.len()],
        vec![0; bools.len()],
    );
    let h = 1e-3;
    THREAD_ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    for k in 0..steps {
        let (q, dq) = values.split_at_mut(m);
        joint_inputs(&q0, k, h, q, dq);
        // SAFETY: arrays of the stated lengths, a live instance.
        let s = unsafe {
            [
                abi::fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr()),
                abi::fmi2DoStep(c, k as f64 * h, h, 1),
                abi::fmi2GetReal(c, reals.as_ptr(), reals.len(), yr.as_mut_ptr()),
                abi::fmi2GetInteger(c, ints.as_ptr(), ints.len(), yi.as_mut_ptr()),
                abi::fmi2GetBoolean(c, bools.as_ptr(), bools.len(), yb.as_mut_ptr()),
            ]
        };
        assert!(s == [OK; 5]);
    }
    COUNTING.with(|c| c.set(false));
    let in_loop = THREAD_ALLOCATIONS.with(|n| n.get());
    let kv = [res.vr("ee.stiffness[1,1]")];
    let kx = [start_real(res, "ee.stiffness[1,1]") * 1.1];
    THREAD_ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    // SAFETY: as above.
    let s = unsafe { abi::fmi2SetReal(c, kv.as_ptr(), 1, kx.as_ptr()) };
    COUNTING.with(|c| c.set(false));
    assert_eq!(s, OK, "{:?}", cb.lines());
    let control = THREAD_ALLOCATIONS.with(|n| n.get());
    // SAFETY: frees the instance created above, once.
    unsafe { abi::fmi2FreeInstance(c) };
    let last = yr
        .iter()
        .copied()
        .chain(yi.iter().map(|&x| x as f64))
        .collect();
    (in_loop, control, last)
}

#[test]
fn the_step_loop_allocates_nothing_planar_and_iiwa14() {
    let (p, i) = (planar(), iiwa());
    let cases: [(&str, &Resources, Vec<(&str, i32)>); 5] = [
        ("planar3, paper circle, model source", &p, vec![]),
        (
            "planar3, filtered source",
            &p,
            vec![("acceleration_source", 2)],
        ),
        (
            "planar3, input source",
            &p,
            vec![("acceleration_source", 1)],
        ),
        ("planar3, conventional", &p, vec![("mode", 0)]),
        ("iiwa14, pose + elbow", &i, vec![]),
    ];
    for (name, res, ints) in cases {
        let (allocs, control, last) = step_loop_allocations(res, 2000, &ints);
        eprintln!(
            "{name}: {allocs} allocations in 2000 steps (positive control: {control} in one tunable SetReal)"
        );
        assert_eq!(allocs, 0, "{name}");
        assert!(
            control > 0,
            "{name}: the counter sees allocations on this thread"
        );
        assert!(
            last.iter().all(|x| x.is_finite()) && last.iter().any(|&x| x != 0.0),
            "{name}"
        );
    }
}

/// Instantiates and initializes with Real and Integer parameters; returns the status of
/// ExitInitializationMode.
fn init_with(f: &Fmu, res: &Resources, reals: &[(&str, f64)], ints: &[(&str, i32)]) -> i32 {
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    for (n, x) in reals {
        assert_eq!(
            f.set_reals(&[res.vr(n)], &[*x]),
            OK,
            "{n}: {:?}",
            f.errors()
        );
    }
    for (n, x) in ints {
        assert_eq!(f.set_ints(&[res.vr(n)], &[*x]), OK, "{n}: {:?}", f.errors());
    }
    f.exit()
}

/// The payload of a serialized FMU state without its first byte (the machine state).
fn state_payload(f: &Fmu) -> Vec<u8> {
    let mut s = f.get_state();
    let bytes = f.serialize(s);
    assert_eq!(f.free_state(&mut s), OK);
    bytes[52 + 1..bytes.len() - 32].to_vec()
}

/// A rejected tunable set during stepping: fmi2Error, a message naming the parameter, its value
/// and the bound, the torque unchanged, and the whole instance state (value store and controller,
/// impedances included) equal to that of an instance that never saw the call.
fn rejected(sets: &[(&str, f64)], expect: &[&str]) {
    let res = planar();
    let (a, b) = (Fmu::new(api(), &res), Fmu::new(api(), &res));
    a.init(0.0);
    b.init(0.0);
    drive(&a, &res, 0, 50, 1e-3);
    drive(&b, &res, 0, 50, 1e-3);
    let tau = vec_vrs(&res, "tau");
    let before = a.reals(&tau);
    let vrs: Vec<u32> = sets.iter().map(|(n, _)| res.vr(n)).collect();
    let xs: Vec<f64> = sets.iter().map(|(_, x)| *x).collect();
    let old = a.reals(&vrs);
    assert_eq!(a.set_reals(&vrs, &xs), ERROR, "{sets:?} accepted");
    let text = a.last_text();
    eprintln!("{sets:?}: {text}");
    for e in expect {
        assert!(text.contains(e), "'{e}' missing in: {text}");
    }
    assert!(
        text.contains("the values accepted before stay in force"),
        "{text}"
    );
    assert!(bits_eq(&a.reals(&tau), &before), "torque changed");
    assert!(bits_eq(&a.reals(&vrs), &old), "value store not restored");
    assert_eq!(
        state_payload(&a),
        state_payload(&b),
        "instance state differs from one that never saw {sets:?}"
    );
}

#[test]
fn invalid_impedances_set_during_stepping_are_rejected_and_change_nothing() {
    rejected(
        &[("ee.stiffness[2,2]", -5.0)],
        &["parameter 'ee.stiffness'", "-5", "positive semi-definite"],
    );
    rejected(
        &[("ee.damping[1,2]", 0.3)],
        &["parameter 'ee.damping'", "0.3", "symmetric"],
    );
    rejected(
        &[("ee.inertia[1,1]", 0.0)],
        &["parameter 'ee.inertia'", "positive definite"],
    );
    // a non-finite value is beyond the declared range: refused by the layer at the call
    let res = planar();
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(
        f.set_reals(&[res.vr("ee.stiffness[1,1]")], &[f64::INFINITY]),
        ERROR
    );
    assert!(
        f.last_text()
            .contains("parameter 'ee.stiffness[1,1]' = inf is above its maximum"),
        "{}",
        f.last_text()
    );
    rejected(
        &[("vp.joint3.inertia[2,2]", -0.2)],
        &["parameter 'vp.joint3.inertia'", "-0.2", "semi-definite"],
    );
    // a valid end-effector change and an invalid virtual one in the same call: both refused
    // (the controller's end-effector impedance is rolled back too: the state comparison)
    rejected(
        &[
            ("ee.stiffness[1,1]", 40.0),
            ("vp.joint3.stiffness[2,2]", -1.0),
        ],
        &[
            "parameter 'vp.joint3.stiffness'",
            "-1",
            "vp.joint3.stiffness[2,2] = -1",
        ],
    );
}

#[test]
fn accepted_impedance_changes_take_effect_at_the_next_step() {
    let res = planar();
    let (a, b) = (Fmu::new(api(), &res), Fmu::new(api(), &res));
    // prescribed motion: with d̂ on it would see the whole torque as disturbance and clamp both
    for f in [&a, &b] {
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(f.set_reals(&[res.vr("observer.bandwidth")], &[0.0]), OK);
        assert_eq!(f.enter(), OK);
        assert_eq!(f.exit(), OK, "{:?}", f.errors());
    }
    drive(&a, &res, 0, 50, 1e-3);
    drive(&b, &res, 0, 50, 1e-3);
    let k = [
        res.vr("ee.stiffness[1,1]"),
        res.vr("vp.joint3.stiffness[2,2]"),
    ];
    assert_eq!(a.set_reals(&k, &[40.0, 800.0]), OK, "{:?}", a.errors());
    assert!(
        a.lines()
            .iter()
            .any(|l| l.text.contains("tunable parameters changed"))
    );
    let ya = drive(&a, &res, 50, 1, 1e-3);
    let yb = drive(&b, &res, 50, 1, 1e-3);
    assert!(!bits_eq(&ya, &yb), "the new impedance changes the torque");
    assert_eq!(b.set_reals(&k, &[40.0, 800.0]), OK);
    assert!(bits_eq(
        &drive(&a, &res, 51, 20, 1e-3),
        &drive(&b, &res, 51, 20, 1e-3)
    ));
}

#[test]
fn invalid_parameters_are_rejected_at_exit_initialization_mode() {
    let res = planar();
    let cases: Vec<(Vec<(&str, f64)>, Vec<(&str, i32)>, Vec<&str>)> = vec![
        (
            vec![("ee.inertia[1,1]", 0.0)],
            vec![],
            vec!["parameter 'ee.inertia'", "positive definite"],
        ),
        (
            vec![("ee.stiffness[1,2]", 1.0)],
            vec![],
            vec!["parameter 'ee.stiffness'", "symmetric"],
        ),
        (
            vec![("vp.joint3.damping[2,2]", -1.0)],
            vec![],
            vec!["parameter 'vp.joint3.damping'", "-1", "semi-definite"],
        ),
        (
            vec![("acceleration_cutoff", 600.0)],
            vec![("acceleration_source", 2)],
            vec!["parameter 'acceleration_cutoff' = 600", "Nyquist", "500 Hz"],
        ),
        (
            vec![("tau_max[2]", 0.0)],
            vec![],
            vec!["parameter 'tau_max[2]' = 0 rejected: must be finite and > 0"],
        ),
        (
            vec![("circle.radius", -0.1)],
            vec![],
            vec!["parameter 'circle.radius' = -0.1 rejected"],
        ),
        (
            vec![("circle.duration", 0.0)],
            vec![],
            vec!["parameter 'circle.duration' = 0 rejected"],
        ),
    ];
    for (reals, ints, expect) in cases {
        let f = Fmu::new(api(), &res);
        assert_eq!(
            init_with(&f, &res, &reals, &ints),
            ERROR,
            "{reals:?} {ints:?} accepted"
        );
        let text = f.last_text();
        eprintln!("{reals:?} {ints:?}: {text}");
        assert!(text.starts_with("fmi2ExitInitializationMode: "), "{text}");
        for e in expect {
            assert!(text.contains(e), "'{e}' missing in: {text}");
        }
    }
    // enumerations outside their range are refused by the layer when they are set
    let f = Fmu::new(api(), &res);
    assert_eq!(f.set_ints(&[res.vr("mode")], &[2]), ERROR);
    assert!(
        f.last_text()
            .contains("parameter 'mode' = 2 is above its maximum 1"),
        "{}",
        f.last_text()
    );
    // the iiwa14 configuration has no built-in circle
    let res = iiwa();
    let f = Fmu::new(api(), &res);
    assert!(res.table.by_name("circle.radius").is_none());
    assert_eq!(f.set_ints(&[res.vr("ee_trajectory")], &[2]), ERROR);
    // fixed parameters cannot change after initialization
    let res = planar();
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.set_ints(&[res.vr("mode")], &[0]), ERROR);
    assert!(
        f.last_text().contains("cannot set 'mode'"),
        "{}",
        f.last_text()
    );
}

#[test]
fn a_nan_joint_angle_gives_a_finite_torque_a_fault_output_and_one_log_line() {
    let res = planar();
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    drive(&f, &res, 0, 20, 1e-3);
    let (tau, fault) = (vec_vrs(&res, "tau"), [res.vr("fault")]);
    let held = f.reals(&tau);
    let (q2, dq) = ([res.vr("q[2]")], vec_vrs(&res, "dq"));
    let dq_now = [0.1, -0.2, 0.05];
    assert_eq!(f.set_reals(&dq, &dq_now), OK);
    assert_eq!(
        f.set_reals(&q2, &[f64::NAN]),
        OK,
        "the layer accepts a NaN input; the model's policy handles it"
    );
    assert_eq!(f.step(20e-3, 1e-3), WARNING);
    assert!(
        bits_eq(&f.reals(&tau), &held),
        "held for fault.hold_periods"
    );
    assert_eq!(f.get_ints(&fault).1, vec![1]);
    let fault_lines = |f: &Fmu| {
        f.lines()
            .into_iter()
            .filter(|l| l.text.contains("fault 1"))
            .collect::<Vec<_>>()
    };
    let lines = fault_lines(&f);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!(lines[0].status, WARNING);
    assert!(
        lines[0].text.contains("input 'q' element 2"),
        "{}",
        lines[0].text
    );
    // the fault persists: no new log line, OK status, the torque stays finite and ramps to the
    // safe torque g(q) − D q̇ (planar3 moves in the horizontal plane: g = 0, D = 2 N m s/rad)
    let mut k = 21;
    for _ in 0..120 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK);
        k += 1;
        assert!(f.reals(&tau).iter().all(|x| x.is_finite()));
        assert_eq!(f.get_ints(&fault).1, vec![1]);
    }
    assert_eq!(fault_lines(&f).len(), 1, "logged once, not every step");
    let safe: Vec<f64> = dq_now.iter().map(|v| -2.0 * v).collect();
    let now = f.reals(&tau);
    assert!(
        now.iter().zip(&safe).all(|(a, b)| (a - b).abs() < 1e-12),
        "{now:?} vs {safe:?}"
    );
    // valid again: the law resumes and says so
    assert_eq!(f.set_reals(&q2, &[start_real(&res, "q[2]")]), OK);
    assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK);
    assert_eq!(f.get_ints(&fault).1, vec![0]);
    assert!(
        f.lines()
            .iter()
            .any(|l| l.text.contains("inputs valid again"))
    );
    // an infinite external force is the same fault, naming its input
    assert_eq!(f.set_reals(&[res.vr("ee.force[1]")], &[f64::INFINITY]), OK);
    assert_eq!(f.step((k + 1) as f64 * 1e-3, 1e-3), WARNING);
    assert!(
        f.last_text().contains("input 'ee_wrench' element 1"),
        "{}",
        f.last_text()
    );
    assert!(f.reals(&tau).iter().all(|x| x.is_finite()));
    // a desired trajectory input is checked when it is used (ee_trajectory = 0)
    let g = Fmu::new(api(), &res);
    assert_eq!(init_with(&g, &res, &[], &[("ee_trajectory", 0)]), OK);
    assert_eq!(g.set_reals(&[res.vr("ee.x_d[2]")], &[f64::NAN]), OK);
    assert_eq!(g.step(0.0, 1e-3), WARNING);
    assert!(
        g.last_text().contains("input 'x_d' element 2"),
        "{}",
        g.last_text()
    );
    assert_eq!(g.get_ints(&fault).1, vec![1]);
    assert!(g.reals(&tau).iter().all(|x| x.is_finite()));
}

#[test]
fn fmu_state_round_trips_continue_bit_identically() {
    for (name, res, ints) in [
        (
            "planar3, filtered source",
            planar(),
            vec![("acceleration_source", 2)],
        ),
        ("planar3, model source", planar(), vec![]),
        ("iiwa14", iiwa(), vec![]),
    ] {
        let f = Fmu::new(api(), &res);
        assert_eq!(init_with(&f, &res, &[], &ints), OK, "{:?}", f.errors());
        drive(&f, &res, 0, 30, 1e-3);
        let s = f.get_state();
        let bytes = f.serialize(s);
        let a = drive(&f, &res, 30, 40, 1e-3);
        assert_eq!(f.set_state(s), OK, "{:?}", f.errors());
        let b = drive(&f, &res, 30, 40, 1e-3);
        assert!(
            bits_eq(&a, &b),
            "{name}: continuation after SetFMUstate differs"
        );
        // a fresh instance (default parameters, not initialized) continues from the bytes
        let g = Fmu::new(api(), &res);
        let (st, restored) = g.deserialize(&bytes);
        assert_eq!(st, OK, "{:?}", g.errors());
        assert_eq!(g.set_state(restored), OK, "{:?}", g.errors());
        let c = drive(&g, &res, 30, 40, 1e-3);
        assert!(bits_eq(&a, &c), "{name}: deserialized continuation differs");
        eprintln!(
            "{name}: {} state bytes, 40 steps bit-identical after SetFMUstate and after DeSerialize",
            bytes.len()
        );
    }
}

/// canHandleVariableCommunicationStepSize: with inputs that change every 4 ms, any split of the
/// 4 ms blocks into communication steps gives bit-identical outputs at the block ends.
#[test]
fn outputs_do_not_depend_on_how_time_is_split_into_steps() {
    let res = planar();
    let run = |pattern: &[&[f64]]| {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        let (qv, dqv) = (vec_vrs(&res, "q"), vec_vrs(&res, "dq"));
        let q0: Vec<f64> = (1..=3)
            .map(|i| start_real(&res, &format!("q[{i}]")))
            .collect();
        let (mut q, mut dq) = (vec![0.0; 3], vec![0.0; 3]);
        let reals = outputs(&res, VarType::Real);
        let mut t = 0.0;
        let mut out = Vec::new();
        for block in 0..60 {
            for &h in pattern[block % pattern.len()] {
                joint_inputs(&q0, block, 4e-3, &mut q, &mut dq);
                assert_eq!(f.set_reals(&qv, &q), OK);
                assert_eq!(f.set_reals(&dqv, &dq), OK);
                assert_eq!(f.step(t, h), OK, "{:?}", f.errors());
                t += h;
            }
            out.extend(f.reals(&reals));
        }
        out
    };
    let fixed = run(&[&[1e-3; 4]]);
    let varied = run(&[
        &[0.5e-3; 8],
        &[4e-3],
        &[2e-3, 2e-3],
        &[3e-3, 1e-3],
        &[0.3e-3, 1.7e-3, 2e-3],
    ]);
    assert!(bits_eq(&fixed, &varied));
}

#[test]
fn iiwa14_variables_carry_the_units_of_the_pose_task() {
    let res = iiwa();
    let unit = |n: &str| res.table.by_name(n).unwrap_or_else(|| panic!("{n}")).unit;
    assert_eq!(vec_vrs(&res, "q").len(), 7);
    assert_eq!(unit("ee.x[1]"), Some("m"));
    assert_eq!(unit("ee.x[6]"), Some("rad"));
    assert_eq!(unit("ee.dx_d[4]"), Some("rad/s"));
    assert_eq!(unit("ee.inertia[1,1]"), Some("kg"));
    assert_eq!(unit("ee.inertia[5,5]"), Some("kg.m2"));
    assert_eq!(unit("ee.stiffness[4,1]"), Some("N"), "moment per metre");
    assert_eq!(
        unit("ee.stiffness[1,4]"),
        None,
        "N/rad is not a declared unit; the description says it"
    );
    assert!(
        res.table
            .by_name("ee.stiffness[1,4]")
            .unwrap()
            .description
            .contains("N/rad")
    );
    assert_eq!(unit("vp.elbow.stiffness[1,1]"), Some("N/m"));
    assert_eq!(unit("vp.elbow.force[2]"), Some("N"));
    // one virtual row: J_c is 7 x 7, the non-singular class, in the first step
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    drive(&f, &res, 0, 3, 1e-3);
    assert_eq!(
        f.get_ints(&[res.vr("rank_class"), res.vr("jc_rank")]).1,
        vec![2, 7]
    );
}

/// Steps `n` periods with force inputs sign · (a varying F on ee.force, ee.moment and
/// vp.joint3.force) and `*.sensor.negate` = `negate` set in initialization (None: the config's
/// value); returns the outputs after every step.
fn run_forces(res: &Resources, negate: Option<bool>, sign: f64, n: usize) -> Vec<f64> {
    let f = Fmu::new(api(), res);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    if let Some(neg) = negate {
        let flags = [
            res.vr("ee.sensor.negate"),
            res.vr("vp.joint3.sensor.negate"),
        ];
        assert_eq!(
            f.set_bools(&flags, &[neg as i32; 2]),
            OK,
            "{:?}",
            f.errors()
        );
    }
    assert_eq!(f.exit(), OK, "{:?}", f.errors());
    let vrs: Vec<u32> = ["ee.force", "ee.moment", "vp.joint3.force"]
        .iter()
        .flat_map(|b| vec_vrs(res, b))
        .collect();
    assert_eq!(vrs.len(), 9);
    let h = 1e-3;
    let mut out = Vec::new();
    for k in 0..n {
        let t = k as f64 * h;
        let x: Vec<f64> = (0..9)
            .map(|i| sign * (1.0 + 0.3 * i as f64) * (7.0 * t + i as f64).sin())
            .collect();
        assert_eq!(f.set_reals(&vrs, &x), OK);
        out.extend(drive(&f, res, k, 1, h));
    }
    assert!(out.iter().all(|x| x.is_finite()));
    out
}

#[test]
fn sensor_negate_reads_the_force_inputs_as_the_robots_force_on_its_environment() {
    let res = planar();
    for name in ["ee.sensor.negate", "vp.joint3.sensor.negate"] {
        let v = res.table.by_name(name).unwrap();
        assert_eq!(
            v.start,
            Some(Start::Boolean(false)),
            "{name}: default is the external force"
        );
    }
    let n = 300;
    let external = run_forces(&res, Some(false), 1.0, n);
    assert!(
        bits_eq(&external, &run_forces(&res, None, 1.0, n)),
        "false is the default"
    );
    let flipped = run_forces(&res, Some(true), -1.0, n);
    assert!(
        bits_eq(&external, &flipped),
        "negate with −F steps as the default with F"
    );
    let same_sign = run_forces(&res, Some(true), 1.0, n);
    assert!(!bits_eq(&external, &same_sign), "negate with +F differs");
    let tau = vec_vrs(&res, "tau").len();
    assert!(
        external
            .iter()
            .zip(&same_sign)
            .filter(|(a, b)| a != b)
            .count()
            > n * tau / 2
    );
    // the config keys `[end_effector] sensor.negate` and `[[virtual_points]] sensor.negate`
    let text = std::fs::read_to_string(repo().join("configs/MultiPointImpedance.toml")).unwrap();
    let text = text
        .replace("[task]", "sensor = { negate = true }\n\n[task]")
        .replace(
            "stiffness = { diag = [0.0, 500.0] } }",
            "stiffness = { diag = [0.0, 500.0] } }\nsensor = { negate = true }",
        );
    let urdf = std::fs::read(repo().join("models/planar3.urdf")).unwrap();
    let keyed = Resources::custom("mp-planar-negate", &text, &[("models/planar3.urdf", &urdf)]);
    for name in ["ee.sensor.negate", "vp.joint3.sensor.negate"] {
        let v = keyed.table.by_name(name).unwrap();
        assert_eq!(
            v.start,
            Some(Start::Boolean(true)),
            "{name}: start from the config"
        );
    }
    assert!(bits_eq(&external, &run_forces(&keyed, None, -1.0, n)));
}

/// control_period is declared ≥ 1 µs (before: min 0, so 5e-324 passed the set call and
/// initialization and the next fmi2DoStep failed): a smaller value is refused at the call.
#[test]
fn control_period_below_one_microsecond_is_refused_when_set() {
    let res = planar();
    for bad in [0.0, 5e-324, 1e-7] {
        let f = Fmu::new(api(), &res);
        assert_eq!(
            f.set_reals(&[res.vr("control_period")], &[bad]),
            ERROR,
            "{bad}"
        );
        assert!(
            f.last_text().contains("is below its minimum 0.000001"),
            "{}",
            f.last_text()
        );
    }
}
