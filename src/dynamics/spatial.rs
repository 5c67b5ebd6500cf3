//! Rigid transforms and spatial (6D) vectors.
//!
//! Conventions used throughout the crate, as in both papers: a twist is `v = [ṗ; ω]` (linear part
//! first), a wrench is `h = [f; μ]` (force first). Poses are `(R, p)` with `x_parent = R x_child + p`.

use nalgebra::{Matrix3, Vector3, Vector6};

pub type Vec3 = Vector3<f64>;
pub type Mat3 = Matrix3<f64>;
pub type Vec6 = Vector6<f64>;

/// S(a): the skew-symmetric matrix with S(a) b = a × b.
#[inline]
pub fn skew(a: &Vec3) -> Mat3 {
    Mat3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Largest distance of every entry from 0 or ±1 at which a rotation is taken as a quarter-turn
/// frame: cos(π/2) in f64 is 6.1e-17, not 0.
pub const QUARTER_TURN_TOLERANCE: f64 = 1e-12;

/// R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention for `rpy`. Angles that are multiples of
/// π/2 to within f64 rounding give an exact signed permutation matrix (each entry within
/// [`QUARTER_TURN_TOLERANCE`] of 0 or ±1 is rounded to it, only when all nine are), so that
/// quarter-turn joint frames cost no arithmetic in the dynamics (see `signed_permutation`).
pub fn rotation_from_rpy(roll: f64, pitch: f64, yaw: f64) -> Mat3 {
    snap_quarter_turn(rotation_from_rpy_unrounded(roll, pitch, yaw))
}

/// `r` with every entry rounded to 0 or ±1 if every entry is within [`QUARTER_TURN_TOLERANCE`]
/// of one of them, else `r` unchanged.
pub fn snap_quarter_turn(r: Mat3) -> Mat3 {
    let snapped = r.map(|x| x.round());
    let near = r
        .iter()
        .zip(snapped.iter())
        .all(|(x, s)| s.abs() <= 1.0 && (x - s).abs() <= QUARTER_TURN_TOLERANCE);
    if near {
        snapped.map(|x| if x == 0.0 { 0.0 } else { x })
    } else {
        r
    }
}

/// R = Rz(yaw) Ry(pitch) Rx(roll) as computed, without the quarter-turn rounding.
pub fn rotation_from_rpy_unrounded(roll: f64, pitch: f64, yaw: f64) -> Mat3 {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Mat3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// Rodrigues: rotation by `angle` about the unit vector `axis`, R = I + sin θ S(a) + (1 − cos θ) S(a)².
#[inline]
pub fn rotation_about_axis(axis: &Vec3, angle: f64) -> Mat3 {
    let (s, c) = super::trig::sin_cos(angle);
    let t = 1.0 - c;
    let (x, y, z) = (axis.x, axis.y, axis.z);
    Mat3::new(
        t * x * x + c,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        t * y * y + c,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        t * z * z + c,
    )
}

/// A rigid transform (R, p): maps child coordinates to parent coordinates, x ↦ R x + p.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// rotation of the child frame in the parent frame, (3x3)
    pub rot: Mat3,
    /// origin of the child frame in the parent frame, (3)
    pub pos: Vec3,
}

impl Default for Pose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Pose {
    pub const IDENTITY: Pose = Pose {
        rot: Mat3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        pos: Vec3::new(0.0, 0.0, 0.0),
    };

    pub fn new(rot: Mat3, pos: Vec3) -> Self {
        Self { rot, pos }
    }

    /// Pose from URDF `xyz` and `rpy`.
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self {
            rot: rotation_from_rpy(rpy[0], rpy[1], rpy[2]),
            pos: Vec3::new(xyz[0], xyz[1], xyz[2]),
        }
    }

    /// Composition a ∘ b: (R_a R_b, R_a p_b + p_a).
    #[inline]
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose {
            rot: self.rot * other.rot,
            pos: self.rot * other.pos + self.pos,
        }
    }

    /// Inverse (Rᵀ, −Rᵀ p).
    #[inline]
    pub fn inverse(&self) -> Pose {
        let rt = self.rot.transpose();
        Pose {
            rot: rt,
            pos: -(rt * self.pos),
        }
    }

    /// Maps a point from child to parent coordinates: R x + p.
    #[inline]
    pub fn transform_point(&self, x: &Vec3) -> Vec3 {
        self.rot * x + self.pos
    }

    /// Maps a free vector from child to parent coordinates: R x.
    #[inline]
    pub fn transform_vector(&self, x: &Vec3) -> Vec3 {
        self.rot * x
    }
}

