//! The multi-arm impedance controller: one `step` per control period from joint states, wrist
//! wrenches and the desired object motion to joint torques, without allocation.
//!
//! Data flow of one step (world frame unless noted):
//! 1. validate the inputs (fault policy in `safety`);
//! 2. per arm, one fixed-size all-terms pass (`kernel::ArmKernel`), Cholesky of M, the control frame Σ_k (pose, twist,
//!    J, J̇q̇) and the wrist wrench moved to Σ_k's origin;
//! 3. the object pose as the arms' kinematics see it: each arm gives p_e = p_k + R_k ᵉs_k,
//!    R_e = R_k; the controller reports the **average over the arms** (positions averaged,
//!    sign-aligned quaternions summed and normalised, twists averaged);
//! 4. h_e = W h (eq. 4) and h_I = V V† h (eq. 6) with W evaluated at the measured R_e;
//! 5. desired object motion (input or built-in quintic trajectory);
//! 6. object reference: the object impedance (eqs. 20-21) in modes `object_impedance`/`both`,
//!    else the desired motion (eq. 12);
//! 7. per arm: Σ_kd = C(object reference) (eqs. 7, 25); in modes `internal_impedance`/`both`
//!    the internal impedance (eqs. 26-27) displaces it by h_Ik to Σ_kr (eq. 28), else Σ_kr = Σ_kd;
//! 8. inner loop (eqs. 8-11) in the arm's base frame, then torque and torque-rate limits.

use super::config::{
    ArmParams, ConfigError, Mode, MultiArmConfig, MultiArmParams, start_pose, vec6,
};
use super::ft_sensor::{
    FtSensor, FtSensorParams, state_fingerprint, wrench_at_end_effector, wrench_at_sensor,
};
use super::grasp::Grasp;
use super::impedance::{
    Impedance3, ImpedanceState, InternalImpedance, ObjectImpedance, ObjectImpedanceParams,
};
use super::inner_loop::{
    EndEffectorState, InnerLoop, InnerLoopFailure, InnerLoopGains, InnerLoopReport,
    NullSpaceParams, SingularityParams,
};
use super::kernel::{ArmKernel, LanePair, PairTorqueInputs};
use super::motion::Motion;
use super::orientation::Quaternion;
use super::safety::{
    FaultEvent, FaultPhase, FaultPolicy, FaultState, MessageBuffer, TorqueLimits, desired_beyond,
    status,
};
use super::trajectory::{PiecewiseTrajectory, Waypoint};
use super::tuning;
use crate::control::envelope::Envelope;
use crate::control::joint_torque::{JointTorqueWrench, WrenchSource};
use crate::control::observer::DisturbanceObserver;
use crate::dynamics::fixed::NotPositiveDefinite;
use crate::dynamics::spatial::{Mat3, Pose, Vec3, Vec6, rotate6};
use crate::dynamics::{Model, load_urdf_file};
use nalgebra::DVector;
use std::fmt::Write as _;
use std::path::Path;

/// Inputs of one arm for one step.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmInputs {
    /// joint positions, rad or m (n)
    pub q: Vec<f64>,
    /// joint velocities, rad/s or m/s (n)
    pub dq: Vec<f64>,
    /// raw wrist wrench [f; μ] in the sensor frame, the flange acting on the object, N and N.m (6)
    pub wrench: Vec6,
    /// measured link-side joint torques τ_J, N.m (n); read by an arm whose sensing source is
    /// `joint_torque`, ignored otherwise
    pub joint_torque: Vec<f64>,
}

/// Inputs of one step (allocate once with `MultiArmController::new_inputs`).
#[derive(Clone, Debug, PartialEq)]
pub struct Inputs {
    /// current time, s (drives the built-in trajectory)
    pub time: f64,
    /// per arm (N)
    pub arms: Vec<ArmInputs>,
    /// desired object motion Σ_ed (world frame), used when `use_builtin_trajectory` is false;
    /// the quaternion need not be normalised or sign-continuous
    pub desired: Motion,
    /// evaluate the built-in trajectory at `time` instead of `desired`
    pub use_builtin_trajectory: bool,
}

/// Outputs and diagnostics of one arm.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmOutputs {
    /// joint torques, N.m or N (n), always finite
    pub tau: Vec<f64>,
    /// control frame Σ_k as measured (pose and twist), world frame
    pub measured: Motion,
    /// reference Σ_kr tracked by the inner loop, world frame
    pub reference: Motion,
    /// h_k: filtered, bias-corrected wrench at the end-effector point, world frame (6)
    pub wrench: Vec6,
    /// h_Ik: internal part of h_k (eq. 6), world frame (6)
    pub internal_wrench: Vec6,
    /// |f_Ik|, N
    pub internal_force_norm: f64,
    /// |μ_Ik|, N.m
    pub internal_moment_norm: f64,
    /// p_kr − p_k, world frame, m (3)
    pub pos_error: Vec3,
    /// R_k ᵏε_{kr,k} (≈ half the rotation vector), world frame (3)
    pub ori_error: Vec3,
    /// √det(J Jᵀ)
    pub manipulability: f64,
    /// smallest singular value of J (estimate)
    pub sigma_min: f64,
    /// damped-least-squares λ² in use
    pub dls_damping: f64,
    pub near_singular: bool,
    /// d̂ of eq. (8): the joint torque the model misses (observer estimate), N.m (n)
    pub disturbance: Vec<f64>,
    /// a torque limit clipped the command this step
    pub saturated: bool,
    /// the rate limit clipped the command this step
    pub rate_limited: bool,
    pub sensor_frozen: bool,
}

/// Outputs of one step (allocate once with `MultiArmController::new_outputs`). `tau`, the flags,
/// `status` and `phase` are those of the current period (`step` or `step_command`); the
/// diagnostics (the rest, filled by `step` or `MultiArmController::diagnostics`) are those of the
/// last period the control law ran (phase Normal or Recovering), kept through a fault.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    pub arms: Vec<ArmOutputs>,
    /// object pose and twist from the arms' kinematics (average over the arms), world frame
    pub object_measured: Motion,
    /// desired object motion Σ_ed in use, world frame
    pub object_desired: Motion,
    /// object reference Σ_er after the object impedance, world frame
    pub object_reference: Motion,
    /// h_e = W h, the wrench the arms apply to the object about its origin, world frame (6)
    pub object_wrench: Vec6,
    /// p_ed − p_e, world frame, m (3)
    pub object_pos_error: Vec3,
    /// R_e ᵉε_{ed,e}, world frame (3)
    pub object_ori_error: Vec3,
    /// rotation angle between Σ_ed and Σ_e, rad
    pub object_angle_error: f64,
    /// status bits (`safety::status`)
    pub status: u32,
    pub phase: FaultPhase,
}

/// Outcome of a step, for the FMI layer (Ok → fmi2OK, Warning → fmi2Warning, Fault →
/// fmi2Discard or fmi2Warning as the layer decides).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepStatus {
    Ok,
    Warning,
    Fault,
}

/// Runtime of one arm: model, workspace, loops and per-step buffers.
#[derive(Clone, Debug)]
struct Arm {
    model: Model,
    /// fixed-size workspace of the dynamics and the inner loop
    kernel: ArmKernel,
    /// base pose in the world
    base: Pose,
    base_quat: Quaternion,
    /// control frame Σ_k (flange frame rotated by the grasp rotation)
    control_frame: usize,
    inner: InnerLoop,
    sensor: FtSensor,
    /// d̂ of eq. (8)
    observer: DisturbanceObserver,
    /// where h_k comes from
    source: WrenchSource,
    /// τ̂_ext and its tare, for the `joint_torque` source
    joint_torque: JointTorqueWrench,
    /// Jᵀ h_k the model expects at the start, scratch (n)
    expected: DVector<f64>,
    /// τ − n − Jᵀh of this period for the observer, scratch (n)
    balance: DVector<f64>,
    /// h_k unfiltered (bias and sign applied) at Σ_k's origin, arm base frame (6): the
    /// observer's balance uses the wrench of this period, not the filter's lagged one
    wrench_raw_base: Vec6,
    /// the control law read this period's wrench (the observer may record the period)
    observed: bool,
    internal: InternalImpedance,
    limits: TorqueLimits,
    /// position limits and velocity limits from the URDF (n)
    lower: Vec<f64>,
    upper: Vec<f64>,
    vmax: Vec<f64>,
    /// the input bounds of the fault policy, set with the parameters: lower − margin,
    /// upper + margin, factor · vmax (n)
    q_min: Vec<f64>,
    q_max: Vec<f64>,
    dq_max: Vec<f64>,
    /// |stick| (m) and the envelope of meaningful desired object motions (`envelope`)
    stick: f64,
    envelope: Envelope,
    /// null-space posture is taken from the first valid state
    posture_from_initial: bool,
    posture_captured: bool,
    ee: EndEffectorState,
    ee_world: Motion,
    wrench_world: Vec6,
    wrench_base: Vec6,
    internal_world: Vec6,
    reference_world: Motion,
    report: InnerLoopReport,
    state_valid: bool,
    /// g(q) at the last valid state, N.m (n)
    gravity_lv: DVector<f64>,
    /// safe-torque damping per joint at the last valid state, min(d_safe, ½ M_ii / h) (n)
    damping_lv: DVector<f64>,
    /// control torque, safe torque (formed in the phases that use it), held torque, blend start,
    /// command scratch, last output (n)
    tau_ctrl: DVector<f64>,
    tau_safe: DVector<f64>,
    tau_hold: DVector<f64>,
    tau_from: DVector<f64>,
    tau_cmd: DVector<f64>,
    tau_out: DVector<f64>,
    has_output: bool,
    saturated: bool,
    rate_limited: bool,
    /// warnings already logged (status bits)
    warned: u32,
}

/// Cooperative impedance controller for N ≥ 2 arms rigidly holding one object.
#[derive(Clone, Debug)]
pub struct MultiArmController {
    config: MultiArmConfig,
    initial_params: MultiArmParams,
    params: MultiArmParams,
    dt: f64,
    mode: Mode,
    gravity: Vec3,
    arms: Vec<Arm>,
    grasp: Grasp,
    object_imp: ObjectImpedance,
    trajectory: PiecewiseTrajectory,
    trajectory_from_measured: bool,
    trajectory_started: bool,
    fault: FaultState,
    control_started: bool,
    /// restart the impedance displacements at the measured poses at the next control step
    restart_impedances: bool,
    steps: u64,
    desired_memory: Option<Quaternion>,
    object_memory: Option<Quaternion>,
    /// h_k of every arm, world frame (N)
    wrenches: Vec<Vec6>,
    /// h_Ik of every arm, world frame (N)
    internal: Vec<Vec6>,
    object_measured: Motion,
    object_desired: Motion,
    object_reference: Motion,
    object_wrench: Vec6,
    messages: MessageBuffer,
    detail: MessageBuffer,
    /// (k, pair): arms k and k + 1 share one model and are evaluated together in SIMD lanes
    lane_pairs: Vec<(usize, LanePair)>,
    /// evaluate the lane pairs together (off: every arm alone, for comparisons)
    use_lane_pairs: bool,
    /// the lane pairs also compute the inner-loop torques in lanes (off: one arm at a time after
    /// the pair's evaluation, for comparisons)
    lane_torque: bool,
    /// controller-wide warnings already logged (status bits)
    warned: u32,
    /// the parameters last set; `params` moves to them while `blending` (`tuning`)
    target_params: MultiArmParams,
    blending: bool,
    /// per arm, whether its lane pair evaluated it in this step (the state is then in `Arm::ee`)
    /// and with what outcome (N)
    evaluated: Vec<Option<Result<(), NotPositiveDefinite>>>,
}

