//! `MultiPointConfig`: the TOML description of one multi-point impedance controller, and its
//! validation. Every rejection names the parameter, its value and the bound it violates.

use nalgebra::{DMatrix, SymmetricEigen};
use serde::{Deserialize, Serialize};
use std::path::{Component, Path, PathBuf};
use thiserror::Error;

use crate::control::joint_torque::WrenchSource;
use crate::dynamics::ModelError;

/// Why a configuration, a tunable or a saved state was refused.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum MultiPointError {
    /// A parameter outside its bound; `bound` says what was required.
    #[error("parameter `{parameter}` = {value} rejected: {bound}")]
    Parameter {
        parameter: String,
        value: String,
        bound: String,
    },
    #[error("cannot read `{path}`: {message}")]
    Io { path: String, message: String },
    #[error("configuration is not valid: {0}")]
    Toml(String),
    #[error("robot model rejected: {0}")]
    Model(#[from] ModelError),
    #[error("saved state rejected: {0}")]
    State(String),
}

impl MultiPointError {
    pub(crate) fn param(
        parameter: impl Into<String>,
        value: impl std::fmt::Debug,
        bound: impl Into<String>,
    ) -> Self {
        MultiPointError::Parameter {
            parameter: parameter.into(),
            value: format!("{value:?}"),
            bound: bound.into(),
        }
    }
}

/// Largest configuration file accepted, bytes.
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;
/// Top-level keys of an FMU configuration (`configs/*.toml`) that belong to the FMI layer and
/// are skipped by [`MultiPointConfig::from_toml_str`].
pub const FMU_HEADER_KEYS: [&str; 2] = ["model", "identifier"];
/// Largest number of virtual points accepted.
pub const MAX_VIRTUAL_POINTS: usize = 32;

/// The whole controller description (SI units, world frame unless a name says otherwise).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MultiPointConfig {
    /// robot description, relative to the resources folder (no `..`, not absolute)
    pub urdf: String,
    /// the controlled end-effector point
    pub end_effector: PointConfig,
    /// coordinates in which the end-effector target impedance (eq. 2) is written
    pub task: TaskConfig,
    /// M_e, B_e, K_e of eq. 2 in the task coordinates, (l x l) each
    pub end_effector_impedance: ImpedanceConfig,
    /// points on the links whose impedance is regulated (eq. 14); ignored in conventional mode
    #[serde(default)]
    pub virtual_points: Vec<VirtualPointConfig>,
    /// conventional impedance control (τ_add = 0) or multi-point impedance control
    pub mode: ControlMode,
    /// where q̈ and dẌ_v of eq. 16 come from
    pub acceleration_source: AccelerationSource,
    /// control period Δt, s (> 0)
    pub control_period: f64,
    /// desired trajectories
    #[serde(default)]
    pub trajectory: TrajectoryConfig,
    #[serde(default)]
    pub limits: LimitsConfig,
    #[serde(default)]
    pub fault: FaultConfig,
    #[serde(default)]
    pub numerics: NumericsConfig,
    /// joint-space viscous damping D added through the projector, −(I − JᵀJ̄ᵀ) D q̇, N.m.s/rad (≥ 0);
    /// the paper has none (0): it damps null-space motion that no virtual point covers. Held over
    /// a period it is stable only while D Δt / I < 2 for the lightest joint inertia I
    #[serde(default)]
    pub null_space_damping: f64,
    /// eq. 8's d̂: the joint-space disturbance observer added to the torque
    #[serde(default)]
    pub observer: ObserverConfig,
    /// the end-effector force from joint torques (`end_effector.sensor.source = "joint_torque"`)
    #[serde(default)]
    pub sensing: SensingConfig,
    /// start posture for the plant the controller is meant for, rad (nv); informational
    #[serde(default)]
    pub initial_posture: Option<Vec<f64>>,
}

/// A point fixed on a body: the origin of `frame` moved by `offset` (frame axes), m.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PointConfig {
    pub frame: String,
    #[serde(default)]
    pub offset: [f64; 3],
    /// sign convention of this point's force input (read by the FMU, not the law)
    #[serde(default)]
    pub sensor: ForceInputConfig,
}

