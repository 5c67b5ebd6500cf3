//! `MultiArmPlant`: the physics of N arms grasping one object and pushing a compliant plate, as
//! a co-simulation FMU, so that the controllers can run in system simulators without Python or
//! MuJoCo in the loop (see [`crate::plant`] for the physics).
//!
//! Inputs: joint torques of every arm. Outputs: joint positions and velocities, the wrist
//! wrenches in the sensor (flange) frames with MuJoCo's sign convention (the wrench the flange
//! applies to the object), the object pose and twist, the plate displacement and contact force.

use crate::dynamics::{Model as Robot, parse_urdf};
use crate::fmi2::variables::Initial;
use crate::fmi2::{
    BuildContext, DefaultExperiment, Experiment, Logger, Model, ModelInfo, StateReader,
    StateWriter, StepOutcome, Values, Var, VarVec, VariableBuilder,
};
use crate::plant::stability::{EFFORT_FACTOR, torque_bound};
use crate::plant::{MultiArmPlant, PlantConfig};

/// Variable handles of one arm.
struct ArmVars {
    tau: VarVec<f64>,
    q: VarVec<f64>,
    dq: VarVec<f64>,
    force: VarVec<f64>,
    torque: VarVec<f64>,
    q0: VarVec<f64>,
}

pub struct MultiArmPlantFmu {
    /// configuration as read (parameters overwrite its fields at initialization)
    config: PlantConfig,
    /// parsed arm models (cloned into the plant at initialization)
    robots: Vec<Robot>,
    plant: MultiArmPlant,
    arms: Vec<ArmVars>,
    object_mass: Var<f64>,
    object_xyz: VarVec<f64>,
    object_rpy: VarVec<f64>,
    grasp_stiffness: Var<f64>,
    grasp_damping: Var<f64>,
    grasp_angular_stiffness: Var<f64>,
    grasp_angular_damping: Var<f64>,
    max_substep: Var<f64>,
    gravity: VarVec<f64>,
    object_position: VarVec<f64>,
    object_quaternion: VarVec<f64>,
    object_velocity: VarVec<f64>,
    object_omega: VarVec<f64>,
    plate_x: Var<f64>,
    contact_force: Var<f64>,
    /// all torques, arm 1 first, N.m (sum of nv)
    tau_now: Vec<f64>,
    stop_time: f64,
}

/// Unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method), w ≥ 0.
fn quaternion_wxyz(r: &crate::dynamics::Mat3) -> [f64; 4] {
    let t = r.trace();
    let q = if t > 0.0 {
        let s = (t + 1.0).sqrt() * 2.0;
        [
            0.25 * s,
            (r[(2, 1)] - r[(1, 2)]) / s,
            (r[(0, 2)] - r[(2, 0)]) / s,
            (r[(1, 0)] - r[(0, 1)]) / s,
        ]
    } else if r[(0, 0)] > r[(1, 1)] && r[(0, 0)] > r[(2, 2)] {
        let s = (1.0 + r[(0, 0)] - r[(1, 1)] - r[(2, 2)]).sqrt() * 2.0;
        [
            (r[(2, 1)] - r[(1, 2)]) / s,
            0.25 * s,
            (r[(0, 1)] + r[(1, 0)]) / s,
            (r[(0, 2)] + r[(2, 0)]) / s,
        ]
    } else if r[(1, 1)] > r[(2, 2)] {
        let s = (1.0 + r[(1, 1)] - r[(0, 0)] - r[(2, 2)]).sqrt() * 2.0;
        [
            (r[(0, 2)] - r[(2, 0)]) / s,
            (r[(0, 1)] + r[(1, 0)]) / s,
            0.25 * s,
            (r[(1, 2)] + r[(2, 1)]) / s,
        ]
    } else {
        let s = (1.0 + r[(2, 2)] - r[(0, 0)] - r[(1, 1)]).sqrt() * 2.0;
        [
            (r[(1, 0)] - r[(0, 1)]) / s,
            (r[(0, 2)] + r[(2, 0)]) / s,
            (r[(1, 2)] + r[(2, 1)]) / s,
            0.25 * s,
        ]
    };
    let sign = if q[0] < 0.0 { -1.0 } else { 1.0 };
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    [
        sign * q[0] / n,
        sign * q[1] / n,
        sign * q[2] / n,
        sign * q[3] / n,
    ]
}