/// What `arm_reference` advances in one arm: internal-impedance state, internal wrench and
/// reference (world), the inner loop's measured-orientation sign memory.
type ReferenceState = (ImpedanceState, Vec6, Motion, Quaternion, bool);

impl Arm {
    /// q ∈ [lower − margin, upper + margin], |q̇| ≤ factor · vmax: the bounds of `validate_inputs`.
    fn set_input_bounds(&mut self, policy: &FaultPolicy, dt: f64) {
        for i in 0..self.lower.len() {
            self.q_min[i] = self.lower[i] - policy.position_margin;
            self.q_max[i] = self.upper[i] + policy.position_margin;
            self.dq_max[i] = policy.velocity_factor * self.vmax[i];
        }
        self.envelope = Envelope::new(&self.model, self.stick, policy.velocity_factor, dt);
    }

    fn reference_state(&self) -> ReferenceState {
        (
            self.internal.imp.state,
            self.internal_world,
            self.reference_world,
            self.inner.quat_memory,
            self.inner.memory_valid,
        )
    }

    /// Puts back a `reference_state`: a pair's second arm whose reference ran before the first
    /// arm's torque failed, which the one-arm order would never have reached.
    fn restore_reference_state(&mut self, s: ReferenceState) {
        (
            self.internal.imp.state,
            self.internal_world,
            self.reference_world,
            self.inner.quat_memory,
            self.inner.memory_valid,
        ) = s;
    }
}

const MESSAGE_CAPACITY: usize = 2048;

impl MultiArmController {
    /// Loads the arm models from `resources_dir`, validates every parameter and allocates all
    /// workspaces.
    pub fn new(config: &MultiArmConfig, resources_dir: &Path) -> Result<Self, ConfigError> {
        config.validate()?;
        let mut models = Vec::with_capacity(config.arms.len());
        for (k, a) in config.arms.iter().enumerate() {
            let path = resources_dir.join(&a.urdf);
            models.push(load_urdf_file(&path).map_err(|e| ConfigError::Model {
                parameter: format!("arms[{k}].urdf"),
                value: a.urdf.clone(),
                message: e.to_string(),
            })?);
        }
        Self::from_models(config, models)
    }

    /// As [`MultiArmController::new`] with the arm models already parsed (`models[k]` is the URDF
    /// `config.arms[k].urdf` names, as loaded, e.g. through an FMU's resource reader); the
    /// `urdf` paths are then only checked, not read.
    pub fn from_models(config: &MultiArmConfig, models: Vec<Model>) -> Result<Self, ConfigError> {
        config.validate()?;
        if models.len() != config.arms.len() {
            return Err(super::config::invalid(
                "arms",
                models.len(),
                format!(
                    "one parsed model per configured arm ({})",
                    config.arms.len()
                ),
            ));
        }
        let dt = config.control_period;
        let g_world = Vec3::new(config.gravity[0], config.gravity[1], config.gravity[2]);
        let gains = InnerLoopGains {
            kp_pos: config.inner_loop.kp_pos.to_matrix("inner_loop.kp_pos")?,
            kv_pos: config.inner_loop.kv_pos.to_matrix("inner_loop.kv_pos")?,
            kp_ori: config.inner_loop.kp_ori.to_matrix("inner_loop.kp_ori")?,
            kv_ori: config.inner_loop.kv_ori.to_matrix("inner_loop.kv_ori")?,
        };
        let singularity = SingularityParams {
            sigma_threshold: config.singularity.sigma_threshold,
            max_damping: config.singularity.max_damping,
        };
        let oi = &config.object_impedance;
        let object = ObjectImpedanceParams {
            mass: config.object.mass,
            inertia: config.object.inertia.to_matrix("object.inertia")?,
            alpha_p: oi.alpha_p,
            alpha_eps: oi.alpha_eps,
            damping_p: oi.damping_p.to_matrix("object_impedance.damping_p")?,
            stiffness_p: oi.stiffness_p.to_matrix("object_impedance.stiffness_p")?,
            damping_eps: oi.damping_eps.to_matrix("object_impedance.damping_eps")?,
            stiffness_eps: oi
                .stiffness_eps
                .to_matrix("object_impedance.stiffness_eps")?,
        };
        let ii = &config.internal_impedance;
        let internal_p = Impedance3 {
            mass: ii.mass_p.to_matrix("internal_impedance.mass_p")?,
            damping: ii.damping_p.to_matrix("internal_impedance.damping_p")?,
            stiffness: ii.stiffness_p.to_matrix("internal_impedance.stiffness_p")?,
        };
        let internal_eps = Impedance3 {
            mass: ii.mass_eps.to_matrix("internal_impedance.mass_eps")?,
            damping: ii.damping_eps.to_matrix("internal_impedance.damping_eps")?,
            stiffness: ii
                .stiffness_eps
                .to_matrix("internal_impedance.stiffness_eps")?,
        };

        let mut parsed = models;
        let mut models = Vec::with_capacity(config.arms.len());
        let mut arm_params = Vec::with_capacity(config.arms.len());
        for (k, (a, mut model)) in config.arms.iter().zip(parsed.drain(..)).enumerate() {
            let n = model.nv;
            if n < 6 {
                return Err(super::config::invalid(
                    format!("arms[{k}].urdf"),
                    format!("{} ({n} joints)", a.urdf),
                    ">= 6 movable joints",
                ));
            }
            let base = Pose::from_xyz_rpy(a.base_xyz, a.base_rpy);
            model.gravity = base.rot.transpose() * g_world;
            let frame_err =
                |name: &str, value: &str, e: crate::dynamics::ModelError| ConfigError::Model {
                    parameter: format!("arms[{k}].{name}"),
                    value: value.to_string(),
                    message: e.to_string(),
                };
            model
                .frame_id(&a.ee_frame)
                .map_err(|e| frame_err("ee_frame", &a.ee_frame, e))?;
            let sensor_name = a.sensor_frame.clone().unwrap_or_else(|| a.ee_frame.clone());
            model
                .frame_id(&sensor_name)
                .map_err(|e| frame_err("sensor_frame", &sensor_name, e))?;
            let grasp_rot = Pose::from_xyz_rpy([0.0; 3], a.grasp_rpy);
            model
                .add_frame(&format!("tandem_control_frame_{k}"), &a.ee_frame, grasp_rot)
                .map_err(|e| frame_err("ee_frame", &a.ee_frame, e))?;
            let per_joint = |name: &str,
                             v: &Option<Vec<f64>>,
                             default: DVector<f64>|
             -> Result<DVector<f64>, ConfigError> {
                match v {
                    None => Ok(default),
                    Some(v) if v.len() == n => Ok(DVector::from_column_slice(v)),
                    Some(v) => Err(super::config::invalid(
                        format!("arms[{k}].{name}"),
                        v,
                        format!("{n} entries (one per joint)"),
                    )),
                }
            };
            let torque_limits =
                per_joint("torque_limits", &a.torque_limits, model.effort_limits())?;
            let null_stiffness = per_joint(
                "null_stiffness",
                &a.null_stiffness,
                DVector::from_element(n, config.null_space.stiffness),
            )?;
            let null_damping = per_joint(
                "null_damping",
                &a.null_damping,
                DVector::from_element(n, config.null_space.damping),
            )?;
            let posture = per_joint("posture", &a.posture, DVector::zeros(n))?;
            let sensor = FtSensorParams {
                bias: vec6(&a.sensor.bias),
                cutoff_hz: a.sensor.cutoff_hz.unwrap_or(config.sensing.cutoff_hz),
                negate: a.sensor.negate,
            };
            arm_params.push(ArmParams {
                torque_limits,
                null_stiffness,
                null_damping,
                posture,
                sensor,
            });
            models.push(model);
        }
        let params = MultiArmParams {
            gains,
            singularity,
            object,
            internal_p,
            internal_eps,
            torque_rate: config.limits.torque_rate,
            wrench_compensation: config.sensing.wrench_compensation,
            observer_bandwidth: config.observer.bandwidth,
            parameter_time_constant: config.limits.parameter_time_constant,
            impedance_limits: config.impedance_limits.to_limits(),
            fault: config.fault.to_policy(),
            arms: arm_params,
        };
        let dofs: Vec<usize> = models.iter().map(|m| m.nv).collect();
        params.validate(&dofs)?;

        let sticks: Vec<Vec3> = config
            .arms
            .iter()
            .map(|a| Vec3::new(a.stick[0], a.stick[1], a.stick[2]))
            .collect();
        let grasp = Grasp::new(&sticks, config.load_shares.as_deref()).map_err(|m| {
            ConfigError::Invalid {
                parameter: "arms[*].stick".into(),
                value: format!(
                    "{:?}",
                    config.arms.iter().map(|a| a.stick).collect::<Vec<_>>()
                ),
                bound: m,
            }
        })?;
        let mut object_imp = ObjectImpedance::new(params.object, dt).ok_or_else(|| {
            super::config::invalid(
                "object_impedance",
                "(α − 1) m_e, J_e",
                "an invertible reference mass",
            )
        })?;
        object_imp.imp.limits = params.impedance_limits;

        let mut arms = Vec::with_capacity(models.len());
        for (k, model) in models.into_iter().enumerate() {
            let a = &config.arms[k];
            let p = &params.arms[k];
            let n = model.nv;
            let base = Pose::from_xyz_rpy(a.base_xyz, a.base_rpy);
            let base_quat = Quaternion::from_rotation_matrix(&base.rot);
            let control_frame = model
                .frame_id(&format!("tandem_control_frame_{k}"))
                .expect("frame added above");
            let sensor_frame = model
                .frame_id(a.sensor_frame.as_deref().unwrap_or(&a.ee_frame))
                .expect("checked above");
            let null_space = NullSpaceParams {
                stiffness: p.null_stiffness.clone(),
                damping: p.null_damping.clone(),
                posture: p.posture.clone(),
            };
            let inner = InnerLoop::new(
                &model,
                control_frame,
                params.gains.rotated(&base.rot),
                null_space,
                params.singularity,
            );
            let mut internal = InternalImpedance::new(params.internal_p, params.internal_eps, dt)
                .ok_or_else(|| {
                super::config::invalid("internal_impedance", "M_pI, M_εI", "invertible")
            })?;
            internal.imp.limits = params.impedance_limits;
            let lower = model.joints.iter().map(|j| j.limits.lower).collect();
            let upper = model.joints.iter().map(|j| j.limits.upper).collect();
            let vmax = model.joints.iter().map(|j| j.limits.velocity).collect();
            let kernel = ArmKernel::new(&model, control_frame, sensor_frame).ok_or_else(|| {
                super::config::invalid(
                    format!("arms[{k}].ee_frame"),
                    &a.ee_frame,
                    "a frame on a moving link",
                )
            })?;
            arms.push(Arm {
                kernel,
                base,
                base_quat,
                control_frame,
                inner,
                sensor: FtSensor::new(p.sensor, dt),
                observer: DisturbanceObserver::new(n, params.observer_bandwidth),
                source: a.sensor.source,
                joint_torque: JointTorqueWrench::new(
                    n,
                    config.sensing.joint_torque_bandwidth,
                    config.sensing.joint_torque_tare,
                    dt,
                ),
                expected: DVector::zeros(n),
                balance: DVector::zeros(n),
                wrench_raw_base: Vec6::zeros(),
                observed: false,
                internal,
                limits: TorqueLimits {
                    limits: p.torque_limits.clone(),
                    rate: params.torque_rate,
                },
                q_min: vec![0.0; n],
                q_max: vec![0.0; n],
                dq_max: vec![0.0; n],
                stick: sticks[k].norm(),
                envelope: Envelope::new(&model, sticks[k].norm(), params.fault.velocity_factor, dt),
                lower,
                upper,
                vmax,
                posture_from_initial: a.posture.is_none(),
                posture_captured: false,
                ee: EndEffectorState::default(),
                ee_world: Motion::default(),
                wrench_world: Vec6::zeros(),
                wrench_base: Vec6::zeros(),
                internal_world: Vec6::zeros(),
                reference_world: Motion::default(),
                report: InnerLoopReport::default(),
                state_valid: false,
                gravity_lv: DVector::zeros(n),
                damping_lv: DVector::zeros(n),
                tau_ctrl: DVector::zeros(n),
                tau_safe: DVector::zeros(n),
                tau_hold: DVector::zeros(n),
                tau_from: DVector::zeros(n),
                tau_cmd: DVector::zeros(n),
                tau_out: DVector::zeros(n),
                has_output: false,
                saturated: false,
                rate_limited: false,
                warned: 0,
                model,
            });
        }
        for a in arms.iter_mut() {
            a.set_input_bounds(&params.fault, dt);
        }
        let t = &config.trajectory;
        let waypoints: Vec<Waypoint> = t
            .waypoints
            .iter()
            .map(|w| Waypoint {
                pos: Vec3::new(w.xyz[0], w.xyz[1], w.xyz[2]),
                quat: Quaternion::from_rpy(w.rpy),
                duration: w.duration,
            })
            .collect();
        let (start_p, start_q) =
            start_pose(&t.start).unwrap_or((Vec3::zeros(), Quaternion::IDENTITY));
        let trajectory =
            PiecewiseTrajectory::new(t.start_time, start_p, start_q, &waypoints, t.relative);
        let n_arms = arms.len();
        let mut lane_pairs = Vec::new();
        let mut k = 0;
        while k + 1 < n_arms {
            let (a, b) = (&arms[k], &arms[k + 1]);
            match LanePair::new(&a.model, &b.model, &a.kernel, &b.kernel) {
                Some(p) => {
                    lane_pairs.push((k, p));
                    k += 2;
                }
                None => k += 1,
            }
        }
        Ok(Self {
            config: config.clone(),
            initial_params: params.clone(),
            target_params: params.clone(),
            params,
            dt,
            mode: config.mode,
            gravity: g_world,
            arms,
            grasp,
            object_imp,
            trajectory,
            trajectory_from_measured: start_pose(&t.start).is_none(),
            trajectory_started: false,
            fault: FaultState::default(),
            control_started: false,
            restart_impedances: true,
            steps: 0,
            desired_memory: None,
            object_memory: None,
            wrenches: vec![Vec6::zeros(); n_arms],
            internal: vec![Vec6::zeros(); n_arms],
            object_measured: Motion::default(),
            object_desired: Motion::default(),
            object_reference: Motion::default(),
            object_wrench: Vec6::zeros(),
            messages: MessageBuffer::with_capacity(MESSAGE_CAPACITY),
            detail: MessageBuffer::with_capacity(256),
            lane_pairs,
            use_lane_pairs: true,
            lane_torque: true,
            evaluated: vec![None; n_arms],
            warned: 0,
            blending: false,
        })
    }