/// Sign convention of a force input: by default the external force on the robot (F_ext).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct ForceInputConfig {
    /// the input is the force the robot applies to its environment (−F_ext)
    #[serde(default)]
    pub negate: bool,
    /// where the force comes from: `wrist_ft` (the input) or `joint_torque` (the arm's joint
    /// torque sensors, `control::joint_torque`; the end effector only)
    #[serde(default)]
    pub source: WrenchSource,
}

/// The external-torque observer of the `joint_torque` source (`control::joint_torque`).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SensingConfig {
    /// bandwidth K_W, rad/s (> 0)
    #[serde(default = "default_joint_torque_bandwidth")]
    pub joint_torque_bandwidth: f64,
    /// the first 10/K_W are taken as contact-free: the link-model error then is tared
    #[serde(default = "yes")]
    pub joint_torque_tare: bool,
}

fn default_joint_torque_bandwidth() -> f64 {
    200.0
}

fn yes() -> bool {
    true
}

impl Default for SensingConfig {
    fn default() -> Self {
        Self {
            joint_torque_bandwidth: default_joint_torque_bandwidth(),
            joint_torque_tare: true,
        }
    }
}

/// A world direction: "x", "y", "z" or a vector (normalised on load).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum DirectionSpec {
    Axis(String),
    Vector([f64; 3]),
}

/// Task coordinates of the end effector.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(tag = "coordinates", rename_all = "snake_case", deny_unknown_fields)]
pub enum TaskConfig {
    /// X = S p: the point's world position along orthonormal `directions` (l = their number)
    Cartesian { directions: Vec<DirectionSpec> },
    /// X = (φ, r) of the point's world (x, y) about `centre` (l = 2)
    Polar { centre: [f64; 2] },
    /// X = (p, R) of the end-effector frame (l = 6): dX = [p − p_d; log(R R_dᵀ)],
    /// dẊ = [ṗ − ṗ_d; ω − ω_d]; desired orientations are world rotation vectors
    Pose,
}

/// A matrix in TOML: nested rows, or `{ diag = [...] }`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum MatrixSpec {
    Diagonal { diag: Vec<f64> },
    Rows(Vec<Vec<f64>>),
}

impl MatrixSpec {
    /// The n×n matrix, or an error naming `name` when the size is wrong.
    pub fn to_matrix(&self, n: usize, name: &str) -> Result<DMatrix<f64>, MultiPointError> {
        match self {
            MatrixSpec::Diagonal { diag } => {
                if diag.len() != n {
                    return Err(MultiPointError::param(
                        name,
                        diag,
                        format!("needs {n} diagonal entries"),
                    ));
                }
                Ok(DMatrix::from_diagonal(
                    &nalgebra::DVector::from_column_slice(diag),
                ))
            }
            MatrixSpec::Rows(rows) => {
                if rows.len() != n || rows.iter().any(|r| r.len() != n) {
                    return Err(MultiPointError::param(
                        name,
                        rows,
                        format!("needs {n} rows of {n} entries"),
                    ));
                }
                Ok(DMatrix::from_fn(n, n, |i, j| rows[i][j]))
            }
        }
    }

    pub fn from_matrix(m: &DMatrix<f64>) -> MatrixSpec {
        MatrixSpec::Rows(
            (0..m.nrows())
                .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
                .collect(),
        )
    }
}

/// Inertia, damping and stiffness of one target impedance.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ImpedanceConfig {
    pub inertia: MatrixSpec,
    pub damping: MatrixSpec,
    pub stiffness: MatrixSpec,
}

/// One virtual end point (eq. 10): a point on a link and the world directions that matter.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VirtualPointConfig {
    pub name: String,
    pub frame: String,
    #[serde(default)]
    pub offset: [f64; 3],
    /// orthonormal world directions (rows of the point's task), 1 to 3
    pub directions: Vec<DirectionSpec>,
    /// M_v, B_v, K_v of eq. 14 for this point (rows x rows), PSD; M_v may be singular
    pub impedance: ImpedanceConfig,
    /// sign convention of `vp.<name>.force` (read by the FMU, not the law)
    #[serde(default)]
    pub sensor: ForceInputConfig,
}

