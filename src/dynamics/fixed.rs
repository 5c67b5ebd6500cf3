//! The all-terms pass with compile-time sizes, for controllers whose step must be short.
//!
//! [`FixedArm<N>`] holds the model constants it needs in fixed arrays and computes in one forward
//! and one backward sweep what a control step reads: body poses and world joint axes, body
//! velocities and velocity-product accelerations (for twists and J̇q̇ of any point), M(q) (lower
//! triangle), C(q, q̇) q̇ + g(q), g(q), and the Cholesky factor of M. It is the algorithm of
//! `compute_all_terms` (world-frame Newton-Euler from the bias accelerations, CRBA on composite
//! inertias about the world origin), rearranged: the composite inertias, the Newton-Euler
//! wrenches and the gravity torques (from the composite masses and first moments) share the
//! backward sweep, and M, L and the Jacobians are plain row-major arrays.
//!
//! For N ≤ [`EXACT_MAX`] the joint count is the constant N (loops unroll, no bounds checks);
//! larger N is a capacity and the joint count is read at run time.

use super::model::{JointKind, Model};
use super::spatial::{Mat3, Pose, Vec3, Vec6};

/// Largest N that is an exact joint count; above, N is a capacity.
pub const EXACT_MAX: usize = 8;

/// `NONE` as a parent: the body hangs from the fixed base.
const BASE: usize = usize::MAX;

/// m v for a constant v, skipping its exactly-zero components: the same sum of the remaining
/// products in the same order (joint offsets and centres of mass often have one or two zeros)
#[inline(always)]
pub(crate) fn mul_sparse(m: &Mat3, v: &Vec3) -> Vec3 {
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    let mut first = true;
    for k in 0..3 {
        let c = v[k];
        if c != 0.0 {
            let (tx, ty, tz) = (m[(0, k)] * c, m[(1, k)] * c, m[(2, k)] * c);
            if first {
                (x, y, z) = (tx, ty, tz);
                first = false;
            } else {
                (x, y, z) = (x + tx, y + ty, z + tz);
            }
        }
    }
    Vec3::new(x, y, z)
}

/// A Cholesky pivot s is usable: s > 0 with s and 1/s finite (a NaN fails). The factors then take
/// 1/√s as (1/s)·√s, so that the division runs beside the square root instead of after it on the
/// pivot chain (within 1.5 ulp of 1/√s); a pivot whose reciprocal overflows is rejected with it.
#[inline(always)]
pub(crate) fn pivot_ok(s: f64) -> bool {
    s > 0.0 && s < f64::INFINITY && 1.0 / s < f64::INFINITY
}

/// How R_λ R_o is formed for a joint frame's rotation R_o (resolved once).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum OriginRotation {
    /// R_o = I: R_λ as it is
    Identity,
    /// a signed permutation (quarter-turn frames): column c of R_o is s_c e_{r_c}, given as
    /// (r_c, s_c); column c of R_λ R_o is s_c times column r_c of R_λ
    SignedPermutation([(usize, f64); 3]),
    /// any other rotation: the full product
    General,
}

impl OriginRotation {
    pub(crate) fn of(r: &Mat3) -> OriginRotation {
        if *r == Mat3::identity() {
            return OriginRotation::Identity;
        }
        let mut p = [(0, 1.0); 3];
        for (c, pc) in p.iter_mut().enumerate() {
            let col = r.column(c);
            let mut nonzero = (0..3).filter(|&i| col[i] != 0.0);
            match (nonzero.next(), nonzero.next()) {
                (Some(i), None) if col[i].abs() == 1.0 => *pc = (i, col[i]),
                _ => return OriginRotation::General,
            }
        }
        OriginRotation::SignedPermutation(p)
    }
}

/// A R_o for a signed permutation R_o (`OriginRotation::SignedPermutation`): column c is s_c times column r_c
/// of A, a copy or a negation. Equal to the full product (the dropped terms are products with an
/// exact 0, the kept one a product with ±1), up to the sign of a zero.
#[inline(always)]
pub(crate) fn mul_signed_permutation(a: &Mat3, p: &[(usize, f64); 3]) -> Mat3 {
    let col = |c: usize| {
        let v = a.column(p[c].0).into_owned();
        if p[c].1 < 0.0 { -v } else { v }
    };
    Mat3::from_columns(&[col(0), col(1), col(2)])
}

