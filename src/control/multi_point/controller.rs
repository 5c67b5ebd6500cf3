//! The multi-point impedance controller: an immutable resolved configuration, a workspace
//! allocated once, and an allocation-free `step`.

// dense kernels on small matrices read best as index loops
#![allow(clippy::needless_range_loop)]

use std::path::Path;

use nalgebra::{DMatrix, DVector};

use super::actuation::{self, ActuationState};
use super::bounds::InputBounds;
use super::config::{
    AccelerationSource, ControlMode, Definiteness, EndEffectorTrajectory, MultiPointConfig,
    MultiPointError, TaskConfig, VirtualTrajectory, check_symmetric_definite, directions,
};
use super::kernel::{DynamicsKernel, PointKinematics};
use super::linalg::{
    backward_substitute_transposed, damped_reciprocal, damped_reciprocal_over, forward_substitute,
    psd_sqrt, singular_values, singular_values_warm, spd_sqrt_and_inverse, spectral_apply,
    symmetric_eigen, symmetric_eigenvalues,
};
use super::pipeline;
use super::sensing::JointTorqueStage;
use super::small::{SV_CAP, SmallInputs, SmallKernel, singular_values_warm_small};
use super::task::{paper_circle, polar_map, rotation_exp, rotation_log, unwrap_near};
use crate::control::joint_torque::{JointTorqueWrench, WrenchSource};
use crate::dynamics::{Data, JointKind, Model, Vec3, gravity, load_urdf_file};
use crate::linalg::{cholesky_in_place, cholesky_solve_columns_in_place};

/// Theorem 1's classification of J_c = [J_v; J] (active virtual rows only).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum RankClass {
    /// conventional mode, or no virtual row with a non-zero impedance: J_c = J
    NoSubTask = 0,
    /// full row rank, fewer rows than joints: virtual impedance realised exactly
    Redundant = 1,
    /// square and full rank: virtual impedance realised exactly, no free null-space motion
    NonSingular = 2,
    /// full column rank, more rows than joints: virtual impedance not realised exactly
    OverConstrained = 3,
    /// rank-deficient: virtual impedance not realised exactly
    Singular = 4,
}

/// Why the step fell back to the safe torque.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum FaultCode {
    None = 0,
    /// NaN or ±∞ in an input the law reads
    NonFiniteInput = 1,
    /// a joint angle beyond its URDF limit by more than `limits.joint_position_margin`
    JointPositionOutOfRange = 2,
    /// a joint rate above `limits.joint_velocity_factor` × its URDF velocity limit
    JointVelocityOutOfRange = 3,
    /// M(q) not positive definite or a non-finite intermediate result
    NumericalFailure = 4,
    /// an input vector of the wrong length (inputs not made by `Inputs::new` for this controller)
    InputSize = 5,
    /// a finite input beyond its physical bound (`bounds`: wrench, q̈, desired coordinates)
    InputBeyondBound = 6,
}

/// Which input (or stage) a fault points at.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FaultInfo {
    pub code: FaultCode,
    /// input name: "time", "q", "dq", "ddq", "ee_wrench", "virtual_forces", "x_d", ..., or a stage
    pub input: &'static str,
    /// element index inside that input
    pub index: usize,
}

/// Something the host should log once (the step reports it, never repeats it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ControllerEvent {
    RankClassChanged {
        from: RankClass,
        to: RankClass,
    },
    /// smallest eigenvalue μ of M_e^½ J M⁻¹ Jᵀ M_e^½ fell below 1/max_inertia_ratio
    NearSingularEntered {
        measure: f64,
    },
    NearSingularLeft {
        measure: f64,
    },
    FaultRaised(FaultInfo),
    FaultCleared,
    /// the sub-task torque was scaled below 1 (torque limits or the J_c fade), or is whole again
    SubtaskReduced {
        entered: bool,
        scale: f64,
    },
    /// the torque limits bind with the sub-task given up (the end-effector impedance is not met), or no longer
    EffectorUnmet {
        entered: bool,
    },
    /// σ_min of the row-normalised J_c fell below `numerics.jc_sigma_threshold`, or rose above it
    JcRankLoss {
        entered: bool,
        sigma_min: f64,
    },
}

/// Capacity of the per-step event list.
pub const MAX_EVENTS: usize = 8;

/// The events of one step, in a fixed-capacity list (no allocation).
#[derive(Clone, Debug)]
pub struct Events {
    items: [Option<ControllerEvent>; MAX_EVENTS],
    len: usize,
}

impl Default for Events {
    fn default() -> Self {
        Self {
            items: [None; MAX_EVENTS],
            len: 0,
        }
    }
}

impl Events {
    pub fn clear(&mut self) {
        // entries past `len` are never read
        self.len = 0;
    }
    pub(crate) fn push(&mut self, e: ControllerEvent) {
        if self.len < MAX_EVENTS {
            self.items[self.len] = Some(e);
            self.len += 1;
        }
    }
    pub fn len(&self) -> usize {
        self.len
    }
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    pub fn iter(&self) -> impl Iterator<Item = &ControllerEvent> {
        self.items[..self.len].iter().flatten()
    }
}

/// Inputs of one step (sized by `Inputs::new`; fields that the configuration does not use are ignored).
#[derive(Clone, Debug)]
pub struct Inputs {
    /// time, s (built-in trajectory)
    pub time: f64,
    /// joint positions q, rad (m)
    pub q: DVector<f64>,
    /// joint rates q̇, rad/s (m)
    pub dq: DVector<f64>,
    /// joint accelerations q̈, rad/s² (m); read when acceleration_source = input
    pub ddq: DVector<f64>,
    /// external wrench [f; μ] on the end-effector point, world frame, N and N.m (6)
    pub ee_wrench: [f64; 6],
    /// external force on each virtual point, world frame, N (n_points x 3)
    pub virtual_forces: Vec<[f64; 3]>,
    /// measured link-side joint torques τ_J, N.m (m); read (in place of `ee_wrench`) when
    /// end_effector.sensor.source = joint_torque
    pub joint_torque: DVector<f64>,
    /// desired X_d, Ẋ_d, Ẍ_d in task coordinates (l): Cartesian rows, (φ, r) polar, or
    /// [p; rotation vector] with [ṗ; ω], [p̈; ω̇] for the pose task; read when
    /// trajectory.end_effector = input
    pub x_d: DVector<f64>,
    pub dx_d: DVector<f64>,
    pub ddx_d: DVector<f64>,
    /// desired X_v^d, Ẋ_v^d, Ẍ_v^d of all virtual rows, concatenated (n_rows); read when
    /// trajectory.virtual_points = input
    pub xv_d: DVector<f64>,
    pub dxv_d: DVector<f64>,
    pub ddxv_d: DVector<f64>,
}

impl Inputs {
    pub fn new(c: &MultiPointController) -> Inputs {
        let (m, l, nr) = (c.nv(), c.task_dimension(), c.virtual_rows());
        Inputs {
            time: 0.0,
            q: DVector::zeros(m),
            dq: DVector::zeros(m),
            ddq: DVector::zeros(m),
            ee_wrench: [0.0; 6],
            virtual_forces: vec![[0.0; 3]; c.virtual_points().len()],
            joint_torque: DVector::zeros(m),
            x_d: DVector::zeros(l),
            dx_d: DVector::zeros(l),
            ddx_d: DVector::zeros(l),
            xv_d: DVector::zeros(nr),
            dxv_d: DVector::zeros(nr),
            ddxv_d: DVector::zeros(nr),
        }
    }
}

/// Outputs of one step.
#[derive(Clone, Debug)]
pub struct Outputs {
    /// joint torques τ, N.m (m), always finite and within the limits
    pub tau: DVector<f64>,
    /// end-effector task coordinates X (φ unwrapped in polar), (l)
    pub x: DVector<f64>,
    /// deviation dX = X − X_d, (l)
    pub dx: DVector<f64>,
    /// virtual-row coordinates X_v, world, m (n_rows)
    pub x_v: DVector<f64>,
    /// deviations dX_v = X_v − X_v^d, m (n_rows)
    pub dx_v: DVector<f64>,
    pub rank_class: RankClass,
    /// numerical rank and row count of J_c
    pub jc_rank: usize,
    pub jc_rows: usize,
    /// Λ is damped in at least one direction
    pub near_singular: bool,
    /// smallest eigenvalue of M_e^½ J M⁻¹ Jᵀ M_e^½ (target over apparent inertia; 0 at a singularity)
    pub singularity_measure: f64,
    /// some |τᵢ| reached its limit
    pub saturated: bool,
    /// eq. 8's d̂ added to τ, N.m (m)
    pub disturbance: DVector<f64>,
    /// factor s w ∈ [0, 1] on the sub-task torque τ_add (`actuation`)
    pub subtask_scale: f64,
    /// `STATUS_*` bits
    pub status: u32,
    /// active fault (None when the law ran)
    pub fault: FaultCode,
    pub events: Events,
}

impl Outputs {
    pub fn new(c: &MultiPointController) -> Outputs {
        let (m, l, nr) = (c.nv(), c.task_dimension(), c.virtual_rows());
        Outputs {
            tau: DVector::zeros(m),
            x: DVector::zeros(l),
            dx: DVector::zeros(l),
            x_v: DVector::zeros(nr),
            dx_v: DVector::zeros(nr),
            rank_class: RankClass::NoSubTask,
            jc_rank: 0,
            jc_rows: 0,
            near_singular: false,
            singularity_measure: 0.0,
            saturated: false,
            disturbance: DVector::zeros(m),
            subtask_scale: 1.0,
            status: 0,
            fault: FaultCode::None,
            events: Events::default(),
        }
    }
}

/// A point fixed on a body: `frame`'s origin moved by `offset` (frame axes).
#[derive(Clone, Debug)]
pub(crate) struct PointRef {
    pub frame: usize,
    pub body: Option<usize>,
    /// offset in the frame's axes, m (3)
    pub offset: Vec3,
    /// the point in its body's coordinates, placement ∘ offset, m (3)
    pub body_offset: Vec3,
}

/// End-effector task coordinates, resolved.
#[derive(Clone, Debug)]
pub(crate) enum Task {
    /// unit world directions, (l x 3)
    Cartesian { dirs: Vec<Vec3> },
    /// centre in the world x-y plane, m (2)
    Polar { centre: [f64; 2] },
    /// position and orientation of the end-effector frame
    Pose,
}

/// One impedance triple (square, same size).
#[derive(Clone, Debug, PartialEq)]
pub struct Impedance {
    pub inertia: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
}

/// A virtual end point, resolved.
#[derive(Clone, Debug)]
pub struct VirtualPoint {
    pub name: String,
    pub(crate) point: PointRef,
    /// unit world directions of its rows, (rows x 3)
    pub(crate) dirs: Vec<Vec3>,
    /// first row in the concatenated X_v
    pub row: usize,
    pub rows: usize,
}

