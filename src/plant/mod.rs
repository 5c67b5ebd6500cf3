//! A physics plant for cooperative manipulation: N fixed-base arms (forward dynamics from the
//! dynamics core), one rigid object joined to each flange by a stiff six-axis spring-damper (the
//! grasp, so internal forces exist and the wrist sensors measure a wrench), and an optional
//! compliant plate on a slide joint touched by the object's corners through frictionless
//! penalty contacts.
//!
//! Integration is semi-implicit (symplectic) Euler with fixed substeps: velocities first from the
//! forces at the start of the substep, then positions from the new velocities; orientations by the
//! exponential map. Sensor wrenches follow MuJoCo's convention for a force/torque sensor on a
//! massless body between flange and object: the wrench the flange applies to the object, expressed
//! in the sensor (flange) frame, torque about the sensor origin.

use crate::control::multi_arm::ft_sensor::wrench_at_sensor;
use crate::control::multi_arm::grasp::Grasp;
use crate::dynamics::spatial::{
    Mat3, Pose, Vec3, Vec6, rotate6, rotation_exp, rotation_from_rpy, rotation_log,
};
use crate::dynamics::{
    Data, Model, compute_all_terms, factor_mass_matrix, frame_jacobian, frame_velocity, gravity,
    load_urdf_file,
};
use crate::linalg::cholesky_solve_in_place;
use nalgebra::{DMatrix, DVector};
use serde::Deserialize;
use std::path::Path;

pub mod stability;

fn default_gravity() -> [f64; 3] {
    [0.0, 0.0, -9.81]
}
fn default_substep() -> f64 {
    1e-4
}

/// The object's inertia tensor about its centre of mass, object axes (3 x 3).
fn object_inertia(o: &PlantObjectConfig) -> Mat3 {
    let ([xx, yy, zz], [xy, xz, yz]) = (o.inertia, o.inertia_products);
    Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// One arm of the plant.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantArmConfig {
    /// URDF file, relative to the resources folder
    pub urdf: String,
    /// frame of the flange (grasp and sensor frame)
    pub flange_frame: String,
    /// base position in the world, m
    #[serde(default)]
    pub base_xyz: [f64; 3],
    /// base orientation in the world (URDF roll-pitch-yaw), rad
    #[serde(default)]
    pub base_rpy: [f64; 3],
    /// initial joint positions, rad or m (nv)
    pub q0: Vec<f64>,
    /// viscous joint damping that the plant applies (a controller does not model it), N.m.s/rad (nv or empty)
    #[serde(default)]
    pub joint_damping: Vec<f64>,
    /// frame the wrist sensor reports in (default: the flange frame)
    #[serde(default)]
    pub sensor_frame: Option<String>,
    /// the sensor reports the wrench the object applies to the flange (default: flange on object)
    #[serde(default)]
    pub sensor_negate: bool,
}

/// The grasped rigid object.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantObjectConfig {
    /// mass, kg
    pub mass: f64,
    /// moments of inertia Ixx, Iyy, Izz about the centre of mass, object axes, kg.m2
    pub inertia: [f64; 3],
    /// products of inertia Ixy, Ixz, Iyz, object axes, kg.m2 (default 0: principal axes)
    #[serde(default)]
    pub inertia_products: [f64; 3],
    /// box edge lengths along the object axes, m (contact corners)
    pub size: [f64; 3],
    /// initial centre-of-mass position, m
    pub xyz: [f64; 3],
    /// initial orientation (roll-pitch-yaw), rad
    #[serde(default)]
    pub rpy: [f64; 3],
}

/// The six-axis spring-damper joining each flange to the object.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantGraspConfig {
    /// translational stiffness, N/m
    pub stiffness: f64,
    /// translational damping, N.s/m
    pub damping: f64,
    /// rotational stiffness, N.m/rad
    pub angular_stiffness: f64,
    /// rotational damping, N.m.s/rad
    pub angular_damping: f64,
    /// start with every spring carrying its share W† h of the object's weight (eq. 5), so that the
    /// plant is at rest at q0 under the holding torques; otherwise the grasps start unstrained
    #[serde(default)]
    pub preload: bool,
}

