//! Object impedance (eqs. 20-23) and internal-force impedance (eqs. 26-28), integrated once per
//! control period to produce the reference trajectories (eqs. 24, 28).
//!
//! Both are written in displacement form about the desired frame Σ_d, with the reference frame
//! Σ_r as the unknown:
//! - translation: z = Δp_dr = p_d − p_r (world), `M z̈ + D ż + K z = u_p`;
//! - rotation: Q_dr = Q_r⁻¹ * Q_d (ε referred to Σ_r) and Δω = Δʳω_dr = R_rᵀ(ω_d − ω_r), with
//!   `M Δω̇ + D Δω + K' ε_dr = u_ε` and the propagation rule (36), ε̇_dr = ½ E(η_dr, ε_dr) Δω;
//!   Δω̇ is the time derivative of Δω.
//!
//! **Integration scheme.** The inputs are held over the period (zero-order hold, the latest
//! sample), and the state is advanced from t_{n−1} to t_n before the reference at t_n is formed,
//! so a force measured at t_n already moves the reference at t_n.
//! - Translation is linear with constant coefficients: it is integrated *exactly* with the
//!   transition matrix of [z; ż], precomputed by a 9x9 matrix exponential whenever the
//!   parameters change (no per-step error for a held input).
//! - Rotation is integrated in the rotation vector φ (φ = log(Q_dr) at the start of the step,
//!   then advanced by ∫Δω) with the same exact transition for the linear part
//!   M φ̈ + D φ̇ + K φ; the nonlinear remainder r = K'ε − Kφ (zero to first order, γ(sin ϑ − ϑ)
//!   about an eigen-axis) enters as an input held over the step, averaged by one Heun
//!   (predictor-corrector) pass between its values at the start and at the predicted end. The
//!   increment of φ is applied to Q_dr with the exponential map (left product, since Δω is
//!   referred to Σ_r), and Q_dr is renormalised. The scheme is exact in the small-angle limit,
//!   second order at large angles, and its linear part is unconditionally stable for any
//!   mass/damping ratio (errors measured in the tests against a fine reference integration).

use super::motion::Motion;
use super::orientation::{Quaternion, elastic_moment};
use crate::dynamics::spatial::{Mat3, Vec3, Vec6};
use nalgebra::SMatrix;

/// Mass (inertia), damping and stiffness of a 3-DOF impedance, each symmetric positive
/// definite (3x3): kg, N.s/m, N/m for translation; kg.m², N.m.s/rad, N.m/rad for rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impedance3 {
    pub mass: Mat3,
    pub damping: Mat3,
    pub stiffness: Mat3,
}

/// Exact zero-order-hold discretisation of M ẍ + D ẋ + K x = u over one period.
///
/// Φ and Γ are kept as plain column arrays: their products are written out column by column
/// (the order nalgebra's matrix-vector product sums in), which the compiler maps onto packed
/// pairs of rows; the generic 6x6 product cost about twice as many instructions.
#[derive(Clone, Copy, Debug)]
pub struct ZohDiscretisation {
    /// columns of the state transition e^{A dt} of [x; ẋ], (6x6)
    phi: [[f64; 6]; 6],
    /// columns of the input matrix ∫₀^dt e^{A s} ds B of a held u, (6x3)
    gamma: [[f64; 6]; 3],
    /// M⁻¹ (3x3)
    m_inv: Mat3,
    damping: Mat3,
    stiffness: Mat3,
    /// M, D and K diagonal, so every axis is a separate second-order system: Φ couples only xᵢ
    /// and ẋᵢ, Γ maps uᵢ alone, and the products skip the exact zeros (same sums of the remaining
    /// terms in the same order, so the same values)
    decoupled: bool,
}

/// Off-diagonal entries all exactly zero.
fn is_diagonal(m: &Mat3) -> bool {
    (0..3).all(|i| (0..3).all(|j| i == j || m[(i, j)] == 0.0))
}

/// y = Σⱼ cⱼ xⱼ over the columns cⱼ, summed in column order (6).
#[inline(always)]
fn combine<const C: usize>(cols: &[[f64; 6]; C], x: &[f64; C]) -> [f64; 6] {
    let mut y = [0.0; 6];
    for (i, v) in y.iter_mut().enumerate() {
        *v = cols[0][i] * x[0];
    }
    for j in 1..C {
        for (i, v) in y.iter_mut().enumerate() {
            *v += cols[j][i] * x[j];
        }
    }
    y
}

