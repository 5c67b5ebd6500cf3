//! The envelope of physically meaningful inputs of an arm, from its URDF (issue 21): a finite
//! input beyond it (a desired position far outside the workspace, a speed no joint set can
//! reach, a wrench that would break the arm) is a bad input for the fault policy, not a
//! command to saturate on.
//!
//! - reach R: the sum of the joint-origin offsets along the tree, the largest frame offset and
//!   the largest prismatic travel, an upper bound on the distance of any point of the arm from
//!   its base;
//! - positions: |p − base| ≤ [`WORKSPACE_FACTOR`] · R (plus what the caller adds, e.g. a grasp
//!   stick); angle coordinates: |x| ≤ [`MAX_ANGLE`];
//! - speeds: |v| ≤ f · Σ vmax_i · R, |ω| ≤ f · Σ vmax_i (f the velocity factor of the joint-state
//!   check; a joint without a velocity limit counts as [`UNLIMITED_JOINT_SPEED`]);
//! - accelerations: the speed bound reached within one control period, |a| ≤ |v|max / h;
//! - wrenches: [`MAX_FORCE`], [`MAX_MOMENT`].

use crate::dynamics::{JointKind, Model};

/// Desired positions up to this multiple of the reach from the base count as meaningful.
pub const WORKSPACE_FACTOR: f64 = 2.0;
/// Largest meaningful angle coordinate (about 160 turns), rad.
pub const MAX_ANGLE: f64 = 1e3;
/// Velocity limit assumed for a joint whose URDF gives none, rad/s or m/s.
pub const UNLIMITED_JOINT_SPEED: f64 = 10.0;
/// Largest meaningful force input, N (the multi-arm default `fault.max_force`).
pub const MAX_FORCE: f64 = 1e5;
/// Largest meaningful moment input, N.m (the multi-arm default `fault.max_moment`).
pub const MAX_MOMENT: f64 = 1e4;

/// Upper bound on the distance of any point of the arm from its base, m.
pub fn reach(model: &Model) -> f64 {
    let joints: f64 = model
        .joints
        .iter()
        .map(|j| {
            let travel = match j.kind {
                JointKind::Prismatic => {
                    finite_or_zero(j.limits.lower.abs().max(j.limits.upper.abs()))
                }
                _ => 0.0,
            };
            j.origin.pos.norm() + travel
        })
        .sum();
    let frames = model
        .frames
        .iter()
        .map(|f| f.placement.pos.norm())
        .fold(0.0, f64::max);
    joints + frames
}

fn finite_or_zero(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}

/// Joint speed used for the bounds: the URDF limit, or [`UNLIMITED_JOINT_SPEED`] without one.
pub fn joint_speed(vmax: f64) -> f64 {
    if vmax.is_finite() && vmax > 0.0 {
        vmax
    } else {
        UNLIMITED_JOINT_SPEED
    }
}

/// The bounds of one arm (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Envelope {
    /// largest meaningful distance from the base, m
    pub position: f64,
    /// largest meaningful linear speed, m/s
    pub speed: f64,
    /// largest meaningful angular speed, rad/s
    pub angular_speed: f64,
    /// largest meaningful linear acceleration, m/s²
    pub acceleration: f64,
    /// largest meaningful angular acceleration, rad/s²
    pub angular_acceleration: f64,
}

impl Envelope {
    /// The envelope of `model` with `extra` m added to its reach (a tool or grasp offset),
    /// velocity factor `factor` and control period `period` (s).
    pub fn new(model: &Model, extra: f64, factor: f64, period: f64) -> Envelope {
        let r = reach(model) + extra.abs();
        let rates: f64 = model
            .joints
            .iter()
            .map(|j| joint_speed(j.limits.velocity))
            .sum();
        let angular_speed = factor * rates;
        let speed = angular_speed * r.max(1e-3);
        let per_period = |x: f64| {
            if period > 0.0 {
                x / period
            } else {
                f64::INFINITY
            }
        };
        Envelope {
            position: WORKSPACE_FACTOR * r,
            speed,
            angular_speed,
            acceleration: per_period(speed),
            angular_acceleration: per_period(angular_speed),
        }
    }
}

/// Euclidean norm of a short vector without overflow (|x| up to f64::MAX gives a finite norm
/// or +inf, never NaN from inf − inf).
pub fn norm(x: &[f64]) -> f64 {
    let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return scale;
    }
    scale
        * x.iter()
            .map(|v| (v / scale) * (v / scale))
            .sum::<f64>()
            .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norm_does_not_overflow() {
        assert_eq!(norm(&[3.0, 4.0]), 5.0);
        assert_eq!(norm(&[1e308, 1e308]), 1e308 * 2f64.sqrt());
        assert_eq!(norm(&[0.0; 3]), 0.0);
        assert!(norm(&[f64::NAN, 1.0]).is_nan());
    }
}