/// A compliant plate on a slide joint along `direction`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantPlateConfig {
    /// a point of the plate surface at rest, m
    pub surface_point: [f64; 3],
    /// unit direction in which the object pushes the plate (the slide axis), world
    pub direction: [f64; 3],
    /// slide stiffness K, N/m
    pub stiffness: f64,
    /// slide damping D, N.s/m
    pub damping: f64,
    /// plate mass, kg
    pub mass: f64,
    /// penalty stiffness of each corner contact, N/m
    pub contact_stiffness: f64,
    /// penalty damping of each corner contact, N.s/m
    pub contact_damping: f64,
}

/// Configuration of the whole plant (TOML section of the plant FMU).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantConfig {
    pub arms: Vec<PlantArmConfig>,
    pub object: PlantObjectConfig,
    pub grasp: PlantGraspConfig,
    #[serde(default)]
    pub plate: Option<PlantPlateConfig>,
    /// gravity in the world, m/s2
    #[serde(default = "default_gravity")]
    pub gravity: [f64; 3],
    /// largest integration substep, s
    #[serde(default = "default_substep")]
    pub max_substep: f64,
}

/// Why a plant configuration was rejected.
#[derive(Debug, thiserror::Error)]
pub enum PlantError {
    #[error("{0}")]
    Model(String),
    #[error("parameter '{name}' = {value} is invalid: {bound}")]
    Parameter {
        name: String,
        value: String,
        bound: String,
    },
    #[error("the mass matrix of arm {arm} is not positive definite")]
    Singular { arm: usize },
    #[error(
        "the state of arm {arm} became non-finite: the explicit integration diverged (a torque, grasp stiffness or substep beyond what it can integrate); the plant did not advance past it"
    )]
    Diverged { arm: usize },
    #[error(
        "communicationStepSize = {h} s needs {substeps:e} substeps of at most max_substep = {max_substep} s; at most {MAX_SUBSTEPS_PER_STEP} are run in one step (use smaller communication steps); the plant did not advance"
    )]
    StepTooLong {
        h: f64,
        substeps: f64,
        max_substep: f64,
    },
}

fn param_err(name: &str, value: impl std::fmt::Debug, bound: &str) -> PlantError {
    PlantError::Parameter {
        name: name.to_string(),
        value: format!("{value:?}"),
        bound: bound.to_string(),
    }
}

/// State and workspace of one arm.
#[derive(Clone, Debug)]
pub struct PlantArm {
    pub model: Model,
    data: Data,
    /// flange frame index in `model`
    pub flange: usize,
    /// sensor frame index in `model`
    pub sensor: usize,
    /// the sensor reports object-on-flange instead of flange-on-object
    pub sensor_negate: bool,
    /// τ = g(q0) + Jᵀ h_k: the torques that hold the object at rest at q0, N.m (nv)
    pub holding_torque: DVector<f64>,
    /// base pose in the world
    pub base: Pose,
    /// grasp frame in the object frame (the flange pose relative to the object at rest)
    pub grasp: Pose,
    /// joint positions, (nv)
    pub q: DVector<f64>,
    /// joint velocities, (nv)
    pub v: DVector<f64>,
    /// joint damping applied by the plant, (nv)
    pub damping: DVector<f64>,
    /// joint accelerations of the last substep, (nv)
    pub qdd: DVector<f64>,
    /// last sensor reading [f; μ] in the sensor frame (flange on object unless negated, moment about the sensor origin), (6)
    pub sensor_wrench: Vec6,
    /// force the object applies to the flange, world, N
    grasp_force: Vec3,
    /// moment the object applies to the flange, world, N.m
    grasp_moment: Vec3,
    /// grasp point on the object, world, m
    grasp_point: Vec3,
    /// external joint torques J^T w from the grasp, scratch (nv)
    rhs: DVector<f64>,
    /// flange Jacobian, world axes, scratch (6 x nv)
    jac: DMatrix<f64>,
}

