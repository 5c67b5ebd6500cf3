//! Configuration of the multi-arm controller (TOML, serde) and its validation.
//!
//! Every rejection names the parameter by its TOML path, its value and the bound it violates.
//! Matrices (gains, damping, stiffness, mass, inertia) are given as a scalar (times I), a
//! diagonal `[a, b, c]`, a full row-major `[[..], [..], [..]]`, or by principal values and axes
//! `{ principal = [γ1, γ2, γ3], axes = [u1, u2, u3] }` (eq. 17, K = U Γ Uᵀ with U = [u1 u2 u3]
//! orthonormal).

// `!(x > 0.0)` is deliberate throughout: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::impedance::{DisplacementLimits, Impedance3, ObjectImpedanceParams};
use super::inner_loop::{InnerLoopGains, SingularityParams};
use super::orientation::{Quaternion, stiffness_from_principal};
use super::safety::FaultPolicy;
use crate::control::joint_torque::WrenchSource;
use crate::dynamics::spatial::{Mat3, Vec3, Vec6};
use nalgebra::{DVector, SymmetricEigen};
use serde::{Deserialize, Serialize};
use std::path::{Component, Path};

/// A rejected configuration or parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// `parameter` = `value` violates `bound`
    #[error("parameter `{parameter}` = {value} is invalid: must be {bound}")]
    Invalid {
        parameter: String,
        value: String,
        bound: String,
    },
    /// the TOML text could not be read
    #[error("configuration could not be read: {0}")]
    Parse(String),
    /// an arm model could not be loaded or lacks a frame
    #[error("parameter `{parameter}` (`{value}`): {message}")]
    Model {
        parameter: String,
        value: String,
        message: String,
    },
}

pub(crate) fn invalid(
    parameter: impl Into<String>,
    value: impl std::fmt::Debug,
    bound: impl Into<String>,
) -> ConfigError {
    ConfigError::Invalid {
        parameter: parameter.into(),
        value: format!("{value:?}"),
        bound: bound.into(),
    }
}

/// Which references the inner loops track (section 4 and 5 of the paper).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// eq. (12): arm references are C(object desired)
    Positional,
    /// eqs. (24)-(25): arm references are C(object reference from the object impedance)
    ObjectImpedance,
    /// eq. (28) on C(object desired)
    InternalImpedance,
    /// eq. (28) on C(object reference from the object impedance)
    #[default]
    Both,
}

impl Mode {
    pub fn uses_object_impedance(self) -> bool {
        matches!(self, Mode::ObjectImpedance | Mode::Both)
    }
    pub fn uses_internal_impedance(self) -> bool {
        matches!(self, Mode::InternalImpedance | Mode::Both)
    }
    pub fn index(self) -> u8 {
        match self {
            Mode::Positional => 0,
            Mode::ObjectImpedance => 1,
            Mode::InternalImpedance => 2,
            Mode::Both => 3,
        }
    }
    pub fn from_index(i: u8) -> Option<Mode> {
        [
            Mode::Positional,
            Mode::ObjectImpedance,
            Mode::InternalImpedance,
            Mode::Both,
        ]
        .get(i as usize)
        .copied()
    }
}

/// A 3x3 matrix parameter in one of four spellings (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Matrix3Spec {
    Scalar(f64),
    Diagonal([f64; 3]),
    Full([[f64; 3]; 3]),
    Principal {
        principal: [f64; 3],
        axes: [[f64; 3]; 3],
    },
}

impl Matrix3Spec {
    /// The matrix; principal axes are validated (orthonormal, γ > 0).
    pub fn to_matrix(&self, name: &str) -> Result<Mat3, ConfigError> {
        match self {
            Matrix3Spec::Scalar(s) => Ok(Mat3::identity() * *s),
            Matrix3Spec::Diagonal(d) => Ok(Mat3::from_diagonal(&Vec3::new(d[0], d[1], d[2]))),
            Matrix3Spec::Full(m) => Ok(Mat3::from_fn(|r, c| m[r][c])),
            Matrix3Spec::Principal { principal, axes } => {
                let u = Mat3::from_fn(|r, c| axes[c][r]);
                stiffness_from_principal(principal, &u).map_err(|msg| ConfigError::Invalid {
                    parameter: name.to_string(),
                    value: format!("principal = {principal:?}, axes = {axes:?}"),
                    bound: msg,
                })
            }
        }
    }
}

/// Relative symmetry tolerance of matrix parameters.
pub const SYMMETRY_TOLERANCE: f64 = 1e-9;

/// Checks that `m` is finite, symmetric and positive definite, naming `name` in the error.
pub fn check_spd(name: &str, m: &Mat3) -> Result<(), ConfigError> {
    let show = |m: &Mat3| {
        format!(
            "[[{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]",
            m[(0, 0)],
            m[(0, 1)],
            m[(0, 2)],
            m[(1, 0)],
            m[(1, 1)],
            m[(1, 2)],
            m[(2, 0)],
            m[(2, 1)],
            m[(2, 2)]
        )
    };
    if m.iter().any(|x| !x.is_finite()) {
        return Err(ConfigError::Invalid {
            parameter: name.into(),
            value: show(m),
            bound: "finite".into(),
        });
    }
    let asym = (m - m.transpose()).abs().max();
    if asym > SYMMETRY_TOLERANCE * m.abs().max().max(1.0) {
        return Err(ConfigError::Invalid {
            parameter: name.into(),
            value: show(m),
            bound: format!("symmetric (max |M − Mᵀ| = {asym:e} > {SYMMETRY_TOLERANCE:e} relative)"),
        });
    }
    let eig = SymmetricEigen::new(*m).eigenvalues;
    let min = eig.min();
    if !(min > 0.0) {
        return Err(ConfigError::Invalid {
            parameter: name.into(),
            value: show(m),
            bound: format!(
                "positive definite (eigenvalues {:.6e}, {:.6e}, {:.6e}; smallest must be > 0)",
                eig[0], eig[1], eig[2]
            ),
        });
    }
    Ok(())
}

