//! Parameter validation, runtime tuning, the fault policy and save/load continuation.

use super::common::*;
use nalgebra::{DMatrix, DVector};
use tandem::control::multi_point::*;

fn expect_rejected(cfg: &MultiPointConfig, parameter: &str, bound_words: &str) {
    match MultiPointController::new(cfg, &repo()) {
        Ok(_) => panic!("{parameter}: accepted"),
        Err(e) => {
            let msg = e.to_string();
            eprintln!("rejected: {msg}");
            match &e {
                MultiPointError::Parameter {
                    parameter: p,
                    value,
                    bound,
                } => {
                    assert!(p.contains(parameter), "{msg}");
                    assert!(!value.is_empty(), "{msg}");
                    assert!(bound.contains(bound_words), "{msg}");
                }
                other => panic!("{parameter}: wrong error kind {other:?}"),
            }
        }
    }
}

#[test]
fn invalid_parameters_are_rejected_with_name_value_and_bound() {
    let base = config("MultiPointImpedance.toml");
    let mut c = base.clone();
    c.control_period = 0.0;
    expect_rejected(&c, "control_period", "> 0");
    c.control_period = -1e-3;
    expect_rejected(&c, "control_period", "> 0");
    c.control_period = f64::NAN;
    expect_rejected(&c, "control_period", "finite");
    let mut c = base.clone();
    c.end_effector_impedance.stiffness = MatrixSpec::Rows(vec![vec![32.25, 1.0], vec![0.0, 5.0]]);
    expect_rejected(&c, "end_effector_impedance.stiffness", "symmetric");
    let mut c = base.clone();
    c.end_effector_impedance.damping = MatrixSpec::Diagonal {
        diag: vec![1.25, -2.0],
    };
    expect_rejected(
        &c,
        "end_effector_impedance.damping",
        "positive semi-definite",
    );
    let mut c = base.clone();
    c.end_effector_impedance.inertia = MatrixSpec::Diagonal {
        diag: vec![13.5e-3, 0.0],
    };
    expect_rejected(&c, "end_effector_impedance.inertia", "positive definite");
    let mut c = base.clone();
    c.end_effector_impedance.inertia = MatrixSpec::Diagonal {
        diag: vec![13.5e-3, 0.2, 1.0],
    };
    expect_rejected(&c, "end_effector_impedance.inertia", "2 diagonal entries");
    let mut c = base.clone();
    c.virtual_points[0].impedance.inertia = MatrixSpec::Diagonal {
        diag: vec![0.0, -0.2],
    };
    expect_rejected(
        &c,
        "virtual_points[0] (joint3).impedance.inertia",
        "positive semi-definite",
    );
    let mut c = base.clone();
    c.virtual_points[0].impedance.stiffness =
        MatrixSpec::Rows(vec![vec![1.0, 3.0], vec![3.0, 1.0]]);
    expect_rejected(
        &c,
        "virtual_points[0] (joint3).impedance.stiffness",
        "positive semi-definite",
    );
    let mut c = base.clone();
    c.virtual_points[0].frame = "no_such_link".into();
    expect_rejected(&c, "virtual_points[0] (joint3).frame", "frame");
    let mut c = base.clone();
    c.virtual_points[0].directions = vec![
        DirectionSpec::Axis("x".into()),
        DirectionSpec::Vector([1.0, 1.0, 0.0]),
    ];
    expect_rejected(&c, "directions[1]", "orthogonal");
    let mut c = base.clone();
    c.acceleration_source = AccelerationSource::Filtered { cutoff_hz: 600.0 };
    expect_rejected(&c, "acceleration_source.cutoff_hz", "Nyquist");
    let mut c = base.clone();
    c.limits.torque = Some(vec![100.0, 0.0, 100.0]);
    expect_rejected(&c, "limits.torque[1]", "> 0");
    let mut c = base.clone();
    c.urdf = "../../etc/passwd".into();
    expect_rejected(&c, "urdf", "inside the resources folder");
    let mut c = base.clone();
    c.task = TaskConfig::Cartesian {
        directions: vec![
            DirectionSpec::Axis("x".into()),
            DirectionSpec::Axis("y".into()),
        ],
    };
    expect_rejected(&c, "trajectory.end_effector.kind", "polar");
    // unknown keys and malformed TOML
    assert!(matches!(
        MultiPointConfig::from_toml_str("urdf = 3"),
        Err(MultiPointError::Toml(_))
    ));
    let text = std::fs::read_to_string(repo().join("configs/MultiPointImpedance.toml")).unwrap();
    assert!(MultiPointConfig::from_toml_str(&format!("{text}\nstifness = 3\n")).is_err());
    // both shipped configurations are valid
    controller(&base);
    controller(&config("MultiPointImpedance_iiwa14.toml"));
}

