//! `MultiArmImpedance`: the cooperative impedance controller of Caccavale & Villani
//! ([`crate::control::multi_arm`]) as a co-simulation FMU.
//!
//! Inputs and outputs are named so that they connect one-to-one with the plant FMU
//! `MultiArmPlant` (`armK.q`, `armK.dq`, `armK.ft.force`, `armK.ft.torque` in; `armK.tau` out).
//! The desired object motion comes from the `desired.*` inputs or, with the parameter
//! `trajectory.use_builtin`, from the built-in quintic waypoint trajectory. The control law runs at
//! the ticks t0 + k·control_period of a [`SampledClock`] with the inputs held since the last
//! communication point; outputs change only in fmi2DoStep (no direct feedthrough during stepping).
//! Every output is `initial="calculated"`: in initialization mode (fmi2GetXxx after a set, and at
//! fmi2ExitInitializationMode) the control law is evaluated once, on a throw-away controller built
//! from the current parameters, with the inputs as they are then and the tick time t0, so the
//! outputs at t0 are the torques for t0 and an importer that applies them over the first step
//! does not start the plant with zero torque. The real controller is untouched by that evaluation:
//! fmi2DoStep(t0, h) runs the tick at t0 again on the inputs set at t0 (the same values unless the
//! importer changed them), so saved states, Reset and step-size independence are as before.
//!
//! Parameters: the structural ones (control period, mode, gravity, base poses, grasp rotations,
//! virtual sticks, load shares, trajectory, fault policy) are fixed and take effect at
//! fmi2ExitInitializationMode, where the whole controller is rebuilt and validated; gains,
//! impedances, object mass and inertia, torque limits, null-space terms, sensor bias and filter
//! are tunable and validated by the controller whenever they are set while stepping (a rejected
//! value leaves every parameter as it was and the call returns fmi2Error with a message naming the
//! parameter, its value and the bound). Matrices are row-major; stiffnesses are given by principal
//! values and axes (eq. 17: K = Σ γ_i u_i u_iᵀ, `axes[i, ·]` = u_i).
//!
//! Status: fmi2OK while the inputs are valid; fmi2Warning on the step at which the controller
//! logs an event (a fault entered or cleared, a torque limit reached, near-singular, a frozen
//! sensor; each reported once), never a non-finite torque; the `status` output carries the bits of
//! [`crate::control::multi_arm::status`] at every step and `fault_phase` the fault phase.

use crate::control::joint_torque::WrenchSource;
use crate::control::multi_arm::config::{MAX_OBSERVER_BANDWIDTH, StartSpec, WaypointConfig};
use crate::control::multi_arm::orientation::stiffness_from_principal;
use crate::control::multi_arm::{
    Inputs, InternalCompensation, Matrix3Spec, Mode, MultiArmConfig, MultiArmController,
    MultiArmParams, Outputs, Quaternion, StepStatus,
};
use crate::control::multi_arm::{OperatingPoint, operating_point};
use crate::dynamics::spatial::{Mat3, Vec3, Vec6};
use crate::dynamics::{Model as Robot, parse_urdf};
use crate::fmi2::variables::Initial;
use crate::fmi2::{
    BuildContext, Changes, DefaultExperiment, Experiment, Logger, Model, ModelInfo, SampledClock,
    StateReader, StateWriter, StepOutcome, Values, Var, VarVec, VariableBuilder,
};
use nalgebra::SymmetricEigen;

const TUNABLE: &str =
    "tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)";

/// Handles of one principal-axes stiffness (eq. 17).
#[derive(Clone, Copy)]
struct Principal {
    /// γ_1..γ_3
    values: VarVec<f64>,
    /// row i = u_i (3x3, row-major)
    axes: VarVec<f64>,
}

/// Handles of one arm's variables.
struct ArmVars {
    // inputs
    q: VarVec<f64>,
    dq: VarVec<f64>,
    force: VarVec<f64>,
    torque: VarVec<f64>,
    joint_torque: VarVec<f64>,
    // outputs
    tau: VarVec<f64>,
    position: VarVec<f64>,
    quaternion: VarVec<f64>,
    ref_position: VarVec<f64>,
    ref_quaternion: VarVec<f64>,
    wrench_force: VarVec<f64>,
    wrench_torque: VarVec<f64>,
    internal_force: VarVec<f64>,
    internal_torque: VarVec<f64>,
    internal_force_norm: Var<f64>,
    internal_torque_norm: Var<f64>,
    position_error: VarVec<f64>,
    orientation_error: VarVec<f64>,
    manipulability: Var<f64>,
    sigma_min: Var<f64>,
    disturbance: VarVec<f64>,
    near_singular: Var<bool>,
    saturated: Var<bool>,
    rate_limited: Var<bool>,
    sensor_frozen: Var<bool>,
    // fixed parameters
    base_xyz: VarVec<f64>,
    base_rpy: VarVec<f64>,
    grasp_rpy: VarVec<f64>,
    stick: VarVec<f64>,
    load_share: Var<f64>,
    posture_from_initial: Var<bool>,
    posture: VarVec<f64>,
    sensor_negate: Var<bool>,
    sensing_source: Var<i32>,
    // tunable parameters
    torque_limits: VarVec<f64>,
    null_stiffness: VarVec<f64>,
    null_damping: VarVec<f64>,
    sensor_bias_force: VarVec<f64>,
    sensor_bias_torque: VarVec<f64>,
    sensor_cutoff: Var<f64>,
}

/// Handles of one waypoint of the built-in trajectory.
struct WaypointVars {
    xyz: VarVec<f64>,
    rpy: VarVec<f64>,
    duration: Var<f64>,
}

/// Handles of the variables that are not per arm.
struct GlobalVars {
    // inputs: desired object motion
    d_position: VarVec<f64>,
    d_quaternion: VarVec<f64>,
    d_velocity: VarVec<f64>,
    d_omega: VarVec<f64>,
    d_acceleration: VarVec<f64>,
    d_angular_acceleration: VarVec<f64>,
    // outputs
    o_position: VarVec<f64>,
    o_quaternion: VarVec<f64>,
    o_velocity: VarVec<f64>,
    o_omega: VarVec<f64>,
    o_des_position: VarVec<f64>,
    o_des_quaternion: VarVec<f64>,
    o_ref_position: VarVec<f64>,
    o_ref_quaternion: VarVec<f64>,
    o_wrench_force: VarVec<f64>,
    o_wrench_torque: VarVec<f64>,
    o_position_error: VarVec<f64>,
    o_orientation_error: VarVec<f64>,
    o_angle_error: Var<f64>,
    status: Var<i32>,
    fault_phase: Var<i32>,
    // fixed parameters
    mode: Var<i32>,
    control_period: Var<f64>,
    gravity: VarVec<f64>,
    traj_start_time: Var<f64>,
    traj_start_measured: Var<bool>,
    traj_start_xyz: VarVec<f64>,
    traj_start_rpy: VarVec<f64>,
    traj_relative: Var<bool>,
    waypoints: Vec<WaypointVars>,
    fault_hold: Var<i32>,
    fault_ramp: Var<f64>,
    fault_recovery: Var<i32>,
    fault_safe_damping: Var<f64>,
    fault_margin: Var<f64>,
    fault_vfactor: Var<f64>,
    fault_max_force: Var<f64>,
    fault_max_moment: Var<f64>,
    fault_frozen: Var<i32>,
    // tunable parameters
    use_builtin: Var<bool>,
    object_mass: Var<f64>,
    object_inertia: VarVec<f64>,
    kp_pos: VarVec<f64>,
    kv_pos: VarVec<f64>,
    kp_ori: VarVec<f64>,
    kv_ori: VarVec<f64>,
    sigma_threshold: Var<f64>,
    max_damping: Var<f64>,
    alpha_p: Var<f64>,
    alpha_eps: Var<f64>,
    oi_damping_p: VarVec<f64>,
    oi_stiffness_p: Principal,
    oi_damping_eps: VarVec<f64>,
    oi_stiffness_eps: Principal,
    ii_mass_p: VarVec<f64>,
    ii_damping_p: VarVec<f64>,
    ii_stiffness_p: Principal,
    ii_mass_eps: VarVec<f64>,
    ii_damping_eps: VarVec<f64>,
    ii_stiffness_eps: Principal,
    torque_rate: Var<f64>,
    parameter_time_constant: Var<f64>,
    observer_bandwidth: Var<f64>,
    /// impedance_limits.{position, velocity, angle, angular_velocity}
    impedance_limits: [Var<f64>; 4],
    wrench_compensation: Var<bool>,
    internal_compensation: Var<i32>,
    joint_torque_bandwidth: Var<f64>,
    joint_torque_tare: Var<bool>,
}