impl ZohDiscretisation {
    /// A = [0 I; −M⁻¹K −M⁻¹D], B = [0; M⁻¹]; [Φ Γ; 0 I] = exp([A B; 0 0] dt). `None` if M is singular.
    pub fn new(imp: &Impedance3, dt: f64) -> Option<Self> {
        let m_inv = imp.mass.try_inverse()?;
        let mut aug = SMatrix::<f64, 9, 9>::zeros();
        aug.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(Mat3::identity() * dt));
        aug.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(-(m_inv * imp.stiffness) * dt));
        aug.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(-(m_inv * imp.damping) * dt));
        aug.fixed_view_mut::<3, 3>(3, 6).copy_from(&(m_inv * dt));
        let e = if dt == 0.0 {
            SMatrix::<f64, 9, 9>::identity()
        } else {
            aug.exp()
        };
        if e.fixed_view::<6, 9>(0, 0).iter().any(|x| !x.is_finite()) {
            return None;
        }
        let mut phi = [[0.0; 6]; 6];
        let mut gamma = [[0.0; 6]; 3];
        for (j, c) in phi.iter_mut().enumerate() {
            for (i, v) in c.iter_mut().enumerate() {
                *v = e[(i, j)];
            }
        }
        for (j, c) in gamma.iter_mut().enumerate() {
            for (i, v) in c.iter_mut().enumerate() {
                *v = e[(i, 6 + j)];
            }
        }
        // the exponential of a per-axis block matrix keeps the other entries exactly zero; checked
        // rather than assumed
        let axis_pair = |i: usize, j: usize| i % 3 == j % 3;
        let decoupled = is_diagonal(&m_inv)
            && is_diagonal(&imp.damping)
            && is_diagonal(&imp.stiffness)
            && (0..6).all(|j| (0..6).all(|i| axis_pair(i, j) || phi[j][i] == 0.0))
            && (0..3).all(|j| (0..6).all(|i| axis_pair(i, j) || gamma[j][i] == 0.0));
        Some(Self {
            phi,
            gamma,
            m_inv,
            damping: imp.damping,
            stiffness: imp.stiffness,
            decoupled,
        })
    }

    /// Whether M, D and K are diagonal and the products take the per-axis form.
    pub fn is_decoupled(&self) -> bool {
        self.decoupled
    }

    /// The same discretisation with the full 6 x 6 and 3 x 3 products (a reference for the
    /// per-axis form).
    #[doc(hidden)]
    pub fn with_full_products(mut self) -> Self {
        self.decoupled = false;
        self
    }

    /// [x; ẋ](t + dt) = Φ [x; ẋ](t) + Γ u.
    #[inline]
    pub fn step(&self, x: &Vec3, dx: &Vec3, u: &Vec3) -> (Vec3, Vec3) {
        self.forced(&self.free(x, dx), u)
    }

    /// Φ [x; ẋ]: the unforced part of `step`, shared by steps from one state with different inputs (6).
    #[inline]
    pub fn free(&self, x: &Vec3, dx: &Vec3) -> [f64; 6] {
        let p = &self.phi;
        if self.decoupled {
            let (x, dx) = ([x.x, x.y, x.z], [dx.x, dx.y, dx.z]);
            return std::array::from_fn(|i| {
                let a = i % 3;
                p[a][i] * x[a] + p[a + 3][i] * dx[a]
            });
        }
        combine(p, &[x.x, x.y, x.z, dx.x, dx.y, dx.z])
    }

    /// Γ u (6).
    #[inline(always)]
    fn input(&self, u: &Vec3) -> [f64; 6] {
        if self.decoupled {
            let u = [u.x, u.y, u.z];
            return std::array::from_fn(|i| self.gamma[i % 3][i] * u[i % 3]);
        }
        combine(&self.gamma, &[u.x, u.y, u.z])
    }

    /// [x; ẋ](t + dt) = `free` + Γ u.
    #[inline]
    pub fn forced(&self, free: &[f64; 6], u: &Vec3) -> (Vec3, Vec3) {
        let g = self.input(u);
        let n: [f64; 6] = std::array::from_fn(|i| free[i] + g[i]);
        (Vec3::new(n[0], n[1], n[2]), Vec3::new(n[3], n[4], n[5]))
    }

    /// x(t + dt) alone: the first three rows of `forced` (3).
    #[inline]
    pub fn forced_position(&self, free: &[f64; 6], u: &Vec3) -> Vec3 {
        let g = &self.gamma;
        if self.decoupled {
            return Vec3::new(
                free[0] + g[0][0] * u.x,
                free[1] + g[1][1] * u.y,
                free[2] + g[2][2] * u.z,
            );
        }
        let row = |i: usize| free[i] + (g[0][i] * u.x + g[1][i] * u.y + g[2][i] * u.z);
        Vec3::new(row(0), row(1), row(2))
    }

    /// ẍ = M⁻¹ (u − D ẋ − K x).
    #[inline]
    pub fn acceleration(&self, x: &Vec3, dx: &Vec3, u: &Vec3) -> Vec3 {
        if self.decoupled {
            let (m, d, k) = (&self.m_inv, &self.damping, &self.stiffness);
            return Vec3::from_fn(|i, _| m[(i, i)] * (u[i] - d[(i, i)] * dx[i] - k[(i, i)] * x[i]));
        }
        self.m_inv * (u - self.damping * dx - self.stiffness * x)
    }

    /// ẍ = M⁻¹ (u − D ẋ − s) for a given elastic force s.
    #[inline]
    pub fn acceleration_with_spring(&self, dx: &Vec3, spring: &Vec3, u: &Vec3) -> Vec3 {
        if self.decoupled {
            let (m, d) = (&self.m_inv, &self.damping);
            return Vec3::from_fn(|i, _| m[(i, i)] * (u[i] - d[(i, i)] * dx[i] - spring[i]));
        }
        self.m_inv * (u - self.damping * dx - spring)
    }
}

