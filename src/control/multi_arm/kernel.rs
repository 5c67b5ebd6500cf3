//! The per-arm computation of one control step with compile-time sizes: the all-terms pass of
//! [`FixedArm`], the control frame's pose, twist, J and J̇q̇, and the inner-loop torque of
//! [`super::inner_loop`] (same law, same σ_min estimate, same damping) on stack arrays.
//!
//! The controller keeps one [`ArmKernel`] per arm; the joint count selects an exact size (6, 7 or
//! 8 joints) or a capacity (≤ 16, ≤ 64) once at construction.

use super::inner_loop::{EndEffectorState, InnerLoop, InnerLoopFailure, InnerLoopReport};
use super::orientation::Quaternion;
use crate::control::joint_torque::wrench_from_joint_torque;
use crate::dynamics::Model;
use crate::dynamics::fixed::{EXACT_MAX, FixedArm, NotPositiveDefinite, mul_sparse, pivot_ok};
use crate::dynamics::fixed_lanes::{FixedArmPair, L2, V3L, lane6, same_dynamics};
use crate::dynamics::spatial::{Pose, Vec6};
use nalgebra::{DVector, Vector6};

/// A frame on a body: its body and its placement in the body frame.
#[derive(Clone, Copy, Debug)]
struct FrameRef {
    body: usize,
    placement: Pose,
    identity: bool,
    /// the placement only translates (a flange offset)
    translation_only: bool,
}

impl FrameRef {
    fn new(model: &Model, frame: usize) -> Option<Self> {
        let f = &model.frames[frame];
        let placement = f.placement;
        Some(FrameRef {
            body: f.body?,
            placement,
            identity: placement == Pose::IDENTITY,
            translation_only: placement.rot == Pose::IDENTITY.rot,
        })
    }

    #[inline]
    fn pose<const N: usize>(&self, arm: &FixedArm<N>) -> Pose {
        self.on(arm.body_pose(self.body))
    }

    /// The frame's pose given its body's pose `b`: (R R_f, p + R p_f), with R_f = I skipped and the
    /// zero components of p_f skipped.
    #[inline]
    fn on(&self, b: Pose) -> Pose {
        if self.identity {
            return b;
        }
        // R p_f as the sum of its non-zero terms in order (the same sum as the full product)
        let pos = mul_sparse(&b.rot, &self.placement.pos) + b.pos;
        let rot = if self.translation_only {
            b.rot
        } else {
            b.rot * self.placement.rot
        };
        Pose { rot, pos }
    }
}

/// Workspace of one arm with N joints (exact for N ≤ 8, else a capacity).
#[derive(Clone, Debug)]
pub struct Kernel<const N: usize> {
    pub arm: Box<FixedArm<N>>,
    control: FrameRef,
    sensor: FrameRef,
    /// the sensor frame is Σ_k (same body, same placement): its pose is not computed twice
    sensor_is_control: bool,
    /// control frame Σ_k, arm base frame
    pub control_pose: Pose,
    /// sensor frame, arm base frame
    pub sensor_pose: Pose,
    /// J of Σ_k's origin, rows [linear; angular], (6 x n)
    jac: [[f64; N]; 6],
    /// Y = L⁻¹ Jᵀ stored by rows of J: `y[r]` = L⁻¹ (row r of J)ᵀ, (6 x n)
    y: [[f64; N]; 6],
    /// posture torque τ₀, then L⁻¹ τ₀ (n)
    tau0: [f64; N],
    z: [f64; N],
}

/// Symmetric 6 x 6 matrix, row-major.
type Sym6 = [[f64; 6]; 6];

/// 6 x 6 Cholesky A = L Lᵀ: L (lower, row-major; the strict upper part is left as is) and
/// 1/Lᵢᵢ = (1/s)·√s; `None` unless every pivot s is `pivot_ok`. Only the lower triangle of `a` is
/// read.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // index form mirrors the formulas
fn cholesky6(a: &Sym6) -> Option<(Sym6, [f64; 6])> {
    let mut l = [[0.0; 6]; 6];
    let mut inv = [0.0; 6];
    let mut ok = true;
    for i in 0..6 {
        for j in 0..i {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s * inv[j];
        }
        let mut d = a[i][i];
        for k in 0..i {
            d -= l[i][k] * l[i][k];
        }
        ok &= pivot_ok(d);
        let r = d.sqrt();
        l[i][i] = r;
        inv[i] = (1.0 / d) * r;
    }
    ok.then_some((l, inv))
}

/// x ← (L Lᵀ)⁻¹ x for the factor of `cholesky6`.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn solve6(l: &Sym6, inv: &[f64; 6], x: &mut [f64; 6]) {
    for i in 0..6 {
        let mut s = x[i];
        for k in 0..i {
            s -= l[i][k] * x[k];
        }
        x[i] = s * inv[i];
    }
    for i in (0..6).rev() {
        let mut s = x[i];
        for k in i + 1..6 {
            s -= l[k][i] * x[k];
        }
        x[i] = s * inv[i];
    }
}