/// Rigid-body state of the object.
#[derive(Clone, Copy, Debug)]
pub struct ObjectState {
    /// centre-of-mass position, world, m
    pub pos: Vec3,
    /// orientation, world
    pub rot: Mat3,
    /// centre-of-mass velocity, world, m/s
    pub vel: Vec3,
    /// angular velocity, world, rad/s
    pub omega: Vec3,
}

/// Most substeps one `step` runs, as the controllers' clocks cap a step at 10^6 periods: a
/// longer step is refused instead of computing for minutes (10^6 substeps of 1e-4 s are 100 s of
/// plant time, 2.9 s of computing for two iiwa14 measured).
pub const MAX_SUBSTEPS_PER_STEP: usize = 1_000_000;

/// Largest number of arms a plant accepts (a configuration that lists thousands would cost
/// seconds and hundreds of MB before anything else is checked).
pub const MAX_ARMS: usize = 16;

/// The plant: arms, object, plate.
#[derive(Clone, Debug)]
pub struct MultiArmPlant {
    pub config: PlantConfig,
    pub arms: Vec<PlantArm>,
    pub object: ObjectState,
    /// principal inertia of the object, object axes, kg.m2
    object_inertia: Mat3,
    /// plate slide displacement along its direction, m
    pub plate_x: f64,
    /// plate slide velocity, m/s
    pub plate_v: f64,
    /// total contact force the object applies to the plate along its direction, N
    pub contact_force: f64,
    /// simulated time, s
    pub time: f64,
}

