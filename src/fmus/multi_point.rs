//! `MultiPointImpedance`: the multi-point impedance controller of Tsuji, Jazidie, Kaneko and
//! Nagamachi ([`crate::control::multi_point`]) as an FMI 2.0 co-simulation model.
//!
//! The configuration is `model = "MultiPointImpedance"` (optionally `identifier = "..."`) and
//! the keys of [`MultiPointConfig`]; the URDF is read through the FMI layer
//! (`resources/<urdf>`). Default experiment: the built-in circle and 1 s of rest, else 3 s, at
//! the control period.
//!
//! Variables (m joints, l task coordinates, one block per virtual point `vp.<name>`):
//! inputs `q`, `dq`, `ddq`, `ee.force`, `ee.moment`, `joint_torque`, `ee.x_d`, `ee.dx_d`, `ee.ddx_d`,
//! `vp.<name>.force`, `vp.<name>.x_d`, `.dx_d`, `.ddx_d`; outputs `tau`, `ee.x`, `ee.dx`,
//! `vp.<name>.x`, `vp.<name>.dx`, `rank_class`, `jc_rank`, `near_singular`,
//! `singularity_measure`, `fault`, `saturated`; tunable parameters `ee.inertia`, `ee.damping`,
//! `ee.stiffness`, `vp.<name>.inertia`, `.damping`, `.stiffness` (validated by the controller's
//! setters: a rejected value leaves the old ones in force); fixed parameters `mode`,
//! `ee_trajectory`, `circle.*`, `ee.centre` (polar task), `vp_trajectory`,
//! `acceleration_source`, `acceleration_cutoff`, `control_period`, `tau_max`, `fault.*`,
//! `null_space_damping`, `ee.sensor.negate`, `vp.<name>.sensor.negate`, `ee.sensing.source`,
//! `sensing.joint_torque_bandwidth`, `sensing.joint_torque_tare`. Force inputs are the
//! external force on the robot (F_ext); `*.sensor.negate` reads them as the robot's force on
//! its environment instead (MultiArmImpedance's default). Task-coordinate quantities carry the
//! unit of their coordinate (m or rad), so mixed-unit vectors and matrices are declared element
//! by element.
//!
//! Timing: the law runs at the ticks t_k = t0 + k·control_period of a [`SampledClock`], with the
//! inputs set at the communication point (zero-order hold); outputs change only in fmi2DoStep.

use nalgebra::DMatrix;

use crate::control::joint_torque::WrenchSource;
use crate::control::multi_point::config::{Definiteness, check_symmetric_definite};
use crate::control::multi_point::{
    AccelerationSource, ControlMode, ControllerEvent, EXIT_PERIODS, EndEffectorTrajectory,
    Impedance, ImpedanceConfig, Inputs, MatrixSpec, MultiPointConfig, MultiPointController,
    MultiPointError, Outputs, TaskConfig, VirtualTrajectory,
};
use crate::dynamics::{Model as Robot, parse_urdf};
use crate::fmi2::variables::Changes;
use crate::fmi2::{
    BuildContext, DefaultExperiment, Experiment, Initial, Logger, Model, ModelInfo, SampledClock,
    StateReader, StateWriter, StepOutcome, Values, Var, VarVec, VariableBuilder,
};

/// Largest observer bandwidth accepted, rad/s (K_O Δt must stay well below 1 at any usable period).
const MAX_OBSERVER_BANDWIDTH: f64 = 1.0e4;

/// Kind of a task coordinate: its unit and the unit of its generalised force.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Coord {
    Length,
    Angle,
}

impl Coord {
    /// unit of the coordinate, its rate and its acceleration
    fn units(self) -> [&'static str; 3] {
        match self {
            Coord::Length => ["m", "m/s", "m/s2"],
            Coord::Angle => ["rad", "rad/s", "rad/s2"],
        }
    }
}

/// The three matrices of a target impedance.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Part {
    Inertia,
    Damping,
    Stiffness,
}

const PARTS: [Part; 3] = [Part::Inertia, Part::Damping, Part::Stiffness];

impl Part {
    fn name(self) -> &'static str {
        match self {
            Part::Inertia => "inertia",
            Part::Damping => "damping",
            Part::Stiffness => "stiffness",
        }
    }
    fn symbol(self) -> &'static str {
        match self {
            Part::Inertia => "M",
            Part::Damping => "B",
            Part::Stiffness => "K",
        }
    }
    /// Unit of element (row, col): generalised force of `row` per (derivative of) coordinate
    /// `col`; `None` for the cross terms whose unit the layer does not list (given in the text).
    fn unit(self, row: Coord, col: Coord) -> (Option<&'static str>, &'static str) {
        use Coord::*;
        match (self, row, col) {
            (Part::Inertia, Length, Length) => (Some("kg"), "kg"),
            (Part::Inertia, Angle, Angle) => (Some("kg.m2"), "kg.m2"),
            (Part::Inertia, Angle, Length) => (None, "kg.m"),
            (Part::Inertia, Length, Angle) => (None, "N.s2/rad"),
            (Part::Damping, Length, Length) => (Some("N.s/m"), "N.s/m"),
            (Part::Damping, Angle, Angle) => (Some("N.m.s/rad"), "N.m.s/rad"),
            (Part::Damping, Angle, Length) => (None, "N.s"),
            (Part::Damping, Length, Angle) => (None, "N.s/rad"),
            (Part::Stiffness, Length, Length) => (Some("N/m"), "N/m"),
            (Part::Stiffness, Angle, Angle) => (Some("N.m/rad"), "N.m/rad"),
            (Part::Stiffness, Angle, Length) => (Some("N"), "N"),
            (Part::Stiffness, Length, Angle) => (None, "N/rad"),
        }
    }
}

/// How a declared variable is used.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    Input,
    Output,
    Tunable,
}

/// One Real element: its structured name, unit, description and start value.
struct Element {
    name: String,
    unit: Option<&'static str>,
    description: String,
    start: f64,
}

/// Declares `elements` as one vector (`shape` None) or matrix (`shape` Some((rows, cols)))
/// when they share a unit, else element by element under the same names; returns the handles.
fn declare_reals(
    vars: &mut VariableBuilder,
    base: &str,
    shape: Option<(usize, usize)>,
    elements: &[Element],
    role: Role,
) -> Result<Vec<Var<f64>>, String> {
    let same_unit = elements.iter().all(|e| e.unit == elements[0].unit);
    if same_unit && elements.len() > 1 {
        let d = match shape {
            Some((r, c)) => vars.real_mat(base, r, c),
            None => vars.real_vec(base, elements.len()),
        };
        let starts: Vec<f64> = elements.iter().map(|e| e.start).collect();
        let d = match role {
            Role::Input => d.input(),
            Role::Output => d.output().discrete().initial(Initial::Exact),
            Role::Tunable => d.parameter().tunable(),
        }
        .starts(&starts)
        .element_descriptions(elements.iter().map(|e| e.description.clone()).collect());
        let v: VarVec<f64> = match elements[0].unit {
            Some(u) => d.unit(u).add()?,
            None => d.add()?,
        };
        return Ok((0..v.len()).map(|i| v.element(i)).collect());
    }
    elements
        .iter()
        .map(|e| {
            let d = vars.real(&e.name);
            let d = match role {
                Role::Input => d.input(),
                Role::Output => d.output().discrete().initial(Initial::Exact),
                Role::Tunable => d.parameter().tunable(),
            }
            .start(e.start)
            .description(&e.description);
            match e.unit {
                Some(u) => d.unit(u).add(),
                None => d.add(),
            }
        })
        .collect()
}

/// The handles of one impedance triple (row-major l×l elements each) and their names.
struct ImpedanceVars {
    /// FMU name prefix, e.g. `ee` or `vp.joint3`
    prefix: String,
    n: usize,
    /// inertia, damping, stiffness elements, row-major, (n·n) each
    parts: [Vec<Var<f64>>; 3],
    /// structured names of the elements, parallel to `parts`
    names: [Vec<String>; 3],
}

