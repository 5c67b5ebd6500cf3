//! Forward kinematics: poses, velocities and velocity-product accelerations of every body.

use super::model::{Data, Joint, JointKind, Model};
use super::spatial::{Mat3, Pose, Vec3, Vec6, rotation_about_axis};

/// Joint motion X_J(q): a rotation about the axis (revolute) or a translation along it (prismatic).
#[inline]
pub fn joint_motion(kind: JointKind, axis: &Vec3, q: f64) -> Pose {
    match kind {
        JointKind::Revolute => Pose {
            rot: rotation_about_axis(axis, q),
            pos: Vec3::zeros(),
        },
        JointKind::Prismatic => Pose {
            rot: Pose::IDENTITY.rot,
            pos: axis * q,
        },
    }
}

/// originᵢ · X_J(qᵢ): the joint frame in the parent body frame. Axes along ±x, ±y, ±z (the usual
/// case) rotate two columns of the origin's rotation instead of multiplying two rotations.
#[inline]
pub fn joint_placement(joint: &Joint, q: f64) -> Pose {
    let o = &joint.origin;
    let a = &joint.axis;
    match joint.kind {
        JointKind::Revolute => {
            let (s, c) = super::trig::sin_cos(q);
            let (r0, r1, r2) = (
                o.rot.column(0).into_owned(),
                o.rot.column(1).into_owned(),
                o.rot.column(2).into_owned(),
            );
            // R_o Rz(θ) = [c r0 + s r1, c r1 − s r0, r2], and cyclically for x and y
            let rot = match principal_axis(a) {
                Some((Axis::X, sign)) => {
                    Mat3::from_columns(&[r0, r1 * c + r2 * (s * sign), r2 * c - r1 * (s * sign)])
                }
                Some((Axis::Y, sign)) => {
                    Mat3::from_columns(&[r0 * c - r2 * (s * sign), r1, r2 * c + r0 * (s * sign)])
                }
                Some((Axis::Z, sign)) => {
                    Mat3::from_columns(&[r0 * c + r1 * (s * sign), r1 * c - r0 * (s * sign), r2])
                }
                None => o.rot * rotation_about_axis(a, q),
            };
            Pose { rot, pos: o.pos }
        }
        JointKind::Prismatic => Pose {
            rot: o.rot,
            pos: o.pos + o.rot * (a * q),
        },
    }
}

#[derive(Clone, Copy)]
enum Axis {
    X,
    Y,
    Z,
}

/// Some((e_k, ±1)) when the unit axis is ±e_k.
#[inline]
fn principal_axis(a: &Vec3) -> Option<(Axis, f64)> {
    match (a.x == 0.0, a.y == 0.0, a.z == 0.0) {
        (false, true, true) => Some((Axis::X, a.x.signum())),
        (true, false, true) => Some((Axis::Y, a.y.signum())),
        (true, true, false) => Some((Axis::Z, a.z.signum())),
        _ => None,
    }
}

/// oMᵢ = oMλ(i) · originᵢ · X_J(qᵢ) for every body, world joint axes sᵢ = oRᵢ aᵢ, and frame poses.
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &[f64]) {
    assert_eq!(
        q.len(),
        model.nv,
        "q has {} entries, the model {} joints",
        q.len(),
        model.nv
    );
    assert!(
        data.body_pose.len() == model.nv && data.frame_pose.len() == model.frames.len(),
        "Data has {} bodies and {} frames, the model {} and {}: create it with Data::new(&model) after the last add_frame",
        data.body_pose.len(),
        data.frame_pose.len(),
        model.nv,
        model.frames.len()
    );
    for (i, joint) in model.joints.iter().enumerate() {
        let local = joint_placement(joint, q[i]);
        let pose = match joint.parent {
            Some(p) => data.body_pose[p].compose(&local),
            None => local,
        };
        data.axis_world[i] = pose.rot * joint.axis;
        data.body_pose[i] = pose;
    }
    update_frame_poses(model, data);
}