/// Rejected tunables leave the accepted values in force: the torque afterwards is bit-identical
/// to that of a controller that never saw the bad value.
#[test]
fn rejected_tunables_keep_the_old_values() {
    let cfg = config("MultiPointImpedance.toml");
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut a = controller(&cfg);
    let mut b = controller(&cfg);
    let mut inp = Inputs::new(&a);
    let (mut oa, mut ob) = (Outputs::new(&a), Outputs::new(&b));
    inp.q.copy_from_slice(&q0);
    inp.dq.copy_from_slice(&[0.1, -0.2, 0.3]);
    let good = a.end_effector_impedance().clone();
    let mut bad = good.clone();
    bad.stiffness[(0, 1)] = 1.0; // not symmetric
    let e = a.set_end_effector_impedance(&bad).unwrap_err();
    eprintln!("{e}");
    assert!(e.to_string().contains("end_effector_impedance.stiffness"));
    let mut bad = good.clone();
    bad.inertia[(1, 1)] = -0.2;
    assert!(
        a.set_end_effector_impedance(&bad)
            .unwrap_err()
            .to_string()
            .contains("positive definite")
    );
    let mut badv = a.virtual_impedance(0).unwrap().clone();
    badv.damping[(1, 1)] = f64::NAN;
    assert!(
        a.set_virtual_impedance(0, &badv)
            .unwrap_err()
            .to_string()
            .contains("finite")
    );
    assert!(a.set_virtual_impedance(3, &badv).is_err());
    assert_eq!(a.end_effector_impedance(), &good);
    for k in 0..50 {
        inp.time = k as f64 * 1e-3;
        a.step(&inp, &mut oa);
        b.step(&inp, &mut ob);
        assert_eq!(oa.tau.as_slice(), ob.tau.as_slice());
    }
    // an accepted change takes effect
    let mut stiffer = good.clone();
    stiffer.stiffness *= 2.0;
    a.set_end_effector_impedance(&stiffer).unwrap();
    inp.time = 0.06;
    a.step(&inp, &mut oa);
    b.step(&inp, &mut ob);
    assert_ne!(oa.tau.as_slice(), ob.tau.as_slice());
}