impl ImpedanceVars {
    fn declare(
        vars: &mut VariableBuilder,
        prefix: &str,
        what: &str,
        coords: &[(Coord, String)],
        imp: &Impedance,
    ) -> Result<ImpedanceVars, String> {
        let n = coords.len();
        let mut parts: [Vec<Var<f64>>; 3] = Default::default();
        let mut names: [Vec<String>; 3] = Default::default();
        for (k, part) in PARTS.iter().enumerate() {
            let base = format!("{prefix}.{}", part.name());
            let mat = match part {
                Part::Inertia => &imp.inertia,
                Part::Damping => &imp.damping,
                Part::Stiffness => &imp.stiffness,
            };
            let mut elements = Vec::with_capacity(n * n);
            for a in 0..n {
                for b in 0..n {
                    let (unit, text) = part.unit(coords[a].0, coords[b].0);
                    elements.push(Element {
                        name: format!("{base}[{},{}]", a + 1, b + 1),
                        unit,
                        description: format!(
                            "target {} {}_{} of {what} (eq. {}), row {}, column {} ({text}); symmetric, {}: set (i,j) and (j,i) in one call",
                            part.name(),
                            part.symbol(),
                            if prefix == "ee" { "e" } else { "v" },
                            if prefix == "ee" { 2 } else { 14 },
                            coords[a].1,
                            coords[b].1,
                            if prefix == "ee" && *part == Part::Inertia {
                                "positive definite"
                            } else {
                                "positive semi-definite"
                            }
                        ),
                        start: mat[(a, b)],
                    });
                }
            }
            parts[k] = declare_reals(vars, &base, Some((n, n)), &elements, Role::Tunable)?;
            names[k] = elements.into_iter().map(|e| e.name).collect();
        }
        Ok(ImpedanceVars {
            prefix: prefix.to_string(),
            n,
            parts,
            names,
        })
    }

    /// The matrix of `part` from the value store.
    fn matrix(&self, values: &Values, part: usize) -> DMatrix<f64> {
        DMatrix::from_row_iterator(
            self.n,
            self.n,
            self.parts[part].iter().map(|&v| values.get(v)),
        )
    }

    fn impedance(&self, values: &Values) -> Impedance {
        Impedance {
            inertia: self.matrix(values, 0),
            damping: self.matrix(values, 1),
            stiffness: self.matrix(values, 2),
        }
    }

    fn changed(&self, changes: &Changes) -> bool {
        self.parts.iter().flatten().any(|v| v.changed_in(changes))
    }

    /// "name = value" of the elements among `changes`.
    fn changed_text(&self, values: &Values, changes: &Changes) -> String {
        let mut out = Vec::new();
        for (vs, ns) in self.parts.iter().zip(&self.names) {
            for (v, n) in vs.iter().zip(ns) {
                if v.changed_in(changes) {
                    out.push(format!("{n} = {}", values.get(*v)));
                }
            }
        }
        out.join(", ")
    }

    /// Checks symmetry and definiteness with the FMU parameter names.
    fn validate(&self, values: &Values, inertia: Definiteness) -> Result<(), String> {
        for (k, part) in PARTS.iter().enumerate() {
            let want = if *part == Part::Inertia {
                inertia
            } else {
                Definiteness::SemiPositive
            };
            check_symmetric_definite(
                &format!("{}.{}", self.prefix, part.name()),
                &self.matrix(values, k),
                want,
            )
            .map_err(|e| parameter_message(&e, None))?;
        }
        Ok(())
    }
}

/// The handles of one virtual point.
struct PointVars {
    /// rows of this point in the concatenated X_v
    row: usize,
    rows: usize,
    force: VarVec<f64>,
    x_d: VarVec<f64>,
    dx_d: VarVec<f64>,
    ddx_d: VarVec<f64>,
    x: VarVec<f64>,
    dx: VarVec<f64>,
    imp: ImpedanceVars,
}

/// An FMU parameter message from a controller error: `parameter 'name' = value rejected: bound`,
/// with the parameter renamed to `rename` when given.
fn parameter_message(e: &MultiPointError, rename: Option<&str>) -> String {
    match e {
        MultiPointError::Parameter {
            parameter,
            value,
            bound,
        } => {
            let value = value
                .strip_prefix("Rows(")
                .and_then(|v| v.strip_suffix(')'))
                .unwrap_or(value);
            format!(
                "parameter '{}' = {value} rejected: {bound}",
                rename.unwrap_or(parameter)
            )
        }
        other => other.to_string(),
    }
}

/// A force input as the external force on the robot that the law takes; `negate`: the input is
/// the robot's force on its environment (0 − x, so that a zero stays +0).
fn external(negate: bool, x: f64) -> f64 {
    if negate { 0.0 - x } else { x }
}

/// Is `s` an identifier of the structured naming convention?
fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && c.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The task coordinates of the end effector: kind and a label for descriptions.
fn task_coordinates(cfg: &MultiPointConfig) -> Result<Vec<(Coord, String)>, String> {
    Ok(match &cfg.task {
        TaskConfig::Cartesian { directions } => {
            let dirs =
                crate::control::multi_point::config::directions(directions, "task.directions")
                    .map_err(|e| e.to_string())?;
            dirs.iter()
                .map(|d| {
                    (
                        Coord::Length,
                        format!("position along ({:.4}, {:.4}, {:.4})", d[0], d[1], d[2]),
                    )
                })
                .collect()
        }
        TaskConfig::Polar { .. } => vec![
            (Coord::Angle, "φ (angle about the centre)".to_string()),
            (Coord::Length, "r (distance from the centre)".to_string()),
        ],
        TaskConfig::Pose => ["x", "y", "z"]
            .iter()
            .map(|a| (Coord::Length, format!("position {a}")))
            .chain(
                ["x", "y", "z"]
                    .iter()
                    .map(|a| (Coord::Angle, format!("rotation vector {a}"))),
            )
            .collect(),
    })
}

/// Integer codes of the enumeration parameters.
fn mode_code(m: ControlMode) -> i32 {
    match m {
        ControlMode::Conventional => 0,
        ControlMode::MultiPoint => 1,
    }
}
fn source_code(s: AccelerationSource) -> i32 {
    match s {
        AccelerationSource::Model => 0,
        AccelerationSource::Input => 1,
        AccelerationSource::Filtered { .. } => 2,
    }
}
fn ee_trajectory_code(t: &EndEffectorTrajectory) -> i32 {
    match t {
        EndEffectorTrajectory::Input => 0,
        EndEffectorTrajectory::Hold => 1,
        EndEffectorTrajectory::PaperCircle { .. } => 2,
    }
}