    /// Evaluate consecutive arms of one model together in SIMD lanes (default on; same results to
    /// round-off). Off: every arm alone.
    pub fn set_lane_pairs(&mut self, on: bool) {
        self.use_lane_pairs = on;
    }

    /// With lane pairs on, also compute each pair's inner-loop torques in SIMD lanes (default on;
    /// bit-identical results). Off: the pair's torques one arm at a time.
    pub fn set_lane_torque(&mut self, on: bool) {
        self.lane_torque = on;
    }

    /// Number of arm pairs evaluated together in SIMD lanes.
    pub fn lane_pair_count(&self) -> usize {
        if self.use_lane_pairs {
            self.lane_pairs.len()
        } else {
            0
        }
    }

    /// Reads `config_file` (TOML) and builds the controller with models from `resources_dir`.
    pub fn from_file(config_file: &Path, resources_dir: &Path) -> Result<Self, ConfigError> {
        Self::new(&MultiArmConfig::from_file(config_file)?, resources_dir)
    }

    pub fn config(&self) -> &MultiArmConfig {
        &self.config
    }

    pub fn num_arms(&self) -> usize {
        self.arms.len()
    }

    /// Joint count of arm k.
    pub fn arm_dofs(&self, k: usize) -> usize {
        self.arms[k].model.nv
    }

    /// Model of arm k (with the added control frame, gravity in the arm's base frame).
    pub fn model(&self, k: usize) -> &Model {
        &self.arms[k].model
    }

    /// Index of arm k's control frame Σ_k in its model.
    pub fn control_frame(&self, k: usize) -> usize {
        self.arms[k].control_frame
    }

