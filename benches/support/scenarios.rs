//! The benchmark scenarios shared by `benches/control.rs` and its table/latency/dump modes: the
//! controllers built from the project's configurations and deterministic input sequences that
//! look like a running co-simulation (periodic, so a sequence can be replayed in a loop without
//! a jump).
//!
//! - multi-arm: N arms (default the two iiwa14 of `configs/MultiArmImpedance.toml`) placed on a
//!   circle around a box at (0.6, 0, 0.5) m, joint angles from inverse kinematics so that the
//!   grasps are consistent, then q(t) = q_grasp + a sin(2π t/T + φᵢ) with the matching q̇, wrist
//!   wrenches of a few N and N.m varying with the same period, and a desired object motion that
//!   moves by centimetres and a few degrees (input trajectory, not the built-in one);
//! - multi-point: the closed loop of the controller on a rigid-body plant (the dynamics core's
//!   forward dynamics, RK4 with the torque held over the period) recorded for one period T; the
//!   controller is reset when a replay wraps.

#![allow(dead_code)]

use nalgebra::DVector;
use std::path::{Path, PathBuf};
use tandem::control::multi_arm::config::ArmConfig;
use tandem::control::multi_arm::{
    Inputs, Mode, Motion, MultiArmConfig, MultiArmController, Quaternion,
};
use tandem::control::multi_point as mp;
use tandem::dynamics::spatial::{Mat3, Pose, Vec3, Vec6};
use tandem::dynamics::{Data, compute_all_terms, forward_dynamics, load_urdf_file};

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Period of every input sequence, in control periods (1 s at 1 kHz).
pub const PERIOD_STEPS: usize = 1000;

/// Centre of the held box, world frame, m.
pub const BOX_CENTRE: [f64; 3] = [0.6, 0.0, 0.5];
/// Horizontal distance of each arm base from the box centre, m.
pub const BASE_RADIUS: f64 = 0.6;
/// Distance from each flange to the box centre, m.
pub const STICK: f64 = 0.15;

pub fn mode_name(m: Mode) -> &'static str {
    match m {
        Mode::Positional => "positional",
        Mode::ObjectImpedance => "object_impedance",
        Mode::InternalImpedance => "internal_impedance",
        Mode::Both => "both",
    }
}

pub const MODES: [Mode; 4] = [
    Mode::Positional,
    Mode::ObjectImpedance,
    Mode::InternalImpedance,
    Mode::Both,
];

/// The arm used by the scaling runs and its IK seed.
#[derive(Clone, Debug)]
pub struct ArmKind {
    /// URDF path relative to the repository
    pub urdf: String,
    pub ee_frame: String,
    /// seed of the inverse kinematics (n)
    pub seed: Vec<f64>,
}

impl ArmKind {
    pub fn iiwa14() -> ArmKind {
        ArmKind {
            urdf: "models/iiwa14.urdf".into(),
            ee_frame: "iiwa_link_ee".into(),
            seed: vec![0.0, 0.7, 0.0, -1.6, 0.0, -0.8, 0.0],
        }
    }
    /// The iiwa14 with joint 3 locked (6 joints).
    pub fn iiwa14_6dof() -> ArmKind {
        ArmKind {
            urdf: "bench/models/iiwa14_6dof.urdf".into(),
            ee_frame: "iiwa_link_ee".into(),
            seed: vec![0.0, 0.7, -1.6, 0.0, -0.8, 0.0],
        }
    }
    /// A 12-joint spatial chain (bench/models/chain12.urdf).
    pub fn chain12() -> ArmKind {
        ArmKind {
            urdf: "bench/models/chain12.urdf".into(),
            ee_frame: "tool".into(),
            seed: vec![
                0.0, 0.4, 0.0, -0.5, 0.0, -0.5, 0.0, 0.5, 0.0, -0.6, 0.0, -0.4,
            ],
        }
    }
}

/// R = Rz(y) Ry(p) Rx(r) → (r, p, y).
fn rpy_of(r: &Mat3) -> [f64; 3] {
    let pitch = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    [roll, pitch, yaw]
}