/// Conventional impedance control (eqs. 3-5 with τ_add = 0) or multi-point control (eq. 13).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ControlMode {
    Conventional,
    MultiPoint,
}

/// Source of the accelerations q̈ and dẌ_v in eq. 16.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum AccelerationSource {
    /// q̈ from the `ddq` input (a plant's last acceleration)
    Input,
    /// backward-difference of q̇ through a first-order low-pass with cutoff `cutoff_hz`
    Filtered { cutoff_hz: f64 },
    /// the acceleration the closed loop will have, solved from the model in the same step
    /// (eq. 18 imposed through the null-space acceleration; see the module documentation)
    Model,
}

/// The disturbance observer of [`crate::control::observer`]: it estimates the joint torque the
/// model misses (link mass and inertia errors, friction), not the measured contact forces.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct ObserverConfig {
    /// bandwidth K_O, rad/s (≥ 0; 0 = off, d̂ = 0)
    #[serde(default)]
    pub bandwidth: f64,
}

/// Desired trajectories.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryConfig {
    #[serde(default)]
    pub end_effector: EndEffectorTrajectory,
    #[serde(default)]
    pub virtual_points: VirtualTrajectory,
}

/// Desired end-effector trajectory.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EndEffectorTrajectory {
    /// X_d, Ẋ_d, Ẍ_d from the inputs (task coordinates)
    #[default]
    Input,
    /// X_d = X(t₀) captured at the first step, Ẋ_d = Ẍ_d = 0
    Hold,
    /// the paper's Section 5 circle (polar task only): φ_d = φ₀ + 2π(10s³ − 15s⁴ + 6s⁵),
    /// s = clamp((t − start_time)/duration, 0, 1), r_d = radius
    PaperCircle {
        radius: f64,
        duration: f64,
        #[serde(default)]
        start_angle: f64,
        #[serde(default)]
        start_time: f64,
    },
}

/// Desired virtual-point trajectory.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum VirtualTrajectory {
    /// X_v^d(t) = X_v(t₀) captured at the first step (the paper's choice)
    #[default]
    Hold,
    /// X_v^d, Ẋ_v^d, Ẍ_v^d from the inputs
    Input,
}

/// Torque limits and plausibility bounds on the inputs.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LimitsConfig {
    /// |τᵢ| bound, N.m (nv); default the URDF effort limits
    #[serde(default)]
    pub torque: Option<Vec<f64>>,
    /// q outside [lower − margin, upper + margin] of the URDF is a fault, rad
    #[serde(default = "default_joint_margin")]
    pub joint_position_margin: f64,
    /// |q̇ᵢ| above factor × URDF velocity limit is a fault (≥ 1)
    #[serde(default = "default_velocity_factor")]
    pub joint_velocity_factor: f64,
}

fn default_joint_margin() -> f64 {
    0.5
}
fn default_velocity_factor() -> f64 {
    10.0
}

impl Default for LimitsConfig {
    fn default() -> Self {
        Self {
            torque: None,
            joint_position_margin: default_joint_margin(),
            joint_velocity_factor: default_velocity_factor(),
        }
    }
}

/// What the controller does on a non-finite or absurd input (issue 7): hold the last valid
/// torque for `hold_periods`, then ramp over `ramp_periods` to g(q) − D q̇.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FaultConfig {
    #[serde(default = "default_hold")]
    pub hold_periods: u32,
    #[serde(default = "default_ramp")]
    pub ramp_periods: u32,
    /// joint damping D of the safe torque, N.m.s/rad (≥ 0; stable while D Δt / I < 2)
    #[serde(default = "default_fault_damping")]
    pub joint_damping: f64,
}

fn default_hold() -> u32 {
    5
}
fn default_ramp() -> u32 {
    100
}
fn default_fault_damping() -> f64 {
    2.0
}

