//! The fault policy (issue 7, items 1 and 7): invalid inputs → hold, ramp, safe torque; one log
//! message; finite torques; recovery; frozen sensors.

use super::controller::{BOX_START, lift_config};
use super::helpers::models_dir;
use super::plant::{Plant, default_guesses};
use tandem::control::multi_arm::{
    FaultPhase, Inputs, Mode, MultiArmConfig, MultiArmController, Outputs, StepStatus, status,
};
use tandem::dynamics::{Data, Model, crba, gravity};

/// The safe torque the policy documents: g(q) − d ⊙ q̇ with d_i = min(d_safe, ½ M_ii(q) / h).
fn safe_torque(model: &Model, q: &[f64], dq: &[f64], d_safe: f64, h: f64) -> Vec<f64> {
    let mut data = Data::new(model);
    let m = crba(model, &mut data, q).clone();
    let g = gravity(model, &mut data, q).clone();
    (0..model.nv)
        .map(|i| g[i] - d_safe.min(0.5 * m[(i, i)] / h) * dq[i])
        .collect()
}

struct Harness {
    cfg: MultiArmConfig,
    plant: Plant,
    ctrl: MultiArmController,
    inputs: Inputs,
    out: Outputs,
}

impl Harness {
    fn new(cfg: MultiArmConfig) -> Self {
        let plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
        let ctrl = MultiArmController::new(&cfg, &models_dir()).unwrap();
        let inputs = ctrl.new_inputs();
        let out = ctrl.new_outputs();
        Self {
            cfg,
            plant,
            ctrl,
            inputs,
            out,
        }
    }

    /// One period: plant state → inputs, `corrupt` them, step, apply the torques.
    fn step(&mut self, corrupt: impl FnOnce(&mut Inputs)) -> StepStatus {
        self.plant.write_inputs(&mut self.inputs);
        corrupt(&mut self.inputs);
        let st = self.ctrl.step(&self.inputs, &mut self.out);
        for a in &self.out.arms {
            assert!(a.tau.iter().all(|x| x.is_finite()), "non-finite torque");
        }
        let taus: Vec<&[f64]> = self.out.arms.iter().map(|a| &a.tau[..]).collect();
        self.plant.advance(&taus, self.cfg.control_period);
        st
    }

    fn taus(&self) -> Vec<Vec<f64>> {
        self.out.arms.iter().map(|a| a.tau.clone()).collect()
    }
}

fn fault_config() -> MultiArmConfig {
    let mut cfg = lift_config(Mode::Both);
    cfg.trajectory.waypoints.clear();
    cfg.fault.hold_periods = 5;
    cfg.fault.ramp_time = 0.1;
    cfg.fault.recovery_periods = 10;
    cfg
}