/// The project's multi-arm configuration with `n_arms` arms of `kind` on a circle around the box
/// (bases facing it, flange z axes pointing at its centre) in `mode`. For two iiwa14 this is the
/// geometry of `configs/MultiArmImpedance.toml`.
pub fn multi_arm_config(mode: Mode, n_arms: usize, kind: &ArmKind) -> MultiArmConfig {
    let mut cfg = MultiArmConfig::from_file(&repo().join("configs/MultiArmImpedance.toml"))
        .expect("config parses");
    cfg.mode = mode;
    cfg.trajectory.use_builtin = false;
    // the peers implement eq. (8) without d̂: the step is timed and compared without the observer
    cfg.observer.bandwidth = 0.0;
    let template: ArmConfig = cfg.arms[0].clone();
    // flange orientation of an arm whose base faces the box along its own +x: z to the box, x down
    let flange0 = Pose::from_xyz_rpy([0.0; 3], template.grasp_rpy)
        .rot
        .transpose();
    cfg.arms = (0..n_arms)
        .map(|k| {
            // arm 0 at angle π (the origin for two arms), the others evenly around the box
            let theta = std::f64::consts::PI * (1.0 + 2.0 * k as f64 / n_arms as f64);
            let (s, c) = theta.sin_cos();
            let yaw = theta + std::f64::consts::PI;
            let rz = Pose::from_xyz_rpy([0.0; 3], [0.0, 0.0, yaw]).rot;
            // object frame (= world) relative to the flange: (Rz(yaw) F0)ᵀ
            let grasp = (rz * flange0).transpose();
            let mut a = template.clone();
            a.urdf = Path::new(&kind.urdf)
                .file_name()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            a.ee_frame = kind.ee_frame.clone();
            a.sensor_frame = Some(kind.ee_frame.clone());
            a.base_xyz = [
                BOX_CENTRE[0] + BASE_RADIUS * c,
                BOX_CENTRE[1] + BASE_RADIUS * s,
                0.0,
            ];
            a.base_rpy = [0.0, 0.0, yaw.rem_euclid(2.0 * std::f64::consts::PI)];
            a.grasp_rpy = rpy_of(&grasp);
            a.stick = [-STICK * c, -STICK * s, 0.0];
            a
        })
        .collect();
    cfg
}

/// A multi-arm controller and one period of inputs.
pub struct MultiArmScenario {
    pub config: MultiArmConfig,
    pub controller: MultiArmController,
    pub inputs: Vec<Inputs>,
    /// grasp joint angles of each arm
    pub q_grasp: Vec<Vec<f64>>,
}

/// Copies the URDFs of `cfg` into one resources folder (the controller resolves them by file name).
fn resources_for(kind: &ArmKind) -> PathBuf {
    let src = repo().join(&kind.urdf);
    src.parent().unwrap().to_path_buf()
}

pub fn multi_arm(mode: Mode, n_arms: usize, kind: &ArmKind) -> MultiArmScenario {
    let cfg = multi_arm_config(mode, n_arms, kind);
    let resources = resources_for(kind);
    let controller = MultiArmController::new(&cfg, &resources).expect("controller builds");
    let dt = cfg.control_period;
    let period = PERIOD_STEPS as f64 * dt;
    let w = 2.0 * std::f64::consts::PI / period;
    let box_centre = Vec3::new(BOX_CENTRE[0], BOX_CENTRE[1], BOX_CENTRE[2]);
    let mut q_grasp = Vec::new();
    for a in &cfg.arms {
        let model = load_urdf_file(&resources.join(&a.urdf)).unwrap();
        let flange = model.frame_id(&a.ee_frame).unwrap();
        let base = Pose::from_xyz_rpy(a.base_xyz, a.base_rpy);
        let grasp = Pose::from_xyz_rpy([0.0; 3], a.grasp_rpy).rot;
        let stick = Vec3::new(a.stick[0], a.stick[1], a.stick[2]);
        let target_world = Pose {
            rot: grasp.transpose(),
            pos: box_centre - stick,
        };
        let target_base = base.inverse().compose(&target_world);
        q_grasp.push(super::helpers::solve_ik(
            &model,
            flange,
            &target_base,
            &kind.seed,
        ));
    }
    let template = controller.new_inputs();
    let mut inputs = Vec::with_capacity(PERIOD_STEPS);
    for i in 0..PERIOD_STEPS {
        let t = i as f64 * dt;
        let mut inp = template.clone();
        inp.time = t;
        inp.use_builtin_trajectory = false;
        for (k, (ai, qg)) in inp.arms.iter_mut().zip(&q_grasp).enumerate() {
            #[allow(clippy::needless_range_loop)] // q, q̇ and q_grasp share the index
            for j in 0..qg.len() {
                let ph = 0.7 * j as f64 + 1.3 * k as f64;
                let amp = 0.02;
                ai.q[j] = qg[j] + amp * (w * t + ph).sin();
                ai.dq[j] = amp * w * (w * t + ph).cos();
            }
            // sensor frame: a squeeze along the flange z, the weight share, small moments
            let ph = 0.9 * k as f64;
            ai.wrench = Vec6::new(
                2.0 * (w * t + ph).sin(),
                -1.0 + 0.5 * (w * t).cos(),
                8.0 + 1.5 * (w * t + ph).cos(),
                0.2 * (w * t).sin(),
                -0.1 + 0.05 * (w * t + ph).sin(),
                0.05 * (w * t).cos(),
            );
        }
        // desired object motion: ±1 cm, ±2° about a tilted axis
        let a = 0.01;
        let (s, c) = (w * t).sin_cos();
        let axis = Vec3::new(0.3, -0.5, 0.8).normalize();
        let ang = 0.035;
        let phi = axis * (ang * s);
        inp.desired = Motion {
            pos: box_centre + Vec3::new(a * s, 0.5 * a * c, 0.7 * a * s),
            quat: Quaternion::from_rotation_vector(&phi),
            lin_vel: Vec3::new(a * w * c, -0.5 * a * w * s, 0.7 * a * w * c),
            ang_vel: axis * (ang * w * c),
            lin_acc: Vec3::new(-a * w * w * s, -0.5 * a * w * w * c, -0.7 * a * w * w * s),
            ang_acc: axis * (-ang * w * w * s),
        };
        inputs.push(inp);
    }
    MultiArmScenario {
        config: cfg,
        controller,
        inputs,
        q_grasp,
    }
}

