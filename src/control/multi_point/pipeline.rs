//! The whole multi-point step (model acceleration source) on stack arrays of exact size for the
//! configurations of the fixed-size law: the fixed-size dynamics pass, the end-effector and
//! virtual-point kinematics, the task map, the trajectories and [`SmallLaw::solve`], with no
//! copy into `Data` or dynamic-size buffers between the stages. Same equations and operation
//! order as `control_law` + `virtual_point_terms` (the point kinematics read the body pose and
//! the point's body-frame position once); the diagnostics (`Terms`, `Outputs`) are written once
//! at the end.

// dense kernels on small matrices read best as index loops
#![allow(clippy::needless_range_loop)]

use super::config::{EndEffectorTrajectory, MultiPointConfig, VirtualTrajectory};
use super::controller::{
    FaultCode, FaultInfo, Inputs, Outputs, PointRef, RunState, Task, Terms, VirtualPoint,
};
use super::small::{LawIn, SV_CAP, SmallLaw};
use super::task::{paper_circle, polar_map, rotation_exp, rotation_log, unwrap_near};
use crate::dynamics::fixed::FixedArm;
use crate::dynamics::{Mat3, Model, Vec3};

/// The configuration the pipeline reads (borrowed from the controller).
pub(crate) struct Setup<'a> {
    pub model: &'a Model,
    pub config: &'a MultiPointConfig,
    pub ee: &'a PointRef,
    pub task: &'a Task,
    pub points: &'a [VirtualPoint],
    pub active_rows: &'a [bool],
    /// every joint revolute and the parent of body i is i − 1
    pub revolute_chain: bool,
}

/// Kinematics of one point on the stack: world position, twist [ṗ; ω], J̇q̇ = [a; α], Jacobian
/// (6 x m, [linear; angular]) and the world rotation of its frame (only when asked for).
struct PointState<const M: usize> {
    pos: Vec3,
    twist: [f64; 6],
    bias: [f64; 6],
    jac: [[f64; M]; 6],
}

/// p = oPᵦ + oRᵦ p_b (p_b the point in body coordinates), J, twist and J̇q̇ of `arm`; zero motion for
/// a point on the base. On a revolute chain column j ≤ b of J is [sⱼ × (p − pⱼ); sⱼ] (the columns
/// of `FixedArm::point_jacobian`, in a loop of compile-time length), 0 beyond.
#[inline(always)]
fn point_state<const M: usize>(
    arm: &FixedArm<M>,
    model: &Model,
    pt: &PointRef,
    revolute_chain: bool,
) -> PointState<M> {
    let mut jac = [[0.0; M]; 6];
    let Some(body) = pt.body else {
        let fp = model.frames[pt.frame].placement;
        return PointState {
            pos: fp.pos + fp.rot * pt.offset,
            twist: [0.0; 6],
            bias: [0.0; 6],
            jac,
        };
    };
    let pos = arm.pos[body] + arm.rot[body] * pt.body_offset;
    if revolute_chain {
        for j in 0..M {
            if j <= body {
                let s = arm.axis[j];
                let lin = s.cross(&(pos - arm.pos[j]));
                (jac[0][j], jac[1][j], jac[2][j]) = (lin.x, lin.y, lin.z);
                (jac[3][j], jac[4][j], jac[5][j]) = (s.x, s.y, s.z);
            }
        }
    } else {
        arm.point_jacobian(body, &pos, &mut jac);
    }
    let v = arm.point_velocity(body, &pos);
    let a = arm.point_bias_acceleration(body, &pos);
    PointState {
        pos,
        twist: [v[0], v[1], v[2], v[3], v[4], v[5]],
        bias: [a[0], a[1], a[2], a[3], a[4], a[5]],
        jac,
    }
}

/// World rotation of the frame of `pt` (body rotation ∘ placement, or the base placement).
fn frame_rotation<const M: usize>(arm: &FixedArm<M>, model: &Model, pt: &PointRef) -> Mat3 {
    let pl = model.frames[pt.frame].placement;
    match pt.body {
        Some(b) => arm.body_pose(b).compose(&pl).rot,
        None => pl.rot,
    }
}