/// NaN in a joint position: the last torque is held for 5 periods, ramps over 0.1 s to the safe
/// torque g(q) − d q̇ at the last valid state, stays there; one message; recovery blends back.
#[test]
fn nan_joint_position_hold_ramp_safe_recover() {
    let mut h = Harness::new(fault_config());
    for _ in 0..500 {
        assert_eq!(h.step(|_| {}), StepStatus::Ok);
    }
    let held = h.taus();
    let last_valid = h.inputs.arms[0].clone();
    let mut messages = Vec::new();
    let policy = h.ctrl.params().fault;
    let n_ramp = (policy.ramp_time / h.cfg.control_period).round() as usize;
    let model = h.ctrl.model(0).clone();
    let mut phases = Vec::new();
    for k in 0..300 {
        // expected safe torque of arm 0: gravity at its last valid q, damping with the current
        // (valid) velocity
        h.plant.write_inputs(&mut h.inputs);
        let safe0 = safe_torque(
            &model,
            &last_valid.q,
            &h.inputs.arms[0].dq,
            policy.safe_damping,
            h.cfg.control_period,
        );
        let st = h.step(|i| i.arms[0].q[3] = f64::NAN);
        assert_eq!(st, StepStatus::Fault);
        assert!(
            h.out.status & status::FAULT_ACTIVE != 0 && h.out.status & status::NONFINITE_STATE != 0
        );
        if !h.ctrl.log_messages().is_empty() {
            messages.push((k, h.ctrl.log_messages().to_string()));
        }
        phases.push(h.out.phase);
        let tau0 = &h.out.arms[0].tau;
        if k < 5 {
            assert_eq!(h.out.phase, FaultPhase::Hold);
            assert_eq!(tau0, &held[0], "held bit-identically");
            assert_eq!(&h.out.arms[1].tau, &held[1]);
        } else if k < 5 + n_ramp - 1 {
            assert_eq!(h.out.phase, FaultPhase::Ramp);
            let s = (k - 4) as f64 / n_ramp as f64;
            for i in 0..7 {
                let expect = (1.0 - s) * held[0][i] + s * safe0[i];
                assert!(
                    (tau0[i] - expect).abs() < 1e-9,
                    "ramp step {k}, joint {i}: {} vs {expect}",
                    tau0[i]
                );
            }
        } else {
            assert_eq!(h.out.phase, FaultPhase::Safe, "step {k}");
            for i in 0..7 {
                assert!((tau0[i] - safe0[i]).abs() < 1e-9);
            }
        }
    }
    assert_eq!(messages.len(), 1, "{messages:?}");
    assert_eq!(messages[0].0, 0);
    assert!(
        messages[0].1.contains("arm 0: q[3] = NaN"),
        "{}",
        messages[0].1
    );
    println!("fault message: {}", messages[0].1);
    // recovery: 10 valid periods in Safe, then a 0.1 s blend, then Normal
    let mut recovered_at = None;
    let mut normal_at = None;
    for k in 0..400 {
        let st = h.step(|_| {});
        if !h.ctrl.log_messages().is_empty() {
            assert!(
                h.ctrl.log_messages().contains("resuming control"),
                "{}",
                h.ctrl.log_messages()
            );
            assert!(recovered_at.is_none(), "recovery logged once");
            recovered_at = Some(k);
        }
        match h.out.phase {
            FaultPhase::Recovering => assert_eq!(st, StepStatus::Warning),
            FaultPhase::Normal => {
                normal_at.get_or_insert(k);
            }
            p => assert!(k < 10, "still {p:?} at {k}"),
        }
    }
    assert_eq!(recovered_at, Some(9), "recovers at the 10th valid period");
    assert_eq!(normal_at, Some(9 + n_ramp));
    println!(
        "after recovery and 0.4 s: object error {:.2e} m / {:.2e} deg (the box sank under its weight during the fault: the safe torque compensates the arms only)",
        h.out.object_pos_error.norm(),
        h.out.object_angle_error.to_degrees()
    );
    assert!(h.out.object_pos_error.norm() < 1e-3);
}

/// Each kind of invalid input raises its own status bit and message; when q, q̇ of an arm are
/// valid its safe torque uses the current state.
#[test]
fn each_invalid_input_kind_is_reported() {
    type Corrupt = fn(&mut Inputs);
    let cases: [(&str, u32, &str, Corrupt); 6] = [
        (
            "inf velocity",
            status::NONFINITE_STATE,
            "dq[2] = inf",
            |i| i.arms[1].dq[2] = f64::INFINITY,
        ),
        (
            "angle far outside limits",
            status::STATE_OUT_OF_RANGE,
            "q[0] = 4",
            |i| i.arms[0].q[0] = 4.0,
        ),
        (
            "absurd velocity",
            status::STATE_OUT_OF_RANGE,
            "exceeds 5 x the velocity limit",
            |i| i.arms[0].dq[5] = 50.0,
        ),
        ("NaN wrench", status::INVALID_WRENCH, "wrench", |i| {
            i.arms[1].wrench[1] = f64::NAN
        }),
        ("absurd force", status::INVALID_WRENCH, "exceeds", |i| {
            i.arms[0].wrench[2] = 1e7
        }),
        ("NaN time", status::INVALID_TRAJECTORY, "time = NaN", |i| {
            i.time = f64::NAN
        }),
    ];
    for (name, bit, text, corrupt) in cases {
        let mut h = Harness::new(fault_config());
        for _ in 0..300 {
            h.step(|_| {});
        }
        let st = h.step(corrupt);
        assert_eq!(st, StepStatus::Fault, "{name}");
        assert!(
            h.out.status & bit != 0,
            "{name}: status 0x{:x}",
            h.out.status
        );
        assert!(
            h.ctrl.log_messages().contains(text),
            "{name}: {}",
            h.ctrl.log_messages()
        );
        for _ in 0..200 {
            h.step(corrupt);
        }
        assert_eq!(h.out.phase, FaultPhase::Safe, "{name}");
        if bit == status::INVALID_WRENCH || bit == status::INVALID_TRAJECTORY {
            // the state is valid: the safe torque is g(q) − d ⊙ q̇ at the current state
            let model = h.ctrl.model(0).clone();
            let safe = safe_torque(
                &model,
                &h.inputs.arms[0].q,
                &h.inputs.arms[0].dq,
                h.ctrl.params().fault.safe_damping,
                h.cfg.control_period,
            );
            for i in 0..7 {
                assert!((h.out.arms[0].tau[i] - safe[i]).abs() < 1e-9, "{name}");
            }
        }
    }
}