/// NaN in q at step 100: the last valid torque is held for hold_periods, then ramped to
/// g(q) − D q̇ over ramp_periods; finite and within limits throughout; one FaultRaised event,
/// one FaultCleared when the input is valid again. Same for q far out of range and a NaN force.
#[test]
fn fault_policy_hold_ramp_recover() {
    let mut cfg = config("MultiPointImpedance_iiwa14.toml");
    cfg.fault.hold_periods = 5;
    cfg.fault.ramp_periods = 20;
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut sim = Sim::new(&cfg, &q0);
    let loads = no_loads(1);
    let recs = sim.run(100, &loads, &mut no_inputs());
    let held = recs.last().unwrap().tau.clone();
    let mut ctrl = sim.ctrl.clone();
    let mut inp = sim.inp.clone();
    let mut out = Outputs::new(&ctrl);
    let q_valid = inp.q.clone();
    inp.q[3] = f64::NAN;
    let mut events = vec![];
    let mut taus = vec![];
    for _ in 0..40 {
        ctrl.step(&inp, &mut out);
        events.extend(out.events.iter().copied());
        assert!(out.tau.iter().all(|t| t.is_finite()));
        assert!(
            out.tau
                .iter()
                .zip(ctrl.torque_limits().iter())
                .all(|(t, l)| t.abs() <= *l)
        );
        assert_eq!(out.fault, FaultCode::NonFiniteInput);
        taus.push(out.tau.clone());
    }
    assert_eq!(
        events,
        vec![ControllerEvent::FaultRaised(FaultInfo {
            code: FaultCode::NonFiniteInput,
            input: "q",
            index: 3
        })]
    );
    for k in 0..5 {
        assert_eq!(taus[k], held, "hold period {k}");
    }
    // safe torque: gravity at the last valid q (q is NaN) minus D q̇
    let mut model_data = tandem::dynamics::Data::new(ctrl.model());
    let g = tandem::dynamics::gravity(ctrl.model(), &mut model_data, q_valid.as_slice()).clone();
    let safe = &g - &inp.dq * cfg.fault.joint_damping;
    for k in 5..25 {
        let alpha = (k - 5 + 1) as f64 / 20.0;
        let want = &held * (1.0 - alpha) + &safe * alpha;
        assert!((&taus[k] - want).amax() < 1e-12, "ramp step {k}");
    }
    for k in 25..40 {
        assert!((&taus[k] - &safe).amax() < 1e-12);
    }
    // recovery
    inp.q.copy_from(&q_valid);
    ctrl.step(&inp, &mut out);
    assert_eq!(out.fault, FaultCode::None);
    assert_eq!(
        out.events.iter().copied().collect::<Vec<_>>(),
        vec![ControllerEvent::FaultCleared]
    );
    // absurd q: far beyond the URDF limit (current q is finite, so g is taken there)
    inp.q[1] = 3.5;
    ctrl.step(&inp, &mut out);
    assert_eq!(out.fault, FaultCode::JointPositionOutOfRange);
    assert!(matches!(
        out.events.iter().next(),
        Some(ControllerEvent::FaultRaised(FaultInfo {
            input: "q",
            index: 1,
            ..
        }))
    ));
    inp.q.copy_from(&q_valid);
    ctrl.step(&inp, &mut out);
    // NaN in a virtual force and Inf in q̇ are caught too
    inp.virtual_forces[0][1] = f64::NAN;
    ctrl.step(&inp, &mut out);
    assert_eq!(out.fault, FaultCode::NonFiniteInput);
    inp.virtual_forces[0][1] = 0.0;
    inp.dq[0] = f64::INFINITY;
    ctrl.step(&inp, &mut out);
    assert_eq!(out.fault, FaultCode::NonFiniteInput);
    assert!(out.tau.iter().all(|t| t.is_finite()));
    // inputs of the wrong size: a fault, not a panic
    let mut short = inp.clone();
    short.q = DVector::zeros(3);
    ctrl.step(&short, &mut out);
    assert_eq!(out.fault, FaultCode::InputSize);
    assert!(out.tau.iter().all(|t| t.is_finite()));
    // a fault on the very first step (nothing valid yet): zero held, then the ramp
    let mut fresh = controller(&cfg);
    let mut inp2 = Inputs::new(&fresh);
    inp2.q[0] = f64::NAN;
    let mut o2 = Outputs::new(&fresh);
    fresh.step(&inp2, &mut o2);
    assert!(o2.tau.iter().all(|t| *t == 0.0));
}

/// Non-finite values in inputs the configuration does not read (q̈ with the model source, the
/// desired trajectories with built-in ones) are not faults and leave τ bit-identical; several bad
/// inputs at once report the first in the documented order (time, q, q̇, wrench, virtual forces),
/// its first bad element, and a finite out-of-range q after them.
#[test]
fn non_finite_detection_reads_only_used_inputs_in_order() {
    let cfg = config("MultiPointImpedance.toml");
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut sim = Sim::new(&cfg, &q0);
    sim.run(20, &no_loads(1), &mut no_inputs());
    let (ctrl0, inp0) = (sim.ctrl.clone(), sim.inp.clone());
    let step = |inp: &Inputs| {
        let mut c = ctrl0.clone();
        let mut o = Outputs::new(&c);
        c.step(inp, &mut o);
        let first = o.events.iter().find_map(|e| match e {
            ControllerEvent::FaultRaised(f) => Some(*f),
            _ => None,
        });
        (o.tau.clone(), o.fault, first)
    };
    let (tau_clean, fault_clean, _) = step(&inp0);
    assert_eq!(fault_clean, FaultCode::None);
    let mut unread = inp0.clone();
    unread.ddq[1] = f64::NAN;
    unread.x_d[0] = f64::INFINITY;
    unread.dx_d[1] = f64::NAN;
    unread.xv_d[0] = f64::NEG_INFINITY;
    unread.ddxv_d[1] = f64::NAN;
    let (tau_unread, fault_unread, _) = step(&unread);
    assert_eq!(fault_unread, FaultCode::None);
    assert_eq!(tau_unread.as_slice(), tau_clean.as_slice());
    let nonfinite = |input, index| {
        Some(FaultInfo {
            code: FaultCode::NonFiniteInput,
            input,
            index,
        })
    };
    let mut bad = unread.clone();
    bad.virtual_forces[0][2] = f64::NAN;
    assert_eq!(step(&bad).2, nonfinite("virtual_forces", 2));
    bad.ee_wrench[4] = f64::INFINITY;
    assert_eq!(step(&bad).2, nonfinite("ee_wrench", 4));
    bad.dq[2] = f64::NAN;
    bad.dq[1] = f64::NAN;
    assert_eq!(step(&bad).2, nonfinite("dq", 1));
    bad.q[2] = f64::NAN;
    assert_eq!(step(&bad).2, nonfinite("q", 2));
    bad.time = f64::NAN;
    assert_eq!(step(&bad).2, nonfinite("time", 0));
    // finite but out of range after a non-finite unread input: the range fault
    let mut range = unread.clone();
    range.q[0] = 50.0;
    assert_eq!(
        step(&range).2,
        Some(FaultInfo {
            code: FaultCode::JointPositionOutOfRange,
            input: "q",
            index: 0
        })
    );
}