/// oM_f = oM_body · placement for every named frame (after `forward_kinematics`).
pub fn update_frame_poses(model: &Model, data: &mut Data) {
    for (f, frame) in model.frames.iter().enumerate() {
        data.frame_pose[f] = match frame.body {
            // every link of a movable joint is a frame at its body origin
            Some(b) if frame.placement == Pose::IDENTITY => data.body_pose[b],
            Some(b) => data.body_pose[b].compose(&frame.placement),
            None => frame.placement,
        };
    }
}

/// Body velocities (ωᵢ, vᵢ at the body origin) and their velocity-product accelerations at q̈ = 0
/// without gravity, all in world coordinates (after `forward_kinematics`):
/// ωᵢ = ωλ + sᵢ q̇ᵢ, vᵢ = vλ + ωλ × r, αᵢ = αλ + ωλ × sᵢ q̇ᵢ, aᵢ = aλ + αλ × r + ωλ × (ωλ × r)
/// (prismatic: vᵢ += sᵢ q̇ᵢ, aᵢ += 2 ωλ × sᵢ q̇ᵢ, αᵢ = αλ), with r = pᵢ − pλ.
pub fn forward_velocities(model: &Model, data: &mut Data, v: &[f64]) {
    assert_eq!(
        v.len(),
        model.nv,
        "v has {} entries, the model {} joints",
        v.len(),
        model.nv
    );
    for (i, joint) in model.joints.iter().enumerate() {
        let (w_p, v_p, al_p, a_p, p_p) = match joint.parent {
            Some(p) => (
                data.omega[p],
                data.vel[p],
                data.alpha_bias[p],
                data.acc_bias[p],
                data.body_pose[p].pos,
            ),
            None => (
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
            ),
        };
        let r = data.body_pose[i].pos - p_p;
        let sq = data.axis_world[i] * v[i];
        let w_x_r = w_p.cross(&r);
        let mut vel = v_p + w_x_r;
        let mut acc = a_p + al_p.cross(&r) + w_p.cross(&w_x_r);
        match joint.kind {
            JointKind::Revolute => {
                data.omega[i] = w_p + sq;
                data.alpha_bias[i] = al_p + w_p.cross(&sq);
            }
            JointKind::Prismatic => {
                data.omega[i] = w_p;
                data.alpha_bias[i] = al_p;
                vel += sq;
                acc += w_p.cross(&sq) * 2.0;
            }
        }
        data.vel[i] = vel;
        data.acc_bias[i] = acc;
    }
}

/// Twist [ṗ; ω] of the point `point` (world coordinates) fixed on `body` (after `forward_velocities`).
#[inline]
pub fn point_velocity(data: &Data, body: Option<usize>, point: &Vec3) -> Vec6 {
    match body {
        Some(b) => {
            let w = data.omega[b];
            let v = data.vel[b] + w.cross(&(point - data.body_pose[b].pos));
            Vec6::new(v.x, v.y, v.z, w.x, w.y, w.z)
        }
        None => Vec6::zeros(),
    }
}

/// Twist [ṗ; ω] of a named frame's origin, world coordinates (after `forward_velocities`).
pub fn frame_velocity(model: &Model, data: &Data, frame: usize) -> Vec6 {
    point_velocity(data, model.frames[frame].body, &data.frame_pose[frame].pos)
}

/// J̇q̇ of a point fixed on `body`: its classical acceleration at q̈ = 0, [a; α] in world coordinates,
/// a = a_b + α_b × r + ω_b × (ω_b × r), r = point − p_b (after `forward_velocities`).
#[inline]
pub fn point_bias_acceleration(data: &Data, body: Option<usize>, point: &Vec3) -> Vec6 {
    match body {
        Some(b) => {
            let (w, al) = (data.omega[b], data.alpha_bias[b]);
            let r = point - data.body_pose[b].pos;
            let a = data.acc_bias[b] + al.cross(&r) + w.cross(&w.cross(&r));
            Vec6::new(a.x, a.y, a.z, al.x, al.y, al.z)
        }
        None => Vec6::zeros(),
    }
}

/// J̇q̇ of a named frame's origin, [a; α] in world coordinates (after `forward_velocities`).
pub fn frame_bias_acceleration(model: &Model, data: &Data, frame: usize) -> Vec6 {
    point_bias_acceleration(data, model.frames[frame].body, &data.frame_pose[frame].pos)
}