/// An external desired trajectory: a non-normalised, sign-flipped quaternion gives the same
/// torques as the unit one; NaN or a degenerate quaternion is a trajectory fault.
#[test]
fn external_trajectory_faults_and_normalisation() {
    let cfg = fault_config();
    let mut builtin = Harness::new(cfg.clone());
    let mut ext_cfg = cfg.clone();
    ext_cfg.trajectory.use_builtin = false;
    let mut external = MultiArmController::new(&ext_cfg, &models_dir()).unwrap();
    let mut out = external.new_outputs();
    let mut worst = 0.0f64;
    for _ in 0..200 {
        builtin.plant.write_inputs(&mut builtin.inputs);
        builtin.ctrl.step(&builtin.inputs, &mut builtin.out);
        let mut inputs = builtin.inputs.clone();
        inputs.use_builtin_trajectory = false;
        inputs.desired = builtin.out.object_desired;
        let q = inputs.desired.quat;
        inputs.desired.quat =
            tandem::control::multi_arm::Quaternion::new(-1.3 * q.eta, q.eps * -1.3);
        assert_eq!(external.step(&inputs, &mut out), StepStatus::Ok);
        for (a, b) in out.arms.iter().zip(&builtin.out.arms) {
            worst = worst.max(super::helpers::max_abs_diff(&a.tau, &b.tau));
        }
        let taus: Vec<&[f64]> = builtin.out.arms.iter().map(|a| &a.tau[..]).collect();
        builtin.plant.advance(&taus, cfg.control_period);
    }
    assert!(worst < 1e-9, "{worst}");
    let mut inputs = builtin.inputs.clone();
    inputs.use_builtin_trajectory = false;
    inputs.desired = builtin.out.object_desired;
    inputs.desired.lin_acc.y = f64::NAN;
    assert_eq!(external.step(&inputs, &mut out), StepStatus::Fault);
    assert!(out.status & status::INVALID_TRAJECTORY != 0);
    assert!(
        external
            .log_messages()
            .contains("desired object trajectory"),
        "{}",
        external.log_messages()
    );
    let mut external = MultiArmController::new(&ext_cfg, &models_dir()).unwrap();
    inputs.desired = builtin.out.object_desired;
    inputs.desired.quat =
        tandem::control::multi_arm::Quaternion::new(0.1, tandem::dynamics::spatial::Vec3::zeros());
    assert_eq!(external.step(&inputs, &mut out), StepStatus::Fault);
    assert!(
        external.log_messages().contains("norm 0.1"),
        "{}",
        external.log_messages()
    );
}