/// Displacement of the reference frame Σ_r from the desired frame Σ_d, and its rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpedanceState {
    /// Δp_dr = p_d − p_r, world frame, m (3)
    pub dp: Vec3,
    /// Δṗ_dr, m/s (3)
    pub dp_dot: Vec3,
    /// Δp̈_dr, m/s² (3)
    pub dp_ddot: Vec3,
    /// Q_dr = Q_r⁻¹ * Q_d, vector part referred to Σ_r
    pub q_dr: Quaternion,
    /// Δʳω_dr = R_rᵀ(ω_d − ω_r), rad/s (3)
    pub dw: Vec3,
    /// d/dt Δʳω_dr, rad/s² (3)
    pub dw_dot: Vec3,
}

impl ImpedanceState {
    /// Projects the state into `limits`: a displacement beyond its bound is scaled back onto it and
    /// loses the outward part of its rate, a rate beyond its bound is scaled back. Returns whether
    /// a bound acted.
    pub fn clamp(&mut self, limits: &DisplacementLimits) -> bool {
        let mut acted = false;
        let n = self.dp.norm();
        if n > limits.position {
            let u = self.dp / n;
            self.dp = u * limits.position;
            let out = self.dp_dot.dot(&u);
            if out > 0.0 {
                self.dp_dot -= u * out;
            }
            acted = true;
        }
        let v = self.dp_dot.norm();
        if v > limits.velocity {
            self.dp_dot *= limits.velocity / v;
            acted = true;
        }
        // the rotation the short way (Q and −Q are one rotation; the state keeps its sign)
        let (eta, s) = (self.q_dr.eta, self.q_dr.eps.norm());
        let angle = 2.0 * s.atan2(eta.abs());
        if angle > limits.angle {
            let axis = self.q_dr.eps / s;
            let (sin, cos) = (0.5 * limits.angle).sin_cos();
            let sign = if eta < 0.0 { -1.0 } else { 1.0 };
            self.q_dr = Quaternion::new(sign * cos, axis * sin);
            // the direction in which the short-way angle grows
            let u = axis * sign;
            let out = self.dw.dot(&u);
            if out > 0.0 {
                self.dw -= u * out;
            }
            acted = true;
        }
        let w = self.dw.norm();
        if w > limits.angular_velocity {
            self.dw *= limits.angular_velocity / w;
            acted = true;
        }
        acted
    }
}