impl MultiArmPlantFmu {
    /// Writes every output from the plant's current state.
    fn write_outputs(&self, values: &mut Values) {
        for (arm, vars) in self.plant.arms.iter().zip(&self.arms) {
            values.slice_mut(vars.q).copy_from_slice(arm.q.as_slice());
            values.slice_mut(vars.dq).copy_from_slice(arm.v.as_slice());
            values
                .slice_mut(vars.force)
                .copy_from_slice(&arm.sensor_wrench.as_slice()[..3]);
            values
                .slice_mut(vars.torque)
                .copy_from_slice(&arm.sensor_wrench.as_slice()[3..]);
        }
        let o = &self.plant.object;
        values
            .slice_mut(self.object_position)
            .copy_from_slice(o.pos.as_slice());
        values
            .slice_mut(self.object_quaternion)
            .copy_from_slice(&quaternion_wxyz(&o.rot));
        values
            .slice_mut(self.object_velocity)
            .copy_from_slice(o.vel.as_slice());
        values
            .slice_mut(self.object_omega)
            .copy_from_slice(o.omega.as_slice());
        values.set(self.plate_x, self.plant.plate_x);
        values.set(self.contact_force, self.plant.contact_force);
    }

    /// The configuration with the current parameter values written into it.
    fn configured(&self, values: &Values) -> PlantConfig {
        let mut c = self.config.clone();
        for (arm, vars) in c.arms.iter_mut().zip(&self.arms) {
            arm.q0.copy_from_slice(values.slice(vars.q0));
        }
        c.object.mass = values.get(self.object_mass);
        c.object.xyz.copy_from_slice(values.slice(self.object_xyz));
        c.object.rpy.copy_from_slice(values.slice(self.object_rpy));
        c.grasp.stiffness = values.get(self.grasp_stiffness);
        c.grasp.damping = values.get(self.grasp_damping);
        c.grasp.angular_stiffness = values.get(self.grasp_angular_stiffness);
        c.grasp.angular_damping = values.get(self.grasp_angular_damping);
        c.max_substep = values.get(self.max_substep);
        c.gravity.copy_from_slice(values.slice(self.gravity));
        c
    }
}

