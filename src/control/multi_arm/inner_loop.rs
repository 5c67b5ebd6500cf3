//! Inner motion loop of one arm (eqs. 8-11): resolved-acceleration position and quaternion
//! errors, and inverse dynamics with measured-wrench compensation, generalised to n ≥ 6 joints.
//!
//! For n ≥ 6 the joint acceleration that realises the end-effector acceleration a is taken with
//! the dynamically consistent generalised inverse J̄ = M⁻¹Jᵀ Λ, Λ = (J M⁻¹ Jᵀ)⁻¹, so that
//! `τ = M J̄ (a − J̇q̇) + (I − Jᵀ J̄ᵀ) τ₀ + C q̇ + g + Jᵀ h`, with M J̄ = Jᵀ Λ. The posture torque
//! τ₀ = K₀ (q_rest − q) − D₀ q̇ acts in the dynamically consistent null space: it produces no
//! end-effector acceleration, J M⁻¹ (I − Jᵀ J̄ᵀ) τ₀ = 0. For n = 6 and J invertible,
//! Jᵀ Λ = M J⁻¹ and the projector vanishes, which is eq. (8) exactly (d̂ = 0: no friction model).
//!
//! **Near singularities** Λ is replaced by the damped form (J M⁻¹ Jᵀ + λ² I)⁻¹ (weighted damped
//! least squares). The damping follows the smallest singular value σ_min of J:
//! λ² = λ²_max (1 − (σ_min/σ₀)²)² for σ_min < σ₀ and 0 above, smooth (C¹) at σ₀; below σ₀ the
//! arm is reported "near singular". σ_min² is the smallest eigenvalue of J Jᵀ, estimated by two
//! steps of inverse iteration on the Cholesky factor of J Jᵀ, warm-started from the previous
//! step's eigenvector (exact in the limit, and accurate where it matters: near a singularity the
//! smallest eigenvalue is well separated). Yoshikawa's manipulability w = √det(J Jᵀ) comes from
//! the same factor and is reported as well. J mixes units (m/rad in the linear rows, 1 in the
//! angular rows), so σ₀ is in metres for the translational singularities that matter most for
//! a stretched or folded arm. With λ > 0 the task is tracked only approximately and the
//! null-space projector leaks λ² Λ J M⁻¹ τ₀ into the task, both bounded.
//!
//! All quantities here are in the arm's own base frame; the controller converts.

use super::motion::Motion;
use super::orientation::Quaternion;
use crate::dynamics::spatial::{Mat3, Pose, Vec3, Vec6};
use crate::dynamics::{Data, Model, frame_bias_acceleration, frame_jacobian, frame_velocity};
use nalgebra::{Cholesky, DMatrix, DVector, Matrix6, Vector6};

/// Gains of eqs. (10)-(11), (3x3) each, arm base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InnerLoopGains {
    /// k_Pp, 1/s²
    pub kp_pos: Mat3,
    /// k_Vp, 1/s
    pub kv_pos: Mat3,
    /// k_Pε, 1/s² (acts on ε = sin(ϑ/2) r, so the small-angle stiffness is k_Pε/2)
    pub kp_ori: Mat3,
    /// k_Vε, 1/s
    pub kv_ori: Mat3,
}

impl InnerLoopGains {
    /// The gains re-expressed in a frame rotated by `r` (K' = Rᵀ K R).
    pub fn rotated(&self, r: &Mat3) -> Self {
        let f = |k: &Mat3| r.transpose() * k * r;
        Self {
            kp_pos: f(&self.kp_pos),
            kv_pos: f(&self.kv_pos),
            kp_ori: f(&self.kp_ori),
            kv_ori: f(&self.kv_ori),
        }
    }
}

/// Null-space posture task and joint damping: τ₀ = K₀ (q_rest − q) − D₀ q̇ (per joint).
#[derive(Clone, Debug, PartialEq)]
pub struct NullSpaceParams {
    /// posture stiffness K₀, N.m/rad (n), ≥ 0
    pub stiffness: DVector<f64>,
    /// joint damping D₀, N.m.s/rad (n), ≥ 0
    pub damping: DVector<f64>,
    /// rest posture q_rest, rad (n)
    pub posture: DVector<f64>,
}

/// Damped-least-squares threshold of the operational inertia (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularityParams {
    /// σ₀: smallest singular value of J below which damping starts (> 0)
    pub sigma_threshold: f64,
    /// λ²_max added to J M⁻¹ Jᵀ at σ_min = 0, in the units of J M⁻¹ Jᵀ (> 0)
    pub max_damping: f64,
}

impl SingularityParams {
    /// Fills the singularity part of `report` from w = √det(J Jᵀ) and σ_min: λ² = λ²_max (1 − (σ/σ₀)²)²
    /// below σ₀, 0 above (C¹ at σ₀). Returns λ².
    pub fn assess(&self, manipulability: f64, sigma: f64, report: &mut InnerLoopReport) -> f64 {
        let damping = if sigma < self.sigma_threshold {
            let u = 1.0 - (sigma / self.sigma_threshold).powi(2);
            self.max_damping * u * u
        } else {
            0.0
        };
        report.manipulability = manipulability;
        report.sigma_min = sigma;
        report.damping = damping;
        report.near_singular = sigma < self.sigma_threshold;
        damping
    }
}

