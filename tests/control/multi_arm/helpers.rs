//! Test utilities: a deterministic random generator, model and configuration loading, and
//! inverse kinematics by damped least squares.

use nalgebra::DMatrix;
use std::path::PathBuf;
use tandem::control::multi_arm::MultiArmConfig;
use tandem::control::multi_arm::orientation::Quaternion;
use tandem::dynamics::spatial::{Mat3, Pose, Vec3};
use tandem::dynamics::{Data, Model, compute_all_terms, frame_jacobian, load_urdf_file};

/// SplitMix64: deterministic, dependency-free.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// uniform in [lo, hi)
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    pub fn vec3(&mut self, scale: f64) -> Vec3 {
        Vec3::new(
            self.uniform(-scale, scale),
            self.uniform(-scale, scale),
            self.uniform(-scale, scale),
        )
    }
    pub fn unit_vec3(&mut self) -> Vec3 {
        loop {
            let v = self.vec3(1.0);
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
    pub fn quaternion(&mut self) -> Quaternion {
        loop {
            let q = Quaternion::new(self.uniform(-1.0, 1.0), self.vec3(1.0));
            let n = q.norm();
            if n > 0.1 && n <= 1.0 {
                return q.normalized();
            }
        }
    }
    pub fn rotation(&mut self) -> Mat3 {
        self.quaternion().to_rotation_matrix()
    }
}

pub fn repo_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn models_dir() -> PathBuf {
    repo_dir().join("models")
}

pub fn load_iiwa() -> Model {
    load_urdf_file(&models_dir().join("iiwa14.urdf")).expect("iiwa14.urdf loads")
}

/// The iiwa14 with joint 3 locked at 0: a spatial six-joint arm.
pub fn load_iiwa6() -> Model {
    let text = std::fs::read_to_string(models_dir().join("iiwa14.urdf")).unwrap();
    let text = text.replace(
        r#"<joint name="iiwa_joint_3" type="revolute">"#,
        r#"<joint name="iiwa_joint_3" type="fixed">"#,
    );
    let m = tandem::dynamics::parse_urdf(&text).expect("6-joint iiwa parses");
    assert_eq!(m.nv, 6);
    m
}

/// The project's default configuration file.
pub fn default_config() -> MultiArmConfig {
    MultiArmConfig::from_file(&repo_dir().join("tests/control/multi_arm/test_plant.toml"))
        .expect("default configuration parses")
}

/// Joint angles that put `frame` at `target` (world = model base), by damped least squares from
/// `q0`; panics if it does not converge to 1e-10.
pub fn solve_ik(model: &Model, frame: usize, target: &Pose, q0: &[f64]) -> Vec<f64> {
    let n = model.nv;
    let mut data = Data::new(model);
    let mut q = q0.to_vec();
    let dq = vec![0.0; n];
    let mut jac = DMatrix::zeros(6, n);
    let target_q = Quaternion::from_rotation_matrix(&target.rot);
    for _ in 0..2000 {
        compute_all_terms(model, &mut data, &q, &dq);
        let pose = data.frame_pose[frame];
        let cur_q = Quaternion::from_rotation_matrix(&pose.rot);
        let e_p = target.pos - pose.pos;
        let q_err = cur_q.relative_to_self(&target_q).with_positive_scalar();
        let e_o = pose.rot * q_err.to_rotation_vector();
        let err = nalgebra::Vector6::new(e_p.x, e_p.y, e_p.z, e_o.x, e_o.y, e_o.z);
        if err.norm() < 1e-12 {
            return q;
        }
        frame_jacobian(model, &data, frame, &mut jac);
        let jjt = &jac * jac.transpose() + DMatrix::identity(6, 6) * 1e-6;
        let step = jac.transpose()
            * jjt
                .lu()
                .solve(&DMatrix::from_column_slice(6, 1, err.as_slice()))
                .unwrap();
        for i in 0..n {
            q[i] += step[i].clamp(-0.2, 0.2);
        }
    }
    compute_all_terms(model, &mut data, &q, &dq);
    let pose = data.frame_pose[frame];
    let e = (target.pos - pose.pos).norm() + (pose.rot - target.rot).norm();
    assert!(e < 1e-10, "IK did not converge: error {e}");
    q
}

/// Max-abs difference of two slices.
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}