fn check_positive(name: &str, x: f64) -> Result<(), ConfigError> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(invalid(name, x, "finite and > 0"))
    }
}

fn check_nonnegative(name: &str, x: f64) -> Result<(), ConfigError> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(invalid(name, x, "finite and >= 0"))
    }
}

fn check_finite3(name: &str, x: &[f64; 3]) -> Result<(), ConfigError> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(invalid(name, x, "finite"))
    }
}

/// Wrist force/torque sensor of one arm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct SensorConfig {
    /// bias [fx, fy, fz, mx, my, mz] subtracted from the raw reading, sensor frame, N and N.m
    #[serde(default)]
    pub bias: [f64; 6],
    /// low-pass cutoff, Hz (≤ 0 = no filter); defaults to `sensing.cutoff_hz`
    pub cutoff_hz: Option<f64>,
    /// the sensor reports the wrench the object applies to the flange
    #[serde(default)]
    pub negate: bool,
    /// where the arm's wrench comes from: `wrist_ft` (this sensor) or `joint_torque` (the arm's
    /// joint torque sensors, `control::joint_torque`; bias, cutoff and negate then do not apply)
    #[serde(default)]
    pub source: WrenchSource,
}

/// One arm: model, frames, base pose, grasp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmConfig {
    /// URDF file, relative to the resources directory
    pub urdf: String,
    /// frame whose origin is the end-effector (grasp) point, default the iiwa flange
    #[serde(default = "default_ee_frame")]
    pub ee_frame: String,
    /// frame in which the wrist sensor reports, default `ee_frame`
    pub sensor_frame: Option<String>,
    /// base position in the world, m
    #[serde(default)]
    pub base_xyz: [f64; 3],
    /// base orientation in the world, roll-pitch-yaw (URDF convention), rad
    #[serde(default)]
    pub base_rpy: [f64; 3],
    /// orientation of the object frame relative to `ee_frame` at the grasp (defines the control
    /// frame Σ_k aligned with the object), roll-pitch-yaw, rad
    #[serde(default)]
    pub grasp_rpy: [f64; 3],
    /// virtual stick ᵉs_k: from the end-effector point to the object origin, object frame, m
    pub stick: [f64; 3],
    /// per-joint torque limits, N.m (default: URDF effort limits)
    pub torque_limits: Option<Vec<f64>>,
    /// null-space rest posture, rad (default: the joint angles at the first valid step)
    pub posture: Option<Vec<f64>>,
    /// home posture, rad: the nominal operating point (see `operating_point`). The FMU's joint
    /// inputs start at it and its wrench inputs at the readings that hold the object at rest there
    pub q0: Option<Vec<f64>>,
    /// per-joint null-space stiffness, N.m/rad (default `null_space.stiffness`)
    pub null_stiffness: Option<Vec<f64>>,
    /// per-joint null-space damping, N.m.s/rad (default `null_space.damping`)
    pub null_damping: Option<Vec<f64>>,
    #[serde(default)]
    pub sensor: SensorConfig,
}

fn default_ee_frame() -> String {
    "iiwa_link_ee".into()
}

/// The held object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectConfig {
    /// mass m_e, kg
    pub mass: f64,
    /// inertia J_e about the object origin (centre of mass), object frame, kg.m²
    pub inertia: Matrix3Spec,
}

/// Inner-loop gains (eqs. 10-11), world frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InnerLoopConfig {
    pub kp_pos: Matrix3Spec,
    pub kv_pos: Matrix3Spec,
    pub kp_ori: Matrix3Spec,
    pub kv_ori: Matrix3Spec,
}

/// Null-space posture task defaults (per arm overrides in `arms`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NullSpaceConfig {
    /// posture stiffness, N.m/rad
    #[serde(default = "default_null_stiffness")]
    pub stiffness: f64,
    /// joint damping, N.m.s/rad
    #[serde(default = "default_null_damping")]
    pub damping: f64,
}

fn default_null_stiffness() -> f64 {
    20.0
}
fn default_null_damping() -> f64 {
    5.0
}

impl Default for NullSpaceConfig {
    fn default() -> Self {
        Self {
            stiffness: default_null_stiffness(),
            damping: default_null_damping(),
        }
    }
}

/// Damped least squares near singularities.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SingularityConfig {
    /// smallest singular value σ₀ of J below which damping starts (m for the linear rows)
    pub sigma_threshold: f64,
    /// damping λ²_max at σ_min = 0, units of J M⁻¹ Jᵀ
    pub max_damping: f64,
}

impl Default for SingularityConfig {
    fn default() -> Self {
        let d = SingularityParams::default();
        Self {
            sigma_threshold: d.sigma_threshold,
            max_damping: d.max_damping,
        }
    }
}

/// Object impedance (eqs. 20-23).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectImpedanceConfig {
    /// α_p > 1: impedance mass α_p m_e
    pub alpha_p: f64,
    /// α_ε > 1: impedance inertia α_ε J_e
    pub alpha_eps: f64,
    /// D_pe, N.s/m
    pub damping_p: Matrix3Spec,
    /// K_pe, N/m
    pub stiffness_p: Matrix3Spec,
    /// D_εe, N.m.s/rad
    pub damping_eps: Matrix3Spec,
    /// K_εe, N.m/rad
    pub stiffness_eps: Matrix3Spec,
}