/// Rotation of a joint about its axis, resolved once.
#[derive(Clone, Copy, Debug, PartialEq)]
enum AxisKind {
    /// ±e_x, ±e_y, ±e_z: two columns of the origin rotation are rotated
    X,
    Y,
    Z,
    /// any other unit axis: Rodrigues
    General,
}

/// Constants of one body and its joint.
#[derive(Clone, Copy, Debug)]
struct Body {
    /// parent body index, `BASE` for the base
    parent: usize,
    prismatic: bool,
    /// joint frame in the parent body frame at q = 0
    origin: Pose,
    /// unit joint axis in the body frame (3)
    axis: Vec3,
    axis_kind: AxisKind,
    /// ±1 of a principal axis
    sign: f64,
    /// mass, kg
    mass: f64,
    /// centre of mass in the body frame, m (3)
    com: Vec3,
    /// rotational inertia about the centre of mass, body axes, kg.m² (3x3)
    inertia: Mat3,
    /// `inertia` is diagonal
    diagonal: bool,
    /// the joint frame's rotation R_o from the parent body frame at q = 0, resolved
    origin_kind: OriginRotation,
}

impl Default for Body {
    fn default() -> Self {
        Body {
            parent: BASE,
            prismatic: false,
            origin: Pose::IDENTITY,
            axis: Vec3::z(),
            axis_kind: AxisKind::Z,
            sign: 1.0,
            mass: 0.0,
            com: Vec3::zeros(),
            inertia: Mat3::zeros(),
            diagonal: true,
            origin_kind: OriginRotation::Identity,
        }
    }
}

/// The model had more joints than the capacity N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooManyJoints {
    pub joints: usize,
    pub capacity: usize,
}

/// M(q) was not positive definite at pivot `pivot`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotPositiveDefinite {
    pub pivot: usize,
    pub value: f64,
}

/// Model constants and workspace of the fixed-size pass (all quantities in the model's base
/// frame, "world" below).
#[derive(Clone, Debug)]
pub struct FixedArm<const N: usize> {
    n: usize,
    /// every body's parent is the previous body (no zero blocks in M and J)
    chain: bool,
    bodies: [Body; N],
    /// gravity acceleration, world, m/s² (3)
    gravity: Vec3,
    /// body rotation oRᵢ, (N x 3x3)
    pub rot: [Mat3; N],
    /// body origin oPᵢ, m (N x 3)
    pub pos: [Vec3; N],
    /// world joint axis sᵢ, (N x 3)
    pub axis: [Vec3; N],
    /// angular velocity ωᵢ, rad/s (N x 3)
    pub omega: [Vec3; N],
    /// velocity of the body origin, m/s (N x 3)
    pub vel: [Vec3; N],
    /// angular acceleration at q̈ = 0 without gravity, rad/s² (N x 3)
    pub alpha_bias: [Vec3; N],
    /// acceleration of the body origin at q̈ = 0 without gravity, m/s² (N x 3)
    pub acc_bias: [Vec3; N],
    /// linear part of the motion subspace about the world origin: pᵢ × sᵢ, or sᵢ (N x 3)
    subspace_lin: [Vec3; N],
    /// Newton-Euler force and moment (about the body origin), accumulated over the subtree
    force: [Vec3; N],
    moment: [Vec3; N],
    /// composite mass, first moment Σ m c and inertia about the world origin of each subtree
    comp_mass: [f64; N],
    comp_first: [Vec3; N],
    comp_inertia: [Mat3; N],
    /// M(q), lower triangle row-major: `mass[i][j]`, j ≤ i (N x N)
    pub mass: [[f64; N]; N],
    /// C(q, q̇) q̇ + g(q), (N)
    pub nle: [f64; N],
    /// g(q), (N)
    pub gravity_torque: [f64; N],
    /// L with M = L Lᵀ, lower triangle row-major (N x N)
    pub chol: [[f64; N]; N],
    /// 1 / Lᵢᵢ, (N)
    pub chol_inv_diag: [f64; N],
}