impl<const N: usize> Kernel<N> {
    fn new(model: &Model, control_frame: usize, sensor_frame: usize) -> Option<Self> {
        let arm = FixedArm::<N>::new(model).ok()?;
        let (control, sensor) = (
            FrameRef::new(model, control_frame)?,
            FrameRef::new(model, sensor_frame)?,
        );
        Some(Kernel {
            arm,
            control,
            sensor,
            sensor_is_control: control.body == sensor.body && control.placement == sensor.placement,
            control_pose: Pose::IDENTITY,
            sensor_pose: Pose::IDENTITY,
            jac: [[0.0; N]; 6],
            y: [[0.0; N]; 6],
            tau0: [0.0; N],
            z: [0.0; N],
        })
    }

    #[inline(always)]
    fn nv(&self) -> usize {
        self.arm.nv()
    }

    /// All terms, Cholesky of M, and Σ_k's pose, J, twist and J̇q̇ (arm base frame).
    fn evaluate(
        &mut self,
        q: &[f64],
        dq: &[f64],
    ) -> Result<(Pose, Vec6, Vec6), NotPositiveDefinite> {
        self.arm.compute(q, dq);
        self.arm.factor()?;
        let pose = self.control.pose(&self.arm);
        self.control_pose = pose;
        self.sensor_pose = if self.sensor_is_control {
            pose
        } else {
            self.sensor.pose(&self.arm)
        };
        let b = self.control.body;
        self.arm.point_jacobian(b, &pose.pos, &mut self.jac);
        Ok((
            pose,
            self.arm.point_velocity(b, &pose.pos),
            self.arm.point_bias_acceleration(b, &pose.pos),
        ))
    }

    /// y = M x from the lower triangle of the last `evaluate`, (n).
    fn mass_times(&self, x: &[f64], y: &mut [f64]) {
        let (n, m) = (self.nv(), &self.arm.mass);
        for i in 0..n {
            let mut s = 0.0;
            for j in 0..n {
                s += if j <= i { m[i][j] } else { m[j][i] } * x[j];
            }
            y[i] = s;
        }
    }

    /// out = τ − (C q̇ + g) − Jᵀ h at the last `evaluate` (the observer's torque balance), (n).
    fn balance(&self, tau: &[f64], wrench: &Vec6, out: &mut [f64]) {
        for i in 0..self.nv() {
            let mut s = tau[i] - self.arm.nle[i];
            for r in 0..6 {
                s -= self.jac[r][i] * wrench[r];
            }
            out[i] = s;
        }
    }

    /// h = (J Jᵀ + λ² I)⁻¹ J τ at the last `evaluate` (`control::joint_torque`), (6).
    fn wrench_from_joint_torque(&self, tau: &[f64]) -> Option<Vec6> {
        wrench_from_joint_torque(|r, i| self.jac[r][i], self.nv(), tau).map(Vec6::from)
    }

    /// out = Jᵀ h at the last `evaluate`, (n).
    fn jacobian_transpose_times(&self, h: &Vec6, out: &mut [f64]) {
        for i in 0..self.nv() {
            out[i] = (0..6).map(|r| self.jac[r][i] * h[r]).sum();
        }
    }

    /// `evaluate` of lane `k` of `pair` (computed and factored): copies into this kernel what
    /// `evaluate` leaves for the readers and `torque` (body poses, M, L, C q̇ + g, g), then Σ_k's
    /// pose; J, twist and J̇q̇ come from the pair at both lanes' points (`point`, `jac`).
    #[inline(always)]
    fn load_lane(&mut self, pair: &FixedArmPair<N>, k: usize) {
        self.load_lane_rest(pair, k);
        self.control_pose = self.control.pose(&self.arm);
        self.sensor_pose = if self.sensor_is_control {
            self.control_pose
        } else {
            self.sensor.pose(&self.arm)
        };
    }

    /// What the readers take from lane `k` of `pair` when the pair also computes the torque:
    /// g, the diagonal of M, Σ_k's and the sensor's poses; with `observer` also M and C q̇ + g.
    #[inline(always)]
    fn load_lane_readers(&mut self, pair: &FixedArmPair<N>, k: usize, observer: bool) {
        let arm = &mut *self.arm;
        for i in 0..N {
            arm.gravity_torque[i] = pair.gravity_torque[i].0[k];
            arm.mass[i][i] = pair.mass[i][i].0[k];
        }
        if observer {
            // what `mass_times` and `balance` read besides J
            for i in 0..N {
                arm.nle[i] = pair.nle[i].0[k];
                for j in 0..i {
                    arm.mass[i][j] = pair.mass[i][j].0[k];
                }
            }
        }
        self.control_pose = self.control.on(pair.body_pose(k, self.control.body));
        self.sensor_pose = if self.sensor_is_control {
            self.control_pose
        } else {
            self.sensor.on(pair.body_pose(k, self.sensor.body))
        };
    }

    /// The rest of `load_lane` (all but the poses) and J from `jac`: what the scalar `torque`
    /// needs after `load_lane_readers`.
    #[inline(always)]
    fn load_lane_rest(&mut self, pair: &FixedArmPair<N>, k: usize) {
        let arm = &mut *self.arm;
        for i in 0..N {
            arm.rot[i] = pair.rot[i].lane(k);
            arm.pos[i] = pair.pos[i].lane(k);
            arm.nle[i] = pair.nle[i].0[k];
            arm.gravity_torque[i] = pair.gravity_torque[i].0[k];
            arm.chol_inv_diag[i] = pair.chol_inv_diag[i].0[k];
            for j in 0..=i {
                arm.mass[i][j] = pair.mass[i][j].0[k];
                arm.chol[i][j] = pair.chol[i][j].0[k];
            }
        }
    }

