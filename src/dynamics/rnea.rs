//! Recursive Newton-Euler inverse dynamics in world coordinates, and gravity torques.

use super::kinematics::{forward_kinematics, forward_velocities};
use super::model::{Data, JointKind, Model};
use super::spatial::Vec3;
use nalgebra::DVector;

/// Rotated inertias and centre-of-mass offsets of every body in world axes (after FK):
/// I_w = R I Rᵀ, c_w = R c.
pub(crate) fn update_world_inertias(model: &Model, data: &mut Data) {
    for (i, body) in model.inertias.iter().enumerate() {
        let r = data.body_pose[i].rot;
        data.inertia_world[i] = r * body.inertia * r.transpose();
        data.com_offset[i] = r * body.com;
    }
}

/// Newton-Euler passes on the current kinematics (FK, velocities and world inertias up to date).
/// Forward: αᵢ = αλ + ωλ × sᵢq̇ᵢ + sᵢq̈ᵢ, aᵢ = aλ + αλ × r + ωλ × (ωλ × r), with a₀ = −g when
/// `gravity`; body wrench f = m a_c, n = I α + ω × I ω + c × f. Backward: τᵢ = sᵢ · nᵢ (sᵢ · fᵢ if
/// prismatic), children add f and n + r × f to their parent. Writes into `out`.
pub(crate) fn rnea_pass(model: &Model, data: &mut Data, v: &[f64], a: Option<&[f64]>, gravity: bool, out: Output) {
    let a0 = if gravity { -model.gravity } else { Vec3::zeros() };
    for (i, joint) in model.joints.iter().enumerate() {
        let (w_p, al_p, a_p, p_p) = match joint.parent {
            Some(p) => (data.omega[p], data.alpha[p], data.acc[p], data.body_pose[p].pos),
            None => (Vec3::zeros(), Vec3::zeros(), a0, Vec3::zeros()),
        };
        let s = data.axis_world[i];
        let qdd = a.map_or(0.0, |a| a[i]);
        let r = data.body_pose[i].pos - p_p;
        let mut acc = a_p + al_p.cross(&r) + w_p.cross(&w_p.cross(&r));
        let alpha = match joint.kind {
            JointKind::Revolute => al_p + w_p.cross(&(s * v[i])) + s * qdd,
            JointKind::Prismatic => {
                acc += w_p.cross(&(s * v[i])) * 2.0 + s * qdd;
                al_p
            }
        };
        data.alpha[i] = alpha;
        data.acc[i] = acc;
        let w = data.omega[i];
        let c = data.com_offset[i];
        let mass = model.inertias[i].mass;
        let f = (acc + alpha.cross(&c) + w.cross(&w.cross(&c))) * mass;
        let iw = data.inertia_world[i];
        data.moment[i] = iw * alpha + w.cross(&(iw * w)) + c.cross(&f);
        data.force[i] = f;
    }
    let tau = match out {
        Output::Tau => &mut data.tau,
        Output::Nle => &mut data.nle,
    };
    for i in (0..model.nv).rev() {
        let s = data.axis_world[i];
        let (f, n) = (data.force[i], data.moment[i]);
        tau[i] = match model.joints[i].kind {
            JointKind::Revolute => s.dot(&n),
            JointKind::Prismatic => s.dot(&f),
        };
        if let Some(p) = model.joints[i].parent {
            let r = data.body_pose[i].pos - data.body_pose[p].pos;
            data.force[p] += f;
            data.moment[p] += n + r.cross(&f);
        }
    }
}

/// Which `Data` vector a Newton-Euler pass writes.
#[derive(Clone, Copy)]
pub(crate) enum Output {
    Tau,
    Nle,
}

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q), into `data.tau`.
pub fn rnea<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64], a: &[f64]) -> &'a DVector<f64> {
    assert_eq!(a.len(), model.nv, "a has {} entries, the model {} joints", a.len(), model.nv);
    forward_kinematics(model, data, q);
    forward_velocities(model, data, v);
    update_world_inertias(model, data);
    rnea_pass(model, data, v, Some(a), true, Output::Tau);
    &data.tau
}

/// Bias forces C(q, q̇) q̇ + g(q) = RNEA(q, q̇, 0), into `data.nle`.
pub fn nonlinear_effects<'a>(model: &Model, data: &'a mut Data, q: &[f64], v: &[f64]) -> &'a DVector<f64> {
    forward_kinematics(model, data, q);
    forward_velocities(model, data, v);
    update_world_inertias(model, data);
    rnea_pass(model, data, v, None, true, Output::Nle);
    &data.nle
}

/// Gravity torques g(q) = RNEA(q, 0, 0), into `data.gravity_torque`, from subtree masses and
/// centres of mass: gᵢ = −sᵢ · ((hᵢ − mᵢ pᵢ) × g) with hᵢ = Σ m c over the subtree of i.
pub fn gravity<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DVector<f64> {
    forward_kinematics(model, data, q);
    gravity_from_kinematics(model, data);
    &data.gravity_torque
}

/// Gravity torques on up-to-date forward kinematics (uses `data.force` as subtree first moments).
pub(crate) fn gravity_from_kinematics(model: &Model, data: &mut Data) {
    let g = model.gravity;
    for (i, body) in model.inertias.iter().enumerate() {
        let p = &data.body_pose[i];
        data.force[i] = (p.rot * body.com + p.pos) * body.mass;
        data.moment[i] = Vec3::new(body.mass, 0.0, 0.0);
    }
    for i in (0..model.nv).rev() {
        let (h, m) = (data.force[i], data.moment[i].x);
        let s = data.axis_world[i];
        data.gravity_torque[i] = match model.joints[i].kind {
            JointKind::Revolute => -s.dot(&(h - data.body_pose[i].pos * m).cross(&g)),
            JointKind::Prismatic => -s.dot(&(g * m)),
        };
        if let Some(p) = model.joints[i].parent {
            data.force[p] += h;
            data.moment[p].x += m;
        }
    }
}