impl Default for FaultConfig {
    fn default() -> Self {
        Self {
            hold_periods: default_hold(),
            ramp_periods: default_ramp(),
            joint_damping: default_fault_damping(),
        }
    }
}

/// Numerical thresholds (all dimensionless).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct NumericsConfig {
    /// largest ratio of the arm's apparent inertia to the target inertia M_e that Λ may carry
    /// before its eigenvalue is damped (the `near_singular` flag); > 1
    #[serde(default = "default_inertia_ratio")]
    pub max_inertia_ratio: f64,
    /// numerical rank of the row-normalised J_c: singular values ≤ tol × σ_max count as zero
    #[serde(default = "default_rank_tol")]
    pub rank_tolerance: f64,
    /// model acceleration source: null-space directions whose virtual-to-arm inertia ratio is
    /// below this are treated (smoothly) as uncovered and keep the arm's own inertia
    #[serde(default = "default_null_ratio")]
    pub min_null_inertia_ratio: f64,
    /// polar coordinates: radius below which the map is treated as singular, m
    #[serde(default = "default_min_radius")]
    pub min_polar_radius: f64,
    /// smallest singular value of the row-normalised J_c below which the sub-task torque is
    /// faded out (approaching rank loss); in [0, 1), 0 = no fade (the paper's law, e.g. Fig. 3's
    /// near-singular cases realise eq. 14 exactly)
    #[serde(default = "default_jc_sigma")]
    pub jc_sigma_threshold: f64,
    /// joint damping D that takes over what the fade removes, −(1 − w) N D q̇, N.m.s/rad (≥ 0):
    /// without it the released null space swings freely and its velocity terms can exceed the limits
    #[serde(default = "default_fade_damping")]
    pub jc_fade_damping: f64,
}

fn default_inertia_ratio() -> f64 {
    1.0e3
}
fn default_rank_tol() -> f64 {
    1.0e-6
}
fn default_null_ratio() -> f64 {
    1.0e-3
}
fn default_min_radius() -> f64 {
    1.0e-3
}
fn default_jc_sigma() -> f64 {
    0.0
}
fn default_fade_damping() -> f64 {
    2.0
}

impl Default for NumericsConfig {
    fn default() -> Self {
        Self {
            max_inertia_ratio: default_inertia_ratio(),
            rank_tolerance: default_rank_tol(),
            min_null_inertia_ratio: default_null_ratio(),
            min_polar_radius: default_min_radius(),
            jc_sigma_threshold: default_jc_sigma(),
            jc_fade_damping: default_fade_damping(),
        }
    }
}

