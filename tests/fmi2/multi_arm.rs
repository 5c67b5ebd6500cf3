//! The MultiArmImpedance FMU (the cooperative impedance controller) through the C ABI, closed
//! loop with the MultiArmPlant FMU wired by variable name (the controller's inputs are the
//! plant's outputs and vice versa): no allocation in SetReal + DoStep + GetReal, non-finite
//! inputs, invalid parameters (tunable and fixed), FMU-state round trips.

use tandem::fmi2::Status;
use tandem::fmi2::ffi::FMI2_CO_SIMULATION;
use tandem::fmi2::instance::{Instance, InstantiateArgs};
use tandem::fmi2::state_machine::Call;
use tandem::fmi2::variables::Causality;
use tandem::fmus::REGISTRY;

use crate::common::*;
use crate::gravity_pd::{COUNTING, THREAD_ALLOCATIONS};

const H: f64 = 1e-3;
// status bits of the controller (tandem::control::multi_arm::status)
const FAULT_ACTIVE: i32 = 1;
const NONFINITE_STATE: i32 = 2;

fn resources(name: &str, config: &str) -> Resources {
    let text = std::fs::read_to_string(repo().join(config)).unwrap();
    let urdf = std::fs::read(repo().join("models/iiwa14.urdf")).unwrap();
    Resources::custom(name, &text, &[("models/iiwa14.urdf", &urdf)])
}

fn controller_resources() -> Resources {
    resources("multiarm", "configs/MultiArmImpedance.toml")
}

fn plant_resources() -> Resources {
    resources("multiarm-plant", "configs/MultiArmPlant.toml")
}

/// Value references of the wiring: plant outputs → controller inputs, controller τ → plant τ.
struct Wiring {
    plant_out: Vec<u32>,
    ctrl_in: Vec<u32>,
    ctrl_tau: Vec<u32>,
    plant_tau: Vec<u32>,
}

fn element_names(res: &Resources, base: &str) -> Vec<String> {
    let pre = format!("{base}[");
    res.table
        .variables
        .iter()
        .filter(|v| v.name.starts_with(&pre))
        .map(|v| v.name.clone())
        .collect()
}

fn wiring(ctrl: &Resources, plant: &Resources) -> Wiring {
    let mut w = Wiring {
        plant_out: vec![],
        ctrl_in: vec![],
        ctrl_tau: vec![],
        plant_tau: vec![],
    };
    for k in 1..=2 {
        for base in ["q", "dq", "ft.force", "ft.torque"] {
            for name in element_names(ctrl, &format!("arm{k}.{base}")) {
                w.ctrl_in.push(ctrl.vr(&name));
                w.plant_out.push(plant.vr(&name));
            }
        }
        for name in element_names(ctrl, &format!("arm{k}.tau")) {
            w.ctrl_tau.push(ctrl.vr(&name));
            w.plant_tau.push(plant.vr(&name));
        }
    }
    w
}

/// Controller and plant instances through the C ABI, initialised at t = 0.
struct Loop<'a> {
    ctrl: Fmu<'a>,
    plant: Fmu<'a>,
    w: Wiring,
    t: f64,
}

impl<'a> Loop<'a> {
    fn new(c: &Resources, p: &Resources, params: &[(&str, f64)]) -> Loop<'a> {
        let ctrl = Fmu::new(api(), c);
        let plant = Fmu::new(api(), p);
        assert_eq!(ctrl.setup(0.0, None), OK);
        assert_eq!(ctrl.enter(), OK);
        for (name, x) in params {
            assert_eq!(ctrl.set_reals(&[c.vr(name)], &[*x]), OK, "{name}");
        }
        assert_eq!(ctrl.exit(), OK, "{:?}", ctrl.errors());
        plant.init(0.0);
        Loop {
            ctrl,
            plant,
            w: wiring(c, p),
            t: 0.0,
        }
    }

    /// One communication step; `tamper` may change the controller's inputs. Returns the
    /// controller's DoStep status and its torques.
    fn step(&mut self, tamper: impl Fn(&mut [f64])) -> (i32, Vec<f64>) {
        let mut y = self.plant.reals(&self.w.plant_out);
        tamper(&mut y);
        assert_eq!(self.ctrl.set_reals(&self.w.ctrl_in, &y), OK);
        let st = self.ctrl.step(self.t, H);
        let tau = self.ctrl.reals(&self.w.ctrl_tau);
        assert_eq!(self.plant.set_reals(&self.w.plant_tau, &tau), OK);
        assert_eq!(self.plant.step(self.t, H), OK, "{:?}", self.plant.errors());
        self.t += H;
        (st, tau)
    }
}