/// The MultiPointImpedance model: handles into the value store, the controller and its buffers.
pub struct MultiPointFmu {
    // ---- inputs
    q: VarVec<f64>,
    dq: VarVec<f64>,
    ddq: VarVec<f64>,
    ee_force: VarVec<f64>,
    ee_moment: VarVec<f64>,
    /// `joint_torque`: measured link-side joint torques (read with ee.sensing.source = 1)
    joint_torque: VarVec<f64>,
    /// `ee.sensing.source`, `sensing.joint_torque_bandwidth`, `sensing.joint_torque_tare`
    ee_source: Var<i32>,
    joint_torque_bandwidth: Var<f64>,
    joint_torque_tare: Var<bool>,
    /// `ee.sensor.negate`: the wrench input is the robot's wrench on its environment
    ee_negate: Var<bool>,
    /// `vp.<name>.sensor.negate`, one per point
    vp_negate: Vec<Var<bool>>,
    /// desired X_d, Ẋ_d, Ẍ_d, task coordinates (l each)
    x_d: Vec<Var<f64>>,
    dx_d: Vec<Var<f64>>,
    ddx_d: Vec<Var<f64>>,
    points: Vec<PointVars>,
    // ---- outputs
    tau: VarVec<f64>,
    ee_x: Vec<Var<f64>>,
    ee_dx: Vec<Var<f64>>,
    rank_class: Var<i32>,
    jc_rank: Var<i32>,
    near_singular: Var<bool>,
    singularity_measure: Var<f64>,
    fault: Var<i32>,
    saturated: Var<bool>,
    disturbance: VarVec<f64>,
    subtask_scale: Var<f64>,
    status: Var<i32>,
    // ---- parameters
    ee_imp: ImpedanceVars,
    mode: Var<i32>,
    ee_trajectory: Var<i32>,
    /// radius, duration, start angle, start time of the built-in circle (polar task only)
    circle: Option<[Var<f64>; 4]>,
    centre: Option<VarVec<f64>>,
    vp_trajectory: Var<i32>,
    acceleration_source: Var<i32>,
    acceleration_cutoff: Var<f64>,
    control_period: Var<f64>,
    tau_max: VarVec<f64>,
    hold_periods: Var<i32>,
    ramp_periods: Var<i32>,
    fault_damping: Var<f64>,
    null_space_damping: Var<f64>,
    observer_bandwidth: Var<f64>,
    jc_sigma_threshold: Var<f64>,
    jc_fade_damping: Var<f64>,
    // ---- workspace
    /// the configuration as read (parameters override it at initialization)
    base: MultiPointConfig,
    robot: Robot,
    ctrl: MultiPointController,
    inp: Inputs,
    out: Outputs,
    clock: SampledClock,
    /// the controller was rebuilt from the parameters (fmi2ExitInitializationMode ran)
    initialized: bool,
}

impl MultiPointFmu {
    /// The controller configuration the current parameter values describe, checked with the
    /// FMU's parameter names (the controller checks it again when it is built).
    fn config_from(&self, v: &Values) -> Result<MultiPointConfig, String> {
        let mut cfg = self.base.clone();
        cfg.mode = match v.get(self.mode) {
            0 => ControlMode::Conventional,
            1 => ControlMode::MultiPoint,
            x => {
                return Err(format!(
                    "parameter 'mode' = {x} rejected: must be 0 (conventional) or 1 (multi-point)"
                ));
            }
        };
        let period = v.get(self.control_period);
        if !(period.is_finite() && period > 0.0) {
            return Err(format!(
                "parameter 'control_period' = {period} rejected: must be finite and > 0"
            ));
        }
        cfg.control_period = period;
        let cutoff = v.get(self.acceleration_cutoff);
        cfg.acceleration_source = match v.get(self.acceleration_source) {
            0 => AccelerationSource::Model,
            1 => AccelerationSource::Input,
            2 => {
                let nyquist = 0.5 / period;
                if !(cutoff.is_finite() && cutoff > 0.0 && cutoff < nyquist) {
                    return Err(format!(
                        "parameter 'acceleration_cutoff' = {cutoff} rejected: must be > 0 and below the Nyquist frequency 1/(2 control_period) = {nyquist} Hz"
                    ));
                }
                AccelerationSource::Filtered { cutoff_hz: cutoff }
            }
            x => {
                return Err(format!(
                    "parameter 'acceleration_source' = {x} rejected: must be 0 (model), 1 (input ddq) or 2 (filtered)"
                ));
            }
        };
        cfg.trajectory.end_effector = match (v.get(self.ee_trajectory), &self.circle) {
            (0, _) => EndEffectorTrajectory::Input,
            (1, _) => EndEffectorTrajectory::Hold,
            (2, Some([r, d, a, s])) => {
                let (radius, duration, start_angle, start_time) =
                    (v.get(*r), v.get(*d), v.get(*a), v.get(*s));
                for (name, x) in [("circle.radius", radius), ("circle.duration", duration)] {
                    if !(x.is_finite() && x > 0.0) {
                        return Err(format!(
                            "parameter '{name}' = {x} rejected: must be finite and > 0"
                        ));
                    }
                }
                EndEffectorTrajectory::PaperCircle {
                    radius,
                    duration,
                    start_angle,
                    start_time,
                }
            }
            (x, _) => {
                return Err(format!(
                    "parameter 'ee_trajectory' = {x} rejected: must be 0 (inputs ee.x_d...), 1 (hold) {}",
                    if self.circle.is_some() {
                        "or 2 (built-in paper circle)"
                    } else {
                        "(the built-in circle needs a polar task)"
                    }
                ));
            }
        };
        cfg.trajectory.virtual_points = match v.get(self.vp_trajectory) {
            0 => VirtualTrajectory::Hold,
            1 => VirtualTrajectory::Input,
            x => {
                return Err(format!(
                    "parameter 'vp_trajectory' = {x} rejected: must be 0 (hold) or 1 (inputs)"
                ));
            }
        };
        if let (Some(c), TaskConfig::Polar { centre }) = (self.centre, &mut cfg.task) {
            let s = v.slice(c);
            *centre = [s[0], s[1]];
        }
        let lim = v.slice(self.tau_max);
        if let Some((i, x)) = lim
            .iter()
            .enumerate()
            .find(|(_, x)| !(x.is_finite() && **x > 0.0))
        {
            return Err(format!(
                "parameter 'tau_max[{}]' = {x} rejected: must be finite and > 0",
                i + 1
            ));
        }
        cfg.limits.torque = Some(lim.to_vec());
        let count = |name: &str, x: i32| {
            u32::try_from(x).map_err(|_| format!("parameter '{name}' = {x} rejected: must be ≥ 0"))
        };
        cfg.fault.hold_periods = count("fault.hold_periods", v.get(self.hold_periods))?;
        cfg.fault.ramp_periods = count("fault.ramp_periods", v.get(self.ramp_periods))?;
        for (name, var) in [
            ("fault.joint_damping", self.fault_damping),
            ("null_space_damping", self.null_space_damping),
        ] {
            let x = v.get(var);
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!(
                    "parameter '{name}' = {x} rejected: must be finite and ≥ 0"
                ));
            }
        }
        cfg.fault.joint_damping = v.get(self.fault_damping);
        cfg.null_space_damping = v.get(self.null_space_damping);
        let k_o = v.get(self.observer_bandwidth);
        if !(k_o.is_finite() && (0.0..=MAX_OBSERVER_BANDWIDTH).contains(&k_o)) {
            return Err(format!(
                "parameter 'observer.bandwidth' = {k_o} rejected: must be in [0, {MAX_OBSERVER_BANDWIDTH}] rad/s (0 = off)"
            ));
        }
        cfg.observer.bandwidth = k_o;
        let source = v.get(self.ee_source);
        cfg.end_effector.sensor.source = WrenchSource::from_index(source).ok_or_else(|| {
            format!("parameter 'ee.sensing.source' = {source} rejected: must be 0 (wrist_ft) or 1 (joint_torque)")
        })?;
        let k_w = v.get(self.joint_torque_bandwidth);
        if !(k_w > 0.0 && k_w <= MAX_OBSERVER_BANDWIDTH) {
            return Err(format!(
                "parameter 'sensing.joint_torque_bandwidth' = {k_w} rejected: must be in (0, {MAX_OBSERVER_BANDWIDTH}] rad/s"
            ));
        }
        cfg.sensing.joint_torque_bandwidth = k_w;
        cfg.sensing.joint_torque_tare = v.get(self.joint_torque_tare);
        let s0 = v.get(self.jc_sigma_threshold);
        if !(s0 >= 0.0 && s0 < 1.0) {
            return Err(format!(
                "parameter 'jc_sigma_threshold' = {s0} rejected: must be in [0, 1) (0 = no fade)"
            ));
        }
        cfg.numerics.jc_sigma_threshold = s0;
        let dj = v.get(self.jc_fade_damping);
        if !(dj.is_finite() && dj >= 0.0) {
            return Err(format!(
                "parameter 'jc_fade_damping' = {dj} rejected: must be finite and ≥ 0"
            ));
        }
        cfg.numerics.jc_fade_damping = dj;
        self.ee_imp.validate(v, Definiteness::Positive)?;
        cfg.end_effector_impedance = impedance_config(&self.ee_imp.impedance(v));
        for (p, vp) in self.points.iter().zip(cfg.virtual_points.iter_mut()) {
            p.imp.validate(v, Definiteness::SemiPositive)?;
            vp.impedance = impedance_config(&p.imp.impedance(v));
        }
        Ok(cfg)
    }

    /// Logs the controller's events of one tick; returns the warning text of a raised fault.
    fn report_events(&self, t: f64, log: &Logger, warning: &mut Option<String>) {
        for e in self.out.events.iter() {
            match *e {
                ControllerEvent::RankClassChanged { from, to } => log.event(format_args!(
                    "t = {t} s: rank class of J_c changed from {} ({from:?}) to {} ({to:?})",
                    from as i32, to as i32
                )),
                ControllerEvent::NearSingularEntered { measure } => log.event(format_args!(
                    "t = {t} s: near-singular configuration (smallest target/apparent inertia ratio {measure:.3e}); Λ is damped along that direction"
                )),
                ControllerEvent::NearSingularLeft { measure } => {
                    log.event(format_args!("t = {t} s: left the near-singular band (ratio {measure:.3e})"))
                }
                ControllerEvent::FaultRaised(f) => {
                    let text = format!(
                        "fault {} ({:?}) at t = {t} s: input '{}' element {}; holding the last valid torque for {} periods, then ramping to g(q) − D q̇ over {} periods",
                        f.code as i32,
                        f.code,
                        f.input,
                        f.index + 1,
                        self.ctrl.config().fault.hold_periods,
                        self.ctrl.config().fault.ramp_periods
                    );
                    match warning {
                        None => *warning = Some(text),
                        Some(_) => log.warning(format_args!("{text}")),
                    }
                }
                ControllerEvent::FaultCleared => {
                    log.event(format_args!("t = {t} s: inputs valid again; the control law resumes"))
                }
                ControllerEvent::SubtaskReduced { entered: true, scale } => log.event(format_args!(
                    "t = {t} s: sub-task torque reduced (subtask_scale {scale:.3} < 1: torque limits or J_c rank loss) so that the end-effector impedance keeps its torque (status bit 4)"
                )),
                ControllerEvent::SubtaskReduced { entered: false, .. } => log.event(format_args!(
                    "t = {t} s: sub-task torque whole again for {} periods",
                    EXIT_PERIODS
                )),
                ControllerEvent::EffectorUnmet { entered: true } => log.warning(format_args!(
                    "t = {t} s: the torque limits bind with the sub-task given up: the end-effector impedance cannot be met, torque clamped per joint (status bit 8)"
                )),
                ControllerEvent::EffectorUnmet { entered: false } => log.event(format_args!(
                    "t = {t} s: the end-effector torque is within the limits again for {EXIT_PERIODS} periods"
                )),
                ControllerEvent::JcRankLoss { entered: true, sigma_min } => log.event(format_args!(
                    "t = {t} s: J_c approaches rank loss (σ_min {sigma_min:.3e} < jc_sigma_threshold {}); the sub-task fades out (status bit 16)",
                    self.ctrl.config().numerics.jc_sigma_threshold
                )),
                ControllerEvent::JcRankLoss { entered: false, sigma_min } => log.event(format_args!(
                    "t = {t} s: J_c away from rank loss (σ_min {sigma_min:.3e}) for {EXIT_PERIODS} periods"
                )),
            }
        }
    }
}