impl<const N: usize> FixedArm<N> {
    /// Copies the constants of `model` (any tree of revolute and prismatic joints with at most N
    /// joints; exactly N when N ≤ `EXACT_MAX`).
    pub fn new(model: &Model) -> Result<Box<Self>, TooManyJoints> {
        let n = model.nv;
        if n > N || (N <= EXACT_MAX && n != N) {
            return Err(TooManyJoints {
                joints: n,
                capacity: N,
            });
        }
        let mut bodies = [Body::default(); N];
        for (i, (j, inertia)) in model.joints.iter().zip(&model.inertias).enumerate() {
            let a = j.axis;
            let (axis_kind, sign) = match (a.x == 0.0, a.y == 0.0, a.z == 0.0) {
                (false, true, true) => (AxisKind::X, a.x.signum()),
                (true, false, true) => (AxisKind::Y, a.y.signum()),
                (true, true, false) => (AxisKind::Z, a.z.signum()),
                _ => (AxisKind::General, 1.0),
            };
            let m = inertia.inertia;
            bodies[i] = Body {
                parent: j.parent.unwrap_or(BASE),
                prismatic: j.kind == JointKind::Prismatic,
                origin: j.origin,
                axis: a,
                axis_kind,
                sign,
                mass: inertia.mass,
                com: inertia.com,
                inertia: m,
                diagonal: m[(0, 1)] == 0.0 && m[(0, 2)] == 0.0 && m[(1, 2)] == 0.0,
                origin_kind: OriginRotation::of(&j.origin.rot),
            };
        }
        let chain = model
            .joints
            .iter()
            .enumerate()
            .all(|(i, j)| j.parent == i.checked_sub(1));
        let z = Vec3::zeros();
        Ok(Box::new(FixedArm {
            n,
            chain,
            bodies,
            gravity: model.gravity,
            rot: [Mat3::identity(); N],
            pos: [z; N],
            axis: [z; N],
            omega: [z; N],
            vel: [z; N],
            alpha_bias: [z; N],
            acc_bias: [z; N],
            subspace_lin: [z; N],
            force: [z; N],
            moment: [z; N],
            comp_mass: [0.0; N],
            comp_first: [z; N],
            comp_inertia: [Mat3::zeros(); N],
            mass: [[0.0; N]; N],
            nle: [0.0; N],
            gravity_torque: [0.0; N],
            chol: [[0.0; N]; N],
            chol_inv_diag: [0.0; N],
        }))
    }

    /// Number of joints (the constant N when N ≤ `EXACT_MAX`).
    #[inline(always)]
    pub fn nv(&self) -> usize {
        if N <= EXACT_MAX { N } else { self.n }
    }

    /// Parent of body i (`None`: the base).
    #[inline]
    pub fn parent(&self, i: usize) -> Option<usize> {
        let p = self.bodies[i].parent;
        (p != BASE).then_some(p)
    }

    /// The model is a serial chain (parent of body i is i − 1).
    #[inline]
    pub fn is_chain(&self) -> bool {
        self.chain
    }

    /// Gravity acceleration in the base frame, m/s² (3).
    pub fn gravity(&self) -> Vec3 {
        self.gravity
    }

    /// World pose of body i.
    #[inline]
    pub fn body_pose(&self, i: usize) -> Pose {
        Pose {
            rot: self.rot[i],
            pos: self.pos[i],
        }
    }

    /// FK, velocities, bias accelerations, M (lower), C q̇ + g and g in one forward and one
    /// backward sweep (the algorithm of `compute_all_terms`). `q`, `v`: (nv).
    pub fn compute(&mut self, q: &[f64], v: &[f64]) {
        self.sweep::<true>(q, v);
    }

    /// `compute` without g(q) (`gravity_torque` is left as it was): for callers that need g only
    /// on a fault path, where they compute it themselves.
    pub fn compute_without_gravity(&mut self, q: &[f64], v: &[f64]) {
        self.sweep::<false>(q, v);
    }