/// Every intermediate of the law from the last step (read-only diagnostics for tests and logs).
#[derive(Clone, Debug)]
pub struct Terms {
    /// joint-space inertia M(q), (m x m)
    pub mass_matrix: DMatrix<f64>,
    /// end-effector task Jacobian J (task coordinates), (l x m)
    pub jacobian: DMatrix<f64>,
    /// J̇ q̇ in task coordinates, (l)
    pub jdot_qdot: DVector<f64>,
    /// task velocity Ẋ, (l)
    pub x_dot: DVector<f64>,
    /// measured external force in task coordinates F_e, (l)
    pub f_task: DVector<f64>,
    /// desired X_d, Ẋ_d, Ẍ_d, (l)
    pub x_d: DVector<f64>,
    pub dx_d: DVector<f64>,
    pub ddx_d: DVector<f64>,
    /// Λ = (J M⁻¹ Jᵀ)⁻¹, damped near singularities, (l x l)
    pub lambda: DMatrix<f64>,
    /// J̄ = M⁻¹ Jᵀ Λ, (m x l)
    pub jbar: DMatrix<f64>,
    /// N = I − Jᵀ J̄ᵀ, (m x m)
    pub projector: DMatrix<f64>,
    /// concatenated virtual Jacobian J_v, (n_rows x m)
    pub jv: DMatrix<f64>,
    /// J̇_v q̇, (n_rows)
    pub jv_dot_qdot: DVector<f64>,
    /// Ẋ_v, (n_rows)
    pub xv_dot: DVector<f64>,
    /// virtual-row external forces F_v (projections on the rows), (n_rows)
    pub f_v: DVector<f64>,
    /// desired X_v^d, Ẋ_v^d, Ẍ_v^d, (n_rows)
    pub xv_d: DVector<f64>,
    pub dxv_d: DVector<f64>,
    pub ddxv_d: DVector<f64>,
    /// the q̈ used in eq. 16 (input, filtered or model), (m)
    pub acc_used: DVector<f64>,
    /// τ_effector (eq. 4), τ_comp (eq. 5), τ_add (eq. 16), cancellation −(J̄J)ᵀ J_vᵀ F_v (eq. 13), (m)
    pub tau_effector: DVector<f64>,
    pub tau_comp: DVector<f64>,
    pub tau_add: DVector<f64>,
    pub tau_cancel: DVector<f64>,
    /// the vector eq. 16 projects, y = −J_vᵀ(M_v dẌ_v + B_v dẊ_v + K_v dX_v) + M q̈ − D q̇ (τ_add = N y), (m)
    pub subtask_torque: DVector<f64>,
    /// τ before the torque limits: τ_effector + τ_comp + τ_cancel + d̂ + w τ_add, (m)
    pub tau_unclamped: DVector<f64>,
    /// the sub-task torque sent, s w τ_add, (m)
    pub subtask_sent: DVector<f64>,
    /// joint torque of the measured external forces on the robot, J_eᵀ F_e + Σ J_ptᵀ F_pt, (m)
    pub tau_external: DVector<f64>,
    /// the observer's sample of this period, τ_sent − τ_comp + τ_external, (m)
    pub observed_balance: DVector<f64>,
    /// singular values of the row-normalised J_c, decreasing, (min(rows, m))
    pub jc_singular_values: DVector<f64>,
    /// eigenvalues of the projected virtual inertia H (model source), decreasing, (m); with the
    /// reference kernels in Jacobi's order
    pub null_inertia_ratios: DVector<f64>,
}

/// Scratch buffers, sized once.
#[derive(Clone, Debug)]
struct Scratch {
    j6: DMatrix<f64>,
    minv_jt: DMatrix<f64>,
    a_ll: DMatrix<f64>,
    v_ll: DMatrix<f64>,
    e_l: DVector<f64>,
    f_l: DVector<f64>,
    d_ll: DMatrix<f64>,
    t1_l: DVector<f64>,
    t2_l: DVector<f64>,
    a_task: DVector<f64>,
    w_l: DVector<f64>,
    g_ext: DVector<f64>,
    g_sel: DVector<f64>,
    z_m: DVector<f64>,
    r_v: DVector<f64>,
    r0: DVector<f64>,
    dxv_dot: DVector<f64>,
    // model acceleration source
    jt_tilde: DMatrix<f64>,
    p_tilde: DMatrix<f64>,
    g_mat: DMatrix<f64>,
    h_mm: DMatrix<f64>,
    q_mm: DMatrix<f64>,
    v_mm: DMatrix<f64>,
    e_m: DVector<f64>,
    f_m: DVector<f64>,
    b_m: DVector<f64>,
    w_m: DVector<f64>,
    /// null-space damping restricted to the uncovered directions (model source), (m)
    damp_m: DVector<f64>,
    /// low-rank H = C Cᵀ: K = P̃ G and C = K M_v^½, (m x n_rows); Cᵀ C = U diag(ν) Uᵀ, (n_rows x n_rows)
    k_mr: DMatrix<f64>,
    c_mr: DMatrix<f64>,
    s_rr: DMatrix<f64>,
    u_rr: DMatrix<f64>,
    nu_r: DVector<f64>,
    y_r: DVector<f64>,
    z_r: DVector<f64>,
    /// copy of Ā for its eigenvalues and the QL sub-diagonal, (l x l), (l)
    a2_ll: DMatrix<f64>,
    off_l: DVector<f64>,
    // rank
    jc: DMatrix<f64>,
    jc_work: DMatrix<f64>,
    sv: DVector<f64>,
    safe_q: DVector<f64>,
}

/// Everything that carries over from one step to the next (saved by `save_state`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RunState {
    pub initialized: bool,
    pub steps: u64,
    /// end-effector hold target X(t₀), (l)
    pub ee_hold: DVector<f64>,
    /// virtual hold target X_v(t₀), (n_rows)
    pub xv_hold: DVector<f64>,
    /// last unwrapped φ (polar task)
    pub phi_prev: f64,
    pub phi_valid: bool,
    /// acceleration filter: last q̇ and the filtered q̈, (m)
    pub dq_prev: DVector<f64>,
    pub acc_filt: DVector<f64>,
    pub filter_valid: bool,
    /// last torque of a valid step and the state it came from, (m)
    pub last_tau: DVector<f64>,
    pub last_q: DVector<f64>,
    pub have_last: bool,
    pub fault: FaultCode,
    pub fault_input: &'static str,
    pub fault_index: usize,
    pub fault_periods: u32,
    pub rank_class: RankClass,
    pub near_singular: bool,
    /// right rotation of the last singular-value sweeps of J_c (warm start), (big x big), and the
    /// row count of J_c it belongs to
    pub jc_rotation: DMatrix<f64>,
    pub jc_rotation_rows: usize,
    /// d̂, τ̂_ext and the latched torque-allocation conditions
    pub actuation: ActuationState,
}

/// The multi-point impedance controller of Tsuji, Jazidie, Kaneko & Nagamachi.
#[derive(Clone, Debug)]
pub struct MultiPointController {
    config: MultiPointConfig,
    model: Model,
    data: Data,
    /// the fixed-size all-terms pass (3, 6 or 7 joints; off with the reference kernels)
    kernel: DynamicsKernel,
    /// the fixed-size law (model source, the (m, l, n_rows) it is built for; off with the
    /// reference kernels)
    small: SmallKernel,
    ee: PointRef,
    task: Task,
    l: usize,
    points: Vec<VirtualPoint>,
    n_rows: usize,
    /// end-effector impedance and M_e^½, M_e⁻¹
    pub(crate) ee_imp: Impedance,
    me_sqrt: DMatrix<f64>,
    me_inv: DMatrix<f64>,
    /// per-point impedances (rows x rows)
    pub(crate) vp_imp: Vec<Impedance>,
    /// per-point M_v^½ (rows x rows)
    mv_sqrt: Vec<DMatrix<f64>>,
    /// run the general decompositions every step (m x m Jacobi of H, Jacobi of Ā) instead of the
    /// fast paths; for tests that compare the two
    reference_kernels: bool,
    /// virtual row has a non-zero impedance row (takes part in J_c), (n_rows)
    active_rows: Vec<bool>,
    /// every joint revolute, parent of joint i is joint i − 1 (the pipeline's point Jacobians)
    revolute_chain: bool,
    torque_limit: DVector<f64>,
    /// F_e from the joint torques (end_effector.sensor.source = joint_torque)
    joint_torque_stage: Option<Box<JointTorqueStage>>,
    q_lower: DVector<f64>,
    q_upper: DVector<f64>,
    v_limit: DVector<f64>,
    /// physical bounds of the other finite inputs
    bounds: InputBounds,
    terms: Terms,
    s: Scratch,
    pub(crate) st: RunState,
}

impl MultiPointController {
    /// Loads the URDF from `resources_dir`, resolves frames and validates every parameter.
    pub fn new(config: &MultiPointConfig, resources_dir: &Path) -> Result<Self, MultiPointError> {
        config.validate()?;
        let model = load_urdf_file(&config.urdf_path(resources_dir)?)?;
        Self::with_model(config, model)
    }

