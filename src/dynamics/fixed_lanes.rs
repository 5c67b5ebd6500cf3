//! The fixed-size all-terms pass of [`super::fixed::FixedArm`] for two arms of the same model at
//! once, one arm per SIMD lane.
//!
//! The pass is latency-bound (each body waits for its parent), so computing a second arm in the
//! other half of each 128-bit register costs little more than the first: every scalar of
//! `FixedArm` becomes an [`L2`] (two f64, one per arm), model constants stay scalars shared by
//! both lanes. Same algorithm, same frame conventions and (up to the order of a few sums) the same
//! round-off as `FixedArm`. Only exact sizes (N = nv ≤ `EXACT_MAX`).

use super::fixed::{EXACT_MAX, NotPositiveDefinite, OriginRotation, TooManyJoints, pivot_ok};
use super::model::{JointKind, Model};
use super::spatial::{Mat3, Pose, Vec3, Vec6, rotation_about_axis};
use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// Two f64, lane 0 and lane 1 (one arm each); 16-byte aligned so that it maps onto one SSE2
/// register.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(16))]
pub struct L2(pub [f64; 2]);

impl L2 {
    pub const ZERO: L2 = L2([0.0; 2]);

    /// (x, x)
    #[inline(always)]
    pub fn splat(x: f64) -> L2 {
        L2([x, x])
    }

    #[inline(always)]
    pub fn new(a: f64, b: f64) -> L2 {
        L2([a, b])
    }

    #[inline(always)]
    pub fn lane(self, k: usize) -> f64 {
        self.0[k]
    }

    #[inline(always)]
    pub fn sqrt(self) -> L2 {
        L2([self.0[0].sqrt(), self.0[1].sqrt()])
    }

    /// 1 / x per lane
    #[inline(always)]
    pub fn recip(self) -> L2 {
        L2([1.0 / self.0[0], 1.0 / self.0[1]])
    }
}

impl Add for L2 {
    type Output = L2;
    #[inline(always)]
    fn add(self, o: L2) -> L2 {
        L2([self.0[0] + o.0[0], self.0[1] + o.0[1]])
    }
}

impl Sub for L2 {
    type Output = L2;
    #[inline(always)]
    fn sub(self, o: L2) -> L2 {
        L2([self.0[0] - o.0[0], self.0[1] - o.0[1]])
    }
}

impl Mul for L2 {
    type Output = L2;
    #[inline(always)]
    fn mul(self, o: L2) -> L2 {
        L2([self.0[0] * o.0[0], self.0[1] * o.0[1]])
    }
}

/// lane-wise times a constant shared by both lanes
impl Mul<f64> for L2 {
    type Output = L2;
    #[inline(always)]
    fn mul(self, c: f64) -> L2 {
        L2([self.0[0] * c, self.0[1] * c])
    }
}

impl Neg for L2 {
    type Output = L2;
    #[inline(always)]
    fn neg(self) -> L2 {
        L2([-self.0[0], -self.0[1]])
    }
}

impl AddAssign for L2 {
    #[inline(always)]
    fn add_assign(&mut self, o: L2) {
        *self = *self + o;
    }
}

impl SubAssign for L2 {
    #[inline(always)]
    fn sub_assign(&mut self, o: L2) {
        *self = *self - o;
    }
}

/// A 3-vector per lane.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V3L {
    pub x: L2,
    pub y: L2,
    pub z: L2,
}

impl V3L {
    pub const ZERO: V3L = V3L {
        x: L2::ZERO,
        y: L2::ZERO,
        z: L2::ZERO,
    };

    /// the same constant vector in both lanes
    #[inline(always)]
    pub fn splat(v: &Vec3) -> V3L {
        V3L {
            x: L2::splat(v.x),
            y: L2::splat(v.y),
            z: L2::splat(v.z),
        }
    }

    /// lane 0 = a, lane 1 = b
    #[inline(always)]
    pub fn pack(a: &Vec3, b: &Vec3) -> V3L {
        V3L {
            x: L2::new(a.x, b.x),
            y: L2::new(a.y, b.y),
            z: L2::new(a.z, b.z),
        }
    }

    #[inline(always)]
    pub fn lane(&self, k: usize) -> Vec3 {
        Vec3::new(self.x.0[k], self.y.0[k], self.z.0[k])
    }