/// The dual-iiwa14 scenario of `configs/MultiArmImpedance.toml` in `mode`.
pub fn dual_iiwa(mode: Mode) -> MultiArmScenario {
    multi_arm(mode, 2, &ArmKind::iiwa14())
}

/// A multi-point controller and one recorded period of closed-loop inputs.
pub struct MultiPointScenario {
    pub config: mp::MultiPointConfig,
    pub controller: mp::MultiPointController,
    pub inputs: Vec<mp::Inputs>,
}

/// Runs `config` in closed loop on a plant with the same model for `PERIOD_STEPS` periods (RK4,
/// torque held over the period; a joint-torque disturbance `disturbance(t)` keeps a hold task
/// moving, in rad/s² times the joint's inertia) and records the inputs the controller saw.
pub fn multi_point(config_name: &str, disturbance: f64) -> MultiPointScenario {
    let cfg = mp::MultiPointConfig::from_file(&repo().join("configs").join(config_name))
        .expect("config parses");
    let mut ctrl = mp::MultiPointController::new(&cfg, &repo()).expect("controller builds");
    let model = ctrl.model().clone();
    let n = model.nv;
    let dt = cfg.control_period;
    let mut data = Data::new(&model);
    let mut q = DVector::from_column_slice(cfg.initial_posture.as_deref().unwrap());
    let mut dq = DVector::zeros(n);
    let mut ddq = DVector::zeros(n);
    let mut inp = mp::Inputs::new(&ctrl);
    let mut out = mp::Outputs::new(&ctrl);
    let mut inputs = Vec::with_capacity(PERIOD_STEPS);
    let w = 2.0 * std::f64::consts::PI / (PERIOD_STEPS as f64 * dt);
    // the disturbance is an acceleration: scaled by each joint's inertia at the start posture
    compute_all_terms(&model, &mut data, q.as_slice(), dq.as_slice());
    let scale: Vec<f64> = (0..n).map(|j| data.mass_matrix[(j, j)]).collect();
    let accel =
        |q: &DVector<f64>, v: &DVector<f64>, tau: &DVector<f64>, t: f64, data: &mut Data| {
            let mut tau = tau.clone();
            for j in 0..n {
                tau[j] += disturbance * scale[j] * (w * t + j as f64).sin();
            }
            forward_dynamics(&model, data, q.as_slice(), v.as_slice(), tau.as_slice())
                .unwrap()
                .clone()
        };
    for i in 0..PERIOD_STEPS {
        let t = i as f64 * dt;
        inp.time = t;
        inp.q.copy_from(&q);
        inp.dq.copy_from(&dq);
        inp.ddq.copy_from(&ddq);
        inputs.push(inp.clone());
        ctrl.step(&inp, &mut out);
        assert_eq!(
            out.fault,
            mp::FaultCode::None,
            "closed loop of {config_name} faulted at step {i}: {:?}",
            ctrl.terms().tau_unclamped
        );
        let tau = out.tau.clone();
        // RK4 over one period
        let (k1q, k1v) = (dq.clone(), accel(&q, &dq, &tau, t, &mut data));
        let (q2, v2) = (&q + &k1q * (dt / 2.0), &dq + &k1v * (dt / 2.0));
        let (k2q, k2v) = (v2.clone(), accel(&q2, &v2, &tau, t + dt / 2.0, &mut data));
        let (q3, v3) = (&q + &k2q * (dt / 2.0), &dq + &k2v * (dt / 2.0));
        let (k3q, k3v) = (v3.clone(), accel(&q3, &v3, &tau, t + dt / 2.0, &mut data));
        let (q4, v4) = (&q + &k3q * dt, &dq + &k3v * dt);
        let (k4q, k4v) = (v4.clone(), accel(&q4, &v4, &tau, t + dt, &mut data));
        q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (dt / 6.0);
        let dv = (&k1v + &k2v * 2.0 + &k3v * 2.0 + &k4v) * (dt / 6.0);
        ddq = dv.clone() / dt;
        dq += dv;
    }
    let controller = mp::MultiPointController::new(&cfg, &repo()).expect("controller builds");
    MultiPointScenario {
        config: cfg,
        controller,
        inputs,
    }
}

/// The paper's planar three-joint arm (configs/MultiPointImpedance.toml, circle of 2 s; one
/// recorded second).
pub fn planar_multi_point() -> MultiPointScenario {
    multi_point("MultiPointImpedance.toml", 0.0)
}

/// The iiwa14 with a pose task and an elbow point (configs/MultiPointImpedance_iiwa14.toml), a
/// hold task disturbed by joint torques of M_jj · 5 rad/s².
pub fn iiwa_multi_point() -> MultiPointScenario {
    multi_point("MultiPointImpedance_iiwa14.toml", 5.0)
}
