"""Damped least-squares inverse kinematics on MuJoCo's kinematics, with a posture preference in the
null space and joint limits respected (used to find the unstrained initial postures)."""

from __future__ import annotations

import mujoco
import numpy as np


# rotation vector w with exp(S(w)) = R (3)
def rotation_log(rot: np.ndarray) -> np.ndarray:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(rot).reshape(9))
    w = np.empty(3)
    mujoco.mju_quat2Vel(w, quat, 1.0)
    return w


# pose error [p_t - p; log(R_t R^T)] of a site against a target, world axes (6)
def site_pose_error(model, data, site_id: int, target_pos, target_rot) -> np.ndarray:
    pos = data.site_xpos[site_id]
    rot = data.site_xmat[site_id].reshape(3, 3)
    return np.concatenate([np.asarray(target_pos) - pos, rotation_log(np.asarray(target_rot) @ rot.T)])


def solve_site_ik(model: mujoco.MjModel, data: mujoco.MjData, site: str, target_pos, target_rot, dofs, q_pref,
                  *, damping: float = 1e-3, posture_gain: float = 0.2, tol: float = 1e-12,
                  max_iter: int = 2000, limit_margin: float = 0.05) -> np.ndarray:
    """Move the joints `dofs` (qpos = qvel indices of hinge/slide joints) so that `site` reaches the
    target pose (world position (3) and rotation (3 x 3)); other qpos entries stay as in `data`.

    Step: dq = J^T (J J^T + lambda^2 I)^-1 e + (I - J^+ J) k (q_pref - q), clipped to the joint
    range shrunk by `limit_margin`. Returns q of `dofs`; raises RuntimeError if it does not converge.
    """
    site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site)
    if site_id < 0:
        raise ValueError(f"IK: no site named {site!r}")
    dofs = np.asarray(dofs, dtype=int)
    q_pref = np.asarray(q_pref, dtype=float)
    lo = np.array([model.jnt_range[model.dof_jntid[i]][0] for i in dofs]) + limit_margin
    hi = np.array([model.jnt_range[model.dof_jntid[i]][1] for i in dofs]) - limit_margin
    jacp = np.zeros((3, model.nv))
    jacr = np.zeros((3, model.nv))
    q = data.qpos[dofs].copy()
    err_norm = np.inf
    for _ in range(max_iter):
        data.qpos[dofs] = q
        # the Jacobian needs com positions and cdof as well as the frames
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        err = site_pose_error(model, data, site_id, target_pos, target_rot)
        err_norm = np.linalg.norm(err)
        mujoco.mj_jacSite(model, data, jacp, jacr, site_id)
        jac = np.vstack([jacp, jacr])[:, dofs]
        # far from the target damp more, near it solve (almost) exactly
        lam2 = damping**2 if err_norm < 1e-3 else (10 * damping) ** 2
        jjt = jac @ jac.T
        dq_task = jac.T @ np.linalg.solve(jjt + lam2 * np.eye(6), err)
        null = np.eye(len(dofs)) - jac.T @ np.linalg.solve(jjt + 1e-12 * np.eye(6), jac)
        dq = dq_task + null @ (posture_gain * (q_pref - q))
        step = np.max(np.abs(dq))
        if step > 0.2:
            dq *= 0.2 / step
        q_next = np.clip(q + dq, lo, hi)
        moved = np.max(np.abs(q_next - q))
        q = q_next
        if err_norm < tol and moved < 1e-13:
            break
    data.qpos[dofs] = q
    mujoco.mj_kinematics(model, data)
    err_norm = np.linalg.norm(site_pose_error(model, data, site_id, target_pos, target_rot))
    if err_norm > 1e-10:
        raise RuntimeError(f"IK for site {site!r} did not converge: pose error {err_norm:.3e} (m, rad)")
    return q