impl Default for SingularityParams {
    fn default() -> Self {
        Self {
            sigma_threshold: 0.1,
            max_damping: 0.1,
        }
    }
}

/// End-effector kinematics read once per step, arm base frame.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct EndEffectorState {
    /// pose of the control frame Σ_k
    pub pose: Pose,
    /// orientation of Σ_k (sign-continuous)
    pub quat: Quaternion,
    /// twist [ṗ; ω], (6)
    pub twist: Vec6,
    /// J̇ q̇, (6)
    pub bias: Vec6,
}

/// Diagnostics of one inner-loop evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct InnerLoopReport {
    /// p_r − p, arm base frame, m (3)
    pub pos_error: Vec3,
    /// R_k ᵏε_{kr,k}, arm base frame (3)
    pub ori_error: Vec3,
    /// w = √det(J Jᵀ)
    pub manipulability: f64,
    /// σ_min(J) (estimate)
    pub sigma_min: f64,
    /// λ² in use
    pub damping: f64,
    /// σ_min < σ₀
    pub near_singular: bool,
}

/// The inner loop could not form a torque (M or the damped operational inertia not PD).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InnerLoopFailure;

/// Inner loop of one arm with its preallocated workspace.
#[derive(Clone, Debug)]
pub struct InnerLoop {
    /// control frame Σ_k (index into `model.frames`)
    pub frame: usize,
    pub gains: InnerLoopGains,
    pub null_space: NullSpaceParams,
    pub singularity: SingularityParams,
    /// J of Σ_k's origin, (6 x n)
    pub jacobian: DMatrix<f64>,
    /// Y = L⁻¹ Jᵀ with M = L Lᵀ, (n x 6): Λ⁻¹ = YᵀY and J M⁻¹ τ₀ = Yᵀ L⁻¹ τ₀
    l_inv_jt: DMatrix<f64>,
    /// L⁻¹ τ₀ scratch, (n)
    scratch: DVector<f64>,
    /// sign memory of the measured orientation (for the object average and the internal
    /// impedance; the error of eq. 11 does not depend on it)
    pub quat_memory: Quaternion,
    /// `quat_memory` holds a value
    pub memory_valid: bool,
    /// eigenvector estimate of the smallest eigenvalue of J Jᵀ (warm start), (6)
    pub singular_vector: Vector6<f64>,
    /// `singular_vector` comes from a previous step (else more iterations are run)
    pub singular_warm: bool,
}

impl InnerLoop {
    pub fn new(
        model: &Model,
        frame: usize,
        gains: InnerLoopGains,
        null_space: NullSpaceParams,
        singularity: SingularityParams,
    ) -> Self {
        let n = model.nv;
        Self {
            frame,
            gains,
            null_space,
            singularity,
            jacobian: DMatrix::zeros(6, n),
            l_inv_jt: DMatrix::zeros(n, 6),
            scratch: DVector::zeros(n),
            quat_memory: Quaternion::IDENTITY,
            memory_valid: false,
            singular_vector: Vector6::repeat(1.0 / 6f64.sqrt()),
            singular_warm: false,
        }
    }

    /// Pose, twist, J and J̇q̇ of Σ_k after `compute_all_terms` (no further kinematics pass).
    pub fn read_end_effector(&mut self, model: &Model, data: &Data) -> EndEffectorState {
        frame_jacobian(model, data, self.frame, &mut self.jacobian);
        let pose = data.frame_pose[self.frame];
        let mut quat = Quaternion::from_rotation_matrix(&pose.rot);
        if self.memory_valid {
            quat = quat.aligned_with(&self.quat_memory);
        }
        EndEffectorState {
            pose,
            quat,
            twist: frame_velocity(model, data, self.frame),
            bias: frame_bias_acceleration(model, data, self.frame),
        }
    }

    /// a_p = p̈_r + k_Vp (ṗ_r − ṗ) + k_Pp (p_r − p) (eq. 10) and
    /// a_ε = ω̇_r + k_Vε (ω_r − ω) + k_Pε R_k ᵏε_{kr,k}, Q_{kr,k} = Q_k⁻¹ * Q_kr (eq. 11);
    /// the error quaternion takes the short way on every call (η ≥ 0: |ϑ| ≤ π, no sign memory),
    /// so a_ε is the same after any history and under Q_k → −Q_k or Q_kr → −Q_kr, bitwise.
    pub fn resolved_acceleration(
        &mut self,
        ee: &EndEffectorState,
        reference: &Motion,
    ) -> (Vec6, InnerLoopReport) {
        let q_err = ee.quat.relative_to_self(&reference.quat).short_way();
        self.quat_memory = ee.quat;
        self.memory_valid = true;
        let e_p = reference.pos - ee.pose.pos;
        let e_o = ee.pose.rot * q_err.eps;
        let v = Vec3::new(ee.twist[0], ee.twist[1], ee.twist[2]);
        let w = Vec3::new(ee.twist[3], ee.twist[4], ee.twist[5]);
        let g = &self.gains;
        let a_p = reference.lin_acc + g.kv_pos * (reference.lin_vel - v) + g.kp_pos * e_p;
        let a_e = reference.ang_acc + g.kv_ori * (reference.ang_vel - w) + g.kp_ori * e_o;
        let a = Vec6::new(a_p.x, a_p.y, a_p.z, a_e.x, a_e.y, a_e.z);
        (
            a,
            InnerLoopReport {
                pos_error: e_p,
                ori_error: e_o,
                ..Default::default()
            },
        )
    }