    /// J of lane `k` of the pair's `jac` into this kernel.
    #[inline(always)]
    fn load_lane_jacobian(&mut self, jac: &[[L2; N]; 6], k: usize) {
        for (dst, src) in self.jac.iter_mut().zip(jac) {
            for (d, s) in dst.iter_mut().zip(src) {
                *d = s.0[k];
            }
        }
    }

    /// The inner-loop torque (`InnerLoop::torque`, same law and estimates) on the factors of
    /// `evaluate`: τ = Jᵀ (Λ (a − J̇q̇ − J M⁻¹ τ₀) + h) + τ₀ + C q̇ + g.
    #[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
    fn torque(
        &mut self,
        inner: &mut InnerLoop,
        q: &[f64],
        dq: &[f64],
        a: &Vec6,
        bias: &Vec6,
        wrench: &Vec6,
        tau: &mut DVector<f64>,
        report: &mut InnerLoopReport,
    ) -> Result<(), InnerLoopFailure> {
        let n = self.nv();
        let arm = &*self.arm;
        let (l, inv) = (&arm.chol, &arm.chol_inv_diag);
        let (jac, y) = (&self.jac, &mut self.y);
        // Y = L⁻¹ Jᵀ by forward substitution, all six right-hand sides at once
        for i in 0..n {
            let li = &l[i][..i];
            for r in 0..6 {
                let mut s = jac[r][i];
                for (lk, yk) in li.iter().zip(&y[r][..i]) {
                    s -= lk * yk;
                }
                y[r][i] = s * inv[i];
            }
        }
        let mut finite = true;
        for row in y.iter() {
            finite &= row[..n].iter().all(|x| x.is_finite());
        }
        if !finite {
            return Err(InnerLoopFailure);
        }
        // Λ⁻¹ = YᵀY = J M⁻¹ Jᵀ and J Jᵀ
        // (lower triangles only)
        let mut lambda_inv = [[0.0; 6]; 6];
        let mut jjt = [[0.0; 6]; 6];
        for r in 0..6 {
            for c in 0..=r {
                let (mut s, mut t) = (0.0, 0.0);
                for i in 0..n {
                    s += y[r][i] * y[c][i];
                    t += jac[r][i] * jac[c][i];
                }
                lambda_inv[r][c] = s;
                jjt[r][c] = t;
            }
        }
        // manipulability and σ_min: Cholesky of J Jᵀ and warm-started inverse iteration
        let (w, sigma) = match cholesky6(&jjt) {
            Some((lj, invj)) => {
                let w = (0..6).map(|i| lj[i][i]).product::<f64>().abs();
                let mut v: [f64; 6] = inner.singular_vector.into();
                let iterations = if inner.singular_warm { 2 } else { 12 };
                inner.singular_warm = true;
                for _ in 0..iterations {
                    solve6(&lj, &invj, &mut v);
                    let nv = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                    if !(nv > 0.0 && nv.is_finite()) {
                        v = [1.0 / 6f64.sqrt(); 6];
                        break;
                    }
                    let inv_nv = 1.0 / nv;
                    for x in v.iter_mut() {
                        *x *= inv_nv;
                    }
                }
                inner.singular_vector = Vector6::from(v);
                // Rayleigh quotient vᵀ (J Jᵀ) v from the lower triangle
                let mut rq = 0.0;
                for r in 0..6 {
                    rq += jjt[r][r] * v[r] * v[r];
                    for c in 0..r {
                        rq += 2.0 * jjt[r][c] * v[r] * v[c];
                    }
                }
                (w, rq.max(0.0).sqrt())
            }
            None => (0.0, 0.0),
        };
        let damping = inner.singularity.assess(w, sigma, report);
        let damped = |d: f64| {
            let mut m = lambda_inv;
            for (i, row) in m.iter_mut().enumerate() {
                row[i] += d;
            }
            m
        };
        let (lc, invc) = match cholesky6(&damped(damping)) {
            Some(c) => c,
            None => {
                report.damping = inner.singularity.max_damping.max(damping);
                cholesky6(&damped(report.damping)).ok_or(InnerLoopFailure)?
            }
        };
        // posture torque τ₀ and its task-space image J M⁻¹ τ₀ = Yᵀ (L⁻¹ τ₀)
        let ns = &inner.null_space;
        for i in 0..n {
            let t0 = ns.stiffness[i] * (ns.posture[i] - q[i]) - ns.damping[i] * dq[i];
            self.tau0[i] = t0;
            self.z[i] = t0;
        }
        arm.solve_lower(&mut self.z);
        let mut f = [0.0; 6];
        for r in 0..6 {
            let mut c = 0.0;
            for i in 0..n {
                c += y[r][i] * self.z[i];
            }
            f[r] = a[r] - bias[r] - c;
        }
        solve6(&lc, &invc, &mut f);
        for r in 0..6 {
            f[r] += wrench[r];
        }
        let tau = &mut tau.as_mut_slice()[..n];
        for i in 0..n {
            let mut s = self.tau0[i] + arm.nle[i];
            for r in 0..6 {
                s += jac[r][i] * f[r];
            }
            tau[i] = s;
        }
        Ok(())
    }
}