fn impedance_config(imp: &Impedance) -> ImpedanceConfig {
    ImpedanceConfig {
        inertia: MatrixSpec::from_matrix(&imp.inertia),
        damping: MatrixSpec::from_matrix(&imp.damping),
        stiffness: MatrixSpec::from_matrix(&imp.stiffness),
    }
}

const EQUATIONS: &str = "\
Plant (eq. 12): M(q) q̈ + h(q, q̇) = τ + Jᵀ F_e + J_vᵀ F_v.
Target end-effector impedance (eq. 2), task coordinates X (Cartesian rows, polar (φ, r) about
ee.centre, or pose [p; log(R R_dᵀ)]):  M_e dẌ + B_e dẊ + K_e dX = F_e,  dX = X − X_d.
Law (eqs. 3, 13):  τ = τ_effector + τ_comp + τ_add − (J̄ J)ᵀ g_ext, clamped to ±tau_max, with
  τ_effector = Jᵀ[Λ(Ẍ_d − M_e⁻¹(B_e dẊ + K_e dX) − J̇q̇) − (I − Λ M_e⁻¹) F_e]      (eq. 4)
  Λ = (J M⁻¹ Jᵀ)⁻¹, eigenvalues of M_e^½ J M⁻¹ Jᵀ M_e^½ below 1/max_inertia_ratio damped
  (near_singular = true, singularity_measure = the smallest eigenvalue)
  τ_comp = C(q, q̇) q̇ + g(q)                                                   (eq. 5)
  J̄ = M⁻¹ Jᵀ Λ (eq. 6); N = I − Jᵀ J̄ᵀ (eqs. 7, 9): τ_add = N τ*_add minimises
  (τ*_add − τ_add)ᵀ M⁻¹ (τ*_add − τ_add) (eq. 8); N Jᵀ = 0 (eq. 17) and J M⁻¹ N = 0: τ_add
  never changes the end-effector acceleration
  τ_add = N(−J_vᵀ(M_v dẌ_v + B_v dẊ_v + K_v dX_v) + M q̈)                      (eqs. 15-16)
  g_ext = J_vᵀ F_v (+ the end-effector wrench outside the task directions): eq. 13's
  cancellation of the forces on the virtual points (multi-point mode).
Virtual points (eqs. 10-11, 14): X_v = world coordinates of points on the links along chosen
directions, J_v their stacked Jacobian, M_v dẌ_v + B_v dẊ_v + K_v dX_v = F_v (rows whose M_v,
B_v, K_v are all zero take no part).
q̈ in eq. 16 (acceleration_source): 0 = model (solves the algebraic loop of eq. 16 with the
model: eq. 18 exactly), 1 = the ddq input (a plant's last acceleration, one period old in a
co-simulation), 2 = backward difference of dq through 1/(T s + 1), T = 1/(2π acceleration_cutoff).
Closed loop (eq. 18): N J_vᵀ(M_v dẌ_v + B_v dẊ_v + K_v dX_v − F_v) = 0.
Torque sent: τ = τ_effector + τ_comp + τ_cancel + d̂ + s w τ_add − s (1 − w) N D q̇, clamped:
  d̂ (output disturbance): eq. 8's disturbance estimate, a generalized-momentum observer of
  bandwidth observer.bandwidth on the model's balance M q̈ + C q̇ + g = τ + Jᵀ F_e + J_vᵀ F_v − d
  with the torque sent; it takes up link mass and inertia errors and friction, not the measured
  forces. w = x²(3 − 2x), x = min(σ_min(J_c)/jc_sigma_threshold, 1), fades the sub-task out near
  a rank loss of J_c, D = jc_fade_damping damps the released null space; s ∈ [0, 1] is the largest
  factor that keeps |τ_i| ≤ tau_max[i], so the limits take the sub-task's torque first
  (subtask_scale = s w). When s = 0 still exceeds a limit, τ is clamped per joint and status bit 8
  reports that the end-effector impedance cannot be met.
Theorem 1: N J_vᵀ has full column rank iff J_c = [J_v; J] has full row rank. rank_class:
  0 no sub-task (conventional mode or all virtual impedances zero), 1 redundant (full row
  rank, rows < m), 2 non-singular (square, full rank), 3 over-constrained (rows > m),
  4 singular (rank-deficient). In 1-2 eq. 14 holds exactly; in 3-4 only eq. 18 does, while
  the end-effector impedance (eq. 2) holds exactly in every class.