/// Internal-force impedance (eqs. 26-27), the same for every arm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InternalImpedanceConfig {
    /// M_pI, kg
    pub mass_p: Matrix3Spec,
    /// D_pI, N.s/m
    pub damping_p: Matrix3Spec,
    /// K_pI, N/m
    pub stiffness_p: Matrix3Spec,
    /// M_εI, kg.m²
    pub mass_eps: Matrix3Spec,
    /// D_εI, N.m.s/rad
    pub damping_eps: Matrix3Spec,
    /// K_εI, N.m/rad
    pub stiffness_eps: Matrix3Spec,
}

/// Torque limits shared by the arms.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsConfig {
    /// torque-rate limit, N.m/s (inf = off)
    #[serde(default = "default_torque_rate")]
    pub torque_rate: f64,
    /// time constant of the filter through which the gains and impedances move to a value set
    /// while stepping, s (0 = immediate; `tuning`)
    #[serde(default = "default_parameter_time_constant")]
    pub parameter_time_constant: f64,
}

fn default_parameter_time_constant() -> f64 {
    0.05
}

fn default_torque_rate() -> f64 {
    2.0e4
}

impl Default for LimitsConfig {
    fn default() -> Self {
        Self {
            torque_rate: default_torque_rate(),
            parameter_time_constant: default_parameter_time_constant(),
        }
    }
}

/// Which part of the measured wrench h_k eq. (8) compensates with `wrench_compensation`.
///
/// With rigid grasps, compensating the internal part h_Ik as well removes the only thing that
/// bounds the internal force unless the internal-force impedance is active: the arms then follow
/// their commanded accelerations whatever the squeeze, and each sampled step adds to it what the
/// tracking errors of the arms disagree on (measured on MuJoCo: positional or object impedance
/// alone build hundreds of N within a second). Without the internal impedance the inner loops'
/// stiffness must bound it, as section 4 of the paper assumes ("the higher the gains, the larger
/// the internal forces").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum InternalCompensation {
    /// + J_kᵀ h_k, the whole measured wrench (eq. 8 as written)
    #[default]
    Always,
    /// + J_kᵀ (h_k − h_Ik): only the motion part h_M = W† W h of eq. (5)
    Never,
    /// `always` in the modes with the internal-force impedance, `never` in the others
    WithInternalImpedance,
}

impl InternalCompensation {
    /// Whether the internal part h_Ik is compensated in `mode`.
    pub fn applies(self, mode: Mode) -> bool {
        match self {
            InternalCompensation::Always => true,
            InternalCompensation::Never => false,
            InternalCompensation::WithInternalImpedance => mode.uses_internal_impedance(),
        }
    }

    pub fn index(self) -> u8 {
        match self {
            InternalCompensation::Always => 0,
            InternalCompensation::Never => 1,
            InternalCompensation::WithInternalImpedance => 2,
        }
    }

    pub fn from_index(i: u8) -> Option<Self> {
        [
            InternalCompensation::Always,
            InternalCompensation::Never,
            InternalCompensation::WithInternalImpedance,
        ]
        .get(i as usize)
        .copied()
    }
}

/// Wrench sensing shared by the arms.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensingConfig {
    /// default low-pass cutoff, Hz (≤ 0 = no filter)
    #[serde(default)]
    pub cutoff_hz: f64,
    /// add Jᵀ h (the measured wrench) in eq. (8)
    #[serde(default = "yes")]
    pub wrench_compensation: bool,
    /// which part of h eq. (8) compensates (see `InternalCompensation`)
    #[serde(default)]
    pub internal_compensation: InternalCompensation,
    /// bandwidth K_W of the external-torque observer of the `joint_torque` arms, rad/s (> 0)
    #[serde(default = "default_joint_torque_bandwidth")]
    pub joint_torque_bandwidth: f64,
    /// a `joint_torque` arm takes its first reading as the wrench that holds the object at rest
    /// (a tare of the link-model error at the start posture)
    #[serde(default = "yes")]
    pub joint_torque_tare: bool,
}

fn yes() -> bool {
    true
}

impl Default for SensingConfig {
    fn default() -> Self {
        Self {
            cutoff_hz: 0.0,
            wrench_compensation: true,
            internal_compensation: InternalCompensation::Always,
            joint_torque_bandwidth: DEFAULT_JOINT_TORQUE_BANDWIDTH,
            joint_torque_tare: true,
        }
    }
}

/// Bounds on the object and internal impedances' displacements and rates (`DisplacementLimits`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImpedanceLimitsConfig {
    /// largest |Δp|, m
    #[serde(default = "d_limit_position")]
    pub position: f64,
    /// largest |Δṗ|, m/s
    #[serde(default = "d_limit_velocity")]
    pub velocity: f64,
    /// largest rotation of the displacement, rad
    #[serde(default = "d_limit_angle")]
    pub angle: f64,
    /// largest |Δω|, rad/s
    #[serde(default = "d_limit_angular_velocity")]
    pub angular_velocity: f64,
}

fn d_limit_position() -> f64 {
    0.1
}
fn d_limit_velocity() -> f64 {
    0.5
}
fn d_limit_angle() -> f64 {
    0.35
}
fn d_limit_angular_velocity() -> f64 {
    2.0
}

impl Default for ImpedanceLimitsConfig {
    fn default() -> Self {
        Self {
            position: d_limit_position(),
            velocity: d_limit_velocity(),
            angle: d_limit_angle(),
            angular_velocity: d_limit_angular_velocity(),
        }
    }
}

impl ImpedanceLimitsConfig {
    pub fn to_limits(&self) -> DisplacementLimits {
        DisplacementLimits {
            position: self.position,
            velocity: self.velocity,
            angle: self.angle,
            angular_velocity: self.angular_velocity,
        }
    }
}

/// The disturbance observer of eq. (8)'s d̂ (`control::observer`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObserverConfig {
    /// bandwidth K_O, rad/s (0 = off)
    #[serde(default = "default_observer_bandwidth")]
    pub bandwidth: f64,
}