#[test]
fn variables_connect_one_to_one_with_the_plant_fmu() {
    let (c, p) = (controller_resources(), plant_resources());
    let mut n = 0;
    for k in 1..=2 {
        for (base, len, unit) in [
            ("q", 7, "rad"),
            ("dq", 7, "rad/s"),
            ("ft.force", 3, "N"),
            ("ft.torque", 3, "N.m"),
            ("tau", 7, "N.m"),
        ] {
            let names = element_names(&c, &format!("arm{k}.{base}"));
            assert_eq!(names.len(), len, "arm{k}.{base}");
            for name in names {
                let (cv, pv) = (
                    c.table.by_name(&name).unwrap(),
                    p.table.by_name(&name).unwrap(),
                );
                let (want_c, want_p) = if base == "tau" {
                    (Causality::Output, Causality::Input)
                } else {
                    (Causality::Input, Causality::Output)
                };
                assert_eq!((cv.causality, pv.causality), (want_c, want_p), "{name}");
                assert_eq!(cv.unit, Some(unit), "{name}");
                assert_eq!(pv.unit, cv.unit, "{name}");
                n += 1;
            }
        }
    }
    assert_eq!(n, 2 * 27);
}

/// SetReal of the inputs, fmi2DoStep and GetReal of the outputs allocate nothing over 1000
/// control steps of the dual-iiwa14 controller (mode both, built-in trajectory), in closed loop
/// with the plant FMU, whose SetReal/DoStep/GetReal are counted separately and allocate nothing
/// either. Counted on the Rust side of the C shells
/// (the code the cdylib runs), on this thread only.
#[test]
fn the_dual_iiwa14_step_loop_allocates_nothing() {
    let (c, p) = (controller_resources(), plant_resources());
    let w = wiring(&c, &p);
    let instantiate = |res: &Resources, cb: &Callbacks| {
        let args = InstantiateArgs {
            instance_name: Some("alloc"),
            fmu_type: FMI2_CO_SIMULATION,
            guid: Some(&res.guid),
            resource_location: Some(res.uri.as_bytes()),
            callbacks: cb.functions,
            logging_on: false,
        };
        let mut inst = Instance::instantiate(args, REGISTRY).expect("instantiate");
        assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(inst.enter_initialization_mode(), Status::Ok);
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        inst
    };
    let (cb1, cb2) = (Callbacks::new(), Callbacks::new());
    let mut ctrl = instantiate(&c, &cb1);
    let mut plant = instantiate(&p, &cb2);
    // every Real output of the controller (torques and diagnostics) is read each step
    let outputs: Vec<u32> = c
        .table
        .variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Output && v.ty == tandem::fmi2::variables::VarType::Real
        })
        .map(|v| v.vr)
        .collect();
    let status_vr = [c.vr("status")];
    let mut y = vec![0.0; w.plant_out.len()];
    let mut out = vec![0.0; outputs.len()];
    let mut tau = vec![0.0; w.ctrl_tau.len()];
    let mut status = [0i32];
    let pos: Vec<u32> = (1..=3)
        .map(|i| p.vr(&format!("object.position[{i}]")))
        .collect();
    let desired: Vec<u32> = (1..=3)
        .map(|i| c.vr(&format!("object.desired.position[{i}]")))
        .collect();
    let mut box_pos = [0.0; 3];
    let mut box_des = [0.0; 3];
    let mut travelled = 0.0f64;
    let mut worst_drift = 0.0f64;
    let mut allocations = 0usize;
    let mut plant_allocations = 0usize;
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(
            plant.get::<f64, f64>(Call::GetReal, &w.plant_out, &mut y, |x| *x),
            Status::Ok
        );
        THREAD_ALLOCATIONS.with(|n| n.set(0));
        COUNTING.with(|c| c.set(true));
        let s1 = ctrl.set::<f64>(Call::SetReal, &w.ctrl_in, |i| y[i]);
        let s2 = ctrl.do_step(t, H);
        let s3 = ctrl.get::<f64, f64>(Call::GetReal, &outputs, &mut out, |x| *x);
        let s4 = ctrl.get::<f64, f64>(Call::GetReal, &w.ctrl_tau, &mut tau, |x| *x);
        let s5 = ctrl.get::<i32, i32>(Call::GetInteger, &status_vr, &mut status, |x| *x);
        let s6 = ctrl.get::<f64, f64>(Call::GetReal, &desired, &mut box_des, |x| *x);
        COUNTING.with(|c| c.set(false));
        allocations += THREAD_ALLOCATIONS.with(|n| n.get());
        assert!(
            [s1, s2, s3, s4, s5, s6].iter().all(|s| *s == Status::Ok),
            "{s1:?} {s2:?} {s3:?} {s4:?} {s5:?} {s6:?}"
        );
        assert_eq!(status[0], 0);
        THREAD_ALLOCATIONS.with(|n| n.set(0));
        COUNTING.with(|c| c.set(true));
        let p1 = plant.set::<f64>(Call::SetReal, &w.plant_tau, |i| tau[i]);
        let p2 = plant.do_step(t, H);
        let p3 = plant.get::<f64, f64>(Call::GetReal, &pos, &mut box_pos, |x| *x);
        let p4 = plant.get::<f64, f64>(Call::GetReal, &w.plant_out, &mut y, |x| *x);
        COUNTING.with(|c| c.set(false));
        plant_allocations += THREAD_ALLOCATIONS.with(|n| n.get());
        assert!(
            [p1, p2, p3, p4].iter().all(|s| *s == Status::Ok),
            "{p1:?} {p2:?} {p3:?} {p4:?}"
        );
        // the box (plant) against the desired position the controller used at this step
        let e: f64 = (0..3)
            .map(|i| (box_pos[i] - box_des[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        worst_drift = worst_drift.max(e);
        travelled = travelled
            .max(((box_pos[0]).powi(2) + box_pos[1].powi(2) + (box_pos[2] - 0.5).powi(2)).sqrt());
        t += H;
    }
    eprintln!(
        "MultiArmImpedance: {allocations} allocations in 1000 closed-loop steps; box moved {travelled:.4} m, within {worst_drift:.2e} m of the desired position"
    );
    eprintln!(
        "MultiArmPlant: {plant_allocations} allocations in 1000 steps (SetReal, DoStep, GetReal)"
    );
    assert_eq!(allocations, 0, "allocations in 1000 control steps");
    assert_eq!(plant_allocations, 0, "allocations in 1000 plant steps");
    assert!(
        travelled > 0.01,
        "the built-in trajectory moved the box ({travelled} m)"
    );
    assert!(
        worst_drift < 1e-3,
        "the controller carries the box on the plant FMU: {worst_drift} m"
    );
    assert!(tau.iter().any(|x| *x != 0.0));
    // positive control: the counter sees a tunable change (it clones the value store)
    THREAD_ALLOCATIONS.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    let s = ctrl.set::<f64>(Call::SetReal, &[c.vr("object_impedance.alpha_p")], |_| 1.6);
    COUNTING.with(|c| c.set(false));
    assert_eq!(s, Status::Ok);
    assert!(THREAD_ALLOCATIONS.with(|n| n.get()) > 0);
}

/// A NaN joint angle: the torque stays finite, the status output flags the fault, the step
/// returns fmi2Warning once with one log line; valid inputs again: one recovery line.
#[test]
fn a_nan_input_gives_a_finite_torque_a_status_and_one_log_line() {
    let (c, p) = (controller_resources(), plant_resources());
    let mut l = Loop::new(&c, &p, &[]);
    let status = [c.vr("status")];
    let phase = [c.vr("fault_phase")];
    let q3 =
        l.w.ctrl_in
            .iter()
            .position(|&vr| vr == c.vr("arm1.q[3]"))
            .unwrap();
    for _ in 0..200 {
        assert_eq!(l.step(|_| {}).0, OK);
    }
    l.ctrl.clear_lines();
    let mut statuses = Vec::new();
    for _ in 0..50 {
        let (st, tau) = l.step(|y| y[q3] = f64::NAN);
        assert!(
            tau.iter().all(|x| x.is_finite()),
            "non-finite torque {tau:?}"
        );
        statuses.push(st);
        let bits = l.ctrl.get_ints(&status).1[0];
        assert!(
            bits & FAULT_ACTIVE != 0 && bits & NONFINITE_STATE != 0,
            "status {bits:#x}"
        );
        assert_ne!(l.ctrl.get_ints(&phase).1[0], 0);
    }
    assert_eq!(statuses[0], WARNING);
    assert!(
        statuses[1..].iter().all(|&s| s == OK),
        "warned once, not at every step: {statuses:?}"
    );
    let lines = l.ctrl.lines();
    let faults: Vec<&LogLine> = lines.iter().filter(|l| l.text.contains("fault")).collect();
    assert_eq!(faults.len(), 1, "{lines:?}");
    assert!(
        faults[0].text.contains("arm 0: q[2] = NaN"),
        "{}",
        faults[0].text
    );
    assert_eq!(faults[0].status, WARNING);
    l.ctrl.clear_lines();
    for _ in 0..600 {
        let (_, tau) = l.step(|_| {});
        assert!(tau.iter().all(|x| x.is_finite()));
    }
    let lines = l.ctrl.lines();
    assert_eq!(
        lines
            .iter()
            .filter(|l| l.text.contains("resuming control"))
            .count(),
        1,
        "{lines:?}"
    );
    assert_eq!(l.ctrl.get_ints(&status).1[0] & FAULT_ACTIVE, 0);
    assert_eq!(l.ctrl.get_ints(&phase).1[0], 0);
}

/// Tunables rejected while stepping: fmi2Error, a message naming the parameter, its value and
/// the bound, and every parameter keeps the value in force before. fmi2Error ends stepping (FMI
/// 2.0); restoring the state saved before the call continues bit-identically with an instance that
/// never got the bad value. A valid change is accepted.
#[test]
fn an_invalid_tunable_is_rejected_and_the_old_values_stay_in_force() {
    let (c, p) = (controller_resources(), plant_resources());
    let mut a = Loop::new(&c, &p, &[]);
    let mut b = Loop::new(&c, &p, &[]);
    for _ in 0..100 {
        a.step(|_| {});
        b.step(|_| {});
    }
    let vr = |n: &str| [c.vr(n)];
    let params: Vec<u32> = c
        .table
        .variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Parameter && v.ty == tandem::fmi2::variables::VarType::Real
        })
        .map(|v| v.vr)
        .collect();
    let cases: [(&str, f64, &[&str]); 6] = [
        (
            "object_impedance.alpha_p",
            0.9,
            &["object_impedance.alpha_p", "0.9", "> 1"],
        ),
        (
            "object_impedance.damping_p[1,2]",
            10.0,
            &["object_impedance.damping_p", "symmetric"],
        ),
        (
            "internal_impedance.damping_p[2,2]",
            -5.0,
            &["internal_impedance.damping_p", "positive definite"],
        ),
        (
            "object_impedance.stiffness_eps.axes[1,2]",
            0.3,
            &["object_impedance.stiffness_eps", "orthonormal"],
        ),
        (
            "arm2.torque_limits[4]",
            0.0,
            &["arm2.torque_limits[4]", "0", "> 0"],
        ),
        ("object.mass", 0.0, &["object.mass", "0", "> 0"]),
    ];
    for (name, bad, words) in cases {
        let before = a.ctrl.reals(&params);
        let (sc, sp) = (a.ctrl.get_state(), a.plant.get_state());
        let t = a.t;
        a.ctrl.clear_lines();
        assert_eq!(
            a.ctrl.set_reals(&vr(name), &[bad]),
            ERROR,
            "{name} = {bad} accepted"
        );
        let err = a.ctrl.errors().join("\n");
        for w in words {
            assert!(
                err.contains(w),
                "message for {name} = {bad} lacks {w:?}: {err}"
            );
        }
        assert!(err.contains("stay in force"), "{err}");
        assert!(
            bits_eq(&a.ctrl.reals(&params), &before),
            "{name}: a parameter changed"
        );
        assert_eq!(a.ctrl.step(a.t, H), ERROR, "fmi2Error ends stepping");
        // back to the state before the call: the continuation equals the undisturbed instance's
        assert_eq!(a.ctrl.set_state(sc), OK, "{:?}", a.ctrl.errors());
        assert_eq!(a.plant.set_state(sp), OK);
        a.t = t;
        for _ in 0..20 {
            let (sa, ta) = a.step(|_| {});
            let (sb, tb) = b.step(|_| {});
            assert_eq!((sa, sb), (OK, OK));
            assert!(
                bits_eq(&ta, &tb),
                "{name}: torques differ after the rejected value"
            );
        }
    }
    // a NaN is refused by the layer; a valid value is taken and changes the torques
    let c2 = Loop::new(&c, &p, &[]);
    assert_eq!(
        c2.ctrl
            .set_reals(&vr("object_impedance.alpha_p"), &[f64::NAN]),
        ERROR
    );
    let (mut d, mut e) = (Loop::new(&c, &p, &[]), Loop::new(&c, &p, &[]));
    for _ in 0..100 {
        d.step(|_| {});
        e.step(|_| {});
    }
    assert_eq!(
        d.ctrl.set_reals(&vr("inner_loop.kp_pos[3,3]"), &[1600.0]),
        OK,
        "{:?}",
        d.ctrl.errors()
    );
    assert_eq!(d.ctrl.reals(&vr("inner_loop.kp_pos[3,3]")), vec![1600.0]);
    let (_, td) = d.step(|_| {});
    let (_, te) = e.step(|_| {});
    assert!(!bits_eq(&td, &te), "the new gain is in force");
    // fixed parameters cannot be set while stepping
    assert_eq!(d.ctrl.set_reals(&vr("arm1.stick[1]"), &[0.2]), ERROR);
}