Built-in trajectory (ee_trajectory = 2, polar task): φ_d = φ₀ + 2π(10 s³ − 15 s⁴ + 6 s⁵),
s = clamp((t − t₀)/t_f, 0, 1), r_d = circle.radius (eq. 19 of the paper is garbled in print;
this quintic goes from φ₀ to φ₀ + 2π with zero velocity and acceleration at both ends).
Polar task: the Jacobian of (φ, r) is J_p = [[−d_y/r², d_x/r²], [d_x/r, d_y/r]], d = X − c; F_e
in (φ, r) is (moment about the centre, radial force).
Singularity of the paper's example: with joint 3 held in y, J_c = [J_v; J] loses rank when link 3
is parallel to y (or links 1 and 2 are aligned). With the circle's centre at the held y of joint
3 (the shipped configuration), |y_e − y_3| ≤ r = 0.25 m < 0.4 m (link 3), so link 3 stays within
±38.7° of horizontal and the task never reaches that singularity; a centre with
|c_y − y_3| ≥ 0.4 m − r lets the circle reach it.
Faults (fault output, once in the log, fmi2Warning on the step it appears): NaN/Inf inputs,
q beyond the URDF limits, q̇ far beyond the velocity limits: the last valid torque is held for
fault.hold_periods, then ramped over fault.ramp_periods to g(q) − fault.joint_damping q̇; the
torque is always finite and within ±tau_max. Codes: 0 none, 1 non-finite input, 2 joint
position out of range, 3 joint velocity out of range, 4 numerical failure, 5 input size, 6 a finite input beyond its physical bound.
Timing: the law runs at t_k = t0 + k·control_period with the inputs of the communication point;
outputs change only in fmi2DoStep (no direct feedthrough).
Run time: the impedance matrices (ee.*, vp.<name>.*) are tunable; each change is validated
(symmetric, M_e positive definite, the rest positive semi-definite; set (i,j) and (j,i) in one
call) and a rejected call returns fmi2Error naming the parameter, its value and the bound, with
the values accepted before left in force. Zero virtual impedances switch the sub-task off
(rank_class 0). All other parameters (mode, trajectories, acceleration source, control
period, limits, fault policy) are fixed after initialization.";