/// A frozen wrist sensor (reading bit-identical for 100 periods) is flagged once; the controller
/// stays stable and the internal force stays bounded while the sensor is frozen.
#[test]
fn frozen_sensor_is_flagged_and_stays_stable() {
    let mut h = Harness::new(fault_config());
    for _ in 0..1000 {
        h.step(|_| {});
    }
    let frozen = h.inputs.arms[0].wrench;
    let mut flagged_at = None;
    let mut logs = 0;
    let mut peak_internal = 0.0f64;
    for k in 0..1500 {
        // the box gets pushed while the sensor of arm 0 is stuck
        if k == 200 {
            h.plant.ext_force = tandem::dynamics::spatial::Vec3::new(5.0, 0.0, -10.0);
        }
        let st = h.step(|i| i.arms[0].wrench = frozen);
        if h.out.arms[0].sensor_frozen {
            flagged_at.get_or_insert(k);
            assert_eq!(st, StepStatus::Warning);
            assert!(h.out.status & status::SENSOR_FROZEN != 0);
        }
        if h.ctrl.log_messages().contains("frozen") {
            logs += 1;
        }
        let f0 = h.plant.arms[0].wrench.fixed_rows::<3>(0).into_owned();
        let f1 = h.plant.arms[1].wrench.fixed_rows::<3>(0).into_owned();
        peak_internal = peak_internal.max((f0 - f1).norm() / 2.0);
    }
    println!(
        "frozen sensor: flagged after {} periods, logged {logs} time(s); peak plant internal force {peak_internal:.1} N; object error {:.2e} m",
        flagged_at.unwrap() + 1,
        h.out.object_pos_error.norm()
    );
    assert_eq!(flagged_at, Some(99));
    assert_eq!(logs, 1);
    assert!(peak_internal < 50.0);
    assert!(h.out.phase == FaultPhase::Normal);
}

/// Issue 7 item 7: the object is carried towards the edge of arm 0's reach, so that arm 0
/// stretches out: it is flagged near singular (once in the log), damped least squares keeps the
/// torques finite and bounded, and the internal force stays bounded.
#[test]
fn arm_driven_near_a_singularity_stays_stable() {
    let mut cfg = lift_config(Mode::Both);
    cfg.trajectory.waypoints = vec![
        tandem::control::multi_arm::config::WaypointConfig {
            xyz: [0.45, 0.0, 0.25],
            rpy: [0.0; 3],
            duration: 3.0,
        },
        tandem::control::multi_arm::config::WaypointConfig {
            xyz: [0.0, 0.0, 0.0],
            rpy: [0.0; 3],
            duration: 3.0,
        },
    ];
    let mut h = Harness::new(cfg);
    let (mut flagged, mut logs, mut peak_tau, mut peak_internal, mut min_s, mut max_err) =
        (0, 0, 0.0f64, 0.0f64, f64::INFINITY, 0.0f64);
    for _ in 0..7000 {
        let st = h.step(|_| {});
        assert_ne!(st, StepStatus::Fault, "{}", h.ctrl.log_messages());
        if h.out.arms[0].near_singular {
            flagged += 1;
            assert!(h.out.status & status::NEAR_SINGULAR != 0);
        }
        if h.ctrl.log_messages().contains("singularity") {
            logs += 1;
        }
        min_s = min_s.min(h.out.arms[0].sigma_min);
        max_err = max_err.max(h.out.arms[0].pos_error.norm());
        for a in &h.out.arms {
            peak_tau = peak_tau.max(a.tau.iter().fold(0.0f64, |m, x| m.max(x.abs())));
        }
        let f0 = h.plant.arms[0].wrench.fixed_rows::<3>(0).into_owned();
        let f1 = h.plant.arms[1].wrench.fixed_rows::<3>(0).into_owned();
        peak_internal = peak_internal.max((f0 - f1).norm() / 2.0);
    }
    println!(
        "towards arm 0's reach limit: near singular in {flagged} of 7000 periods (min sigma_min {min_s:.4}), logged {logs} time(s); arm 0 lags its reference by up to {:.1} mm; peak |tau| {peak_tau:.1} N.m, peak plant internal force {peak_internal:.1} N (K_pI x lag / 2 = {:.1} N); back at the start: object error {:.2e} m",
        max_err * 1e3,
        3000.0 * max_err / 2.0,
        h.out.object_pos_error.norm()
    );
    assert!(flagged > 0 && logs == 1);
    // the internal impedances share the unreachable part of the motion: |f_I| ≈ K_pI × lag / 2
    assert!(peak_internal < 1.2 * 3000.0 * max_err / 2.0);
    assert!(h.out.object_pos_error.norm() < 1e-3);
}