/// save_state at step 500, continue; a fresh controller loading that state continues
/// bit-identically (every source, with the filter and the hold targets in the state).
#[test]
fn save_load_continuation_is_bit_identical() {
    for src in [
        AccelerationSource::Model,
        AccelerationSource::Filtered { cutoff_hz: 200.0 },
        AccelerationSource::Input,
    ] {
        let mut cfg = config("MultiPointImpedance.toml");
        cfg.acceleration_source = src;
        let q0 = cfg.initial_posture.clone().unwrap();
        let mut sim = Sim::new(&cfg, &q0);
        let loads = no_loads(1);
        sim.run(500, &loads, &mut no_inputs());
        let mut bytes = Vec::new();
        sim.ctrl.save_state(&mut bytes);
        let mut restored = controller(&cfg);
        restored.load_state(&bytes).unwrap();
        assert_eq!(restored.steps(), 500);
        let mut out_r = Outputs::new(&restored);
        for _ in 0..300 {
            sim.step(&loads, &mut no_inputs());
            restored.step(&sim.inp, &mut out_r);
            assert_eq!(
                sim.out
                    .tau
                    .as_slice()
                    .iter()
                    .map(|x| x.to_bits())
                    .collect::<Vec<_>>(),
                out_r.tau.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                "{src:?}"
            );
        }
    }
    // impedances travel with the state
    let cfg = config("MultiPointImpedance.toml");
    let mut a = controller(&cfg);
    let mut imp = a.end_effector_impedance().clone();
    imp.stiffness *= 3.0;
    a.set_end_effector_impedance(&imp).unwrap();
    let mut bytes = Vec::new();
    a.save_state(&mut bytes);
    let mut b = controller(&cfg);
    b.load_state(&bytes).unwrap();
    assert_eq!(b.end_effector_impedance(), &imp);
}