/// Invalid fixed parameters are rejected at fmi2ExitInitializationMode with the parameter, the
/// value and the bound.
#[test]
fn invalid_fixed_parameters_are_rejected_at_exit_initialization() {
    let c = controller_resources();
    let cases: [(&str, f64, &[&str]); 4] = [
        (
            "trajectory.waypoint2.duration",
            0.0,
            &["trajectory.waypoint2.duration", "0", "> 0"],
        ),
        ("arm1.load_share", 0.0, &["arm1.load_share", "0", "> 0"]),
        ("fault.ramp_time", -1.0, &["fault.ramp_time", "-1", ">= 0"]),
        (
            "arm2.stick[1]",
            f64::INFINITY,
            &["arm2.stick", "inf", "finite"],
        ),
    ];
    for (name, bad, words) in cases {
        let f = Fmu::new(api(), &c);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(f.enter(), OK);
        if bad.is_infinite() {
            // beyond the declared range: refused at the call, naming the bound
            assert_eq!(f.set_reals(&[c.vr(name)], &[bad]), ERROR, "{name}");
            assert!(
                f.last_text().contains("is above its maximum"),
                "{}",
                f.last_text()
            );
            continue;
        }
        assert_eq!(f.set_reals(&[c.vr(name)], &[bad]), OK, "{name}");
        assert_eq!(f.exit(), ERROR, "{name} = {bad} accepted");
        let err = f.errors().join("\n");
        for w in words {
            assert!(
                err.contains(w),
                "message for {name} = {bad} lacks {w:?}: {err}"
            );
        }
    }
    let ints: [(&str, i32, &[&str]); 1] = [(
        "fault.recovery_periods",
        0,
        &["fault.recovery_periods", "0", ">= 1"],
    )];
    for (name, bad, words) in ints {
        let f = Fmu::new(api(), &c);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(f.enter(), OK);
        assert_eq!(f.set_ints(&[c.vr(name)], &[bad]), OK);
        assert_eq!(f.exit(), ERROR);
        let err = f.errors().join("\n");
        for w in words {
            assert!(
                err.contains(w),
                "message for {name} = {bad} lacks {w:?}: {err}"
            );
        }
    }
    // the layer's own bounds: mode in 0..=3, control period >= 1e-6 s
    let f = Fmu::new(api(), &c);
    assert_eq!(f.set_ints(&[c.vr("mode")], &[4]), ERROR);
    assert_eq!(f.set_reals(&[c.vr("control_period")], &[0.0]), ERROR);
}