/// K_O of the default, K_O T = 0.2 at the shipped 1 ms period: fast enough to cancel joint
/// friction before it drives the object impedance into a stick-slip cycle (on MuJoCo with 0.5 N m
/// of Coulomb friction per joint, 10 and 30 rad/s leave a growing 3-9 mm oscillation, 100 rad/s
/// ±0.07 mm, 200 rad/s settles to 5e-5 mm), slow enough for the sampled loop.
pub const DEFAULT_OBSERVER_BANDWIDTH: f64 = 200.0;
/// Largest K_O accepted, rad/s.
pub const MAX_OBSERVER_BANDWIDTH: f64 = 1000.0;

/// K_W of the default, K_W T = 0.2 at the shipped 1 ms period, as K_O (docs/cells.md).
pub const DEFAULT_JOINT_TORQUE_BANDWIDTH: f64 = 200.0;

fn default_joint_torque_bandwidth() -> f64 {
    DEFAULT_JOINT_TORQUE_BANDWIDTH
}

fn default_observer_bandwidth() -> f64 {
    DEFAULT_OBSERVER_BANDWIDTH
}

impl Default for ObserverConfig {
    fn default() -> Self {
        Self {
            bandwidth: DEFAULT_OBSERVER_BANDWIDTH,
        }
    }
}

/// Fault policy (see `safety`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultConfig {
    #[serde(default = "d_hold")]
    pub hold_periods: u32,
    #[serde(default = "d_ramp")]
    pub ramp_time: f64,
    #[serde(default = "d_recovery")]
    pub recovery_periods: u32,
    #[serde(default = "d_safe_damping")]
    pub safe_damping: f64,
    #[serde(default = "d_margin")]
    pub position_margin: f64,
    #[serde(default = "d_vfactor")]
    pub velocity_factor: f64,
    #[serde(default = "d_max_force")]
    pub max_force: f64,
    #[serde(default = "d_max_moment")]
    pub max_moment: f64,
    #[serde(default = "d_frozen")]
    pub frozen_periods: u32,
}

fn d_hold() -> u32 {
    FaultPolicy::default().hold_periods
}
fn d_ramp() -> f64 {
    FaultPolicy::default().ramp_time
}
fn d_recovery() -> u32 {
    FaultPolicy::default().recovery_periods
}
fn d_safe_damping() -> f64 {
    FaultPolicy::default().safe_damping
}
fn d_margin() -> f64 {
    FaultPolicy::default().position_margin
}
fn d_vfactor() -> f64 {
    FaultPolicy::default().velocity_factor
}
fn d_max_force() -> f64 {
    FaultPolicy::default().max_force
}
fn d_max_moment() -> f64 {
    FaultPolicy::default().max_moment
}
fn d_frozen() -> u32 {
    FaultPolicy::default().frozen_periods
}

impl Default for FaultConfig {
    fn default() -> Self {
        Self {
            hold_periods: d_hold(),
            ramp_time: d_ramp(),
            recovery_periods: d_recovery(),
            safe_damping: d_safe_damping(),
            position_margin: d_margin(),
            velocity_factor: d_vfactor(),
            max_force: d_max_force(),
            max_moment: d_max_moment(),
            frozen_periods: d_frozen(),
        }
    }
}

impl FaultConfig {
    pub fn to_policy(&self) -> FaultPolicy {
        FaultPolicy {
            hold_periods: self.hold_periods,
            ramp_time: self.ramp_time,
            recovery_periods: self.recovery_periods,
            safe_damping: self.safe_damping,
            position_margin: self.position_margin,
            velocity_factor: self.velocity_factor,
            max_force: self.max_force,
            max_moment: self.max_moment,
            frozen_periods: self.frozen_periods,
        }
    }
}

/// Start pose of the built-in trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum StartSpec {
    /// `start = "measured"`: the object pose the arms' kinematics give at the first control step
    Keyword(String),
    /// `start = { xyz = [..], rpy = [..] }`
    Pose { xyz: [f64; 3], rpy: [f64; 3] },
}

/// One waypoint of the built-in trajectory.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointConfig {
    /// goal position (or offset from the start when `relative`), world, m
    pub xyz: [f64; 3],
    /// goal orientation (or rotation applied to the start, world frame, when `relative`), rpy, rad
    #[serde(default)]
    pub rpy: [f64; 3],
    /// time from the previous waypoint, s
    pub duration: f64,
}

/// Built-in quintic trajectory of the object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryConfig {
    /// use the built-in trajectory by default (an input can override)
    #[serde(default = "yes")]
    pub use_builtin: bool,
    /// time at which the first segment starts, s
    #[serde(default)]
    pub start_time: f64,
    #[serde(default = "default_start")]
    pub start: StartSpec,
    /// waypoints are offsets from the start pose
    #[serde(default)]
    pub relative: bool,
    #[serde(default)]
    pub waypoints: Vec<WaypointConfig>,
}

fn default_start() -> StartSpec {
    StartSpec::Keyword("measured".into())
}

impl Default for TrajectoryConfig {
    fn default() -> Self {
        Self {
            use_builtin: true,
            start_time: 0.0,
            start: default_start(),
            relative: true,
            waypoints: Vec::new(),
        }
    }
}