/// One arm's kernel with its size chosen at construction.
#[derive(Clone, Debug)]
pub enum ArmKernel {
    J6(Kernel<6>),
    J7(Kernel<7>),
    J8(Kernel<8>),
    /// boxed: the capacity workspaces are large
    Upto16(Box<Kernel<16>>),
    Upto64(Box<Kernel<64>>),
}

macro_rules! dispatch {
    ($self:expr, $k:ident => $body:expr) => {
        match $self {
            ArmKernel::J6($k) => $body,
            ArmKernel::J7($k) => $body,
            ArmKernel::J8($k) => $body,
            ArmKernel::Upto16($k) => $body,
            ArmKernel::Upto64($k) => $body,
        }
    };
}

const _: () = assert!(EXACT_MAX >= 8);

impl ArmKernel {
    /// The kernel for `model`; `None` if a frame is on the base or the model has more than 64
    /// joints (both rejected earlier by the configuration checks).
    pub fn new(model: &Model, control_frame: usize, sensor_frame: usize) -> Option<Self> {
        Some(match model.nv {
            6 => ArmKernel::J6(Kernel::new(model, control_frame, sensor_frame)?),
            7 => ArmKernel::J7(Kernel::new(model, control_frame, sensor_frame)?),
            8 => ArmKernel::J8(Kernel::new(model, control_frame, sensor_frame)?),
            9..=16 => ArmKernel::Upto16(Box::new(Kernel::new(model, control_frame, sensor_frame)?)),
            _ => ArmKernel::Upto64(Box::new(Kernel::new(model, control_frame, sensor_frame)?)),
        })
    }

    /// All terms and the control frame's state (after `InnerLoop::read_end_effector`'s sign
    /// rule for the quaternion); `Err` if M is not positive definite.
    pub fn evaluate(
        &mut self,
        inner: &InnerLoop,
        q: &[f64],
        dq: &[f64],
    ) -> Result<EndEffectorState, NotPositiveDefinite> {
        Ok(end_effector(
            inner,
            dispatch!(self, k => k.evaluate(q, dq))?,
        ))
    }

    /// Pose of the sensor frame at the last `evaluate`, arm base frame.
    pub fn sensor_pose(&self) -> Pose {
        dispatch!(self, k => k.sensor_pose)
    }

    /// g(q) at the last `evaluate`, (n).
    pub fn gravity_torque(&self) -> &[f64] {
        dispatch!(self, k => &k.arm.gravity_torque[..k.nv()])
    }

    /// Mᵢᵢ at the last `evaluate`.
    pub fn mass_diagonal(&self, i: usize) -> f64 {
        dispatch!(self, k => k.arm.mass[i][i])
    }

    /// outᵢ = min(cap, Mᵢᵢ · scale) at the last `evaluate`, (n): one dispatch for all joints.
    pub fn capped_mass_diagonal(&self, cap: f64, scale: f64, out: &mut [f64]) {
        dispatch!(self, k => {
            for (i, d) in out[..k.nv()].iter_mut().enumerate() {
                *d = cap.min(k.arm.mass[i][i] * scale);
            }
        })
    }

    /// y = M x at the last `evaluate`, (n).
    pub fn mass_times(&self, x: &[f64], y: &mut [f64]) {
        dispatch!(self, k => k.mass_times(x, y))
    }

    /// out = τ − (C q̇ + g) − Jᵀ h at the last `evaluate`, h at Σ_k's origin, arm base frame, (n).
    pub fn balance(&self, tau: &[f64], wrench: &Vec6, out: &mut [f64]) {
        dispatch!(self, k => k.balance(tau, wrench, out))
    }

    /// h = (J Jᵀ + λ² I)⁻¹ J τ at the last `evaluate`, h at Σ_k's origin, arm base frame; `None`
    /// for a non-finite J.
    pub fn wrench_from_joint_torque(&self, tau: &[f64]) -> Option<Vec6> {
        dispatch!(self, k => k.wrench_from_joint_torque(tau))
    }

    /// out = Jᵀ h at the last `evaluate`, h at Σ_k's origin, arm base frame, (n).
    pub fn jacobian_transpose_times(&self, h: &Vec6, out: &mut [f64]) {
        dispatch!(self, k => k.jacobian_transpose_times(h, out))
    }

    /// See [`Kernel::torque`].
    #[allow(clippy::too_many_arguments)]
    pub fn torque(
        &mut self,
        inner: &mut InnerLoop,
        q: &[f64],
        dq: &[f64],
        a: &Vec6,
        bias: &Vec6,
        wrench: &Vec6,
        tau: &mut DVector<f64>,
        report: &mut InnerLoopReport,
    ) -> Result<(), InnerLoopFailure> {
        dispatch!(self, k => k.torque(inner, q, dq, a, bias, wrench, tau, report))
    }
}

/// Symmetric 6 x 6 matrix per lane, row-major.
type Sym6L = [[L2; 6]; 6];