    /// As `new`, with a model already loaded (the URDF path is then not read).
    pub fn with_model(config: &MultiPointConfig, model: Model) -> Result<Self, MultiPointError> {
        config.validate()?;
        let m = model.nv;
        let resolve =
            |pc_frame: &str, offset: [f64; 3], name: &str| -> Result<PointRef, MultiPointError> {
                let frame = model.frame_id(pc_frame).map_err(|_| {
                    MultiPointError::param(
                        name,
                        pc_frame,
                        format!("must name a frame of robot '{}'", model.name),
                    )
                })?;
                let offset = Vec3::new(offset[0], offset[1], offset[2]);
                let pl = model.frames[frame].placement;
                let body_offset = pl.pos + pl.rot * offset;
                Ok(PointRef {
                    frame,
                    body: model.frames[frame].body,
                    offset,
                    body_offset,
                })
            };
        let ee = resolve(
            &config.end_effector.frame,
            config.end_effector.offset,
            "end_effector.frame",
        )?;
        if ee.body.is_none() {
            return Err(MultiPointError::param(
                "end_effector.frame",
                &config.end_effector.frame,
                "must be on a moving link",
            ));
        }
        let task = match &config.task {
            TaskConfig::Cartesian { directions: d } => Task::Cartesian {
                dirs: directions(d, "task.directions")?
                    .iter()
                    .map(|v| Vec3::new(v[0], v[1], v[2]))
                    .collect(),
            },
            TaskConfig::Polar { centre } => Task::Polar { centre: *centre },
            TaskConfig::Pose => Task::Pose,
        };
        let l = config.task_dimension()?;
        if l > m {
            return Err(MultiPointError::param(
                "task",
                l,
                format!("task dimension must not exceed the {m} joints"),
            ));
        }
        let ee_imp = impedance_of(&config.end_effector_impedance, l)?;
        let (me_sqrt, me_inv) = spd_sqrt_and_inverse(&ee_imp.inertia);
        let mut points = Vec::new();
        let mut vp_imp = Vec::new();
        let mut row = 0;
        for (i, vp) in config.virtual_points.iter().enumerate() {
            let point = resolve(
                &vp.frame,
                vp.offset,
                &format!("virtual_points[{i}] ({}).frame", vp.name),
            )?;
            let dirs: Vec<Vec3> = directions(&vp.directions, "")?
                .iter()
                .map(|v| Vec3::new(v[0], v[1], v[2]))
                .collect();
            let rows = dirs.len();
            vp_imp.push(impedance_of(&vp.impedance, rows)?);
            points.push(VirtualPoint {
                name: vp.name.clone(),
                point,
                dirs,
                row,
                rows,
            });
            row += rows;
        }
        let n_rows = row;
        if let Some(t) = &config.limits.torque {
            if t.len() != m {
                return Err(MultiPointError::param(
                    "limits.torque",
                    t,
                    format!("needs {m} entries (one per joint)"),
                ));
            }
        }
        let torque_limit = match &config.limits.torque {
            Some(t) => DVector::from_column_slice(t),
            None => model.effort_limits(),
        };
        for (i, &t) in torque_limit.iter().enumerate() {
            if !(t > 0.0 && t.is_finite()) {
                return Err(MultiPointError::param(
                    format!(
                        "limits.torque[{i}] (URDF effort of {})",
                        model.joints[i].name
                    ),
                    t,
                    "must be finite and > 0; set limits.torque",
                ));
            }
        }
        if let Some(q0) = &config.initial_posture {
            if q0.len() != m {
                return Err(MultiPointError::param(
                    "initial_posture",
                    q0,
                    format!("needs {m} entries"),
                ));
            }
        }
        let margin = config.limits.joint_position_margin;
        let q_lower =
            DVector::from_iterator(m, model.joints.iter().map(|j| j.limits.lower - margin));
        let q_upper =
            DVector::from_iterator(m, model.joints.iter().map(|j| j.limits.upper + margin));
        let v_limit = DVector::from_iterator(
            m,
            model
                .joints
                .iter()
                .map(|j| j.limits.velocity * config.limits.joint_velocity_factor),
        );
        let nc = l + n_rows;
        let big = nc.max(m);
        let terms = Terms {
            mass_matrix: DMatrix::zeros(m, m),
            jacobian: DMatrix::zeros(l, m),
            jdot_qdot: DVector::zeros(l),
            x_dot: DVector::zeros(l),
            f_task: DVector::zeros(l),
            x_d: DVector::zeros(l),
            dx_d: DVector::zeros(l),
            ddx_d: DVector::zeros(l),
            lambda: DMatrix::zeros(l, l),
            jbar: DMatrix::zeros(m, l),
            projector: DMatrix::identity(m, m),
            jv: DMatrix::zeros(n_rows, m),
            jv_dot_qdot: DVector::zeros(n_rows),
            xv_dot: DVector::zeros(n_rows),
            f_v: DVector::zeros(n_rows),
            xv_d: DVector::zeros(n_rows),
            dxv_d: DVector::zeros(n_rows),
            ddxv_d: DVector::zeros(n_rows),
            acc_used: DVector::zeros(m),
            tau_effector: DVector::zeros(m),
            tau_comp: DVector::zeros(m),
            tau_add: DVector::zeros(m),
            tau_cancel: DVector::zeros(m),
            subtask_torque: DVector::zeros(m),
            tau_unclamped: DVector::zeros(m),
            subtask_sent: DVector::zeros(m),
            tau_external: DVector::zeros(m),
            observed_balance: DVector::zeros(m),
            jc_singular_values: DVector::zeros(big),
            null_inertia_ratios: DVector::zeros(m),
        };
        let s = Scratch {
            j6: DMatrix::zeros(6, m),
            minv_jt: DMatrix::zeros(m, l),
            a_ll: DMatrix::zeros(l, l),
            v_ll: DMatrix::zeros(l, l),
            e_l: DVector::zeros(l),
            f_l: DVector::zeros(l),
            d_ll: DMatrix::zeros(l, l),
            t1_l: DVector::zeros(l),
            t2_l: DVector::zeros(l),
            a_task: DVector::zeros(l),
            w_l: DVector::zeros(l),
            g_ext: DVector::zeros(m),
            g_sel: DVector::zeros(m),
            z_m: DVector::zeros(m),
            r_v: DVector::zeros(n_rows),
            r0: DVector::zeros(n_rows),
            dxv_dot: DVector::zeros(n_rows),
            jt_tilde: DMatrix::zeros(m, l),
            p_tilde: DMatrix::zeros(m, m),
            g_mat: DMatrix::zeros(m, n_rows.max(1)),
            h_mm: DMatrix::zeros(m, m),
            q_mm: DMatrix::zeros(m, m),
            v_mm: DMatrix::zeros(m, m),
            e_m: DVector::zeros(m),
            f_m: DVector::zeros(m),
            b_m: DVector::zeros(m),
            w_m: DVector::zeros(m),
            damp_m: DVector::zeros(m),
            k_mr: DMatrix::zeros(m, n_rows.max(1)),
            c_mr: DMatrix::zeros(m, n_rows.max(1)),
            s_rr: DMatrix::zeros(n_rows.max(1), n_rows.max(1)),
            u_rr: DMatrix::zeros(n_rows.max(1), n_rows.max(1)),
            nu_r: DVector::zeros(n_rows.max(1)),
            y_r: DVector::zeros(n_rows.max(1)),
            z_r: DVector::zeros(n_rows.max(1)),
            a2_ll: DMatrix::zeros(l, l),
            off_l: DVector::zeros(l),
            jc: DMatrix::zeros(nc, m),
            jc_work: DMatrix::zeros(big, big),
            sv: DVector::zeros(big),
            safe_q: DVector::zeros(m),
        };
        let st = RunState {
            initialized: false,
            steps: 0,
            ee_hold: DVector::zeros(l),
            xv_hold: DVector::zeros(n_rows),
            phi_prev: 0.0,
            phi_valid: false,
            dq_prev: DVector::zeros(m),
            acc_filt: DVector::zeros(m),
            filter_valid: false,
            last_tau: DVector::zeros(m),
            last_q: DVector::zeros(m),
            have_last: false,
            fault: FaultCode::None,
            fault_input: "",
            fault_index: 0,
            fault_periods: 0,
            rank_class: RankClass::NoSubTask,
            near_singular: false,
            jc_rotation: DMatrix::identity(big, big),
            jc_rotation_rows: 0,
            actuation: ActuationState::new(
                m,
                config.observer.bandwidth,
                JointTorqueWrench::new(
                    m,
                    config.sensing.joint_torque_bandwidth,
                    config.sensing.joint_torque_tare,
                    config.control_period,
                ),
            ),
        };
        let model_revolute_chain = model
            .joints
            .iter()
            .enumerate()
            .all(|(i, j)| j.kind == JointKind::Revolute && j.parent == i.checked_sub(1));
        let bounds = InputBounds::new(&model, &task, l, config);
        let mut c = MultiPointController {
            config: config.clone(),
            data: Data::new(&model),
            kernel: DynamicsKernel::new(&model),
            small: SmallKernel::None,
            model,
            ee,
            task,
            l,
            points,
            n_rows,
            ee_imp,
            me_sqrt,
            me_inv,
            mv_sqrt: vp_imp.iter().map(|imp| psd_sqrt(&imp.inertia)).collect(),
            vp_imp,
            reference_kernels: false,
            active_rows: vec![false; n_rows],
            revolute_chain: model_revolute_chain,
            torque_limit,
            joint_torque_stage: None,
            q_lower,
            q_upper,
            v_limit,
            bounds,
            terms,
            s,
            st,
        };
        c.update_active_rows();
        c.rebuild_small_kernel();
        if config.end_effector.sensor.source == WrenchSource::JointTorque {
            let stage = JointTorqueStage::new(&c.model, Inputs::new(&c), &c.torque_limit);
            c.bounds.joint_torque = Some(c.torque_limit.iter().map(|t| 10.0 * t).collect());
            c.joint_torque_stage = Some(Box::new(stage));
        }
        Ok(c)
    }

    pub fn config(&self) -> &MultiPointConfig {
        &self.config
    }
    pub fn model(&self) -> &Model {
        &self.model
    }
    /// m, the number of joints
    pub fn nv(&self) -> usize {
        self.model.nv
    }
    /// l, the number of end-effector task coordinates
    pub fn task_dimension(&self) -> usize {
        self.l
    }
    /// total number of virtual rows Σ rowsᵢ
    pub fn virtual_rows(&self) -> usize {
        self.n_rows
    }
    pub fn virtual_points(&self) -> &[VirtualPoint] {
        &self.points
    }
    /// intermediates of the last step
    pub fn terms(&self) -> &Terms {
        &self.terms
    }
    /// torque bounds in force, N.m (m)
    pub fn torque_limits(&self) -> &DVector<f64> {
        &self.torque_limit
    }
    pub fn end_effector_impedance(&self) -> &Impedance {
        &self.ee_imp
    }
    pub fn virtual_impedance(&self, point: usize) -> Option<&Impedance> {
        self.vp_imp.get(point)
    }
    /// steps taken since construction (or since the loaded state)
    pub fn steps(&self) -> u64 {
        self.st.steps
    }
    pub fn rank_class(&self) -> RankClass {
        self.st.rank_class
    }

    /// Switches to the general decompositions the fast paths replace (Jacobi of Ā and of the
    /// m x m H every step); the results agree to round-off. For tests that compare the two.
    #[doc(hidden)]
    pub fn use_reference_kernels(&mut self, on: bool) {
        self.reference_kernels = on;
    }

    /// True when the step runs the fixed-size law (multi-point mode, model source, sizes it is
    /// built for, reference kernels off). For tests that check which path they compare.
    #[doc(hidden)]
    pub fn uses_fixed_size_law(&self) -> bool {
        self.config.mode == ControlMode::MultiPoint
            && self.n_rows > 0
            && !self.reference_kernels
            && self.config.acceleration_source == AccelerationSource::Model
            && self.small.is_some()
    }

    /// Replaces M_e, B_e, K_e after the same checks as at setup; on rejection the old values stay.
    pub fn set_end_effector_impedance(&mut self, imp: &Impedance) -> Result<(), MultiPointError> {
        check_impedance(
            imp,
            self.l,
            "end_effector_impedance",
            Definiteness::Positive,
        )?;
        let (sq, inv) = spd_sqrt_and_inverse(&imp.inertia);
        self.ee_imp = imp.clone();
        self.me_sqrt = sq;
        self.me_inv = inv;
        self.small
            .set_end_effector(&self.ee_imp, &self.me_sqrt, &self.me_inv);
        Ok(())
    }

    /// Replaces M_v, B_v, K_v of one virtual point after validation; on rejection the old values stay.
    pub fn set_virtual_impedance(
        &mut self,
        point: usize,
        imp: &Impedance,
    ) -> Result<(), MultiPointError> {
        let Some(vp) = self.points.get(point) else {
            return Err(MultiPointError::param(
                "virtual point index",
                point,
                format!("must be below {}", self.points.len()),
            ));
        };
        check_impedance(
            imp,
            vp.rows,
            &format!("virtual_points[{point}] ({}).impedance", vp.name),
            Definiteness::SemiPositive,
        )?;
        self.vp_imp[point] = imp.clone();
        self.mv_sqrt[point] = psd_sqrt(&imp.inertia);
        self.update_active_rows();
        let n_active = self.active_rows.iter().filter(|&&a| a).count();
        if self.small.sizes().map(|s| s.2) == Some(n_active) {
            self.small
                .set_virtual(&self.points, &self.vp_imp, &self.mv_sqrt, &self.active_rows);
        } else {
            self.rebuild_small_kernel();
        }
        Ok(())
    }

    /// The fixed-size law for (m, l, active virtual rows), if it is instantiated for them.
    fn rebuild_small_kernel(&mut self) {
        let n_active = self.active_rows.iter().filter(|&&a| a).count();
        self.small = SmallKernel::new(
            (self.model.nv, self.l, n_active),
            &self.ee_imp,
            &self.me_sqrt,
            &self.me_inv,
            &self.points,
            &self.vp_imp,
            &self.mv_sqrt,
            &self.active_rows,
        );
    }

    /// A virtual row takes part in J_c when its row of M_v, B_v or K_v is not all zero.
    fn update_active_rows(&mut self) {
        for (vp, imp) in self.points.iter().zip(&self.vp_imp) {
            for r in 0..vp.rows {
                let nz = (0..vp.rows).any(|c| {
                    imp.inertia[(r, c)] != 0.0
                        || imp.damping[(r, c)] != 0.0
                        || imp.stiffness[(r, c)] != 0.0
                });
                self.active_rows[vp.row + r] = nz;
            }
        }
    }

