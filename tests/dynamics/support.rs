//! Shared helpers of the dynamics tests: models, a seeded generator of states, finite
//! differences and comparisons.

use nalgebra::{DMatrix, DVector};
use std::path::PathBuf;
use tandem::dynamics::*;

/// Path relative to the crate root.
pub fn repo_path(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// A shipped model (`models/<name>.urdf`) or a test model (`tests/dynamics/urdf/<name>.urdf`).
pub fn load(name: &str) -> Model {
    let shipped = repo_path(&format!("models/{name}.urdf"));
    let path = if shipped.exists() {
        shipped
    } else {
        repo_path(&format!("tests/dynamics/urdf/{name}.urdf"))
    };
    load_urdf_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The models every generic property is checked on, with the frame used as end effector.
pub const MODELS: [(&str, &str); 6] = [
    ("iiwa14", "iiwa_link_ee"),
    ("ur5e", "tool0"),
    ("planar3", "tip"),
    ("planar6", "tip"),
    ("tree", "tool"),
    ("cartpole", "pole"),
];

/// Random states per model and property.
pub const STATES: usize = 25;

/// splitmix64: a small seeded generator, so that every run checks the same states.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }

    pub fn vec(&mut self, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(lo, hi)).collect()
    }

    /// q inside the joint limits (±π for unlimited revolute, ±0.5 m for unlimited prismatic).
    pub fn q(&mut self, model: &Model) -> Vec<f64> {
        model
            .joints
            .iter()
            .map(|j| {
                let inf = if j.kind == JointKind::Revolute {
                    std::f64::consts::PI
                } else {
                    0.5
                };
                let lo = if j.limits.lower.is_finite() {
                    j.limits.lower
                } else {
                    -inf
                };
                let hi = if j.limits.upper.is_finite() {
                    j.limits.upper
                } else {
                    inf
                };
                self.uniform(lo, hi)
            })
            .collect()
    }

    /// A random (q, q̇, q̈) with |q̇| < 2 and |q̈| < 5.
    pub fn state(&mut self, model: &Model) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let q = self.q(model);
        (
            q,
            self.vec(model.nv, -2.0, 2.0),
            self.vec(model.nv, -5.0, 5.0),
        )
    }
}

/// log(R): the rotation vector θ a with R = exp(S(θ a)), from θ = atan2(|w|, (tr R − 1)/2) and
/// w = vee(R − Rᵀ)/2 = sin θ a, accurate for small angles (unlike acos of the trace). θ < π assumed.
pub fn rotation_log(r: &Mat3) -> Vec3 {
    let w = Vec3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * 0.5;
    let s = w.norm();
    let c = (r.trace() - 1.0) * 0.5;
    let theta = s.atan2(c);
    assert!(
        theta < 3.0,
        "rotation_log: angle {theta} too close to π for this helper"
    );
    if s < 1e-300 {
        Vec3::zeros()
    } else {
        w * (theta / s)
    }
}

/// q + t d.
pub fn step(q: &[f64], d: &[f64], t: f64) -> Vec<f64> {
    q.iter().zip(d).map(|(a, b)| a + t * b).collect()
}

/// Unit vector e_i of length n.
pub fn unit(n: usize, i: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[i] = 1.0;
    e
}

/// ‖a − b‖∞ / max(‖b‖∞, 1): relative for large values, absolute for small ones.
pub fn err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let diff = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let scale = b.iter().map(|y| y.abs()).fold(1.0, f64::max);
    if diff.is_nan() {
        f64::INFINITY
    } else {
        diff / scale
    }
}

/// Asserts `err(a, b) <= tol`, naming what was compared.
#[track_caller]
pub fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    let e = err(a, b);
    assert!(
        e <= tol,
        "{what}: error {e:.3e} above {tol:.1e}\n  got      {a:?}\n  expected {b:?}"
    );
}

pub fn dvec(v: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(v)
}

/// Column-major entries of a matrix.
pub fn flat(m: &DMatrix<f64>) -> &[f64] {
    m.as_slice()
}

/// World pose of `frame` at q.
pub fn frame_pose_at(model: &Model, data: &mut Data, frame: usize, q: &[f64]) -> Pose {
    forward_kinematics(model, data, q);
    data.frame_pose[frame]
}

/// J (6 x nv) of `frame` at q.
pub fn jacobian_at(model: &Model, data: &mut Data, frame: usize, q: &[f64]) -> DMatrix<f64> {
    forward_kinematics(model, data, q);
    let mut jac = DMatrix::zeros(6, model.nv);
    frame_jacobian(model, data, frame, &mut jac);
    jac
}

/// M(q) as an owned matrix.
pub fn mass_at(model: &Model, data: &mut Data, q: &[f64]) -> DMatrix<f64> {
    crba(model, data, q).clone()
}
