//! Multi-point impedance control (Tsuji, Jazidie, Kaneko & Nagamachi, ICARCV '94).
//!
//! A redundant arm (m joints, end-effector task dimension l) gets the target end-effector
//! impedance M_e dẌ + B_e dẊ + K_e dX = F_e (eq. 2) as the first task and, as a sub-task
//! filtered through the dynamically consistent projector, target impedances of points on its
//! links ("virtual end points", eq. 14). The plant is M q̈ + h = τ + Jᵀ F_e + J_vᵀ F_v (eq. 12).
//!
//! # The law as implemented
//! τ = τ_effector + τ_comp + τ_add − (J̄J)ᵀ g_ext (eqs. 3, 13), with
//! - τ_effector = Jᵀ[Λ(Ẍ_d − M_e⁻¹(B_e dẊ + K_e dX) − J̇q̇) − (I − Λ M_e⁻¹) F_e] (eq. 4),
//! - τ_comp = C(q, q̇) q̇ + g(q) from the dynamics core (eq. 5),
//! - J̄ = M⁻¹ Jᵀ Λ, N = I − Jᵀ J̄ᵀ (eqs. 6-9); N Jᵀ = 0 (eq. 17) and J M⁻¹ N = 0,
//! - τ_add = N(−J_vᵀ(M_v dẌ_v + B_v dẊ_v + K_v dX_v) + M q̈) (eq. 16) + an optional null-space
//!   joint damping D = `null_space_damping` (0 in the paper): −N D q̇ with the input and filtered
//!   sources; with the model source it is restricted to the null-space directions no virtual row
//!   covers (−L P̃_u L⁻¹ D q̇, P̃_u = P̃ minus the covered eigenvectors of H below), so it never
//!   perturbs a realised virtual impedance,
//! - g_ext = Σ J_ptᵀ fᵢ + J6ᵀ h_u: the whole measured force on each virtual point plus the part of
//!   the end-effector wrench outside the task directions. With only task-direction forces this is
//!   the paper's J_vᵀ F_v^ext; with more, the end effector is still shielded from all of it.
//!
//! The closed loop is then M q̈ = τ_e + Jᵀ F_e + N[(M − J_vᵀ M_v J_v) q̂̈ − J_vᵀ r₀ − D q̇ + g_ext]
//! where q̂̈ is the acceleration the law was given and r₀ collects the rest of eq. 14. Whatever
//! q̂̈ is, J M⁻¹ N = 0 gives eq. 2 exactly: the sub-task never touches the end-effector
//! impedance. Eq. 18 holds with residual N J_vᵀ(M_v dẌ_v + B_v dẊ_v + K_v dX_v − F_v) =
//! N (M − J_vᵀ M_v J_v)(q̂̈ − q̈) (+ N g_u, the force outside the modelled rows): it holds only when
//! q̂̈ is the acceleration of the same instant. The paper's derivation assumes exactly that (an
//! algebraic loop). The implementation offers three `AccelerationSource`s:
//! - `input`: q̂̈ = the plant's q̈ input; from a co-simulation this is the previous step's.
//! - `filtered`: q̂̈ = backward difference of q̇ through 1/(T s + 1), T = 1/(2π f_c).
//! - `model`: solves the loop with the model. J q̈ = a is known from eq. 2; the null part
//!   q̈ = J̄ a + L⁻ᵀ w (M = L Lᵀ) satisfies eq. 18 iff H w = b with H = P̃ (L⁻¹ J_vᵀ M_v J_v L⁻ᵀ) P̃,
//!   P̃ = L⁻¹ N L (symmetric). H's eigenvalues ν are virtual-to-arm inertia ratios of the
//!   null-space directions. Where ν = 0 (M_v singular, or fewer virtual rows than null-space
//!   dimensions: the redundant case) eq. 16 with the true q̈ has no unique solution — the paper's
//!   law removes the arm's inertia there and puts none back. The implementation takes the
//!   smoothly damped pseudo-inverse of H (threshold `numerics.min_null_inertia_ratio`), i.e.
//!   w = 0 there: N M q̂̈ then cancels nothing in those directions and they keep the arm's own
//!   inertia, driven by B_v, K_v and the external forces. Elsewhere eq. 18 holds exactly.
//!
//! With delayed or filtered accelerations the null-space inertia shaping M → J_vᵀ M_v J_v
//! becomes a high-gain loop around the acceleration estimate: with one null direction of arm
//! inertia m_n, virtual inertia μ, stiffness k, damping b and an estimate lag T, the
//! characteristic polynomial is m_n T s³ + (μ + T b) s² + (b + T k) s + k, stable only while
//! (μ + T b)(b + T k) > m_n T k. For the paper's example (ν = μ/m_n = 0.036) this continuous-time
//! estimate allows a lag of ≈ 1.8 ms; measured at Δt = 1 ms (tests): the one-period-old plant q̈
//! is stable (3.0 mm of joint-3 y error against 10 µm with the model source), the filtered source
//! is stable at 250 Hz and above and unstable at 200 Hz and below (the discrete filter and hold lag
//! more than the estimate assumes). The default is therefore `model`.
//!
//! # Conditioning of Λ
//! The eigenvalues μᵢ of Ā = M_e^½ (J M⁻¹ Jᵀ) M_e^½ (computed every step) are the
//! ratios of the target inertia to the arm's apparent inertia along each principal direction;
//! 1/μᵢ is also the gain the measured force gets in eq. 4 through Λ M_e⁻¹. Λ = M_e^½ Ā⁻¹ M_e^½
//! is exact while μᵢ ≥ μ₀ = 1/`numerics.max_inertia_ratio` (default 1e3) (then Λ = (J M⁻¹ Jᵀ)⁻¹ by
//! Cholesky, the μᵢ alone by Householder-QL); below (eigenvectors by Jacobi), 1/μ is replaced
//! by μ/(μ² + μ₀²(1 − μ²/μ₀²)²) (C¹, zero at μ = 0), `near_singular` is raised and
//! `singularity_measure` = min μ. In that band J J̄ ≠ I: the end-effector impedance is relaxed
//! along the near-singular direction only.
//!
//! # Theorem 1
//! Rows of J_c = [J_v; J] are normalised (units differ), singular values come from one-sided
//! Jacobi (started from the previous step's right rotation, kept in the saved state) or, with
//! two or three of them and σ_min ≥ 10^-1.5 σ_max, from the eigenvalues of the 2 x 2 or 3 x 3 Gram
//! matrix in closed form (absolute error a few ε σ_max²/σ_min, below 10⁻¹³ σ_max there), and the rank
//! counts σ > `numerics.rank_tolerance` × σ_max (default 1e-6). Virtual rows whose M_v, B_v, K_v
//! rows are all zero are left out: they contribute nothing to τ_add (the paper's
//! M_v = diag(0, 0.2) point is a one-row point). Classes: Redundant (full row rank, rows < m),
//! NonSingular (square, full rank), OverConstrained (full column rank, rows > m),
//! Singular (rank < min(rows, m)); a change is returned as an event.
//!
//! # Task coordinates
//! Cartesian: X = S p with orthonormal world directions S. Polar about c in the world x-y plane:
//! X = (φ, r), φ = atan2(y − c_y, x − c_x) unwrapped by taking, each step, the representative
//! nearest the previous φ (on the first step: nearest the desired φ); r = |X − c|.
//! J_task = J_p J, J̇_task q̇ = J_p J̇q̇ + J̇_p Ẋ, F_polar = J_p⁻ᵀ F_cart (same power:
//! F_cart = J_pᵀ F_polar), i.e. (moment about c, radial force). Pose (l = 6): X = (p, R) of the
//! end-effector frame, J the 6 x m frame Jacobian [linear; angular], dX = [p − p_d; log(R R_dᵀ)]
//! (world rotation vector), dẊ = [ṗ − ṗ_d; ω − ω_d], F_e the measured wrench [f; μ]; desired
//! orientations (inputs, hold) are world rotation vectors. The law imposes eq. 2 on these
//! quantities exactly; as d/dt log(R R_dᵀ) = ω − ω_d only to first order, the orientation part
//! is a linear second-order system in the small-error limit.
//!
//! # Built-in trajectory
//! Eq. 19 is garbled in print; the intended one, used here, is the quintic φ_d(t) = φ₀ +
//! 2π(10 s³ − 15 s⁴ + 6 s⁵), s = t/t_f, which goes from φ₀ to φ₀ + 2π with zero velocity and
//! acceleration at both ends; r_d = radius.
//!
//! # Faults (issue 7)
//! Non-finite inputs, q beyond the URDF limits by `limits.joint_position_margin`, q̇ beyond
//! `limits.joint_velocity_factor` × the URDF velocity limit, or a numerical failure: the last
//! valid torque is held for `fault.hold_periods`, then ramped over `fault.ramp_periods` to
//! g(q) − D q̇; the fault is reported once as an event and as `Outputs::fault` while it lasts;
//! the law resumes on the first valid step (the acceleration filter restarts). Inputs of the
//! wrong length are the fault `InputSize`.
//!
//! # Use
//! ```no_run
//! use tandem::control::multi_point::*;
//! let cfg = MultiPointConfig::from_file("configs/MultiPointImpedance.toml".as_ref()).unwrap();
//! let mut ctrl = MultiPointController::new(&cfg, ".".as_ref()).unwrap(); // URDF path relative to "."
//! let (mut inp, mut out) = (Inputs::new(&ctrl), Outputs::new(&ctrl));
//! inp.q.copy_from_slice(cfg.initial_posture.as_deref().unwrap());
//! ctrl.step(&inp, &mut out); // out.tau, out.dx, out.dx_v, out.rank_class, out.events, ...
//! let mut state = Vec::new();
//! ctrl.save_state(&mut state);
//! ctrl.load_state(&state).unwrap();
//! ```

pub mod actuation;
mod bounds;
pub mod config;
pub mod controller;
mod kernel;
pub mod linalg;
mod pipeline;
mod sensing;
mod small;
mod state;
pub mod task;

pub use actuation::{
    ActuationState, EXIT_PERIODS, Latch, STATUS_EFFECTOR_UNMET, STATUS_FAULT, STATUS_JC_RANK_LOSS,
    STATUS_NEAR_SINGULAR, STATUS_SATURATED, STATUS_SUBTASK_REDUCED,
};
pub use config::{
    AccelerationSource, ControlMode, DirectionSpec, EndEffectorTrajectory, FaultConfig,
    ForceInputConfig, ImpedanceConfig, LimitsConfig, MatrixSpec, MultiPointConfig, MultiPointError,
    NumericsConfig, ObserverConfig, PointConfig, TaskConfig, TrajectoryConfig, VirtualPointConfig,
    VirtualTrajectory,
};
pub use controller::{
    ControllerEvent, Events, FaultCode, FaultInfo, Impedance, Inputs, MAX_EVENTS,
    MultiPointController, Outputs, RankClass, Terms, VirtualPoint,
};
pub use task::{PolarMap, paper_circle, polar_map, rotation_exp, rotation_log, unwrap_near};