impl Default for ImpedanceState {
    fn default() -> Self {
        let z = Vec3::zeros();
        Self {
            dp: z,
            dp_dot: z,
            dp_ddot: z,
            q_dr: Quaternion::IDENTITY,
            dw: z,
            dw_dot: z,
        }
    }
}

/// Bounds on an impedance's displacement of Σ_r from Σ_d and on its rates (∞ = none): whatever
/// the measured wrench (a sensor tare error, a stuck contact), the reference stays within them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplacementLimits {
    /// largest |Δp_dr|, m
    pub position: f64,
    /// largest |Δṗ_dr|, m/s
    pub velocity: f64,
    /// largest rotation angle of Q_dr, rad
    pub angle: f64,
    /// largest |Δʳω_dr|, rad/s
    pub angular_velocity: f64,
}

impl DisplacementLimits {
    pub const NONE: Self = Self {
        position: f64::INFINITY,
        velocity: f64::INFINITY,
        angle: f64::INFINITY,
        angular_velocity: f64::INFINITY,
    };
}

/// A 6-DOF impedance in displacement form (eqs. 14-15 with Σ_d given and Σ_r unknown).
#[derive(Clone, Debug)]
pub struct SixDofImpedance {
    translational: Impedance3,
    rotational: Impedance3,
    zoh_t: ZohDiscretisation,
    zoh_r: ZohDiscretisation,
    pub state: ImpedanceState,
    /// bounds applied after every `advance`
    pub limits: DisplacementLimits,
    /// a bound acted at the last `advance`
    pub limited: bool,
    /// K'ε_dr at the Q_dr whose bits are `spring_at` (a step starts from the state at which the
    /// last one set the accelerations, so its first K'ε is that one), referred to Σ_r (3)
    spring: Vec3,
    /// bits of the Q_dr of `spring` (none after construction or new parameters)
    spring_at: Option<[u64; 4]>,
}

/// The bits of Q, the key of the elastic-moment cache.
#[inline]
fn quat_bits(q: &Quaternion) -> [u64; 4] {
    [
        q.eta.to_bits(),
        q.eps.x.to_bits(),
        q.eps.y.to_bits(),
        q.eps.z.to_bits(),
    ]
}

impl SixDofImpedance {
    /// Discretises both parts for the period `dt`; `None` if a mass matrix is singular.
    pub fn new(translational: Impedance3, rotational: Impedance3, dt: f64) -> Option<Self> {
        Some(Self {
            zoh_t: ZohDiscretisation::new(&translational, dt)?,
            zoh_r: ZohDiscretisation::new(&rotational, dt)?,
            translational,
            rotational,
            state: ImpedanceState::default(),
            limits: DisplacementLimits::NONE,
            limited: false,
            spring: Vec3::zeros(),
            spring_at: None,
        })
    }

    /// New parameters, keeping the state.
    pub fn set_params(
        &mut self,
        translational: Impedance3,
        rotational: Impedance3,
        dt: f64,
    ) -> Option<()> {
        let zoh_t = ZohDiscretisation::new(&translational, dt)?;
        let zoh_r = ZohDiscretisation::new(&rotational, dt)?;
        *self = Self {
            zoh_t,
            zoh_r,
            translational,
            rotational,
            state: self.state,
            limits: self.limits,
            limited: self.limited,
            spring: Vec3::zeros(),
            spring_at: None,
        };
        Some(())
    }

    pub fn translational(&self) -> &Impedance3 {
        &self.translational
    }

    pub fn rotational(&self) -> &Impedance3 {
        &self.rotational
    }

    pub fn reset(&mut self) {
        self.state = ImpedanceState::default();
    }