impl MultiPointConfig {
    /// Parses TOML text.
    pub fn from_toml_str(text: &str) -> Result<Self, MultiPointError> {
        if text.len() as u64 > MAX_CONFIG_BYTES {
            return Err(MultiPointError::Toml(format!(
                "{} bytes, more than the {MAX_CONFIG_BYTES} allowed",
                text.len()
            )));
        }
        let mut table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| MultiPointError::Toml(e.to_string()))?;
        // the FMU header keys of the shipped configurations (read by the FMI layer, not here)
        for key in FMU_HEADER_KEYS {
            table.remove(key);
        }
        toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| MultiPointError::Toml(e.to_string()))
    }

    /// Reads and parses a TOML file (size-checked before it is read).
    pub fn from_file(path: &Path) -> Result<Self, MultiPointError> {
        let io = |e: std::io::Error| MultiPointError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        };
        let meta = std::fs::metadata(path).map_err(io)?;
        if meta.len() > MAX_CONFIG_BYTES {
            return Err(MultiPointError::Toml(format!(
                "{} is {} bytes, more than the {MAX_CONFIG_BYTES} allowed",
                path.display(),
                meta.len()
            )));
        }
        Self::from_toml_str(&std::fs::read_to_string(path).map_err(io)?)
    }

    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// The URDF path inside `resources`, refusing absolute paths and `..`.
    pub fn urdf_path(&self, resources: &Path) -> Result<PathBuf, MultiPointError> {
        let rel = Path::new(&self.urdf);
        let escapes = rel
            .components()
            .any(|c| !matches!(c, Component::Normal(_) | Component::CurDir));
        if self.urdf.is_empty() || escapes {
            return Err(MultiPointError::param(
                "urdf",
                &self.urdf,
                "must be a relative path inside the resources folder (no `..`, not absolute)",
            ));
        }
        Ok(resources.join(rel))
    }

    /// Checks every parameter that does not need the robot model (the rest is checked by
    /// `MultiPointController::new`).
    pub fn validate(&self) -> Result<(), MultiPointError> {
        positive_finite("control_period", self.control_period)?;
        if let AccelerationSource::Filtered { cutoff_hz } = self.acceleration_source {
            positive_finite("acceleration_source.cutoff_hz", cutoff_hz)?;
            let nyquist = 0.5 / self.control_period;
            if cutoff_hz >= nyquist {
                return Err(MultiPointError::param(
                    "acceleration_source.cutoff_hz",
                    cutoff_hz,
                    format!(
                        "must be below the Nyquist frequency 1/(2 control_period) = {nyquist} Hz"
                    ),
                ));
            }
        }
        let l = self.task_dimension()?;
        if let TaskConfig::Polar { centre } = &self.task {
            finite_all("task.centre", centre)?;
        }
        finite_all("end_effector.offset", &self.end_effector.offset)?;
        let imp = &self.end_effector_impedance;
        let me = imp.inertia.to_matrix(l, "end_effector_impedance.inertia")?;
        check_symmetric_definite(
            "end_effector_impedance.inertia",
            &me,
            Definiteness::Positive,
        )?;
        let be = imp.damping.to_matrix(l, "end_effector_impedance.damping")?;
        check_symmetric_definite(
            "end_effector_impedance.damping",
            &be,
            Definiteness::SemiPositive,
        )?;
        let ke = imp
            .stiffness
            .to_matrix(l, "end_effector_impedance.stiffness")?;
        check_symmetric_definite(
            "end_effector_impedance.stiffness",
            &ke,
            Definiteness::SemiPositive,
        )?;
        if self.virtual_points.len() > MAX_VIRTUAL_POINTS {
            return Err(MultiPointError::param(
                "virtual_points",
                self.virtual_points.len(),
                format!("at most {MAX_VIRTUAL_POINTS} points"),
            ));
        }
        for (i, vp) in self.virtual_points.iter().enumerate() {
            let p = format!("virtual_points[{i}] ({})", vp.name);
            finite_all(&format!("{p}.offset"), &vp.offset)?;
            let dirs = directions(&vp.directions, &format!("{p}.directions"))?;
            let n = dirs.len();
            let mv = vp
                .impedance
                .inertia
                .to_matrix(n, &format!("{p}.impedance.inertia"))?;
            check_symmetric_definite(
                &format!("{p}.impedance.inertia"),
                &mv,
                Definiteness::SemiPositive,
            )?;
            let bv = vp
                .impedance
                .damping
                .to_matrix(n, &format!("{p}.impedance.damping"))?;
            check_symmetric_definite(
                &format!("{p}.impedance.damping"),
                &bv,
                Definiteness::SemiPositive,
            )?;
            let kv = vp
                .impedance
                .stiffness
                .to_matrix(n, &format!("{p}.impedance.stiffness"))?;
            check_symmetric_definite(
                &format!("{p}.impedance.stiffness"),
                &kv,
                Definiteness::SemiPositive,
            )?;
        }
        if let EndEffectorTrajectory::PaperCircle {
            radius,
            duration,
            start_angle,
            start_time,
        } = &self.trajectory.end_effector
        {
            if !matches!(self.task, TaskConfig::Polar { .. }) {
                return Err(MultiPointError::param(
                    "trajectory.end_effector.kind",
                    "paper_circle",
                    "needs task.coordinates = \"polar\" (the circle is written in (φ, r))",
                ));
            }
            positive_finite("trajectory.end_effector.radius", *radius)?;
            positive_finite("trajectory.end_effector.duration", *duration)?;
            finite_all("trajectory.end_effector.start_angle", &[*start_angle])?;
            finite_all("trajectory.end_effector.start_time", &[*start_time])?;
        }
        if let Some(t) = &self.limits.torque {
            for (i, &v) in t.iter().enumerate() {
                positive_finite(&format!("limits.torque[{i}]"), v)?;
            }
        }
        non_negative_finite(
            "limits.joint_position_margin",
            self.limits.joint_position_margin,
        )?;
        if self.limits.joint_velocity_factor.is_nan()
            || self.limits.joint_velocity_factor < 1.0
            || self.limits.joint_velocity_factor.is_infinite()
        {
            return Err(MultiPointError::param(
                "limits.joint_velocity_factor",
                self.limits.joint_velocity_factor,
                "must be ≥ 1",
            ));
        }
        non_negative_finite("fault.joint_damping", self.fault.joint_damping)?;
        non_negative_finite("null_space_damping", self.null_space_damping)?;
        let nm = &self.numerics;
        if nm.max_inertia_ratio.is_nan()
            || nm.max_inertia_ratio <= 1.0
            || !nm.max_inertia_ratio.is_finite()
        {
            return Err(MultiPointError::param(
                "numerics.max_inertia_ratio",
                nm.max_inertia_ratio,
                "must be finite and > 1",
            ));
        }
        if nm.rank_tolerance.is_nan() || nm.rank_tolerance <= 0.0 || nm.rank_tolerance >= 1.0 {
            return Err(MultiPointError::param(
                "numerics.rank_tolerance",
                nm.rank_tolerance,
                "must be in (0, 1)",
            ));
        }
        if nm.min_null_inertia_ratio.is_nan()
            || nm.min_null_inertia_ratio <= 0.0
            || nm.min_null_inertia_ratio >= 1.0
        {
            return Err(MultiPointError::param(
                "numerics.min_null_inertia_ratio",
                nm.min_null_inertia_ratio,
                "must be in (0, 1)",
            ));
        }
        positive_finite("numerics.min_polar_radius", nm.min_polar_radius)?;
        if nm.jc_sigma_threshold.is_nan()
            || nm.jc_sigma_threshold < 0.0
            || nm.jc_sigma_threshold >= 1.0
        {
            return Err(MultiPointError::param(
                "numerics.jc_sigma_threshold",
                nm.jc_sigma_threshold,
                "must be in [0, 1) (0 = no fade)",
            ));
        }
        non_negative_finite("observer.bandwidth", self.observer.bandwidth)?;
        non_negative_finite("numerics.jc_fade_damping", nm.jc_fade_damping)?;
        positive_finite(
            "sensing.joint_torque_bandwidth",
            self.sensing.joint_torque_bandwidth,
        )?;
        for (k, vp) in self.virtual_points.iter().enumerate() {
            if vp.sensor.source != WrenchSource::WristFt {
                return Err(MultiPointError::param(
                    format!("virtual_points[{k}].sensor.source"),
                    "joint_torque",
                    "must be wrist_ft: joint torques give one wrench, the end effector's",
                ));
            }
        }
        if let Some(q) = &self.initial_posture {
            finite_all("initial_posture", q)?;
        }
        Ok(())
    }

    /// l: the number of end-effector task coordinates.
    pub fn task_dimension(&self) -> Result<usize, MultiPointError> {
        match &self.task {
            TaskConfig::Cartesian { directions: d } => Ok(directions(d, "task.directions")?.len()),
            TaskConfig::Polar { .. } => Ok(2),
            TaskConfig::Pose => Ok(6),
        }
    }
}