/// GetFMUstate/SetFMUstate of both instances (controller and plant) continue bit-identically, also
/// when the state is taken inside a fault; the serialized bytes restore a fresh instance.
#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let (c, p) = (controller_resources(), plant_resources());
    let mut l = Loop::new(&c, &p, &[]);
    let q3 =
        l.w.ctrl_in
            .iter()
            .position(|&vr| vr == c.vr("arm2.dq[5]"))
            .unwrap();
    let diag: Vec<u32> = [
        "object.reference.position[3]",
        "arm1.internal.force_norm",
        "object.wrench.force[3]",
        "object.desired.position[3]",
    ]
    .iter()
    .map(|n| c.vr(n))
    .collect();
    let run = |l: &mut Loop, n: usize, fault_at: Option<usize>| {
        let mut out = Vec::new();
        for i in 0..n {
            let bad = fault_at.is_some_and(|k| (k..k + 15).contains(&i));
            let (_, tau) = l.step(|y| {
                if bad {
                    y[q3] = f64::INFINITY;
                }
            });
            out.extend(tau);
            out.extend(l.ctrl.reals(&diag));
        }
        out
    };
    // into the built-in trajectory (it starts at 0.5 s) and into a fault
    run(&mut l, 600, None);
    let t1 = l.t;
    let (sc, sp) = (l.ctrl.get_state(), l.plant.get_state());
    let bytes = l.ctrl.serialize(sc);
    let first = run(&mut l, 300, Some(50));
    assert_eq!(l.ctrl.set_state(sc), OK, "{:?}", l.ctrl.errors());
    assert_eq!(l.plant.set_state(sp), OK);
    l.t = t1;
    let second = run(&mut l, 300, Some(50));
    assert!(
        bits_eq(&first, &second),
        "continuation after SetFMUstate differs"
    );
    // a state taken inside the fault
    run(&mut l, 10, Some(0));
    let t2 = l.t;
    let (sc2, sp2) = (l.ctrl.get_state(), l.plant.get_state());
    let a = run(&mut l, 200, None);
    assert_eq!(l.ctrl.set_state(sc2), OK);
    assert_eq!(l.plant.set_state(sp2), OK);
    l.t = t2;
    let b = run(&mut l, 200, None);
    assert!(bits_eq(&a, &b), "continuation from inside a fault differs");
    // a fresh controller instance restored from the bytes
    let mut m = Loop::new(&c, &p, &[]);
    let (st, restored) = m.ctrl.deserialize(&bytes);
    assert_eq!(st, OK, "{:?}", m.ctrl.errors());
    assert_eq!(m.ctrl.set_state(restored), OK, "{:?}", m.ctrl.errors());
    assert_eq!(
        m.plant.set_state(sp),
        ERROR,
        "a state of another plant instance"
    );
    m.plant = Fmu::new(api(), &p);
    m.plant.init(0.0);
    let pbytes = l.plant.serialize(sp);
    let (st, prest) = m.plant.deserialize(&pbytes);
    assert_eq!(st, OK);
    assert_eq!(m.plant.set_state(prest), OK);
    m.t = t1;
    let third = run(&mut m, 300, Some(50));
    assert!(
        bits_eq(&first, &third),
        "a fresh instance restored from the bytes differs"
    );
}