    /// Advances M z̈ + D ż + K z = u_p and M Δω̇ + D Δω + K'ε_dr = u_ε (u_ε referred to Σ_r)
    /// over one period with held inputs, then sets the accelerations at the new state.
    pub fn advance(&mut self, u_p: &Vec3, u_eps: &Vec3) {
        let spring0 = self.elastic_at_state();
        let s = &mut self.state;
        let (dp, dp_dot) = self.zoh_t.step(&s.dp, &s.dp_dot, u_p);
        s.dp = dp;
        s.dp_dot = dp_dot;
        // rotation: exact transition of the linear part in φ, Heun (trapezoidal) average of the
        // nonlinear remainder r = K'ε − Kφ over the step
        let k = &self.rotational.stiffness;
        let phi = s.q_dr.to_rotation_vector();
        // predictor and corrector start from one state: Φ [φ; Δω] once, the predictor's Δω unused
        let free = self.zoh_r.free(&phi, &s.dw);
        let r0 = spring0 - k * phi;
        let phi_pred = self.zoh_r.forced_position(&free, &(u_eps - r0));
        let q_pred = Quaternion::from_rotation_vector(&(phi_pred - phi))
            .mul(&s.q_dr)
            .renormalized();
        let r1 = elastic_moment(&q_pred, k) - k * phi_pred;
        let (phi_new, dw) = self.zoh_r.forced(&free, &(u_eps - (r0 + r1) * 0.5));
        s.q_dr = Quaternion::from_rotation_vector(&(phi_new - phi))
            .mul(&s.q_dr)
            .renormalized();
        s.dw = dw;
        self.limited = self.state.clamp(&self.limits);
        self.refresh_accelerations(u_p, u_eps);
    }

    /// z̈ = M⁻¹(u_p − D ż − K z), Δω̇ = M⁻¹(u_ε − D Δω − K'ε_dr) at the current state.
    pub fn refresh_accelerations(&mut self, u_p: &Vec3, u_eps: &Vec3) {
        let spring = self.elastic_at_state();
        let s = &mut self.state;
        s.dp_ddot = self.zoh_t.acceleration(&s.dp, &s.dp_dot, u_p);
        s.dw_dot = self.zoh_r.acceleration_with_spring(&s.dw, &spring, u_eps);
    }

    /// K'ε_dr at the current Q_dr, from the cache when Q_dr is bit-identical to its key (3).
    #[inline]
    fn elastic_at_state(&mut self) -> Vec3 {
        let bits = quat_bits(&self.state.q_dr);
        if self.spring_at != Some(bits) {
            self.spring = elastic_moment(&self.state.q_dr, &self.rotational.stiffness);
            self.spring_at = Some(bits);
        }
        self.spring
    }

    /// Sets the displacement so that the reference coincides with `actual` (pose and twist) for
    /// the desired motion `desired` (bumpless start or recovery); the accelerations are set by
    /// the next `advance`/`refresh_accelerations`.
    pub fn start_at(&mut self, desired: &Motion, actual: &Motion) {
        let s = &mut self.state;
        s.dp = desired.pos - actual.pos;
        s.dp_dot = desired.lin_vel - actual.lin_vel;
        s.dp_ddot = Vec3::zeros();
        s.q_dr = actual.quat.relative_to_self(&desired.quat);
        s.dw = actual.quat.to_rotation_matrix().transpose() * (desired.ang_vel - actual.ang_vel);
        s.dw_dot = Vec3::zeros();
    }

    /// Reference orientation Q_r = Q_d * Q_dr⁻¹ for the desired orientation Q_d.
    #[inline]
    pub fn reference_orientation(&self, q_d: &Quaternion) -> Quaternion {
        q_d.mul(&self.state.q_dr.inverse())
    }

    /// Σ_r from Σ_d and the displacement: p_r = p_d − z, ṗ_r = ṗ_d − ż, p̈_r = p̈_d − z̈,
    /// Q_r = Q_d * Q_dr⁻¹, ω_r = ω_d − R_r Δω, ω̇_r = ω̇_d − R_r Δω̇ − ω_r × (R_r Δω).
    pub fn reference(&self, desired: &Motion) -> (Motion, Mat3) {
        let s = &self.state;
        let quat = self.reference_orientation(&desired.quat);
        let r_r = quat.to_rotation_matrix();
        let dw_world = r_r * s.dw;
        let ang_vel = desired.ang_vel - dw_world;
        let motion = Motion {
            pos: desired.pos - s.dp,
            quat,
            lin_vel: desired.lin_vel - s.dp_dot,
            ang_vel,
            lin_acc: desired.lin_acc - s.dp_ddot,
            ang_acc: desired.ang_acc - r_r * s.dw_dot - ang_vel.cross(&dw_world),
        };
        (motion, r_r)
    }
}