/// `cholesky6` in both lanes (same operations per lane) into `l` (lower triangle written) and
/// 1/Lᵢᵢ; `ok[k]`: lane k is positive definite.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn cholesky6_lanes(a: &Sym6L, l: &mut Sym6L) -> ([L2; 6], [bool; 2]) {
    let mut inv = [L2::ZERO; 6];
    let mut probe = L2::ZERO;
    for i in 0..6 {
        for j in 0..i {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s * inv[j];
        }
        let mut d = a[i][i];
        for k in 0..i {
            d -= l[i][k] * l[i][k];
        }
        let r = d.sqrt();
        l[i][i] = r;
        inv[i] = d.recip() * r;
        // `pivot_ok(d)` ⇔ √d and 1/√d finite (see `FixedArmPair::factor`)
        probe += (r + inv[i]) * 0.0;
    }
    (inv, [probe.0[0] == 0.0, probe.0[1] == 0.0])
}

/// `solve6` in both lanes.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn solve6_lanes(l: &Sym6L, inv: &[L2; 6], x: &mut [L2; 6]) {
    for i in 0..6 {
        let mut s = x[i];
        for k in 0..i {
            s -= l[i][k] * x[k];
        }
        x[i] = s * inv[i];
    }
    for i in (0..6).rev() {
        let mut s = x[i];
        for k in i + 1..6 {
            s -= l[k][i] * x[k];
        }
        x[i] = s * inv[i];
    }
}