/// Eqs. 4-16 and 18 (model source) for one step with compile-time sizes: fills `out` (x, dX, X_v,
/// dX_v) and every field of `t` but `tau_unclamped` and `jc_singular_values`, returns min eig(Ā)
/// and the row-normalised J_c = [J_v(active rows); J] with its row count and active-row count.
#[allow(clippy::too_many_arguments)]
pub(crate) fn step<const M: usize, const L: usize, const R: usize>(
    arm: &mut FixedArm<M>,
    law: &SmallLaw<M, L, R>,
    c: &Setup,
    inp: &Inputs,
    out: &mut Outputs,
    t: &mut Terms,
    st: &mut RunState,
    jc: &mut [[f64; SV_CAP]; SV_CAP],
) -> Result<(f64, usize, usize), FaultInfo> {
    let q = &inp.q.as_slice()[..M];
    let dq = &inp.dq.as_slice()[..M];
    // g(q) only on the fault path (`MultiPointController::fault_step` computes it)
    arm.compute_without_gravity(q, dq);
    if arm.factor().is_err() {
        return Err(FaultInfo {
            code: FaultCode::NumericalFailure,
            input: "mass matrix",
            index: 0,
        });
    }
    let num = &c.config.numerics;
    let mut x = LawIn::<M, L, R>::zeroed(
        1.0 / num.max_inertia_ratio,
        num.min_null_inertia_ratio,
        c.config.null_space_damping,
    );
    for i in 0..M {
        for j in 0..=i {
            let mij = arm.mass[i][j];
            x.mass[i][j] = mij;
            x.mass[j][i] = mij;
            x.chol[i][j] = arm.chol[i][j];
        }
        x.chol_inv_diag[i] = arm.chol_inv_diag[i];
        x.dq[i] = dq[i];
    }

    // ---- end-effector task coordinates, J, J̇q̇, F_e and the wrench outside the task (eq. 13)
    let ee = point_state(arm, c.model, c.ee, c.revolute_chain);
    let (p, v6, a6, j6) = (&ee.pos, &ee.twist, &ee.bias, &ee.jac);
    let w = &inp.ee_wrench;
    // J_eᵀ F_e + Σ J_ptᵀ F_pt, the measured external joint torque (the observer's)
    let mut ext = [0.0; M];
    for j in 0..M {
        for k in 0..6 {
            ext[j] += j6[k][j] * w[k];
        }
    }
    let mut xo = [0.0; L];
    let mut unselected = [0.0, 0.0, 0.0, w[3], w[4], w[5]];
    let mut rot_ee = None;
    match c.task {
        Task::Cartesian { dirs } => {
            let mut f_sel = Vec3::zeros();
            let f = Vec3::new(w[0], w[1], w[2]);
            for (r, d) in dirs.iter().enumerate().take(L) {
                xo[r] = d.dot(p);
                x.x_dot[r] = d[0] * v6[0] + d[1] * v6[1] + d[2] * v6[2];
                x.jdot_qdot[r] = d[0] * a6[0] + d[1] * a6[1] + d[2] * a6[2];
                for j in 0..M {
                    x.jac[r][j] = d[0] * j6[0][j] + d[1] * j6[1][j] + d[2] * j6[2][j];
                }
                x.f_task[r] = d.dot(&f);
                f_sel += d * x.f_task[r];
            }
            unselected[0] = w[0] - f_sel[0];
            unselected[1] = w[1] - f_sel[1];
            unselected[2] = w[2] - f_sel[2];
        }
        Task::Polar { centre } => {
            let pm = polar_map(*centre, [p[0], p[1]], [v6[0], v6[1]], num.min_polar_radius);
            let reference = if st.phi_valid {
                st.phi_prev
            } else {
                initial_phi_reference(&c.config.trajectory.end_effector, inp)
            };
            let phi = unwrap_near(pm.phi_wrapped, reference);
            st.phi_prev = phi;
            st.phi_valid = true;
            xo[0] = phi;
            xo[1] = pm.r;
            for r in 0..2 {
                let jp = pm.jac[r];
                x.x_dot[r] = jp[0] * v6[0] + jp[1] * v6[1];
                x.jdot_qdot[r] = jp[0] * a6[0] + jp[1] * a6[1] + pm.jdot_xdot[r];
                for j in 0..M {
                    x.jac[r][j] = jp[0] * j6[0][j] + jp[1] * j6[1][j];
                }
                x.f_task[r] = pm.inv_t[r][0] * w[0] + pm.inv_t[r][1] * w[1];
            }
            unselected[2] = w[2];
        }
        Task::Pose => {
            let rot = frame_rotation(arm, c.model, c.ee);
            let log_r = rotation_log(&rot);
            rot_ee = Some(rot);
            for r in 0..6.min(L) {
                xo[r] = if r < 3 { p[r] } else { log_r[r - 3] };
                x.x_dot[r] = v6[r];
                x.jdot_qdot[r] = a6[r];
                x.jac[r] = j6[r];
                x.f_task[r] = w[r];
                unselected[r] = 0.0;
            }
        }
    }
    // g_ext = J6ᵀ h_u (wrench outside the task directions)
    for j in 0..M {
        let mut acc = 0.0;
        for k in 0..6 {
            acc += j6[k][j] * unselected[k];
        }
        x.g_ext[j] = acc;
    }

    // ---- desired end-effector trajectory
    let mut x_d = [0.0; L];
    match &c.config.trajectory.end_effector {
        EndEffectorTrajectory::Input => {
            x_d.copy_from_slice(&inp.x_d.as_slice()[..L]);
            x.dx_d.copy_from_slice(&inp.dx_d.as_slice()[..L]);
            x.ddx_d.copy_from_slice(&inp.ddx_d.as_slice()[..L]);
        }
        EndEffectorTrajectory::Hold => {
            if !st.initialized {
                st.ee_hold.as_mut_slice()[..L].copy_from_slice(&xo);
            }
            x_d.copy_from_slice(&st.ee_hold.as_slice()[..L]);
        }
        EndEffectorTrajectory::PaperCircle {
            radius,
            duration,
            start_angle,
            start_time,
        } => {
            let (xc, dxc, ddxc) =
                paper_circle(inp.time, *radius, *duration, *start_angle, *start_time);
            let n = 2.min(L);
            x_d[..n].copy_from_slice(&xc[..n]);
            x.dx_d[..n].copy_from_slice(&dxc[..n]);
            x.ddx_d[..n].copy_from_slice(&ddxc[..n]);
        }
    }
    for r in 0..L {
        x.dx[r] = xo[r] - x_d[r];
    }
    if let Some(rot) = rot_ee {
        // orientation error e_o = log(R R_dᵀ), world frame
        let r_d = rotation_exp(&Vec3::new(x_d[3], x_d[4], x_d[5]));
        let e_o = rotation_log(&(rot * r_d.transpose()));
        for k in 0..3 {
            x.dx[3 + k] = e_o[k];
        }
    }

    // ---- virtual points: J_v, J̇_v q̇, X_v, Ẋ_v, F_v (eq. 10) of every row into the outputs and
    // diagnostics, the active rows (compacted, in row order) into the law; g_ext += Σ J_ptᵀ f
    let (ox, odx) = (out.x_v.as_mut_slice(), out.dx_v.as_mut_slice());
    let (t_jv, t_jvdq, t_xv_dot, t_fv) = (
        &mut t.jv,
        t.jv_dot_qdot.as_mut_slice(),
        t.xv_dot.as_mut_slice(),
        t.f_v.as_mut_slice(),
    );
    let (t_xv_d, t_dxv_d, t_ddxv_d) = (
        t.xv_d.as_mut_slice(),
        t.dxv_d.as_mut_slice(),
        t.ddxv_d.as_mut_slice(),
    );
    let hold = c.config.trajectory.virtual_points == VirtualTrajectory::Hold;
    let xv_hold = st.xv_hold.as_mut_slice();
    let mut a = 0;
    for (vp, f) in c.points.iter().zip(&inp.virtual_forces) {
        let k = point_state(arm, c.model, &vp.point, c.revolute_chain);
        for j in 0..M {
            let tj = k.jac[0][j] * f[0] + k.jac[1][j] * f[1] + k.jac[2][j] * f[2];
            x.g_ext[j] += tj;
            ext[j] += tj;
        }
        for (i, d) in vp.dirs.iter().enumerate() {
            let r = vp.row + i;
            let xv = d.dot(&k.pos);
            let xv_dot = d[0] * k.twist[0] + d[1] * k.twist[1] + d[2] * k.twist[2];
            let jvdq = d[0] * k.bias[0] + d[1] * k.bias[1] + d[2] * k.bias[2];
            let fv = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
            let mut jrow = [0.0; M];
            for j in 0..M {
                jrow[j] = d[0] * k.jac[0][j] + d[1] * k.jac[1][j] + d[2] * k.jac[2][j];
                t_jv[(r, j)] = jrow[j];
            }
            let (xv_d, dxv_d, ddxv_d) = if hold {
                if !st.initialized {
                    xv_hold[r] = xv;
                }
                (xv_hold[r], 0.0, 0.0)
            } else {
                (inp.xv_d[r], inp.dxv_d[r], inp.ddxv_d[r])
            };
            let (dxv, dxv_dot) = (xv - xv_d, xv_dot - dxv_d);
            ox[r] = xv;
            odx[r] = dxv;
            t_jvdq[r] = jvdq;
            t_xv_dot[r] = xv_dot;
            t_fv[r] = fv;
            t_xv_d[r] = xv_d;
            t_dxv_d[r] = dxv_d;
            t_ddxv_d[r] = ddxv_d;
            if c.active_rows[r] && a < R {
                x.jv[a] = jrow;
                x.jv_dot_qdot[a] = jvdq;
                x.f_v[a] = fv;
                x.dx_v[a] = dxv;
                x.dxv_dot[a] = dxv_dot;
                x.ddxv_d[a] = ddxv_d;
                a += 1;
            }
        }
    }
    debug_assert_eq!(a, R, "the law is built for the active row count");

    // ---- eqs. 4, 6-9, 13, 16, 18
    let o = law.solve(&x);

    // ---- row-normalised J_c = [J_v(active rows); J] (Theorem 1)
    let mut rows = 0;
    let mut n_active = 0;
    let mut add_row = |src: &[f64; M]| {
        let mut n2 = 0.0;
        for j in 0..M {
            n2 += src[j] * src[j];
        }
        let inv = if n2 > 0.0 { 1.0 / n2.sqrt() } else { 0.0 };
        for j in 0..M {
            jc[rows][j] = src[j] * inv;
        }
        rows += 1;
    };
    for r in 0..a {
        add_row(&x.jv[r]);
        n_active += 1;
    }
    for r in 0..L {
        add_row(&x.jac[r]);
    }

    // ---- outputs and diagnostics
    out.x.as_mut_slice()[..L].copy_from_slice(&xo);
    out.dx.as_mut_slice()[..L].copy_from_slice(&x.dx);
    let mm = &mut t.mass_matrix.as_mut_slice()[..M * M];
    for j in 0..M {
        // column-major; M symmetric
        mm[j * M..(j + 1) * M].copy_from_slice(&x.mass[j]);
    }
    let jm = &mut t.jacobian.as_mut_slice()[..L * M];
    for j in 0..M {
        for r in 0..L {
            jm[j * L + r] = x.jac[r][j];
        }
    }
    t.jdot_qdot.as_mut_slice()[..L].copy_from_slice(&x.jdot_qdot);
    t.x_dot.as_mut_slice()[..L].copy_from_slice(&x.x_dot);
    t.f_task.as_mut_slice()[..L].copy_from_slice(&x.f_task);
    t.x_d.as_mut_slice()[..L].copy_from_slice(&x_d);
    t.dx_d.as_mut_slice()[..L].copy_from_slice(&x.dx_d);
    t.ddx_d.as_mut_slice()[..L].copy_from_slice(&x.ddx_d);
    t.tau_comp.as_mut_slice()[..M].copy_from_slice(&arm.nle);
    t.tau_external.as_mut_slice()[..M].copy_from_slice(&ext);
    o.write_terms(t);
    let tu = &mut t.tau_unclamped.as_mut_slice()[..M];
    for j in 0..M {
        tu[j] = o.tau_effector[j] + arm.nle[j] + o.tau_add[j] + o.tau_cancel[j];
    }
    Ok((o.mu_min, rows, n_active))
}

/// φ reference for the first unwrap: the desired angle at this time.
pub(crate) fn initial_phi_reference(traj: &EndEffectorTrajectory, inp: &Inputs) -> f64 {
    match traj {
        EndEffectorTrajectory::Input => inp.x_d[0],
        EndEffectorTrajectory::Hold => 0.0,
        EndEffectorTrajectory::PaperCircle {
            radius,
            duration,
            start_angle,
            start_time,
        } => paper_circle(inp.time, *radius, *duration, *start_angle, *start_time).0[0],
    }
}