    pub fn grasp(&self) -> &Grasp {
        &self.grasp
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn period(&self) -> f64 {
        self.dt
    }

    pub fn fault_phase(&self) -> FaultPhase {
        self.fault.phase
    }

    /// Number of steps taken since construction or `reset`.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The tunable parameters in force.
    pub fn params(&self) -> &MultiArmParams {
        &self.params
    }

    /// Log lines produced by the last `step` (empty if none); each event is reported once.
    pub fn log_messages(&self) -> &str {
        self.messages.as_str()
    }

    /// Internal impedance state of arm k (displacement of Σ_kr from Σ_kd).
    pub fn internal_impedance_state(&self, k: usize) -> &ImpedanceState {
        &self.arms[k].internal.imp.state
    }

    /// Object impedance state (displacement of Σ_er from Σ_ed).
    pub fn object_impedance_state(&self) -> &ImpedanceState {
        &self.object_imp.imp.state
    }

    /// Inputs sized for this controller (zero joint states, built-in trajectory per the config).
    pub fn new_inputs(&self) -> Inputs {
        Inputs {
            time: 0.0,
            arms: self
                .arms
                .iter()
                .map(|a| ArmInputs {
                    q: vec![0.0; a.model.nv],
                    dq: vec![0.0; a.model.nv],
                    wrench: Vec6::zeros(),
                    joint_torque: vec![0.0; a.model.nv],
                })
                .collect(),
            desired: Motion::default(),
            use_builtin_trajectory: self.config.trajectory.use_builtin,
        }
    }

    /// Outputs sized for this controller.
    pub fn new_outputs(&self) -> Outputs {
        Outputs {
            arms: self
                .arms
                .iter()
                .map(|a| ArmOutputs {
                    tau: vec![0.0; a.model.nv],
                    measured: Motion::default(),
                    reference: Motion::default(),
                    wrench: Vec6::zeros(),
                    internal_wrench: Vec6::zeros(),
                    internal_force_norm: 0.0,
                    internal_moment_norm: 0.0,
                    pos_error: Vec3::zeros(),
                    ori_error: Vec3::zeros(),
                    manipulability: 0.0,
                    sigma_min: 0.0,
                    dls_damping: 0.0,
                    near_singular: false,
                    disturbance: vec![0.0; a.model.nv],
                    saturated: false,
                    rate_limited: false,
                    sensor_frozen: false,
                })
                .collect(),
            object_measured: Motion::default(),
            object_desired: Motion::default(),
            object_reference: Motion::default(),
            object_wrench: Vec6::zeros(),
            object_pos_error: Vec3::zeros(),
            object_ori_error: Vec3::zeros(),
            object_angle_error: 0.0,
            status: 0,
            phase: FaultPhase::Normal,
        }
    }

    /// Validates `params` and puts them in force; on error the parameters in force are kept.
    /// Once control has started and with `parameter_time_constant` > 0 the gains and impedances
    /// move to the new values through the filter of `tuning` (the rest at once). Allocates
    /// (outside the step).
    pub fn apply_params(&mut self, params: &MultiArmParams) -> Result<(), ConfigError> {
        let smooth = self.control_started && params.parameter_time_constant > 0.0;
        if !smooth {
            self.apply_now(params)?;
            self.target_params = params.clone();
            self.blending = false;
            return Ok(());
        }
        // the target must be valid on its own (its impedances discretisable), not only the blends
        let dofs: Vec<usize> = self.arms.iter().map(|a| a.model.nv).collect();
        params.validate(&dofs)?;
        ObjectImpedance::new(params.object, self.dt).ok_or_else(|| {
            super::config::invalid(
                "object_impedance",
                "(α − 1) m_e, J_e",
                "an invertible reference mass",
            )
        })?;
        InternalImpedance::new(params.internal_p, params.internal_eps, self.dt).ok_or_else(
            || super::config::invalid("internal_impedance", "M_pI, M_εI", "invertible"),
        )?;
        let now = tuning::with_continuous_of(params, &self.params);
        self.apply_now(&now)?;
        self.blending = now != *params;
        self.target_params = params.clone();
        Ok(())
    }

    /// One period of the parameter filter (`tuning`), allocation-free: the blended gains and
    /// impedances into the loops (a blend of valid parameters is valid, so the discretisations
    /// exist).
    fn blend_params(&mut self) {
        let a = -(-self.dt / self.target_params.parameter_time_constant).exp_m1();
        let done = tuning::blend_toward(&mut self.params, &self.target_params, a);
        let (p, dt) = (&self.params, self.dt);
        let _ = self.object_imp.set_params(p.object, dt);
        for (a, ap) in self.arms.iter_mut().zip(&p.arms) {
            let _ = a.internal.imp.set_params(p.internal_p, p.internal_eps, dt);
            a.inner.gains = p.gains.rotated(&a.base.rot);
            a.inner.null_space.stiffness.copy_from(&ap.null_stiffness);
            a.inner.null_space.damping.copy_from(&ap.null_damping);
        }
        self.blending = !done;
    }

    /// `apply_params` without the filter.
    fn apply_now(&mut self, params: &MultiArmParams) -> Result<(), ConfigError> {
        let dofs: Vec<usize> = self.arms.iter().map(|a| a.model.nv).collect();
        params.validate(&dofs)?;
        let dt = self.dt;
        let mut object_imp = self.object_imp.clone();
        object_imp.set_params(params.object, dt).ok_or_else(|| {
            super::config::invalid(
                "object_impedance",
                "(α − 1) m_e, J_e",
                "an invertible reference mass",
            )
        })?;
        let mut internals = Vec::with_capacity(self.arms.len());
        for a in &self.arms {
            let mut i = a.internal.clone();
            i.imp
                .set_params(params.internal_p, params.internal_eps, dt)
                .ok_or_else(|| {
                    super::config::invalid("internal_impedance", "M_pI, M_εI", "invertible")
                })?;
            internals.push(i);
        }
        self.object_imp = object_imp;
        self.object_imp.imp.limits = params.impedance_limits;
        for ((a, p), internal) in self.arms.iter_mut().zip(&params.arms).zip(internals) {
            a.internal = internal;
            a.internal.imp.limits = params.impedance_limits;
            a.inner.gains = params.gains.rotated(&a.base.rot);
            a.inner.singularity = params.singularity;
            a.inner.null_space.stiffness.copy_from(&p.null_stiffness);
            a.inner.null_space.damping.copy_from(&p.null_damping);
            a.inner.null_space.posture.copy_from(&p.posture);
            a.limits.limits.copy_from(&p.torque_limits);
            a.limits.rate = params.torque_rate;
            a.sensor.set_params(p.sensor, dt);
            a.set_input_bounds(&params.fault, dt);
            a.observer.bandwidth = params.observer_bandwidth;
            if !a.observer.enabled() {
                a.observer.reset();
            }
        }
        self.params = params.clone();
        Ok(())
    }

    /// Back to the state right after construction (parameters as configured).
    pub fn reset(&mut self) {
        let p = self.initial_params.clone();
        self.apply_params(&p)
            .expect("the initial parameters were validated");
        self.object_imp.reset();
        for a in self.arms.iter_mut() {
            a.internal.imp.reset();
            a.sensor = FtSensor::new(a.sensor.params, self.dt);
            a.inner.memory_valid = false;
            a.inner.quat_memory = Quaternion::IDENTITY;
            a.inner.singular_vector = nalgebra::Vector6::repeat(1.0 / 6f64.sqrt());
            a.inner.singular_warm = false;
            a.posture_captured = false;
            a.observer.reset();
            a.joint_torque.reset();
            a.observed = false;
            a.wrench_raw_base = Vec6::zeros();
            for v in [
                &mut a.gravity_lv,
                &mut a.damping_lv,
                &mut a.tau_ctrl,
                &mut a.tau_safe,
                &mut a.tau_hold,
                &mut a.tau_from,
                &mut a.tau_cmd,
                &mut a.tau_out,
            ] {
                v.fill(0.0);
            }
            a.has_output = false;
            a.warned = 0;
            a.ee = EndEffectorState::default();
            a.ee_world = Motion::default();
            a.wrench_world = Vec6::zeros();
            a.wrench_base = Vec6::zeros();
            a.internal_world = Vec6::zeros();
            a.reference_world = Motion::default();
            a.report = InnerLoopReport::default();
            a.saturated = false;
            a.rate_limited = false;
        }
        let (p0, q0) = start_pose(&self.config.trajectory.start)
            .unwrap_or((Vec3::zeros(), Quaternion::IDENTITY));
        self.trajectory.restart_from(p0, q0);
        self.trajectory_started = false;
        self.fault = FaultState::default();
        self.control_started = false;
        self.restart_impedances = true;
        self.steps = 0;
        self.desired_memory = None;
        self.object_memory = None;
        self.object_measured = Motion::default();
        self.object_desired = Motion::default();
        self.object_reference = Motion::default();
        self.object_wrench = Vec6::zeros();
        self.messages.clear();
        self.warned = 0;
        self.target_params = self.params.clone();
        self.blending = false;
    }

    /// One control period: torques, status and diagnostics into `out` (allocation-free);
    /// [`step_command`](Self::step_command), then [`diagnostics`](Self::diagnostics).
    pub fn step(&mut self, inputs: &Inputs, out: &mut Outputs) -> StepStatus {
        let status = self.step_command(inputs, out);
        self.diagnostics(out);
        status
    }

    /// One control period without the diagnostics (allocation-free): into `out` only what the
    /// period commands and reports, i.e. each arm's `tau`, `saturated`, `rate_limited` and
    /// `sensor_frozen`, and `status` and `phase`. The other fields keep their values until
    /// [`diagnostics`](Self::diagnostics) fills them: a caller that reads them every k-th period
    /// (a co-simulation step of k control periods, a logger at a lower rate) forms them only then.
    pub fn step_command(&mut self, inputs: &Inputs, out: &mut Outputs) -> StepStatus {
        self.messages.clear();
        self.detail.clear();
        let policy = self.params.fault;
        let dt = self.dt;
        let half_over_dt = 0.5 / dt;
        let mut cause = self.validate_inputs(inputs);
        if self.blending {
            self.blend_params();
        }

        // kinematics and dynamics of every arm whose state is usable (also for the safe torque):
        // first the pairs of arms with one model, in SIMD lanes
        if self.use_lane_pairs {
            for (k, pair) in self.lane_pairs.iter_mut() {
                let k = *k;
                let (lo, hi) = self.arms.split_at_mut(k + 1);
                let (a, b) = (&mut lo[k], &mut hi[0]);
                if !(a.state_valid && b.state_valid) {
                    pair.discard();
                    continue;
                }
                let (ia, ib) = (&inputs.arms[k], &inputs.arms[k + 1]);
                // the states are written into their arms
                let [ra, rb] = pair.evaluate(
                    [&mut a.kernel, &mut b.kernel],
                    [&a.inner, &b.inner],
                    [&ia.q, &ib.q],
                    [&ia.dq, &ib.dq],
                    self.lane_torque,
                    a.observer.enabled()
                        || b.observer.enabled()
                        || a.source == WrenchSource::JointTorque
                        || b.source == WrenchSource::JointTorque,
                    [&mut a.ee, &mut b.ee],
                );
                self.evaluated[k] = Some(ra);
                self.evaluated[k + 1] = Some(rb);
            }
        }
        for (k, a) in self.arms.iter_mut().enumerate() {
            if !a.state_valid {
                a.observer.interrupt();
                a.joint_torque.interrupt();
                continue;
            }
            let (q, dq) = (&inputs.arms[k].q[..], &inputs.arms[k].dq[..]);
            let evaluated = match self.evaluated[k].take() {
                Some(r) => r,
                None => a.kernel.evaluate(&a.inner, q, dq).map(|ee| a.ee = ee),
            };
            match evaluated {
                Ok(()) => {}
                Err(_) => {
                    a.state_valid = false;
                    a.observer.interrupt();
                    a.joint_torque.interrupt();
                    if cause == 0 {
                        let _ = write!(
                            self.detail,
                            "arm {k}: the mass matrix is not positive definite"
                        );
                    }
                    cause |= status::NUMERICAL;
                    continue;
                }
            }
            // explicit damping on a joint of inertia M_ii is stable at the period h only for
            // d < 2 M_ii / h; the safe torque keeps d ≤ ½ M_ii / h
            let kernel = &a.kernel;
            let bound = a.limits.limits.as_slice();
            if a.source == WrenchSource::JointTorque {
                // d̂: the torque sent less the link-side torque measured, the joint's friction
                // (`control::joint_torque`)
                let tau_j = &inputs.arms[k].joint_torque[..];
                a.observer
                    .update(dt, q, dq, bound, |_, y| y.copy_from_slice(tau_j));
                // τ̂_ext bounded at twice the joint's torque limit (a back-driven joint)
                a.expected.copy_from(&a.limits.limits);
                a.expected *= 2.0;
                a.joint_torque.update(
                    dt,
                    q,
                    dq,
                    &inputs.arms[k].joint_torque,
                    a.expected.as_slice(),
                    |x, y| kernel.mass_times(x, y),
                    |t, out| kernel.balance(t, &Vec6::zeros(), out),
                );
            } else {
                a.observer
                    .update(dt, q, dq, bound, |x, y| kernel.mass_times(x, y));
            }
            a.gravity_lv
                .as_mut_slice()
                .copy_from_slice(a.kernel.gravity_torque());
            a.kernel.capped_mass_diagonal(
                policy.safe_damping,
                half_over_dt,
                a.damping_lv.as_mut_slice(),
            );
            if a.posture_from_initial && !a.posture_captured {
                a.inner.null_space.posture.copy_from_slice(q);
                self.params.arms[k].posture.copy_from_slice(q);
                a.posture_captured = true;
            }
        }

        let event = self.fault.update(cause, &policy, dt);
        match event {
            FaultEvent::Entered => self.on_fault_entered(cause),
            FaultEvent::Recovered => {
                for a in self.arms.iter_mut() {
                    a.tau_from.copy_from(&a.tau_out);
                }
                self.restart_impedances = true;
            }
            FaultEvent::None => {}
        }

        let mut warnings = 0u32;
        if matches!(
            self.fault.phase,
            FaultPhase::Normal | FaultPhase::Recovering
        ) {
            match self.control(inputs) {
                Ok(w) => {
                    warnings |= w;
                    // logged only once the control law has run again (a failed retry is silent)
                    if event == FaultEvent::Recovered {
                        self.messages.new_line();
                        let _ = write!(
                            self.messages,
                            "multi-arm controller: inputs valid for {} periods, resuming control (blending over {} s)",
                            policy.recovery_periods, policy.ramp_time
                        );
                    }
                }
                Err(c) => {
                    if self.fault.trip(c, &policy) {
                        self.on_fault_entered(c);
                    } else {
                        for a in self.arms.iter_mut() {
                            a.tau_hold.copy_from(&a.tau_out);
                        }
                    }
                }
            }
        }

        // output torque by phase, then limits; the safe torque only in the phases that use it
        let phase = self.fault.phase;
        let s = self.fault.blend(&policy, dt);
        if matches!(phase, FaultPhase::Ramp | FaultPhase::Safe) {
            self.safe_torques(inputs);
        }
        for a in self.arms.iter_mut() {
            // the phase's command is read where it is (a blend is formed in `tau_cmd`) and limited
            // straight into `tau_out`, which holds the previous output
            let cmd = match phase {
                FaultPhase::Normal => &a.tau_ctrl,
                FaultPhase::Recovering => {
                    a.tau_cmd.copy_from(&a.tau_from);
                    a.tau_cmd.axpy(s, &a.tau_ctrl, 1.0 - s);
                    &a.tau_cmd
                }
                FaultPhase::Hold => &a.tau_hold,
                FaultPhase::Ramp => {
                    a.tau_cmd.copy_from(&a.tau_hold);
                    a.tau_cmd.axpy(s, &a.tau_safe, 1.0 - s);
                    &a.tau_cmd
                }
                FaultPhase::Safe => &a.tau_safe,
            };
            let rep =
                a.limits
                    .apply_into(cmd.as_slice(), a.tau_out.as_mut_slice(), a.has_output, dt);
            a.has_output = true;
            a.saturated = rep.saturated_joint.is_some();
            a.rate_limited = rep.rate_limited;
            if a.saturated {
                warnings |= status::TORQUE_SATURATED;
            }
            if a.rate_limited {
                warnings |= status::RATE_LIMITED;
            }
        }
        // the observer's balance of this period, with the torque actually sent
        for (k, a) in self.arms.iter_mut().enumerate() {
            if a.observed && a.observer.enabled() {
                match a.source {
                    WrenchSource::WristFt => a.kernel.balance(
                        a.tau_out.as_slice(),
                        &a.wrench_raw_base,
                        a.balance.as_mut_slice(),
                    ),
                    WrenchSource::JointTorque => a.balance.copy_from(&a.tau_out),
                }
                a.observer
                    .record(&inputs.arms[k].q, &inputs.arms[k].dq, a.balance.as_slice());
            } else {
                a.observer.interrupt();
            }
            a.observed = false;
        }
        for k in 0..self.arms.len() {
            let a = &self.arms[k];
            if a.saturated && a.warned & status::TORQUE_SATURATED == 0 {
                let j = (0..a.model.nv)
                    .find(|&i| a.tau_out[i].abs() >= a.limits.limits[i])
                    .unwrap_or(0);
                self.messages.new_line();
                let _ = write!(
                    self.messages,
                    "multi-arm controller: arm {k} torque saturated (joint {j} at {} N.m); reported once",
                    a.limits.limits[j]
                );
                self.arms[k].warned |= status::TORQUE_SATURATED;
            }
        }
        self.steps += 1;
        self.fill_command(out, cause, warnings)
    }

    /// τ_safe = g(q_lv) − d ⊙ q̇ per arm, with the damping only for a usable current velocity (a
    /// stale one would be a constant torque).
    fn safe_torques(&mut self, inputs: &Inputs) {
        let policy = self.params.fault;
        for (k, a) in self.arms.iter_mut().enumerate() {
            let (g, d, vmax) = (
                a.gravity_lv.as_slice(),
                a.damping_lv.as_slice(),
                &a.vmax[..],
            );
            if a.state_valid {
                // validated: every q̇ᵢ is finite and plausible
                let dq = &inputs.arms[k].dq;
                for (((t, &g), &d), &v) in
                    a.tau_safe.as_mut_slice().iter_mut().zip(g).zip(d).zip(dq)
                {
                    *t = g - d * v;
                }
                continue;
            }
            let dq = inputs
                .arms
                .get(k)
                .map(|i| &i.dq[..])
                .filter(|d| d.len() == a.model.nv);
            for (i, t) in a.tau_safe.as_mut_slice().iter_mut().enumerate() {
                let v = dq.map_or(0.0, |d| d[i]);
                let v = if v.is_finite() && v.abs() <= policy.velocity_factor * vmax[i] {
                    v
                } else {
                    0.0
                };
                *t = g[i] - d[i] * v;
            }
        }
    }

    /// Checks every input; sets `state_valid` per arm and returns the fault cause bits (0 = valid),
    /// with the first offending element described in `self.detail`.
    fn validate_inputs(&mut self, inputs: &Inputs) -> u32 {
        let policy = self.params.fault;
        let mut cause = 0u32;
        let detail = &mut self.detail;
        let mut note = |cause: &mut u32, bit: u32, args: std::fmt::Arguments| {
            if *cause == 0 {
                let _ = detail.write_fmt(args);
            }
            *cause |= bit;
        };
        if inputs.arms.len() != self.arms.len() {
            note(
                &mut cause,
                status::BAD_INPUT_SHAPE,
                format_args!(
                    "inputs have {} arms, the controller {}",
                    inputs.arms.len(),
                    self.arms.len()
                ),
            );
            for a in self.arms.iter_mut() {
                a.state_valid = false;
            }
            return cause;
        }
        let wrench_used = self.params.wrench_compensation || self.mode != Mode::Positional;
        // |f|², |μ|² at most these (finite) are inside the bounds without a square root: the
        // thresholds of `near` below
        let fast = |b: f64| (b * b * (1.0 - f64::EPSILON * 4.0)).min(f64::MAX);
        let (f2_fast, m2_fast) = (fast(policy.max_force), fast(policy.max_moment));
        for (k, (a, inp)) in self.arms.iter_mut().zip(&inputs.arms).enumerate() {
            let n = a.model.nv;
            a.state_valid = false;
            if inp.q.len() != n || inp.dq.len() != n {
                note(
                    &mut cause,
                    status::BAD_INPUT_SHAPE,
                    format_args!(
                        "arm {k}: q has {} and dq {} entries, the arm {n} joints",
                        inp.q.len(),
                        inp.dq.len()
                    ),
                );
                continue;
            }
            let (lower, upper, vmax) = (&a.lower[..n], &a.upper[..n], &a.vmax[..n]);
            // one pass without branches over the bounds set with the parameters; the pass that
            // names the offending element (and decides) only if it finds something
            let (q_min, q_max, dq_max) = (&a.q_min[..n], &a.q_max[..n], &a.dq_max[..n]);
            let mut all_inside = true;
            for (((&q, &v), (&lo, &hi)), &vm) in inp
                .q
                .iter()
                .zip(&inp.dq)
                .zip(q_min.iter().zip(q_max))
                .zip(dq_max)
            {
                all_inside &=
                    q.is_finite() & (q >= lo) & (q <= hi) & v.is_finite() & (v.abs() <= vm);
            }
            let mut ok = true;
            if !all_inside {
                for (i, (&q, &v)) in inp.q.iter().zip(&inp.dq).enumerate() {
                    if !q.is_finite() {
                        note(
                            &mut cause,
                            status::NONFINITE_STATE,
                            format_args!("arm {k}: q[{i}] = {q} (non-finite joint position)"),
                        );
                        ok = false;
                    } else if q < lower[i] - policy.position_margin
                        || q > upper[i] + policy.position_margin
                    {
                        note(
                            &mut cause,
                            status::STATE_OUT_OF_RANGE,
                            format_args!(
                                "arm {k}: q[{i}] = {q} is more than {} outside the limits [{}, {}]",
                                policy.position_margin, lower[i], upper[i]
                            ),
                        );
                        ok = false;
                    }
                    if !v.is_finite() {
                        note(
                            &mut cause,
                            status::NONFINITE_STATE,
                            format_args!("arm {k}: dq[{i}] = {v} (non-finite joint velocity)"),
                        );
                        ok = false;
                    } else if v.abs() > policy.velocity_factor * vmax[i] {
                        note(
                            &mut cause,
                            status::STATE_OUT_OF_RANGE,
                            format_args!(
                                "arm {k}: dq[{i}] = {v} exceeds {} x the velocity limit {}",
                                policy.velocity_factor, vmax[i]
                            ),
                        );
                        ok = false;
                    }
                }
            }
            a.state_valid = ok;
            if a.source == WrenchSource::JointTorque {
                if wrench_used {
                    let tau = &inp.joint_torque;
                    if tau.len() != n {
                        note(
                            &mut cause,
                            status::BAD_INPUT_SHAPE,
                            format_args!(
                                "arm {k}: joint_torque has {} entries, the arm {n} joints",
                                tau.len()
                            ),
                        );
                        a.state_valid = false;
                    } else if let Some(i) = (0..n)
                        .find(|&i| !(tau[i].abs() <= JOINT_TORQUE_FACTOR * a.limits.limits[i]))
                    {
                        note(
                            &mut cause,
                            status::INVALID_WRENCH,
                            format_args!(
                                "arm {k}: joint_torque[{i}] = {} is not finite or exceeds {JOINT_TORQUE_FACTOR} x the torque limit {} N.m",
                                tau[i], a.limits.limits[i]
                            ),
                        );
                    }
                }
                continue;
            }
            a.sensor
                .observe_raw(&inp.wrench, state_fingerprint(&inp.q, &inp.dq));
            if wrench_used {
                let w = &inp.wrench;
                let f2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
                let m2 = w[3] * w[3] + w[4] * w[4] + w[5] * w[5];
                // finite squared norms below the thresholds need no further look (false for NaN)
                if f2 <= f2_fast && m2 <= m2_fast {
                    continue;
                }
                if w.iter().any(|x| !x.is_finite()) {
                    note(
                        &mut cause,
                        status::INVALID_WRENCH,
                        format_args!("arm {k}: wrench = {:?} is not finite", w.as_slice()),
                    );
                } else {
                    // the square roots only near or past a bound: √x > b needs x > b²(1 − 2⁻⁵⁰)
                    // (or an overflowed x, where b² may overflow too)
                    let near = |x2: f64, b: f64| {
                        x2 > b * b * (1.0 - f64::EPSILON * 4.0) || x2 == f64::INFINITY
                    };
                    let (f, m) = if near(f2, policy.max_force) || near(m2, policy.max_moment) {
                        (f2.sqrt(), m2.sqrt())
                    } else {
                        (0.0, 0.0)
                    };
                    if f > policy.max_force || m > policy.max_moment {
                        note(
                            &mut cause,
                            status::INVALID_WRENCH,
                            format_args!(
                                "arm {k}: wrench |f| = {f} N, |mu| = {m} N.m exceeds {} N / {} N.m",
                                policy.max_force, policy.max_moment
                            ),
                        );
                    }
                }
            }
        }
        if inputs.use_builtin_trajectory {
            if !inputs.time.is_finite() {
                note(
                    &mut cause,
                    status::INVALID_TRAJECTORY,
                    format_args!("time = {} is not finite", inputs.time),
                );
            }
        } else {
            let d = &inputs.desired;
            if !d.is_finite() {
                note(
                    &mut cause,
                    status::INVALID_TRAJECTORY,
                    format_args!("the desired object trajectory has a non-finite entry"),
                );
            } else {
                let nq = d.quat.norm();
                if !(0.5..=2.0).contains(&nq) {
                    note(
                        &mut cause,
                        status::INVALID_TRAJECTORY,
                        format_args!("the desired quaternion has norm {nq}, outside [0.5, 2]"),
                    );
                } else if let Some((what, x, bound)) =
                    desired_beyond(d, self.arms.iter().map(|a| (&a.base.pos, &a.envelope)))
                {
                    note(
                        &mut cause,
                        status::INVALID_TRAJECTORY,
                        format_args!(
                            "the desired object {what} = {x} exceeds its physical bound {bound}"
                        ),
                    );
                }
            }
        }
        cause
    }

    fn on_fault_entered(&mut self, cause: u32) {
        let p = self.params.fault;
        self.messages.new_line();
        let _ = write!(
            self.messages,
            "multi-arm controller fault (status 0x{cause:x}): {}; holding the last torque for {} periods, then ramping over {} s to gravity compensation with joint damping {} N.m.s/rad",
            self.detail.as_str(),
            p.hold_periods,
            p.ramp_time,
            p.safe_damping
        );
        if cause & status::NUMERICAL != 0 {
            let _ = write!(
                self.messages,
                "; control is retried once, a recurrence latches the safe torque until reset"
            );
        }
        for a in self.arms.iter_mut() {
            a.tau_hold.copy_from(&a.tau_out);
        }
    }

    /// The control law for valid inputs (steps 2-8 of the module documentation); returns the
    /// warning bits, or the fault bits of a numerical failure.
    fn control(&mut self, inputs: &Inputs) -> Result<u32, u32> {
        let mut warnings = 0u32;
        let n_arms = self.arms.len();
        let frozen_periods = self.params.fault.frozen_periods;
        // measured control frames and wrenches, world frame
        let mut quat_ref = self.object_memory;
        let (mut p_sum, mut v_sum, mut w_sum) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        let mut q_sum = Quaternion::new(0.0, Vec3::zeros());
        if self.arms.iter().any(|a| !a.sensor.initialised) {
            self.seed_wrench_filters();
        }
        for k in 0..n_arms {
            let a = &mut self.arms[k];
            let (b, bq) = (&a.base, &a.base_quat);
            let ee = &a.ee;
            a.ee_world = Motion {
                pos: b.transform_point(&ee.pose.pos),
                quat: bq.mul(&ee.quat),
                lin_vel: b.rot * Vec3::new(ee.twist[0], ee.twist[1], ee.twist[2]),
                ang_vel: b.rot * Vec3::new(ee.twist[3], ee.twist[4], ee.twist[5]),
                ..Default::default()
            };
            if a.source == WrenchSource::JointTorque {
                // h from τ̂_ext − b: already filtered by the observer; the d̂ balance uses it too
                match a
                    .kernel
                    .wrench_from_joint_torque(a.joint_torque.external.as_slice())
                {
                    Some(h) => {
                        a.wrench_base = h;
                        a.kernel
                            .jacobian_transpose_times(&h, a.expected.as_mut_slice());
                        a.joint_torque.set_explained(a.expected.as_slice());
                    }
                    None => {
                        let _ = write!(
                            self.detail,
                            "arm {k}: the joint-torque wrench could not be solved"
                        );
                        return Err(status::NUMERICAL);
                    }
                }
                a.wrench_raw_base = a.wrench_base;
                a.observed = true;
            } else {
                let w_s = a.sensor.filter(&inputs.arms[k].wrench);
                let sensor_pose = a.kernel.sensor_pose();
                a.wrench_base = wrench_at_end_effector(&sensor_pose, &ee.pose.pos, &w_s);
            }
            if a.observer.enabled() && a.source == WrenchSource::WristFt {
                let raw = a.sensor.corrected(&inputs.arms[k].wrench);
                a.wrench_raw_base =
                    wrench_at_end_effector(&a.kernel.sensor_pose(), &ee.pose.pos, &raw);
                // a reading bit-identical to the last while the arm moved is not a measurement
                // (a healthy sensor never repeats its bits): the observer does not learn from it,
                // so a sensor that freezes or drops out is not taken for model error
                a.observed = a.sensor.identical_count == 0;
            }
            a.wrench_world = rotate6(&b.rot, &a.wrench_base);
            self.wrenches[k] = a.wrench_world;
            let obj = self
                .grasp
                .object_from_arm_in_base(k, &a.ee_world, &b.rot, &ee.pose.rot);
            let qk = match quat_ref {
                Some(r) => obj.quat.aligned_with(&r),
                None => {
                    quat_ref = Some(obj.quat);
                    obj.quat
                }
            };
            p_sum += obj.pos;
            v_sum += obj.lin_vel;
            w_sum += obj.ang_vel;
            q_sum = Quaternion::new(q_sum.eta + qk.eta, q_sum.eps + qk.eps);
            if a.sensor.is_frozen(frozen_periods) {
                warnings |= status::SENSOR_FROZEN;
                if a.warned & status::SENSOR_FROZEN == 0 {
                    a.warned |= status::SENSOR_FROZEN;
                    self.messages.new_line();
                    let _ = write!(
                        self.messages,
                        "multi-arm controller: arm {k} wrench sensor frozen (bit-identical for {frozen_periods} periods); reported once"
                    );
                }
            }
        }
        let inv_n = 1.0 / n_arms as f64;
        let mut q_e = q_sum.normalized();
        if let Some(m) = self.object_memory {
            q_e = q_e.aligned_with(&m);
        }
        self.object_memory = Some(q_e);
        let r_e = q_e.to_rotation_matrix();
        self.object_measured = Motion {
            pos: p_sum * inv_n,
            quat: q_e,
            lin_vel: v_sum * inv_n,
            ang_vel: w_sum * inv_n,
            ..Default::default()
        };
        self.grasp.update(&r_e);
        self.object_wrench = self
            .grasp
            .internal_wrenches(&self.wrenches, &mut self.internal);

        // desired object motion
        let mut desired = if inputs.use_builtin_trajectory {
            if !self.trajectory_started {
                if self.trajectory_from_measured {
                    self.trajectory.restart_from(self.object_measured.pos, q_e);
                }
                self.trajectory_started = true;
            }
            self.trajectory.evaluate(inputs.time)
        } else {
            let mut d = inputs.desired;
            d.quat = d.quat.normalized();
            d
        };
        if let Some(m) = self.desired_memory {
            desired.quat = desired.quat.aligned_with(&m);
        } else if desired.quat.dot(&q_e) < 0.0 {
            desired.quat = desired.quat.negated();
        }
        self.desired_memory = Some(desired.quat);
        self.object_desired = desired;

        // object reference (eqs. 20-21, 24) or the desired motion (eq. 12); at the first control
        // step and on recovery the impedances restart from the measured poses (bumpless)
        let restart = self.restart_impedances;
        self.restart_impedances = false;
        if restart && self.mode.uses_object_impedance() {
            self.object_imp.reset();
            self.object_imp
                .imp
                .start_at(&desired, &self.object_measured);
        }
        let advance = self.control_started && !restart;
        let (obj_ref, r_er) = if self.mode.uses_object_impedance() {
            self.object_imp
                .update(&desired, &self.object_wrench, &self.gravity, advance)
        } else {
            (desired, desired.quat.to_rotation_matrix())
        };
        self.object_reference = obj_ref;
        if self.mode.uses_object_impedance() && self.object_imp.imp.limited {
            warnings |= status::IMPEDANCE_LIMITED;
            self.warn_once(
                status::IMPEDANCE_LIMITED,
                "the object impedance's displacement reached impedance_limits",
            );
        }

        // arm by arm; a lane pair's two torques together (arm k + 1's reference is computed before
        // arm k's torque, which does not read it, and undone if arm k fails)
        let lanes = self.use_lane_pairs && self.lane_torque;
        let mut next_pair = 0;
        let mut k = 0;
        while k < n_arms {
            while next_pair < self.lane_pairs.len() && self.lane_pairs[next_pair].0 < k {
                next_pair += 1;
            }
            if !(lanes && next_pair < self.lane_pairs.len() && self.lane_pairs[next_pair].0 == k) {
                let (acc, mut report, h) = self.arm_reference(k, &obj_ref, &r_er, restart, advance);
                let (q, dq) = (&inputs.arms[k].q[..], &inputs.arms[k].dq[..]);
                let a = &mut self.arms[k];
                let r = a.kernel.torque(
                    &mut a.inner,
                    q,
                    dq,
                    &acc,
                    &a.ee.bias,
                    &h,
                    &mut a.tau_ctrl,
                    &mut report,
                );
                self.arm_torque_done(k, r, report, &mut warnings)?;
                k += 1;
                continue;
            }
            let (acc0, mut rep0, h0) = self.arm_reference(k, &obj_ref, &r_er, restart, advance);
            let saved = self.arms[k + 1].reference_state();
            let (acc1, mut rep1, h1) = self.arm_reference(k + 1, &obj_ref, &r_er, restart, advance);
            let (lo, hi) = self.arms.split_at_mut(k + 1);
            let (a, b) = (&mut lo[k], &mut hi[0]);
            let (ia, ib) = (&inputs.arms[k], &inputs.arms[k + 1]);
            let x = PairTorqueInputs {
                q: [&ia.q, &ib.q],
                dq: [&ia.dq, &ib.dq],
                acc: [&acc0, &acc1],
                bias: [&a.ee.bias, &b.ee.bias],
                wrench: [&h0, &h1],
            };
            let (r0, r1) = self.lane_pairs[next_pair].1.torque(
                [&mut a.kernel, &mut b.kernel],
                [&mut a.inner, &mut b.inner],
                &x,
                [&mut a.tau_ctrl, &mut b.tau_ctrl],
                [&mut rep0, &mut rep1],
            );
            if let Err(c) = self.arm_torque_done(k, r0, rep0, &mut warnings) {
                self.arms[k + 1].restore_reference_state(saved);
                return Err(c);
            }
            // r1 is None only after a failure of arm k (returned above)
            self.arm_torque_done(
                k + 1,
                r1.unwrap_or(Err(InnerLoopFailure)),
                rep1,
                &mut warnings,
            )?;
            k += 2;
        }
        if self.mode.uses_internal_impedance() {
            if self.arms.iter().any(|a| a.internal.imp.limited) {
                warnings |= status::IMPEDANCE_LIMITED;
                self.warn_once(
                    status::IMPEDANCE_LIMITED,
                    "an internal impedance's displacement reached impedance_limits",
                );
            }
        }
        self.control_started = true;
        Ok(warnings)
    }

    /// Logs `what` once for the controller's lifetime (until `reset`) under the status bit `bit`.
    fn warn_once(&mut self, bit: u32, what: &str) {
        if self.warned & bit == 0 {
            self.warned |= bit;
            self.messages.new_line();
            let _ = write!(self.messages, "multi-arm controller: {what}; reported once");
        }
    }

    /// Arm k's part of step 7 before its torque: Σ_kr (internal impedance, eq. 28) or the
    /// closed-chain reference, the resolved acceleration and the wrench h of eq. (8); (a, report, h).
    fn arm_reference(
        &mut self,
        k: usize,
        obj_ref: &Motion,
        r_er: &Mat3,
        restart: bool,
        advance: bool,
    ) -> (Vec6, InnerLoopReport, Vec6) {
        let wrench_comp = self.params.wrench_compensation;
        let comp_internal = self.config.sensing.internal_compensation.applies(self.mode);
        let arm_desired = self.grasp.closed_chain(k, obj_ref, r_er);
        let a = &mut self.arms[k];
        a.internal_world = self.internal[k];
        let arm_ref = if self.mode.uses_internal_impedance() {
            if restart {
                a.internal.imp.start_at(&arm_desired, &a.ee_world);
            }
            a.internal
                .update(&arm_desired, &self.internal[k], advance)
                .0
        } else {
            arm_desired
        };
        a.reference_world = arm_ref;
        let ref_base = arm_ref.expressed_in(&a.base, &a.base_quat);
        let (acc, report) = a.inner.resolved_acceleration(&a.ee, &ref_base);
        // eq. (8): + Jᵀ h_k, or + Jᵀ h_Mk with h_Mk = h_k − h_Ik (InternalCompensation)
        let h = match (wrench_comp, comp_internal) {
            (false, _) => Vec6::zeros(),
            (true, true) => a.wrench_base,
            (true, false) => a.wrench_base - rotate6(&a.base.rot.transpose(), &self.internal[k]),
        };
        (acc, report, h)
    }

    /// After arm k's torque: the fault bits of a failure or a non-finite torque, else its report
    /// kept and the near-singular warning.
    fn arm_torque_done(
        &mut self,
        k: usize,
        result: Result<(), InnerLoopFailure>,
        report: InnerLoopReport,
        warnings: &mut u32,
    ) -> Result<(), u32> {
        let a = &mut self.arms[k];
        if result.is_err() {
            let _ = write!(
                self.detail,
                "arm {k}: the operational-space inertia could not be factorised"
            );
            return Err(status::NUMERICAL);
        }
        if a.observer.enabled() {
            a.tau_ctrl += &a.observer.estimate;
        }
        if a.source == WrenchSource::JointTorque {
            a.tau_ctrl += &a.joint_torque.residual;
        }
        if a.tau_ctrl.as_slice().iter().any(|x| !x.is_finite()) {
            let _ = write!(
                self.detail,
                "arm {k}: the control law produced a non-finite torque"
            );
            return Err(status::NUMERICAL);
        }
        a.report = report;
        if report.near_singular {
            *warnings |= status::NEAR_SINGULAR;
            if a.warned & status::NEAR_SINGULAR == 0 {
                a.warned |= status::NEAR_SINGULAR;
                self.messages.new_line();
                let _ = write!(
                    self.messages,
                    "multi-arm controller: arm {k} near a singularity (smallest singular value of J {:.4} < {}, manipulability {:.4}), damped least squares active; reported once",
                    report.sigma_min, a.inner.singularity.sigma_threshold, report.manipulability
                );
            }
        }
        Ok(())
    }

    /// Seeds each unstarted wrench filter with h_k = W† [−m_e g; 0], the wrench arm k applies to
    /// hold the object at rest (eq. 5, no internal part), moved to its sensor frame. Why not the
    /// first reading: in a co-simulation it is taken before the plant has received any torque
    /// from this controller (a Jacobi master's initial outputs, MuJoCo's constraint force at
    /// ctrl = 0), so it describes arms and object falling together, not the held load; with it
    /// the first torques would drop the object. A real sensor on a held object reads the seed up
    /// to the model's error (e.g. 10 % of the weight for a 10 % mass error), which the filter
    /// removes within its time constant. Object orientation from arm 0's kinematics.
    fn seed_wrench_filters(&mut self) {
        let a0 = &self.arms[0];
        // R_e = R_0 (the control frames are aligned with the object frame, eq. 7)
        self.grasp.update(&(a0.base.rot * a0.ee.pose.rot));
        let weight = -self.params.object.mass * self.gravity;
        let h_e = Vec6::new(weight.x, weight.y, weight.z, 0.0, 0.0, 0.0);
        self.grasp.motion_wrenches(&h_e, &mut self.wrenches);
        for (a, h_world) in self.arms.iter_mut().zip(&self.wrenches) {
            if !a.sensor.initialised {
                let h_base = rotate6(&a.base.rot.transpose(), h_world);
                let sensor_pose = a.kernel.sensor_pose();
                a.sensor
                    .seed(&wrench_at_sensor(&sensor_pose, &a.ee.pose.pos, &h_base));
                if a.source == WrenchSource::JointTorque {
                    a.kernel
                        .jacobian_transpose_times(&h_base, a.expected.as_mut_slice());
                    a.joint_torque.expect(a.expected.as_slice());
                }
            }
        }
    }

    /// The command part of `out` (see `step_command`) and the step's status.
    fn fill_command(&self, out: &mut Outputs, cause: u32, warnings: u32) -> StepStatus {
        let phase = self.fault.phase;
        for (a, o) in self.arms.iter().zip(out.arms.iter_mut()) {
            o.tau.copy_from_slice(a.tau_out.as_slice());
            o.saturated = a.saturated;
            o.rate_limited = a.rate_limited;
            o.sensor_frozen = a.sensor.is_frozen(self.params.fault.frozen_periods);
        }
        let mut bits = warnings;
        if phase != FaultPhase::Normal {
            bits |= status::FAULT_ACTIVE;
        }
        if phase == FaultPhase::Recovering {
            bits |= status::RECOVERING;
        }
        bits |= cause;
        if !matches!(phase, FaultPhase::Normal | FaultPhase::Recovering) {
            bits |= self.fault.cause;
        }
        out.status = bits;
        out.phase = phase;
        match phase {
            FaultPhase::Hold | FaultPhase::Ramp | FaultPhase::Safe => StepStatus::Fault,
            FaultPhase::Recovering => StepStatus::Warning,
            FaultPhase::Normal if bits & status::WARNINGS != 0 => StepStatus::Warning,
            FaultPhase::Normal => StepStatus::Ok,
        }
    }

    /// The diagnostics of the last control step into `out` (the fields `step_command` leaves):
    /// measured, reference and desired motions, wrenches, tracking errors and the singularity
    /// estimates. A pure function of the controller's state, so it can be called at any time
    /// and a restored controller reproduces them; in a fault they are those of the last period
    /// the control law ran.
    pub fn diagnostics(&self, out: &mut Outputs) {
        for (a, o) in self.arms.iter().zip(out.arms.iter_mut()) {
            o.measured = a.ee_world;
            o.reference = a.reference_world;
            o.wrench = a.wrench_world;
            o.internal_wrench = a.internal_world;
            o.internal_force_norm = Vec3::new(
                a.internal_world[0],
                a.internal_world[1],
                a.internal_world[2],
            )
            .norm();
            o.internal_moment_norm = Vec3::new(
                a.internal_world[3],
                a.internal_world[4],
                a.internal_world[5],
            )
            .norm();
            o.pos_error = a.base.rot * a.report.pos_error;
            o.ori_error = a.base.rot * a.report.ori_error;
            o.manipulability = a.report.manipulability;
            o.sigma_min = a.report.sigma_min;
            o.dls_damping = a.report.damping;
            o.near_singular = a.report.near_singular;
            o.disturbance
                .copy_from_slice(a.observer.estimate.as_slice());
        }
        out.object_measured = self.object_measured;
        out.object_desired = self.object_desired;
        out.object_reference = self.object_reference;
        out.object_wrench = self.object_wrench;
        out.object_pos_error = self.object_desired.pos - self.object_measured.pos;
        let q_err = self
            .object_measured
            .quat
            .relative_to_self(&self.object_desired.quat);
        out.object_ori_error = self.object_measured.quat.to_rotation_matrix() * q_err.eps;
        out.object_angle_error = q_err.angle();
    }

    /// Serialises every piece of dynamic state (integrators, filters, previous torques, fault
    /// machine, trajectory start, sign memories) and the tunables, so that `load_state` gives a
    /// bit-identical continuation. Reuses `out`'s capacity.
    pub fn save_state(&self, out: &mut Vec<u8>) {
        out.clear();
        let mut w = StateWriter { out };
        w.bytes(STATE_MAGIC);
        w.u32(STATE_VERSION);
        w.u32(self.arms.len() as u32);
        for a in &self.arms {
            w.u32(a.model.nv as u32);
        }
        w.u8(self.mode.index());
        w.u64(self.steps);
        w.bool(self.control_started);
        w.bool(self.restart_impedances);
        w.bool(self.trajectory_started);
        let (sp, sq) = self.trajectory.start_pose();
        w.vec3(&sp);
        w.quat(&sq);
        w.u8(self.fault.phase as u8);
        w.u64(self.fault.periods);
        w.u64(self.fault.valid_streak);
        w.u32(self.fault.cause);
        w.u32(self.warned);
        w.opt_quat(&self.desired_memory);
        w.opt_quat(&self.object_memory);
        w.imp(&self.object_imp.imp.state);
        w.vec3(&self.object_imp.prev_lin_acc);
        w.vec3(&self.object_imp.prev_ang_acc);
        w.bool(self.object_imp.has_prev);
        for m in [
            &self.object_measured,
            &self.object_desired,
            &self.object_reference,
        ] {
            w.motion(m);
        }
        w.vec6(&self.object_wrench);
        for (k, a) in self.arms.iter().enumerate() {
            w.imp(&a.internal.imp.state);
            w.vec6(&a.sensor.filtered);
            w.bool(a.sensor.initialised);
            for b in a.sensor.last_raw_bits {
                w.u64(b);
            }
            w.u64(a.sensor.identical_count);
            w.u64(a.sensor.last_state);
            w.quat(&a.inner.quat_memory);
            w.bool(a.inner.memory_valid);
            w.bool(a.posture_captured);
            for v in [
                &a.gravity_lv,
                &a.damping_lv,
                &a.tau_ctrl,
                &a.tau_safe,
                &a.tau_hold,
                &a.tau_from,
                &a.tau_out,
            ] {
                for x in v.iter() {
                    w.f64(*x);
                }
            }
            w.bool(a.has_output);
            w.bool(a.saturated);
            w.bool(a.rate_limited);
            w.u32(a.warned);
            w.motion(&a.ee_world);
            w.motion(&a.reference_world);
            w.vec6(&a.wrench_world);
            w.vec6(&a.wrench_base);
            w.vec6(&a.internal_world);
            w.vec3(&a.report.pos_error);
            w.vec3(&a.report.ori_error);
            w.f64(a.report.manipulability);
            w.f64(a.report.sigma_min);
            w.vec6(&a.inner.singular_vector);
            w.bool(a.inner.singular_warm);
            w.f64(a.report.damping);
            w.bool(a.report.near_singular);
            w.vec6(&self.wrenches[k]);
            w.vec6(&self.internal[k]);
            let o = &a.observer;
            for v in [
                &o.estimate,
                &o.position_prev,
                &o.velocity_prev,
                &o.balance_prev,
            ] {
                for x in v.iter() {
                    w.f64(*x);
                }
            }
            w.bool(o.primed);
            let j = &a.joint_torque;
            let o = &j.observer;
            for v in [
                &o.estimate,
                &o.position_prev,
                &o.velocity_prev,
                &o.balance_prev,
                &j.tare,
                &j.external,
                &j.residual,
                &j.expected,
            ] {
                for x in v.iter() {
                    w.f64(*x);
                }
            }
            w.bool(o.primed);
            w.bool(j.seeded);
            w.u64(j.periods);
        }
        let mut flat = Vec::new();
        self.params.flatten(&mut flat);
        w.u32(flat.len() as u32);
        for x in &flat {
            w.f64(*x);
        }
        w.bool(self.blending);
        flat.clear();
        self.target_params.flatten(&mut flat);
        for x in flat {
            w.f64(x);
        }
    }

    /// Restores a state written by `save_state` of a controller with the same configuration.
    /// Nothing is changed if the bytes are malformed or the parameters in them are invalid.
    pub fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = StateReader { bytes, pos: 0 };
        if r.bytes(STATE_MAGIC.len())? != STATE_MAGIC {
            return Err("not a multi-arm controller state (bad magic)".into());
        }
        let version = r.u32()?;
        if version != STATE_VERSION {
            return Err(format!("state version {version}, expected {STATE_VERSION}"));
        }
        let n_arms = r.u32()? as usize;
        if n_arms != self.arms.len() {
            return Err(format!(
                "state has {n_arms} arms, the controller {}",
                self.arms.len()
            ));
        }
        for (k, a) in self.arms.iter().enumerate() {
            let n = r.u32()? as usize;
            if n != a.model.nv {
                return Err(format!(
                    "state arm {k} has {n} joints, the controller {}",
                    a.model.nv
                ));
            }
        }
        let mode = r.u8()?;
        if mode != self.mode.index() {
            return Err(format!(
                "state mode {mode}, the controller {}",
                self.mode.index()
            ));
        }
        // parse everything into a copy, then commit
        let mut next = self.clone();
        next.steps = r.u64()?;
        next.control_started = r.bool()?;
        next.restart_impedances = r.bool()?;
        next.trajectory_started = r.bool()?;
        let sp = r.vec3()?;
        let sq = r.quat()?;
        next.trajectory.restart_from(sp, sq);
        next.fault.phase = FaultPhase::from_u8(r.u8()?).ok_or("invalid fault phase")?;
        next.fault.periods = r.u64()?;
        next.fault.valid_streak = r.u64()?;
        next.fault.cause = r.u32()?;
        next.warned = r.u32()?;
        next.desired_memory = r.opt_quat()?;
        next.object_memory = r.opt_quat()?;
        next.object_imp.imp.state = r.imp()?;
        next.object_imp.prev_lin_acc = r.vec3()?;
        next.object_imp.prev_ang_acc = r.vec3()?;
        next.object_imp.has_prev = r.bool()?;
        next.object_measured = r.motion()?;
        next.object_desired = r.motion()?;
        next.object_reference = r.motion()?;
        next.object_wrench = r.vec6()?;
        for k in 0..n_arms {
            let a = &mut next.arms[k];
            a.internal.imp.state = r.imp()?;
            a.sensor.filtered = r.vec6()?;
            a.sensor.initialised = r.bool()?;
            for b in a.sensor.last_raw_bits.iter_mut() {
                *b = r.u64()?;
            }
            a.sensor.identical_count = r.u64()?;
            a.sensor.last_state = r.u64()?;
            a.inner.quat_memory = r.quat()?;
            a.inner.memory_valid = r.bool()?;
            a.posture_captured = r.bool()?;
            for v in [
                &mut a.gravity_lv,
                &mut a.damping_lv,
                &mut a.tau_ctrl,
                &mut a.tau_safe,
                &mut a.tau_hold,
                &mut a.tau_from,
                &mut a.tau_out,
            ] {
                for x in v.iter_mut() {
                    *x = r.f64()?;
                }
            }
            a.has_output = r.bool()?;
            a.saturated = r.bool()?;
            a.rate_limited = r.bool()?;
            a.warned = r.u32()?;
            a.ee_world = r.motion()?;
            a.reference_world = r.motion()?;
            a.wrench_world = r.vec6()?;
            a.wrench_base = r.vec6()?;
            a.internal_world = r.vec6()?;
            a.report.pos_error = r.vec3()?;
            a.report.ori_error = r.vec3()?;
            a.report.manipulability = r.f64()?;
            a.report.sigma_min = r.f64()?;
            a.inner.singular_vector = r.vec6()?;
            a.inner.singular_warm = r.bool()?;
            a.report.damping = r.f64()?;
            a.report.near_singular = r.bool()?;
            next.wrenches[k] = r.vec6()?;
            next.internal[k] = r.vec6()?;
            let o = &mut a.observer;
            for v in [
                &mut o.estimate,
                &mut o.position_prev,
                &mut o.velocity_prev,
                &mut o.balance_prev,
            ] {
                for x in v.iter_mut() {
                    *x = r.f64()?;
                }
            }
            o.primed = r.bool()?;
            let j = &mut a.joint_torque;
            let o = &mut j.observer;
            for v in [
                &mut o.estimate,
                &mut o.position_prev,
                &mut o.velocity_prev,
                &mut o.balance_prev,
                &mut j.tare,
                &mut j.external,
                &mut j.residual,
                &mut j.expected,
            ] {
                for x in v.iter_mut() {
                    *x = r.f64()?;
                }
            }
            o.primed = r.bool()?;
            j.seeded = r.bool()?;
            j.periods = r.u64()?;
        }
        let len = r.u32()? as usize;
        let dofs: Vec<usize> = self.arms.iter().map(|a| a.model.nv).collect();
        if len != MultiArmParams::flat_len(&dofs) {
            return Err(format!(
                "state parameter block has {len} values, expected {}",
                MultiArmParams::flat_len(&dofs)
            ));
        }
        let mut flat = Vec::with_capacity(len);
        for _ in 0..len {
            flat.push(r.f64()?);
        }
        let blending = r.bool()?;
        let mut target_flat = Vec::with_capacity(len);
        for _ in 0..len {
            target_flat.push(r.f64()?);
        }
        if r.pos != bytes.len() {
            return Err(format!("state has {} trailing bytes", bytes.len() - r.pos));
        }
        let mut params = self.params.clone();
        params.unflatten(&flat)?;
        let mut target = self.params.clone();
        target.unflatten(&target_flat)?;
        let dofs: Vec<usize> = self.arms.iter().map(|a| a.model.nv).collect();
        target
            .validate(&dofs)
            .map_err(|e| format!("state target parameters rejected: {e}"))?;
        next.apply_now(&params)
            .map_err(|e| format!("state parameters rejected: {e}"))?;
        next.target_params = target;
        next.blending = blending;
        // the fault machine and the integrators were read after the parameters were set above
        next.messages.clear();
        *self = next;
        Ok(())
    }
}