/// Splits a 6-vector into its first (linear/force) and last (angular/moment) 3-vectors.
#[inline]
pub fn split6(v: &Vec6) -> (Vec3, Vec3) {
    (Vec3::new(v[0], v[1], v[2]), Vec3::new(v[3], v[4], v[5]))
}

/// Joins two 3-vectors into [a; b].
#[inline]
pub fn join6(a: &Vec3, b: &Vec3) -> Vec6 {
    Vec6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// Twist of the same rigid motion observed at the point shifted by r: v' = v + ω × r, ω' = ω.
#[inline]
pub fn shift_twist(twist: &Vec6, r: &Vec3) -> Vec6 {
    let (v, w) = split6(twist);
    join6(&(v + w.cross(r)), &w)
}

/// Wrench [f; μ] moved to a point shifted by r: f' = f, μ' = μ − r × f.
#[inline]
pub fn shift_wrench(wrench: &Vec6, r: &Vec3) -> Vec6 {
    let (f, m) = split6(wrench);
    join6(&f, &(m - r.cross(&f)))
}

/// Rotates both halves of a twist or wrench: [R a; R b].
#[inline]
pub fn rotate6(rot: &Mat3, v: &Vec6) -> Vec6 {
    let (a, b) = split6(v);
    join6(&(rot * a), &(rot * b))
}

/// Spatial cross product of twists (motion × motion), in [v; ω] order:
/// [v1; ω1] × [v2; ω2] = [ω1 × v2 + v1 × ω2; ω1 × ω2].
#[inline]
pub fn motion_cross(a: &Vec6, b: &Vec6) -> Vec6 {
    let (v1, w1) = split6(a);
    let (v2, w2) = split6(b);
    join6(&(w1.cross(&v2) + v1.cross(&w2)), &w1.cross(&w2))
}

/// Dual cross product (motion ×* force), in [v; ω] and [f; μ] order:
/// [v; ω] ×* [f; μ] = [ω × f; ω × μ + v × f].
#[inline]
pub fn force_cross(a: &Vec6, h: &Vec6) -> Vec6 {
    let (v, w) = split6(a);
    let (f, m) = split6(h);
    join6(&w.cross(&f), &(w.cross(&m) + v.cross(&f)))
}

/// Power of a wrench on a twist, hᵀ v.
#[inline]
pub fn power(h: &Vec6, v: &Vec6) -> f64 {
    h.dot(v)
}

/// Projects a 3×3 matrix onto the nearest rotation (via SVD); used after accumulating roundoff.
pub fn orthonormalize(r: &Mat3) -> Mat3 {
    let svd = r.svd(true, true);
    let (u, vt) = (svd.u.unwrap(), svd.v_t.unwrap());
    let mut d = Mat3::identity();
    if (u * vt).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    u * d * vt
}

/// Rotation vector θ u of R (log map), robust near θ = 0 and θ = π.
pub fn rotation_log(r: &Mat3) -> Vec3 {
    let cos = ((r.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let angle = cos.acos();
    let axial = Vec3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    );
    if angle < 1e-6 {
        // sin θ ≈ θ: axial = 2 sin θ u ≈ 2 θ u
        return axial * 0.5;
    }
    if angle > std::f64::consts::PI - 1e-6 {
        // R ≈ 2 u uᵀ − I: take the best-conditioned column of (R + I) / 2
        let b = (r + Mat3::identity()) * 0.5;
        let k = (0..3)
            .max_by(|&i, &j| b[(i, i)].total_cmp(&b[(j, j)]))
            .unwrap_or(0);
        let mut u = b.column(k).into_owned() / b[(k, k)].max(1e-300).sqrt();
        if u.dot(&axial) < 0.0 {
            u = -u;
        }
        return u.normalize() * angle;
    }
    axial * (angle / (2.0 * angle.sin()))
}

/// Exponential map: rotation of angle |φ| about φ / |φ|.
pub fn rotation_exp(phi: &Vec3) -> Mat3 {
    let angle = phi.norm();
    if angle < 1e-12 {
        return Mat3::identity() + skew(phi);
    }
    rotation_about_axis(&(phi / angle), angle)
}
