//! Geometric Jacobians in the base frame, linear part first: [ṗ; ω] = J(q) q̇.

use super::model::{Data, JointKind, Model};
use super::spatial::Vec3;
use nalgebra::DMatrix;

/// J (6 x nv) of the point `point` (world coordinates) fixed on `body` (after `forward_kinematics`):
/// column j is [sⱼ × (point − pⱼ); sⱼ] for a revolute ancestor, [sⱼ; 0] for a prismatic one, 0 otherwise.
pub fn point_jacobian(
    model: &Model,
    data: &Data,
    body: Option<usize>,
    point: &Vec3,
    out: &mut DMatrix<f64>,
) {
    assert_eq!(out.shape(), (6, model.nv), "Jacobian buffer must be 6 x nv");
    out.fill(0.0);
    let mut next = body;
    while let Some(j) = next {
        let s = data.axis_world[j];
        let mut col = out.column_mut(j);
        match model.joints[j].kind {
            JointKind::Revolute => {
                let lin = s.cross(&(point - data.body_pose[j].pos));
                col[0] = lin.x;
                col[1] = lin.y;
                col[2] = lin.z;
                col[3] = s.x;
                col[4] = s.y;
                col[5] = s.z;
            }
            JointKind::Prismatic => {
                col[0] = s.x;
                col[1] = s.y;
                col[2] = s.z;
            }
        }
        next = model.joints[j].parent;
    }
}

/// J (6 x nv) of a named frame's origin, world-aligned axes (Pinocchio's LOCAL_WORLD_ALIGNED).
pub fn frame_jacobian(model: &Model, data: &Data, frame: usize, out: &mut DMatrix<f64>) {
    point_jacobian(
        model,
        data,
        model.frames[frame].body,
        &data.frame_pose[frame].pos,
        out,
    );
}