/// The whole configuration (the FMU's `resources/MultiArmImpedance.toml`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MultiArmConfig {
    /// control period h, s
    pub control_period: f64,
    #[serde(default)]
    pub mode: Mode,
    /// gravity acceleration in the world frame, m/s²
    #[serde(default = "default_gravity")]
    pub gravity: [f64; 3],
    pub arms: Vec<ArmConfig>,
    /// load shares λ_k of the object wrench (default 1/N each)
    pub load_shares: Option<Vec<f64>>,
    pub object: ObjectConfig,
    pub inner_loop: InnerLoopConfig,
    #[serde(default)]
    pub null_space: NullSpaceConfig,
    #[serde(default)]
    pub singularity: SingularityConfig,
    pub object_impedance: ObjectImpedanceConfig,
    pub internal_impedance: InternalImpedanceConfig,
    #[serde(default)]
    pub limits: LimitsConfig,
    #[serde(default)]
    pub sensing: SensingConfig,
    #[serde(default)]
    pub observer: ObserverConfig,
    #[serde(default)]
    pub impedance_limits: ImpedanceLimitsConfig,
    #[serde(default)]
    pub fault: FaultConfig,
    #[serde(default)]
    pub trajectory: TrajectoryConfig,
}

fn default_gravity() -> [f64; 3] {
    [0.0, 0.0, -9.81]
}

/// Largest configuration text accepted, bytes.
pub const MAX_CONFIG_BYTES: usize = 1 << 20;
/// Largest number of arms accepted.
pub const MAX_ARMS: usize = 16;
/// Largest number of trajectory waypoints accepted.
pub const MAX_WAYPOINTS: usize = 1024;

impl MultiArmConfig {
    /// Parses TOML text (size-bounded). The FMU header keys `model` and `identifier` (see
    /// `crate::fmi2::model::HEADER_KEYS`) are ignored, so an FMU's configuration file is also a
    /// controller configuration.
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        if text.len() > MAX_CONFIG_BYTES {
            return Err(ConfigError::Parse(format!(
                "{} bytes, more than the {MAX_CONFIG_BYTES} allowed",
                text.len()
            )));
        }
        let mut table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| ConfigError::Parse(e.to_string()))?;
        for key in crate::fmi2::model::HEADER_KEYS {
            table.remove(key);
        }
        toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| ConfigError::Parse(e.to_string()))
    }

    /// Reads and parses a TOML file (size checked before reading).
    pub fn from_file(path: &Path) -> Result<Self, ConfigError> {
        let meta = std::fs::metadata(path)
            .map_err(|e| ConfigError::Parse(format!("{}: {e}", path.display())))?;
        if meta.len() > MAX_CONFIG_BYTES as u64 {
            return Err(ConfigError::Parse(format!(
                "{}: {} bytes, more than the {MAX_CONFIG_BYTES} allowed",
                path.display(),
                meta.len()
            )));
        }
        let text = std::fs::read_to_string(path)
            .map_err(|e| ConfigError::Parse(format!("{}: {e}", path.display())))?;
        Self::from_toml_str(&text)
    }

    /// Checks everything that does not need the arm models (those checks run in
    /// `MultiArmController::new`).
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_positive("control_period", self.control_period)?;
        check_finite3("gravity", &self.gravity)?;
        let n = self.arms.len();
        if !(2..=MAX_ARMS).contains(&n) {
            return Err(invalid("arms", n, format!("between 2 and {MAX_ARMS} arms")));
        }
        for (k, a) in self.arms.iter().enumerate() {
            check_resource_path(&format!("arms[{k}].urdf"), &a.urdf)?;
            check_finite3(&format!("arms[{k}].base_xyz"), &a.base_xyz)?;
            check_finite3(&format!("arms[{k}].base_rpy"), &a.base_rpy)?;
            check_finite3(&format!("arms[{k}].grasp_rpy"), &a.grasp_rpy)?;
            check_finite3(&format!("arms[{k}].stick"), &a.stick)?;
            if a.sensor.bias.iter().any(|x| !x.is_finite()) {
                return Err(invalid(
                    format!("arms[{k}].sensor.bias"),
                    a.sensor.bias,
                    "finite",
                ));
            }
            if let Some(c) = a.sensor.cutoff_hz {
                if c.is_nan() {
                    return Err(invalid(
                        format!("arms[{k}].sensor.cutoff_hz"),
                        c,
                        "a number (<= 0 or inf = no filter)",
                    ));
                }
            }
        }
        if let Some(s) = &self.load_shares {
            if s.len() != n {
                return Err(invalid(
                    "load_shares",
                    s,
                    format!("{n} entries (one per arm)"),
                ));
            }
            for (k, x) in s.iter().enumerate() {
                check_positive(&format!("load_shares[{k}]"), *x)?;
            }
        }
        check_positive("object.mass", self.object.mass)?;
        check_spd(
            "object.inertia",
            &self.object.inertia.to_matrix("object.inertia")?,
        )?;
        let il = &self.inner_loop;
        for (name, m) in [
            ("inner_loop.kp_pos", &il.kp_pos),
            ("inner_loop.kv_pos", &il.kv_pos),
            ("inner_loop.kp_ori", &il.kp_ori),
            ("inner_loop.kv_ori", &il.kv_ori),
        ] {
            check_spd(name, &m.to_matrix(name)?)?;
        }
        check_nonnegative("null_space.stiffness", self.null_space.stiffness)?;
        check_nonnegative("null_space.damping", self.null_space.damping)?;
        check_positive(
            "singularity.sigma_threshold",
            self.singularity.sigma_threshold,
        )?;
        check_positive("singularity.max_damping", self.singularity.max_damping)?;
        let oi = &self.object_impedance;
        if !(oi.alpha_p.is_finite() && oi.alpha_p > 1.0) {
            return Err(invalid(
                "object_impedance.alpha_p",
                oi.alpha_p,
                "finite and > 1",
            ));
        }
        if !(oi.alpha_eps.is_finite() && oi.alpha_eps > 1.0) {
            return Err(invalid(
                "object_impedance.alpha_eps",
                oi.alpha_eps,
                "finite and > 1",
            ));
        }
        for (name, m) in [
            ("object_impedance.damping_p", &oi.damping_p),
            ("object_impedance.stiffness_p", &oi.stiffness_p),
            ("object_impedance.damping_eps", &oi.damping_eps),
            ("object_impedance.stiffness_eps", &oi.stiffness_eps),
        ] {
            check_spd(name, &m.to_matrix(name)?)?;
        }
        let ii = &self.internal_impedance;
        for (name, m) in [
            ("internal_impedance.mass_p", &ii.mass_p),
            ("internal_impedance.damping_p", &ii.damping_p),
            ("internal_impedance.stiffness_p", &ii.stiffness_p),
            ("internal_impedance.mass_eps", &ii.mass_eps),
            ("internal_impedance.damping_eps", &ii.damping_eps),
            ("internal_impedance.stiffness_eps", &ii.stiffness_eps),
        ] {
            check_spd(name, &m.to_matrix(name)?)?;
        }
        if !(self.limits.torque_rate > 0.0) {
            return Err(invalid(
                "limits.torque_rate",
                self.limits.torque_rate,
                "> 0 (inf = no rate limit)",
            ));
        }
        let k_w = self.sensing.joint_torque_bandwidth;
        if !(k_w > 0.0 && k_w <= MAX_OBSERVER_BANDWIDTH) {
            return Err(invalid(
                "sensing.joint_torque_bandwidth",
                k_w,
                format!("in (0, {MAX_OBSERVER_BANDWIDTH}] rad/s"),
            ));
        }
        if self.sensing.cutoff_hz.is_nan() {
            return Err(invalid(
                "sensing.cutoff_hz",
                self.sensing.cutoff_hz,
                "a number (<= 0 or inf = no filter)",
            ));
        }
        validate_policy(&self.fault.to_policy())?;
        let t = &self.trajectory;
        if !t.start_time.is_finite() {
            return Err(invalid("trajectory.start_time", t.start_time, "finite"));
        }
        match &t.start {
            StartSpec::Keyword(k) if k == "measured" => {}
            StartSpec::Keyword(k) => {
                return Err(invalid(
                    "trajectory.start",
                    k,
                    "\"measured\" or { xyz = [..], rpy = [..] }",
                ));
            }
            StartSpec::Pose { xyz, rpy } => {
                check_finite3("trajectory.start.xyz", xyz)?;
                check_finite3("trajectory.start.rpy", rpy)?;
            }
        }
        if t.waypoints.len() > MAX_WAYPOINTS {
            return Err(invalid(
                "trajectory.waypoints",
                t.waypoints.len(),
                format!("at most {MAX_WAYPOINTS} waypoints"),
            ));
        }
        for (i, w) in t.waypoints.iter().enumerate() {
            check_finite3(&format!("trajectory.waypoints[{i}].xyz"), &w.xyz)?;
            check_finite3(&format!("trajectory.waypoints[{i}].rpy"), &w.rpy)?;
            check_positive(&format!("trajectory.waypoints[{i}].duration"), w.duration)?;
        }
        Ok(())
    }
}