/// Parameters of the object impedance (eqs. 20-23): mass α_p m_e, inertia α_ε J_e, D_pe, K_pe,
/// D_εe, K_εe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectImpedanceParams {
    /// object mass m_e, kg
    pub mass: f64,
    /// object inertia J_e about its origin (centre of mass), object frame, kg.m² (3x3)
    pub inertia: Mat3,
    /// mass scaling α_p > 1
    pub alpha_p: f64,
    /// inertia scaling α_ε > 1
    pub alpha_eps: f64,
    /// translational damping D_pe, N.s/m (3x3)
    pub damping_p: Mat3,
    /// translational stiffness K_pe, N/m (3x3)
    pub stiffness_p: Mat3,
    /// rotational damping D_εe, N.m.s/rad (3x3)
    pub damping_eps: Mat3,
    /// rotational stiffness K_εe, N.m/rad (3x3)
    pub stiffness_eps: Mat3,
}

/// Object impedance: produces the object reference Σ_er from the desired Σ_ed and the measured
/// object wrench h_e (eq. 24).
///
/// **Discrete form of eqs. (20)-(21).** With z = p_ed − p_er, eq. (20) reads
/// (α_p − 1) m_e z̈ + D ż + K z = f_e + m_e g − m_e p̈_ed; adding m_e z̈ to both sides gives the
/// equivalent α_p m_e z̈ + D ż + K z = f_e + m_e g − m_e p̈_er, i.e. the target impedance (22)
/// driven by the environment force estimated from the measured wrench and the object model. In
/// continuous time the two are identical. Sampled, they are not: the wrench measured at t_n
/// contains the object's inertial force m_e p̈_e, which follows the reference acceleration
/// *commanded at t_{n−1}*. Solving eq. (20) literally at t_n feeds that back with gain
/// −1/(α_p − 1) per period — unstable for α_p < 2. This module therefore integrates the
/// equivalent form with p̈_er of the previous period (the acceleration that produced the measured
/// inertial force), which is exact under perfect tracking and has no such loop. Likewise eq. (21)
/// is integrated as α_ε J_e Δω̇ + D Δω + K'ε = ʳμ_e − (J_e Ω̇_er + Ω × J_e Ω) − α_ε J_e S(Ω) Δω,
/// with Ω = ʳω_er and Ω̇_er of the previous period (the last term comes from Δω̇ being the derivative
/// of the relative velocity in the rotating frame Σ_er).
#[derive(Clone, Debug)]
pub struct ObjectImpedance {
    params: ObjectImpedanceParams,
    pub imp: SixDofImpedance,
    /// reference acceleration p̈_er of the previous period, world, m/s² (3)
    pub prev_lin_acc: Vec3,
    /// reference angular acceleration ω̇_er of the previous period, world, rad/s² (3)
    pub prev_ang_acc: Vec3,
    /// the previous-period accelerations hold a value
    pub has_prev: bool,
}

impl ObjectImpedance {
    /// Target impedance masses α_p m_e I and α_ε J_e, discretised for `dt`.
    pub fn new(params: ObjectImpedanceParams, dt: f64) -> Option<Self> {
        let (t, r) = Self::matrices(&params);
        Some(Self {
            params,
            imp: SixDofImpedance::new(t, r, dt)?,
            prev_lin_acc: Vec3::zeros(),
            prev_ang_acc: Vec3::zeros(),
            has_prev: false,
        })
    }

    fn matrices(p: &ObjectImpedanceParams) -> (Impedance3, Impedance3) {
        (
            Impedance3 {
                mass: Mat3::identity() * (p.alpha_p * p.mass),
                damping: p.damping_p,
                stiffness: p.stiffness_p,
            },
            Impedance3 {
                mass: p.inertia * p.alpha_eps,
                damping: p.damping_eps,
                stiffness: p.stiffness_eps,
            },
        )
    }

    pub fn params(&self) -> &ObjectImpedanceParams {
        &self.params
    }

    pub fn set_params(&mut self, params: ObjectImpedanceParams, dt: f64) -> Option<()> {
        let (t, r) = Self::matrices(&params);
        self.imp.set_params(t, r, dt)?;
        self.params = params;
        Some(())
    }

    /// Back to zero displacement and no previous accelerations.
    pub fn reset(&mut self) {
        self.imp.reset();
        self.has_prev = false;
        self.prev_lin_acc = Vec3::zeros();
        self.prev_ang_acc = Vec3::zeros();
    }