fn positive_finite(name: &str, v: f64) -> Result<(), MultiPointError> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(MultiPointError::param(name, v, "must be finite and > 0"))
    }
}

fn non_negative_finite(name: &str, v: f64) -> Result<(), MultiPointError> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(MultiPointError::param(name, v, "must be finite and ≥ 0"))
    }
}

fn finite_all(name: &str, v: &[f64]) -> Result<(), MultiPointError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(MultiPointError::param(name, v, "must be finite"))
    }
}

/// Unit world directions from their specs; 1 to 3 of them, pairwise orthogonal (|cos| ≤ 1e-9).
pub fn directions(specs: &[DirectionSpec], name: &str) -> Result<Vec<[f64; 3]>, MultiPointError> {
    if specs.is_empty() || specs.len() > 3 {
        return Err(MultiPointError::param(
            name,
            specs,
            "needs 1 to 3 directions",
        ));
    }
    let mut out: Vec<[f64; 3]> = Vec::with_capacity(specs.len());
    for (i, s) in specs.iter().enumerate() {
        let v = match s {
            DirectionSpec::Axis(a) => match a.as_str() {
                "x" => [1.0, 0.0, 0.0],
                "y" => [0.0, 1.0, 0.0],
                "z" => [0.0, 0.0, 1.0],
                _ => {
                    return Err(MultiPointError::param(
                        format!("{name}[{i}]"),
                        a,
                        "must be \"x\", \"y\", \"z\" or a 3-vector",
                    ));
                }
            },
            DirectionSpec::Vector(v) => *v,
        };
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n.is_nan() || n <= 1e-9 || !n.is_finite() {
            return Err(MultiPointError::param(
                format!("{name}[{i}]"),
                v,
                "must be a finite non-zero vector",
            ));
        }
        let u = [v[0] / n, v[1] / n, v[2] / n];
        for (j, w) in out.iter().enumerate() {
            let c = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
            if c.abs() > 1e-9 {
                return Err(MultiPointError::param(
                    format!("{name}[{i}]"),
                    v,
                    format!("must be orthogonal to direction {j} (cosine {c})"),
                ));
            }
        }
        out.push(u);
    }
    Ok(out)
}