/// A resource path must be relative and stay inside the resources directory.
pub fn check_resource_path(name: &str, path: &str) -> Result<(), ConfigError> {
    let p = Path::new(path);
    let escapes = p.is_absolute()
        || p.components()
            .any(|c| !matches!(c, Component::Normal(_) | Component::CurDir));
    if path.is_empty() || escapes {
        return Err(invalid(
            name,
            path,
            "a relative path inside the resources directory (no `..`, not absolute)",
        ));
    }
    Ok(())
}

/// Checks a fault policy, naming the `fault.*` parameter.
pub fn validate_policy(p: &FaultPolicy) -> Result<(), ConfigError> {
    check_nonnegative("fault.ramp_time", p.ramp_time)?;
    if p.recovery_periods < 1 {
        return Err(invalid(
            "fault.recovery_periods",
            p.recovery_periods,
            ">= 1",
        ));
    }
    check_nonnegative("fault.safe_damping", p.safe_damping)?;
    check_positive("fault.position_margin", p.position_margin)?;
    check_positive("fault.velocity_factor", p.velocity_factor)?;
    check_positive("fault.max_force", p.max_force)?;
    check_positive("fault.max_moment", p.max_moment)?;
    Ok(())
}

/// Run-time parameters of one arm.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmParams {
    /// torque limits, N.m (n), > 0
    pub torque_limits: DVector<f64>,
    /// null-space posture stiffness, N.m/rad (n), ≥ 0
    pub null_stiffness: DVector<f64>,
    /// null-space joint damping, N.m.s/rad (n), ≥ 0
    pub null_damping: DVector<f64>,
    /// null-space rest posture, rad (n)
    pub posture: DVector<f64>,
    /// wrist sensor bias, cutoff, sign
    pub sensor: super::ft_sensor::FtSensorParams,
}

/// The tunable parameters (settable while stepping through `apply_params`). Matrices are in
/// the world frame; stiffnesses are full matrices (use `stiffness_from_principal` for eq. 17).
#[derive(Clone, Debug, PartialEq)]
pub struct MultiArmParams {
    /// inner-loop gains, world frame
    pub gains: InnerLoopGains,
    pub singularity: SingularityParams,
    /// object impedance with the object's mass and inertia
    pub object: ObjectImpedanceParams,
    /// internal impedance, translational part (M_pI, D_pI, K_pI)
    pub internal_p: Impedance3,
    /// internal impedance, rotational part (M_εI, D_εI, K_εI)
    pub internal_eps: Impedance3,
    /// torque-rate limit, N.m/s
    pub torque_rate: f64,
    /// add Jᵀ h in eq. (8)
    pub wrench_compensation: bool,
    /// disturbance-observer bandwidth K_O, rad/s (0 = off: d̂ = 0)
    pub observer_bandwidth: f64,
    /// time constant of the gains' and impedances' filter after a change while stepping, s
    /// (0 = immediate)
    pub parameter_time_constant: f64,
    /// bounds on the object and internal impedances' displacements
    pub impedance_limits: DisplacementLimits,
    pub fault: FaultPolicy,
    pub arms: Vec<ArmParams>,
}

