//! A Rust test plant without MuJoCo: N arms (forward dynamics) holding a rigid box through stiff
//! six-axis spring-dampers at the flanges, integrated by semi-implicit Euler. The wrist sensors
//! report the coupling wrench that each flange applies to the box, in the flange frame (the
//! controller's sign convention), so the closed loop checks the signs of the whole chain.

use super::helpers::{models_dir, solve_ik};
use nalgebra::{DMatrix, DVector};
use tandem::control::multi_arm::orientation::Quaternion;
use tandem::control::multi_arm::{Inputs, MultiArmConfig};
use tandem::dynamics::spatial::{Mat3, Pose, Vec3, Vec6};
use tandem::dynamics::{
    Data, Model, forward_dynamics, forward_kinematics, forward_velocities, frame_jacobian,
    frame_velocity, load_urdf_file,
};

pub struct Arm {
    pub model: Model,
    data: Data,
    pub base: Pose,
    pub flange: usize,
    pub q: Vec<f64>,
    pub dq: Vec<f64>,
    /// flange pose in the box frame (true geometry)
    attach: Pose,
    jac: DMatrix<f64>,
    applied: DVector<f64>,
    /// coupling wrench the flange applies to the box at the flange origin, world frame
    pub wrench: Vec6,
    /// the same in the flange (sensor) frame
    pub sensor: Vec6,
    /// viscous joint friction the controller does not model, N.m.s/rad (n, or empty for none)
    pub viscous: Vec<f64>,
    /// link-side joint torque a joint torque sensor reads: the torque held less the friction,
    /// N.m (n; 0 before the first `advance`, as a plant that has received no command)
    pub joint_torque: Vec<f64>,
}

pub struct Plant {
    pub arms: Vec<Arm>,
    /// box pose, world
    pub pos: Vec3,
    pub rot: Mat3,
    /// box linear and angular velocity, world
    pub vel: Vec3,
    pub omega: Vec3,
    pub mass: f64,
    /// inertia about the centre, box frame
    pub inertia: Mat3,
    pub gravity: Vec3,
    /// external force and moment on the box centre, world
    pub ext_force: Vec3,
    pub ext_moment: Vec3,
    pub k_lin: f64,
    pub d_lin: f64,
    pub k_rot: f64,
    pub d_rot: f64,
    /// integration step, s
    pub dt: f64,
    pub time: f64,
}

impl Plant {
    /// Arms and box from a controller configuration; `true_sticks` overrides the sticks the
    /// controller believes (grasp geometry error). Joint angles from IK so the springs start
    /// unstrained, with the box at `box_pos` aligned with the world.
    pub fn from_config(
        cfg: &MultiArmConfig,
        true_sticks: Option<&[Vec3]>,
        box_pos: Vec3,
        guesses: &[Vec<f64>],
    ) -> Plant {
        let mut arms = Vec::new();
        for (k, a) in cfg.arms.iter().enumerate() {
            let mut model = load_urdf_file(&models_dir().join(&a.urdf)).unwrap();
            let base = Pose::from_xyz_rpy(a.base_xyz, a.base_rpy);
            model.gravity =
                base.rot.transpose() * Vec3::new(cfg.gravity[0], cfg.gravity[1], cfg.gravity[2]);
            let flange = model.frame_id(&a.ee_frame).unwrap();
            let stick = true_sticks.map_or(Vec3::new(a.stick[0], a.stick[1], a.stick[2]), |s| s[k]);
            let grasp = Pose::from_xyz_rpy([0.0; 3], a.grasp_rpy).rot;
            // flange in the box frame: at −stick, rotated by the inverse grasp rotation
            let attach = Pose {
                rot: grasp.transpose(),
                pos: -stick,
            };
            let target_world = Pose {
                rot: Mat3::identity(),
                pos: box_pos,
            }
            .compose(&attach);
            let target_base = base.inverse().compose(&target_world);
            let q = solve_ik(&model, flange, &target_base, &guesses[k]);
            let n = model.nv;
            arms.push(Arm {
                data: Data::new(&model),
                base,
                flange,
                q,
                dq: vec![0.0; n],
                attach,
                jac: DMatrix::zeros(6, n),
                applied: DVector::zeros(n),
                wrench: Vec6::zeros(),
                sensor: Vec6::zeros(),
                viscous: Vec::new(),
                joint_torque: vec![0.0; n],
                model,
            });
        }
        let inertia = match &cfg.object.inertia {
            tandem::control::multi_arm::Matrix3Spec::Diagonal(d) => {
                Mat3::from_diagonal(&Vec3::new(d[0], d[1], d[2]))
            }
            _ => panic!("test plant expects a diagonal inertia"),
        };
        let mut plant = Plant {
            arms,
            pos: box_pos,
            rot: Mat3::identity(),
            vel: Vec3::zeros(),
            omega: Vec3::zeros(),
            mass: cfg.object.mass,
            inertia,
            gravity: Vec3::new(cfg.gravity[0], cfg.gravity[1], cfg.gravity[2]),
            ext_force: Vec3::zeros(),
            ext_moment: Vec3::zeros(),
            k_lin: 2e5,
            d_lin: 500.0,
            k_rot: 2e3,
            d_rot: 5.0,
            // ω·dt ≈ 0.15 for the stiffest coupling mode (semi-implicit Euler is stable below 2)
            dt: 2.5e-4,
            time: 0.0,
        };
        plant.update_coupling();
        plant
    }