    /// a × b
    #[inline(always)]
    pub fn cross(&self, b: &V3L) -> V3L {
        V3L {
            x: self.y * b.z - self.z * b.y,
            y: self.z * b.x - self.x * b.z,
            z: self.x * b.y - self.y * b.x,
        }
    }

    /// a · b
    #[inline(always)]
    pub fn dot(&self, b: &V3L) -> L2 {
        self.x * b.x + self.y * b.y + self.z * b.z
    }

    /// a s (s per lane)
    #[inline(always)]
    pub fn scale(&self, s: L2) -> V3L {
        V3L {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }
}

impl Add for V3L {
    type Output = V3L;
    #[inline(always)]
    fn add(self, o: V3L) -> V3L {
        V3L {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl Sub for V3L {
    type Output = V3L;
    #[inline(always)]
    fn sub(self, o: V3L) -> V3L {
        V3L {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl Mul<f64> for V3L {
    type Output = V3L;
    #[inline(always)]
    fn mul(self, c: f64) -> V3L {
        V3L {
            x: self.x * c,
            y: self.y * c,
            z: self.z * c,
        }
    }
}

impl Neg for V3L {
    type Output = V3L;
    #[inline(always)]
    fn neg(self) -> V3L {
        V3L {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
}

impl AddAssign for V3L {
    #[inline(always)]
    fn add_assign(&mut self, o: V3L) {
        *self = *self + o;
    }
}

/// A 3x3 matrix per lane, row-major: `m[r][c]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct M3L {
    pub m: [[L2; 3]; 3],
}

impl M3L {
    pub const ZERO: M3L = M3L {
        m: [[L2::ZERO; 3]; 3],
    };
    pub const IDENTITY: M3L = M3L {
        m: [
            [L2([1.0; 2]), L2::ZERO, L2::ZERO],
            [L2::ZERO, L2([1.0; 2]), L2::ZERO],
            [L2::ZERO, L2::ZERO, L2([1.0; 2])],
        ],
    };

    /// lane 0 = a, lane 1 = b
    #[inline(always)]
    pub fn pack(a: &Mat3, b: &Mat3) -> M3L {
        let mut m = [[L2::ZERO; 3]; 3];
        for (r, row) in m.iter_mut().enumerate() {
            for (c, e) in row.iter_mut().enumerate() {
                *e = L2::new(a[(r, c)], b[(r, c)]);
            }
        }
        M3L { m }
    }

    #[inline(always)]
    pub fn lane(&self, k: usize) -> Mat3 {
        let e = |r: usize, c: usize| self.m[r][c].0[k];
        Mat3::new(
            e(0, 0),
            e(0, 1),
            e(0, 2),
            e(1, 0),
            e(1, 1),
            e(1, 2),
            e(2, 0),
            e(2, 1),
            e(2, 2),
        )
    }

    #[inline(always)]
    pub fn column(&self, c: usize) -> V3L {
        V3L {
            x: self.m[0][c],
            y: self.m[1][c],
            z: self.m[2][c],
        }
    }

    #[inline(always)]
    pub fn from_columns(c0: V3L, c1: V3L, c2: V3L) -> M3L {
        M3L {
            m: [[c0.x, c1.x, c2.x], [c0.y, c1.y, c2.y], [c0.z, c1.z, c2.z]],
        }
    }

    /// A v (v per lane)
    #[inline(always)]
    pub fn mul_v(&self, v: &V3L) -> V3L {
        let m = &self.m;
        V3L {
            x: m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            y: m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            z: m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z,
        }
    }

    /// A v (v a constant shared by both lanes)
    #[inline(always)]
    pub fn mul_const_v(&self, v: &Vec3) -> V3L {
        self.mul_v(&V3L::splat(v))
    }

    /// A v for a constant v given as (x, x) pairs, skipping its exactly-zero components (the same
    /// sum of the other products, in the same order, as `FixedArm`'s `mul_sparse`)
    #[inline(always)]
    pub fn mul_sparse_l(&self, v: &[L2; 3]) -> V3L {
        let mut out: Option<V3L> = None;
        for k in 0..3 {
            if v[k].0[0] != 0.0 {
                let t = self.column(k).scale(v[k]);
                out = Some(match out {
                    None => t,
                    Some(o) => o + t,
                });
            }
        }
        out.unwrap_or(V3L::ZERO)
    }

    /// the same constant matrix in both lanes
    #[inline(always)]
    pub fn splat(a: &Mat3) -> M3L {
        M3L::pack(a, a)
    }

    /// A B (B a constant shared by both lanes)
    #[inline(always)]
    pub fn mul_const_m(&self, b: &Mat3) -> M3L {
        let mut out = [[L2::ZERO; 3]; 3];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, e) in row.iter_mut().enumerate() {
                *e = self.m[r][0] * b[(0, c)] + self.m[r][1] * b[(1, c)] + self.m[r][2] * b[(2, c)];
            }
        }
        M3L { m: out }
    }

    /// A R_o for a signed permutation R_o (`fixed::mul_signed_permutation`, per lane)
    #[inline(always)]
    pub fn mul_signed_permutation(&self, p: &[(usize, f64); 3]) -> M3L {
        let col = |c: usize| {
            let v = self.column(p[c].0);
            if p[c].1 < 0.0 { -v } else { v }
        };
        M3L::from_columns(col(0), col(1), col(2))
    }

    /// A B (both per lane)
    #[inline(always)]
    pub fn mul_m(&self, b: &M3L) -> M3L {
        let mut out = [[L2::ZERO; 3]; 3];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, e) in row.iter_mut().enumerate() {
                *e = self.m[r][0] * b.m[0][c] + self.m[r][1] * b.m[1][c] + self.m[r][2] * b.m[2][c];
            }
        }
        M3L { m: out }
    }
}

/// `NONE` as a parent: the body hangs from the fixed base.
const BASE: usize = usize::MAX;

/// Rotation of a joint about its axis, resolved once (as in `FixedArm`).
#[derive(Clone, Copy, Debug, PartialEq)]
enum AxisKind {
    X,
    Y,
    Z,
    General,
}

/// Constants of one body and its joint, shared by both lanes.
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
    /// the rotational inertia about the centre of mass is diagonal
    diagonal: bool,
    /// R_o, resolved (as in `FixedArm`)
    origin_kind: OriginRotation,
    /// the constants the sweep multiplies by, broadcast to both lanes once (an aligned operand
    /// per product instead of a load and a shuffle)
    lanes: BodyLanes,
}

/// Body constants as (x, x) pairs.
#[derive(Clone, Copy, Debug)]
struct BodyLanes {
    /// joint frame origin p_o in the parent body frame, m (3)
    origin_pos: [L2; 3],
    /// ±1 of a principal joint axis
    sign: L2,
    /// mass, kg
    mass: L2,
    /// centre of mass in the body frame, m (3)
    com: [L2; 3],
    /// rotational inertia about the centre of mass, body axes, kg.m² (3x3)
    inertia: [[L2; 3]; 3],
}

impl BodyLanes {
    fn of(origin_pos: &Vec3, sign: f64, mass: f64, com: &Vec3, inertia: &Mat3) -> BodyLanes {
        let splat3 = |v: &Vec3| [L2::splat(v.x), L2::splat(v.y), L2::splat(v.z)];
        BodyLanes {
            origin_pos: splat3(origin_pos),
            sign: L2::splat(sign),
            mass: L2::splat(mass),
            com: splat3(com),
            inertia: std::array::from_fn(|r| std::array::from_fn(|c| L2::splat(inertia[(r, c)]))),
        }
    }
}

/// Model constants (one model) and the two-lane workspace; every field has lane k = arm k, all
/// in the model's base frame ("world").
#[derive(Clone, Debug)]
pub struct FixedArmPair<const N: usize> {
    /// every body's parent is the previous body
    chain: bool,
    bodies: [Body; N],
    /// gravity acceleration, world, m/s² (3)
    gravity: Vec3,
    /// body rotation oRᵢ, (N x 3x3)
    pub rot: [M3L; N],
    /// body origin oPᵢ, m (N x 3)
    pub pos: [V3L; N],
    /// world joint axis sᵢ, (N x 3)
    pub axis: [V3L; N],
    /// angular velocity ωᵢ, rad/s (N x 3)
    pub omega: [V3L; N],
    /// velocity of the body origin, m/s (N x 3)
    pub vel: [V3L; N],
    /// angular acceleration at q̈ = 0 without gravity, rad/s² (N x 3)
    pub alpha_bias: [V3L; N],
    /// acceleration of the body origin at q̈ = 0 without gravity, m/s² (N x 3)
    pub acc_bias: [V3L; N],
    /// linear part of the motion subspace about the world origin: pᵢ × sᵢ, or sᵢ (N x 3)
    subspace_lin: [V3L; N],
    /// Newton-Euler force and moment (about the body origin), accumulated over the subtree
    force: [V3L; N],
    moment: [V3L; N],
    /// composite mass, first moment Σ m c and inertia about the world origin of each subtree
    comp_mass: [L2; N],
    comp_first: [V3L; N],
    comp_inertia: [M3L; N],
    /// M(q), lower triangle row-major: `mass[i][j]`, j ≤ i (N x N)
    pub mass: [[L2; N]; N],
    /// C(q, q̇) q̇ + g(q), (N)
    pub nle: [L2; N],
    /// g(q), (N)
    pub gravity_torque: [L2; N],
    /// L with M = L Lᵀ, lower triangle row-major (N x N)
    pub chol: [[L2; N]; N],
    /// 1 / Lᵢᵢ, (N)
    pub chol_inv_diag: [L2; N],
}

impl<const N: usize> FixedArmPair<N> {
    /// Copies the constants of `model` (any tree of revolute and prismatic joints with exactly N
    /// ≤ `EXACT_MAX` joints).
    pub fn new(model: &Model) -> Result<Box<Self>, TooManyJoints> {
        if N > EXACT_MAX || model.nv != N {
            return Err(TooManyJoints {
                joints: model.nv,
                capacity: N,
            });
        }
        let mut bodies = [Body {
            parent: BASE,
            prismatic: false,
            origin: Pose::IDENTITY,
            axis: Vec3::z(),
            axis_kind: AxisKind::Z,
            diagonal: true,
            origin_kind: OriginRotation::Identity,
            lanes: BodyLanes::of(&Vec3::zeros(), 1.0, 0.0, &Vec3::zeros(), &Mat3::zeros()),
        }; N];
        for (b, (j, inertia)) in bodies
            .iter_mut()
            .zip(model.joints.iter().zip(&model.inertias))
        {
            let a = j.axis;
            let (axis_kind, sign) = match (a.x == 0.0, a.y == 0.0, a.z == 0.0) {
                (false, true, true) => (AxisKind::X, a.x.signum()),
                (true, false, true) => (AxisKind::Y, a.y.signum()),
                (true, true, false) => (AxisKind::Z, a.z.signum()),
                _ => (AxisKind::General, 1.0),
            };
            let m = inertia.inertia;
            *b = Body {
                parent: j.parent.unwrap_or(BASE),
                prismatic: j.kind == JointKind::Prismatic,
                origin: j.origin,
                axis: a,
                axis_kind,
                diagonal: m[(0, 1)] == 0.0 && m[(0, 2)] == 0.0 && m[(1, 2)] == 0.0,
                origin_kind: OriginRotation::of(&j.origin.rot),
                lanes: BodyLanes::of(&j.origin.pos, sign, inertia.mass, &inertia.com, &m),
            };
        }
        let chain = model
            .joints
            .iter()
            .enumerate()
            .all(|(i, j)| j.parent == i.checked_sub(1));
        let z = V3L::ZERO;
        Ok(Box::new(FixedArmPair {
            chain,
            bodies,
            gravity: model.gravity,
            rot: [M3L::IDENTITY; N],
            pos: [z; N],
            axis: [z; N],
            omega: [z; N],
            vel: [z; N],
            alpha_bias: [z; N],
            acc_bias: [z; N],
            subspace_lin: [z; N],
            force: [z; N],
            moment: [z; N],
            comp_mass: [L2::ZERO; N],
            comp_first: [z; N],
            comp_inertia: [M3L::ZERO; N],
            mass: [[L2::ZERO; N]; N],
            nle: [L2::ZERO; N],
            gravity_torque: [L2::ZERO; N],
            chol: [[L2::ZERO; N]; N],
            chol_inv_diag: [L2::ZERO; N],
        }))
    }

    /// Number of joints N.
    #[inline(always)]
    pub fn nv(&self) -> usize {
        N
    }

    /// Parent of body i (`None`: the base).
    #[inline]
    pub fn parent(&self, i: usize) -> Option<usize> {
        let p = self.bodies[i].parent;
        (p != BASE).then_some(p)
    }

    /// World pose of body i in lane k.
    #[inline]
    pub fn body_pose(&self, lane: usize, i: usize) -> Pose {
        Pose {
            rot: self.rot[i].lane(lane),
            pos: self.pos[i].lane(lane),
        }
    }

    /// `FixedArm::compute` for both lanes: lane k at (`q[k]`, `v[k]`), each (N).
    #[inline(always)]
    pub fn compute(&mut self, q: [&[f64]; 2], v: [&[f64]; 2]) {
        let (q0, q1, v0, v1) = (&q[0][..N], &q[1][..N], &v[0][..N], &v[1][..N]);
        let a0 = V3L::splat(&-self.gravity);
        // sin and cos of every joint first, in packed arithmetic (bit-identical to
        // `FixedArm::compute`'s one at a time)
        let sin_cos =
            super::trig::sin_cos_pairs::<N>(q0.try_into().unwrap(), q1.try_into().unwrap());
        for i in 0..N {
            let b = &self.bodies[i];
            let bl = &b.lanes;
            let root = b.parent == BASE;
            let p = if root { 0 } else { b.parent };
            let qi = L2::new(q0[i], q1[i]);
            let vi = L2::new(v0[i], v1[i]);
            // oRᵢ = oRλ R_o R_J(qᵢ), oPᵢ = oPλ + oRλ p_o (+ oRᵢ a qᵢ if prismatic); a body on the
            // base takes R_o and p_o as they are
            let (r_o, mut pos) = if root {
                (M3L::splat(&b.origin.rot), V3L::splat(&b.origin.pos))
            } else {
                let r_p = &self.rot[p];
                (
                    match &b.origin_kind {
                        OriginRotation::Identity => *r_p,
                        OriginRotation::SignedPermutation(perm) => r_p.mul_signed_permutation(perm),
                        OriginRotation::General => r_p.mul_const_m(&b.origin.rot),
                    },
                    self.pos[p] + r_p.mul_sparse_l(&bl.origin_pos),
                )
            };
            let (rot, s) = if b.prismatic {
                let s = r_o.mul_const_v(&b.axis);
                pos += s.scale(qi);
                (r_o, s)
            } else {
                let (sn, cs) = (L2(sin_cos[i][0]), L2(sin_cos[i][1]));
                let (c0, c1, c2) = (r_o.column(0), r_o.column(1), r_o.column(2));
                let ss = sn * bl.sign;
                match b.axis_kind {
                    AxisKind::Z => (
                        M3L::from_columns(
                            c0.scale(cs) + c1.scale(ss),
                            c1.scale(cs) - c0.scale(ss),
                            c2,
                        ),
                        c2.scale(bl.sign),
                    ),
                    AxisKind::Y => (
                        M3L::from_columns(
                            c0.scale(cs) - c2.scale(ss),
                            c1,
                            c2.scale(cs) + c0.scale(ss),
                        ),
                        c1.scale(bl.sign),
                    ),
                    AxisKind::X => (
                        M3L::from_columns(
                            c0,
                            c1.scale(cs) + c2.scale(ss),
                            c2.scale(cs) - c1.scale(ss),
                        ),
                        c0.scale(bl.sign),
                    ),
                    AxisKind::General => {
                        let rj = M3L::pack(
                            &rotation_about_axis(&b.axis, q0[i]),
                            &rotation_about_axis(&b.axis, q1[i]),
                        );
                        (r_o.mul_m(&rj), r_o.mul_const_v(&b.axis))
                    }
                }
            };
            // velocities and velocity-product accelerations (r = pᵢ − pλ); on the base: the joint's
            // own velocity, no velocity product
            let sq = s.scale(vi);
            let (vel, acc, w, al) = if root {
                let z = V3L::ZERO;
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
            for row in self.mass.iter_mut() {
                row.fill(L2::ZERO);
            }
        }
        let g = V3L::splat(&self.gravity);
        // backward: body i's own wrench and inertia, then its subtree's (children in descending
        // order, the order in which `FixedArm` accumulates them)
        for i in (0..N).rev() {
            let b = &self.bodies[i];
            let bl = &b.lanes;
            let s = self.axis[i];
            let (rot, pos, w, al, acc) = (
                self.rot[i],
                self.pos[i],
                self.omega[i],
                self.alpha_bias[i],
                self.acc_bias[i],
            );
            // world inertia R I Rᵀ (six distinct entries): t = I Rᵀ, t[k][y] = Σₘ I[k][m] R[y][m]
            let rm = &rot.m;
            let mut t = [[L2::ZERO; 3]; 3];
            for (k, row) in t.iter_mut().enumerate() {
                for (y, e) in row.iter_mut().enumerate() {
                    *e = if b.diagonal {
                        rm[y][k] * bl.inertia[k][k]
                    } else {
                        rm[y][0] * bl.inertia[k][0]
                            + rm[y][1] * bl.inertia[k][1]
                            + rm[y][2] * bl.inertia[k][2]
                    };
                }
            }
            let e =
                |x: usize, y: usize| rm[x][0] * t[0][y] + rm[x][1] * t[1][y] + rm[x][2] * t[2][y];
            let (xx, xy, xz, yy, yz, zz) = (e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2));
            let i_w = M3L {
                m: [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]],
            };
            let c = rot.mul_sparse_l(&bl.com);
            // Newton-Euler body wrench with gravity as base acceleration: f = m a_c,
            // n = I α + ω × I ω + c × f about the body origin
            let f = (acc + a0 + al.cross(&c) + w.cross(&w.cross(&c))).scale(bl.mass);
            let i_w_w = i_w.mul_v(&w);
            let mut mo = i_w.mul_v(&al) + w.cross(&i_w_w) + c.cross(&f);
            let mut f = f;
            // composite inertia about the world origin: Ī = I_w + m (|p_c|² I − p_c p_cᵀ)
            let pc = pos + c;
            let pn = pc.dot(&pc);
            let pcv = [pc.x, pc.y, pc.z];
            let mut ci = i_w;
            for (r_, row) in ci.m.iter_mut().enumerate() {
                for (c_, e) in row.iter_mut().enumerate() {
                    let d = if r_ == c_ {
                        pn - pcv[r_] * pcv[c_]
                    } else {
                        -(pcv[r_] * pcv[c_])
                    };
                    *e += d * bl.mass;
                }
            }
            let (mut cm, mut ch) = (bl.mass, pc.scale(bl.mass));
            let children = if self.chain {
                i + 1..(i + 2).min(N)
            } else {
                i + 1..N
            };
            for c in children.rev() {
                if self.bodies[c].parent != i {
                    continue;
                }
                let (fc, r) = (self.force[c], self.pos[c] - pos);
                f += fc;
                mo += self.moment[c] + r.cross(&fc);
                cm += self.comp_mass[c];
                ch += self.comp_first[c];
                for (dst, src) in ci.m.iter_mut().zip(&self.comp_inertia[c].m) {
                    for (d, s_) in dst.iter_mut().zip(src) {
                        *d += *s_;
                    }
                }
            }
            self.force[i] = f;
            self.moment[i] = mo;
            self.comp_mass[i] = cm;
            self.comp_first[i] = ch;
            self.comp_inertia[i] = ci;
            let v0 = self.subspace_lin[i];
            let (nn, ff) = if b.prismatic {
                self.nle[i] = s.dot(&f);
                self.gravity_torque[i] = -s.dot(&g.scale(cm));
                // F = Ī S with S = (0, s)
                (ch.cross(&v0), v0.scale(cm))
            } else {
                self.nle[i] = s.dot(&mo);
                // gᵢ = −sᵢ · ((h − m pᵢ) × g)
                self.gravity_torque[i] = -s.dot(&(ch - self.pos[i].scale(cm)).cross(&g));
                (ci.mul_v(&s) + ch.cross(&v0), v0.scale(cm) - ch.cross(&s))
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
        }
    }

    /// `FixedArm::factor` for both lanes: L with M = L Lᵀ into `chol` and 1/Lᵢᵢ; the result of
    /// lane k is `[k]`. A failing lane's factor is not usable (NaN or infinite entries from its
    /// first failing pivot on); the other lane is unaffected.
    #[inline(always)]
    pub fn factor(&mut self) -> [Result<(), NotPositiveDefinite>; 2] {
        // every pivot `pivot_ok` ⇔ every √s and 1/√s = (1/s)·√s finite (s ≤ 0, ∞, NaN or an
        // overflowing 1/s gives a NaN or an infinity in one of them): Σ 0·(√s + 1/√s) = 0, one
        // test after the loop
        let mut probe = L2::ZERO;
        for i in 0..N {
            for j in 0..=i {
                let mut s = self.mass[i][j];
                let (li, lj) = (&self.chol[i], &self.chol[j]);
                for k in 0..j {
                    s -= li[k] * lj[k];
                }
                if j < i {
                    self.chol[i][j] = s * self.chol_inv_diag[j];
                } else {
                    let d = s.sqrt();
                    let inv = s.recip() * d;
                    self.chol[i][i] = d;
                    self.chol_inv_diag[i] = inv;
                    probe += (d + inv) * 0.0;
                }
            }
        }
        let mut out = [Ok(()), Ok(())];
        if probe.0[0] == 0.0 && probe.0[1] == 0.0 {
            return out;
        }
        for (k, r) in out.iter_mut().enumerate() {
            if let Some(e) = self.first_failing_pivot(k) {
                *r = Err(e);
            }
        }
        out
    }

    /// The first pivot of lane k that is not `pivot_ok`, recomputed with the same operations as
    /// `factor` (cold: only after a failure).
    #[cold]
    #[inline(never)]
    fn first_failing_pivot(&self, k: usize) -> Option<NotPositiveDefinite> {
        for i in 0..N {
            let mut s = self.mass[i][i].0[k];
            for c in 0..i {
                s -= self.chol[i][c].0[k] * self.chol[i][c].0[k];
            }
            if !pivot_ok(s) {
                return Some(NotPositiveDefinite { pivot: i, value: s });
            }
        }
        None
    }

    /// `FixedArm::point_jacobian` for both lanes: rows [linear; angular] (6 x N, world axes) of
    /// the point `point` (world, per lane) fixed on `body`.
    #[inline(always)]
    pub fn point_jacobian(&self, body: usize, point: &V3L, jac: &mut [[L2; N]; 6]) {
        if !self.chain {
            for row in jac.iter_mut() {
                row.fill(L2::ZERO);
            }
        } else {
            for row in jac.iter_mut() {
                row[body + 1..].fill(L2::ZERO);
            }
        }
        let mut j = body;
        loop {
            let s = self.axis[j];
            let (lin, ang) = if self.bodies[j].prismatic {
                (s, V3L::ZERO)
            } else {
                (s.cross(&(*point - self.pos[j])), s)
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

    /// Twist [ṗ; ω] of `point` (world, per lane) fixed on `body`, world axes: `[lin, ang]`.
    #[inline(always)]
    pub fn point_velocity(&self, body: usize, point: &V3L) -> [V3L; 2] {
        let w = self.omega[body];
        [self.vel[body] + w.cross(&(*point - self.pos[body])), w]
    }

    /// J̇q̇ of `point` (world, per lane) fixed on `body`: [a; α] at q̈ = 0, world axes.
    #[inline(always)]
    pub fn point_bias_acceleration(&self, body: usize, point: &V3L) -> [V3L; 2] {
        let (w, al) = (self.omega[body], self.alpha_bias[body]);
        let r = *point - self.pos[body];
        [
            self.acc_bias[body] + al.cross(&r) + w.cross(&w.cross(&r)),
            al,
        ]
    }
}

/// Lane k of a [lin; ang] pair as a 6-vector.
#[inline(always)]
pub fn lane6(v: &[V3L; 2], k: usize) -> Vec6 {
    let (a, b) = (v[0].lane(k), v[1].lane(k));
    Vec6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// `a` and `b` have the same joints (kind, parent, origin, axis), inertias and gravity, so one
/// [`FixedArmPair`] built from either computes both (names, limits and frames may differ).
pub fn same_dynamics(a: &Model, b: &Model) -> bool {
    a.nv == b.nv
        && a.gravity == b.gravity
        && a.inertias == b.inertias
        && a.joints.iter().zip(&b.joints).all(|(x, y)| {
            x.kind == y.kind && x.parent == y.parent && x.origin == y.origin && x.axis == y.axis
        })
}