impl MultiArmParams {
    /// Validates every tunable; `dofs[k]` is arm k's joint count.
    pub fn validate(&self, dofs: &[usize]) -> Result<(), ConfigError> {
        let g = &self.gains;
        check_spd("inner_loop.kp_pos", &g.kp_pos)?;
        check_spd("inner_loop.kv_pos", &g.kv_pos)?;
        check_spd("inner_loop.kp_ori", &g.kp_ori)?;
        check_spd("inner_loop.kv_ori", &g.kv_ori)?;
        check_positive(
            "singularity.sigma_threshold",
            self.singularity.sigma_threshold,
        )?;
        check_positive("singularity.max_damping", self.singularity.max_damping)?;
        let o = &self.object;
        check_positive("object.mass", o.mass)?;
        check_spd("object.inertia", &o.inertia)?;
        if !(o.alpha_p.is_finite() && o.alpha_p > 1.0) {
            return Err(invalid(
                "object_impedance.alpha_p",
                o.alpha_p,
                "finite and > 1",
            ));
        }
        if !(o.alpha_eps.is_finite() && o.alpha_eps > 1.0) {
            return Err(invalid(
                "object_impedance.alpha_eps",
                o.alpha_eps,
                "finite and > 1",
            ));
        }
        check_spd("object_impedance.damping_p", &o.damping_p)?;
        check_spd("object_impedance.stiffness_p", &o.stiffness_p)?;
        check_spd("object_impedance.damping_eps", &o.damping_eps)?;
        check_spd("object_impedance.stiffness_eps", &o.stiffness_eps)?;
        check_spd("internal_impedance.mass_p", &self.internal_p.mass)?;
        check_spd("internal_impedance.damping_p", &self.internal_p.damping)?;
        check_spd("internal_impedance.stiffness_p", &self.internal_p.stiffness)?;
        check_spd("internal_impedance.mass_eps", &self.internal_eps.mass)?;
        check_spd("internal_impedance.damping_eps", &self.internal_eps.damping)?;
        check_spd(
            "internal_impedance.stiffness_eps",
            &self.internal_eps.stiffness,
        )?;
        if !(self.observer_bandwidth >= 0.0 && self.observer_bandwidth <= MAX_OBSERVER_BANDWIDTH) {
            return Err(invalid(
                "observer.bandwidth",
                self.observer_bandwidth,
                &format!("in [0, {MAX_OBSERVER_BANDWIDTH}] rad/s"),
            ));
        }
        if !(self.parameter_time_constant >= 0.0 && self.parameter_time_constant <= 60.0) {
            return Err(invalid(
                "limits.parameter_time_constant",
                self.parameter_time_constant,
                "in [0, 60] s",
            ));
        }
        let l = &self.impedance_limits;
        for (name, x) in [
            ("impedance_limits.position", l.position),
            ("impedance_limits.velocity", l.velocity),
            ("impedance_limits.angle", l.angle),
            ("impedance_limits.angular_velocity", l.angular_velocity),
        ] {
            if !(x > 0.0) {
                return Err(invalid(name, x, "> 0 (inf = no bound)"));
            }
        }
        if !(self.torque_rate > 0.0) {
            return Err(invalid(
                "limits.torque_rate",
                self.torque_rate,
                "> 0 (inf = no rate limit)",
            ));
        }
        validate_policy(&self.fault)?;
        if self.arms.len() != dofs.len() {
            return Err(invalid(
                "arms",
                self.arms.len(),
                format!("{} arms", dofs.len()),
            ));
        }
        for (k, (a, &n)) in self.arms.iter().zip(dofs).enumerate() {
            let vecs = [
                ("torque_limits", &a.torque_limits),
                ("null_stiffness", &a.null_stiffness),
                ("null_damping", &a.null_damping),
                ("posture", &a.posture),
            ];
            for (name, v) in vecs {
                if v.len() != n {
                    return Err(invalid(
                        format!("arms[{k}].{name}"),
                        v.len(),
                        format!("{n} entries (one per joint)"),
                    ));
                }
            }
            for i in 0..n {
                let t = a.torque_limits[i];
                if !(t > 0.0) {
                    return Err(invalid(
                        format!("arms[{k}].torque_limits[{i}]"),
                        t,
                        "> 0 (inf = no limit)",
                    ));
                }
                check_nonnegative(
                    &format!("arms[{k}].null_stiffness[{i}]"),
                    a.null_stiffness[i],
                )?;
                check_nonnegative(&format!("arms[{k}].null_damping[{i}]"), a.null_damping[i])?;
                if !a.posture[i].is_finite() {
                    return Err(invalid(
                        format!("arms[{k}].posture[{i}]"),
                        a.posture[i],
                        "finite",
                    ));
                }
            }
            if a.sensor.bias.iter().any(|x| !x.is_finite()) {
                return Err(invalid(
                    format!("arms[{k}].sensor.bias"),
                    a.sensor.bias.as_slice(),
                    "finite",
                ));
            }
            if a.sensor.cutoff_hz.is_nan() {
                return Err(invalid(
                    format!("arms[{k}].sensor.cutoff_hz"),
                    a.sensor.cutoff_hz,
                    "a number (<= 0 or inf = no filter)",
                ));
            }
        }
        Ok(())
    }

