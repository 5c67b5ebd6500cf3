//! Composite-rigid-body algorithm for M(q), forward dynamics, and the fused all-terms pass.

use super::kinematics::{forward_kinematics, forward_velocities};
use super::model::{CompositeInertia, Data, JointKind, Model};
use super::rnea::{
    Forward, InertiaAxes, Output, gravity_from_kinematics, rnea_pass, update_world_inertias,
};
use super::spatial::{Mat3, Vec3};
use crate::linalg::{NotPositiveDefinite, cholesky_into, cholesky_solve_in_place};
use nalgebra::{DMatrix, DVector};

/// Motion subspace of joint i about the world origin: (ω, v₀) = (s, p × s) revolute, (0, s) prismatic.
#[inline]
fn motion_subspace(kind: JointKind, s: &Vec3, p: &Vec3) -> (Vec3, Vec3) {
    match kind {
        JointKind::Revolute => (*s, p.cross(s)),
        JointKind::Prismatic => (Vec3::zeros(), *s),
    }
}

/// Angular part of the motion subspace: s revolute, 0 prismatic.
#[inline]
fn angular_subspace(kind: JointKind, s: &Vec3) -> Vec3 {
    match kind {
        JointKind::Revolute => *s,
        JointKind::Prismatic => Vec3::zeros(),
    }
}

/// M(q) on up-to-date kinematics and world inertias. Composite inertias about the world origin,
/// Īᵢ = Σ (I_w + m(|c|² I − c cᵀ)), hᵢ = Σ m c, mᵢ = Σ m over the subtree; then with
/// Fᵢ = Īᵢ Sᵢ (n = Ī ω + h × v, f = m v − h × ω): Mⱼᵢ = Sⱼ · Fᵢ for j = i and its ancestors.
pub(crate) fn crba_pass(model: &Model, data: &mut Data) {
    for (i, body) in model.inertias.iter().enumerate() {
        let c = data.com_offset[i] + data.body_pose[i].pos;
        let m = body.mass;
        data.composite[i] = CompositeInertia {
            mass: m,
            first_moment: c * m,
            inertia: data.inertia_world[i] + (Mat3::identity() * c.dot(&c) - c * c.transpose()) * m,
        };
    }
    for i in (0..model.nv).rev() {
        if let Some(p) = model.joints[i].parent {
            let ci = data.composite[i];
            let cp = &mut data.composite[p];
            cp.mass += ci.mass;
            cp.first_moment += ci.first_moment;
            cp.inertia += ci.inertia;
        }
    }
    for (i, joint) in model.joints.iter().enumerate() {
        data.subspace_lin[i] =
            motion_subspace(joint.kind, &data.axis_world[i], &data.body_pose[i].pos).1;
    }
    let m_out = &mut data.mass_matrix;
    for i in 0..model.nv {
        let ci = &data.composite[i];
        let kind = model.joints[i].kind;
        let (w, v) = (
            angular_subspace(kind, &data.axis_world[i]),
            data.subspace_lin[i],
        );
        let n = ci.inertia * w + ci.first_moment.cross(&v);
        let f = v * ci.mass - ci.first_moment.cross(&w);
        let mut j = Some(i);
        while let Some(jj) = j {
            let wj = angular_subspace(model.joints[jj].kind, &data.axis_world[jj]);
            let mij = wj.dot(&n) + data.subspace_lin[jj].dot(&f);
            m_out[(jj, i)] = mij;
            m_out[(i, jj)] = mij;
            j = model.joints[jj].parent;
        }
    }
    // Entries between bodies on different branches are zero.
    if model
        .joints
        .iter()
        .enumerate()
        .any(|(i, j)| i > 0 && j.parent != Some(i - 1))
    {
        for i in 0..model.nv {
            for k in 0..i {
                if !model.supports(k, i) {
                    m_out[(k, i)] = 0.0;
                    m_out[(i, k)] = 0.0;
                }
            }
        }
    }
}

/// Joint-space inertia M(q) (symmetric, both triangles), into `data.mass_matrix`.
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    forward_kinematics(model, data, q);
    update_world_inertias(model, data);
    crba_pass(model, data);
    &data.mass_matrix
}

/// One fused pass for a control step: FK (bodies and frames), body velocities and J̇q̇ terms,
/// M(q), C(q, q̇) q̇ + g(q) and g(q); afterwards Jacobians and bias accelerations of any frame are
/// cheap reads of `data`.
pub fn compute_all_terms(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) {
    forward_kinematics(model, data, q);
    forward_velocities(model, data, v);
    update_world_inertias(model, data);
    crba_pass(model, data);
    rnea_pass(
        model,
        data,
        Forward::FromBias,
        true,
        InertiaAxes::World,
        Output::Nle,
    );
    gravity_from_kinematics(model, data);
}

/// Cholesky factor of M(q) from `data.mass_matrix` into `data.mass_chol` (M = L Lᵀ).
pub fn factor_mass_matrix(data: &mut Data) -> Result<(), NotPositiveDefinite> {
    cholesky_into(&data.mass_matrix, &mut data.mass_chol)
}

/// Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)) by CRBA and Cholesky, into `data.ddq`
/// (also fills `data.mass_matrix`, `data.mass_chol`, `data.nle` and `data.omega`).
pub fn forward_dynamics<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
) -> Result<&'a DVector<f64>, NotPositiveDefinite> {
    assert_eq!(
        v.len(),
        model.nv,
        "v has {} entries, the model {} joints",
        v.len(),
        model.nv
    );
    assert_eq!(
        tau.len(),
        model.nv,
        "tau has {} entries, the model {} joints",
        tau.len(),
        model.nv
    );
    forward_kinematics(model, data, q);
    update_world_inertias(model, data);
    crba_pass(model, data);
    rnea_pass(
        model,
        data,
        Forward::Recurse { v, a: None },
        true,
        InertiaAxes::World,
        Output::Nle,
    );
    factor_mass_matrix(data)?;
    for ((ddq, t), nle) in data.ddq.iter_mut().zip(tau).zip(data.nle.iter()) {
        *ddq = t - nle;
    }
    cholesky_solve_in_place(&data.mass_chol, data.ddq.as_mut_slice());
    Ok(&data.ddq)
}