const STATE_MAGIC: &[u8] = b"TANDEM-MULTIARM\0";
/// a measured joint torque beyond this many times the joint's torque limit is a bad input
const JOINT_TORQUE_FACTOR: f64 = 10.0;
const STATE_VERSION: u32 = 4;

struct StateWriter<'a> {
    out: &'a mut Vec<u8>,
}

impl StateWriter<'_> {
    fn bytes(&mut self, b: &[u8]) {
        self.out.extend_from_slice(b);
    }
    fn u8(&mut self, x: u8) {
        self.out.push(x);
    }
    fn bool(&mut self, x: bool) {
        self.out.push(x as u8);
    }
    fn u32(&mut self, x: u32) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    fn u64(&mut self, x: u64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    fn f64(&mut self, x: f64) {
        self.out.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    fn vec3(&mut self, v: &Vec3) {
        v.iter().for_each(|x| self.f64(*x));
    }
    fn vec6(&mut self, v: &Vec6) {
        v.iter().for_each(|x| self.f64(*x));
    }
    fn quat(&mut self, q: &Quaternion) {
        self.f64(q.eta);
        self.vec3(&q.eps);
    }
    fn opt_quat(&mut self, q: &Option<Quaternion>) {
        self.bool(q.is_some());
        self.quat(&q.unwrap_or_default());
    }
    fn motion(&mut self, m: &Motion) {
        self.vec3(&m.pos);
        self.quat(&m.quat);
        for v in [&m.lin_vel, &m.ang_vel, &m.lin_acc, &m.ang_acc] {
            self.vec3(v);
        }
    }
    fn imp(&mut self, s: &ImpedanceState) {
        for v in [&s.dp, &s.dp_dot, &s.dp_ddot] {
            self.vec3(v);
        }
        self.quat(&s.q_dr);
        self.vec3(&s.dw);
        self.vec3(&s.dw_dot);
    }
}

struct StateReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl StateReader<'_> {
    fn bytes(&mut self, n: usize) -> Result<&[u8], String> {
        if self.pos + n > self.bytes.len() {
            return Err(format!(
                "state truncated at byte {} (needs {n} more)",
                self.pos
            ));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.bytes(1)?[0])
    }
    fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            x => Err(format!("invalid boolean {x} at byte {}", self.pos - 1)),
        }
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.bytes(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.bytes(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn vec3(&mut self) -> Result<Vec3, String> {
        Ok(Vec3::new(self.f64()?, self.f64()?, self.f64()?))
    }
    fn vec6(&mut self) -> Result<Vec6, String> {
        Ok(Vec6::new(
            self.f64()?,
            self.f64()?,
            self.f64()?,
            self.f64()?,
            self.f64()?,
            self.f64()?,
        ))
    }
    fn quat(&mut self) -> Result<Quaternion, String> {
        Ok(Quaternion::new(self.f64()?, self.vec3()?))
    }
    fn opt_quat(&mut self) -> Result<Option<Quaternion>, String> {
        let some = self.bool()?;
        let q = self.quat()?;
        Ok(if some { Some(q) } else { None })
    }
    fn motion(&mut self) -> Result<Motion, String> {
        Ok(Motion {
            pos: self.vec3()?,
            quat: self.quat()?,
            lin_vel: self.vec3()?,
            ang_vel: self.vec3()?,
            lin_acc: self.vec3()?,
            ang_acc: self.vec3()?,
        })
    }
    fn imp(&mut self) -> Result<ImpedanceState, String> {
        Ok(ImpedanceState {
            dp: self.vec3()?,
            dp_dot: self.vec3()?,
            dp_ddot: self.vec3()?,
            q_dr: self.quat()?,
            dw: self.vec3()?,
            dw_dot: self.vec3()?,
        })
    }
}