impl Model for MultiArmPlantFmu {
    fn build(ctx: &BuildContext<'_>, vars: &mut VariableBuilder) -> Result<Self, String> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Config {
            #[serde(flatten)]
            plant: PlantConfig,
            #[serde(default)]
            stop_time: Option<f64>,
        }
        let cfg: Config = ctx.config()?;
        // checked before the URDFs are parsed (one parse per arm)
        MultiArmPlant::validate(&cfg.plant).map_err(|e| e.to_string())?;
        let mut robots = Vec::new();
        for a in &cfg.plant.arms {
            let text = ctx.read_text(&a.urdf)?;
            robots.push(parse_urdf(&text).map_err(|e| format!("{}: {e}", a.urdf))?);
        }
        let plant =
            MultiArmPlant::from_models(&cfg.plant, robots.clone()).map_err(|e| e.to_string())?;
        let mut arms = Vec::new();
        for (k, arm) in plant.arms.iter().enumerate() {
            let p = format!("arm{}", k + 1);
            let names: Vec<String> = arm.model.joints.iter().map(|j| j.name.clone()).collect();
            let per_joint = |what: &str| {
                names
                    .iter()
                    .map(|n| format!("{what} of joint {n}"))
                    .collect::<Vec<_>>()
            };
            let tau = vars
                .real_vec(&format!("{p}.tau"), arm.model.nv)
                .input()
                .starts(arm.holding_torque.as_slice())
                .unit("N.m")
                .element_descriptions(per_joint(
                    "applied torque (starts at the torque that holds the object at rest at q0)",
                ))
                .add()?;
            let q = vars
                .real_vec(&format!("{p}.q"), arm.model.nv)
                .output()
                .initial(Initial::Calculated)
                .unit("rad")
                .element_descriptions(per_joint("angle"))
                .add()?;
            let dq = vars
                .real_vec(&format!("{p}.dq"), arm.model.nv)
                .output()
                .initial(Initial::Calculated)
                .unit("rad/s")
                .element_descriptions(per_joint("velocity"))
                .add()?;
            let force = vars
                .real_vec(&format!("{p}.ft.force"), 3)
                .output()
                .initial(Initial::Calculated)
                .unit("N")
                .description("wrist force sensor: force of the flange on the object (of the object on the flange with sensor_negate), sensor frame")
                .add()?;
            let torque = vars
                .real_vec(&format!("{p}.ft.torque"), 3)
                .output()
                .initial(Initial::Calculated)
                .unit("N.m")
                .description("wrist torque sensor: moment of the flange on the object about the sensor origin, sensor frame")
                .add()?;
            // the URDF joint range (a joint without one: the unit's ±1000 rad)
            let lim = |x: f64| if x.is_finite() { x } else { 1e3f64.copysign(x) };
            let (q_lo, q_hi): (Vec<f64>, Vec<f64>) = arm
                .model
                .joints
                .iter()
                .map(|j| (lim(j.limits.lower), lim(j.limits.upper)))
                .unzip();
            let q0 = vars.real_vec(&format!("{p}.q0"), arm.model.nv).parameter().fixed().starts(&cfg.plant.arms[k].q0).mins(&q_lo).maxs(&q_hi).unit("rad").element_descriptions(per_joint("initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload)")).add()?;
            arms.push(ArmVars {
                tau,
                q,
                dq,
                force,
                torque,
                q0,
            });
        }
        let o = &cfg.plant.object;
        let g = &cfg.plant.grasp;
        let object_mass = vars
            .real("object.mass")
            .parameter()
            .fixed()
            .start(o.mass)
            .min(1e-3)
            .unit("kg")
            .description("object mass (at least 1 g)")
            .add()?;
        let object_xyz = vars
            .real_vec("object.xyz0", 3)
            .parameter()
            .fixed()
            .starts(&o.xyz)
            .unit("m")
            .description("initial object position")
            .add()?;
        let object_rpy = vars
            .real_vec("object.rpy0", 3)
            .parameter()
            .fixed()
            .starts(&o.rpy)
            .unit("rad")
            .description("initial object orientation, roll-pitch-yaw")
            .add()?;
        let grasp_stiffness = vars.real("grasp.stiffness").parameter().fixed().start(g.stiffness).min(1.0).unit("N/m").description("translational stiffness of each grasp (at least 1 N/m: the preload sag f/k stays finite)").add()?;
        let grasp_damping = vars
            .real("grasp.damping")
            .parameter()
            .fixed()
            .start(g.damping)
            .min(0.0)
            .unit("N.s/m")
            .description("translational damping of each grasp")
            .add()?;
        let grasp_angular_stiffness = vars
            .real("grasp.angular_stiffness")
            .parameter()
            .fixed()
            .start(g.angular_stiffness)
            .min(1e-2)
            .unit("N.m/rad")
            .description("rotational stiffness of each grasp (at least 0.01 N.m/rad)")
            .add()?;
        let grasp_angular_damping = vars
            .real("grasp.angular_damping")
            .parameter()
            .fixed()
            .start(g.angular_damping)
            .min(0.0)
            .unit("N.m.s/rad")
            .description("rotational damping of each grasp")
            .add()?;
        let max_substep = vars
            .real("max_substep")
            .parameter()
            .fixed()
            .start(cfg.plant.max_substep)
            .min(1e-7)
            .max(0.01)
            .unit("s")
            .description("largest integration substep (semi-implicit Euler)")
            .add()?;
        let gravity = vars
            .real_vec("gravity", 3)
            .parameter()
            .fixed()
            .starts(&cfg.plant.gravity)
            .unit("m/s2")
            .description("gravity acceleration in the world")
            .add()?;
        let object_position = vars
            .real_vec("object.position", 3)
            .output()
            .initial(Initial::Calculated)
            .unit("m")
            .description("object centre of mass, world")
            .add()?;
        let object_quaternion = vars
            .real_vec("object.quaternion", 4)
            .output()
            .initial(Initial::Calculated)
            .unit("1")
            .description("object orientation, unit quaternion (w, x, y, z), w >= 0")
            .add()?;
        let object_velocity = vars
            .real_vec("object.velocity", 3)
            .output()
            .initial(Initial::Calculated)
            .unit("m/s")
            .description("object centre-of-mass velocity, world")
            .add()?;
        let object_omega = vars
            .real_vec("object.omega", 3)
            .output()
            .initial(Initial::Calculated)
            .unit("rad/s")
            .description("object angular velocity, world")
            .add()?;
        let plate_x = vars
            .real("plate.x")
            .output()
            .initial(Initial::Calculated)
            .unit("m")
            .description("plate slide displacement along its direction (0 without a plate)")
            .add()?;
        let contact_force = vars
            .real("plate.contact_force")
            .output()
            .initial(Initial::Calculated)
            .unit("N")
            .description("total normal force of the object on the plate")
            .add()?;
        let n_total = plant.total_joints();
        Ok(MultiArmPlantFmu {
            config: cfg.plant,
            robots,
            plant,
            arms,
            object_mass,
            object_xyz,
            object_rpy,
            grasp_stiffness,
            grasp_damping,
            grasp_angular_stiffness,
            grasp_angular_damping,
            max_substep,
            gravity,
            object_position,
            object_quaternion,
            object_velocity,
            object_omega,
            plate_x,
            contact_force,
            tau_now: vec![0.0; n_total],
            stop_time: cfg.stop_time.unwrap_or(2.0),
        })
    }

    fn info(&self) -> ModelInfo {
        ModelInfo {
            description: format!("{} arms grasping one rigid object through stiff spring-dampers, with a compliant plate", self.plant.arms.len()),
            equations: "Arms: M_k(q_k) q̈_k + C_k q̇_k + g_k + D_k q̇_k = τ_k + J_kᵀ w_k, w_k the grasp wrench on flange k.\n\
                        Grasp k: w_k = K e_k + D ė_k between the flange frame and the grasp frame on the object\n  \
                        (translation: point difference; rotation: rotation vector of R_flangeᵀ R_grasp).\n\
                        Object: m a = m g − Σ f_k − contact, J ω̇ + ω × J ω = −Σ (μ_k + r_k × f_k) − contact.\n\
                        Plate: m_p ẍ = λ − K_p x − D_p ẋ, λ = Σ corner penalties max(0, k_c δ + d_c δ̇).\n\
                        Semi-implicit Euler with substeps ≤ max_substep; sensor = wrench of the flange on the object,\n  \
                        in the flange frame (MuJoCo's force/torque sensor convention)."
                .into(),
            default_experiment: DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(self.stop_time),
                step_size: Some(1e-3),
                tolerance: None,
            },
            can_handle_variable_step: false,
        }
    }

    fn calculate_initial_values(&mut self, values: &mut Values) -> Result<(), String> {
        let cfg = self.configured(values);
        self.plant =
            MultiArmPlant::from_models(&cfg, self.robots.clone()).map_err(|e| e.to_string())?;
        self.write_outputs(values);
        Ok(())
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        _e: &Experiment,
        log: &Logger,
    ) -> Result<(), String> {
        self.calculate_initial_values(values)?;
        log.event(format_args!(
            "MultiArmPlant: {} arms, object {} kg at {:?} m, substep {} s",
            self.plant.arms.len(),
            self.plant.config.object.mass,
            self.plant.config.object.xyz,
            self.plant.config.max_substep
        ));
        Ok(())
    }

    fn do_step(&mut self, values: &mut Values, _t: f64, h: f64, _log: &Logger) -> StepOutcome {
        let mut offset = 0;
        for (k, vars) in self.arms.iter().enumerate() {
            let tau = values.slice(vars.tau);
            if let Some(i) = tau.iter().position(|x| !x.is_finite()) {
                return StepOutcome::Discard(format!(
                    "input arm{}.tau[{}] = {} is not finite; the plant did not advance",
                    k + 1,
                    i + 1,
                    tau[i]
                ));
            }
            // a finite torque no actuator of the arm could give is refused like a non-finite one
            let joints = &self.plant.arms[k].model.joints;
            if let Some(i) = tau
                .iter()
                .zip(joints)
                .position(|(t, j)| !(t.abs() <= torque_bound(j.limits.effort)))
            {
                return StepOutcome::Discard(format!(
                    "input arm{}.tau[{}] = {} N.m is beyond {EFFORT_FACTOR} x the effort limit of joint '{}' ({} N.m); the plant did not advance",
                    k + 1,
                    i + 1,
                    tau[i],
                    joints[i].name,
                    torque_bound(joints[i].limits.effort)
                ));
            }
            self.tau_now[offset..offset + tau.len()].copy_from_slice(tau);
            offset += tau.len();
        }
        if let Err(e) = self.plant.step(&self.tau_now, h) {
            return StepOutcome::Error(e.to_string());
        }
        let finite = self
            .plant
            .arms
            .iter()
            .all(|a| a.q.iter().chain(a.v.iter()).all(|x| x.is_finite()));
        if !finite {
            return StepOutcome::Error(
                "the plant state became non-finite (integration unstable: reduce max_substep)"
                    .into(),
            );
        }
        self.write_outputs(values);
        StepOutcome::Ok
    }

    fn save_state(&self, out: &mut StateWriter) {
        for arm in &self.plant.arms {
            out.f64s(arm.q.as_slice());
            out.f64s(arm.v.as_slice());
        }
        let o = &self.plant.object;
        out.f64s(o.pos.as_slice());
        out.f64s(o.rot.as_slice());
        out.f64s(o.vel.as_slice());
        out.f64s(o.omega.as_slice());
        out.f64s(&[
            self.plant.plate_x,
            self.plant.plate_v,
            self.plant.contact_force,
            self.plant.time,
        ]);
    }

    fn load_state(&mut self, values: &Values, input: &mut StateReader<'_>) -> Result<(), String> {
        let cfg = self.configured(values);
        let mut plant =
            MultiArmPlant::from_models(&cfg, self.robots.clone()).map_err(|e| e.to_string())?;
        for (k, arm) in plant.arms.iter_mut().enumerate() {
            input.finite_f64s_into(arm.q.as_mut_slice(), &format!("arm{}.q", k + 1))?;
            input.finite_f64s_into(arm.v.as_mut_slice(), &format!("arm{}.dq", k + 1))?;
        }
        let o = &mut plant.object;
        input.finite_f64s_into(o.pos.as_mut_slice(), "object position")?;
        input.finite_f64s_into(o.rot.as_mut_slice(), "object rotation")?;
        input.finite_f64s_into(o.vel.as_mut_slice(), "object velocity")?;
        input.finite_f64s_into(o.omega.as_mut_slice(), "object angular velocity")?;
        // integration keeps R orthonormal to rounding (the exponential map); anything else is forged
        let drift = (o.rot.transpose() * o.rot - crate::dynamics::Mat3::identity()).amax();
        if !(drift < 1e-9 && o.rot.determinant() > 0.0) {
            return Err(format!(
                "the saved object rotation is not a rotation (|RᵀR − I| = {drift:e})"
            ));
        }
        let mut rest = [0.0; 4];
        input.finite_f64s_into(&mut rest, "plate and time")?;
        (
            plant.plate_x,
            plant.plate_v,
            plant.contact_force,
            plant.time,
        ) = (rest[0], rest[1], rest[2], rest[3]);
        plant.evaluate_grasps();
        self.plant = plant;
        Ok(())
    }
}