/// The MultiArmImpedance model: the configuration as read, the parsed arm models, the controller
/// with its preallocated inputs and outputs, and the variable handles.
pub struct MultiArmImpedanceFmu {
    /// configuration as read from config.toml (parameters overwrite its fields)
    config: MultiArmConfig,
    /// parsed URDF of each arm (cloned into the controller when it is rebuilt)
    robots: Vec<Robot>,
    ctrl: MultiArmController,
    inputs: Inputs,
    outputs: Outputs,
    clock: SampledClock,
    arms: Vec<ArmVars>,
    g: GlobalVars,
    stop_time: f64,
    /// start time of the experiment set up for the coming run, s (time of the tick evaluated at initialization)
    start_time: f64,
}

// Row-major 3x3 of a matrix (9).
fn row_major(m: &Mat3) -> [f64; 9] {
    let mut out = [0.0; 9];
    for r in 0..3 {
        for c in 0..3 {
            out[3 * r + c] = m[(r, c)];
        }
    }
    out
}

// Matrix from a row-major slice (9).
fn from_row_major(x: &[f64]) -> Mat3 {
    Mat3::from_fn(|r, c| x[3 * r + c])
}

fn arr3(x: &[f64]) -> [f64; 3] {
    [x[0], x[1], x[2]]
}

// Principal values γ_i and axes (rows u_i) of a stiffness spec: as given, or K's eigen-decomposition.
fn principal_of(spec: &Matrix3Spec, k: &Mat3) -> ([f64; 3], [f64; 9]) {
    if let Matrix3Spec::Principal { principal, axes } = spec {
        let mut a = [0.0; 9];
        for i in 0..3 {
            a[3 * i..3 * i + 3].copy_from_slice(&axes[i]);
        }
        return (*principal, a);
    }
    let eig = SymmetricEigen::new(*k);
    let mut a = [0.0; 9];
    for i in 0..3 {
        for c in 0..3 {
            a[3 * i + c] = eig.eigenvectors[(c, i)];
        }
    }
    (
        [eig.eigenvalues[0], eig.eigenvalues[1], eig.eigenvalues[2]],
        a,
    )
}

/// Rewrites the controller's TOML parameter paths into the FMU's variable names:
/// `arms[k].x[i]` → `arm{k+1}.x[i+1]`, `trajectory.waypoints[i]` → `trajectory.waypoint{i+1}`,
/// `load_shares[k]` → `arm{k+1}.load_share`.
pub fn fmi_names(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while !rest.is_empty() {
        let (prefix, name, suffix) = if rest.starts_with("arms[") {
            ("arms[", "arm", "")
        } else if rest.starts_with("waypoints[") {
            ("waypoints[", "waypoint", "")
        } else if rest.starts_with("load_shares[") {
            ("load_shares[", "arm", ".load_share")
        } else {
            let c = rest.chars().next().unwrap_or(' ');
            out.push(c);
            rest = &rest[c.len_utf8()..];
            continue;
        };
        let after = &rest[prefix.len()..];
        let digits = after.bytes().take_while(u8::is_ascii_digit).count();
        match (
            after[..digits].parse::<usize>(),
            after[digits..].starts_with(']'),
        ) {
            (Ok(k), true) => {
                out.push_str(&format!("{name}{}{suffix}", k + 1));
                rest = &after[digits + 1..];
                // a following element index `.x[i]` is 0-based in the controller, 1-based in FMI
                let field_len = rest
                    .strip_prefix('.')
                    .map(|r| {
                        r.bytes()
                            .take_while(|b| b.is_ascii_alphanumeric() || *b == b'_')
                            .count()
                            + 1
                    })
                    .unwrap_or(0);
                let after_field = &rest[field_len..];
                let d2 = after_field
                    .strip_prefix('[')
                    .map(|r| r.bytes().take_while(u8::is_ascii_digit).count());
                if let Some(d2) = d2.filter(|&d| d > 0 && after_field[1 + d..].starts_with(']')) {
                    let i: usize = after_field[1..1 + d2].parse().unwrap_or(0);
                    out.push_str(&rest[..field_len]);
                    out.push_str(&format!("[{}]", i + 1));
                    rest = &after_field[d2 + 2..];
                }
            }
            _ => {
                out.push_str(prefix);
                rest = after;
            }
        }
    }
    out
}

impl MultiArmImpedanceFmu {
    /// The configuration with every parameter value written into it.
    fn configured(&self, v: &Values) -> Result<MultiArmConfig, String> {
        let mut c = self.config.clone();
        let g = &self.g;
        let mode = v.get(g.mode);
        c.mode = Mode::from_index(u8::try_from(mode).unwrap_or(u8::MAX))
            .ok_or_else(|| format!("parameter `mode` = {mode} is invalid: must be 0 (positional), 1 (object impedance), 2 (internal impedance) or 3 (both)"))?;
        c.control_period = v.get(g.control_period);
        c.gravity = arr3(v.slice(g.gravity));
        let mut shares = Vec::with_capacity(self.arms.len());
        for (a, av) in c.arms.iter_mut().zip(&self.arms) {
            a.base_xyz = arr3(v.slice(av.base_xyz));
            a.base_rpy = arr3(v.slice(av.base_rpy));
            a.grasp_rpy = arr3(v.slice(av.grasp_rpy));
            a.stick = arr3(v.slice(av.stick));
            a.torque_limits = Some(v.slice(av.torque_limits).to_vec());
            a.null_stiffness = Some(v.slice(av.null_stiffness).to_vec());
            a.null_damping = Some(v.slice(av.null_damping).to_vec());
            a.posture = if v.get(av.posture_from_initial) {
                None
            } else {
                Some(v.slice(av.posture).to_vec())
            };
            let (bf, bm) = (
                v.slice(av.sensor_bias_force),
                v.slice(av.sensor_bias_torque),
            );
            a.sensor.bias = [bf[0], bf[1], bf[2], bm[0], bm[1], bm[2]];
            a.sensor.cutoff_hz = Some(v.get(av.sensor_cutoff));
            a.sensor.negate = v.get(av.sensor_negate);
            let source = v.get(av.sensing_source);
            a.sensor.source = WrenchSource::from_index(source).ok_or_else(|| {
                format!("parameter `arm{}.sensing.source` = {source} is invalid: must be 0 (wrist_ft) or 1 (joint_torque)", shares.len() + 1)
            })?;
            shares.push(v.get(av.load_share));
        }
        c.load_shares = Some(shares);
        let full = |x: VarVec<f64>| {
            let m = v.slice(x);
            Matrix3Spec::Full([arr3(&m[0..3]), arr3(&m[3..6]), arr3(&m[6..9])])
        };
        let principal = |p: Principal| {
            let a = v.slice(p.axes);
            Matrix3Spec::Principal {
                principal: arr3(v.slice(p.values)),
                axes: [arr3(&a[0..3]), arr3(&a[3..6]), arr3(&a[6..9])],
            }
        };
        c.object.mass = v.get(g.object_mass);
        c.object.inertia = full(g.object_inertia);
        c.inner_loop.kp_pos = full(g.kp_pos);
        c.inner_loop.kv_pos = full(g.kv_pos);
        c.inner_loop.kp_ori = full(g.kp_ori);
        c.inner_loop.kv_ori = full(g.kv_ori);
        c.singularity.sigma_threshold = v.get(g.sigma_threshold);
        c.singularity.max_damping = v.get(g.max_damping);
        let oi = &mut c.object_impedance;
        oi.alpha_p = v.get(g.alpha_p);
        oi.alpha_eps = v.get(g.alpha_eps);
        oi.damping_p = full(g.oi_damping_p);
        oi.stiffness_p = principal(g.oi_stiffness_p);
        oi.damping_eps = full(g.oi_damping_eps);
        oi.stiffness_eps = principal(g.oi_stiffness_eps);
        let ii = &mut c.internal_impedance;
        ii.mass_p = full(g.ii_mass_p);
        ii.damping_p = full(g.ii_damping_p);
        ii.stiffness_p = principal(g.ii_stiffness_p);
        ii.mass_eps = full(g.ii_mass_eps);
        ii.damping_eps = full(g.ii_damping_eps);
        ii.stiffness_eps = principal(g.ii_stiffness_eps);
        c.limits.torque_rate = v.get(g.torque_rate);
        c.limits.parameter_time_constant = v.get(g.parameter_time_constant);
        c.observer.bandwidth = v.get(g.observer_bandwidth);
        let il = &mut c.impedance_limits;
        [il.position, il.velocity, il.angle, il.angular_velocity] =
            g.impedance_limits.map(|x| v.get(x));
        c.sensing.wrench_compensation = v.get(g.wrench_compensation);
        c.sensing.joint_torque_bandwidth = v.get(g.joint_torque_bandwidth);
        c.sensing.joint_torque_tare = v.get(g.joint_torque_tare);
        let ic = v.get(g.internal_compensation);
        c.sensing.internal_compensation = InternalCompensation::from_index(u8::try_from(ic).unwrap_or(u8::MAX))
            .ok_or_else(|| format!("parameter `sensing.internal_compensation` = {ic} is invalid: must be 0 (always), 1 (never) or 2 (with the internal impedance)"))?;
        let count = |name: &str, x: i32| {
            u32::try_from(x)
                .map_err(|_| format!("parameter `{name}` = {x} is invalid: must be >= 0"))
        };
        let f = &mut c.fault;
        f.hold_periods = count("fault.hold_periods", v.get(g.fault_hold))?;
        f.ramp_time = v.get(g.fault_ramp);
        f.recovery_periods = count("fault.recovery_periods", v.get(g.fault_recovery))?;
        f.safe_damping = v.get(g.fault_safe_damping);
        f.position_margin = v.get(g.fault_margin);
        f.velocity_factor = v.get(g.fault_vfactor);
        f.max_force = v.get(g.fault_max_force);
        f.max_moment = v.get(g.fault_max_moment);
        f.frozen_periods = count("fault.frozen_periods", v.get(g.fault_frozen))?;
        let t = &mut c.trajectory;
        t.use_builtin = v.get(g.use_builtin);
        t.start_time = v.get(g.traj_start_time);
        t.start = if v.get(g.traj_start_measured) {
            StartSpec::Keyword("measured".into())
        } else {
            StartSpec::Pose {
                xyz: arr3(v.slice(g.traj_start_xyz)),
                rpy: arr3(v.slice(g.traj_start_rpy)),
            }
        };
        t.relative = v.get(g.traj_relative);
        t.waypoints = g
            .waypoints
            .iter()
            .map(|w| WaypointConfig {
                xyz: arr3(v.slice(w.xyz)),
                rpy: arr3(v.slice(w.rpy)),
                duration: v.get(w.duration),
            })
            .collect();
        Ok(c)
    }