    /// Every tunable as a flat list of numbers (for the FMU state), in a fixed order.
    pub fn flatten(&self, out: &mut Vec<f64>) {
        let m = |out: &mut Vec<f64>, x: &Mat3| out.extend(x.iter());
        let g = &self.gains;
        for x in [&g.kp_pos, &g.kv_pos, &g.kp_ori, &g.kv_ori] {
            m(out, x);
        }
        out.push(self.singularity.sigma_threshold);
        out.push(self.singularity.max_damping);
        let o = &self.object;
        out.push(o.mass);
        m(out, &o.inertia);
        out.push(o.alpha_p);
        out.push(o.alpha_eps);
        for x in [
            &o.damping_p,
            &o.stiffness_p,
            &o.damping_eps,
            &o.stiffness_eps,
        ] {
            m(out, x);
        }
        for i in [&self.internal_p, &self.internal_eps] {
            for x in [&i.mass, &i.damping, &i.stiffness] {
                m(out, x);
            }
        }
        out.push(self.torque_rate);
        out.push(if self.wrench_compensation { 1.0 } else { 0.0 });
        out.push(self.observer_bandwidth);
        out.push(self.parameter_time_constant);
        let l = &self.impedance_limits;
        out.extend([l.position, l.velocity, l.angle, l.angular_velocity]);
        let f = &self.fault;
        out.extend([
            f.hold_periods as f64,
            f.ramp_time,
            f.recovery_periods as f64,
            f.safe_damping,
            f.position_margin,
            f.velocity_factor,
            f.max_force,
            f.max_moment,
            f.frozen_periods as f64,
        ]);
        for a in &self.arms {
            for v in [
                &a.torque_limits,
                &a.null_stiffness,
                &a.null_damping,
                &a.posture,
            ] {
                out.extend(v.iter());
            }
            out.extend(a.sensor.bias.iter());
            out.push(a.sensor.cutoff_hz);
            out.push(if a.sensor.negate { 1.0 } else { 0.0 });
        }
    }

    /// Number of values `flatten` writes for these arm sizes.
    pub fn flat_len(dofs: &[usize]) -> usize {
        4 * 9
            + 2
            + 1
            + 9
            + 2
            + 4 * 9
            + 6 * 9
            + 8
            + 9
            + dofs.iter().map(|n| 4 * n + 8).sum::<usize>()
    }

    /// The inverse of `flatten` into `self` (whose arm sizes give the layout); no validation.
    pub fn unflatten(&mut self, x: &[f64]) -> Result<(), String> {
        let dofs: Vec<usize> = self.arms.iter().map(|a| a.torque_limits.len()).collect();
        if x.len() != Self::flat_len(&dofs) {
            return Err(format!(
                "parameter block has {} values, expected {}",
                x.len(),
                Self::flat_len(&dofs)
            ));
        }
        let mut it = x.iter().copied();
        let mut next = || it.next().unwrap_or(f64::NAN);
        let mat = |next: &mut dyn FnMut() -> f64| Mat3::from_iterator((0..9).map(|_| next()));
        let g = &mut self.gains;
        g.kp_pos = mat(&mut next);
        g.kv_pos = mat(&mut next);
        g.kp_ori = mat(&mut next);
        g.kv_ori = mat(&mut next);
        self.singularity.sigma_threshold = next();
        self.singularity.max_damping = next();
        let o = &mut self.object;
        o.mass = next();
        o.inertia = mat(&mut next);
        o.alpha_p = next();
        o.alpha_eps = next();
        o.damping_p = mat(&mut next);
        o.stiffness_p = mat(&mut next);
        o.damping_eps = mat(&mut next);
        o.stiffness_eps = mat(&mut next);
        for i in [&mut self.internal_p, &mut self.internal_eps] {
            i.mass = mat(&mut next);
            i.damping = mat(&mut next);
            i.stiffness = mat(&mut next);
        }
        self.torque_rate = next();
        self.wrench_compensation = next() != 0.0;
        self.observer_bandwidth = next();
        self.parameter_time_constant = next();
        let l = &mut self.impedance_limits;
        l.position = next();
        l.velocity = next();
        l.angle = next();
        l.angular_velocity = next();
        let to_u32 = |x: f64| {
            if x.is_finite() && x >= 0.0 && x <= u32::MAX as f64 {
                Some(x as u32)
            } else {
                None
            }
        };
        let f = &mut self.fault;
        f.hold_periods = to_u32(next()).ok_or("fault.hold_periods out of range")?;
        f.ramp_time = next();
        f.recovery_periods = to_u32(next()).ok_or("fault.recovery_periods out of range")?;
        f.safe_damping = next();
        f.position_margin = next();
        f.velocity_factor = next();
        f.max_force = next();
        f.max_moment = next();
        f.frozen_periods = to_u32(next()).ok_or("fault.frozen_periods out of range")?;
        for a in self.arms.iter_mut() {
            for v in [
                &mut a.torque_limits,
                &mut a.null_stiffness,
                &mut a.null_damping,
                &mut a.posture,
            ] {
                for e in v.iter_mut() {
                    *e = next();
                }
            }
            for e in a.sensor.bias.iter_mut() {
                *e = next();
            }
            a.sensor.cutoff_hz = next();
            a.sensor.negate = next() != 0.0;
        }
        Ok(())
    }
}

/// Start pose of the built-in trajectory, `None` for "measured".
pub fn start_pose(spec: &StartSpec) -> Option<(Vec3, Quaternion)> {
    match spec {
        StartSpec::Pose { xyz, rpy } => Some((
            Vec3::new(xyz[0], xyz[1], xyz[2]),
            Quaternion::from_rpy(*rpy),
        )),
        StartSpec::Keyword(_) => None,
    }
}

/// 6-vector from an array.
pub fn vec6(a: &[f64; 6]) -> Vec6 {
    Vec6::new(a[0], a[1], a[2], a[3], a[4], a[5])
}