    /// One control period: τ from eqs. 3-5 (conventional) or eqs. 4, 5, 13, 16 (multi-point),
    /// guarded by the fault policy. Allocation-free.
    pub fn step(&mut self, inp: &Inputs, out: &mut Outputs) {
        out.events.clear();
        let result = match self.check_inputs(inp) {
            Some(f) => Err(f),
            None => match self.joint_torque_stage.take() {
                Some(mut stage) => {
                    let (period, jt) = (
                        self.config.control_period,
                        &mut self.st.actuation.joint_torque,
                    );
                    let r = stage
                        .sense(&self.model, &self.ee, period, inp, jt)
                        .and_then(|()| self.control_law(&stage.inputs, out));
                    self.joint_torque_stage = Some(stage);
                    r
                }
                None => self.control_law(inp, out),
            },
        };
        match result {
            Ok(()) => {
                if self.st.fault != FaultCode::None {
                    self.st.fault = FaultCode::None;
                    self.st.fault_periods = 0;
                    self.st.filter_valid = false;
                    out.events.push(ControllerEvent::FaultCleared);
                }
                out.fault = FaultCode::None;
                let limits = actuation::Limits {
                    torque: self.torque_limit.as_slice(),
                    period: self.config.control_period,
                    sigma0: self.config.numerics.jc_sigma_threshold,
                    subtask: out.rank_class != RankClass::NoSubTask,
                    fade_damping: self.config.numerics.jc_fade_damping,
                    joint_torque: self
                        .joint_torque_stage
                        .as_ref()
                        .map(|_| inp.joint_torque.as_slice()),
                };
                actuation::send(
                    &mut self.terms,
                    &mut self.st,
                    out,
                    inp.q.as_slice(),
                    inp.dq.as_slice(),
                    &limits,
                );
                self.st
                    .last_tau
                    .as_mut_slice()
                    .copy_from_slice(out.tau.as_slice());
                self.st
                    .last_q
                    .as_mut_slice()
                    .copy_from_slice(inp.q.as_slice());
                self.st.have_last = true;
                self.st.initialized = true;
            }
            Err(f) => self.fault_step(inp, out, f),
        }
        self.st.steps += 1;
    }

    /// First offending input, if any: non-finite values, q beyond limits + margin, q̇ beyond
    /// factor × velocity limit.
    fn check_inputs(&self, inp: &Inputs) -> Option<FaultInfo> {
        let (m, l, nr) = (self.model.nv, self.l, self.n_rows);
        let sized = inp.q.len() == m
            && inp.dq.len() == m
            && inp.ddq.len() == m
            && inp.virtual_forces.len() == self.points.len()
            && inp.joint_torque.len() == m
            && inp.x_d.len() == l
            && inp.dx_d.len() == l
            && inp.ddx_d.len() == l
            && inp.xv_d.len() == nr
            && inp.dxv_d.len() == nr
            && inp.ddxv_d.len() == nr;
        if !sized {
            return Some(self.input_size_fault(inp));
        }
        // one branch-free pass over the inputs read: only when something is NaN or ±∞ is the first
        // offending element searched for
        if !self.read_inputs_finite(inp) {
            if let Some(f) = self.first_non_finite(inp) {
                return Some(f);
            }
        }
        // slice iterators (nalgebra's own iterators handle strides and are slower)
        let limits = self
            .q_lower
            .as_slice()
            .iter()
            .zip(self.q_upper.as_slice())
            .zip(self.v_limit.as_slice());
        let states = inp.q.as_slice().iter().zip(inp.dq.as_slice());
        for (i, ((q, dq), ((lo, hi), vmax))) in states.zip(limits).enumerate() {
            if q < lo || q > hi {
                return Some(FaultInfo {
                    code: FaultCode::JointPositionOutOfRange,
                    input: "q",
                    index: i,
                });
            }
            if dq.abs() > *vmax {
                return Some(FaultInfo {
                    code: FaultCode::JointVelocityOutOfRange,
                    input: "dq",
                    index: i,
                });
            }
        }
        self.bounds.first_beyond(inp, &self.config)
    }

    /// The first input of the wrong length (`check_inputs` found one).
    #[cold]
    #[inline(never)]
    fn input_size_fault(&self, inp: &Inputs) -> FaultInfo {
        let (m, l, nr) = (self.model.nv, self.l, self.n_rows);
        let sizes: [(&'static str, usize, usize); 11] = [
            ("q", inp.q.len(), m),
            ("dq", inp.dq.len(), m),
            ("ddq", inp.ddq.len(), m),
            (
                "virtual_forces",
                inp.virtual_forces.len(),
                self.points.len(),
            ),
            ("x_d", inp.x_d.len(), l),
            ("dx_d", inp.dx_d.len(), l),
            ("ddx_d", inp.ddx_d.len(), l),
            ("xv_d", inp.xv_d.len(), nr),
            ("dxv_d", inp.dxv_d.len(), nr),
            ("ddxv_d", inp.ddxv_d.len(), nr),
            ("joint_torque", inp.joint_torque.len(), m),
        ];
        let (input, got, _) = sizes
            .iter()
            .copied()
            .find(|(_, got, want)| got != want)
            .unwrap_or(("q", m, m));
        FaultInfo {
            code: FaultCode::InputSize,
            input,
            index: got,
        }
    }

    /// First non-finite input the configuration reads (time, q, q̇, wrench, virtual forces, then
    /// q̈ and the trajectories when they are inputs), if any.
    #[cold]
    #[inline(never)]
    fn first_non_finite(&self, inp: &Inputs) -> Option<FaultInfo> {
        let nf = |input: &'static str, v: &[f64]| {
            v.iter()
                .position(|x| !x.is_finite())
                .map(|index| FaultInfo {
                    code: FaultCode::NonFiniteInput,
                    input,
                    index,
                })
        };
        if !inp.time.is_finite() {
            return Some(FaultInfo {
                code: FaultCode::NonFiniteInput,
                input: "time",
                index: 0,
            });
        }
        let r = nf("q", inp.q.as_slice())
            .or_else(|| nf("dq", inp.dq.as_slice()))
            .or_else(|| match self.joint_torque_stage {
                Some(_) => nf("joint_torque", inp.joint_torque.as_slice()),
                None => nf("ee_wrench", &inp.ee_wrench),
            });
        if r.is_some() {
            return r;
        }
        if self.config.mode == ControlMode::MultiPoint {
            for (i, f) in inp.virtual_forces.iter().enumerate() {
                if let Some(k) = f.iter().position(|x| !x.is_finite()) {
                    return Some(FaultInfo {
                        code: FaultCode::NonFiniteInput,
                        input: "virtual_forces",
                        index: 3 * i + k,
                    });
                }
            }
            if self.config.acceleration_source == AccelerationSource::Input {
                if let Some(f) = nf("ddq", inp.ddq.as_slice()) {
                    return Some(f);
                }
            }
            if self.config.trajectory.virtual_points == VirtualTrajectory::Input {
                let r = nf("xv_d", inp.xv_d.as_slice())
                    .or_else(|| nf("dxv_d", inp.dxv_d.as_slice()))
                    .or_else(|| nf("ddxv_d", inp.ddxv_d.as_slice()));
                if r.is_some() {
                    return r;
                }
            }
        }
        if self.config.trajectory.end_effector == EndEffectorTrajectory::Input {
            let r = nf("x_d", inp.x_d.as_slice())
                .or_else(|| nf("dx_d", inp.dx_d.as_slice()))
                .or_else(|| nf("ddx_d", inp.ddx_d.as_slice()));
            if r.is_some() {
                return r;
            }
        }
        None
    }

    /// True when no input `first_non_finite` reads is NaN or ±∞: |x·0| is +0 (all bits clear) for
    /// every finite x and NaN otherwise, so the OR of the bit patterns is 0 exactly when all are
    /// finite (one branch-free pass; inputs the configuration ignores are not read).
    #[inline]
    fn read_inputs_finite(&self, inp: &Inputs) -> bool {
        #[inline(always)]
        fn fold(acc: u64, v: &[f64]) -> u64 {
            v.iter().fold(acc, |a, x| a | (x * 0.0).abs().to_bits())
        }
        let c = &self.config;
        let mut acc = (inp.time * 0.0).abs().to_bits();
        acc = fold(acc, inp.q.as_slice());
        acc = fold(acc, inp.dq.as_slice());
        acc = if self.joint_torque_stage.is_some() {
            fold(acc, inp.joint_torque.as_slice())
        } else {
            fold(acc, &inp.ee_wrench)
        };
        if c.mode == ControlMode::MultiPoint {
            for f in &inp.virtual_forces {
                acc = fold(acc, f);
            }
            if c.acceleration_source == AccelerationSource::Input {
                acc = fold(acc, inp.ddq.as_slice());
            }
            if c.trajectory.virtual_points == VirtualTrajectory::Input {
                acc = fold(acc, inp.xv_d.as_slice());
                acc = fold(acc, inp.dxv_d.as_slice());
                acc = fold(acc, inp.ddxv_d.as_slice());
            }
        }
        if c.trajectory.end_effector == EndEffectorTrajectory::Input {
            acc = fold(acc, inp.x_d.as_slice());
            acc = fold(acc, inp.dx_d.as_slice());
            acc = fold(acc, inp.ddx_d.as_slice());
        }
        acc == 0
    }

    /// Fault policy: hold the last valid torque for `hold_periods`, then ramp linearly over
    /// `ramp_periods` to τ_safe = g(q) − D q̇ (q: this step's if finite, else the last valid one;
    /// q̇: this step's if finite, else 0). Always finite, always within the limits.
    fn fault_step(&mut self, inp: &Inputs, out: &mut Outputs, f: FaultInfo) {
        let m = self.model.nv;
        if self.st.fault != f.code || self.st.fault_input != f.input {
            out.events.push(ControllerEvent::FaultRaised(f));
        }
        if self.st.fault == FaultCode::None {
            self.st.fault_periods = 0;
        }
        self.st.fault = f.code;
        self.st.fault_input = f.input;
        self.st.fault_index = f.index;
        self.st.filter_valid = false;
        let q_ok = inp.q.len() == m && inp.q.iter().all(|x| x.is_finite());
        if q_ok {
            self.s.safe_q.copy_from(&inp.q);
        } else if self.st.have_last {
            self.s.safe_q.copy_from(&self.st.last_q);
        } else {
            self.s.safe_q.fill(0.0);
        }
        gravity(&self.model, &mut self.data, self.s.safe_q.as_slice());
        let k = self.st.fault_periods;
        let fc = &self.config.fault;
        let alpha = if k < fc.hold_periods {
            0.0
        } else if fc.ramp_periods == 0 {
            1.0
        } else {
            (((k - fc.hold_periods) + 1) as f64 / fc.ramp_periods as f64).min(1.0)
        };
        let mut sat = false;
        for i in 0..m {
            let dq = match inp.dq.get(i) {
                Some(v) if v.is_finite() && inp.dq.len() == m => *v,
                _ => 0.0,
            };
            let held = if self.st.have_last {
                self.st.last_tau[i]
            } else {
                0.0
            };
            let safe = self.data.gravity_torque[i] - fc.joint_damping * dq;
            let mut t = (1.0 - alpha) * held + alpha * safe;
            if !t.is_finite() {
                t = 0.0;
            }
            let lim = self.torque_limit[i];
            let c = t.clamp(-lim, lim);
            sat |= c != t;
            out.tau[i] = c;
        }
        out.saturated = sat;
        out.fault = f.code;
        out.rank_class = self.st.rank_class;
        out.near_singular = self.st.near_singular;
        // the safe torque carries no d̂; the estimate is kept for the resumption
        self.st.actuation.observer.interrupt();
        self.st.actuation.joint_torque.interrupt();
        out.disturbance
            .copy_from(&self.st.actuation.observer.estimate);
        out.subtask_scale = 0.0;
        out.status = actuation::status_bits(out, &self.st.actuation);
        self.st.fault_periods = self.st.fault_periods.saturating_add(1);
    }