    /// A controller built from the parameter values (validates all of them).
    fn rebuild(&self, v: &Values) -> Result<MultiArmController, String> {
        let cfg = self.configured(v)?;
        MultiArmController::from_models(&cfg, self.robots.clone())
            .map_err(|e| fmi_names(&e.to_string()))
    }

    /// The controller's tunables in force with the tunable parameter values written into them.
    fn tunables(&self, v: &Values) -> Result<MultiArmParams, String> {
        let g = &self.g;
        let mut p = self.ctrl.params().clone();
        let m = |x: VarVec<f64>| from_row_major(v.slice(x));
        let k = |name: &str, x: Principal| {
            let a = from_row_major(v.slice(x.axes)).transpose();
            stiffness_from_principal(&arr3(v.slice(x.values)), &a).map_err(|e| {
                format!(
                    "parameter `{name}.principal` = {:?}, `{name}.axes` = {:?} is invalid: {e}",
                    v.slice(x.values),
                    v.slice(x.axes)
                )
            })
        };
        p.gains.kp_pos = m(g.kp_pos);
        p.gains.kv_pos = m(g.kv_pos);
        p.gains.kp_ori = m(g.kp_ori);
        p.gains.kv_ori = m(g.kv_ori);
        p.singularity.sigma_threshold = v.get(g.sigma_threshold);
        p.singularity.max_damping = v.get(g.max_damping);
        let o = &mut p.object;
        o.mass = v.get(g.object_mass);
        o.inertia = m(g.object_inertia);
        o.alpha_p = v.get(g.alpha_p);
        o.alpha_eps = v.get(g.alpha_eps);
        o.damping_p = m(g.oi_damping_p);
        o.stiffness_p = k("object_impedance.stiffness_p", g.oi_stiffness_p)?;
        o.damping_eps = m(g.oi_damping_eps);
        o.stiffness_eps = k("object_impedance.stiffness_eps", g.oi_stiffness_eps)?;
        p.internal_p.mass = m(g.ii_mass_p);
        p.internal_p.damping = m(g.ii_damping_p);
        p.internal_p.stiffness = k("internal_impedance.stiffness_p", g.ii_stiffness_p)?;
        p.internal_eps.mass = m(g.ii_mass_eps);
        p.internal_eps.damping = m(g.ii_damping_eps);
        p.internal_eps.stiffness = k("internal_impedance.stiffness_eps", g.ii_stiffness_eps)?;
        p.torque_rate = v.get(g.torque_rate);
        p.parameter_time_constant = v.get(g.parameter_time_constant);
        p.observer_bandwidth = v.get(g.observer_bandwidth);
        let il = &mut p.impedance_limits;
        [il.position, il.velocity, il.angle, il.angular_velocity] =
            g.impedance_limits.map(|x| v.get(x));
        p.wrench_compensation = v.get(g.wrench_compensation);
        for (a, av) in p.arms.iter_mut().zip(&self.arms) {
            a.torque_limits.copy_from_slice(v.slice(av.torque_limits));
            a.null_stiffness.copy_from_slice(v.slice(av.null_stiffness));
            a.null_damping.copy_from_slice(v.slice(av.null_damping));
            a.sensor
                .bias
                .fixed_rows_mut::<3>(0)
                .copy_from_slice(v.slice(av.sensor_bias_force));
            a.sensor
                .bias
                .fixed_rows_mut::<3>(3)
                .copy_from_slice(v.slice(av.sensor_bias_torque));
            a.sensor.cutoff_hz = v.get(av.sensor_cutoff);
        }
        Ok(p)
    }

    /// Copies the inputs from the value store into the controller's input buffers.
    fn read_inputs(&mut self, v: &Values) {
        for (a, av) in self.inputs.arms.iter_mut().zip(&self.arms) {
            a.q.copy_from_slice(v.slice(av.q));
            a.dq.copy_from_slice(v.slice(av.dq));
            let (f, m) = (v.slice(av.force), v.slice(av.torque));
            for i in 0..3 {
                a.wrench[i] = f[i];
                a.wrench[3 + i] = m[i];
            }
            a.joint_torque.copy_from_slice(v.slice(av.joint_torque));
        }
        let g = &self.g;
        let d = &mut self.inputs.desired;
        d.pos = Vec3::from_column_slice(v.slice(g.d_position));
        let q = v.slice(g.d_quaternion);
        d.quat = Quaternion::new(q[0], Vec3::new(q[1], q[2], q[3]));
        d.lin_vel = Vec3::from_column_slice(v.slice(g.d_velocity));
        d.ang_vel = Vec3::from_column_slice(v.slice(g.d_omega));
        d.lin_acc = Vec3::from_column_slice(v.slice(g.d_acceleration));
        d.ang_acc = Vec3::from_column_slice(v.slice(g.d_angular_acceleration));
        self.inputs.use_builtin_trajectory = v.get(g.use_builtin);
    }

    /// Writes the controller's outputs of the last tick into the value store.
    fn write_outputs(&self, v: &mut Values) {
        let put3 =
            |v: &mut Values, x: VarVec<f64>, y: &Vec3| v.slice_mut(x).copy_from_slice(y.as_slice());
        let putq = |v: &mut Values, x: VarVec<f64>, q: &Quaternion| {
            v.slice_mut(x)
                .copy_from_slice(&[q.eta, q.eps.x, q.eps.y, q.eps.z])
        };
        let o = &self.outputs;
        for (a, av) in o.arms.iter().zip(&self.arms) {
            v.slice_mut(av.tau).copy_from_slice(&a.tau);
            put3(v, av.position, &a.measured.pos);
            putq(v, av.quaternion, &a.measured.quat);
            put3(v, av.ref_position, &a.reference.pos);
            putq(v, av.ref_quaternion, &a.reference.quat);
            v.slice_mut(av.wrench_force)
                .copy_from_slice(&a.wrench.as_slice()[..3]);
            v.slice_mut(av.wrench_torque)
                .copy_from_slice(&a.wrench.as_slice()[3..]);
            v.slice_mut(av.internal_force)
                .copy_from_slice(&a.internal_wrench.as_slice()[..3]);
            v.slice_mut(av.internal_torque)
                .copy_from_slice(&a.internal_wrench.as_slice()[3..]);
            v.set(av.internal_force_norm, a.internal_force_norm);
            v.set(av.internal_torque_norm, a.internal_moment_norm);
            put3(v, av.position_error, &a.pos_error);
            put3(v, av.orientation_error, &a.ori_error);
            v.set(av.manipulability, a.manipulability);
            v.set(av.sigma_min, a.sigma_min);
            v.slice_mut(av.disturbance).copy_from_slice(&a.disturbance);
            v.set(av.near_singular, a.near_singular);
            v.set(av.saturated, a.saturated);
            v.set(av.rate_limited, a.rate_limited);
            v.set(av.sensor_frozen, a.sensor_frozen);
        }
        let g = &self.g;
        put3(v, g.o_position, &o.object_measured.pos);
        putq(v, g.o_quaternion, &o.object_measured.quat);
        put3(v, g.o_velocity, &o.object_measured.lin_vel);
        put3(v, g.o_omega, &o.object_measured.ang_vel);
        put3(v, g.o_des_position, &o.object_desired.pos);
        putq(v, g.o_des_quaternion, &o.object_desired.quat);
        put3(v, g.o_ref_position, &o.object_reference.pos);
        putq(v, g.o_ref_quaternion, &o.object_reference.quat);
        v.slice_mut(g.o_wrench_force)
            .copy_from_slice(&o.object_wrench.as_slice()[..3]);
        v.slice_mut(g.o_wrench_torque)
            .copy_from_slice(&o.object_wrench.as_slice()[3..]);
        put3(v, g.o_position_error, &o.object_pos_error);
        put3(v, g.o_orientation_error, &o.object_ori_error);
        v.set(g.o_angle_error, o.object_angle_error);
        v.set(g.status, o.status as i32);
        v.set(g.fault_phase, o.phase as i32);
    }
}