impl Model for MultiPointFmu {
    fn build(ctx: &BuildContext<'_>, vars: &mut VariableBuilder) -> Result<Self, String> {
        let base: MultiPointConfig = ctx.config()?;
        let text = ctx.read_text(&base.urdf)?;
        let robot = parse_urdf(&text).map_err(|e| format!("{}: {e}", base.urdf))?;
        let ctrl =
            MultiPointController::with_model(&base, robot.clone()).map_err(|e| e.to_string())?;
        for vp in &base.virtual_points {
            if !is_identifier(&vp.name) {
                return Err(format!(
                    "virtual point name '{}' must be an identifier ([A-Za-z_][A-Za-z0-9_]*): it names the FMU variables vp.<name>.*",
                    vp.name
                ));
            }
        }
        let m = robot.nv;
        let coords = task_coordinates(&base)?;
        let joint = |what: &str| {
            robot
                .joints
                .iter()
                .map(|j| format!("{what} of joint {}", j.name))
                .collect::<Vec<_>>()
        };
        let q0 = base.initial_posture.clone().unwrap_or_else(|| vec![0.0; m]);

        // ---- inputs
        let q = vars
            .real_vec("q", m)
            .input()
            .starts(&q0)
            .unit("rad")
            .element_descriptions(joint("measured angle"))
            .add()?;
        let dq = vars
            .real_vec("dq", m)
            .input()
            .start(0.0)
            .unit("rad/s")
            .element_descriptions(joint("measured velocity"))
            .add()?;
        let ddq = vars
            .real_vec("ddq", m)
            .input()
            .start(0.0)
            .unit("rad/s2")
            .element_descriptions(joint(
                "measured acceleration (read only when acceleration_source = 1, input; e.g. the plant's last q̈)",
            ))
            .add()?;
        let ee_force = vars
            .real_vec("ee.force", 3)
            .input()
            .start(0.0)
            .unit("N")
            .description("force at the end-effector point, world axes. Convention: the external force F_e the environment applies to the robot (eq. 2); ee.sensor.negate = true flips it to the force the robot applies to the environment")
            .add()?;
        let ee_moment = vars
            .real_vec("ee.moment", 3)
            .input()
            .start(0.0)
            .unit("N.m")
            .description("moment on the end-effector frame, world axes (part of F_e in the pose task; with other tasks its effect on the end effector is cancelled in multi-point mode, eq. 13). Convention: the external moment the environment applies to the robot; ee.sensor.negate = true flips it to the moment the robot applies to the environment")
            .add()?;
        let joint_torque = vars
            .real_vec("joint_torque", m)
            .input()
            .start(0.0)
            .unit("N.m")
            .element_descriptions(joint(
                "measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1",
            ))
            .add()?;
        let traj = |k: usize, what: &str, note: &str| -> Vec<Element> {
            coords
                .iter()
                .enumerate()
                .map(|(i, (c, label))| Element {
                    name: format!("ee.{what}[{}]", i + 1),
                    unit: Some(c.units()[k]),
                    description: format!("{note}, {label} (read when ee_trajectory = 0, inputs)"),
                    start: 0.0,
                })
                .collect()
        };
        let x_d = declare_reals(
            vars,
            "ee.x_d",
            None,
            &traj(0, "x_d", "desired end-effector coordinate X_d"),
            Role::Input,
        )?;
        let dx_d = declare_reals(
            vars,
            "ee.dx_d",
            None,
            &traj(1, "dx_d", "desired end-effector rate Ẋ_d"),
            Role::Input,
        )?;
        let ddx_d = declare_reals(
            vars,
            "ee.ddx_d",
            None,
            &traj(2, "ddx_d", "desired end-effector acceleration Ẍ_d"),
            Role::Input,
        )?;

        // ---- virtual points: inputs and outputs
        let mut points = Vec::new();
        for (k, (vp, cfgp)) in ctrl
            .virtual_points()
            .iter()
            .zip(&base.virtual_points)
            .enumerate()
        {
            let p = format!("vp.{}", vp.name);
            let rows = vp.rows;
            let dirs =
                crate::control::multi_point::config::directions(&cfgp.directions, "directions")
                    .map_err(|e| e.to_string())?;
            let row_text: Vec<String> = dirs
                .iter()
                .map(|d| format!("along ({:.4}, {:.4}, {:.4})", d[0], d[1], d[2]))
                .collect();
            let per_row = |what: &str, note: &str| {
                row_text
                    .iter()
                    .map(|r| format!("{what} {r}{note}"))
                    .collect::<Vec<_>>()
            };
            let on = format!(
                "virtual point '{}' (frame {}, offset {:?})",
                vp.name, cfgp.frame, cfgp.offset
            );
            let force = vars
                .real_vec(&format!("{p}.force"), 3)
                .input()
                .start(0.0)
                .unit("N")
                .description(&format!("force at {on}, world axes (eqs. 12-13). Convention: the external force the environment applies to the robot; {p}.sensor.negate = true flips it to the force the robot applies to the environment"))
                .add()?;
            let vin = |name: &str, unit: &str, what: &str, vars: &mut VariableBuilder| {
                vars.real_vec(&format!("{p}.{name}"), rows)
                    .input()
                    .start(0.0)
                    .unit(unit)
                    .element_descriptions(per_row(
                        what,
                        &format!(", {on} (read when vp_trajectory = 1, inputs)"),
                    ))
                    .add()
            };
            let x_d = vin("x_d", "m", "desired position X_v^d", vars)?;
            let dx_d = vin("dx_d", "m/s", "desired velocity", vars)?;
            let ddx_d = vin("ddx_d", "m/s2", "desired acceleration", vars)?;
            let vout = |name: &str, what: &str, vars: &mut VariableBuilder| {
                vars.real_vec(&format!("{p}.{name}"), rows)
                    .output()
                    .discrete()
                    .initial(Initial::Exact)
                    .start(0.0)
                    .unit("m")
                    .element_descriptions(per_row(what, &format!(", {on}")))
                    .add()
            };
            let x = vout("x", "world coordinate X_v", vars)?;
            let dx = vout("dx", "deviation dX_v = X_v − X_v^d", vars)?;
            let vcoords: Vec<(Coord, String)> = row_text
                .iter()
                .map(|r| (Coord::Length, r.clone()))
                .collect();
            let imp = ImpedanceVars::declare(
                vars,
                &p,
                &format!("virtual point '{}'", vp.name),
                &vcoords,
                ctrl.virtual_impedance(k).expect("point exists"),
            )?;
            points.push(PointVars {
                row: vp.row,
                rows,
                force,
                x_d,
                dx_d,
                ddx_d,
                x,
                dx,
                imp,
            });
        }

        // ---- outputs
        let tau = vars
            .real_vec("tau", m)
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("N.m")
            .element_descriptions(joint(
                "commanded torque τ (eq. 13; 0 before the first step)",
            ))
            .add()?;
        let outs = |k: usize, what: &str, note: &str| -> Vec<Element> {
            coords
                .iter()
                .enumerate()
                .map(|(i, (c, label))| Element {
                    name: format!("ee.{what}[{}]", i + 1),
                    unit: Some(c.units()[k]),
                    description: format!("{note}, {label}"),
                    start: 0.0,
                })
                .collect()
        };
        let ee_x = declare_reals(
            vars,
            "ee.x",
            None,
            &outs(0, "x", "end-effector task coordinate X (φ unwrapped)"),
            Role::Output,
        )?;
        let ee_dx = declare_reals(
            vars,
            "ee.dx",
            None,
            &outs(0, "dx", "end-effector deviation dX = X − X_d"),
            Role::Output,
        )?;
        let rank_class = vars
            .integer("rank_class")
            .output()
            .initial(Initial::Exact)
            .start(0)
            .description("Theorem 1 class of J_c = [J_v; J]: 0 no sub-task, 1 redundant, 2 non-singular, 3 over-constrained, 4 singular")
            .add()?;
        let jc_rank = vars
            .integer("jc_rank")
            .output()
            .initial(Initial::Exact)
            .start(0)
            .description(
                "numerical rank of the row-normalised J_c (active virtual rows and the task rows)",
            )
            .add()?;
        let near_singular = vars
            .boolean("near_singular")
            .output()
            .initial(Initial::Exact)
            .start(false)
            .description(
                "Λ is damped along at least one direction (end-effector impedance relaxed there)",
            )
            .add()?;
        let singularity_measure = vars
            .real("singularity_measure")
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("1")
            .description(
                "smallest eigenvalue of M_e^½ J M⁻¹ Jᵀ M_e^½ (target over apparent inertia; 0 at a singularity)",
            )
            .add()?;
        let fault = vars
            .integer("fault")
            .output()
            .initial(Initial::Exact)
            .start(0)
            .description("active fault: 0 none, 1 non-finite input, 2 joint position out of range, 3 joint velocity out of range, 4 numerical failure, 5 input size, 6 input beyond its physical bound")
            .add()?;
        let saturated = vars
            .boolean("saturated")
            .output()
            .initial(Initial::Exact)
            .start(false)
            .description("some |τ_i| reached tau_max[i]")
            .add()?;
        let disturbance = vars
            .real_vec("disturbance", m)
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(0.0)
            .unit("N.m")
            .element_descriptions(joint(
                "estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0)",
            ))
            .add()?;
        let subtask_scale = vars
            .real("subtask_scale")
            .output()
            .discrete()
            .initial(Initial::Exact)
            .start(1.0)
            .unit("1")
            .description("factor s·w in [0, 1] on the sub-task torque τ_add: w fades it out as σ_min(J_c) falls below jc_sigma_threshold, s is the largest factor that keeps every |τ_i| within tau_max[i]")
            .add()?;
        let status = vars
            .integer("status")
            .output()
            .initial(Initial::Exact)
            .start(0)
            .description(&format!(
                "bits: 1 Λ damped near a singularity of J (near_singular), 2 some |τ_i| at tau_max[i], 4 sub-task torque scaled down or given up (subtask_scale < 1) so that the end-effector impedance keeps its torque, 8 the end-effector impedance cannot be met within tau_max (sub-task given up and τ still clamped), 16 J_c approaching rank loss (σ_min below jc_sigma_threshold: the sub-task fades out), 32 fault active; bits 4, 8 and 16 are set on entry and cleared {EXIT_PERIODS} clear periods after, each with one log line"
            ))
            .add()?;

        // ---- parameters
        let ee_imp = ImpedanceVars::declare(
            vars,
            "ee",
            "the end effector",
            &coords,
            ctrl.end_effector_impedance(),
        )?;
        let mode = vars
            .integer("mode")
            .parameter()
            .fixed()
            .start(mode_code(base.mode))
            .min(0.0)
            .max(1.0)
            .description("0 conventional impedance control (τ_add = 0), 1 multi-point impedance control; fixed (to switch the sub-task off at run time, set the virtual impedances to zero: rank_class becomes 0)")
            .add()?;
        let polar = matches!(base.task, TaskConfig::Polar { .. });
        let ee_trajectory = vars
            .integer("ee_trajectory")
            .parameter()
            .fixed()
            .start(ee_trajectory_code(&base.trajectory.end_effector))
            .min(0.0)
            .max(if polar { 2.0 } else { 1.0 })
            .description(if polar {
                "desired end-effector trajectory: 0 the inputs ee.x_d, ee.dx_d, ee.ddx_d, 1 hold X(t0), 2 the paper's built-in circle (circle.*)"
            } else {
                "desired end-effector trajectory: 0 the inputs ee.x_d, ee.dx_d, ee.ddx_d, 1 hold X(t0)"
            })
            .add()?;
        let (circle, centre) = if let TaskConfig::Polar { centre } = &base.task {
            let (r, d, a, s) = match base.trajectory.end_effector {
                EndEffectorTrajectory::PaperCircle {
                    radius,
                    duration,
                    start_angle,
                    start_time,
                } => (radius, duration, start_angle, start_time),
                _ => (0.25, 2.0, 0.0, 0.0),
            };
            let param =
                |name: &str, unit: &str, start: f64, text: &str, vars: &mut VariableBuilder| {
                    vars.real(name)
                        .parameter()
                        .fixed()
                        .start(start)
                        .unit(unit)
                        .description(text)
                        .add()
                };
            let circle = [
                param("circle.radius", "m", r, "built-in circle: r_d (> 0)", vars)?,
                param(
                    "circle.duration",
                    "s",
                    d,
                    "built-in circle: t_f, duration of the quintic (> 0)",
                    vars,
                )?,
                param("circle.start_angle", "rad", a, "built-in circle: φ₀", vars)?,
                param(
                    "circle.start_time",
                    "s",
                    s,
                    "built-in circle: t₀, time the quintic starts",
                    vars,
                )?,
            ];
            let c = vars
                .real_vec("ee.centre", 2)
                .parameter()
                .fixed()
                .starts(centre)
                .unit("m")
                .description("centre c of the polar task coordinates (φ, r), world x and y")
                .add()?;
            (Some(circle), Some(c))
        } else {
            (None, None)
        };
        let vp_trajectory = vars
            .integer("vp_trajectory")
            .parameter()
            .fixed()
            .start(match base.trajectory.virtual_points {
                VirtualTrajectory::Hold => 0,
                VirtualTrajectory::Input => 1,
            })
            .min(0.0)
            .max(1.0)
            .description("desired virtual-point trajectories: 0 hold X_v(t0) (the paper's choice), 1 the inputs vp.<name>.x_d, dx_d, ddx_d")
            .add()?;
        let acceleration_source = vars
            .integer("acceleration_source")
            .parameter()
            .fixed()
            .start(source_code(base.acceleration_source))
            .min(0.0)
            .max(2.0)
            .description("q̈ of eq. 16: 0 model (solves the algebraic loop, eq. 18 exact), 1 the ddq input, 2 filtered differentiation of dq (acceleration_cutoff)")
            .add()?;
        let cutoff0 = match base.acceleration_source {
            AccelerationSource::Filtered { cutoff_hz } => cutoff_hz,
            _ => 400.0_f64.min(0.25 / base.control_period),
        };
        let acceleration_cutoff = vars
            .real("acceleration_cutoff")
            .parameter()
            .fixed()
            .start(cutoff0)
            .min(0.0)
            .unit("Hz")
            .description("cutoff of the acceleration filter (acceleration_source = 2), below 1/(2 control_period)")
            .add()?;
        let control_period = vars
            .real("control_period")
            .parameter()
            .fixed()
            .start(base.control_period)
            .min(1e-6)
            .max(1.0)
            .unit("s")
            .description("control period Δt (≥ 1 µs): the law runs at t0 + k Δt")
            .add()?;
        let limits: Vec<f64> = ctrl.torque_limits().iter().copied().collect();
        let tau_max = vars
            .real_vec("tau_max", m)
            .parameter()
            .fixed()
            .starts(&limits)
            .min(0.0)
            .unit("N.m")
            .element_descriptions(joint("torque limit (> 0)"))
            .add()?;
        let hold_periods = vars
            .integer("fault.hold_periods")
            .parameter()
            .fixed()
            .start(base.fault.hold_periods.min(i32::MAX as u32) as i32)
            .min(0.0)
            .description("fault policy: control periods the last valid torque is held")
            .add()?;
        let ramp_periods = vars
            .integer("fault.ramp_periods")
            .parameter()
            .fixed()
            .start(base.fault.ramp_periods.min(i32::MAX as u32) as i32)
            .min(0.0)
            .description("fault policy: control periods of the ramp to the safe torque g(q) − D q̇")
            .add()?;
        let fault_damping = vars
            .real("fault.joint_damping")
            .parameter()
            .fixed()
            .start(base.fault.joint_damping)
            .min(0.0)
            .unit("N.m.s/rad")
            .description(
                "fault policy: joint damping D of the safe torque (stable while D Δt / I < 2)",
            )
            .add()?;
        let null_space_damping = vars
            .real("null_space_damping")
            .parameter()
            .fixed()
            .start(base.null_space_damping)
            .min(0.0)
            .unit("N.m.s/rad")
            .description("joint damping applied through the projector to null-space motion no virtual row covers (0 in the paper)")
            .add()?;

        let observer_bandwidth = vars
            .real("observer.bandwidth")
            .parameter()
            .fixed()
            .start(base.observer.bandwidth)
            .min(0.0)
            .max(MAX_OBSERVER_BANDWIDTH)
            .unit("rad/s")
            .description("bandwidth K_O of the disturbance observer whose estimate d̂ (output disturbance) is added to τ (eq. 8): a generalized-momentum observer on the model's M, C, g minus the measured forces, so it takes up link mass and inertia errors and friction; 0 = off")
            .add()?;
        let jc_sigma_threshold = vars
            .real("jc_sigma_threshold")
            .parameter()
            .fixed()
            .start(base.numerics.jc_sigma_threshold)
            .min(0.0)
            .max(1.0)
            .unit("1")
            .description("smallest singular value of the row-normalised J_c = [J_v; J] below which the sub-task torque fades out smoothly (w = x²(3 − 2x), x = σ_min / threshold; status bit 16); in [0, 1), 0 = no fade")
            .add()?;
        let jc_fade_damping = vars
            .real("jc_fade_damping")
            .parameter()
            .fixed()
            .start(base.numerics.jc_fade_damping)
            .min(0.0)
            .unit("N.m.s/rad")
            .description("joint damping D that replaces the faded sub-task near a rank loss of J_c: the sub-task sent is w τ_add − (1 − w) N D q̇ (≥ 0)")
            .add()?;
        let ee_source = vars
            .integer("ee.sensing.source")
            .parameter()
            .fixed()
            .start(base.end_effector.sensor.source.index())
            .min(0.0)
            .max(1.0)
            .description("where F_e comes from: 0 the inputs ee.force and ee.moment, 1 the joint torque sensors (input joint_torque, through an external-torque observer and J_e^T's damped least-squares inverse; ee.force and ee.moment are then ignored, the vp forces still read)")
            .add()?;
        let joint_torque_bandwidth = vars
            .real("sensing.joint_torque_bandwidth")
            .parameter()
            .fixed()
            .start(base.sensing.joint_torque_bandwidth)
            .min(1e-3)
            .max(MAX_OBSERVER_BANDWIDTH)
            .unit("rad/s")
            .description("bandwidth K_W of the external-torque observer of ee.sensing.source = 1")
            .add()?;
        let joint_torque_tare = vars
            .boolean("sensing.joint_torque_tare")
            .parameter()
            .fixed()
            .start(base.sensing.joint_torque_tare)
            .description("with ee.sensing.source = 1 the first 10/K_W are taken as contact-free: the link-model error is tared then")
            .add()?;
        let ee_negate = vars
            .boolean("ee.sensor.negate")
            .parameter()
            .fixed()
            .start(base.end_effector.sensor.negate)
            .description("flips the sign of ee.force and ee.moment: true reads them as the wrench the robot applies to the environment, false (default) as the external wrench the environment applies to the robot")
            .add()?;
        let mut vp_negate = Vec::with_capacity(base.virtual_points.len());
        for vp in &base.virtual_points {
            let p = format!("vp.{}", vp.name);
            vp_negate.push(
                vars.boolean(&format!("{p}.sensor.negate"))
                    .parameter()
                    .fixed()
                    .start(vp.sensor.negate)
                    .description(&format!("flips the sign of {p}.force: true reads it as the force the robot applies to the environment, false (default) as the external force the environment applies to the robot"))
                    .add()?,
            );
        }

        let inp = Inputs::new(&ctrl);
        let out = Outputs::new(&ctrl);
        Ok(MultiPointFmu {
            q,
            dq,
            ddq,
            ee_force,
            ee_moment,
            joint_torque,
            ee_source,
            joint_torque_bandwidth,
            joint_torque_tare,
            ee_negate,
            vp_negate,
            x_d,
            dx_d,
            ddx_d,
            points,
            tau,
            ee_x,
            ee_dx,
            rank_class,
            jc_rank,
            near_singular,
            singularity_measure,
            fault,
            saturated,
            disturbance,
            subtask_scale,
            status,
            ee_imp,
            mode,
            ee_trajectory,
            circle,
            centre,
            vp_trajectory,
            acceleration_source,
            acceleration_cutoff,
            control_period,
            tau_max,
            hold_periods,
            ramp_periods,
            fault_damping,
            null_space_damping,
            observer_bandwidth,
            jc_sigma_threshold,
            jc_fade_damping,
            clock: SampledClock::new(0.0, base.control_period)?,
            base,
            robot,
            ctrl,
            inp,
            out,
            initialized: false,
        })
    }