    /// Eq. 3/13: τ = τ_effector (eq. 4) + τ_comp (eq. 5) + τ_add (eq. 16) − (J̄J)ᵀ J_vᵀ F_v; Err on a
    /// numerical failure (the caller then applies the fault policy).
    fn control_law(&mut self, inp: &Inputs, out: &mut Outputs) -> Result<(), FaultInfo> {
        if let Some(r) = self.fixed_pipeline(inp, out) {
            return r;
        }
        let m = self.model.nv;
        let l = self.l;
        let nr = self.n_rows;
        let numerical = |stage: &'static str| FaultInfo {
            code: FaultCode::NumericalFailure,
            input: stage,
            index: 0,
        };
        let multi = self.config.mode == ControlMode::MultiPoint && nr > 0;
        let model = &self.model;
        let data = &mut self.data;
        let (s, t, st) = (&mut self.s, &mut self.terms, &mut self.st);
        let generic = self.reference_kernels;

        if !self
            .kernel
            .compute(model, data, inp.q.as_slice(), inp.dq.as_slice(), generic)
        {
            return Err(numerical("mass matrix"));
        }
        t.mass_matrix.copy_from(&data.mass_matrix);

        // ---- end-effector task coordinates, Jacobian J, J̇q̇, force F_e (task) and the wrench
        // part outside the task, which is cancelled like a virtual-point force (eq. 13)
        let ee_kin = point_kinematics(&self.kernel, model, data, &self.ee, &mut s.j6, generic);
        let (p, v6, a6) = (ee_kin.pos, ee_kin.twist, ee_kin.bias);
        let w = &inp.ee_wrench;
        for j in 0..m {
            t.tau_external[j] = (0..6).map(|k| s.j6[(k, j)] * w[k]).sum();
        }
        s.g_ext.fill(0.0);
        let mut unselected = [0.0, 0.0, 0.0, w[3], w[4], w[5]];
        match &self.task {
            Task::Cartesian { dirs } => {
                let mut f_sel = Vec3::zeros();
                let f = Vec3::new(w[0], w[1], w[2]);
                for (r, d) in dirs.iter().enumerate() {
                    out.x[r] = d.dot(&p);
                    t.x_dot[r] = d[0] * v6[0] + d[1] * v6[1] + d[2] * v6[2];
                    t.jdot_qdot[r] = d[0] * a6[0] + d[1] * a6[1] + d[2] * a6[2];
                    for j in 0..m {
                        t.jacobian[(r, j)] =
                            d[0] * s.j6[(0, j)] + d[1] * s.j6[(1, j)] + d[2] * s.j6[(2, j)];
                    }
                    t.f_task[r] = d.dot(&f);
                    f_sel += d * t.f_task[r];
                }
                unselected[0] = w[0] - f_sel[0];
                unselected[1] = w[1] - f_sel[1];
                unselected[2] = w[2] - f_sel[2];
            }
            Task::Polar { centre } => {
                let pm = polar_map(
                    *centre,
                    [p[0], p[1]],
                    [v6[0], v6[1]],
                    self.config.numerics.min_polar_radius,
                );
                let reference = if st.phi_valid {
                    st.phi_prev
                } else {
                    Self::initial_phi_reference(&self.config.trajectory.end_effector, inp)
                };
                let phi = unwrap_near(pm.phi_wrapped, reference);
                st.phi_prev = phi;
                st.phi_valid = true;
                out.x[0] = phi;
                out.x[1] = pm.r;
                for r in 0..2 {
                    let jp = pm.jac[r];
                    t.x_dot[r] = jp[0] * v6[0] + jp[1] * v6[1];
                    t.jdot_qdot[r] = jp[0] * a6[0] + jp[1] * a6[1] + pm.jdot_xdot[r];
                    for j in 0..m {
                        t.jacobian[(r, j)] = jp[0] * s.j6[(0, j)] + jp[1] * s.j6[(1, j)];
                    }
                    t.f_task[r] = pm.inv_t[r][0] * w[0] + pm.inv_t[r][1] * w[1];
                }
                unselected[2] = w[2];
            }
            Task::Pose => {
                let log_r = rotation_log(&ee_kin.frame_pose.rot);
                for r in 0..6 {
                    out.x[r] = if r < 3 { p[r] } else { log_r[r - 3] };
                    t.x_dot[r] = v6[r];
                    t.jdot_qdot[r] = a6[r];
                    for j in 0..m {
                        t.jacobian[(r, j)] = s.j6[(r, j)];
                    }
                    t.f_task[r] = w[r];
                    unselected[r] = 0.0;
                }
            }
        }
        if multi {
            // g_ext += J6ᵀ h_u (wrench outside the task directions)
            for j in 0..m {
                let mut acc = 0.0;
                for k in 0..6 {
                    acc += s.j6[(k, j)] * unselected[k];
                }
                s.g_ext[j] = acc;
            }
        }

        // ---- desired end-effector trajectory
        match &self.config.trajectory.end_effector {
            EndEffectorTrajectory::Input => {
                t.x_d.copy_from(&inp.x_d);
                t.dx_d.copy_from(&inp.dx_d);
                t.ddx_d.copy_from(&inp.ddx_d);
            }
            EndEffectorTrajectory::Hold => {
                if !st.initialized {
                    st.ee_hold.copy_from(&out.x);
                }
                t.x_d.copy_from(&st.ee_hold);
                t.dx_d.fill(0.0);
                t.ddx_d.fill(0.0);
            }
            EndEffectorTrajectory::PaperCircle {
                radius,
                duration,
                start_angle,
                start_time,
            } => {
                let (x, dx, ddx) =
                    paper_circle(inp.time, *radius, *duration, *start_angle, *start_time);
                for r in 0..2 {
                    t.x_d[r] = x[r];
                    t.dx_d[r] = dx[r];
                    t.ddx_d[r] = ddx[r];
                }
            }
        }
        for r in 0..l {
            out.dx[r] = out.x[r] - t.x_d[r];
        }
        if let Task::Pose = self.task {
            // orientation error e_o = log(R R_dᵀ), world frame
            let r_d = rotation_exp(&Vec3::new(t.x_d[3], t.x_d[4], t.x_d[5]));
            let e_o = rotation_log(&(ee_kin.frame_pose.rot * r_d.transpose()));
            for k in 0..3 {
                out.dx[3 + k] = e_o[k];
            }
        }

        let mu0 = 1.0 / self.config.numerics.max_inertia_ratio;
        // the fixed-size law does eqs. 4, 6-9, 13 and 16 at once in `virtual_point_terms`
        let small = multi
            && !self.reference_kernels
            && self.config.acceleration_source == AccelerationSource::Model
            && self.small.is_some();
        if !small {
            let mu_min = lambda_and_projector(
                &data.mass_chol,
                &self.me_sqrt,
                mu0,
                self.reference_kernels,
                t,
                s,
                m,
                l,
            );
            near_singular_events(st, out, mu_min, mu0);
            effector_torque(&self.ee_imp, &self.me_inv, &out.dx, t, s, m, l);
        }
        // ---- eq. 5: τ_comp = h̃(q, q̇) = C(q, q̇) q̇ + g(q)
        t.tau_comp.copy_from(&data.nle);
        t.tau_add.fill(0.0);
        t.tau_cancel.fill(0.0);
        t.subtask_torque.fill(0.0);
        t.acc_used.fill(0.0);