/// The home postures `arms[k].q0` and the operating point there, if every arm has one.
fn nominal_operating_point(
    config: &MultiArmConfig,
    robots: &[Robot],
) -> Result<Option<(Vec<Vec<f64>>, OperatingPoint)>, String> {
    let Some(q0) = config
        .arms
        .iter()
        .map(|a| a.q0.clone())
        .collect::<Option<Vec<_>>>()
    else {
        if let Some(k) = config.arms.iter().position(|a| a.q0.is_some()) {
            return Err(format!(
                "config.toml: arm{} has q0 but not every arm does (give every arm a home posture, or none)",
                k + 1
            ));
        }
        return Ok(None);
    };
    let op = operating_point(config, robots, &q0).map_err(|e| fmi_names(&e.to_string()))?;
    Ok(Some((q0, op)))
}

impl Model for MultiArmImpedanceFmu {
    fn build(ctx: &BuildContext<'_>, vars: &mut VariableBuilder) -> Result<Self, String> {
        // the controller's configuration plus `stop_time` (s) of the default experiment
        let mut table: toml::Table = ctx.config()?;
        let stop_time = match table.remove("stop_time") {
            None => None,
            Some(toml::Value::Float(x)) => Some(x),
            Some(toml::Value::Integer(x)) => Some(x as f64),
            Some(v) => {
                return Err(format!(
                    "config.toml: `stop_time` must be a number, found {}",
                    v.type_str()
                ));
            }
        };
        let config: MultiArmConfig = toml::Value::Table(table)
            .try_into()
            .map_err(|e| format!("config.toml: {e}"))?;
        config.validate().map_err(|e| fmi_names(&e.to_string()))?;
        let mut robots = Vec::with_capacity(config.arms.len());
        for a in &config.arms {
            let text = ctx.read_text(&a.urdf)?;
            robots.push(parse_urdf(&text).map_err(|e| format!("{}: {e}", a.urdf))?);
        }
        let ctrl = MultiArmController::from_models(&config, robots.clone())
            .map_err(|e| fmi_names(&e.to_string()))?;
        let p = ctrl.params().clone();
        let n_arms = ctrl.num_arms();
        // start values: the operating point at the home postures, else every joint at 0 and no load
        let home = nominal_operating_point(&config, &robots)?;

        // ------------------------------------------------------------ per-arm inputs and outputs
        let mut arms = Vec::with_capacity(n_arms);
        for k in 0..n_arms {
            let a = &config.arms[k];
            let model = ctrl.model(k);
            let n = model.nv;
            let pre = format!("arm{}", k + 1);
            let joints: Vec<String> = model.joints.iter().map(|j| j.name.clone()).collect();
            let per_joint = |what: &str| {
                joints
                    .iter()
                    .map(|j| format!("{what} of joint {j}"))
                    .collect::<Vec<_>>()
            };
            let name = |s: &str| format!("{pre}.{s}");
            let out3 = |vars: &mut VariableBuilder, s: &str, unit: &str, d: &str| {
                vars.real_vec(&name(s), 3)
                    .output()
                    .discrete()
                    .initial(Initial::Calculated)
                    .unit(unit)
                    .description(d)
                    .add()
            };
            let outq = |vars: &mut VariableBuilder, s: &str, d: &str| {
                vars.real_vec(&name(s), 4)
                    .output()
                    .discrete()
                    .initial(Initial::Calculated)
                    .unit("1")
                    .description(d)
                    .add()
            };
            let out1 = |vars: &mut VariableBuilder, s: &str, unit: &str, d: &str| {
                vars.real(&name(s))
                    .output()
                    .discrete()
                    .initial(Initial::Calculated)
                    .unit(unit)
                    .description(d)
                    .add()
            };
            let outb = |vars: &mut VariableBuilder, s: &str, d: &str| {
                vars.boolean(&name(s))
                    .output()
                    .discrete()
                    .initial(Initial::Calculated)
                    .description(d)
                    .add()
            };
            let (q0, reading, hold) = match &home {
                Some((q0, op)) => (
                    q0[k].clone(),
                    op.arms[k].reading,
                    op.arms[k].torque.as_slice().to_vec(),
                ),
                None => (vec![0.0; n], Vec6::zeros(), vec![0.0; n]),
            };
            let q = vars
                .real_vec(&name("q"), n)
                .input()
                .starts(&q0)
                .unit("rad")
                .element_descriptions(per_joint(
                    "measured angle (starts at the home posture arms[k].q0)",
                ))
                .add()?;
            let dq = vars
                .real_vec(&name("dq"), n)
                .input()
                .start(0.0)
                .unit("rad/s")
                .element_descriptions(per_joint("measured velocity"))
                .add()?;
            let force = vars.real_vec(&name("ft.force"), 3).input().starts(&reading.as_slice()[..3]).unit("N")
                .description(&format!("wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; {pre}.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture")).add()?;
            let torque = vars.real_vec(&name("ft.torque"), 3).input().starts(&reading.as_slice()[3..]).unit("N.m")
                .description(&format!("wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); {pre}.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture")).add()?;
            let joint_torque = vars
                .real_vec(&name("joint_torque"), n)
                .input()
                .starts(&hold)
                .unit("N.m")
                .element_descriptions(per_joint(&format!(
                    "measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with {pre}.sensing.source = 1; starts at the torque that holds the object at rest at the home posture"
                )))
                .add()?;
            let tau = vars
                .real_vec(&name("tau"), n)
                .output()
                .discrete()
                .initial(Initial::Calculated)
                .unit("N.m")
                .element_descriptions(per_joint(
                    "commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs",
                ))
                .add()?;
            let position = out3(
                vars,
                "position",
                "m",
                "control frame origin (flange) as measured, world",
            )?;
            let quaternion = outq(
                vars,
                "quaternion",
                "control frame orientation as measured (w, x, y, z), world",
            )?;
            let ref_position = out3(
                vars,
                "reference.position",
                "m",
                "reference position p_kr tracked by the inner loop (eq. 25 or 28), world",
            )?;
            let ref_quaternion = outq(
                vars,
                "reference.quaternion",
                "reference orientation Q_kr tracked by the inner loop (w, x, y, z), world",
            )?;
            let wrench_force = out3(
                vars,
                "wrench.force",
                "N",
                "h_k: filtered, bias-corrected force at the end-effector point, world",
            )?;
            let wrench_torque = out3(
                vars,
                "wrench.torque",
                "N.m",
                "h_k: moment about the end-effector point, world",
            )?;
            let internal_force = out3(
                vars,
                "internal.force",
                "N",
                "f_Ik: internal part of h_k (eq. 6), world",
            )?;
            let internal_torque = out3(
                vars,
                "internal.torque",
                "N.m",
                "mu_Ik: internal part of h_k (eq. 6), world",
            )?;
            let internal_force_norm = out1(vars, "internal.force_norm", "N", "|f_Ik|")?;
            let internal_torque_norm = out1(vars, "internal.torque_norm", "N.m", "|mu_Ik|")?;
            let position_error = out3(vars, "position_error", "m", "p_kr - p_k, world")?;
            let orientation_error = out3(
                vars,
                "orientation_error",
                "1",
                "R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world",
            )?;
            let manipulability = out1(
                vars,
                "manipulability",
                "1",
                "sqrt(det(J J^T)) of the control frame Jacobian",
            )?;
            let sigma_min = out1(
                vars,
                "sigma_min",
                "1",
                "smallest singular value of the control frame Jacobian (estimate)",
            )?;
            let disturbance = vars
                .real_vec(&name("disturbance"), n)
                .output()
                .discrete()
                .initial(Initial::Calculated)
                .unit("N.m")
                .element_descriptions(per_joint(
                    "d-hat of eq. 8: the observer's estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0",
                ))
                .add()?;
            let near_singular = outb(
                vars,
                "near_singular",
                "sigma_min below singularity.sigma_threshold: damped least squares active",
            )?;
            let saturated = outb(
                vars,
                "saturated",
                "a torque limit clipped the command at the last tick",
            )?;
            let rate_limited = outb(
                vars,
                "rate_limited",
                "the torque-rate limit clipped the command at the last tick",
            )?;
            let sensor_frozen = outb(
                vars,
                "sensor_frozen",
                "the wrist wrench has been bit-identical for fault.frozen_periods ticks",
            )?;

            // ------------------------------------------------------------ per-arm parameters
            let fixed3 =
                |vars: &mut VariableBuilder, s: &str, x: &[f64; 3], unit: &str, d: &str| {
                    vars.real_vec(&name(s), 3)
                        .parameter()
                        .fixed()
                        .starts(x)
                        .unit(unit)
                        .description(d)
                        .add()
                };
            let base_xyz = fixed3(
                vars,
                "base_xyz",
                &a.base_xyz,
                "m",
                "base position in the world",
            )?;
            let base_rpy = fixed3(
                vars,
                "base_rpy",
                &a.base_rpy,
                "rad",
                "base orientation in the world, roll-pitch-yaw (URDF convention)",
            )?;
            let grasp_rpy = fixed3(
                vars,
                "grasp_rpy",
                &a.grasp_rpy,
                "rad",
                "object frame relative to the flange frame at the grasp, roll-pitch-yaw",
            )?;
            let stick = fixed3(
                vars,
                "stick",
                &a.stick,
                "m",
                "virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7)",
            )?;
            let share = config
                .load_shares
                .as_ref()
                .map_or(1.0 / n_arms as f64, |s| s[k]);
            let load_share = vars.real(&name("load_share")).parameter().fixed().start(share).min(0.0).unit("1")
                .description("share lambda_k of the object wrench this arm carries in W-dagger (eq. 5; shares are normalised, > 0)").add()?;
            let posture_from_initial = vars
                .boolean(&name("posture_from_initial"))
                .parameter()
                .fixed()
                .start(a.posture.is_none())
                .description(
                    "null-space rest posture = the joint angles at the first valid step (else the posture parameter)",
                )
                .add()?;
            let posture = vars
                .real_vec(&name("posture"), n)
                .parameter()
                .fixed()
                .starts(p.arms[k].posture.as_slice())
                .unit("rad")
                .element_descriptions(per_joint(
                    "null-space rest angle (used unless posture_from_initial)",
                ))
                .add()?;
            let sensor_negate = vars
                .boolean(&name("sensor.negate"))
                .parameter()
                .fixed()
                .start(a.sensor.negate)
                .description(&format!("flips the sign of {pre}.ft.force and {pre}.ft.torque: true reads them as the external wrench the environment applies to the robot, false (default) as the wrench the robot applies to the environment"))
                .add()?;
            let sensing_source = vars.integer(&name("sensing.source")).parameter().fixed()
                .start(a.sensor.source.index()).min(0.0).max(1.0)
                .description(&format!("where h_k comes from: 0 the wrist sensor ({pre}.ft.force, {pre}.ft.torque), 1 the joint torque sensors ({pre}.joint_torque, through an external-torque observer and J^T's damped least-squares inverse; the wrist inputs are then ignored)"))
                .add()?;
            let torque_limits = vars
                .real_vec(&name("torque_limits"), n)
                .parameter()
                .tunable()
                .starts(p.arms[k].torque_limits.as_slice())
                .unit("N.m")
                .element_descriptions(per_joint(&format!(
                    "torque limit (> 0; default the URDF effort) - {TUNABLE}"
                )))
                .add()?;
            let null_stiffness = vars
                .real_vec(&name("null_stiffness"), n)
                .parameter()
                .tunable()
                .starts(p.arms[k].null_stiffness.as_slice())
                .unit("N.m/rad")
                .element_descriptions(per_joint(&format!(
                    "null-space posture stiffness (>= 0) - {TUNABLE}"
                )))
                .add()?;
            let null_damping = vars
                .real_vec(&name("null_damping"), n)
                .parameter()
                .tunable()
                .starts(p.arms[k].null_damping.as_slice())
                .unit("N.m.s/rad")
                .element_descriptions(per_joint(&format!(
                    "null-space joint damping (>= 0) - {TUNABLE}"
                )))
                .add()?;
            let bias = p.arms[k].sensor.bias;
            let sensor_bias_force = vars
                .real_vec(&name("sensor.bias_force"), 3)
                .parameter()
                .tunable()
                .starts(&[bias[0], bias[1], bias[2]])
                .unit("N")
                .description(&format!(
                    "wrist sensor force tare subtracted from the raw reading, sensor frame - {TUNABLE}"
                ))
                .add()?;
            let sensor_bias_torque = vars
                .real_vec(&name("sensor.bias_torque"), 3)
                .parameter()
                .tunable()
                .starts(&[bias[3], bias[4], bias[5]])
                .unit("N.m")
                .description(&format!(
                    "wrist sensor moment tare subtracted from the raw reading, sensor frame - {TUNABLE}"
                ))
                .add()?;
            let sensor_cutoff = vars
                .real(&name("sensor.cutoff_hz"))
                .parameter()
                .tunable()
                .start(p.arms[k].sensor.cutoff_hz)
                .unit("Hz")
                .description(&format!(
                    "first-order low-pass cutoff of the wrist wrench (<= 0: no filter) - {TUNABLE}"
                ))
                .add()?;
            arms.push(ArmVars {
                q,
                dq,
                force,
                torque,
                tau,
                position,
                quaternion,
                ref_position,
                ref_quaternion,
                wrench_force,
                wrench_torque,
                internal_force,
                internal_torque,
                internal_force_norm,
                internal_torque_norm,
                position_error,
                orientation_error,
                manipulability,
                sigma_min,
                disturbance,
                near_singular,
                saturated,
                rate_limited,
                sensor_frozen,
                base_xyz,
                base_rpy,
                grasp_rpy,
                stick,
                load_share,
                posture_from_initial,
                posture,
                sensor_negate,
                sensing_source,
                joint_torque,
                torque_limits,
                null_stiffness,
                null_damping,
                sensor_bias_force,
                sensor_bias_torque,
                sensor_cutoff,
            });
        }

        // ------------------------------------------------------------ desired trajectory inputs
        let in3 = |vars: &mut VariableBuilder, s: &str, unit: &str, d: &str| {
            vars.real_vec(s, 3)
                .input()
                .start(0.0)
                .unit(unit)
                .description(d)
                .add()
        };
        let (home_position, home_quaternion) = match &home {
            Some((_, op)) => {
                let q = &op.object_quaternion;
                (op.object_position, [q.eta, q.eps.x, q.eps.y, q.eps.z])
            }
            None => (Vec3::zeros(), [1.0, 0.0, 0.0, 0.0]),
        };
        let d_position = vars.real_vec("desired.position", 3).input().starts(home_position.as_slice()).unit("m")
            .description("desired object position p_ed, world (used unless trajectory.use_builtin); starts at the object's home position").add()?;
        let d_quaternion = vars.real_vec("desired.quaternion", 4).input().starts(&home_quaternion).unit("1")
            .description("desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object's home orientation").add()?;
        let d_velocity = in3(
            vars,
            "desired.velocity",
            "m/s",
            "desired object linear velocity, world",
        )?;
        let d_omega = in3(
            vars,
            "desired.omega",
            "rad/s",
            "desired object angular velocity, world",
        )?;
        let d_acceleration = in3(
            vars,
            "desired.acceleration",
            "m/s2",
            "desired object linear acceleration, world",
        )?;
        let d_angular_acceleration = in3(
            vars,
            "desired.angular_acceleration",
            "rad/s2",
            "desired object angular acceleration, world",
        )?;

        // ------------------------------------------------------------ object outputs
        let out3 = |vars: &mut VariableBuilder, s: &str, unit: &str, d: &str| {
            vars.real_vec(s, 3)
                .output()
                .discrete()
                .initial(Initial::Calculated)
                .unit(unit)
                .description(d)
                .add()
        };
        let outq = |vars: &mut VariableBuilder, s: &str, d: &str| {
            vars.real_vec(s, 4)
                .output()
                .discrete()
                .initial(Initial::Calculated)
                .unit("1")
                .description(d)
                .add()
        };
        let o_position = out3(
            vars,
            "object.position",
            "m",
            "object origin from the arms' kinematics (average over the arms of p_k + R_k s_k), world",
        )?;
        let o_quaternion = outq(
            vars,
            "object.quaternion",
            "object orientation from the arms' kinematics (w, x, y, z), world, sign-continuous",
        )?;
        let o_velocity = out3(
            vars,
            "object.velocity",
            "m/s",
            "object linear velocity from the arms' kinematics, world",
        )?;
        let o_omega = out3(
            vars,
            "object.omega",
            "rad/s",
            "object angular velocity from the arms' kinematics, world",
        )?;
        let o_des_position = out3(
            vars,
            "object.desired.position",
            "m",
            "desired object position in use (input or built-in trajectory), world",
        )?;
        let o_des_quaternion = outq(
            vars,
            "object.desired.quaternion",
            "desired object orientation in use (w, x, y, z), world, sign-continuous",
        )?;
        let o_ref_position = out3(
            vars,
            "object.reference.position",
            "m",
            "object reference p_er after the object impedance (eq. 24; = desired without it), world",
        )?;
        let o_ref_quaternion = outq(
            vars,
            "object.reference.quaternion",
            "object reference Q_er after the object impedance (w, x, y, z), world",
        )?;
        let o_wrench_force = out3(
            vars,
            "object.wrench.force",
            "N",
            "h_e = W h: force the arms apply to the object (eq. 4), world",
        )?;
        let o_wrench_torque = out3(
            vars,
            "object.wrench.torque",
            "N.m",
            "h_e = W h: moment the arms apply to the object about its origin, world",
        )?;
        let o_position_error = out3(
            vars,
            "object.position_error",
            "m",
            "p_ed - p_e (desired minus measured), world",
        )?;
        let o_orientation_error = out3(
            vars,
            "object.orientation_error",
            "1",
            "R_e eps_{ed,e}, world",
        )?;
        let o_angle_error = vars
            .real("object.angle_error")
            .output()
            .discrete()
            .initial(Initial::Calculated)
            .unit("rad")
            .description("rotation angle between the desired and the measured object frames")
            .add()?;
        let status = vars.integer("status").output().discrete().initial(Initial::Calculated)
            .description("status bits: 1 fault active, 2 non-finite joint state, 4 joint state out of range, 8 invalid wrench, 16 invalid trajectory, 32 near singular, 64 torque saturated, 128 rate limited, 256 sensor frozen, 512 numerical failure, 1024 recovering, 2048 bad input shape, 4096 an impedance displacement at impedance_limits, 8192 a numerical failure recurred on resuming: safe torque latched until reset").add()?;
        let fault_phase = vars.integer("fault_phase").output().discrete().initial(Initial::Calculated)
            .description("fault policy phase: 0 normal, 1 hold the last torque, 2 ramp to the safe torque, 3 safe torque (gravity compensation and damping), 4 recovering").add()?;

        // ------------------------------------------------------------ structural parameters
        let mode = vars.integer("mode").parameter().fixed().start(config.mode.index() as i32).min(0.0).max(3.0)
            .description("0 positional (eq. 12), 1 object impedance (eqs. 20-25), 2 internal-force impedance (eqs. 26-28), 3 both").add()?;
        let control_period = vars
            .real("control_period")
            .parameter()
            .fixed()
            .start(config.control_period)
            .min(1e-6)
            .max(1.0)
            .unit("s")
            .description("control period h: the control law runs at t0 + k h")
            .add()?;
        let gravity = vars
            .real_vec("gravity", 3)
            .parameter()
            .fixed()
            .starts(&config.gravity)
            .unit("m/s2")
            .description("gravity acceleration in the world")
            .add()?;
        let t = &config.trajectory;
        let use_builtin = vars
            .boolean("trajectory.use_builtin")
            .parameter()
            .tunable()
            .start(t.use_builtin)
            .description("follow the built-in quintic waypoint trajectory instead of the desired.* inputs (tunable)")
            .add()?;
        let traj_start_time = vars
            .real("trajectory.start_time")
            .parameter()
            .fixed()
            .start(t.start_time)
            .unit("s")
            .description("time at which the first waypoint segment starts")
            .add()?;
        let (start_measured, sxyz, srpy) = match &t.start {
            StartSpec::Pose { xyz, rpy } => (false, *xyz, *rpy),
            StartSpec::Keyword(_) => (true, [0.0; 3], [0.0; 3]),
        };
        let traj_start_measured = vars.boolean("trajectory.start_measured").parameter().fixed().start(start_measured)
            .description("start at the object pose the arms' kinematics give at the first control step (else trajectory.start.xyz/rpy)").add()?;
        let traj_start_xyz = vars
            .real_vec("trajectory.start.xyz", 3)
            .parameter()
            .fixed()
            .starts(&sxyz)
            .unit("m")
            .description("start position of the trajectory, world (unless start_measured)")
            .add()?;
        let traj_start_rpy = vars
            .real_vec("trajectory.start.rpy", 3)
            .parameter()
            .fixed()
            .starts(&srpy)
            .unit("rad")
            .description("start orientation of the trajectory, roll-pitch-yaw, world (unless start_measured)")
            .add()?;
        let traj_relative = vars
            .boolean("trajectory.relative")
            .parameter()
            .fixed()
            .start(t.relative)
            .description(
                "waypoints are offsets from the start pose (position added, rotation applied in the world frame)",
            )
            .add()?;
        let mut waypoints = Vec::with_capacity(t.waypoints.len());
        for (i, w) in t.waypoints.iter().enumerate() {
            let base = format!("trajectory.waypoint{}", i + 1);
            let xyz = vars
                .real_vec(&format!("{base}.xyz"), 3)
                .parameter()
                .fixed()
                .starts(&w.xyz)
                .unit("m")
                .description(&format!(
                    "goal position of segment {} (offset from the start if relative), world",
                    i + 1
                ))
                .add()?;
            let rpy = vars
                .real_vec(&format!("{base}.rpy"), 3)
                .parameter()
                .fixed()
                .starts(&w.rpy)
                .unit("rad")
                .description(&format!(
                    "goal orientation of segment {} (rotation of the start if relative), roll-pitch-yaw",
                    i + 1
                ))
                .add()?;
            let duration = vars
                .real(&format!("{base}.duration"))
                .parameter()
                .fixed()
                .start(w.duration)
                .unit("s")
                .description(&format!("duration of quintic segment {} (> 0)", i + 1))
                .add()?;
            waypoints.push(WaypointVars { xyz, rpy, duration });
        }
        let f = &config.fault;
        let fint = |vars: &mut VariableBuilder, s: &str, x: u32, d: &str| {
            vars.integer(s)
                .parameter()
                .fixed()
                .start(x.min(i32::MAX as u32) as i32)
                .min(0.0)
                .description(d)
                .add()
        };
        let freal = |vars: &mut VariableBuilder, s: &str, x: f64, unit: &str, d: &str| {
            vars.real(s)
                .parameter()
                .fixed()
                .start(x)
                .unit(unit)
                .description(d)
                .add()
        };
        let fault_hold = fint(
            vars,
            "fault.hold_periods",
            f.hold_periods,
            "invalid inputs: periods the last torque is held",
        )?;
        let fault_ramp = freal(
            vars,
            "fault.ramp_time",
            f.ramp_time,
            "s",
            "duration of the ramp to the safe torque and of the blend back on recovery (>= 0)",
        )?;
        let fault_recovery = fint(
            vars,
            "fault.recovery_periods",
            f.recovery_periods,
            "consecutive valid periods before control resumes (>= 1)",
        )?;
        let fault_safe_damping = freal(
            vars,
            "fault.safe_damping",
            f.safe_damping,
            "N.m.s/rad",
            "joint damping of the safe torque (>= 0)",
        )?;
        let fault_margin = freal(
            vars,
            "fault.position_margin",
            f.position_margin,
            "rad",
            "a joint angle this far outside its limits is absurd (> 0)",
        )?;
        let fault_vfactor = freal(
            vars,
            "fault.velocity_factor",
            f.velocity_factor,
            "1",
            "a joint speed above this multiple of the URDF limit is absurd (> 0)",
        )?;
        let fault_max_force = freal(
            vars,
            "fault.max_force",
            f.max_force,
            "N",
            "a measured force above this norm is absurd (> 0)",
        )?;
        let fault_max_moment = freal(
            vars,
            "fault.max_moment",
            f.max_moment,
            "N.m",
            "a measured moment above this norm is absurd (> 0)",
        )?;
        let fault_frozen = fint(
            vars,
            "fault.frozen_periods",
            f.frozen_periods,
            "bit-identical wrench readings before a sensor counts as frozen (0: off)",
        )?;

        // ------------------------------------------------------------ tunable gains and impedances
        let mat = |vars: &mut VariableBuilder, s: &str, m: &Mat3, unit: &str, d: &str| {
            vars.real_mat(s, 3, 3)
                .parameter()
                .tunable()
                .starts(&row_major(m))
                .unit(unit)
                .description(&format!(
                    "{d} (3x3, symmetric positive definite) - {TUNABLE}"
                ))
                .add()
        };
        let scalar = |vars: &mut VariableBuilder, s: &str, x: f64, unit: &str, d: &str| {
            vars.real(s)
                .parameter()
                .tunable()
                .start(x)
                .unit(unit)
                .description(&format!("{d} - {TUNABLE}"))
                .add()
        };
        let principal = |vars: &mut VariableBuilder,
                         s: &str,
                         spec: &Matrix3Spec,
                         k: &Mat3,
                         unit: &str,
                         d: &str|
         -> Result<Principal, String> {
            let (g, ax) = principal_of(spec, k);
            let values = vars
                .real_vec(&format!("{s}.principal"), 3)
                .parameter()
                .tunable()
                .starts(&g)
                .unit(unit)
                .description(&format!(
                    "{d}: principal stiffnesses gamma_1..3 (> 0, eq. 17) - {TUNABLE}"
                ))
                .add()?;
            let axes = vars
                .real_mat(&format!("{s}.axes"), 3, 3)
                .parameter()
                .tunable()
                .starts(&ax)
                .unit("1")
                .description(&format!(
                    "{d}: principal axes, row i = unit axis u_i (orthonormal, world frame) - {TUNABLE}"
                ))
                .add()?;
            Ok(Principal { values, axes })
        };
        let object_mass = scalar(
            vars,
            "object.mass",
            p.object.mass,
            "kg",
            "object mass m_e (> 0)",
        )?;
        let object_inertia = mat(
            vars,
            "object.inertia",
            &p.object.inertia,
            "kg.m2",
            "object inertia J_e about its origin (centre of mass), object frame",
        )?;
        let kp_pos = mat(
            vars,
            "inner_loop.kp_pos",
            &p.gains.kp_pos,
            "1/s2",
            "inner-loop position gain k_Pp (eq. 10), world",
        )?;
        let kv_pos = mat(
            vars,
            "inner_loop.kv_pos",
            &p.gains.kv_pos,
            "1/s",
            "inner-loop velocity gain k_Vp (eq. 10), world",
        )?;
        let kp_ori = mat(
            vars,
            "inner_loop.kp_ori",
            &p.gains.kp_ori,
            "1/s2",
            "inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world",
        )?;
        let kv_ori = mat(
            vars,
            "inner_loop.kv_ori",
            &p.gains.kv_ori,
            "1/s",
            "inner-loop angular velocity gain k_Veps (eq. 11), world",
        )?;
        let sigma_threshold = scalar(
            vars,
            "singularity.sigma_threshold",
            p.singularity.sigma_threshold,
            "1",
            "smallest singular value of J below which damped least squares starts (> 0)",
        )?;
        let max_damping = scalar(
            vars,
            "singularity.max_damping",
            p.singularity.max_damping,
            "1",
            "damped-least-squares lambda^2 at sigma_min = 0, units of J M^-1 J^T (> 0)",
        )?;
        let alpha_p = scalar(
            vars,
            "object_impedance.alpha_p",
            p.object.alpha_p,
            "1",
            "impedance mass alpha_p m_e (eq. 22); alpha_p > 1",
        )?;
        let alpha_eps = scalar(
            vars,
            "object_impedance.alpha_eps",
            p.object.alpha_eps,
            "1",
            "impedance inertia alpha_eps J_e (eq. 23); alpha_eps > 1",
        )?;
        let oi = &config.object_impedance;
        let oi_damping_p = mat(
            vars,
            "object_impedance.damping_p",
            &p.object.damping_p,
            "N.s/m",
            "object impedance damping D_pe (eq. 22), world",
        )?;
        let oi_stiffness_p = principal(
            vars,
            "object_impedance.stiffness_p",
            &oi.stiffness_p,
            &p.object.stiffness_p,
            "N/m",
            "object impedance stiffness K_pe (eq. 22)",
        )?;
        let oi_damping_eps = mat(
            vars,
            "object_impedance.damping_eps",
            &p.object.damping_eps,
            "N.m.s/rad",
            "object impedance rotational damping D_epse (eq. 23), reference frame",
        )?;
        let oi_stiffness_eps = principal(
            vars,
            "object_impedance.stiffness_eps",
            &oi.stiffness_eps,
            &p.object.stiffness_eps,
            "N.m/rad",
            "object impedance rotational stiffness K_epse (eqs. 16-18, 23)",
        )?;
        let ii = &config.internal_impedance;
        let ii_mass_p = mat(
            vars,
            "internal_impedance.mass_p",
            &p.internal_p.mass,
            "kg",
            "internal impedance mass M_pI (eq. 26)",
        )?;
        let ii_damping_p = mat(
            vars,
            "internal_impedance.damping_p",
            &p.internal_p.damping,
            "N.s/m",
            "internal impedance damping D_pI (eq. 26)",
        )?;
        let ii_stiffness_p = principal(
            vars,
            "internal_impedance.stiffness_p",
            &ii.stiffness_p,
            &p.internal_p.stiffness,
            "N/m",
            "internal impedance stiffness K_pI (eq. 26)",
        )?;
        let ii_mass_eps = mat(
            vars,
            "internal_impedance.mass_eps",
            &p.internal_eps.mass,
            "kg.m2",
            "internal impedance inertia M_epsI (eq. 27)",
        )?;
        let ii_damping_eps = mat(
            vars,
            "internal_impedance.damping_eps",
            &p.internal_eps.damping,
            "N.m.s/rad",
            "internal impedance rotational damping D_epsI (eq. 27)",
        )?;
        let ii_stiffness_eps = principal(
            vars,
            "internal_impedance.stiffness_eps",
            &ii.stiffness_eps,
            &p.internal_eps.stiffness,
            "N.m/rad",
            "internal impedance rotational stiffness K_epsI (eq. 27)",
        )?;
        let torque_rate = scalar(
            vars,
            "limits.torque_rate",
            p.torque_rate,
            "N.m/s",
            "torque-rate limit per joint (> 0; inf = off)",
        )?;
        let parameter_time_constant = vars
            .real("limits.parameter_time_constant")
            .parameter()
            .tunable()
            .start(p.parameter_time_constant)
            .min(0.0)
            .max(60.0)
            .unit("s")
            .description(&format!("time constant of the first-order filter through which the gains and impedances (inner loop, object and internal impedance, null-space stiffness and damping) move to a value set while stepping, so that the torque does not jump; limits, switches, bias and posture take effect at once; 0 = immediate - {TUNABLE}"))
            .add()?;
        let observer_bandwidth = vars
            .real("observer.bandwidth")
            .parameter()
            .tunable()
            .start(p.observer_bandwidth)
            .min(0.0)
            .max(MAX_OBSERVER_BANDWIDTH)
            .unit("rad/s")
            .description(&format!("bandwidth K_O of the disturbance observer that estimates eq. 8's d-hat (model error and joint friction; the measured wrench is excluded); 0 = off - {TUNABLE}"))
            .add()?;
        let il = &p.impedance_limits;
        let mut impedance_limit = |s: &str, x: f64, unit: &str, d: &str| {
            vars.real(&format!("impedance_limits.{s}"))
                .parameter()
                .tunable()
                .start(x)
                .min(0.0)
                .unit(unit)
                .description(&format!("largest {d} of the object and internal impedances' displacement from the desired frame (> 0, inf = no bound; status bit 4096 when it acts) - {TUNABLE}"))
                .add()
        };
        let impedance_limits = [
            impedance_limit("position", il.position, "m", "|delta p|")?,
            impedance_limit("velocity", il.velocity, "m/s", "|d/dt delta p|")?,
            impedance_limit("angle", il.angle, "rad", "rotation angle")?,
            impedance_limit(
                "angular_velocity",
                il.angular_velocity,
                "rad/s",
                "|delta omega|",
            )?,
        ];
        let wrench_compensation = vars
            .boolean("sensing.wrench_compensation")
            .parameter()
            .tunable()
            .start(p.wrench_compensation)
            .description(&format!(
                "add J^T h (the measured wrench) in eq. 8 - {TUNABLE}"
            ))
            .add()?;
        let joint_torque_bandwidth = vars
            .real("sensing.joint_torque_bandwidth")
            .parameter()
            .fixed()
            .start(config.sensing.joint_torque_bandwidth)
            .min(1e-3)
            .max(MAX_OBSERVER_BANDWIDTH)
            .unit("rad/s")
            .description(
                "bandwidth K_W of the external-torque observer of the arms with sensing.source = 1",
            )
            .add()?;
        let joint_torque_tare = vars
            .boolean("sensing.joint_torque_tare")
            .parameter()
            .fixed()
            .start(config.sensing.joint_torque_tare)
            .description("an arm with sensing.source = 1 takes its first joint torques as those that hold the object at rest (tares the link-model error at the start posture)")
            .add()?;
        let internal_compensation = vars.integer("sensing.internal_compensation").parameter().fixed()
            .start(config.sensing.internal_compensation.index() as i32).min(0.0).max(2.0)
            .description("part of h_k compensated in eq. 8: 0 always the whole wrench, 1 never the internal part h_Ik (only h_Mk = h_k - h_Ik), 2 the whole wrench only with the internal-force impedance (modes 2, 3); compensating h_Ik without the internal impedance leaves the internal force unbounded").add()?;

        let g = GlobalVars {
            d_position,
            d_quaternion,
            d_velocity,
            d_omega,
            d_acceleration,
            d_angular_acceleration,
            o_position,
            o_quaternion,
            o_velocity,
            o_omega,
            o_des_position,
            o_des_quaternion,
            o_ref_position,
            o_ref_quaternion,
            o_wrench_force,
            o_wrench_torque,
            o_position_error,
            o_orientation_error,
            o_angle_error,
            status,
            fault_phase,
            mode,
            control_period,
            gravity,
            traj_start_time,
            traj_start_measured,
            traj_start_xyz,
            traj_start_rpy,
            traj_relative,
            waypoints,
            fault_hold,
            fault_ramp,
            fault_recovery,
            fault_safe_damping,
            fault_margin,
            fault_vfactor,
            fault_max_force,
            fault_max_moment,
            fault_frozen,
            use_builtin,
            object_mass,
            object_inertia,
            kp_pos,
            kv_pos,
            kp_ori,
            kv_ori,
            sigma_threshold,
            max_damping,
            alpha_p,
            alpha_eps,
            oi_damping_p,
            oi_stiffness_p,
            oi_damping_eps,
            oi_stiffness_eps,
            ii_mass_p,
            ii_damping_p,
            ii_stiffness_p,
            ii_mass_eps,
            ii_damping_eps,
            ii_stiffness_eps,
            torque_rate,
            parameter_time_constant,
            observer_bandwidth,
            impedance_limits,
            wrench_compensation,
            joint_torque_bandwidth,
            joint_torque_tare,
            internal_compensation,
        };
        let stop_time = stop_time.unwrap_or_else(|| {
            let d: f64 = config.trajectory.waypoints.iter().map(|w| w.duration).sum();
            config.trajectory.start_time.max(0.0) + d + 1.0
        });
        Ok(MultiArmImpedanceFmu {
            inputs: ctrl.new_inputs(),
            outputs: ctrl.new_outputs(),
            clock: SampledClock::new(0.0, config.control_period)?,
            config,
            robots,
            ctrl,
            arms,
            g,
            stop_time,
            start_time: 0.0,
        })
    }