    fn info(&self) -> ModelInfo {
        let cfg = &self.base;
        let stop = match cfg.trajectory.end_effector {
            EndEffectorTrajectory::PaperCircle {
                duration,
                start_time,
                ..
            } => start_time.max(0.0) + duration + 1.0,
            _ => 3.0,
        };
        ModelInfo {
            description: format!(
                "Multi-point impedance control (Tsuji et al.) of the {}-joint arm '{}': end-effector impedance in {} coordinates, {} virtual point(s)",
                self.robot.nv,
                self.robot.name,
                match cfg.task {
                    TaskConfig::Cartesian { .. } => "Cartesian",
                    TaskConfig::Polar { .. } => "polar",
                    TaskConfig::Pose => "pose",
                },
                cfg.virtual_points.len()
            ),
            equations: EQUATIONS.into(),
            default_experiment: DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(stop),
                step_size: Some(cfg.control_period),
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
        let cfg = self.config_from(values)?;
        let ctrl = MultiPointController::with_model(&cfg, self.robot.clone()).map_err(|e| {
            format!(
                "the parameters give an invalid controller: {}",
                parameter_message(&e, None)
            )
        })?;
        self.clock = SampledClock::new(experiment.start_time, cfg.control_period)
            .map_err(|e| format!("parameter 'control_period': {e}"))?;
        self.inp = Inputs::new(&ctrl);
        self.out = Outputs::new(&ctrl);
        self.ctrl = ctrl;
        self.initialized = true;
        log.event(format_args!(
            "MultiPointImpedance: {} joints, task dimension {}, {} virtual row(s), mode {:?}, acceleration source {:?}, Δt = {} s",
            self.robot.nv,
            self.ctrl.task_dimension(),
            self.ctrl.virtual_rows(),
            cfg.mode,
            cfg.acceleration_source,
            cfg.control_period
        ));
        Ok(())
    }

    fn tunables_changed(&mut self, values: &mut Values, changed: &Changes) -> Result<(), String> {
        let old_ee = self.ctrl.end_effector_impedance().clone();
        let old_vp: Vec<Impedance> = (0..self.points.len())
            .map(|k| self.ctrl.virtual_impedance(k).expect("point").clone())
            .collect();
        let mut result = Ok(());
        if self.ee_imp.changed(changed) {
            let imp = self.ee_imp.impedance(values);
            result = self.ctrl.set_end_effector_impedance(&imp).map_err(|e| {
                format!(
                    "{} (set: {})",
                    parameter_message(&e, Some(&rename(&e, "ee"))),
                    self.ee_imp.changed_text(values, changed)
                )
            });
        }
        for (k, p) in self.points.iter().enumerate() {
            if result.is_err() || !p.imp.changed(changed) {
                continue;
            }
            let imp = p.imp.impedance(values);
            result = self.ctrl.set_virtual_impedance(k, &imp).map_err(|e| {
                format!(
                    "{} (set: {})",
                    parameter_message(&e, Some(&rename(&e, &p.imp.prefix))),
                    p.imp.changed_text(values, changed)
                )
            });
        }
        if result.is_err() {
            // the layer restores the value store; put the controller's impedances back too
            self.ctrl
                .set_end_effector_impedance(&old_ee)
                .expect("the previous impedance was accepted");
            for (k, imp) in old_vp.iter().enumerate() {
                self.ctrl
                    .set_virtual_impedance(k, imp)
                    .expect("the previous impedance was accepted");
            }
        }
        result
    }

    fn do_step(&mut self, values: &mut Values, t: f64, h: f64, log: &Logger) -> StepOutcome {
        let ticks = match self.clock.due(t, h) {
            Ok(ticks) => ticks,
            Err(m) => return StepOutcome::Error(m),
        };
        if ticks.is_empty() {
            return StepOutcome::Ok;
        }
        let inp = &mut self.inp;
        inp.q.as_mut_slice().copy_from_slice(values.slice(self.q));
        inp.dq.as_mut_slice().copy_from_slice(values.slice(self.dq));
        inp.ddq
            .as_mut_slice()
            .copy_from_slice(values.slice(self.ddq));
        let (f, mu) = (values.slice(self.ee_force), values.slice(self.ee_moment));
        let neg = values.get(self.ee_negate);
        inp.ee_wrench = [f[0], f[1], f[2], mu[0], mu[1], mu[2]].map(|x| external(neg, x));
        inp.joint_torque
            .as_mut_slice()
            .copy_from_slice(values.slice(self.joint_torque));
        for (i, v) in self.x_d.iter().enumerate() {
            inp.x_d[i] = values.get(*v);
            inp.dx_d[i] = values.get(self.dx_d[i]);
            inp.ddx_d[i] = values.get(self.ddx_d[i]);
        }
        for (k, p) in self.points.iter().enumerate() {
            let f = values.slice(p.force);
            let neg = values.get(self.vp_negate[k]);
            inp.virtual_forces[k] = [f[0], f[1], f[2]].map(|x| external(neg, x));
            let rows = p.row..p.row + p.rows;
            inp.xv_d.as_mut_slice()[rows.clone()].copy_from_slice(values.slice(p.x_d));
            inp.dxv_d.as_mut_slice()[rows.clone()].copy_from_slice(values.slice(p.dx_d));
            inp.ddxv_d.as_mut_slice()[rows].copy_from_slice(values.slice(p.ddx_d));
        }
        let mut warning = None;
        for k in ticks {
            let tk = self.clock.tick_time(k);
            self.inp.time = tk;
            self.ctrl.step(&self.inp, &mut self.out);
            if !self.out.events.is_empty() {
                self.report_events(tk, log, &mut warning);
            }
        }
        let out = &self.out;
        values
            .slice_mut(self.tau)
            .copy_from_slice(out.tau.as_slice());
        for (i, v) in self.ee_x.iter().enumerate() {
            values.set(*v, out.x[i]);
            values.set(self.ee_dx[i], out.dx[i]);
        }
        for p in &self.points {
            let rows = p.row..p.row + p.rows;
            values
                .slice_mut(p.x)
                .copy_from_slice(&out.x_v.as_slice()[rows.clone()]);
            values
                .slice_mut(p.dx)
                .copy_from_slice(&out.dx_v.as_slice()[rows]);
        }
        values.set(self.rank_class, out.rank_class as i32);
        values.set(self.jc_rank, out.jc_rank as i32);
        values.set(self.near_singular, out.near_singular);
        values.set(self.singularity_measure, out.singularity_measure);
        values.set(self.fault, out.fault as i32);
        values.set(self.saturated, out.saturated);
        values
            .slice_mut(self.disturbance)
            .copy_from_slice(out.disturbance.as_slice());
        values.set(self.subtask_scale, out.subtask_scale);
        values.set(self.status, out.status as i32);
        match warning {
            Some(w) => StepOutcome::Warning(w),
            None => StepOutcome::Ok,
        }
    }

    fn save_state(&self, out: &mut StateWriter) {
        self.clock.save(out);
        out.bool(self.initialized);
        let mut bytes = Vec::new();
        if self.initialized {
            self.ctrl.save_state(&mut bytes);
        }
        out.bytes(&bytes);
    }

    fn load_state(&mut self, values: &Values, input: &mut StateReader<'_>) -> Result<(), String> {
        let mut clock = self.clock;
        clock.load(input)?;
        let initialized = input.bool()?;
        let bytes = input.bytes()?;
        if initialized {
            // the restored parameters may differ from the ones this controller was built with
            let cfg = self.config_from(values)?;
            let mut ctrl = MultiPointController::with_model(&cfg, self.robot.clone())
                .map_err(|e| format!("the saved parameters give an invalid controller: {e}"))?;
            ctrl.load_state(bytes).map_err(|e| e.to_string())?;
            self.inp = Inputs::new(&ctrl);
            self.out = Outputs::new(&ctrl);
            self.ctrl = ctrl;
        } else if !bytes.is_empty() {
            return Err("saved state: controller bytes before initialization".into());
        }
        self.clock = clock;
        self.initialized = initialized;
        Ok(())
    }
}

/// The FMU name of the matrix a controller error names: `end_effector_impedance.X` → `ee.X`,
/// `virtual_points[i] (name).impedance.X` → `vp.name.X`.
fn rename(e: &MultiPointError, prefix: &str) -> String {
    match e {
        MultiPointError::Parameter { parameter, .. } => {
            let part = parameter.rsplit('.').next().unwrap_or(parameter);
            format!("{prefix}.{part}")
        }
        _ => prefix.to_string(),
    }
}
