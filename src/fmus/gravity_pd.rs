//! `GravityPD`: gravity compensation plus joint PD control of one arm, a small example FMU of
//! the FMI layer (placeholder until the papers' controllers exist).
//!
//! At each control tick t_k = t0 + k·Ts, with the inputs held since the last communication point:
//!   τ = clamp(g(q) + Kp (q_d − q) + Kd (q̇_d − q̇), −τ_max, τ_max)
//! If an input is not finite, a measured or desired joint angle is more than [`POSITION_MARGIN`]
//! outside its URDF limits (a sensor or wiring fault, a target beyond any meaning), or a measured
//! or desired rate above [`VELOCITY_FACTOR`] × the velocity limit, the last torque is held, `input_fault` is set, and
//! the step returns fmi2Warning once (when the fault appears); valid inputs clear the fault at the
//! next control tick (logged once).

use nalgebra::DVector;
use serde::Deserialize;

use crate::dynamics::{Data, JointKind, Model as Robot, gravity, parse_urdf};
use crate::fmi2::variables::Initial;
use crate::fmi2::{
    BuildContext, Changes, DefaultExperiment, Experiment, Logger, Model, ModelInfo, SampledClock,
    StateReader, StateWriter, StepOutcome, Values, Var, VarVec, VariableBuilder,
};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Config {
    robot: RobotConfig,
    control: ControlConfig,
    #[serde(default)]
    experiment: ExperimentConfig,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotConfig {
    /// URDF, relative to the resources folder
    urdf: String,
    /// gravity in the base frame, m/s2
    gravity: Option<[f64; 3]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ControlConfig {
    /// control period, s
    period: f64,
    /// joint stiffness per joint, N.m/rad
    kp: Vec<f64>,
    /// joint damping per joint, N.m.s/rad
    kd: Vec<f64>,
    /// torque limit per joint, N.m (default: URDF effort limits)
    torque_limit: Option<Vec<f64>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ExperimentConfig {
    stop_time: Option<f64>,
    step_size: Option<f64>,
}

/// A measured joint angle further than this outside its URDF limits is absurd, rad.
pub const POSITION_MARGIN: f64 = 0.5;
/// A measured or desired rate above this multiple of the URDF velocity limit is absurd.
pub const VELOCITY_FACTOR: f64 = 5.0;

/// The first input beyond its physical bound: (name, 0-based joint, value, bound text).
fn first_absurd(
    robot: &Robot,
    inputs: [(&'static str, &[f64]); 4],
) -> Option<(&'static str, usize, f64, String)> {
    let [q, dq, q_d, dq_d] = inputs;
    for (name, v) in [q, q_d] {
        for (i, (&x, j)) in v.iter().zip(&robot.joints).enumerate() {
            let l = &j.limits;
            if x < l.lower - POSITION_MARGIN || x > l.upper + POSITION_MARGIN {
                let b = format!(
                    "more than {POSITION_MARGIN} rad outside the limits [{}, {}] of joint '{}'",
                    l.lower, l.upper, j.name
                );
                return Some((name, i, x, b));
            }
        }
    }
    for (name, v) in [dq, dq_d] {
        for (i, (&x, j)) in v.iter().zip(&robot.joints).enumerate() {
            let vmax = VELOCITY_FACTOR * crate::control::envelope::joint_speed(j.limits.velocity);
            if x.abs() > vmax {
                return Some((
                    name,
                    i,
                    x,
                    format!(
                        "beyond {VELOCITY_FACTOR} x the velocity limit of joint '{}' ({vmax} rad/s)",
                        j.name
                    ),
                ));
            }
        }
    }
    None
}

/// The GravityPD model: handles into the value store plus the preallocated workspace.
pub struct GravityPd {
    q: VarVec<f64>,
    dq: VarVec<f64>,
    q_d: VarVec<f64>,
    dq_d: VarVec<f64>,
    kp: VarVec<f64>,
    kd: VarVec<f64>,
    tau_max: VarVec<f64>,
    ts: Var<f64>,
    gravity_param: VarVec<f64>,
    tau: VarVec<f64>,
    tau_g: VarVec<f64>,
    error_norm: Var<f64>,
    saturated: Var<i32>,
    input_fault: Var<bool>,
    /// the robot (gravity updated from the parameter at initialization)
    robot: Robot,
    /// dynamics workspace
    data: Data,
    /// measured q, rad (n)
    q_now: DVector<f64>,
    /// measured q̇, rad/s (n)
    dq_now: DVector<f64>,
    /// desired q, rad (n)
    q_ref: DVector<f64>,
    /// desired q̇, rad/s (n)
    dq_ref: DVector<f64>,
    /// torque of the last tick, N.m (n)
    tau_now: DVector<f64>,
    clock: SampledClock,
    /// an input was non-finite at the last tick
    fault: bool,
    experiment: ExperimentConfig,
}

fn per_joint(name: &str, v: &[f64], n: usize) -> Result<(), String> {
    if v.len() != n {
        return Err(format!(
            "config '{name}' has {} entries but the robot has {n} joints",
            v.len()
        ));
    }
    if let Some((i, x)) = v
        .iter()
        .enumerate()
        .find(|(_, x)| !(x.is_finite() && **x >= 0.0))
    {
        return Err(format!(
            "config '{name}[{}]' = {x} must be finite and >= 0",
            i + 1
        ));
    }
    Ok(())
}

impl GravityPd {
    /// Gains and limits must be finite (the declared minimum 0 is checked by the layer; an
    /// infinite gain would turn a zero error into a NaN torque).
    fn check_finite(&self, values: &Values, params: &[(&str, VarVec<f64>)]) -> Result<(), String> {
        for (name, v) in params {
            if let Some((i, x)) = values
                .slice(*v)
                .iter()
                .enumerate()
                .find(|(_, x)| !x.is_finite())
            {
                return Err(format!(
                    "parameter '{name}[{}]' = {x} must be finite",
                    i + 1
                ));
            }
        }
        Ok(())
    }
}

impl Model for GravityPd {
    fn build(ctx: &BuildContext<'_>, vars: &mut VariableBuilder) -> Result<Self, String> {
        let cfg: Config = ctx.config()?;
        let text = ctx.read_text(&cfg.robot.urdf)?;
        let robot = parse_urdf(&text).map_err(|e| format!("{}: {e}", cfg.robot.urdf))?;
        let n = robot.nv;
        if let Some(j) = robot.joints.iter().find(|j| j.kind != JointKind::Revolute) {
            return Err(format!(
                "{}: joint '{}' is prismatic; GravityPD supports revolute joints only",
                cfg.robot.urdf, j.name
            ));
        }
        let c = &cfg.control;
        if !(c.period.is_finite() && c.period > 0.0) {
            return Err(format!(
                "config 'control.period' = {} s must be positive",
                c.period
            ));
        }
        per_joint("control.kp", &c.kp, n)?;
        per_joint("control.kd", &c.kd, n)?;
        let limits: Vec<f64> = match &c.torque_limit {
            Some(l) => {
                per_joint("control.torque_limit", l, n)?;
                l.clone()
            }
            None => robot.joints.iter().map(|j| j.limits.effort).collect(),
        };
        if let Some((i, x)) = limits.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(format!(
                "joint '{}' has no finite effort limit ({x}); give control.torque_limit",
                robot.joints[i].name
            ));
        }
        let g0 = cfg.robot.gravity.unwrap_or([0.0, 0.0, -9.81]);
        if g0.iter().any(|x| !x.is_finite()) {
            return Err(format!("config 'robot.gravity' = {g0:?} must be finite"));
        }
        let joint = |what: &str| {
            robot
                .joints
                .iter()
                .map(|j| format!("{what} of joint {}", j.name))
                .collect::<Vec<_>>()
        };

        let q = vars
            .real_vec("q", n)
            .input()
            .start(0.0)
            .unit("rad")
            .element_descriptions(joint("measured angle"))
            .add()?;
        let dq = vars
            .real_vec("dq", n)
            .input()
            .start(0.0)
            .unit("rad/s")
            .element_descriptions(joint("measured velocity"))
            .add()?;
        let q_d = vars
            .real_vec("q_d", n)
            .input()
            .start(0.0)
            .unit("rad")
            .element_descriptions(joint("desired angle"))
            .add()?;
        let dq_d = vars
            .real_vec("dq_d", n)
            .input()
            .start(0.0)
            .unit("rad/s")
            .element_descriptions(joint("desired velocity"))
            .add()?;
        let tau = vars
            .real_vec("tau", n)
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("N.m")
            .element_descriptions(joint("commanded torque (0 before the first step)"))
            .add()?;
        let tau_g = vars
            .real_vec("tau_g", n)
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("N.m")
            .element_descriptions(joint("gravity torque g(q)"))
            .add()?;
        let error_norm = vars
            .real("error_norm")
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("rad")
            .description("|q_d - q|")
            .add()?;
        let saturated = vars
            .integer("saturated")
            .output()
            .initial(Initial::Exact)
            .start(0)
            .description("number of joints at their torque limit")
            .add()?;
        let input_fault = vars
            .boolean("input_fault")
            .output()
            .initial(Initial::Exact)
            .start(false)
            .description(
                "an input is not finite or a joint angle is absurd; the last torque is held",
            )
            .add()?;
        let kp = vars
            .real_vec("Kp", n)
            .parameter()
            .tunable()
            .starts(&c.kp)
            .min(0.0)
            .unit("N.m/rad")
            .element_descriptions(joint("stiffness"))
            .add()?;
        let kd = vars
            .real_vec("Kd", n)
            .parameter()
            .tunable()
            .starts(&c.kd)
            .min(0.0)
            .unit("N.m.s/rad")
            .element_descriptions(joint("damping"))
            .add()?;
        let tau_max = vars
            .real_vec("tau_max", n)
            .parameter()
            .starts(&limits)
            .min(0.0)
            .unit("N.m")
            .element_descriptions(joint("torque limit"))
            .add()?;
        let ts = vars
            .real("Ts")
            .parameter()
            .start(c.period)
            .min(1e-6)
            .max(1.0)
            .unit("s")
            .description("control period")
            .add()?;
        let gravity_param = vars
            .real_vec("gravity", 3)
            .parameter()
            .starts(&g0)
            .unit("m/s2")
            .description("gravity acceleration in the base frame")
            .add()?;

        let data = Data::new(&robot);
        Ok(GravityPd {
            q,
            dq,
            q_d,
            dq_d,
            kp,
            kd,
            tau_max,
            ts,
            gravity_param,
            tau,
            tau_g,
            error_norm,
            saturated,
            input_fault,
            robot,
            data,
            q_now: DVector::zeros(n),
            dq_now: DVector::zeros(n),
            q_ref: DVector::zeros(n),
            dq_ref: DVector::zeros(n),
            tau_now: DVector::zeros(n),
            clock: SampledClock::new(0.0, c.period)?,
            fault: false,
            experiment: cfg.experiment,
        })
    }

    fn info(&self) -> ModelInfo {
        ModelInfo {
            description: format!(
                "Gravity compensation plus joint PD control of the {}-joint arm '{}'",
                self.robot.nv, self.robot.name
            ),
            equations: "At every control tick t_k = t0 + k·Ts (inputs held since the last communication point):\n  \
                        τ = clamp(g(q) + Kp (q_d − q) + Kd (q̇_d − q̇), −τ_max, τ_max)\n\
                        g(q): gravity torques of the URDF model for the gravity parameter.\n\
                        Non-finite input, or q more than 0.5 rad outside its limits: the last torque is held\n  \
                        and input_fault = true."
                .into(),
            default_experiment: DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(self.experiment.stop_time.unwrap_or(2.0)),
                step_size: Some(self.experiment.step_size.unwrap_or(self.clock.period())),
                tolerance: None,
            },
            can_handle_variable_step: true,
        }
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        experiment: &Experiment,
        log: &Logger,
    ) -> Result<(), String> {
        self.check_finite(
            values,
            &[("Kp", self.kp), ("Kd", self.kd), ("tau_max", self.tau_max)],
        )?;
        let g = values.slice(self.gravity_param);
        if let Some((i, x)) = g.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(format!(
                "parameter 'gravity[{}]' = {x} must be finite",
                i + 1
            ));
        }
        self.robot.gravity = crate::dynamics::Vec3::new(g[0], g[1], g[2]);
        self.clock = SampledClock::new(experiment.start_time, values.get(self.ts))
            .map_err(|e| format!("parameter 'Ts': {e}"))?;
        self.fault = false;
        self.tau_now.fill(0.0);
        log.event(format_args!(
            "GravityPD: {} joints, Ts = {} s",
            self.robot.nv,
            values.get(self.ts)
        ));
        Ok(())
    }

    fn tunables_changed(&mut self, values: &mut Values, _changed: &Changes) -> Result<(), String> {
        self.check_finite(values, &[("Kp", self.kp), ("Kd", self.kd)])
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64, log: &Logger) -> StepOutcome {
        self.q_now
            .as_mut_slice()
            .copy_from_slice(values.slice(self.q));
        self.dq_now
            .as_mut_slice()
            .copy_from_slice(values.slice(self.dq));
        self.q_ref
            .as_mut_slice()
            .copy_from_slice(values.slice(self.q_d));
        self.dq_ref
            .as_mut_slice()
            .copy_from_slice(values.slice(self.dq_d));
        let finite = [&self.q_now, &self.dq_now, &self.q_ref, &self.dq_ref]
            .iter()
            .all(|v| v.iter().all(|x| x.is_finite()));
        let mut outcome = StepOutcome::Ok;
        let ticks = match self.clock.due(t, h) {
            Ok(ticks) => ticks,
            Err(m) => return StepOutcome::Error(m),
        };
        if ticks.is_empty() {
            return outcome;
        }
        let absurd = if finite {
            let inputs = [
                ("q", self.q_now.as_slice()),
                ("dq", self.dq_now.as_slice()),
                ("q_d", self.q_ref.as_slice()),
                ("dq_d", self.dq_ref.as_slice()),
            ];
            first_absurd(&self.robot, inputs)
        } else {
            None
        };
        if !finite || absurd.is_some() {
            if !self.fault {
                self.fault = true;
                outcome = StepOutcome::Warning(match absurd {
                    None => "a joint-state input is not finite; holding the last torque".into(),
                    Some((name, i, x, bound)) => format!(
                        "{name}[{}] = {x} is {bound}; holding the last torque",
                        i + 1
                    ),
                });
            }
            values.set(self.input_fault, true);
            return outcome;
        }
        if self.fault {
            self.fault = false;
            log.event(format_args!("GravityPD at t = {t} s: inputs valid again"));
        }
        // The law is memoryless and the inputs are held over the step, so every tick of this step
        // gives the same torque; the last tick's torque is the output.
        for _ in ticks {
            gravity(&self.robot, &mut self.data, self.q_now.as_slice());
            let (kp, kd, lim) = (
                values.slice(self.kp),
                values.slice(self.kd),
                values.slice(self.tau_max),
            );
            let mut saturated = 0;
            for i in 0..self.robot.nv {
                let raw = self.data.gravity_torque[i]
                    + kp[i] * (self.q_ref[i] - self.q_now[i])
                    + kd[i] * (self.dq_ref[i] - self.dq_now[i]);
                let clamped = raw.clamp(-lim[i], lim[i]);
                saturated += (clamped != raw) as i32;
                self.tau_now[i] = clamped;
            }
            values.set(self.saturated, saturated);
        }
        values
            .slice_mut(self.tau)
            .copy_from_slice(self.tau_now.as_slice());
        values
            .slice_mut(self.tau_g)
            .copy_from_slice(self.data.gravity_torque.as_slice());
        // scaled, so that no |q_d − q| the checks let through overflows the square
        let diff = || self.q_ref.iter().zip(self.q_now.iter()).map(|(d, q)| d - q);
        let scale = diff().fold(0.0f64, |m, x| m.max(x.abs()));
        let e = if scale > 0.0 {
            scale
                * diff()
                    .map(|x| (x / scale) * (x / scale))
                    .sum::<f64>()
                    .sqrt()
        } else {
            0.0
        };
        values.set(self.error_norm, e);
        values.set(self.input_fault, false);
        outcome
    }

    fn save_state(&self, out: &mut StateWriter) {
        self.clock.save(out);
        out.bool(self.fault);
        out.f64s(self.tau_now.as_slice());
    }

    fn load_state(&mut self, values: &Values, input: &mut StateReader<'_>) -> Result<(), String> {
        self.clock.load(input)?;
        self.fault = input.bool()?;
        input.finite_f64s_into(self.tau_now.as_mut_slice(), "torque")?;
        self.check_finite(
            values,
            &[
                ("Kp", self.kp),
                ("Kd", self.kd),
                ("tau_max", self.tau_max),
                ("gravity", self.gravity_param),
            ],
        )?;
        let g = values.slice(self.gravity_param);
        self.robot.gravity = crate::dynamics::Vec3::new(g[0], g[1], g[2]);
        Ok(())
    }
}
