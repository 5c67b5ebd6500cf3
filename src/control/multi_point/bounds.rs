//! Physical bounds of the finite inputs (issue 21): a wrench, a measured acceleration or a
//! desired coordinate, rate or acceleration beyond the arm's envelope (`control::envelope`) is
//! the fault `InputBeyondBound`, so the safe torque takes over instead of a law saturated on an
//! absurd command.

use super::config::{
    AccelerationSource, ControlMode, EndEffectorTrajectory, MultiPointConfig, VirtualTrajectory,
};
use super::controller::{FaultCode, FaultInfo, Inputs, Task};
use crate::control::envelope::{self, Envelope, MAX_ANGLE, MAX_FORCE, MAX_MOMENT};
use crate::dynamics::Model;

/// Per-element bounds of the inputs, formed once from the model, the task and the period.
#[derive(Clone, Debug)]
pub(crate) struct InputBounds {
    /// |q̈_i| bound, rad/s² (m)
    ddq: Vec<f64>,
    /// |X_d|, |Ẋ_d|, |Ẍ_d| bounds per task row (l each)
    x: Vec<f64>,
    dx: Vec<f64>,
    ddx: Vec<f64>,
    /// |X_v^d|, |Ẋ_v^d|, |Ẍ_v^d| bounds of every virtual row (lengths)
    xv: [f64; 3],
    /// |τ_J,i| bound of the `joint_torque` source, 10 × the torque limit, N.m (m); None: the
    /// force inputs are read instead
    pub joint_torque: Option<Vec<f64>>,
}

impl InputBounds {
    pub(crate) fn new(
        model: &Model,
        task: &Task,
        l: usize,
        config: &MultiPointConfig,
    ) -> InputBounds {
        let (factor, h) = (config.limits.joint_velocity_factor, config.control_period);
        let extra = match task {
            Task::Polar { centre } => envelope::norm(centre),
            _ => 0.0,
        };
        let e = Envelope::new(model, extra, factor, h);
        let length = [e.position, e.speed, e.acceleration];
        let angle = [MAX_ANGLE, e.angular_speed, e.angular_acceleration];
        let rows: Vec<[f64; 3]> = match task {
            Task::Cartesian { .. } => vec![length; l],
            Task::Polar { .. } => vec![angle, length],
            Task::Pose => vec![length, length, length, angle, angle, angle],
        };
        let ddq = model
            .joints
            .iter()
            .map(|j| factor * envelope::joint_speed(j.limits.velocity) / h)
            .collect();
        InputBounds {
            ddq,
            x: rows.iter().map(|r| r[0]).collect(),
            dx: rows.iter().map(|r| r[1]).collect(),
            ddx: rows.iter().map(|r| r[2]).collect(),
            xv: length,
            joint_torque: None,
        }
    }

    /// The first input the configuration reads that is beyond its bound (inputs finite).
    pub(crate) fn first_beyond(&self, inp: &Inputs, c: &MultiPointConfig) -> Option<FaultInfo> {
        let beyond = |input: &'static str, index: usize| {
            Some(FaultInfo {
                code: FaultCode::InputBeyondBound,
                input,
                index,
            })
        };
        let per_element = |input: &'static str, v: &[f64], bound: &[f64]| {
            v.iter()
                .zip(bound)
                .position(|(x, b)| !(x.abs() <= *b))
                .and_then(|i| beyond(input, i))
        };
        let uniform = |input: &'static str, v: &[f64], bound: f64| {
            v.iter()
                .position(|x| !(x.abs() <= bound))
                .and_then(|i| beyond(input, i))
        };
        let w = &inp.ee_wrench;
        if let Some(bound) = &self.joint_torque {
            let r = per_element("joint_torque", inp.joint_torque.as_slice(), bound);
            if r.is_some() {
                return r;
            }
        } else if !(envelope::norm(&w[..3]) <= MAX_FORCE) {
            return beyond("ee_wrench", 0);
        } else if !(envelope::norm(&w[3..]) <= MAX_MOMENT) {
            return beyond("ee_wrench", 3);
        }
        if c.mode == ControlMode::MultiPoint {
            if let Some(i) = inp
                .virtual_forces
                .iter()
                .position(|f| !(envelope::norm(f) <= MAX_FORCE))
            {
                return beyond("virtual_forces", 3 * i);
            }
            if c.acceleration_source == AccelerationSource::Input {
                let r = per_element("ddq", inp.ddq.as_slice(), &self.ddq);
                if r.is_some() {
                    return r;
                }
            }
            if c.trajectory.virtual_points == VirtualTrajectory::Input {
                let r = uniform("xv_d", inp.xv_d.as_slice(), self.xv[0])
                    .or_else(|| uniform("dxv_d", inp.dxv_d.as_slice(), self.xv[1]))
                    .or_else(|| uniform("ddxv_d", inp.ddxv_d.as_slice(), self.xv[2]));
                if r.is_some() {
                    return r;
                }
            }
        }
        if c.trajectory.end_effector == EndEffectorTrajectory::Input {
            return per_element("x_d", inp.x_d.as_slice(), &self.x)
                .or_else(|| per_element("dx_d", inp.dx_d.as_slice(), &self.dx))
                .or_else(|| per_element("ddx_d", inp.ddx_d.as_slice(), &self.ddx));
        }
        None
    }
}