/// Truncated, corrupted or foreign states are refused and leave the controller unchanged.
#[test]
fn bad_states_are_rejected() {
    let cfg = config("MultiPointImpedance.toml");
    let mut a = controller(&cfg);
    let mut bytes = Vec::new();
    a.save_state(&mut bytes);
    let before = {
        let mut v = Vec::new();
        a.save_state(&mut v);
        v
    };
    for n in [0, 4, 8, 20, bytes.len() - 1] {
        assert!(a.load_state(&bytes[..n]).is_err(), "truncated to {n}");
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(a.load_state(&longer).is_err());
    let mut bad = bytes.clone();
    bad[0] ^= 1;
    assert!(a.load_state(&bad).is_err());
    // a state of another configuration (iiwa14: 7 joints)
    let iiwa = controller(&config("MultiPointImpedance_iiwa14.toml"));
    let mut other = Vec::new();
    iiwa.save_state(&mut other);
    let e = a.load_state(&other).unwrap_err();
    assert!(e.to_string().contains("joints"), "{e}");
    // a non-positive-definite inertia smuggled into the state bytes: the last matrix entries are
    // the virtual stiffness; the end-effector inertia starts after the run state
    let mut smuggled = bytes.clone();
    let n = smuggled.len();
    // virtual point: inertia, damping, stiffness (2x2 each) at the end; put -1 in K_v(0,0)
    let k00 = n - 4 * 8;
    smuggled[k00..k00 + 8].copy_from_slice(&(-1.0f64).to_bits().to_le_bytes());
    let e = a.load_state(&smuggled).unwrap_err();
    assert!(e.to_string().contains("stiffness"), "{e}");
    let mut after = Vec::new();
    a.save_state(&mut after);
    assert_eq!(before, after);
    // random garbage never panics
    let mut rng = Rng(99);
    for _ in 0..2000 {
        let mut g = bytes.clone();
        let i = (rng.uniform(0.0, g.len() as f64) as usize).min(g.len() - 1);
        g[i] = rng.uniform(0.0, 256.0) as u8;
        let _ = a.load_state(&g);
    }
    let _ = (DVector::<f64>::zeros(1), DMatrix::<f64>::zeros(1, 1));
}

/// With q̈ and both desired trajectories read from the inputs, a non-finite value in any of them
/// is a fault that names it: the finiteness pass covers every input this configuration reads.
#[test]
fn non_finite_detection_covers_the_inputs_the_configuration_reads() {
    let mut cfg = config("MultiPointImpedance.toml");
    cfg.acceleration_source = AccelerationSource::Input;
    cfg.trajectory.end_effector = EndEffectorTrajectory::Input;
    cfg.trajectory.virtual_points = VirtualTrajectory::Input;
    let q0 = cfg.initial_posture.clone().unwrap();
    let sim = Sim::new(&cfg, &q0);
    let mut clean = Inputs::new(&sim.ctrl);
    clean.q.copy_from(&sim.q);
    // desired = the arm's own task and virtual-point coordinates at rest
    let mut probe = sim.ctrl.clone();
    let mut o = Outputs::new(&probe);
    probe.step(&clean, &mut o);
    clean.x_d.copy_from(&o.x);
    clean.xv_d.copy_from(&o.x_v);
    let step = |inp: &Inputs| {
        let mut c = sim.ctrl.clone();
        let mut o = Outputs::new(&c);
        c.step(inp, &mut o);
        o.events.iter().find_map(|e| match e {
            ControllerEvent::FaultRaised(f) => Some(*f),
            _ => None,
        })
    };
    assert_eq!(step(&clean), None);
    let cases: [(&str, usize, fn(&mut Inputs)); 7] = [
        ("ddq", 1, |i| i.ddq[1] = f64::NAN),
        ("x_d", 0, |i| i.x_d[0] = f64::INFINITY),
        ("dx_d", 1, |i| i.dx_d[1] = f64::NAN),
        ("ddx_d", 0, |i| i.ddx_d[0] = f64::NEG_INFINITY),
        ("xv_d", 1, |i| i.xv_d[1] = f64::NAN),
        ("dxv_d", 0, |i| i.dxv_d[0] = f64::INFINITY),
        ("ddxv_d", 1, |i| i.ddxv_d[1] = f64::NAN),
    ];
    for (input, index, spoil) in cases {
        let mut bad = clean.clone();
        spoil(&mut bad);
        let expected = FaultInfo {
            code: FaultCode::NonFiniteInput,
            input,
            index,
        };
        assert_eq!(step(&bad), Some(expected), "{input}");
    }
}

/// With the end-effector force from the joint torques (the plant's τ_J: the torque held, no
/// friction), save_state at step 500 and a fresh controller loading it continue bit-identically:
/// the external-torque observer and its tare travel with the state.
#[test]
fn joint_torque_source_continues_bit_identically_from_a_state() {
    let mut cfg = config("MultiPointImpedance.toml");
    cfg.end_effector.sensor.source = tandem::control::joint_torque::WrenchSource::JointTorque;
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut sim = Sim::new(&cfg, &q0);
    let loads = no_loads(1);
    let step = |sim: &mut Sim| {
        let held = sim.out.tau.clone();
        sim.step(&loads, &mut |_, inp: &mut Inputs| {
            inp.joint_torque.copy_from(&held);
            inp.ee_wrench = [f64::NAN; 6];
        })
    };
    for _ in 0..500 {
        let r = step(&mut sim);
        assert_eq!(r.fault, FaultCode::None);
    }
    let mut bytes = Vec::new();
    sim.ctrl.save_state(&mut bytes);
    let mut restored = controller(&cfg);
    restored.load_state(&bytes).unwrap();
    let mut out_r = Outputs::new(&restored);
    for _ in 0..300 {
        step(&mut sim);
        restored.step(&sim.inp, &mut out_r);
        let bits = |v: &DVector<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&sim.out.tau), bits(&out_r.tau));
    }
}