    /// Coupling wrenches at the current state (also the sensor readings).
    pub fn update_coupling(&mut self) {
        for a in self.arms.iter_mut() {
            forward_kinematics(&a.model, &mut a.data, &a.q);
            forward_velocities(&a.model, &mut a.data, &a.dq);
            let fp = a.base.compose(&a.data.frame_pose[a.flange]);
            let tw = frame_velocity(&a.model, &a.data, a.flange);
            let v_f = a.base.rot * Vec3::new(tw[0], tw[1], tw[2]);
            let w_f = a.base.rot * Vec3::new(tw[3], tw[4], tw[5]);
            let r_att = self.rot * a.attach.pos;
            let p_att = self.pos + r_att;
            let rot_att = self.rot * a.attach.rot;
            let v_att = self.vel + self.omega.cross(&r_att);
            let e = fp.pos - p_att;
            let de = v_f - v_att;
            let phi = Quaternion::from_rotation_matrix(&(fp.rot * rot_att.transpose()))
                .to_rotation_vector();
            let f = e * self.k_lin + de * self.d_lin;
            let m = phi * self.k_rot + (w_f - self.omega) * self.d_rot;
            a.wrench = Vec6::new(f.x, f.y, f.z, m.x, m.y, m.z);
            let fs = fp.rot.transpose() * f;
            let ms = fp.rot.transpose() * m;
            a.sensor = Vec6::new(fs.x, fs.y, fs.z, ms.x, ms.y, ms.z);
        }
    }

    /// Integrates `duration` with the joint torques held.
    pub fn advance(&mut self, torques: &[&[f64]], duration: f64) {
        let n = (duration / self.dt).round() as usize;
        for _ in 0..n {
            self.update_coupling();
            let (mut f_box, mut m_box) =
                (self.mass * self.gravity + self.ext_force, self.ext_moment);
            for (a, tau) in self.arms.iter_mut().zip(torques) {
                let f = Vec3::new(a.wrench[0], a.wrench[1], a.wrench[2]);
                let m = Vec3::new(a.wrench[3], a.wrench[4], a.wrench[5]);
                let fp = a.base.transform_point(&a.data.frame_pose[a.flange].pos);
                f_box += f;
                m_box += m + (fp - self.pos).cross(&f);
                // the arm feels −h at the flange (eq. 1: M q̈ + C q̇ + g = τ − Jᵀ h), base frame
                frame_jacobian(&a.model, &a.data, a.flange, &mut a.jac);
                let fb = a.base.rot.transpose() * f;
                let mb = a.base.rot.transpose() * m;
                let hb = [fb.x, fb.y, fb.z, mb.x, mb.y, mb.z];
                for i in 0..a.model.nv {
                    let mut s = 0.0;
                    for r in 0..6 {
                        s += a.jac[(r, i)] * hb[r];
                    }
                    a.applied[i] = tau[i] - s - a.viscous.get(i).map_or(0.0, |d| d * a.dq[i]);
                }
                let ddq =
                    forward_dynamics(&a.model, &mut a.data, &a.q, &a.dq, a.applied.as_slice())
                        .unwrap();
                for i in 0..a.model.nv {
                    a.dq[i] += ddq[i] * self.dt;
                    a.q[i] += a.dq[i] * self.dt;
                }
            }
            self.vel += f_box / self.mass * self.dt;
            self.pos += self.vel * self.dt;
            let wb = self.rot.transpose() * self.omega;
            let mb = self.rot.transpose() * m_box;
            let dwb = self.inertia.try_inverse().unwrap() * (mb - wb.cross(&(self.inertia * wb)));
            self.omega += self.rot * dwb * self.dt;
            self.rot = Quaternion::from_rotation_vector(&(self.omega * self.dt))
                .mul(&Quaternion::from_rotation_matrix(&self.rot))
                .to_rotation_matrix();
            self.time += self.dt;
        }
        self.update_coupling();
        for (a, tau) in self.arms.iter_mut().zip(torques) {
            for i in 0..a.model.nv {
                a.joint_torque[i] = tau[i] - a.viscous.get(i).map_or(0.0, |d| d * a.dq[i]);
            }
        }
    }

    /// Writes joint states, sensor readings and the time into the controller inputs.
    pub fn write_inputs(&self, inputs: &mut Inputs) {
        inputs.time = self.time;
        for (a, i) in self.arms.iter().zip(inputs.arms.iter_mut()) {
            i.q.copy_from_slice(&a.q);
            i.dq.copy_from_slice(&a.dq);
            i.wrench = a.sensor;
            i.joint_torque.copy_from_slice(&a.joint_torque);
        }
    }

    pub fn box_quat(&self) -> Quaternion {
        Quaternion::from_rotation_matrix(&self.rot)
    }
}

/// IK seeds for the default two-arm geometry (arm frames mirror each other).
pub fn default_guesses() -> Vec<Vec<f64>> {
    vec![
        vec![0.0, 0.7, 0.0, -1.6, 0.0, -0.8, 0.0],
        vec![0.0, 0.7, 0.0, -1.6, 0.0, -0.8, 0.0],
    ]
}