        if nr > 0 {
            if let Some(mu_min) = self.virtual_point_terms(inp, out, multi, small) {
                near_singular_events(&mut self.st, out, mu_min, mu0);
            }
        }
        let t = &mut self.terms;
        for j in 0..m {
            t.tau_unclamped[j] = t.tau_effector[j] + t.tau_comp[j] + t.tau_add[j] + t.tau_cancel[j];
        }
        if t.tau_unclamped.iter().any(|x| !x.is_finite()) {
            return Err(numerical("torque"));
        }
        self.classify(out);
        Ok(())
    }

    /// φ reference for the first unwrap: the desired angle at this time.
    fn initial_phi_reference(traj: &EndEffectorTrajectory, inp: &Inputs) -> f64 {
        pipeline::initial_phi_reference(traj, inp)
    }

    /// The whole law on stack arrays (`pipeline::step`) when the fixed-size law and the fixed-size
    /// dynamics pass both cover this configuration; None otherwise (the general path runs).
    #[inline(always)]
    fn fixed_pipeline(&mut self, inp: &Inputs, out: &mut Outputs) -> Option<Result<(), FaultInfo>> {
        if !self.uses_fixed_size_law() {
            return None;
        }
        let setup = pipeline::Setup {
            model: &self.model,
            config: &self.config,
            ee: &self.ee,
            task: &self.task,
            points: &self.points,
            active_rows: &self.active_rows,
            revolute_chain: self.revolute_chain,
        };
        let (t, st) = (&mut self.terms, &mut self.st);
        let mut jc = [[0.0; SV_CAP]; SV_CAP];
        let r = match (&mut self.kernel, &self.small) {
            (DynamicsKernel::Arm3(a), SmallKernel::P3x2x2(law)) => {
                pipeline::step(a, law, &setup, inp, out, t, st, &mut jc)
            }
            (DynamicsKernel::Arm3(a), SmallKernel::P3x2x1(law)) => {
                pipeline::step(a, law, &setup, inp, out, t, st, &mut jc)
            }
            (DynamicsKernel::Arm6(a), SmallKernel::P6x2x2(law)) => {
                pipeline::step(a, law, &setup, inp, out, t, st, &mut jc)
            }
            (DynamicsKernel::Arm7(a), SmallKernel::P7x6x1(law)) => {
                pipeline::step(a, law, &setup, inp, out, t, st, &mut jc)
            }
            (DynamicsKernel::Arm7(a), SmallKernel::P7x3x1(law)) => {
                pipeline::step(a, law, &setup, inp, out, t, st, &mut jc)
            }
            _ => return None,
        };
        let (mu_min, rows, n_active) = match r {
            Ok(v) => v,
            Err(f) => return Some(Err(f)),
        };
        near_singular_events(
            &mut self.st,
            out,
            mu_min,
            1.0 / self.config.numerics.max_inertia_ratio,
        );
        if self
            .terms
            .tau_unclamped
            .as_slice()
            .iter()
            .any(|x| !x.is_finite())
        {
            return Some(Err(FaultInfo {
                code: FaultCode::NumericalFailure,
                input: "torque",
                index: 0,
            }));
        }
        self.classify_rows(&jc, rows, n_active, out);
        Some(Ok(()))
    }

    /// Eqs. 10-11 (virtual arms: X_v, J_v, J̇_v q̇, F_v) and, in multi-point mode, eq. 13's
    /// cancellation and eq. 16's τ_add = N(−J_vᵀ(M_v dẌ_v + B_v dẊ_v + K_v dX_v) + M q̈).
    /// With `small` (multi-point, model source, sizes of `self.small`) the fixed-size law computes
    /// eqs. 4, 6-9, 13 and 16 and its min eig(Ā) is returned.
    fn virtual_point_terms(
        &mut self,
        inp: &Inputs,
        out: &mut Outputs,
        multi: bool,
        small: bool,
    ) -> Option<f64> {
        let m = self.model.nv;
        let l = self.l;
        let nr = self.n_rows;
        let model = &self.model;
        let data = &self.data;
        let generic = self.reference_kernels;
        let (s, t, st) = (&mut self.s, &mut self.terms, &mut self.st);

        // J_v, J̇_v q̇, X_v, Ẋ_v, F_v (eq. 10); g_ext += Σ J_ptᵀ f (the whole force acts on the arm)
        for (vp, f) in self.points.iter().zip(&inp.virtual_forces) {
            let kin = point_kinematics(&self.kernel, model, data, &vp.point, &mut s.j6, generic);
            let (p, v6, a6) = (kin.pos, kin.twist, kin.bias);
            for j in 0..m {
                let tj = s.j6[(0, j)] * f[0] + s.j6[(1, j)] * f[1] + s.j6[(2, j)] * f[2];
                s.g_ext[j] += tj;
                t.tau_external[j] += tj;
            }
            for (k, d) in vp.dirs.iter().enumerate() {
                let r = vp.row + k;
                out.x_v[r] = d.dot(&p);
                t.xv_dot[r] = d[0] * v6[0] + d[1] * v6[1] + d[2] * v6[2];
                t.jv_dot_qdot[r] = d[0] * a6[0] + d[1] * a6[1] + d[2] * a6[2];
                t.f_v[r] = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
                for j in 0..m {
                    t.jv[(r, j)] = d[0] * s.j6[(0, j)] + d[1] * s.j6[(1, j)] + d[2] * s.j6[(2, j)];
                }
            }
        }
        match self.config.trajectory.virtual_points {
            VirtualTrajectory::Hold => {
                if !st.initialized {
                    st.xv_hold.copy_from(&out.x_v);
                }
                t.xv_d.copy_from(&st.xv_hold);
                t.dxv_d.fill(0.0);
                t.ddxv_d.fill(0.0);
            }
            VirtualTrajectory::Input => {
                t.xv_d.copy_from(&inp.xv_d);
                t.dxv_d.copy_from(&inp.dxv_d);
                t.ddxv_d.copy_from(&inp.ddxv_d);
            }
        }
        for r in 0..nr {
            out.dx_v[r] = out.x_v[r] - t.xv_d[r];
            s.dxv_dot[r] = t.xv_dot[r] - t.dxv_d[r];
        }
        if !multi {
            return None;
        }
        if small {
            let si = SmallInputs {
                chol: &data.mass_chol,
                mass: &data.mass_matrix,
                dx: &out.dx,
                dx_v: &out.dx_v,
                dxv_dot: &s.dxv_dot,
                g_ext: &s.g_ext,
                dq: inp.dq.as_slice(),
                mu0: 1.0 / self.config.numerics.max_inertia_ratio,
                nu0: self.config.numerics.min_null_inertia_ratio,
                null_damping: self.config.null_space_damping,
                active: &self.active_rows,
            };
            return self.small.step(&si, t);
        }

        cancellation_torque(t, s, m, l);

        // g_sel = J_vᵀ F_v; the rest of g_ext (forces outside the virtual rows and the ee task) is g_u
        for j in 0..m {
            let mut acc = 0.0;
            for r in 0..nr {
                acc += t.jv[(r, j)] * t.f_v[r];
            }
            s.g_sel[j] = acc;
        }

        // q̈ estimate
        let dt = self.config.control_period;
        match self.config.acceleration_source {
            AccelerationSource::Input => t.acc_used.copy_from(&inp.ddq),
            AccelerationSource::Filtered { cutoff_hz } => {
                // backward-Euler discretisation of s/(T s + 1), T = 1/(2π f_c):
                // â_k = (T â_{k−1} + (q̇_k − q̇_{k−1})) / (T + Δt)
                let tc = 1.0 / (2.0 * std::f64::consts::PI * cutoff_hz);
                if !st.filter_valid {
                    st.acc_filt.fill(0.0);
                    st.dq_prev.copy_from(&inp.dq);
                    st.filter_valid = true;
                }
                for j in 0..m {
                    st.acc_filt[j] =
                        (tc * st.acc_filt[j] + (inp.dq[j] - st.dq_prev[j])) / (tc + dt);
                }
                st.dq_prev.copy_from(&inp.dq);
                t.acc_used.copy_from(&st.acc_filt);
            }
            AccelerationSource::Model => {
                model_acceleration(
                    &data.mass_chol,
                    t,
                    s,
                    &self.points,
                    &self.vp_imp,
                    &self.mv_sqrt,
                    self.reference_kernels,
                    &out.dx_v,
                    inp.dq.as_slice(),
                    self.config.null_space_damping,
                    self.config.numerics.min_null_inertia_ratio,
                    m,
                    l,
                    nr,
                );
            }
        }

        // eq. 14 left side with the estimate: r_v = M_v dẌ_v + B_v dẊ_v + K_v dX_v,
        // dẌ_v = J_v q̈ + J̇_v q̇ − Ẍ_v^d
        for r in 0..nr {
            let mut acc = t.jv_dot_qdot[r] - t.ddxv_d[r];
            for j in 0..m {
                acc += t.jv[(r, j)] * t.acc_used[j];
            }
            s.r0[r] = acc; // dẌ_v
        }
        for (vp, imp) in self.points.iter().zip(&self.vp_imp) {
            for a in 0..vp.rows {
                let mut acc = 0.0;
                for b in 0..vp.rows {
                    let rb = vp.row + b;
                    acc += imp.inertia[(a, b)] * s.r0[rb]
                        + imp.damping[(a, b)] * s.dxv_dot[rb]
                        + imp.stiffness[(a, b)] * out.dx_v[rb];
                }
                s.r_v[vp.row + a] = acc;
            }
        }
        // eq. 16: τ_add = (I − JᵀJ̄ᵀ)(−J_vᵀ r_v + M q̈) plus the optional null-space damping:
        // −N D q̇ (input, filtered), or −L P̃_u L⁻¹ D q̇ on the uncovered directions only (model)
        let model_source = self.config.acceleration_source == AccelerationSource::Model;
        let joint_damping = if model_source {
            0.0
        } else {
            self.config.null_space_damping
        };
        for j in 0..m {
            let mut acc = -joint_damping * inp.dq[j];
            for r in 0..nr {
                acc -= t.jv[(r, j)] * s.r_v[r];
            }
            for k in 0..m {
                acc += t.mass_matrix[(j, k)] * t.acc_used[k];
            }
            t.subtask_torque[j] = acc;
        }
        project(&t.projector, &t.subtask_torque, m, &mut t.tau_add);
        if model_source {
            for j in 0..m {
                t.tau_add[j] += s.damp_m[j];
            }
        }
        None
    }

    /// Theorem 1: numerical rank of the row-normalised J_c = [J_v(active rows); J] and its class.
    fn classify(&mut self, out: &mut Outputs) {
        let m = self.model.nv;
        let l = self.l;
        let multi = self.config.mode == ControlMode::MultiPoint;
        let (s, t) = (&mut self.s, &mut self.terms);
        let mut n_active = 0;
        if multi {
            for r in 0..self.n_rows {
                if self.active_rows[r] {
                    n_active += 1;
                }
            }
        }
        let rows = n_active + l;
        // row-normalised J_c = [J_v(active rows); J]: on a stack array for the fixed-size sweeps,
        // else in the DMatrix buffer
        let small = !self.reference_kernels && m <= SV_CAP && rows <= SV_CAP;
        let mut jc = [[0.0; SV_CAP]; SV_CAP];
        let mut row = 0;
        macro_rules! add_row {
            ($src:expr, $r:expr) => {{
                let (src, r) = (&$src, $r);
                let mut n2 = 0.0;
                for j in 0..m {
                    n2 += src[(r, j)] * src[(r, j)];
                }
                let inv = if n2 > 0.0 { 1.0 / n2.sqrt() } else { 0.0 };
                if small {
                    for j in 0..m {
                        jc[row][j] = src[(r, j)] * inv;
                    }
                } else {
                    for j in 0..m {
                        s.jc[(row, j)] = src[(r, j)] * inv;
                    }
                }
                row += 1;
            }};
        }
        if multi {
            for r in 0..self.n_rows {
                if self.active_rows[r] {
                    add_row!(t.jv, r);
                }
            }
        }
        for r in 0..l {
            add_row!(t.jacobian, r);
        }
        debug_assert_eq!(row, rows);
        if small {
            self.classify_rows(&jc, rows, n_active, out);
            return;
        }
        let s = &mut self.s;
        let k = if self.reference_kernels {
            singular_values(&s.jc, rows, m, &mut s.jc_work, &mut s.sv)
        } else {
            // warm start from the last step's right rotation while J_c keeps its shape
            if self.st.jc_rotation_rows != rows {
                self.st.jc_rotation.fill_with_identity();
                self.st.jc_rotation_rows = rows;
            }
            singular_values_warm(
                &s.jc,
                rows,
                m,
                &mut s.jc_work,
                &mut self.st.jc_rotation,
                &mut s.sv,
            )
        };
        self.rank_class_from(k, rows, n_active, out);
    }

    /// Theorem 1 on a row-normalised J_c already on the stack (`rows` x m, warm-started sweeps).
    fn classify_rows(
        &mut self,
        jc: &[[f64; SV_CAP]; SV_CAP],
        rows: usize,
        n_active: usize,
        out: &mut Outputs,
    ) {
        let m = self.model.nv;
        if self.st.jc_rotation_rows != rows {
            self.st.jc_rotation.fill_with_identity();
            self.st.jc_rotation_rows = rows;
        }
        let k = singular_values_warm_small(jc, rows, m, &mut self.st.jc_rotation, &mut self.s.sv);
        self.rank_class_from(k, rows, n_active, out);
    }

    /// Rank (σ > tolerance × σ_max over the k values in `s.sv`) and class of J_c; an event on a change.
    fn rank_class_from(&mut self, k: usize, rows: usize, n_active: usize, out: &mut Outputs) {
        let m = self.model.nv;
        let (s, t) = (&mut self.s, &mut self.terms);
        let sv = &s.sv.as_slice()[..k];
        let smax = sv.first().copied().unwrap_or(0.0);
        let tol = self.config.numerics.rank_tolerance * smax;
        let rank = sv.iter().filter(|&&x| x > tol).count();
        let out_sv = t.jc_singular_values.as_mut_slice();
        out_sv[..k].copy_from_slice(sv);
        out_sv[k..].fill(0.0);
        let class = if n_active == 0 {
            RankClass::NoSubTask
        } else if rank < rows.min(m) {
            RankClass::Singular
        } else if rows < m {
            RankClass::Redundant
        } else if rows == m {
            RankClass::NonSingular
        } else {
            RankClass::OverConstrained
        };
        if class != self.st.rank_class && self.st.initialized {
            out.events.push(ControllerEvent::RankClassChanged {
                from: self.st.rank_class,
                to: class,
            });
        }
        self.st.rank_class = class;
        out.rank_class = class;
        out.jc_rank = rank;
        out.jc_rows = rows;
    }
}

/// `near_singular` and its events from min eig(Ā) = `mu_min` against μ₀.
fn near_singular_events(st: &mut RunState, out: &mut Outputs, mu_min: f64, mu0: f64) {
    let near = mu_min < mu0;
    if near != st.near_singular {
        out.events.push(if near {
            ControllerEvent::NearSingularEntered { measure: mu_min }
        } else {
            ControllerEvent::NearSingularLeft { measure: mu_min }
        });
        st.near_singular = near;
    }
    out.near_singular = near;
    out.singularity_measure = mu_min;
}