    #[inline(always)]
    fn sweep<const GRAVITY: bool>(&mut self, q: &[f64], v: &[f64]) {
        let n = self.nv();
        let (q, v) = (&q[..n], &v[..n]);
        let a0 = -self.gravity;
        for i in 0..n {
            let b = &self.bodies[i];
            let root = b.parent == BASE;
            let p = if root { 0 } else { b.parent };
            // oRᵢ = oRλ R_o R_J(qᵢ), oPᵢ = oPλ + oRλ p_o (+ oRᵢ a qᵢ if prismatic); a body on the
            // base takes R_o and p_o as they are
            let (r_o, mut pos) = if root {
                (b.origin.rot, b.origin.pos)
            } else {
                let r_p = &self.rot[p];
                (
                    match &b.origin_kind {
                        OriginRotation::Identity => *r_p,
                        OriginRotation::SignedPermutation(perm) => {
                            mul_signed_permutation(r_p, perm)
                        }
                        OriginRotation::General => r_p * b.origin.rot,
                    },
                    self.pos[p] + mul_sparse(r_p, &b.origin.pos),
                )
            };
            let (rot, s) = if b.prismatic {
                let s = r_o * b.axis;
                pos += s * q[i];
                (r_o, s)
            } else {
                let (sn, cs) = super::trig::sin_cos(q[i]);
                let (c0, c1, c2) = (
                    r_o.column(0).into_owned(),
                    r_o.column(1).into_owned(),
                    r_o.column(2).into_owned(),
                );
                let ss = sn * b.sign;
                match b.axis_kind {
                    AxisKind::Z => (
                        Mat3::from_columns(&[c0 * cs + c1 * ss, c1 * cs - c0 * ss, c2]),
                        c2 * b.sign,
                    ),
                    AxisKind::Y => (
                        Mat3::from_columns(&[c0 * cs - c2 * ss, c1, c2 * cs + c0 * ss]),
                        c1 * b.sign,
                    ),
                    AxisKind::X => (
                        Mat3::from_columns(&[c0, c1 * cs + c2 * ss, c2 * cs - c1 * ss]),
                        c0 * b.sign,
                    ),
                    AxisKind::General => {
                        let r = r_o * super::spatial::rotation_about_axis(&b.axis, q[i]);
                        (r, r_o * b.axis)
                    }
                }
            };
            // velocities and velocity-product accelerations (r = pᵢ − pλ); on the base: the joint's
            // own velocity, no velocity product
            let sq = s * v[i];
            let (vel, acc, w, al) = if root {
                let z = Vec3::zeros();
                if b.prismatic {
                    (sq, z, z, z)
                } else {
                    (z, z, sq, z)
                }
            } else {
                let (p_p, w_p, al_p) = (self.pos[p], self.omega[p], self.alpha_bias[p]);
                let r = pos - p_p;
                let w_x_r = w_p.cross(&r);
                let mut vel = self.vel[p] + w_x_r;
                let mut acc = self.acc_bias[p] + al_p.cross(&r) + w_p.cross(&w_x_r);
                if b.prismatic {
                    vel += sq;
                    acc += w_p.cross(&sq) * 2.0;
                    (vel, acc, w_p, al_p)
                } else {
                    (vel, acc, w_p + sq, al_p + w_p.cross(&sq))
                }
            };
            // world inertia R I Rᵀ (six distinct entries) and centre-of-mass offset R c
            let t = if b.diagonal {
                let rt = rot.transpose();
                Mat3::from_rows(&[
                    rt.row(0) * b.inertia[(0, 0)],
                    rt.row(1) * b.inertia[(1, 1)],
                    rt.row(2) * b.inertia[(2, 2)],
                ])
            } else {
                b.inertia * rot.transpose()
            };
            let e = |x: usize, y: usize| {
                rot[(x, 0)] * t[(0, y)] + rot[(x, 1)] * t[(1, y)] + rot[(x, 2)] * t[(2, y)]
            };
            let (xx, xy, xz, yy, yz, zz) = (e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2));
            let i_w = Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
            let c = mul_sparse(&rot, &b.com);
            // Newton-Euler body wrench with gravity as base acceleration: f = m a_c,
            // n = I α + ω × I ω + c × f about the body origin
            let f = (acc + a0 + al.cross(&c) + w.cross(&w.cross(&c))) * b.mass;
            let i_w_w = i_w * w;
            self.moment[i] = i_w * al + w.cross(&i_w_w) + c.cross(&f);
            self.force[i] = f;
            // composite inertia about the world origin: Ī = I_w + m (|p_c|² I − p_c p_cᵀ)
            let pc = pos + c;
            self.comp_mass[i] = b.mass;
            self.comp_first[i] = pc * b.mass;
            self.comp_inertia[i] =
                i_w + (Mat3::identity() * pc.norm_squared() - pc * pc.transpose()) * b.mass;
            self.subspace_lin[i] = if b.prismatic { s } else { pos.cross(&s) };
            self.rot[i] = rot;
            self.pos[i] = pos;
            self.axis[i] = s;
            self.omega[i] = w;
            self.vel[i] = vel;
            self.alpha_bias[i] = al;
            self.acc_bias[i] = acc;
        }
        if !self.chain {
            for row in self.mass[..n].iter_mut() {
                row[..n].fill(0.0);
            }
        }
        let g = self.gravity;
        for i in (0..n).rev() {
            let b = &self.bodies[i];
            let s = self.axis[i];
            let (f, mo) = (self.force[i], self.moment[i]);
            let (cm, ch, ci) = (self.comp_mass[i], self.comp_first[i], self.comp_inertia[i]);
            let v0 = self.subspace_lin[i];
            let (nn, ff) = if b.prismatic {
                self.nle[i] = s.dot(&f);
                if GRAVITY {
                    self.gravity_torque[i] = -s.dot(&(g * cm));
                }
                // F = Ī S with S = (0, s)
                (ch.cross(&v0), v0 * cm)
            } else {
                self.nle[i] = s.dot(&mo);
                // gᵢ = −sᵢ · ((h − m pᵢ) × g)
                if GRAVITY {
                    self.gravity_torque[i] = -s.dot(&(ch - self.pos[i] * cm).cross(&g));
                }
                (ci * s + ch.cross(&v0), v0 * cm - ch.cross(&s))
            };
            // Mⱼᵢ = Sⱼ · Fᵢ for j = i and its ancestors
            let mut j = i;
            loop {
                let bj = &self.bodies[j];
                let vj = self.subspace_lin[j];
                let m = if bj.prismatic {
                    vj.dot(&ff)
                } else {
                    self.axis[j].dot(&nn) + vj.dot(&ff)
                };
                self.mass[i][j] = m;
                if bj.parent == BASE {
                    break;
                }
                j = bj.parent;
            }
            let p = b.parent;
            if p != BASE {
                let r = self.pos[i] - self.pos[p];
                self.force[p] += f;
                self.moment[p] += mo + r.cross(&f);
                self.comp_mass[p] += cm;
                self.comp_first[p] += ch;
                self.comp_inertia[p] += ci;
            }
        }
    }

    /// L with M = L Lᵀ into `chol` (row-oriented Cholesky–Banachiewicz), and 1/Lᵢᵢ (`pivot_ok`).
    pub fn factor(&mut self) -> Result<(), NotPositiveDefinite> {
        let n = self.nv();
        for i in 0..n {
            for j in 0..=i {
                let mut s = self.mass[i][j];
                let (li, lj) = (&self.chol[i], &self.chol[j]);
                for k in 0..j {
                    s -= li[k] * lj[k];
                }
                if j < i {
                    self.chol[i][j] = s * self.chol_inv_diag[j];
                } else {
                    if !pivot_ok(s) {
                        return Err(NotPositiveDefinite { pivot: i, value: s });
                    }
                    let d = s.sqrt();
                    self.chol[i][i] = d;
                    self.chol_inv_diag[i] = (1.0 / s) * d;
                }
            }
        }
        Ok(())
    }

    /// x ← L⁻¹ x (forward substitution with the factor of `factor`), x: (nv).
    #[inline]
    pub fn solve_lower(&self, x: &mut [f64]) {
        let n = self.nv();
        let x = &mut x[..n];
        for i in 0..n {
            let li = &self.chol[i];
            let mut s = x[i];
            for k in 0..i {
                s -= li[k] * x[k];
            }
            x[i] = s * self.chol_inv_diag[i];
        }
    }

    /// x ← M⁻¹ x = L⁻ᵀ L⁻¹ x, x: (nv).
    pub fn solve(&self, x: &mut [f64]) {
        self.solve_lower(x);
        let n = self.nv();
        let x = &mut x[..n];
        for i in (0..n).rev() {
            let s = x[i] * self.chol_inv_diag[i];
            x[i] = s;
            for (k, xk) in x[..i].iter_mut().enumerate() {
                *xk -= self.chol[i][k] * s;
            }
        }
    }

    /// Rows of the Jacobian (6 x nv, [linear; angular], world axes) of the point `point` (world
    /// coordinates) fixed on `body`: column j is [sⱼ × (point − pⱼ); sⱼ] for a revolute ancestor,
    /// [sⱼ; 0] for a prismatic one, 0 otherwise.
    pub fn point_jacobian(&self, body: usize, point: &Vec3, jac: &mut [[f64; N]; 6]) {
        let n = self.nv();
        if !self.chain {
            for row in jac.iter_mut() {
                row[..n].fill(0.0);
            }
        } else {
            for row in jac.iter_mut() {
                row[body + 1..n].fill(0.0);
            }
        }
        let mut j = body;
        loop {
            let s = self.axis[j];
            let (lin, ang) = if self.bodies[j].prismatic {
                (s, Vec3::zeros())
            } else {
                (s.cross(&(point - self.pos[j])), s)
            };
            jac[0][j] = lin.x;
            jac[1][j] = lin.y;
            jac[2][j] = lin.z;
            jac[3][j] = ang.x;
            jac[4][j] = ang.y;
            jac[5][j] = ang.z;
            let p = self.bodies[j].parent;
            if p == BASE {
                break;
            }
            j = p;
        }
    }

    /// Twist [ṗ; ω] of the point `point` (world) fixed on `body`, world axes.
    #[inline]
    pub fn point_velocity(&self, body: usize, point: &Vec3) -> Vec6 {
        let w = self.omega[body];
        let v = self.vel[body] + w.cross(&(point - self.pos[body]));
        Vec6::new(v.x, v.y, v.z, w.x, w.y, w.z)
    }

    /// J̇q̇ of the point `point` (world) fixed on `body`: [a; α] at q̈ = 0, world axes.
    #[inline]
    pub fn point_bias_acceleration(&self, body: usize, point: &Vec3) -> Vec6 {
        let (w, al) = (self.omega[body], self.alpha_bias[body]);
        let r = point - self.pos[body];
        let a = self.acc_bias[body] + al.cross(&r) + w.cross(&w.cross(&r));
        Vec6::new(a.x, a.y, a.z, al.x, al.y, al.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every signed permutation (rotations and reflections) is recognised and its product equals
    /// the full product; the identity and any other rotation take their own forms.
    #[test]
    fn signed_permutation_products_equal_the_full_products() {
        let a = Mat3::new(0.3, -1.7, 2.9, 4.1, 0.0, -0.6, -2.2, 5.3, 1.1);
        let perms = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ];
        let mut count = 0;
        for p in perms {
            for signs in 0..8 {
                let mut r = Mat3::zeros();
                for (c, &row) in p.iter().enumerate() {
                    r[(row, c)] = if signs >> c & 1 == 1 { -1.0 } else { 1.0 };
                }
                let kind = OriginRotation::of(&r);
                if r == Mat3::identity() {
                    assert_eq!(kind, OriginRotation::Identity);
                    continue;
                }
                let OriginRotation::SignedPermutation(perm) = kind else {
                    panic!("{r} not recognised");
                };
                assert_eq!(mul_signed_permutation(&a, &perm), a * r);
                count += 1;
            }
        }
        assert_eq!(count, 47);
        // cos(π/2) as computed is 6.1e-17, not 0: the full product
        let h = std::f64::consts::FRAC_PI_2;
        let raw = crate::dynamics::spatial::rotation_from_rpy_unrounded(h, 0.0, 0.0);
        assert_eq!(OriginRotation::of(&raw), OriginRotation::General);
        assert_eq!(
            OriginRotation::of(&(Mat3::identity() * 2.0)),
            OriginRotation::General
        );
    }

    /// The pivot test rejects what has no finite 1/√s as (1/s)·√s, and that reciprocal is within
    /// 2 ulp of 1/√s over 60 decades.
    #[test]
    fn pivots_and_their_reciprocal_square_roots() {
        for bad in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, 4e-309] {
            assert!(!pivot_ok(bad), "{bad}");
        }
        for good in [1e-300, 6e-309, 1.0, 1e300, f64::MAX] {
            assert!(pivot_ok(good), "{good}");
        }
        let mut s: f64 = 1e-30;
        while s < 1e30 {
            let (fast, exact) = ((1.0 / s) * s.sqrt(), 1.0 / s.sqrt());
            assert!((fast - exact).abs() <= 2.0 * f64::EPSILON * exact, "{s}");
            s *= 1.37;
        }
    }
}