/// Required definiteness of a symmetric matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Definiteness {
    Positive,
    SemiPositive,
}

/// Finite, symmetric (|A − Aᵀ| ≤ 1e-9 max|A|) and positive (semi-)definite: the smallest
/// eigenvalue > 1e-12 max|A| (PD) or ≥ −1e-12 max|A| (PSD).
pub fn check_symmetric_definite(
    name: &str,
    a: &DMatrix<f64>,
    want: Definiteness,
) -> Result<(), MultiPointError> {
    let rows = || MatrixSpec::from_matrix(a);
    if a.iter().any(|x| !x.is_finite()) {
        return Err(MultiPointError::param(
            name,
            rows(),
            "entries must be finite",
        ));
    }
    let scale = a.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    let asym = (a - a.transpose())
        .iter()
        .fold(0.0f64, |s, x| s.max(x.abs()));
    if asym > 1e-9 * scale {
        return Err(MultiPointError::param(
            name,
            rows(),
            format!("must be symmetric (largest |A − Aᵀ| entry {asym})"),
        ));
    }
    let min_eig = if a.nrows() == 0 {
        0.0
    } else {
        SymmetricEigen::new(a.clone()).eigenvalues.min()
    };
    match want {
        Definiteness::Positive if min_eig.is_nan() || min_eig <= 1e-12 * scale || scale == 0.0 => {
            Err(MultiPointError::param(
                name,
                rows(),
                format!("must be positive definite (smallest eigenvalue {min_eig} ≤ 0)"),
            ))
        }
        Definiteness::SemiPositive if min_eig < -1e-12 * scale => Err(MultiPointError::param(
            name,
            rows(),
            format!("must be positive semi-definite (smallest eigenvalue {min_eig} < 0)"),
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmu_header_keys_are_skipped_and_other_unknown_keys_rejected() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/configs/MultiPointImpedance.toml"
        ))
        .expect("shipped configuration");
        assert!(text.contains("model = \"MultiPointImpedance\""));
        let cfg = MultiPointConfig::from_toml_str(&text).expect("the FMU configuration parses");
        let with_id = format!("identifier = \"Other\"\n{text}");
        assert_eq!(MultiPointConfig::from_toml_str(&with_id).unwrap(), cfg);
        let misspelt = format!("modle = \"MultiPointImpedance\"\n{text}");
        assert!(
            matches!(MultiPointConfig::from_toml_str(&misspelt), Err(MultiPointError::Toml(m)) if m.contains("modle"))
        );
    }
}