impl MultiArmPlant {
    /// Loads the arm models from URDF files in `resources` (see [`MultiArmPlant::from_models`]).
    pub fn new(config: &PlantConfig, resources: &Path) -> Result<Self, PlantError> {
        let models = config
            .arms
            .iter()
            .enumerate()
            .map(|(k, a)| {
                load_urdf_file(&resources.join(&a.urdf))
                    .map_err(|e| PlantError::Model(format!("arm {}: {e}", k + 1)))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::from_models(config, models)
    }

    /// Builds the plant from one parsed model per arm and places the object so that every grasp
    /// starts unstrained: the grasp frames are the flange poses at q0 expressed in the initial
    /// object frame.
    pub fn from_models(config: &PlantConfig, models: Vec<Model>) -> Result<Self, PlantError> {
        Self::validate(config)?;
        if models.len() != config.arms.len() {
            return Err(param_err(
                "arms",
                models.len(),
                &format!("needs one model per arm ({})", config.arms.len()),
            ));
        }
        let obj_rot = rotation_from_rpy(
            config.object.rpy[0],
            config.object.rpy[1],
            config.object.rpy[2],
        );
        let object_pose = Pose::new(obj_rot, Vec3::from(config.object.xyz));
        let mut arms = Vec::with_capacity(config.arms.len());
        for (k, (a, mut model)) in config.arms.iter().zip(models).enumerate() {
            let base = Pose::from_xyz_rpy(a.base_xyz, a.base_rpy);
            // the dynamics core works in the arm's base frame: gravity in base axes
            model.gravity = base.rot.transpose() * Vec3::from(config.gravity);
            let frame = |name: &str| {
                model
                    .frame_id(name)
                    .map_err(|e| PlantError::Model(format!("arm {}: {e}", k + 1)))
            };
            let flange = frame(&a.flange_frame)?;
            let sensor = frame(a.sensor_frame.as_deref().unwrap_or(&a.flange_frame))?;
            let n = model.nv;
            if a.q0.len() != n || a.q0.iter().any(|x| !x.is_finite()) {
                return Err(param_err(
                    &format!("arms[{k}].q0"),
                    &a.q0,
                    &format!("needs {n} finite entries"),
                ));
            }
            if !(a.joint_damping.is_empty() || a.joint_damping.len() == n)
                || a.joint_damping
                    .iter()
                    .any(|d| !(d.is_finite() && *d >= 0.0))
            {
                return Err(param_err(
                    &format!("arms[{k}].joint_damping"),
                    &a.joint_damping,
                    &format!("needs 0 or {n} finite entries >= 0"),
                ));
            }
            let mut data = Data::new(&model);
            let q = DVector::from_column_slice(&a.q0);
            let v = DVector::zeros(n);
            compute_all_terms(&model, &mut data, q.as_slice(), v.as_slice());
            let flange_world = base.compose(&data.frame_pose[flange]);
            let grasp = object_pose.inverse().compose(&flange_world);
            let damping = if a.joint_damping.is_empty() {
                DVector::zeros(n)
            } else {
                DVector::from_column_slice(&a.joint_damping)
            };
            let mut jac = DMatrix::zeros(6, n);
            frame_jacobian(&model, &data, flange, &mut jac);
            let holding_torque = gravity(&model, &mut data, q.as_slice()).clone();
            arms.push(PlantArm {
                model,
                data,
                flange,
                sensor,
                sensor_negate: a.sensor_negate,
                holding_torque,
                base,
                grasp,
                q,
                v,
                damping,
                qdd: DVector::zeros(n),
                sensor_wrench: Vec6::zeros(),
                grasp_force: Vec3::zeros(),
                grasp_moment: Vec3::zeros(),
                grasp_point: Vec3::zeros(),
                rhs: DVector::zeros(n),
                jac,
            });
        }
        // each arm's share h_k = W† h_e of the weight (eq. 5), at its flange point, world
        let sticks: Vec<Vec3> = arms.iter().map(|a| -a.grasp.pos).collect();
        let mut split =
            Grasp::new(&sticks, None).map_err(|m| PlantError::Model(format!("grasp: {m}")))?;
        split.update(&obj_rot);
        let support = -Vec3::from(config.gravity) * config.object.mass;
        let mut shares = vec![Vec6::zeros(); arms.len()];
        split.motion_wrenches(
            &Vec6::new(support.x, support.y, support.z, 0.0, 0.0, 0.0),
            &mut shares,
        );
        for (arm, h) in arms.iter_mut().zip(&shares) {
            let (f, m) = (Vec3::new(h[0], h[1], h[2]), Vec3::new(h[3], h[4], h[5]));
            let bt = arm.base.rot.transpose();
            let h_base = rotate6(&bt, h);
            arm.holding_torque.gemv_tr(1.0, &arm.jac, &h_base, 1.0);
            if config.grasp.preload {
                // the springs hold −h_k on the flange: e_p = −f/k, e_r = −μ/k_r (the force acts at
                // the moved grasp point, but (−f/k) × f = 0 leaves the moment about the object as is)
                let flange_world = arm.base.compose(&arm.data.frame_pose[arm.flange]);
                let grasp_pos = flange_world.pos - f / config.grasp.stiffness;
                let e_r = -m / config.grasp.angular_stiffness;
                let grasp_rot =
                    flange_world.rot * rotation_exp(&(flange_world.rot.transpose() * e_r));
                arm.grasp = object_pose
                    .inverse()
                    .compose(&Pose::new(grasp_rot, grasp_pos));
            }
        }
        let mut plant = MultiArmPlant {
            config: config.clone(),
            arms,
            object: ObjectState {
                pos: object_pose.pos,
                rot: obj_rot,
                vel: Vec3::zeros(),
                omega: Vec3::zeros(),
            },
            object_inertia: object_inertia(&config.object),
            plate_x: 0.0,
            plate_v: 0.0,
            contact_force: 0.0,
            time: 0.0,
        };
        plant.evaluate_grasps();
        stability::check(&plant)?;
        Ok(plant)
    }

    /// Checks every physical parameter (positive masses, inertias, stiffnesses; finite values).
    pub fn validate(c: &PlantConfig) -> Result<(), PlantError> {
        if c.arms.is_empty() || c.arms.len() > MAX_ARMS {
            return Err(param_err(
                "arms",
                c.arms.len(),
                &format!("between 1 and {MAX_ARMS} arms"),
            ));
        }
        let o = &c.object;
        if !(o.mass.is_finite() && o.mass > 0.0) {
            return Err(param_err("object.mass", o.mass, "must be > 0 kg"));
        }
        // finite first: the eigen-solver is not asked about NaN
        let finite = o
            .inertia
            .iter()
            .chain(&o.inertia_products)
            .all(|x| x.is_finite() && x.abs() < 1e6);
        let ev = if finite {
            object_inertia(o).symmetric_eigenvalues()
        } else {
            Vec3::zeros()
        };
        let (lo, hi, sum) = (ev.min(), ev.max(), ev.sum());
        if !(finite && lo > 0.0 && sum - hi >= hi * (1.0 - 1e-9)) {
            return Err(param_err(
                "object.inertia",
                (o.inertia, o.inertia_products),
                "a positive definite tensor whose principal moments satisfy the triangle inequality",
            ));
        }
        if !o.size.iter().all(|x| x.is_finite() && *x > 0.0) {
            return Err(param_err("object.size", o.size, "must be > 0 m"));
        }
        let g = &c.grasp;
        for (name, v) in [
            ("grasp.stiffness", g.stiffness),
            ("grasp.angular_stiffness", g.angular_stiffness),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(param_err(name, v, "must be > 0"));
            }
        }
        for (name, v) in [
            ("grasp.damping", g.damping),
            ("grasp.angular_damping", g.angular_damping),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(param_err(name, v, "must be >= 0"));
            }
        }
        if let Some(p) = &c.plate {
            let d = Vec3::from(p.direction);
            if d.norm().is_nan() || (d.norm() - 1.0).abs() >= 1e-6 {
                return Err(param_err(
                    "plate.direction",
                    p.direction,
                    "must be a unit vector",
                ));
            }
            for (name, v) in [
                ("plate.stiffness", p.stiffness),
                ("plate.mass", p.mass),
                ("plate.contact_stiffness", p.contact_stiffness),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(param_err(name, v, "must be > 0"));
                }
            }
            for (name, v) in [
                ("plate.damping", p.damping),
                ("plate.contact_damping", p.contact_damping),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(param_err(name, v, "must be >= 0"));
                }
            }
        }
        if !(c.max_substep.is_finite() && c.max_substep > 0.0 && c.max_substep <= 0.01) {
            return Err(param_err(
                "max_substep",
                c.max_substep,
                "must be in (0, 0.01] s",
            ));
        }
        if !c.gravity.iter().all(|x| x.is_finite()) {
            return Err(param_err("gravity", c.gravity, "must be finite"));
        }
        Ok(())
    }

    /// Total mechanical energy: arm and object kinetic energy, grasp springs, gravity, plate
    /// spring (contact penalty energy excluded), J.
    pub fn energy(&self) -> f64 {
        let g = Vec3::from(self.config.gravity);
        let gs = &self.config.grasp;
        let mut e = 0.0;
        for (k, arm) in self.arms.iter().enumerate() {
            e += 0.5 * arm.v.dot(&(&arm.data.mass_matrix * &arm.v));
            for (i, body) in arm.model.inertias.iter().enumerate() {
                let c = arm
                    .base
                    .transform_point(&arm.data.body_pose[i].transform_point(&body.com));
                e -= body.mass * g.dot(&c);
            }
            let flange = self.flange_pose(k);
            let e_p = arm.grasp_point - flange.pos;
            let theta =
                rotation_log(&(flange.rot.transpose() * self.object.rot * arm.grasp.rot)).norm();
            e += 0.5 * gs.stiffness * e_p.norm_squared()
                + 0.5 * gs.angular_stiffness * theta * theta;
        }
        let o = &self.object;
        let j_world = o.rot * self.object_inertia * o.rot.transpose();
        e += 0.5 * self.config.object.mass * o.vel.norm_squared()
            + 0.5 * o.omega.dot(&(j_world * o.omega));
        e -= self.config.object.mass * g.dot(&o.pos);
        if let Some(p) = &self.config.plate {
            e += 0.5 * p.mass * self.plate_v * self.plate_v
                + 0.5 * p.stiffness * self.plate_x * self.plate_x;
        }
        e
    }

    /// Flange pose of arm k in the world.
    pub fn flange_pose(&self, k: usize) -> Pose {
        let a = &self.arms[k];
        a.base.compose(&a.data.frame_pose[a.flange])
    }

    /// Sensor frame pose of arm `k` in the world.
    pub fn sensor_pose(&self, k: usize) -> Pose {
        let a = &self.arms[k];
        a.base.compose(&a.data.frame_pose[a.sensor])
    }

    /// Object pose in the world.
    pub fn object_pose(&self) -> Pose {
        Pose::new(self.object.rot, self.object.pos)
    }

    /// Kinematics and dynamics terms (M, C q̇ + g) of every arm at the current state, then each
    /// grasp's spring-damper wrench, its sensor reading and its joint torques Jᵀ w.
    /// Must run after every change of state; `step` keeps it current.
    pub fn evaluate_grasps(&mut self) {
        let g = &self.config.grasp;
        let obj = self.object;
        for arm in &mut self.arms {
            compute_all_terms(
                &arm.model,
                &mut arm.data,
                arm.q.as_slice(),
                arm.v.as_slice(),
            );
            let base_rot = arm.base.rot;
            let flange_local = arm.data.frame_pose[arm.flange];
            let flange = arm.base.compose(&flange_local);
            let tw = frame_velocity(&arm.model, &arm.data, arm.flange);
            let v_f = base_rot * Vec3::new(tw[0], tw[1], tw[2]);
            let w_f = base_rot * Vec3::new(tw[3], tw[4], tw[5]);
            let grasp_rot = obj.rot * arm.grasp.rot;
            let grasp_pos = obj.pos + obj.rot * arm.grasp.pos;
            let v_g = obj.vel + obj.omega.cross(&(grasp_pos - obj.pos));
            let e_p = grasp_pos - flange.pos;
            let e_r = flange.rot * rotation_log(&(flange.rot.transpose() * grasp_rot));
            // spring-damper between the flange point and the grasp point (each force at its own
            // point, so the grasp stores ½k|e_p|² + ½k_r θ² and the undamped plant conserves energy)
            let f_on_flange = e_p * g.stiffness + (v_g - v_f) * g.damping;
            let m_on_flange = e_r * g.angular_stiffness + (obj.omega - w_f) * g.angular_damping;
            arm.grasp_force = f_on_flange;
            arm.grasp_moment = m_on_flange;
            arm.grasp_point = grasp_pos;
            // sensor: wrench the flange applies to the object about the flange origin (the force acts
            // at the grasp point), moved to the sensor frame; base axes in between
            let m_on_object = -m_on_flange + e_p.cross(&(-f_on_flange));
            let on_object = rotate6(
                &base_rot.transpose(),
                &Vec6::new(
                    -f_on_flange.x,
                    -f_on_flange.y,
                    -f_on_flange.z,
                    m_on_object.x,
                    m_on_object.y,
                    m_on_object.z,
                ),
            );
            let reading = wrench_at_sensor(
                &arm.data.frame_pose[arm.sensor],
                &flange_local.pos,
                &on_object,
            );
            arm.sensor_wrench = if arm.sensor_negate { -reading } else { reading };
            // J^T w with the wrench in the arm's base axes
            frame_jacobian(&arm.model, &arm.data, arm.flange, &mut arm.jac);
            let fb = base_rot.transpose() * f_on_flange;
            let mb = base_rot.transpose() * m_on_flange;
            let w = Vec6::new(fb.x, fb.y, fb.z, mb.x, mb.y, mb.z);
            arm.rhs.gemv_tr(1.0, &arm.jac, &w, 0.0);
        }
    }

    /// Total number of joints over all arms (the length of the torque vector of `step`).
    pub fn total_joints(&self) -> usize {
        self.arms.iter().map(|a| a.model.nv).sum()
    }

    /// Advances the plant by `h` seconds with joint torques held constant (zero-order hold);
    /// `tau` holds the torques of arm 1, then arm 2, ... (`total_joints` entries). A step of more
    /// than [`MAX_SUBSTEPS_PER_STEP`] substeps is refused and leaves the plant unchanged.
    pub fn step(&mut self, tau: &[f64], h: f64) -> Result<(), PlantError> {
        assert_eq!(
            tau.len(),
            self.total_joints(),
            "one torque per joint of every arm"
        );
        if h.is_nan() || h <= 0.0 {
            return Ok(());
        }
        // n = ⌈h / max_substep⌉ with a relative tolerance: masters that pass h = t_{k+1} − t_k
        // (libcosim, from integer nanoseconds) deliver steps a few ulps off h, which must not add a
        // substep (an extra substep changes the state by the integration error, ~1e-8 here)
        let n_sub = (h / self.config.max_substep * (1.0 - 1e-9)).ceil().max(1.0);
        if n_sub > MAX_SUBSTEPS_PER_STEP as f64 {
            return Err(PlantError::StepTooLong {
                h,
                substeps: n_sub,
                max_substep: self.config.max_substep,
            });
        }
        let n_sub = n_sub as usize;
        let dt = h / n_sub as f64;
        for _ in 0..n_sub {
            self.substep(tau, dt)?;
        }
        Ok(())
    }

    fn substep(&mut self, tau: &[f64], dt: f64) -> Result<(), PlantError> {
        let gravity = Vec3::from(self.config.gravity);
        // object: gravity, grasp reactions (applied at each flange origin), plate contacts
        let obj = self.object;
        let mut force = gravity * self.config.object.mass;
        let mut moment = Vec3::zeros();
        for arm in &self.arms {
            force -= arm.grasp_force;
            moment -= arm.grasp_moment + (arm.grasp_point - obj.pos).cross(&arm.grasp_force);
        }
        let mut contact = 0.0;
        if let Some(p) = &self.config.plate {
            let d = Vec3::from(p.direction);
            let surface = Vec3::from(p.surface_point) + d * self.plate_x;
            let half = Vec3::from(self.config.object.size) * 0.5;
            for corner in 0..8 {
                let local = Vec3::new(
                    if corner & 1 == 0 { -half.x } else { half.x },
                    if corner & 2 == 0 { -half.y } else { half.y },
                    if corner & 4 == 0 { -half.z } else { half.z },
                );
                let r = obj.rot * local;
                let pen = (obj.pos + r - surface).dot(&d);
                if pen > 0.0 {
                    let pen_rate = (obj.vel + obj.omega.cross(&r)).dot(&d) - self.plate_v;
                    let lambda =
                        (p.contact_stiffness * pen + p.contact_damping * pen_rate).max(0.0);
                    contact += lambda;
                    force -= d * lambda;
                    moment -= r.cross(&(d * lambda));
                }
            }
            let plate_acc =
                (contact - p.stiffness * self.plate_x - p.damping * self.plate_v) / p.mass;
            self.plate_v += dt * plate_acc;
            self.plate_x += dt * self.plate_v;
        }
        self.contact_force = contact;
        // Euler's equations in world axes: J ω̇ + ω × J ω = μ
        let j_world = obj.rot * self.object_inertia * obj.rot.transpose();
        let alpha = j_world.try_inverse().unwrap_or_else(Mat3::zeros)
            * (moment - obj.omega.cross(&(j_world * obj.omega)));
        let o = &mut self.object;
        o.vel += force * (dt / self.config.object.mass);
        o.omega += alpha * dt;
        o.pos += o.vel * dt;
        o.rot = rotation_exp(&(o.omega * dt)) * o.rot;
        // arms: M q̈ = τ − C q̇ − g − D q̇ + Jᵀ w_on_flange (terms from `evaluate_grasps`)
        let mut offset = 0;
        for (k, arm) in self.arms.iter_mut().enumerate() {
            factor_mass_matrix(&mut arm.data).map_err(|_| {
                // a diverged state fails here first: name that, not the symptom
                let finite = arm.q.iter().chain(arm.v.iter()).all(|x| x.is_finite());
                if finite {
                    PlantError::Singular { arm: k }
                } else {
                    PlantError::Diverged { arm: k }
                }
            })?;
            for i in 0..arm.model.nv {
                arm.qdd[i] =
                    tau[offset + i] - arm.data.nle[i] - arm.damping[i] * arm.v[i] + arm.rhs[i];
            }
            offset += arm.model.nv;
            cholesky_solve_in_place(&arm.data.mass_chol, arm.qdd.as_mut_slice());
            for i in 0..arm.model.nv {
                arm.v[i] += dt * arm.qdd[i];
                arm.q[i] += dt * arm.v[i];
            }
        }
        self.time += dt;
        self.evaluate_grasps();
        Ok(())
    }
}
