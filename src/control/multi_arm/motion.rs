//! The motion of a frame up to second order: pose, twist and acceleration, as used for the
//! desired, reference and measured trajectories of the object and of each end effector.

use super::orientation::Quaternion;
use crate::dynamics::spatial::{Mat3, Pose, Vec3};

/// Pose, twist and acceleration of a frame, all in one frame's coordinates (the world unless a
/// name says otherwise).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Motion {
    /// origin position p, m (3)
    pub pos: Vec3,
    /// orientation Q (unit quaternion)
    pub quat: Quaternion,
    /// linear velocity ṗ, m/s (3)
    pub lin_vel: Vec3,
    /// angular velocity ω, rad/s (3)
    pub ang_vel: Vec3,
    /// linear acceleration p̈, m/s² (3)
    pub lin_acc: Vec3,
    /// angular acceleration ω̇, rad/s² (3)
    pub ang_acc: Vec3,
}

impl Motion {
    /// A frame at rest at `pos`, `quat`.
    pub fn at_rest(pos: Vec3, quat: Quaternion) -> Self {
        Self {
            pos,
            quat,
            ..Default::default()
        }
    }

    /// The same motion in the coordinates of a frame whose pose in the current coordinates is
    /// `frame` (fixed): p' = Rᵀ(p − t), Q' = Q_frame⁻¹ * Q, vectors rotated by Rᵀ.
    pub fn expressed_in(&self, frame: &Pose, frame_quat: &Quaternion) -> Motion {
        let rt: Mat3 = frame.rot.transpose();
        Motion {
            pos: rt * (self.pos - frame.pos),
            quat: frame_quat.relative_to_self(&self.quat),
            lin_vel: rt * self.lin_vel,
            ang_vel: rt * self.ang_vel,
            lin_acc: rt * self.lin_acc,
            ang_acc: rt * self.ang_acc,
        }
    }

    /// The inverse of `expressed_in`: from the coordinates of `frame` back to the current ones.
    pub fn expressed_from(&self, frame: &Pose, frame_quat: &Quaternion) -> Motion {
        let r = frame.rot;
        Motion {
            pos: r * self.pos + frame.pos,
            quat: frame_quat.mul(&self.quat),
            lin_vel: r * self.lin_vel,
            ang_vel: r * self.ang_vel,
            lin_acc: r * self.lin_acc,
            ang_acc: r * self.ang_acc,
        }
    }

    pub fn is_finite(&self) -> bool {
        let f = |v: &Vec3| v.iter().all(|x| x.is_finite());
        f(&self.pos)
            && self.quat.is_finite()
            && f(&self.lin_vel)
            && f(&self.ang_vel)
            && f(&self.lin_acc)
            && f(&self.ang_acc)
    }
}