    /// τ = Jᵀ Λ (a − J̇q̇) + τ₀ − Jᵀ Λ J M⁻¹ τ₀ + C q̇ + g + Jᵀ h (eq. 8 generalised), with Λ damped
    /// near singularities; needs `compute_all_terms` and `factor_mass_matrix` on `data` and a
    /// `read_end_effector` for the Jacobian. `wrench` is h_k at Σ_k's origin, arm base frame.
    #[allow(clippy::too_many_arguments)]
    pub fn torque(
        &mut self,
        data: &Data,
        q: &[f64],
        dq: &[f64],
        a: &Vec6,
        bias: &Vec6,
        wrench: &Vec6,
        tau: &mut DVector<f64>,
        report: &mut InnerLoopReport,
    ) -> Result<(), InnerLoopFailure> {
        let n = q.len();
        // column-major slices: J[(r, i)] = js[r + 6 i], L[(i, k)] = l[i + n k], Y[(i, r)] = y[i + n r]
        let js = self.jacobian.as_slice();
        let l = data.mass_chol.as_slice();
        let y = self.l_inv_jt.as_mut_slice();
        // Y = L⁻¹ Jᵀ by forward substitution
        for r in 0..6 {
            let col = &mut y[n * r..n * (r + 1)];
            for i in 0..n {
                let mut s = js[r + 6 * i];
                for k in 0..i {
                    s -= l[i + n * k] * col[k];
                }
                col[i] = s / l[i + n * i];
            }
        }
        if y.iter().any(|x| !x.is_finite()) {
            return Err(InnerLoopFailure);
        }
        let mut lambda_inv = Matrix6::<f64>::zeros();
        let mut jjt = Matrix6::<f64>::zeros();
        for r in 0..6 {
            for c in r..6 {
                let (yr, yc) = (&y[n * r..n * (r + 1)], &y[n * c..n * (c + 1)]);
                let (mut s, mut t) = (0.0, 0.0);
                for i in 0..n {
                    s += yr[i] * yc[i];
                    t += js[r + 6 * i] * js[c + 6 * i];
                }
                lambda_inv[(r, c)] = s;
                lambda_inv[(c, r)] = s;
                jjt[(r, c)] = t;
                jjt[(c, r)] = t;
            }
        }
        let (w, sigma) = match Cholesky::new(jjt) {
            Some(c) => {
                let l = c.l_dirty();
                let w = (0..6).map(|i| l[(i, i)]).product::<f64>().abs();
                let mut v = self.singular_vector;
                let iterations = if self.singular_warm { 2 } else { 12 };
                self.singular_warm = true;
                for _ in 0..iterations {
                    c.solve_mut(&mut v);
                    let n = v.norm();
                    if !(n > 0.0 && n.is_finite()) {
                        v = Vector6::repeat(1.0 / 6f64.sqrt());
                        break;
                    }
                    v /= n;
                }
                self.singular_vector = v;
                (w, v.dot(&(jjt * v)).max(0.0).sqrt())
            }
            None => (0.0, 0.0),
        };
        let damping = self.singularity.assess(w, sigma, report);
        let chol = match Cholesky::new(lambda_inv + Matrix6::identity() * damping) {
            Some(c) => c,
            None => {
                report.damping = self.singularity.max_damping.max(damping);
                Cholesky::new(lambda_inv + Matrix6::identity() * report.damping)
                    .ok_or(InnerLoopFailure)?
            }
        };
        // posture torque τ₀ and its task-space image J M⁻¹ τ₀ = Yᵀ (L⁻¹ τ₀)
        let ns = &self.null_space;
        let z = self.scratch.as_mut_slice();
        for i in 0..n {
            let t0 = ns.stiffness[i] * (ns.posture[i] - q[i]) - ns.damping[i] * dq[i];
            tau[i] = t0 + data.nle[i];
            let mut s = t0;
            for k in 0..i {
                s -= l[i + n * k] * z[k];
            }
            z[i] = s / l[i + n * i];
        }
        let y = self.l_inv_jt.as_slice();
        let mut c = Vector6::<f64>::zeros();
        for r in 0..6 {
            let yr = &y[n * r..n * (r + 1)];
            c[r] = (0..n).map(|i| yr[i] * z[i]).sum();
        }
        let task = chol.solve(&(a - bias));
        let projected = chol.solve(&c);
        let f = task - projected + wrench;
        for i in 0..n {
            let mut s = 0.0;
            for r in 0..6 {
                s += js[r + 6 * i] * f[r];
            }
            tau[i] += s;
        }
        Ok(())
    }
}