    /// Inputs of the discrete form of eqs. (20)-(21) (see the type documentation):
    /// u_p = f_e + m_e g − m_e p̈_er⁻ and u_ε = ʳμ_e − J_e Ω̇⁻ − Ω × J_e Ω − α_ε J_e (Ω × Δω), with
    /// ʳ(·) = R_erᵀ(·), Ω = ʳω_er at the current state and ⁻ the previous period (the desired
    /// accelerations at the first call). `h_e` is the wrench the arms apply to the object about
    /// its origin, world frame; `gravity` is the acceleration g, m/s².
    pub fn inputs(&self, desired: &Motion, h_e: &Vec6, gravity: &Vec3) -> (Vec3, Vec3) {
        let p = &self.params;
        let f_e = Vec3::new(h_e[0], h_e[1], h_e[2]);
        let mu_e = Vec3::new(h_e[3], h_e[4], h_e[5]);
        let (lin_acc, ang_acc) = if self.has_prev {
            (self.prev_lin_acc, self.prev_ang_acc)
        } else {
            (desired.lin_acc, desired.ang_acc)
        };
        let u_p = f_e + gravity * p.mass - lin_acc * p.mass;
        let r_r = self
            .imp
            .reference_orientation(&desired.quat)
            .to_rotation_matrix();
        let rt = r_r.transpose();
        let dw = self.imp.state.dw;
        let omega_r = rt * desired.ang_vel - dw;
        let j = &p.inertia;
        let u_eps = rt * mu_e
            - j * (rt * ang_acc)
            - omega_r.cross(&(j * omega_r))
            - j * omega_r.cross(&dw) * p.alpha_eps;
        (u_p, u_eps)
    }

    /// One period of eqs. (20)-(21) (or, with `advance = false`, only the accelerations at the
    /// current state); returns the object reference Σ_er (eq. 24) and R_er.
    pub fn update(
        &mut self,
        desired: &Motion,
        h_e: &Vec6,
        gravity: &Vec3,
        advance: bool,
    ) -> (Motion, Mat3) {
        let (u_p, u_eps) = self.inputs(desired, h_e, gravity);
        if advance {
            self.imp.advance(&u_p, &u_eps);
        } else {
            self.imp.refresh_accelerations(&u_p, &u_eps);
        }
        let (reference, r_r) = self.imp.reference(desired);
        self.prev_lin_acc = reference.lin_acc;
        self.prev_ang_acc = reference.ang_acc;
        self.has_prev = true;
        (reference, r_r)
    }
}

/// Internal-force impedance of one arm (eqs. 26-27): produces Σ_kr from the desired Σ_kd (the
/// closed-chain image of the object reference) and the internal wrench h_Ik (eq. 28).
#[derive(Clone, Debug)]
pub struct InternalImpedance {
    pub imp: SixDofImpedance,
}

impl InternalImpedance {
    /// M_pI, D_pI, K_pI and M_εI, D_εI, K_εI, discretised for `dt`.
    pub fn new(translational: Impedance3, rotational: Impedance3, dt: f64) -> Option<Self> {
        Some(Self {
            imp: SixDofImpedance::new(translational, rotational, dt)?,
        })
    }

    /// One period of M_pI Δp̈ + D_pI Δṗ + K_pI Δp = f_Ik and M_εI Δω̇ + D_εI Δω + K'_εI ε = ʳμ_Ik
    /// (or only the accelerations with `advance = false`); `h_internal` is h_Ik at the end-effector
    /// point, world frame. Returns Σ_kr (eq. 28) and R_kr.
    pub fn update(&mut self, desired: &Motion, h_internal: &Vec6, advance: bool) -> (Motion, Mat3) {
        let f = Vec3::new(h_internal[0], h_internal[1], h_internal[2]);
        let mu = Vec3::new(h_internal[3], h_internal[4], h_internal[5]);
        let r_r = self
            .imp
            .reference_orientation(&desired.quat)
            .to_rotation_matrix();
        let mu_r = r_r.transpose() * mu;
        if advance {
            self.imp.advance(&f, &mu_r);
        } else {
            self.imp.refresh_accelerations(&f, &mu_r);
        }
        self.imp.reference(desired)
    }
}
