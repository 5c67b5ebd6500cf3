"""MuJoCo plants for tandem's tests and demos.

Every plant applies joint torques, integrates one MuJoCo step and then runs `mj_forward`, so that
sensors, site poses and constraint forces describe the state *after* integration: the controller
reads at t + dt exactly what the step produced (no step of delay). Conventions: twist [v; w],
wrench [f; mu] (force first), world axes unless a name says otherwise, quaternions (w, x, y, z).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence

import mujoco
import numpy as np

from . import mjcf, paths

OBJ = mujoco.mjtObj


def _id(model, kind, name: str) -> int:
    i = mujoco.mj_name2id(model, kind, name)
    if i < 0:
        raise KeyError(f"the model has no {kind.name[6:].lower()} named {name!r}")
    return i


def quat_to_rot(quat) -> np.ndarray:
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, np.asarray(quat, dtype=float))
    return rot.reshape(3, 3)


def rot_to_quat(rot) -> np.ndarray:
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(rot, dtype=float).reshape(9))
    return quat


# angle of the rotation R (rad), robust near 0 and pi
def rotation_angle(rot) -> float:
    quat = rot_to_quat(rot)
    return float(2.0 * np.arctan2(np.linalg.norm(quat[1:]), abs(quat[0])))


def skew(v) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


# wrench h = [f; mu] about point a moved to point b: [f; mu + (a - b) x f] (6)
def shift_wrench(wrench, from_point, to_point) -> np.ndarray:
    f, mu = np.asarray(wrench[:3], float), np.asarray(wrench[3:], float)
    return np.concatenate([f, mu + np.cross(np.asarray(from_point) - np.asarray(to_point), f)])


class Plant:
    """A MuJoCo model stepped with motor torques (one motor per actuated dof, gear 1)."""

    def __init__(self, model: mujoco.MjModel):
        # model and data (the plant owns both)
        self.model = model
        self.data = mujoco.MjData(model)
        # integration step, s
        self.dt = float(model.opt.timestep)
        # acceleration used by the last step, (nv)
        self.qacc_step = np.zeros(model.nv)
        self._jacp = np.zeros((3, model.nv))
        self._jacr = np.zeros((3, model.nv))
        self._mass = np.zeros((model.nv, model.nv))
        # mass and inertia of every body as built (for mass scaling)
        self._body_mass0 = model.body_mass.copy()
        self._body_inertia0 = model.body_inertia.copy()
        if model.nkey > 0:
            self.reset()
        else:
            mujoco.mj_forward(model, self.data)

    @classmethod
    def from_file(cls, path: str | Path, **kwargs):
        return cls(mujoco.MjModel.from_xml_path(str(path)), **kwargs)

    @classmethod
    def from_xml(cls, xml: str, **kwargs):
        return cls(mujoco.MjModel.from_xml_string(xml), **kwargs)

    # ---------------------------------------------------------------- state and stepping
    @property
    def time(self) -> float:
        return float(self.data.time)

    def reset(self, key: str | int = "home"):
        """Back to a keyframe (name or index): qpos, qvel, time; no control, no applied wrench."""
        kid = key if isinstance(key, int) else _id(self.model, OBJ.mjOBJ_KEY, key)
        mujoco.mj_resetDataKeyframe(self.model, self.data, kid)
        self.data.ctrl[:] = 0.0
        self.data.xfrc_applied[:] = 0.0
        self.data.qfrc_applied[:] = 0.0
        mujoco.mj_forward(self.model, self.data)
        self.qacc_step[:] = self.data.qacc
        return self.measure()

    def set_state(self, qpos=None, qvel=None, time: float | None = None):
        """Overwrite positions (nq), velocities (nv) and time, then recompute everything derived."""
        if qpos is not None:
            qpos = np.asarray(qpos, dtype=float).ravel()
            if qpos.shape != (self.model.nq,):
                raise ValueError(f"qpos has {qpos.size} values, the model has nq = {self.model.nq}")
            self.data.qpos[:] = qpos
        if qvel is not None:
            qvel = np.asarray(qvel, dtype=float).ravel()
            if qvel.shape != (self.model.nv,):
                raise ValueError(f"qvel has {qvel.size} values, the model has nv = {self.model.nv}")
            self.data.qvel[:] = qvel
        if time is not None:
            self.data.time = float(time)
        mujoco.mj_forward(self.model, self.data)

    def step(self, torques, substeps: int = 1):
        """Hold `torques` (nu, in actuator order) for `substeps` MuJoCo steps; readings then describe the new state."""
        tau = np.asarray(torques, dtype=float).ravel()
        if tau.shape != (self.model.nu,):
            raise ValueError(f"torques has {tau.size} values, the plant has {self.model.nu} motors")
        if not np.all(np.isfinite(tau)):
            bad = int(np.flatnonzero(~np.isfinite(tau))[0])
            raise ValueError(f"torques[{bad}] = {tau[bad]} is not finite")
        self.data.ctrl[:] = tau
        for _ in range(substeps):
            mujoco.mj_step(self.model, self.data)
            self.qacc_step[:] = self.data.qacc
            # sensors, sites and constraint forces at the state after integration
            mujoco.mj_forward(self.model, self.data)

    def link_torques(self) -> np.ndarray:
        """What a joint torque sensor between gear and link reads on every dof, N m (nv): the motor
        torque less the joint's viscous and Coulomb friction (MuJoCo's actuator and passive forces and
        the friction-loss rows of the constraint force; welds, contacts and applied forces act on the
        links, and the sensor measures them)."""
        d = self.data
        tau = d.qfrc_actuator + d.qfrc_passive
        rows = np.flatnonzero(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_FRICTION_DOF)
        np.add.at(tau, d.efc_id[rows], d.efc_force[rows])
        return tau

    def measure(self) -> dict:
        raise NotImplementedError

    def applied_torques(self) -> np.ndarray:
        """Motor torques the last step really applied, after clamping to +-effort (nu)."""
        return self.data.actuator_force.copy()

    def truth(self) -> dict:
        return {}

    # ---------------------------------------------------------------- kinematics and dynamics
    def site_pose(self, site: str) -> tuple[np.ndarray, np.ndarray]:
        """World position (3) and rotation (3 x 3) of a site."""
        i = _id(self.model, OBJ.mjOBJ_SITE, site)
        return self.data.site_xpos[i].copy(), self.data.site_xmat[i].reshape(3, 3).copy()

    def body_pose(self, body: str) -> tuple[np.ndarray, np.ndarray]:
        """World position (3) and rotation (3 x 3) of a body frame."""
        i = _id(self.model, OBJ.mjOBJ_BODY, body)
        return self.data.xpos[i].copy(), self.data.xmat[i].reshape(3, 3).copy()

    def site_jacobian(self, site: str) -> np.ndarray:
        """Geometric Jacobian [v; w] = J qdot of a site, world axes, at the site origin (6 x nv)."""
        mujoco.mj_jacSite(self.model, self.data, self._jacp, self._jacr, _id(self.model, OBJ.mjOBJ_SITE, site))
        return np.vstack([self._jacp, self._jacr])

    def point_jacobian(self, body: str, point) -> np.ndarray:
        """Jacobian [v; w] of a world point moving with `body`, world axes (6 x nv)."""
        mujoco.mj_jac(self.model, self.data, self._jacp, self._jacr, np.asarray(point, dtype=float),
                      _id(self.model, OBJ.mjOBJ_BODY, body))
        return np.vstack([self._jacp, self._jacr])

    def mass_matrix(self) -> np.ndarray:
        """Joint-space inertia M(q) of the whole model (nv x nv)."""
        mujoco.mj_fullM(self.model, self.data, self._mass)
        return self._mass.copy()

    def bias_forces(self) -> np.ndarray:
        """C(q, qdot) qdot + g(q) of the whole model (qfrc_bias; passive spring/damper forces not included) (nv)."""
        return self.data.qfrc_bias.copy()

    # ---------------------------------------------------------------- disturbances and plant options
    def apply_wrench(self, body: str, wrench, point=None):
        """Apply a constant external wrench [f; mu] (world axes) on `body`, the moment about `point`
        (world; default the body's centre of mass); it stays until changed or cleared."""
        i = _id(self.model, OBJ.mjOBJ_BODY, body)
        w = np.asarray(wrench, dtype=float)
        if point is not None:
            w = shift_wrench(w, point, self.data.xipos[i])
        # xfrc_applied is [force; torque] at the centre of mass
        self.data.xfrc_applied[i] = w

    def clear_wrenches(self):
        self.data.xfrc_applied[:] = 0.0

    def set_joint_damping(self, damping, joints: Sequence[str] | None = None):
        """Viscous damping (N m s/rad) on the named joints (default: every motor's joint)."""
        if joints is None:
            jids = self.model.actuator_trnid[:, 0]
        else:
            jids = [_id(self.model, OBJ.mjOBJ_JOINT, j) for j in joints]
        vals = np.broadcast_to(np.asarray(damping, dtype=float), (len(jids),))
        if np.any(vals < 0) or not np.all(np.isfinite(vals)):
            raise ValueError(f"joint damping must be finite and >= 0, got {vals}")
        for jid, v in zip(jids, vals):
            self.model.dof_damping[self.model.jnt_dofadr[jid]] = v

    def scale_body_mass(self, body: str, scale: float):
        """Mass and inertia of `body` = `scale` x the values it was built with."""
        if not (np.isfinite(scale) and scale > 0):
            raise ValueError(f"mass scale must be finite and > 0, got {scale}")
        i = _id(self.model, OBJ.mjOBJ_BODY, body)
        self.model.body_mass[i] = self._body_mass0[i] * scale
        self.model.body_inertia[i] = self._body_inertia0[i] * scale
        mujoco.mj_setConst(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)

    def perturb_links(self, seed: int, spread: float = 0.1, bodies: Sequence[str] | None = None) -> dict:
        """A real arm is not its model: the mass and inertia of every body with mass that a joint
        moves (or of `bodies`) times a factor drawn from U(1 − spread, 1 + spread), seeded.
        Returns the factors by body name."""
        rng = np.random.default_rng(seed)
        if bodies is None:
            bodies = [mujoco.mj_id2name(self.model, OBJ.mjOBJ_BODY, b) for b in range(1, self.model.nbody)
                      if self.model.body_mass[b] > 0 and self.model.body_weldid[b] != 0]
        factors = {}
        for name in bodies:
            factors[name] = float(rng.uniform(1.0 - spread, 1.0 + spread))
            self.scale_body_mass(name, factors[name])
        return factors

    def sensor(self, name: str) -> np.ndarray:
        i = _id(self.model, OBJ.mjOBJ_SENSOR, name)
        adr, dim = self.model.sensor_adr[i], self.model.sensor_dim[i]
        return self.data.sensordata[adr:adr + dim].copy()


class ArmPlant(Plant):
    """One fixed-base arm with a torque motor per joint (scenes/iiwa14.xml by default)."""

    default_scene = paths.SCENES_DIR / "iiwa14.xml"
    flange_site = "iiwa_link_ee"

    def __init__(self, model: mujoco.MjModel | str | Path | None = None):
        if model is None:
            model = self.default_scene
        if not isinstance(model, mujoco.MjModel):
            model = mujoco.MjModel.from_xml_path(str(model))
        jids = model.actuator_trnid[:, 0]
        # qpos and qvel addresses of the motor joints, in q order
        self.qadr = np.array([model.jnt_qposadr[j] for j in jids])
        self.vadr = np.array([model.jnt_dofadr[j] for j in jids])
        self.joint_names = [mujoco.mj_id2name(model, OBJ.mjOBJ_JOINT, j) for j in jids]
        self.n = len(jids)
        self.effort_limits = model.actuator_ctrlrange[:, 1].copy()
        self._has_ft = mujoco.mj_name2id(model, OBJ.mjOBJ_SENSOR, "ft_force") >= 0
        super().__init__(model)
        # keyframe "home" posture, rad (n)
        self.q_home = model.key_qpos[0][self.qadr].copy() if model.nkey else np.zeros(self.n)

    def q(self) -> np.ndarray:
        return self.data.qpos[self.qadr].copy()

    def dq(self) -> np.ndarray:
        return self.data.qvel[self.vadr].copy()

    def ddq(self) -> np.ndarray:
        """Joint acceleration used by the last step (n)."""
        return self.qacc_step[self.vadr].copy()

    def wrench(self) -> np.ndarray:
        """Wrench [f; mu] that the body below the sensor site transmits to the body above it (the
        external load on the leaf link), sensor-site axes (6)."""
        return np.concatenate([self.sensor("ft_force"), self.sensor("ft_torque")])

    def set_q(self, q, dq=None):
        qpos = self.data.qpos.copy()
        qvel = np.zeros(self.model.nv)
        qpos[self.qadr] = q
        if dq is not None:
            qvel[self.vadr] = dq
        self.set_state(qpos, qvel)

    def jacobian(self, site: str | None = None) -> np.ndarray:
        """Jacobian [v; w] of a site (default the flange/tip), world axes, joint columns (6 x n)."""
        return self.site_jacobian(site or self.flange_site)[:, self.vadr]

    def arm_mass_matrix(self) -> np.ndarray:
        return self.mass_matrix()[np.ix_(self.vadr, self.vadr)]

    def arm_bias(self) -> np.ndarray:
        return self.data.qfrc_bias[self.vadr].copy()

    def measure(self) -> dict:
        out = {"q": self.q(), "dq": self.dq()}
        if self._has_ft:
            out["wrench"] = self.wrench()
        return out


class PlanarArmPlant(ArmPlant):
    """The planar arms (scenes/planar3.xml, scenes/planar6.xml): joints about z, motion in x-y."""

    flange_site = "tip"

    def __init__(self, which: str | mujoco.MjModel | Path = "planar3"):
        if isinstance(which, str) and which in ("planar3", "planar6"):
            which = paths.SCENES_DIR / f"{which}.xml"
        super().__init__(which)

    def site_xy(self, site: str) -> np.ndarray:
        return self.site_pose(site)[0][:2]

    def planar_jacobian(self, site: str | None = None, with_angle: bool = False) -> np.ndarray:
        """Rows x, y (and the rotation about z) of a site's Jacobian (2 x n or 3 x n)."""
        jac = self.jacobian(site)
        return jac[[0, 1, 5]] if with_angle else jac[:2]


class DualArmPlant(Plant):
    """Two iiwa14 welded to a box, optionally a compliant plate (scenes/dual_iiwa14.xml).

    Built from the committed file by default; any scene option (see mjcf.DualArmOptions) builds the
    variant in memory with its own IK keyframe, e.g. DualArmPlant(plate=False, joint_damping=0.5).
    """

    def __init__(self, model: mujoco.MjModel | str | Path | None = None, **options):
        if options:
            if model is not None:
                raise ValueError("give either a model/file or scene options, not both")
            xml, _ = mjcf.build_dual_arm(mjcf.DualArmOptions(**options))
            model = mujoco.MjModel.from_xml_string(xml)
        elif model is None:
            model = mujoco.MjModel.from_xml_path(str(paths.SCENES_DIR / "dual_iiwa14.xml"))
        elif not isinstance(model, mujoco.MjModel):
            model = mujoco.MjModel.from_xml_path(str(model))
        self.n_arms = 2
        self.prefixes = mjcf.ARM_PREFIXES
        self.joint_names = [[mujoco.mj_id2name(model, OBJ.mjOBJ_JOINT, model.actuator_trnid[a, 0])
                             for a in range(model.nu) if model.actuator(a).name.startswith(p)] for p in self.prefixes]
        jids = [[_id(model, OBJ.mjOBJ_JOINT, j) for j in names] for names in self.joint_names]
        # qpos / qvel addresses per arm, (2 x 7)
        self.qadr = np.array([[model.jnt_qposadr[j] for j in row] for row in jids])
        self.vadr = np.array([[model.jnt_dofadr[j] for j in row] for row in jids])
        # actuator indices per arm (2 x 7): ctrl order
        self.uadr = np.array([[a for a in range(model.nu) if model.actuator(a).name.startswith(p)] for p in self.prefixes])
        self.effort_limits = np.array([model.actuator_ctrlrange[row, 1] for row in self.uadr])
        self.flange_sites = [p + mjcf.FLANGE_LINK for p in self.prefixes]
        self._flange_ids = [_id(model, OBJ.mjOBJ_SITE, s) for s in self.flange_sites]
        self._force_adr = [model.sensor_adr[_id(model, OBJ.mjOBJ_SENSOR, p + "ft_force")] for p in self.prefixes]
        self._torque_adr = [model.sensor_adr[_id(model, OBJ.mjOBJ_SENSOR, p + "ft_torque")] for p in self.prefixes]
        self.object_id = _id(model, OBJ.mjOBJ_BODY, "object")
        self._free = model.jnt_qposadr[_id(model, OBJ.mjOBJ_JOINT, "object_free")]
        self._free_v = model.jnt_dofadr[_id(model, OBJ.mjOBJ_JOINT, "object_free")]
        self.weld_ids = [_id(model, OBJ.mjOBJ_EQUALITY, f"grasp{k + 1}") for k in range(2)]
        self._grasp_ids = [_id(model, OBJ.mjOBJ_SITE, f"object_grasp{k + 1}") for k in range(2)]
        plate = mujoco.mj_name2id(model, OBJ.mjOBJ_JOINT, "plate_slide")
        self.has_plate = plate >= 0
        if self.has_plate:
            self._plate_q = model.jnt_qposadr[plate]
            self._plate_v = model.jnt_dofadr[plate]
            self.plate_body = _id(model, OBJ.mjOBJ_BODY, "plate")
            self._plate_geom = _id(model, OBJ.mjOBJ_GEOM, "plate_geom")
            self._object_geom = _id(model, OBJ.mjOBJ_GEOM, "object_geom")
        super().__init__(model)
        # keyframe postures, rad (2 x 7)
        self.q_home = model.key_qpos[0][self.qadr].copy()

    # ---------------------------------------------------------------- arms
    def q(self) -> np.ndarray:
        """Joint positions, rad (2 x 7)."""
        return self.data.qpos[self.qadr].copy()

    def dq(self) -> np.ndarray:
        return self.data.qvel[self.vadr].copy()

    def ddq(self) -> np.ndarray:
        """Joint accelerations used by the last step, rad/s^2 (2 x 7)."""
        return self.qacc_step[self.vadr].copy()

    def torques_to_ctrl(self, torques) -> np.ndarray:
        """Arm torques (2 x 7, or 14 arm 1 then arm 2) in actuator order (nu)."""
        tau = np.asarray(torques, dtype=float)
        if tau.size != self.uadr.size:
            raise ValueError(f"torques has {tau.size} values, the plant has {self.uadr.size} motors (2 arms x 7)")
        tau = tau.reshape(self.uadr.shape)
        ctrl = np.empty(self.model.nu)
        ctrl[self.uadr.ravel()] = tau.ravel()
        return ctrl

    def step(self, torques, substeps: int = 1):
        super().step(self.torques_to_ctrl(torques), substeps)

    def hold_torques(self, torques):
        """Sets the motor torques (2 x 7) without stepping and recomputes the readings: the wrist
        sensors then report the constraint forces under those torques, as after a step that held them."""
        tau = np.asarray(torques, dtype=float)
        if not np.all(np.isfinite(tau)):
            raise ValueError("hold_torques: torques are not finite")
        self.data.ctrl[:] = self.torques_to_ctrl(tau)
        mujoco.mj_forward(self.model, self.data)

    def wrenches(self) -> np.ndarray:
        """Wrench [f; mu] each flange applies to the object, its sensor (flange) frame, moment about
        the flange origin (2 x 6)."""
        sd = self.data.sensordata
        return np.array([np.concatenate([sd[f:f + 3], sd[t:t + 3]]) for f, t in zip(self._force_adr, self._torque_adr)])

    def wrench_world(self, k: int, point=None) -> np.ndarray:
        """Arm k's sensor wrench in world axes, moment about `point` (default the flange origin) (6)."""
        pos, rot = self.flange_pose(k)
        h = self.wrenches()[k]
        w = np.concatenate([rot @ h[:3], rot @ h[3:]])
        return w if point is None else shift_wrench(w, pos, point)

    def flange_pose(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        i = self._flange_ids[k]
        return self.data.site_xpos[i].copy(), self.data.site_xmat[i].reshape(3, 3).copy()

    def jacobian(self, k: int, site: str | None = None) -> np.ndarray:
        """Jacobian [v; w] of arm k's flange (or another site of that arm), world axes (6 x 7)."""
        return self.site_jacobian(site or self.flange_sites[k])[:, self.vadr[k]]

    def arm_mass_matrix(self, k: int) -> np.ndarray:
        return self.mass_matrix()[np.ix_(self.vadr[k], self.vadr[k])]

    def arm_bias(self, k: int) -> np.ndarray:
        """C qdot + g of arm k's joints (7)."""
        return self.data.qfrc_bias[self.vadr[k]].copy()

    def set_arm_state(self, q, dq=None, object_pose=None):
        """Arm joints (2 x 7) and optionally the object pose (pos (3), quat wxyz (4)); velocities zero unless dq."""
        qpos = self.data.qpos.copy()
        qvel = np.zeros(self.model.nv)
        qpos[self.qadr] = np.asarray(q).reshape(2, -1)
        if dq is not None:
            qvel[self.vadr] = np.asarray(dq).reshape(2, -1)
        if object_pose is not None:
            qpos[self._free:self._free + 3] = object_pose[0]
            qpos[self._free + 3:self._free + 7] = object_pose[1]
        self.set_state(qpos, qvel)

    def set_weld_active(self, active: bool, k: int | None = None):
        for i in (self.weld_ids if k is None else [self.weld_ids[k]]):
            self.data.eq_active[i] = 1 if active else 0
        mujoco.mj_forward(self.model, self.data)

    def set_joint_damping(self, damping, joints=None):
        """Viscous damping on every arm joint (scalar, 14 values, or per `joints`), N m s/rad."""
        super().set_joint_damping(damping, joints)

    def set_object_mass_scale(self, scale: float):
        self.scale_body_mass("object", scale)

    # ---------------------------------------------------------------- object and plate
    def object_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Box centre of mass (3) and orientation quaternion (w, x, y, z)."""
        return self.data.xpos[self.object_id].copy(), self.data.xquat[self.object_id].copy()

    def object_rotation(self) -> np.ndarray:
        return self.data.xmat[self.object_id].reshape(3, 3).copy()

    def object_twist(self) -> np.ndarray:
        """[v; w] of the box centre, world axes (6)."""
        v = self.data.qvel[self._free_v:self._free_v + 6]
        # free joint: linear velocity in world axes, angular velocity in the body frame
        return np.concatenate([v[:3], self.object_rotation() @ v[3:]])

    def object_acceleration(self) -> np.ndarray:
        """[a; alpha] of the box centre at the current state and control, world axes (6)."""
        a = self.data.qacc[self._free_v:self._free_v + 6]
        return np.concatenate([a[:3], self.object_rotation() @ a[3:]])

    def object_mass(self) -> float:
        return float(self.model.body_mass[self.object_id])

    def object_inertia(self) -> np.ndarray:
        """Inertia about the centre of mass in the object frame (3 x 3)."""
        rot = quat_to_rot(self.model.body_iquat[self.object_id])
        return rot @ np.diag(self.model.body_inertia[self.object_id]) @ rot.T

    def apply_object_wrench(self, wrench, point=None):
        """External wrench [f; mu] (world axes) on the box, moment about `point` (default its centre)."""
        self.apply_wrench("object", wrench, point)

    def plate_state(self) -> tuple[float, float]:
        """Slide displacement x (m, along +y from rest) and its rate."""
        if not self.has_plate:
            return 0.0, 0.0
        return float(self.data.qpos[self._plate_q]), float(self.data.qvel[self._plate_v])

    def plate_force(self) -> float:
        """-K x - D xdot of the plate slide (N along the slide axis): the environment force on the object
        along +y, exact at rest and for a light plate."""
        if not self.has_plate:
            return 0.0
        x, xd = self.plate_state()
        j = self.model.dof_jntid[self._plate_v]
        return float(-self.model.jnt_stiffness[j] * x - self.model.dof_damping[self._plate_v] * xd)

    def contact_force(self) -> np.ndarray:
        """Force of the plate on the object, world (3): plate_force() along the slide axis."""
        if not self.has_plate:
            return np.zeros(3)
        j = self.model.dof_jntid[self._plate_v]
        axis = self.data.xaxis[j]
        return self.plate_force() * axis

    def contact_force_solver(self) -> np.ndarray:
        """The same force summed from MuJoCo's contact solution (differs by the plate's inertia) (3)."""
        total = np.zeros(3)
        f6 = np.zeros(6)
        for i in range(self.data.ncon):
            c = self.data.contact[i]
            if {c.geom1, c.geom2} != {self._plate_geom, self._object_geom}:
                continue
            mujoco.mj_contactForce(self.model, self.data, i, f6)
            # f6 is in the contact frame (rows of c.frame, normal from geom1 to geom2) and acts on geom2
            f_world = c.frame.reshape(3, 3).T @ f6[:3]
            total += f_world if c.geom2 == self._object_geom else -f_world
        return total

    # ---------------------------------------------------------------- grasp
    def weld_violation(self) -> np.ndarray:
        """Per weld: distance (m) and rotation angle (rad) between flange site and grasp site (2 x 2)."""
        out = np.zeros((2, 2))
        for k in range(2):
            a, b = self._flange_ids[k], self._grasp_ids[k]
            out[k, 0] = np.linalg.norm(self.data.site_xpos[a] - self.data.site_xpos[b])
            ra = self.data.site_xmat[a].reshape(3, 3)
            rb = self.data.site_xmat[b].reshape(3, 3)
            out[k, 1] = rotation_angle(ra.T @ rb)
        return out

    def grasp_frames(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Each grasp site in the object frame: position (3), rotation (3 x 3)."""
        out = []
        for i in self._grasp_ids:
            out.append((self.model.site_pos[i].copy(), quat_to_rot(self.model.site_quat[i])))
        return out

    def sticks(self) -> np.ndarray:
        """Virtual sticks r_k from each grasp (flange) origin to the box centre, object axes (2 x 3)."""
        com = self.model.body_ipos[self.object_id]
        return np.array([com - p for p, _ in self.grasp_frames()])

    def geometry(self) -> dict:
        """The scene's figures read back from the compiled model (base poses, object, grasps, plate)."""
        bases = []
        for p in self.prefixes:
            b = _id(self.model, OBJ.mjOBJ_BODY, p + "mount")
            bases.append({"base_xyz": self.model.body_pos[b].tolist(), "base_quat_wxyz": self.model.body_quat[b].tolist()})
        grasps = [{"pos_in_object": p.tolist(), "rot_in_object": r.tolist(), "stick_object_frame": s.tolist(),
                   "stick_flange_frame": (r.T @ s).tolist()} for (p, r), s in zip(self.grasp_frames(), self.sticks())]
        geo = {"bases": bases, "q_home": self.q_home.tolist(), "object_mass": self.object_mass(),
               "object_inertia": self.object_inertia().tolist(), "grasps": grasps, "plate": None}
        if self.has_plate:
            j = self.model.dof_jntid[self._plate_v]
            geo["plate"] = {"stiffness": float(self.model.jnt_stiffness[j]),
                            "damping": float(self.model.dof_damping[self._plate_v]),
                            "mass": float(self.model.body_mass[self.plate_body])}
        return geo

    # ---------------------------------------------------------------- loop interface
    def measure(self) -> dict:
        """What a controller FMU receives: q, qdot (2 x 7), sensor wrenches (2 x 6, sensor frames)."""
        return {"q": self.q(), "dq": self.dq(), "wrench": self.wrenches()}

    def truth(self) -> dict:
        pos, quat = self.object_pose()
        return {"qpos": self.data.qpos.copy(), "tau_applied": self.applied_torques()[self.uadr],
                "object_pos": pos, "object_quat": quat, "object_twist": self.object_twist(),
                "flange_pos": np.array([self.flange_pose(k)[0] for k in range(2)]),
                "weld_violation": self.weld_violation(), "plate_x": self.plate_state()[0],
                "plate_force": self.plate_force()}


def load_geometry_json(path: str | Path = paths.SCENES_DIR / "dual_iiwa14.json") -> dict:
    """The committed figures of the dual scene (base poses, object, grasps and sticks, plate, q0)."""
    return json.loads(Path(path).read_text())