/// The outputs are initial="calculated": in initialization mode and after
/// fmi2ExitInitializationMode they are the tick at t0 evaluated on the inputs set then (not 0),
/// fmi2DoStep(t0) with the same inputs gives the same torques bit for bit, and Reset plus the
/// same initialization gives them again. The wrist filters start from the load the model
/// expects at rest (each arm carries half the 3 kg box: 14.715 N up, world): with zero wrench
/// inputs the first filtered force is that load times 1 − g, g = 1 − e^{−2π 50 Hz · 1 ms}.
#[test]
fn outputs_at_initialization_are_the_torques_of_the_first_tick() {
    let (c, p) = (controller_resources(), plant_resources());
    let w = wiring(&c, &p);
    let plant = Fmu::new(api(), &p);
    plant.init(0.0);
    let mut y = plant.reals(&w.plant_out);
    let ft_vrs: Vec<u32> = [
        "arm1.ft.force",
        "arm1.ft.torque",
        "arm2.ft.force",
        "arm2.ft.torque",
    ]
    .iter()
    .flat_map(|b| element_names(&c, b))
    .map(|n| c.vr(&n))
    .collect();
    let ft: Vec<usize> = (0..w.ctrl_in.len())
        .filter(|&i| ft_vrs.contains(&w.ctrl_in[i]))
        .collect();
    assert_eq!(ft.len(), 12);
    for &i in &ft {
        y[i] = 0.0;
    }
    let wrench: Vec<u32> = (1..=3)
        .map(|i| c.vr(&format!("arm1.wrench.force[{i}]")))
        .collect();
    let ctrl = Fmu::new(api(), &c);
    let init = |ctrl: &Fmu| {
        assert_eq!(ctrl.setup(0.0, None), OK);
        assert_eq!(ctrl.enter(), OK);
        assert_eq!(ctrl.set_reals(&w.ctrl_in, &y), OK);
        let (st, in_init) = ctrl.get_reals(&w.ctrl_tau);
        assert_eq!(st, OK, "{:?}", ctrl.errors());
        assert_eq!(ctrl.exit(), OK, "{:?}", ctrl.errors());
        let after = ctrl.reals(&w.ctrl_tau);
        assert!(
            bits_eq(&in_init, &after),
            "outputs changed at fmi2ExitInitializationMode"
        );
        (after, ctrl.reals(&wrench))
    };
    let (tau0, h0) = init(&ctrl);
    assert!(tau0.iter().all(|x| x.is_finite()));
    let norm = tau0.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!(
        norm > 10.0,
        "|tau(t0)| = {norm} N.m: the arms' gravity torques are missing"
    );
    let g = -(-2.0 * std::f64::consts::PI * 50.0 * 1e-3f64).exp_m1();
    let expected = 3.0 * 9.81 / 2.0 * (1.0 - g);
    assert!(h0[0].abs() < 1e-9 && h0[1].abs() < 1e-9, "{h0:?}");
    assert!(
        (h0[2] - expected).abs() < 1e-9,
        "filtered force z {} N, expected {expected} N",
        h0[2]
    );
    // the same inputs at t0: DoStep(t0) recomputes the same tick on the run's controller
    assert_eq!(ctrl.set_reals(&w.ctrl_in, &y), OK);
    assert_eq!(ctrl.step(0.0, H), OK, "{:?}", ctrl.errors());
    let stepped = ctrl.reals(&w.ctrl_tau);
    assert!(
        bits_eq(&tau0, &stepped),
        "DoStep(t0) differs from the initial outputs"
    );
    // Reset, then the same initialization
    assert_eq!(ctrl.reset(), OK);
    let (again, _) = init(&ctrl);
    assert!(bits_eq(&tau0, &again), "outputs after Reset differ");
    // other initial inputs give other initial outputs (they are computed, not stored)
    let other = Fmu::new(api(), &c);
    assert_eq!(other.setup(0.0, None), OK);
    assert_eq!(other.enter(), OK);
    assert_eq!(other.exit(), OK, "{:?}", other.errors());
    let at_zero = other.reals(&w.ctrl_tau);
    assert!(at_zero.iter().all(|x| x.is_finite()));
    assert!(!bits_eq(&tau0, &at_zero));
}