/// The per-arm inputs of `Kernel::torque` for a pair: `[arm a, arm b]` each.
pub struct PairTorqueInputs<'a> {
    pub q: [&'a [f64]; 2],
    pub dq: [&'a [f64]; 2],
    /// resolved acceleration a, (6)
    pub acc: [&'a Vec6; 2],
    /// J̇q̇, (6)
    pub bias: [&'a Vec6; 2],
    /// wrench h added through Jᵀ, (6)
    pub wrench: [&'a Vec6; 2],
}

/// Result of a pair's torque: arm a's, then arm b's (`None`: not run, because arm a failed with
/// an error or a non-finite torque, where the one-arm-at-a-time controller stops).
pub type PairTorqueResult = (
    Result<(), InnerLoopFailure>,
    Option<Result<(), InnerLoopFailure>>,
);

/// Two arms of one model (exact size N) evaluated in the two SIMD lanes of a [`FixedArmPair`].
#[derive(Clone, Debug)]
pub struct PairKernel<const N: usize> {
    pair: Box<FixedArmPair<N>>,
    /// J of both lanes' Σ_k origins, rows [linear; angular], (6 x N)
    jac: [[L2; N]; 6],
    /// Y = L⁻¹ Jᵀ of both lanes by rows of J, (6 x N)
    y: [[L2; N]; 6],
    /// Λ⁻¹ = J M⁻¹ Jᵀ, then Λ⁻¹ + λ²I, lower triangle (6 x 6)
    lambda_inv: Sym6L,
    /// J Jᵀ, lower triangle (6 x 6)
    jjt: Sym6L,
    /// Cholesky factors of J Jᵀ and of Λ⁻¹ + λ²I, lower triangles (6 x 6)
    jjt_chol: Sym6L,
    damped_chol: Sym6L,
    /// the last `evaluate` left L, C q̇ + g and J only here (the kernels got only what the
    /// readers take): the next `torque` runs in lanes or loads them first
    pending: bool,
}

impl<const N: usize> PairKernel<N> {
    /// Both lanes at (q[k], dq[k]); per lane Σ_k's pose, twist and J̇q̇, or the Cholesky failure.
    /// With `lane_torque`, the kernels get only the readers' values (the torque follows in lanes),
    /// and with `observer` also what the observer reads.
    #[inline(always)]
    fn evaluate(
        &mut self,
        kernels: [&mut Kernel<N>; 2],
        q: [&[f64]; 2],
        dq: [&[f64]; 2],
        lane_torque: bool,
        observer: bool,
    ) -> [Result<(Pose, Vec6, Vec6), NotPositiveDefinite>; 2] {
        let pair = &mut *self.pair;
        pair.compute(q, dq);
        let status = pair.factor();
        let [a, b] = kernels;
        self.pending = lane_torque && status[0].is_ok() && status[1].is_ok();
        if self.pending {
            a.load_lane_readers(pair, 0, observer);
            b.load_lane_readers(pair, 1, observer);
        } else {
            a.load_lane(pair, 0);
            b.load_lane(pair, 1);
        }
        let body = a.control.body;
        let point = V3L::pack(&a.control_pose.pos, &b.control_pose.pos);
        pair.point_jacobian(body, &point, &mut self.jac);
        let twist = pair.point_velocity(body, &point);
        let bias = pair.point_bias_acceleration(body, &point);
        let poses = [a.control_pose, b.control_pose];
        if !self.pending || observer {
            a.load_lane_jacobian(&self.jac, 0);
            b.load_lane_jacobian(&self.jac, 1);
        }
        let [s0, s1] = status;
        [
            s0.map(|_| (poses[0], lane6(&twist, 0), lane6(&bias, 0))),
            s1.map(|_| (poses[1], lane6(&twist, 1), lane6(&bias, 1))),
        ]
    }

    /// `Kernel::torque` of arm a, then of arm b, after `evaluate`: in lanes when every per-lane
    /// decision (finite Y, J Jᵀ factorable, warm start, the iteration's fallback, the damped
    /// factor's retry) takes the same branch in both, else the scalar `Kernel::torque` of each.
    #[allow(clippy::too_many_arguments)]
    fn torque(
        &mut self,
        kernels: [&mut Kernel<N>; 2],
        inner: [&mut InnerLoop; 2],
        x: &PairTorqueInputs,
        tau: [&mut DVector<f64>; 2],
        report: [&mut InnerLoopReport; 2],
    ) -> PairTorqueResult {
        let [ka, kb] = kernels;
        let [ia, ib] = inner;
        let [ta, tb] = tau;
        let [ra, rb] = report;
        if self.pending {
            self.pending = false;
            match self.torque_lanes(
                [&mut *ia, &mut *ib],
                x,
                [&mut *ta, &mut *tb],
                [&mut *ra, &mut *rb],
            ) {
                Some(true) => return (Ok(()), Some(Ok(()))),
                Some(false) => return (Ok(()), None),
                None => {
                    for (k, kernel) in [&mut *ka, &mut *kb].into_iter().enumerate() {
                        kernel.load_lane_rest(&self.pair, k);
                        kernel.load_lane_jacobian(&self.jac, k);
                    }
                }
            }
        }
        let r0 = ka.torque(
            ia,
            x.q[0],
            x.dq[0],
            x.acc[0],
            x.bias[0],
            x.wrench[0],
            ta,
            ra,
        );
        if r0.is_err() || ta.iter().any(|v| !v.is_finite()) {
            return (r0, None);
        }
        (
            r0,
            Some(kb.torque(
                ib,
                x.q[1],
                x.dq[1],
                x.acc[1],
                x.bias[1],
                x.wrench[1],
                tb,
                rb,
            )),
        )
    }

    /// `Kernel::torque` in lanes on the pair's factors; `None` (nothing stored but the reports,
    /// which the scalar path rewrites) where the lanes would branch differently or a lane takes a
    /// failure or retry branch. `Some(false)`: lane 0's torque is not finite, lane 1 not stored.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn torque_lanes(
        &mut self,
        inner: [&mut InnerLoop; 2],
        x: &PairTorqueInputs,
        tau: [&mut DVector<f64>; 2],
        report: [&mut InnerLoopReport; 2],
    ) -> Option<bool> {
        let pack = |a: f64, b: f64| L2::new(a, b);
        let pair = &*self.pair;
        let (l, inv) = (&pair.chol, &pair.chol_inv_diag);
        let (jac, y) = (&self.jac, &mut self.y);
        // Y = L⁻¹ Jᵀ by forward substitution
        for i in 0..N {
            for r in 0..6 {
                let mut s = jac[r][i];
                for k in 0..i {
                    s -= l[i][k] * y[r][k];
                }
                y[r][i] = s * inv[i];
            }
        }
        // no finiteness check of Y here: an infinite or NaN Y_ri makes the diagonal (Λ⁻¹)_rr, hence
        // a pivot of the damped factor below, infinite or NaN, and that returns `None` before
        // anything but the reports is stored (the scalar path then reports the failure)
        // Λ⁻¹ = YᵀY and J Jᵀ (lower triangles)
        let (lambda_inv, jjt, lj) = (&mut self.lambda_inv, &mut self.jjt, &mut self.jjt_chol);
        for r in 0..6 {
            for c in 0..=r {
                let (mut s, mut t) = (L2::ZERO, L2::ZERO);
                for i in 0..N {
                    s += y[r][i] * y[c][i];
                    t += jac[r][i] * jac[c][i];
                }
                lambda_inv[r][c] = s;
                jjt[r][c] = t;
            }
        }
        let [ia, ib] = inner;
        // Λ⁻¹'s factor is formed first, undamped: it is the damped factor whenever σ_min turns out
        // above its threshold (λ² = 0, the usual case), and so it runs beside the σ_min chain
        // below instead of after it
        let lc = &mut self.damped_chol;
        let (mut invc, mut ok_c) = cholesky6_lanes(lambda_inv, lc);
        // σ_min: Cholesky of J Jᵀ and inverse iteration, one branch for both lanes
        let (invj, ok) = cholesky6_lanes(jjt, lj);
        let lj = &*lj;
        if ok[0] != ok[1] {
            return None;
        }
        let factored = ok[0];
        let mut v = [L2::ZERO; 6];
        let (mut w, mut sigma) = (L2::ZERO, L2::ZERO);
        if factored {
            if ia.singular_warm != ib.singular_warm {
                return None;
            }
            let mut det = L2::splat(1.0);
            for i in 0..6 {
                det = det * lj[i][i];
            }
            w = pack(det.0[0].abs(), det.0[1].abs());
            for r in 0..6 {
                v[r] = pack(ia.singular_vector[r], ib.singular_vector[r]);
            }
            let iterations = if ia.singular_warm { 2 } else { 12 };
            for _ in 0..iterations {
                solve6_lanes(&lj, &invj, &mut v);
                let mut ss = L2::ZERO;
                for e in &v {
                    ss += *e * *e;
                }
                let nv = ss.sqrt();
                if !nv.0.iter().all(|&e| e > 0.0 && e.is_finite()) {
                    return None;
                }
                let inv_nv = nv.recip();
                for e in v.iter_mut() {
                    *e = *e * inv_nv;
                }
            }
            // Rayleigh quotient vᵀ (J Jᵀ) v from the lower triangle
            let mut rq = L2::ZERO;
            for r in 0..6 {
                rq += jjt[r][r] * v[r] * v[r];
                for c in 0..r {
                    rq += jjt[r][c] * 2.0 * v[r] * v[c];
                }
            }
            sigma = pack(rq.0[0].max(0.0).sqrt(), rq.0[1].max(0.0).sqrt());
        }
        let [ra, rb] = report;
        let damping = pack(
            ia.singularity.assess(w.0[0], sigma.0[0], ra),
            ib.singularity.assess(w.0[1], sigma.0[1], rb),
        );
        if damping.0 != [0.0, 0.0] {
            for (i, row) in lambda_inv.iter_mut().enumerate() {
                row[i] += damping;
            }
            (invc, ok_c) = cholesky6_lanes(lambda_inv, &mut self.damped_chol);
        }
        let lc = &self.damped_chol;
        if !(ok_c[0] && ok_c[1]) {
            return None;
        }
        // posture torque τ₀ and J M⁻¹ τ₀ = Yᵀ (L⁻¹ τ₀)
        let (na, nb) = (&ia.null_space, &ib.null_space);
        let (q, dq) = (x.q, x.dq);
        let mut tau0 = [L2::ZERO; N];
        let mut z = [L2::ZERO; N];
        for i in 0..N {
            let t0 = pack(na.stiffness[i], nb.stiffness[i])
                * (pack(na.posture[i], nb.posture[i]) - pack(q[0][i], q[1][i]))
                - pack(na.damping[i], nb.damping[i]) * pack(dq[0][i], dq[1][i]);
            tau0[i] = t0;
            z[i] = t0;
        }
        for i in 0..N {
            let mut s = z[i];
            for k in 0..i {
                s -= l[i][k] * z[k];
            }
            z[i] = s * inv[i];
        }
        let mut f = [L2::ZERO; 6];
        for r in 0..6 {
            let mut c = L2::ZERO;
            for i in 0..N {
                c += y[r][i] * z[i];
            }
            f[r] = pack(x.acc[0][r], x.acc[1][r]) - pack(x.bias[0][r], x.bias[1][r]) - c;
        }
        solve6_lanes(&lc, &invc, &mut f);
        for r in 0..6 {
            f[r] += pack(x.wrench[0][r], x.wrench[1][r]);
        }
        let mut out = [L2::ZERO; N];
        for i in 0..N {
            let mut s = tau0[i] + pair.nle[i];
            for r in 0..6 {
                s += jac[r][i] * f[r];
            }
            out[i] = s;
        }
        // store lane 0, then lane 1 unless the controller stops at lane 0
        let [ta, tb] = tau;
        for (k, (inner, tau)) in [(ia, ta), (ib, tb)].into_iter().enumerate() {
            if factored {
                inner.singular_warm = true;
                inner.singular_vector = Vector6::from_fn(|r, _| v[r].0[k]);
            }
            let t = &mut tau.as_mut_slice()[..N];
            let mut finite = true;
            for (d, s) in t.iter_mut().zip(&out) {
                *d = s.0[k];
                finite &= d.is_finite();
            }
            if !finite {
                return Some(false);
            }
        }
        Some(true)
    }
}

/// Two consecutive arms with the same dynamics (same model constants, exact size 6, 7 or 8, Σ_k
/// on the same body), computed together in SIMD lanes.
#[derive(Clone, Debug)]
pub enum LanePair {
    J6(PairKernel<6>),
    J7(PairKernel<7>),
    J8(PairKernel<8>),
}

impl LanePair {
    /// The pair for arms `a` and `b` (their models and kernels), `None` if they cannot share one.
    pub fn new(a_model: &Model, b_model: &Model, a: &ArmKernel, b: &ArmKernel) -> Option<LanePair> {
        if !same_dynamics(a_model, b_model) {
            return None;
        }
        macro_rules! pair {
            ($variant:ident, $ka:expr, $kb:expr) => {{
                if $ka.control.body != $kb.control.body {
                    return None;
                }
                LanePair::$variant(PairKernel {
                    pair: FixedArmPair::new(a_model).ok()?,
                    jac: [[L2::ZERO; _]; 6],
                    y: [[L2::ZERO; _]; 6],
                    lambda_inv: [[L2::ZERO; 6]; 6],
                    jjt: [[L2::ZERO; 6]; 6],
                    jjt_chol: [[L2::ZERO; 6]; 6],
                    damped_chol: [[L2::ZERO; 6]; 6],
                    pending: false,
                })
            }};
        }
        Some(match (a, b) {
            (ArmKernel::J6(ka), ArmKernel::J6(kb)) => pair!(J6, ka, kb),
            (ArmKernel::J7(ka), ArmKernel::J7(kb)) => pair!(J7, ka, kb),
            (ArmKernel::J8(ka), ArmKernel::J8(kb)) => pair!(J8, ka, kb),
            _ => return None,
        })
    }

    /// `ArmKernel::evaluate` of both arms at once (arm k at `q[k]`, `dq[k]`, with `inner[k]`, its
    /// state into `ee[k]`, left as it was where M is not positive definite);
    /// the kernels must be the pair's (`new`). With `lane_torque` the kernels receive only what
    /// `sensor_pose`, `gravity_torque` and `mass_diagonal` read, and the arms' torques must then
    /// come from [`LanePair::torque`] (which loads the rest where it falls back to one arm at a
    /// time); without, the kernels are complete (any torque path). With `observer` the kernels
    /// always get what `ArmKernel::mass_times` and `ArmKernel::balance` read.
    pub fn evaluate(
        &mut self,
        kernels: [&mut ArmKernel; 2],
        inner: [&InnerLoop; 2],
        q: [&[f64]; 2],
        dq: [&[f64]; 2],
        lane_torque: bool,
        observer: bool,
        ee: [&mut EndEffectorState; 2],
    ) -> [Result<(), NotPositiveDefinite>; 2] {
        let (t, o) = (lane_torque, observer);
        let [ea, eb] = ee;
        let [s0, s1] = match (self, kernels) {
            (LanePair::J6(p), [ArmKernel::J6(a), ArmKernel::J6(b)]) => {
                p.evaluate([a, b], q, dq, t, o)
            }
            (LanePair::J7(p), [ArmKernel::J7(a), ArmKernel::J7(b)]) => {
                p.evaluate([a, b], q, dq, t, o)
            }
            (LanePair::J8(p), [ArmKernel::J8(a), ArmKernel::J8(b)]) => {
                p.evaluate([a, b], q, dq, t, o)
            }
            // not the pair's kernels: one at a time
            (_, [a, b]) => {
                return [
                    a.evaluate(inner[0], q[0], dq[0]).map(|e| *ea = e),
                    b.evaluate(inner[1], q[1], dq[1]).map(|e| *eb = e),
                ];
            }
        };
        // written in place (an arm whose M is not positive definite keeps its last state)
        [
            s0.map(|e| end_effector_into(inner[0], e, ea)),
            s1.map(|e| end_effector_into(inner[1], e, eb)),
        ]
    }
}

impl LanePair {
    /// The next `torque` must not use the pair's lanes (the arms were evaluated otherwise).
    pub fn discard(&mut self) {
        match self {
            LanePair::J6(p) => p.pending = false,
            LanePair::J7(p) => p.pending = false,
            LanePair::J8(p) => p.pending = false,
        }
    }

    /// `ArmKernel::torque` of arm a, then of arm b (not run if a fails: see
    /// [`PairTorqueResult`]), bit-identical to the one-arm calls; in SIMD lanes after a
    /// `lane_torque` evaluate, one arm at a time otherwise or where the lanes would branch apart.
    pub fn torque(
        &mut self,
        kernels: [&mut ArmKernel; 2],
        inner: [&mut InnerLoop; 2],
        x: &PairTorqueInputs,
        tau: [&mut DVector<f64>; 2],
        report: [&mut InnerLoopReport; 2],
    ) -> PairTorqueResult {
        match (self, kernels) {
            (LanePair::J6(p), [ArmKernel::J6(a), ArmKernel::J6(b)]) => {
                p.torque([a, b], inner, x, tau, report)
            }
            (LanePair::J7(p), [ArmKernel::J7(a), ArmKernel::J7(b)]) => {
                p.torque([a, b], inner, x, tau, report)
            }
            (LanePair::J8(p), [ArmKernel::J8(a), ArmKernel::J8(b)]) => {
                p.torque([a, b], inner, x, tau, report)
            }
            (_, [a, b]) => {
                let ([ia, ib], [ta, tb], [ra, rb]) = (inner, tau, report);
                let r0 = a.torque(
                    ia,
                    x.q[0],
                    x.dq[0],
                    x.acc[0],
                    x.bias[0],
                    x.wrench[0],
                    ta,
                    ra,
                );
                if r0.is_err() || ta.iter().any(|v| !v.is_finite()) {
                    return (r0, None);
                }
                (
                    r0,
                    Some(b.torque(
                        ib,
                        x.q[1],
                        x.dq[1],
                        x.acc[1],
                        x.bias[1],
                        x.wrench[1],
                        tb,
                        rb,
                    )),
                )
            }
        }
    }
}

/// `end_effector` written into `out`.
#[inline(always)]
fn end_effector_into(
    inner: &InnerLoop,
    (pose, twist, bias): (Pose, Vec6, Vec6),
    out: &mut EndEffectorState,
) {
    let mut quat = Quaternion::from_rotation_matrix(&pose.rot);
    if inner.memory_valid {
        quat = quat.aligned_with(&inner.quat_memory);
    }
    out.pose = pose;
    out.quat = quat;
    out.twist = twist;
    out.bias = bias;
}

/// The control frame's state after `InnerLoop::read_end_effector`'s sign rule for the quaternion.
#[inline]
fn end_effector(inner: &InnerLoop, state: (Pose, Vec6, Vec6)) -> EndEffectorState {
    let mut out = EndEffectorState::default();
    end_effector_into(inner, state, &mut out);
    out
}
