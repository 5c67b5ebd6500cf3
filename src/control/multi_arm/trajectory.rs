//! Built-in desired object trajectory: quintic rest-to-rest segments in position and orientation,
//! chained into a piecewise sequence (e.g. carry, push, hold, retreat).
//!
//! Orientation follows the angle-axis of the relative rotation Q₀⁻¹ * Q₁ = {cos ϑ/2, sin ϑ/2 u}
//! scaled by the quintic: Q(t) = Q₀ * exp(s(t) ϑ u), so ω = ṡ ϑ R₀ u and ω̇ = s̈ ϑ R₀ u are
//! consistent with Q(t) exactly. Each goal quaternion is formed as Q₀ * exp(ϑ u), so the sign
//! chain is continuous across segments and a sequence through 180° never flips.

use super::motion::Motion;
use super::orientation::Quaternion;
use crate::dynamics::spatial::Vec3;

/// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1] and its first two derivatives in τ.
#[inline]
pub fn quintic(tau: f64) -> (f64, f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    let t2 = t * t;
    let t3 = t2 * t;
    (
        t3 * (10.0 - 15.0 * t + 6.0 * t2),
        30.0 * t2 * (1.0 - 2.0 * t + t2),
        60.0 * t * (1.0 - 3.0 * t + 2.0 * t2),
    )
}

/// A quintic point-to-point segment from a start pose to a goal pose over `duration` seconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuinticSegment {
    /// start position, world, m (3)
    pub start_pos: Vec3,
    /// start orientation
    pub start_quat: Quaternion,
    /// goal position, world, m (3)
    pub goal_pos: Vec3,
    /// duration T, s (> 0)
    pub duration: f64,
    /// rotation axis u of Q₀⁻¹ * Q₁, start frame (3)
    axis_start: Vec3,
    /// rotation axis in the world frame, R₀ u (3)
    axis_world: Vec3,
    /// rotation angle ϑ ∈ [0, π], rad
    angle: f64,
}

impl QuinticSegment {
    /// The shortest rotation from `start_quat` to `goal_quat` (the goal's sign is irrelevant).
    pub fn new(
        start_pos: Vec3,
        start_quat: Quaternion,
        goal_pos: Vec3,
        goal_quat: Quaternion,
        duration: f64,
    ) -> Self {
        let rel = start_quat
            .relative_to_self(&goal_quat)
            .with_positive_scalar();
        let phi = rel.to_rotation_vector();
        let angle = phi.norm();
        let axis_start = if angle > 0.0 { phi / angle } else { Vec3::x() };
        let axis_world = start_quat.to_rotation_matrix() * axis_start;
        Self {
            start_pos,
            start_quat,
            goal_pos,
            duration,
            axis_start,
            axis_world,
            angle,
        }
    }

    /// Goal orientation Q₀ * exp(ϑ u), sign-continuous with the start.
    pub fn goal_quat(&self) -> Quaternion {
        self.start_quat
            .mul(&Quaternion::from_axis_angle(&self.axis_start, self.angle))
    }

    /// Rotation angle ϑ of the segment, rad.
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// Desired motion at time `t` since the segment start (clamped to [0, T]).
    pub fn evaluate(&self, t: f64) -> Motion {
        let (s, ds, dds) = if self.duration > 0.0 {
            let (s, ds, dds) = quintic(t / self.duration);
            if t <= 0.0 || t >= self.duration {
                (if t <= 0.0 { 0.0 } else { 1.0 }, 0.0, 0.0)
            } else {
                (s, ds / self.duration, dds / (self.duration * self.duration))
            }
        } else {
            (1.0, 0.0, 0.0)
        };
        let dp = self.goal_pos - self.start_pos;
        Motion {
            pos: self.start_pos + dp * s,
            quat: self.start_quat.mul(&Quaternion::from_axis_angle(
                &self.axis_start,
                s * self.angle,
            )),
            lin_vel: dp * ds,
            ang_vel: self.axis_world * (ds * self.angle),
            lin_acc: dp * dds,
            ang_acc: self.axis_world * (dds * self.angle),
        }
    }
}

/// One goal of a piecewise trajectory: reached from the previous goal in `duration` seconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoint {
    /// goal position, world, m (3)
    pub pos: Vec3,
    /// goal orientation
    pub quat: Quaternion,
    /// time to reach it from the previous waypoint, s (> 0)
    pub duration: f64,
}

/// A sequence of quintic segments through waypoints, starting at `start_time`; before it the
/// start pose is held, after the last segment the last goal. With `relative` waypoints, goal i is
/// (p₀ + Δpᵢ, Qᵢ * Q₀): an offset in the world frame and a rotation in the world frame applied to
/// the start pose.
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseTrajectory {
    pub start_time: f64,
    /// waypoints as given (absolute, or offsets from the start when `relative`)
    waypoints: Vec<Waypoint>,
    relative: bool,
    segments: Vec<QuinticSegment>,
    /// start time of each segment relative to `start_time`, s
    offsets: Vec<f64>,
    start_pos: Vec3,
    start_quat: Quaternion,
}

impl PiecewiseTrajectory {
    /// Segments from (start_pos, start_quat) through the waypoints.
    pub fn new(
        start_time: f64,
        start_pos: Vec3,
        start_quat: Quaternion,
        waypoints: &[Waypoint],
        relative: bool,
    ) -> Self {
        let n = waypoints.len();
        let mut t = Self {
            start_time,
            waypoints: waypoints.to_vec(),
            relative,
            segments: vec![
                QuinticSegment::new(start_pos, start_quat, start_pos, start_quat, 1.0);
                n
            ],
            offsets: vec![0.0; n],
            start_pos,
            start_quat,
        };
        t.restart_from(start_pos, start_quat);
        t
    }

    /// Rebuilds the segments from a new start pose (used when the start is the measured object
    /// pose). Allocates nothing: the segment count is unchanged.
    pub fn restart_from(&mut self, start_pos: Vec3, start_quat: Quaternion) {
        let (mut p, mut q, mut t) = (start_pos, start_quat, 0.0);
        for (i, w) in self.waypoints.iter().enumerate() {
            let (goal_pos, goal_quat) = if self.relative {
                (start_pos + w.pos, w.quat.mul(&start_quat))
            } else {
                (w.pos, w.quat)
            };
            let seg = QuinticSegment::new(p, q, goal_pos, goal_quat, w.duration);
            self.offsets[i] = t;
            t += w.duration;
            p = goal_pos;
            q = seg.goal_quat();
            self.segments[i] = seg;
        }
        self.start_pos = start_pos;
        self.start_quat = start_quat;
    }

    pub fn segments(&self) -> &[QuinticSegment] {
        &self.segments
    }

    pub fn start_pose(&self) -> (Vec3, Quaternion) {
        (self.start_pos, self.start_quat)
    }

    /// Total duration of the segments, s.
    pub fn duration(&self) -> f64 {
        self.segments
            .last()
            .map_or(0.0, |s| self.offsets[self.offsets.len() - 1] + s.duration)
    }

    /// Desired motion at absolute time `time`.
    pub fn evaluate(&self, time: f64) -> Motion {
        let t = time - self.start_time;
        if self.segments.is_empty() || t <= 0.0 {
            return match self.segments.first() {
                Some(s) => s.evaluate(0.0),
                None => Motion::at_rest(self.start_pos, self.start_quat),
            };
        }
        let mut i = self.segments.len() - 1;
        while i > 0 && t < self.offsets[i] {
            i -= 1;
        }
        self.segments[i].evaluate(t - self.offsets[i])
    }
}
