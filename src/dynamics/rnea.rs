//! Recursive Newton-Euler inverse dynamics in world coordinates, and gravity torques.

use super::kinematics::forward_kinematics;
use super::model::{Data, JointKind, Model};
use super::spatial::{Mat3, Vec3};
use nalgebra::DVector;

/// Centre-of-mass offsets of every body in world axes (after FK): c_w = R c.
pub(crate) fn update_com_offsets(model: &Model, data: &mut Data) {
    for (i, body) in model.inertias.iter().enumerate() {
        data.com_offset[i] = data.body_pose[i].rot * body.com;
    }
}

/// Rotated inertias and centre-of-mass offsets of every body in world axes (after FK):
/// I_w = R I Rᵀ, c_w = R c.
pub(crate) fn update_world_inertias(model: &Model, data: &mut Data) {
    for (i, body) in model.inertias.iter().enumerate() {
        let r = data.body_pose[i].rot;
        data.inertia_world[i] = rotate_inertia(&r, &body.inertia);
        data.com_offset[i] = r * body.com;
    }
}

/// R I Rᵀ of a symmetric I: T = I Rᵀ (rows of Rᵀ scaled when I is diagonal, as for most links),
/// then only the six distinct entries of R T.
#[inline]
fn rotate_inertia(r: &Mat3, inertia: &Mat3) -> Mat3 {
    let i = inertia;
    let t = if i[(0, 1)] == 0.0 && i[(0, 2)] == 0.0 && i[(1, 2)] == 0.0 {
        let rt = r.transpose();
        Mat3::from_rows(&[
            rt.row(0) * i[(0, 0)],
            rt.row(1) * i[(1, 1)],
            rt.row(2) * i[(2, 2)],
        ])
    } else {
        i * r.transpose()
    };
    let e =
        |a: usize, b: usize| r[(a, 0)] * t[(0, b)] + r[(a, 1)] * t[(1, b)] + r[(a, 2)] * t[(2, b)];
    let (xx, xy, xz, yy, yz, zz) = (e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2));
    Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// Where the forward pass of Newton-Euler gets the body velocities and accelerations from.
#[derive(Clone, Copy)]
pub(crate) enum Forward<'a> {
    /// recurse from the base: ωᵢ = ωλ + sᵢq̇ᵢ, αᵢ = αλ + ωλ × sᵢq̇ᵢ + sᵢq̈ᵢ (q̈ = 0 if `a` is None),
    /// aᵢ = aλ + αλ × r + ωλ × (ωλ × r) (prismatic: αᵢ = αλ, aᵢ += 2 ωλ × sᵢq̇ᵢ + sᵢq̈ᵢ), r = pᵢ − pλ
    Recurse { v: &'a [f64], a: Option<&'a [f64]> },
    /// q̈ = 0 and `forward_velocities` already ran: ωᵢ as stored, αᵢ = α_bias, aᵢ = a_bias + a₀
    FromBias,
}

/// Which rotational inertias the Newton-Euler pass uses.
#[derive(Clone, Copy)]
pub(crate) enum InertiaAxes {
    /// `data.inertia_world` (up to date because CRBA needs it too)
    World,
    /// the body-frame inertias, rotated on the fly: R (I Rᵀα + Rᵀω × I Rᵀω)
    Body,
}

/// Newton-Euler passes on the current kinematics (FK and centre-of-mass offsets up to date), with
/// a₀ = −g when `gravity`. Body wrench f = m a_c, n = I α + ω × I ω + c × f. Backward: τᵢ = sᵢ · nᵢ
/// (sᵢ · fᵢ if prismatic), children add f and n + r × f to their parent. Writes into `out`.
pub(crate) fn rnea_pass(
    model: &Model,
    data: &mut Data,
    forward: Forward,
    gravity: bool,
    axes: InertiaAxes,
    out: Output,
) {
    let a0 = if gravity {
        -model.gravity
    } else {
        Vec3::zeros()
    };
    for (i, joint) in model.joints.iter().enumerate() {
        let (w, alpha, acc) = match forward {
            Forward::FromBias => (data.omega[i], data.alpha_bias[i], data.acc_bias[i] + a0),
            Forward::Recurse { v, a } => {
                let (w_p, al_p, a_p, p_p) = match joint.parent {
                    Some(p) => (
                        data.omega[p],
                        data.alpha[p],
                        data.acc[p],
                        data.body_pose[p].pos,
                    ),
                    None => (Vec3::zeros(), Vec3::zeros(), a0, Vec3::zeros()),
                };
                let s = data.axis_world[i];
                let sq = s * v[i];
                let qdd = a.map_or(0.0, |a| a[i]);
                let r = data.body_pose[i].pos - p_p;
                let mut acc = a_p + al_p.cross(&r) + w_p.cross(&w_p.cross(&r));
                let (w, alpha) = match joint.kind {
                    JointKind::Revolute => (w_p + sq, al_p + w_p.cross(&sq) + s * qdd),
                    JointKind::Prismatic => {
                        acc += w_p.cross(&sq) * 2.0 + s * qdd;
                        (w_p, al_p)
                    }
                };
                data.omega[i] = w;
                data.alpha[i] = alpha;
                data.acc[i] = acc;
                (w, alpha, acc)
            }
        };
        let c = data.com_offset[i];
        let body = &model.inertias[i];
        let f = (acc + alpha.cross(&c) + w.cross(&w.cross(&c))) * body.mass;
        let n_com = match axes {
            InertiaAxes::World => {
                let iw = data.inertia_world[i];
                iw * alpha + w.cross(&(iw * w))
            }
            InertiaAxes::Body => {
                let r = data.body_pose[i].rot;
                let (alpha_b, w_b) = (r.tr_mul(&alpha), r.tr_mul(&w));
                r * (body.inertia * alpha_b + w_b.cross(&(body.inertia * w_b)))
            }
        };
        data.moment[i] = n_com + c.cross(&f);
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

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q), into `data.tau` (also updates the poses and `data.omega`).
pub fn rnea<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    v: &[f64],
    a: &[f64],
) -> &'a DVector<f64> {
    assert_eq!(
        v.len(),
        model.nv,
        "v has {} entries, the model {} joints",
        v.len(),
        model.nv
    );
    assert_eq!(
        a.len(),
        model.nv,
        "a has {} entries, the model {} joints",
        a.len(),
        model.nv
    );
    forward_kinematics(model, data, q);
    update_com_offsets(model, data);
    rnea_pass(
        model,
        data,
        Forward::Recurse { v, a: Some(a) },
        true,
        InertiaAxes::Body,
        Output::Tau,
    );
    &data.tau
}

/// Bias forces C(q, q̇) q̇ + g(q) = RNEA(q, q̇, 0), into `data.nle` (also updates the poses and
/// `data.omega`).
pub fn nonlinear_effects<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    v: &[f64],
) -> &'a DVector<f64> {
    assert_eq!(
        v.len(),
        model.nv,
        "v has {} entries, the model {} joints",
        v.len(),
        model.nv
    );
    forward_kinematics(model, data, q);
    update_com_offsets(model, data);
    rnea_pass(
        model,
        data,
        Forward::Recurse { v, a: None },
        true,
        InertiaAxes::Body,
        Output::Nle,
    );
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