/// Λ = (J M⁻¹ Jᵀ)⁻¹ = M_e^½ Ā⁻¹ M_e^½ with Ā = M_e^½ J M⁻¹ Jᵀ M_e^½ (eigenvalues below μ₀ damped),
/// J̄ = M⁻¹ Jᵀ Λ (eq. 6), N = I − Jᵀ J̄ᵀ (eqs. 7, 9); returns min eig(Ā). Keeps M⁻¹Jᵀ in `s.minv_jt`.
/// Fast path: when every eigenvalue of Ā (eigenvalues only) is ≥ μ₀ no damping applies and
/// Λ = (J M⁻¹ Jᵀ)⁻¹ by Cholesky; otherwise (or with `reference`) the spectral form by Jacobi.
#[allow(clippy::too_many_arguments)]
fn lambda_and_projector(
    chol: &DMatrix<f64>,
    me_sqrt: &DMatrix<f64>,
    mu0: f64,
    reference: bool,
    t: &mut Terms,
    s: &mut Scratch,
    m: usize,
    l: usize,
) -> f64 {
    for i in 0..m {
        for r in 0..l {
            s.minv_jt[(i, r)] = t.jacobian[(r, i)];
        }
    }
    cholesky_solve_columns_in_place(chol, &mut s.minv_jt);
    for a in 0..l {
        for b in 0..l {
            let mut acc = 0.0;
            for j in 0..m {
                acc += t.jacobian[(a, j)] * s.minv_jt[(j, b)];
            }
            s.d_ll[(a, b)] = acc;
        }
    }
    sandwich(me_sqrt, &s.d_ll, l, &mut s.a_ll);
    symmetrize(&mut s.a_ll, l);
    let mut mu_min = f64::INFINITY;
    let mut undamped = false;
    if !reference {
        s.a2_ll.copy_from(&s.a_ll);
        if symmetric_eigenvalues(&mut s.a2_ll, l, &mut s.e_l, &mut s.off_l) {
            for r in 0..l {
                mu_min = mu_min.min(s.e_l[r]);
            }
            if mu_min >= mu0 {
                // Λ = D⁻¹, D = J M⁻¹ Jᵀ = L_D L_Dᵀ
                symmetrize(&mut s.d_ll, l);
                t.lambda.copy_from(&s.d_ll);
                if cholesky_in_place(&mut t.lambda).is_ok() {
                    s.v_ll.fill_with_identity();
                    cholesky_solve_columns_in_place(&t.lambda, &mut s.v_ll);
                    t.lambda.copy_from(&s.v_ll);
                    symmetrize(&mut t.lambda, l);
                    undamped = true;
                }
            }
        }
    }
    if !undamped {
        mu_min = f64::INFINITY;
        symmetric_eigen(&mut s.a_ll, l, &mut s.v_ll, &mut s.e_l);
        for r in 0..l {
            mu_min = mu_min.min(s.e_l[r]);
            s.f_l[r] = damped_reciprocal(s.e_l[r], mu0);
        }
        spectral_apply(&s.v_ll, &s.f_l, l, &mut s.d_ll);
        sandwich(me_sqrt, &s.d_ll, l, &mut t.lambda);
        symmetrize(&mut t.lambda, l);
    }
    for i in 0..m {
        for r in 0..l {
            let mut acc = 0.0;
            for k in 0..l {
                acc += s.minv_jt[(i, k)] * t.lambda[(k, r)];
            }
            t.jbar[(i, r)] = acc;
        }
    }
    for i in 0..m {
        for j in 0..m {
            let mut acc = if i == j { 1.0 } else { 0.0 };
            for r in 0..l {
                acc -= t.jacobian[(r, i)] * t.jbar[(j, r)];
            }
            t.projector[(i, j)] = acc;
        }
    }
    mu_min.max(0.0)
}

/// Eq. 4: τ_e = Jᵀ[Λ(Ẍ_d − M_e⁻¹(B_e dẊ + K_e dX) − J̇q̇) − (I − Λ M_e⁻¹) F_e], computed as Jᵀ(Λ a − F_e)
/// with a = Ẍ_d − M_e⁻¹(B_e dẊ + K_e dX − F_e) − J̇q̇, the J q̈ that eq. 2 prescribes (kept in `s.a_task`).
fn effector_torque(
    imp: &Impedance,
    me_inv: &DMatrix<f64>,
    dx: &DVector<f64>,
    t: &mut Terms,
    s: &mut Scratch,
    m: usize,
    l: usize,
) {
    for r in 0..l {
        let mut acc = -t.f_task[r];
        for k in 0..l {
            acc += imp.damping[(r, k)] * (t.x_dot[k] - t.dx_d[k]) + imp.stiffness[(r, k)] * dx[k];
        }
        s.t1_l[r] = acc;
    }
    for r in 0..l {
        let mut acc = t.ddx_d[r] - t.jdot_qdot[r];
        for k in 0..l {
            acc -= me_inv[(r, k)] * s.t1_l[k];
        }
        s.a_task[r] = acc;
    }
    for r in 0..l {
        let mut acc = -t.f_task[r];
        for k in 0..l {
            acc += t.lambda[(r, k)] * s.a_task[k];
        }
        s.w_l[r] = acc;
    }
    for j in 0..m {
        let mut acc = 0.0;
        for r in 0..l {
            acc += t.jacobian[(r, j)] * s.w_l[r];
        }
        t.tau_effector[j] = acc;
    }
}

/// Eq. 13's cancellation term −(J̄J)ᵀ g_ext = −Jᵀ(J̄ᵀ g_ext), g_ext = Σ J_ptᵀ fᵢ + J6ᵀ h_u.
fn cancellation_torque(t: &mut Terms, s: &mut Scratch, m: usize, l: usize) {
    for r in 0..l {
        let mut acc = 0.0;
        for j in 0..m {
            acc += t.jbar[(j, r)] * s.g_ext[j];
        }
        s.t2_l[r] = acc;
    }
    for j in 0..m {
        let mut acc = 0.0;
        for r in 0..l {
            acc += t.jacobian[(r, j)] * s.t2_l[r];
        }
        t.tau_cancel[j] = -acc;
    }
}

/// World position, twist [ṗ; ω], J̇q̇ = [a; α] and frame pose of a point fixed on a body (the
/// fixed-size pass unless `generic`); its Jacobian into `j6`.
fn point_kinematics(
    kernel: &DynamicsKernel,
    model: &Model,
    data: &Data,
    pt: &PointRef,
    j6: &mut DMatrix<f64>,
    generic: bool,
) -> PointKinematics {
    kernel.point(model, data, pt.frame, pt.body, &pt.offset, j6, generic)
}

/// out = S A S on the top-left n×n blocks (S symmetric), as S (A S): 2n³ instead of n⁴.
fn sandwich(sm: &DMatrix<f64>, a: &DMatrix<f64>, n: usize, out: &mut DMatrix<f64>) {
    // (A S) column j, one at a time, on the stack (n ≤ 6 for the task; larger n falls back)
    const MAX: usize = 8;
    if n > MAX {
        for i in 0..n {
            for j in 0..n {
                let mut acc = 0.0;
                for p in 0..n {
                    let mut sa = 0.0;
                    for q in 0..n {
                        sa += a[(p, q)] * sm[(q, j)];
                    }
                    acc += sm[(i, p)] * sa;
                }
                out[(i, j)] = acc;
            }
        }
        return;
    }
    let mut col = [0.0; MAX];
    for j in 0..n {
        for p in 0..n {
            let mut sa = 0.0;
            for q in 0..n {
                sa += a[(p, q)] * sm[(q, j)];
            }
            col[p] = sa;
        }
        for i in 0..n {
            let mut acc = 0.0;
            for p in 0..n {
                acc += sm[(i, p)] * col[p];
            }
            out[(i, j)] = acc;
        }
    }
}

/// A ← (A + Aᵀ)/2 on the top-left n×n block.
fn symmetrize(a: &mut DMatrix<f64>, n: usize) {
    for i in 0..n {
        for j in (i + 1)..n {
            let v = 0.5 * (a[(i, j)] + a[(j, i)]);
            a[(i, j)] = v;
            a[(j, i)] = v;
        }
    }
}

/// out = N y.
fn project(n: &DMatrix<f64>, y: &DVector<f64>, m: usize, out: &mut DVector<f64>) {
    for i in 0..m {
        let mut acc = 0.0;
        for j in 0..m {
            acc += n[(i, j)] * y[j];
        }
        out[i] = acc;
    }
}