    fn info(&self) -> ModelInfo {
        ModelInfo {
            description: format!(
                "Cooperative impedance control of {} arms rigidly holding one object (Caccavale & Villani): object impedance, internal-force impedance and an inverse-dynamics inner loop per arm",
                self.ctrl.num_arms()
            ),
            equations: "Inner loop per arm k (eqs. 8-11; redundant arms: dynamically consistent inverse, null-space posture, DLS near singularities):\n  \
                        tau_k = M_k J_k#(a_k - Jdot_k qdot_k) + C_k qdot_k + g_k + J_k^T h_k   (J^T h only with sensing.wrench_compensation)\n  \
                        a_pk = pddot_kr + k_Vp (pdot_kr - pdot_k) + k_Pp (p_kr - p_k)\n  \
                        a_ek = omegadot_kr + k_Ve (omega_kr - omega_k) + k_Pe R_k eps_{kr,k},   Q_{kr,k} = Q_k^-1 * Q_kr\n\
                        Grasp (eqs. 4-7): h_e = W h, h = W# h_e + V V# h (W# = load distribution about the share-weighted grasp centroid,\n  \
                        so a pure object wrench gives no internal wrench), h_I = V V# h; C: p_k = p_e - R_e s_k, R_k = R_e, ...\n\
                        Positional (eq. 12): Sigma_kr = C(Sigma_ed).\n\
                        Orientation stiffness (eqs. 16-18): K' = 2 (eta I + S(eps)) K, K = U diag(gamma) U^T: moment gamma_i sin(theta) about u_i.\n\
                        Object impedance (eqs. 20-23, integrated in the equivalent form without the sampled algebraic loop):\n  \
                        alpha_p m_e Dpddot + D_pe Dpdot + K_pe Dp = f_env,  alpha_e J_e Domegadot + D_ee Domega + K'_ee eps = mu_env\n\
                        References (eqs. 24-25): Sigma_er = I(Sigma_ed, h_e), Sigma_kd = C(Sigma_er).\n\
                        Internal impedance (eqs. 26-28): M_pI Dpddot + D_pI Dpdot + K_pI Dp = f_Ik, M_eI Domegadot + D_eI Domega + K'_eI eps = mu_Ik,\n  \
                        Sigma_kr = I(Sigma_kd, h_Ik).\n\
                        Both impedances: exact zero-order-hold transition of the linear part, Heun step of the rotational nonlinearity."
                .into(),
            default_experiment: DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(self.stop_time),
                step_size: Some(self.clock.period()),
                tolerance: None,
            },
            can_handle_variable_step: false,
        }
    }

    fn experiment_set(&mut self, experiment: &Experiment) {
        self.start_time = experiment.start_time;
    }

    // Outputs at t0 = the tick at t0 on the current inputs, evaluated on a fresh controller
    // (allocates: initialization mode only), so the run's controller state stays as constructed.
    fn calculate_initial_values(&mut self, values: &mut Values) -> Result<(), String> {
        let mut preview = self.rebuild(values)?;
        self.read_inputs(values);
        self.inputs.time = self.start_time;
        let _ = preview.step(&self.inputs, &mut self.outputs);
        self.write_outputs(values);
        Ok(())
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        experiment: &Experiment,
        log: &Logger,
    ) -> Result<(), String> {
        let ctrl = self.rebuild(values)?;
        self.clock = SampledClock::new(experiment.start_time, ctrl.period())
            .map_err(|e| format!("parameter `control_period`: {e}"))?;
        self.inputs = ctrl.new_inputs();
        self.outputs = ctrl.new_outputs();
        self.ctrl = ctrl;
        log.event(format_args!(
            "MultiArmImpedance: {} arms ({} joints), mode {:?}, control period {} s, built-in trajectory {}",
            self.ctrl.num_arms(),
            (0..self.ctrl.num_arms())
                .map(|k| self.ctrl.arm_dofs(k).to_string())
                .collect::<Vec<_>>()
                .join(" + "),
            self.ctrl.mode(),
            self.ctrl.period(),
            if values.get(self.g.use_builtin) { "on" } else { "off" }
        ));
        Ok(())
    }

    fn tunables_changed(&mut self, values: &mut Values, _changed: &Changes) -> Result<(), String> {
        let p = self.tunables(values)?;
        self.ctrl
            .apply_params(&p)
            .map_err(|e| fmi_names(&e.to_string()))
    }

    fn do_step(&mut self, values: &mut Values, _t: f64, h: f64, log: &Logger) -> StepOutcome {
        let ticks = match self.clock.due(_t, h) {
            Ok(ticks) => ticks,
            Err(m) => return StepOutcome::Error(m),
        };
        if ticks.is_empty() {
            return StepOutcome::Ok;
        }
        self.read_inputs(values);
        let mut outcome = StepOutcome::Ok;
        for k in ticks {
            self.inputs.time = self.clock.tick_time(k);
            let status = self.ctrl.step_command(&self.inputs, &mut self.outputs);
            let text = self.ctrl.log_messages();
            if text.is_empty() {
                continue;
            }
            // events only (each is reported once by the controller): this allocates, a normal step does not
            let at = self.inputs.time;
            let text = if text.contains("arm ") {
                format!("{text} [controller indices are 0-based: arm 0 is arm1, q[0] is arm1.q[1]]")
            } else {
                text.to_string()
            };
            match status {
                StepStatus::Ok => log.event(format_args!("t = {at} s: {text}")),
                StepStatus::Warning | StepStatus::Fault => {
                    outcome = match outcome {
                        StepOutcome::Warning(prev) => {
                            StepOutcome::Warning(format!("{prev}\ntick at t = {at} s: {text}"))
                        }
                        _ => StepOutcome::Warning(format!("tick at t = {at} s: {text}")),
                    }
                }
            }
        }
        // the diagnostics are a function of the state: formed once, after the last tick
        self.ctrl.diagnostics(&mut self.outputs);
        self.write_outputs(values);
        outcome
    }

    fn save_state(&self, out: &mut StateWriter) {
        self.clock.save(out);
        let mut bytes = Vec::new();
        self.ctrl.save_state(&mut bytes);
        out.bytes(&bytes);
    }

    fn load_state(&mut self, values: &Values, input: &mut StateReader<'_>) -> Result<(), String> {
        let mut clock = self.clock;
        clock.load(input)?;
        let bytes = input.bytes()?;
        let mut ctrl = self.rebuild(values)?;
        ctrl.load_state(bytes)?;
        self.inputs = ctrl.new_inputs();
        self.outputs = ctrl.new_outputs();
        self.ctrl = ctrl;
        self.clock = clock;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::fmi_names;

    #[test]
    fn controller_paths_become_fmu_variable_names() {
        assert_eq!(
            fmi_names("parameter `arms[1].torque_limits[3]` = -1 is invalid"),
            "parameter `arm2.torque_limits[4]` = -1 is invalid"
        );
        assert_eq!(fmi_names("`arms[0].stick` = [NaN]"), "`arm1.stick` = [NaN]");
        assert_eq!(
            fmi_names("`trajectory.waypoints[2].duration` = 0"),
            "`trajectory.waypoint3.duration` = 0"
        );
        assert_eq!(fmi_names("`load_shares[1]` = 0"), "`arm2.load_share` = 0");
        assert_eq!(
            fmi_names("`arms[*].stick` and arms[x] stay"),
            "`arms[*].stick` and arms[x] stay"
        );
        assert_eq!(fmi_names("über arms[3]"), "über arm4");
    }
}