/// Model acceleration source: the q̈ the closed loop will have. J q̈ = a (eq. 2, exact) and the
/// null-space part solves eq. 18 in M-orthonormal coordinates (M = L Lᵀ, q̈ = J̄ a + L⁻ᵀ w):
/// H w = b, H = P̃ Q̃ P̃, P̃ = I − J̃ᵀ Λ J̃, J̃ᵀ = L⁻¹ Jᵀ, Q̃ = G M_v Gᵀ, G = L⁻¹ J_vᵀ,
/// b = −P̃ L⁻¹ [J_vᵀ r₀ − g_u + D q̇], r₀ = M_v (J_v J̄ a + J̇_v q̇ − Ẍ_v^d) + B_v dẊ_v + K_v dX_v − F_v.
/// H's eigenvalues are the virtual-to-arm inertia ratios of the null-space directions; w uses
/// their smoothly damped reciprocals, so directions without virtual inertia keep w = 0.
#[allow(clippy::too_many_arguments)]
fn model_acceleration(
    chol: &DMatrix<f64>,
    t: &mut Terms,
    s: &mut Scratch,
    points: &[VirtualPoint],
    imps: &[Impedance],
    mv_sqrt: &[DMatrix<f64>],
    reference: bool,
    dxv: &DVector<f64>,
    dq: &[f64],
    null_damping: f64,
    nu0: f64,
    m: usize,
    l: usize,
    nr: usize,
) {
    // z = J̄ a
    for j in 0..m {
        let mut acc = 0.0;
        for r in 0..l {
            acc += t.jbar[(j, r)] * s.a_task[r];
        }
        s.z_m[j] = acc;
    }
    // dẌ_v at w = 0 (into r_v), then r₀
    for r in 0..nr {
        let mut acc = t.jv_dot_qdot[r] - t.ddxv_d[r];
        for j in 0..m {
            acc += t.jv[(r, j)] * s.z_m[j];
        }
        s.r_v[r] = acc;
    }
    for (vp, imp) in points.iter().zip(imps) {
        for a in 0..vp.rows {
            let ra = vp.row + a;
            let mut acc = -t.f_v[ra];
            for b in 0..vp.rows {
                let rb = vp.row + b;
                acc += imp.inertia[(a, b)] * s.r_v[rb]
                    + imp.damping[(a, b)] * s.dxv_dot[rb]
                    + imp.stiffness[(a, b)] * dxv[rb];
            }
            s.r0[ra] = acc;
        }
    }
    // e = L⁻¹ (J_vᵀ r₀ − g_u), g_u = g_ext − J_vᵀ F_v
    for j in 0..m {
        let mut acc = -(s.g_ext[j] - s.g_sel[j]);
        for r in 0..nr {
            acc += t.jv[(r, j)] * s.r0[r];
        }
        s.e_m[j] = acc;
    }
    forward_substitute(chol, m, s.e_m.as_mut_slice());
    // J̃ᵀ = L⁻¹ Jᵀ, P̃ = I − J̃ᵀ Λ J̃
    for r in 0..l {
        for j in 0..m {
            s.jt_tilde[(j, r)] = t.jacobian[(r, j)];
        }
        forward_substitute(chol, m, s.jt_tilde.column_mut(r).as_mut_slice());
    }
    for i in 0..m {
        for a in 0..l {
            let mut acc = 0.0;
            for b in 0..l {
                acc += s.jt_tilde[(i, b)] * t.lambda[(b, a)];
            }
            s.q_mm[(i, a)] = acc;
        }
    }
    for i in 0..m {
        for j in 0..m {
            let mut acc = if i == j { 1.0 } else { 0.0 };
            for a in 0..l {
                acc -= s.q_mm[(i, a)] * s.jt_tilde[(j, a)];
            }
            s.p_tilde[(i, j)] = acc;
        }
    }
    symmetrize(&mut s.p_tilde, m);
    // b = −P̃ e
    for i in 0..m {
        let mut acc = 0.0;
        for j in 0..m {
            acc -= s.p_tilde[(i, j)] * s.e_m[j];
        }
        s.b_m[i] = acc;
    }
    // G = L⁻¹ J_vᵀ, Q̃ = G M_v Gᵀ
    for r in 0..nr {
        for j in 0..m {
            s.g_mat[(j, r)] = t.jv[(r, j)];
        }
        forward_substitute(chol, m, s.g_mat.column_mut(r).as_mut_slice());
    }
    if !reference {
        null_space_low_rank(chol, t, s, points, mv_sqrt, dq, null_damping, nu0, m, nr);
        return;
    }
    for i in 0..m {
        for j in 0..m {
            let mut acc = 0.0;
            for (vp, imp) in points.iter().zip(imps) {
                for a in 0..vp.rows {
                    for b in 0..vp.rows {
                        acc += s.g_mat[(i, vp.row + a)]
                            * imp.inertia[(a, b)]
                            * s.g_mat[(j, vp.row + b)];
                    }
                }
            }
            s.q_mm[(i, j)] = acc;
        }
    }
    // H = P̃ Q̃ P̃ (temporary Q̃ P̃ in v_mm)
    for i in 0..m {
        for j in 0..m {
            let mut acc = 0.0;
            for k in 0..m {
                acc += s.q_mm[(i, k)] * s.p_tilde[(k, j)];
            }
            s.v_mm[(i, j)] = acc;
        }
    }
    for i in 0..m {
        for j in 0..m {
            let mut acc = 0.0;
            for k in 0..m {
                acc += s.p_tilde[(i, k)] * s.v_mm[(k, j)];
            }
            s.h_mm[(i, j)] = acc;
        }
    }
    symmetrize(&mut s.h_mm, m);
    symmetric_eigen(&mut s.h_mm, m, &mut s.v_mm, &mut s.f_m);
    for k in 0..m {
        t.null_inertia_ratios[k] = s.f_m[k];
        s.f_m[k] = damped_reciprocal(s.f_m[k], nu0);
    }
    // w = V diag(f) Vᵀ b, then q̈ = J̄ a + L⁻ᵀ w
    for k in 0..m {
        let mut acc = 0.0;
        for i in 0..m {
            acc += s.v_mm[(i, k)] * s.b_m[i];
        }
        s.e_m[k] = acc * s.f_m[k];
    }
    for i in 0..m {
        let mut acc = 0.0;
        for k in 0..m {
            acc += s.v_mm[(i, k)] * s.e_m[k];
        }
        s.w_m[i] = acc;
    }
    backward_substitute_transposed(chol, m, s.w_m.as_mut_slice());
    for j in 0..m {
        t.acc_used[j] = s.z_m[j] + s.w_m[j];
    }
    // damping of the uncovered directions only: τ_d = −L P̃_u L⁻¹ D q̇ with
    // P̃_u = P̃ − Σ_k min(1, ν_k f(ν_k)) v_k v_kᵀ (covered eigenvectors of H removed)
    s.damp_m.fill(0.0);
    if null_damping > 0.0 {
        for j in 0..m {
            s.e_m[j] = null_damping * dq[j];
        }
        forward_substitute(chol, m, s.e_m.as_mut_slice());
        for i in 0..m {
            let mut acc = 0.0;
            for j in 0..m {
                acc += s.p_tilde[(i, j)] * s.e_m[j];
            }
            s.w_m[i] = acc;
        }
        for k in 0..m {
            let g = (t.null_inertia_ratios[k].max(0.0) * s.f_m[k]).min(1.0);
            if g <= 0.0 {
                continue;
            }
            let mut c = 0.0;
            for i in 0..m {
                c += s.v_mm[(i, k)] * s.e_m[i];
            }
            for i in 0..m {
                s.w_m[i] -= g * c * s.v_mm[(i, k)];
            }
        }
        // τ_d = −L w
        for i in 0..m {
            let mut acc = 0.0;
            for k in 0..=i {
                acc += chol[(i, k)] * s.w_m[k];
            }
            s.damp_m[i] = -acc;
        }
    }
}

/// The null-space part of `model_acceleration` through the low rank of H: with C = P̃ G M_v^½
/// (m x n_rows), H = C Cᵀ, and Cᵀ C = U diag(ν) Uᵀ (n_rows x n_rows) has H's non-zero eigenvalues;
/// H's unit eigenvectors are C u_k / √ν_k. So w = Σ f(ν_k) v_k v_kᵀ b = C U diag(f(ν)/ν) Uᵀ Cᵀ b and
/// the covered part of the damping Σ min(1, ν f(ν)) v_k v_kᵀ e = C U diag(f(ν)) Uᵀ Cᵀ e (the two
/// coefficients are finite at ν = 0). Same result as the m x m decomposition of H, to round-off.
#[allow(clippy::too_many_arguments)]
fn null_space_low_rank(
    chol: &DMatrix<f64>,
    t: &mut Terms,
    s: &mut Scratch,
    points: &[VirtualPoint],
    mv_sqrt: &[DMatrix<f64>],
    dq: &[f64],
    null_damping: f64,
    nu0: f64,
    m: usize,
    nr: usize,
) {
    // K = P̃ G, C = K M_v^½ (block diagonal per point)
    for r in 0..nr {
        for i in 0..m {
            let mut acc = 0.0;
            for j in 0..m {
                acc += s.p_tilde[(i, j)] * s.g_mat[(j, r)];
            }
            s.k_mr[(i, r)] = acc;
        }
    }
    for (vp, sq) in points.iter().zip(mv_sqrt) {
        for a in 0..vp.rows {
            for i in 0..m {
                let mut acc = 0.0;
                for b in 0..vp.rows {
                    acc += s.k_mr[(i, vp.row + b)] * sq[(b, a)];
                }
                s.c_mr[(i, vp.row + a)] = acc;
            }
        }
    }
    // Cᵀ C = U diag(ν) Uᵀ
    for a in 0..nr {
        for b in 0..=a {
            let mut acc = 0.0;
            for i in 0..m {
                acc += s.c_mr[(i, a)] * s.c_mr[(i, b)];
            }
            s.s_rr[(a, b)] = acc;
            s.s_rr[(b, a)] = acc;
        }
    }
    if nr == 1 {
        s.nu_r[0] = s.s_rr[(0, 0)];
        s.u_rr[(0, 0)] = 1.0;
    } else {
        symmetric_eigen(&mut s.s_rr, nr, &mut s.u_rr, &mut s.nu_r);
    }
    // H's eigenvalues, decreasing: the ν (the largest m of them) and zeros
    t.null_inertia_ratios.fill(f64::NEG_INFINITY);
    for k in 0..nr {
        let nu = s.nu_r[k];
        if nu <= t.null_inertia_ratios[m - 1] {
            continue;
        }
        let mut i = m - 1;
        while i > 0 && t.null_inertia_ratios[i - 1] < nu {
            t.null_inertia_ratios[i] = t.null_inertia_ratios[i - 1];
            i -= 1;
        }
        t.null_inertia_ratios[i] = nu;
    }
    for x in t.null_inertia_ratios.iter_mut() {
        if *x == f64::NEG_INFINITY {
            *x = 0.0;
        }
    }
    // w = C U diag(f(ν)/ν) Uᵀ Cᵀ b, then q̈ = J̄ a + L⁻ᵀ w
    low_rank_apply(s, m, nr, |nu| damped_reciprocal_over(nu, nu0), Operand::B);
    backward_substitute_transposed(chol, m, s.w_m.as_mut_slice());
    for j in 0..m {
        t.acc_used[j] = s.z_m[j] + s.w_m[j];
    }
    // damping of the uncovered directions only: τ_d = −L (P̃ e − C U diag(f(ν)) Uᵀ Cᵀ e), e = L⁻¹ D q̇
    s.damp_m.fill(0.0);
    if null_damping > 0.0 {
        for j in 0..m {
            s.e_m[j] = null_damping * dq[j];
        }
        forward_substitute(chol, m, s.e_m.as_mut_slice());
        low_rank_apply(s, m, nr, |nu| damped_reciprocal(nu, nu0), Operand::E);
        for i in 0..m {
            let mut acc = -s.w_m[i];
            for j in 0..m {
                acc += s.p_tilde[(i, j)] * s.e_m[j];
            }
            s.b_m[i] = acc;
        }
        // τ_d = −L (P̃_u e)
        for i in 0..m {
            let mut acc = 0.0;
            for k in 0..=i {
                acc += chol[(i, k)] * s.b_m[k];
            }
            s.damp_m[i] = -acc;
        }
    }
}

/// Which m-vector `low_rank_apply` multiplies.
#[derive(Clone, Copy)]
enum Operand {
    B,
    E,
}

/// w_m = C U diag(g(ν)) Uᵀ Cᵀ x with x = b_m or e_m.
fn low_rank_apply(s: &mut Scratch, m: usize, nr: usize, g: impl Fn(f64) -> f64, x: Operand) {
    let xv = match x {
        Operand::B => &s.b_m,
        Operand::E => &s.e_m,
    };
    for r in 0..nr {
        let mut acc = 0.0;
        for i in 0..m {
            acc += s.c_mr[(i, r)] * xv[i];
        }
        s.y_r[r] = acc;
    }
    for k in 0..nr {
        let mut acc = 0.0;
        for r in 0..nr {
            acc += s.u_rr[(r, k)] * s.y_r[r];
        }
        s.z_r[k] = acc * g(s.nu_r[k]);
    }
    for r in 0..nr {
        let mut acc = 0.0;
        for k in 0..nr {
            acc += s.u_rr[(r, k)] * s.z_r[k];
        }
        s.y_r[r] = acc;
    }
    for i in 0..m {
        let mut acc = 0.0;
        for r in 0..nr {
            acc += s.c_mr[(i, r)] * s.y_r[r];
        }
        s.w_m[i] = acc;
    }
}

fn impedance_of(
    c: &super::config::ImpedanceConfig,
    n: usize,
) -> Result<Impedance, MultiPointError> {
    Ok(Impedance {
        inertia: c.inertia.to_matrix(n, "inertia")?,
        damping: c.damping.to_matrix(n, "damping")?,
        stiffness: c.stiffness.to_matrix(n, "stiffness")?,
    })
}

/// Sizes, symmetry and definiteness of a runtime impedance.
fn check_impedance(
    imp: &Impedance,
    n: usize,
    name: &str,
    inertia: Definiteness,
) -> Result<(), MultiPointError> {
    for (mat, part) in [
        (&imp.inertia, "inertia"),
        (&imp.damping, "damping"),
        (&imp.stiffness, "stiffness"),
    ] {
        if mat.shape() != (n, n) {
            return Err(MultiPointError::param(
                format!("{name}.{part}"),
                mat.shape(),
                format!("must be {n} x {n}"),
            ));
        }
    }
    check_symmetric_definite(&format!("{name}.inertia"), &imp.inertia, inertia)?;
    check_symmetric_definite(
        &format!("{name}.damping"),
        &imp.damping,
        Definiteness::SemiPositive,
    )?;
    check_symmetric_definite(
        &format!("{name}.stiffness"),
        &imp.stiffness,
        Definiteness::SemiPositive,
    )
}
