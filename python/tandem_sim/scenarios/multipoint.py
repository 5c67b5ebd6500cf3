"""The multi-point impedance FMUs on MuJoCo, driven through fmpy: the paper's Section 5 and the
checks around it (Tsuji, Jazidie, Kaneko & Nagamachi, ICARCV '94).

Every scenario runs the FMU (build/fmus/MultiPointImpedance*.fmu, through `tandem_sim.fmu.Fmu`)
against a MuJoCo plant at its 1 ms step: the torques of the tick at t_k are held over
[t_k, t_k + dt] (run_loop). Whatever the checks need beyond the FMU's outputs comes from MuJoCo
(positions, Jacobians, J̇q̇ by mj_jacDot, the acceleration each step used, M(q)), never from the
controller, so every figure is an independent measurement.

    from tandem_sim.scenarios import multipoint as mp
    s5 = mp.section5()             # both modes, stick pictures, errors
    mp.write_summary("section5", s5)

`reproduce()` runs everything, writes build/reports/multipoint/summary.json and the PNGs
(command: scripts/reproduce-multipoint).
"""

from __future__ import annotations

import json
import math
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from .. import paths  # noqa: E402
from ..fmu import Fmu  # noqa: E402
from ..ik import rotation_log  # noqa: E402
from ..loop import Recorder, run_loop  # noqa: E402
from ..plant import ArmPlant, PlanarArmPlant  # noqa: E402

FMU_DIR = paths.BUILD_DIR / "fmus"
REPORT_DIR = paths.BUILD_DIR / "reports" / "multipoint"
PLANAR_FMU = FMU_DIR / "MultiPointImpedance.fmu"
IIWA_FMU = FMU_DIR / "MultiPointImpedanceIiwa14.fmu"
OBJ = mujoco.mjtObj

# the paper's circle (Section 5): radius, duration; the centre comes from the FMU (ee.centre)
RADIUS, DURATION = 0.25, 2.0


# ---------------------------------------------------------------------------------------------
# building blocks
# ---------------------------------------------------------------------------------------------
def quintic(t, duration: float):
    """s(t) = 10 τ³ − 15 τ⁴ + 6 τ⁵, τ = clamp(t / duration, 0, 1), with ṡ and s̈ (arrays like t)."""
    t = np.asarray(t, float)
    tau = np.clip(t / duration, 0.0, 1.0)
    inside = (t > 0) & (t < duration)
    s = tau**3 * (10 - 15 * tau + 6 * tau**2)
    ds = np.where(inside, 30 * tau**2 * (1 - tau) ** 2 / duration, 0.0)
    dds = np.where(inside, 60 * tau * (1 - 3 * tau + 2 * tau**2) / duration**2, 0.0)
    return s, ds, dds


def paper_trajectory(t, radius=RADIUS, duration=DURATION, start_angle=0.0):
    """(φ_d, r_d), their rates and accelerations (each (n x 2)): φ_d = φ₀ + 2π s(t), r_d = radius."""
    s, ds, dds = quintic(t, duration)
    z = np.zeros_like(s)
    return (np.c_[start_angle + 2 * np.pi * s, z + radius], np.c_[2 * np.pi * ds, z], np.c_[2 * np.pi * dds, z])


def polar(p, v, a, centre):
    """(φ, r) of planar points p (n x 2) about `centre`, with rates and accelerations from the
    Cartesian velocity v and acceleration a (φ unwrapped along the rows)."""
    d = np.asarray(p, float) - np.asarray(centre, float)
    v, a = np.asarray(v, float), np.asarray(a, float)
    r = np.hypot(d[:, 0], d[:, 1])
    phi = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    cross_v = d[:, 0] * v[:, 1] - d[:, 1] * v[:, 0]
    dphi = cross_v / r**2
    dr = (d * v).sum(1) / r
    ddphi = (d[:, 0] * a[:, 1] - d[:, 1] * a[:, 0]) / r**2 - 2 * dr * dphi / r
    ddr = ((v * v).sum(1) + (d * a).sum(1)) / r - dr**2 / r
    return np.c_[phi, r], np.c_[dphi, dr], np.c_[ddphi, ddr]


def polar_force(p, f, centre):
    """The Cartesian force f (n x 2) at p in polar coordinates: (moment about the centre, radial force)."""
    d = np.asarray(p, float) - np.asarray(centre, float)
    r = np.hypot(d[:, 0], d[:, 1])
    return np.c_[d[:, 0] * f[:, 1] - d[:, 1] * f[:, 0], (d * f).sum(1) / r]


def matrix_param(fmu: Fmu, name: str) -> np.ndarray:
    """A square matrix parameter (row-major elements) from the FMU's start values."""
    vals = fmu.start(name)
    n = int(round(math.sqrt(vals.size)))
    return vals.reshape(n, n)


def moving_body(model: mujoco.MjModel, body: int) -> int:
    """The nearest ancestor of `body` (itself included) that carries mass or a joint."""
    while model.body_jntnum[body] == 0 and model.body_mass[body] == 0.0 and body > 0:
        body = model.body_parentid[body]
    return body


@dataclass
class Point:
    """A point fixed on a MuJoCo body: a site, or a body origin moved by `offset` (body axes)."""

    site: str | None = None
    body: str | None = None
    offset: Sequence[float] = (0.0, 0.0, 0.0)

    def resolve(self, model):
        if self.site is not None:
            sid = mujoco.mj_name2id(model, OBJ.mjOBJ_SITE, self.site)
            self._site, self._body = sid, moving_body(model, model.site_bodyid[sid])
        else:
            self._site, self._body = None, mujoco.mj_name2id(model, OBJ.mjOBJ_BODY, self.body)
        self._offset = np.asarray(self.offset, float)
        return self

    def position(self, data) -> np.ndarray:
        if self._site is not None:
            return data.site_xpos[self._site].copy()
        return data.xpos[self._body] + data.xmat[self._body].reshape(3, 3) @ self._offset

    def kinematics(self, model, data, jacp, jacr, cols):
        """World position (3), Jacobian (3 x n) and J̇ q̇ (3) of the point (joint columns `cols`)."""
        p = self.position(data)
        mujoco.mj_jac(model, data, jacp, jacr, p, self._body)
        jac = jacp[:, cols].copy()
        mujoco.mj_jacDot(model, data, jacp, jacr, p, self._body)
        jdot_qdot = jacp[:, cols] @ data.qvel[cols]
        return p, jac, jdot_qdot


@dataclass
class Load:
    """An external force on a point of the plant (MuJoCo xfrc_applied), measured exactly by the FMU
    input `fmu_input` (world force, N); `force(t)` gives it at time t (3)."""

    point: Point
    fmu_input: str
    force: Callable[[float], np.ndarray]


@dataclass
class Trace:
    """Per-step records of a closed loop (lists while running, arrays after `finish`)."""

    rows: dict = field(default_factory=dict)

    def add(self, **values):
        """Appends one row (the values must be fresh objects: they are kept, not copied)."""
        for k, v in values.items():
            self.rows.setdefault(k, []).append(v)

    def finish(self) -> dict:
        return {k: np.array(v, dtype=float) for k, v in self.rows.items()}


def make_fmu(path: Path, name: str, parameters: dict | None = None, start_time: float = 0.0) -> Fmu:
    fmu = Fmu(path, name=name)
    fmu.initialize(start_time=start_time, parameters=parameters or {})
    return fmu


def closed_loop(plant, fmu: Fmu, duration: float, *, points: Sequence[Point] = (), loads: Sequence[Load] = (),
                extra_inputs: Callable[[float], dict] | None = None, ddq_input: bool = False,
                shadow: Fmu | None = None, ee: Point | None = None) -> dict:
    """Runs `fmu` against `plant` for `duration` (the plant's step as control period).

    Records per step k: t, q, dq, the FMU outputs, the world positions (3), Jacobians and J̇q̇ of
    the end-effector point `ee` and of `points` at t_k, M(q_k), the joint acceleration the MuJoCo
    step used (qacc), the applied load forces; with `shadow` (a second instance fed the same
    inputs) also its torque. `ddq_input` feeds MuJoCo's last step acceleration to the ddq input.
    """
    model, data = plant.model, plant.data
    cols = plant.vadr
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    all_points = ([ee] if ee is not None else []) + list(points)
    for p in all_points:
        p.resolve(model)
    for ld in loads:
        ld.point.resolve(model)
    outputs = ["tau", "ee.x", "ee.dx", "rank_class", "jc_rank", "fault", "saturated", "near_singular",
               "singularity_measure", "disturbance", "subtask_scale", "status"]
    vp_names = sorted({v.rsplit(".", 1)[0] for v in fmu.variables if v.startswith("vp.") and v.endswith(".dx[1]")})
    outputs += [f"{v}.dx" for v in vp_names] + [f"{v}.x" for v in vp_names]
    inputs = ["q", "dq"] + (["ddq"] if ddq_input else []) + [ld.fmu_input for ld in loads]
    extra0 = extra_inputs(0.0) if extra_inputs else {}
    inputs += [k for k in extra0 if k not in inputs]
    fmu.bind(inputs=inputs, outputs=outputs)
    if shadow is not None:
        shadow.bind(inputs=inputs, outputs=["tau"])
    trace = Trace()
    dt = plant.dt
    mass = np.zeros((model.nv, model.nv))
    arm = np.ix_(cols, cols)

    def controller_step(t, meas):
        inp = {"q": meas["q"], "dq": meas["dq"]}
        if ddq_input:
            inp["ddq"] = plant.ddq()
        data.xfrc_applied[:] = 0.0
        forces = []
        for ld in loads:
            f = np.asarray(ld.force(t), float)
            p = ld.point.position(data)
            b = ld.point._body
            # xfrc_applied is [force; torque] at the body's centre of mass
            data.xfrc_applied[b, :3] += f
            r = p - data.xipos[b]
            data.xfrc_applied[b, 3:] += (r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0])
            inp[ld.fmu_input] = inp.get(ld.fmu_input, 0.0) + f
            forces.append(f)
        if extra_inputs:
            inp.update(extra_inputs(t))
        kin = [p.kinematics(model, data, jacp, jacr, cols) for p in all_points]
        mujoco.mj_fullM(model, data, mass)
        out = fmu.step(t, dt, inp)
        row = dict(t=t, q=meas["q"], dq=meas["dq"], M=mass[arm],
                   pos=[k[0] for k in kin], jac=[k[1] for k in kin], jdq=[k[2] for k in kin],
                   forces=forces if forces else np.zeros((0, 3)))
        for k, v in out.items():
            row["out:" + k] = v
        if shadow is not None:
            row["shadow_tau"] = shadow.step(t, dt, inp)["tau"]
        trace.add(**row)
        return out["tau"]

    def after_step(k, t, plant_):
        trace.add(qacc=plant_.ddq())

    run_loop(plant, controller_step, duration, dt=dt, recorder=Recorder(truth=False), on_step=after_step)
    return trace.finish()


def planar_plant(kind: str = "planar3", q0=None, dt: float | None = None, integrator: str | None = None):
    plant = PlanarArmPlant(kind)
    if dt is not None and abs(dt - plant.dt) > 1e-15:
        plant.model.opt.timestep = dt
        plant.dt = dt
    if integrator is not None:
        plant.model.opt.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{integrator.upper()}")
    if q0 is not None:
        plant.set_q(q0)
    return plant


# ---------------------------------------------------------------------------------------------
# Section 5 (stick pictures, tracking error, virtual-point deviation)
# ---------------------------------------------------------------------------------------------
EE = Point(site="tip")
JOINT3 = Point(site="link3")


def planar_run(mode: int, *, duration: float = 3.0, dt: float = 1e-3, source: int = 0, cutoff: float | None = None,
               trajectory: int = 2, loads: Sequence[Load] = (), shadow: bool = False, integrator: str | None = None,
               name: str = "mp", observer: float = 0.0, params: dict | None = None, q0=None,
               perturb: int | float | None = None, joint_torque: bool = False) -> dict:
    """The planar3 FMU (polar task about ee.centre, virtual point at joint 3) on MuJoCo.

    `observer`: observer.bandwidth (rad/s; 0 here so that the law's own figures are measured),
    `params`: further FMU parameters, `q0`: start posture (default the FMU's q start),
    `perturb`: the plant's link masses and inertias times factors U(0.9, 1.1) of this seed (int) or
    all times this factor (float); the FMU's URDF is unchanged. `joint_torque`: the end-effector
    force from the joint torques (ee.sensing.source = 1, MuJoCo's link-side torques on the
    joint_torque input, ee.force NaN: no wrist sensor)."""
    params = {"mode": mode, "acceleration_source": source, "control_period": dt, "ee_trajectory": trajectory,
              "observer.bandwidth": observer, **({"ee.sensing.source": 1} if joint_torque else {}), **(params or {})}
    if cutoff is not None:
        params["acceleration_cutoff"] = cutoff
    fmu = make_fmu(PLANAR_FMU, name, params)
    twin = make_fmu(PLANAR_FMU, name + "_conv", {**params, "mode": 0}) if shadow else None
    plant = planar_plant("planar3", None, dt, integrator)
    # before the posture: mj_setConst (in the scaling) resets the state to qpos0
    if isinstance(perturb, float):
        factors = {b: perturb for b in ("link1", "link2", "link3")}
        for b, f in factors.items():
            plant.scale_body_mass(b, f)
    else:
        factors = plant.perturb_links(perturb) if perturb is not None else {}
    plant.set_q(fmu.start("q") if q0 is None else q0)
    try:
        sensors = (lambda t: {"joint_torque": plant.link_torques()[plant.vadr], "ee.force": np.full(3, np.nan)}) \
            if joint_torque else None
        rec = closed_loop(plant, fmu, duration, points=[JOINT3], loads=loads, ddq_input=(source == 1), shadow=twin,
                          ee=EE, extra_inputs=sensors)
        rec["messages"] = list(fmu.messages)
        rec["link_factors"] = factors
        rec["centre"] = fmu.start("ee.centre")
        rec["Me"], rec["Be"], rec["Ke"] = (matrix_param(fmu, f"ee.{p}") for p in ("inertia", "damping", "stiffness"))
        rec["Mv"], rec["Bv"], rec["Kv"] = (matrix_param(fmu, f"vp.joint3.{p}") for p in
                                           ("inertia", "damping", "stiffness"))
        rec["sites"] = stick_sites(plant, rec["q"], ["link1", "link2", "link3", "tip"])
    finally:
        fmu.free()
        if twin is not None:
            twin.free()
    return rec


def stick_sites(plant, qs, sites) -> np.ndarray:
    """World x-y of `sites` for each posture in qs (rows x sites x 2), by MuJoCo's kinematics."""
    data = mujoco.MjData(plant.model)
    ids = [mujoco.mj_name2id(plant.model, OBJ.mjOBJ_SITE, s) for s in sites]
    out = np.zeros((len(qs), len(sites), 2))
    for k, q in enumerate(qs):
        data.qpos[plant.qadr] = q
        mujoco.mj_kinematics(plant.model, data)
        out[k] = data.site_xpos[ids, :2]
    return out


def ee_polar(rec) -> dict:
    """End-effector (φ, r), rates, accelerations (MuJoCo) and the force in polar coordinates."""
    p, jac, jdq = rec["pos"][:, 0, :2], rec["jac"][:, 0, :2, :], rec["jdq"][:, 0, :2]
    v = np.einsum("kij,kj->ki", jac, rec["dq"])
    a = np.einsum("kij,kj->ki", jac, rec["qacc"]) + jdq
    x, xd, xdd = polar(p, v, a, rec["centre"])
    return {"x": x, "xd": xd, "xdd": xdd, "p": p, "jac": jac}


def eq2_residual(rec, x_d, dx_d, ddx_d, f_task) -> tuple[np.ndarray, float]:
    """|M_e dẌ + B_e dẊ + K_e dX − F_e| per step (MuJoCo's accelerations) and the scale of its terms."""
    pol = ee_polar(rec)
    dx, ddx, dddx = pol["x"] - x_d, pol["xd"] - dx_d, pol["xdd"] - ddx_d
    terms = [dddx @ rec["Me"].T, ddx @ rec["Be"].T, dx @ rec["Ke"].T, -f_task]
    res = np.linalg.norm(sum(terms), axis=1)
    scale = max(sum(np.linalg.norm(tm, axis=1).max() for tm in terms), 1e-300)
    return res, scale


def planar3_posture(tip, joint3_y: float, q_ref) -> np.ndarray:
    """q of planar3 (links 0.4 m) with the tip at `tip` (x-y) and joint 3 at height `joint3_y`,
    joint 3 on the base side of the tip and the elbow on the side of `q_ref`."""
    ell = 0.4
    tip = np.asarray(tip, float)
    dy = tip[1] - joint3_y
    j3 = np.array([tip[0] - math.sqrt(ell**2 - dy**2), joint3_y])
    c2 = (j3 @ j3 - 2 * ell**2) / (2 * ell**2)
    q2 = math.copysign(math.acos(np.clip(c2, -1.0, 1.0)), q_ref[1])
    q1 = math.atan2(j3[1], j3[0]) - math.atan2(ell * math.sin(q2), ell * (1 + math.cos(q2)))
    q3 = math.atan2(dy, tip[0] - j3[0]) - q1 - q2
    return np.array([q1, q2, q3])


def high_circle(centre_y: float = 0.45, observer: float | None = None, duration: float = 3.0) -> dict:
    """The Section 5 circle with its centre moved up to `centre_y` while joint 3 is held at the
    shipped y = 0.30: at the top of the circle |y_e − y_3| reaches 0.4 m, link 3 vertical, where
    J_c = [J_v; J] loses rank. Start posture: the tip on the circle at φ = 0, joint 3 at y = 0.30."""
    probe = make_fmu(PLANAR_FMU, "probe")
    q_ref, c = probe.start("q"), probe.start("ee.centre")
    bw = probe.start("observer.bandwidth") if observer is None else observer
    probe.free()
    centre = np.array([c[0], centre_y])
    q0 = planar3_posture(centre + [RADIUS, 0.0], 0.30, q_ref)
    rec = planar_run(1, duration=duration, name="high", observer=float(bw), q0=q0,
                     params={"ee.centre": centre.tolist()})
    rec["centre"] = centre
    m = section5_metrics(rec)
    return {"rec": rec, "metrics": m, "q0": q0}


def section5_metrics(rec) -> dict:
    t = rec["t"]
    xd, dxd, ddxd = paper_trajectory(t)
    c = rec["centre"]
    target = np.c_[c[0] + xd[:, 1] * np.cos(xd[:, 0]), c[1] + xd[:, 1] * np.sin(xd[:, 0])]
    tip = rec["pos"][:, 0, :2]
    j3 = rec["pos"][:, 1, :2]
    err = np.linalg.norm(tip - target, axis=1)
    res, scale = eq2_residual(rec, xd, dxd, ddxd, np.zeros_like(xd))
    pol = ee_polar(rec)
    # the FMU's own deviation output against the one measured on MuJoCo
    fmu_dx_gap = float(np.abs(rec["out:ee.dx"] - (pol["x"] - xd)).max())
    return {
        "ee_error": err,
        "ee_error_max_m": float(err.max()),
        "ee_error_rms_m": float(np.sqrt((err**2).mean())),
        "ee_error_final_m": float(err[-1]),
        "joint3_y_deviation": j3[:, 1] - j3[0, 1],
        "joint3_y_dev_max_m": float(np.abs(j3[:, 1] - j3[0, 1]).max()),
        "joint3_x_range_m": float(np.ptp(j3[:, 0])),
        "eq2_residual_rel_max": float(res.max() / scale),
        "fmu_vs_mujoco_dx_max": fmu_dx_gap,
        "rank_classes": sorted({int(x) for x in rec["out:rank_class"]}),
        "faults": sorted({int(x) for x in rec["out:fault"]}),
        "saturated_steps": int(rec["out:saturated"].sum()),
        "max_abs_tau_Nm": float(np.abs(rec["out:tau"]).max()),
        "min_singularity_measure": float(rec["out:singularity_measure"].min()),
    }


def eq14_residual(rec, point_index: int, rows, mv, bv, kv) -> tuple[np.ndarray, float]:
    """|M_v dẌ_v + B_v dẊ_v + K_v dX_v − F_v| per step on the rows (unit world directions) of a held
    virtual point (X_v^d = X_v(0)), from MuJoCo; `point_index` indexes rec["pos"]."""
    s = np.asarray(rows, float)
    p, jac, jdq = rec["pos"][:, point_index], rec["jac"][:, point_index], rec["jdq"][:, point_index]
    x = p @ s.T
    v = np.einsum("kij,kj->ki", jac, rec["dq"]) @ s.T
    a = (np.einsum("kij,kj->ki", jac, rec["qacc"]) + jdq) @ s.T
    f = rec.get("vforce")
    f = np.zeros_like(x) if f is None else f @ s.T
    terms = [a @ mv.T, v @ bv.T, (x - x[0]) @ kv.T, -f]
    res = np.linalg.norm(sum(terms), axis=1)
    return res, max(sum(np.linalg.norm(tm, axis=1).max() for tm in terms), 1e-300)


def section5(dt: float = 1e-3) -> dict:
    """Section 5 under both modes: figures, the PNGs (stick pictures like Figs. 5 and 6)."""
    runs = {"conventional": planar_run(0, dt=dt, name="s5conv"),
            "multi_point": planar_run(1, dt=dt, shadow=True, name="s5multi")}
    out = {}
    for name, rec in runs.items():
        m = section5_metrics(rec)
        out[name] = {k: v for k, v in m.items() if not isinstance(v, np.ndarray)}
    multi = runs["multi_point"]
    # the null-space torque τ_add = τ(multi) − τ(conventional, same inputs): J M⁻¹ τ_add = 0
    # with MuJoCo's M(q) and the polar task Jacobian J_p J (MuJoCo)
    pol = ee_polar(multi)
    d = pol["p"] - multi["centre"]
    r2 = (d**2).sum(1)
    jp = np.stack([np.c_[-d[:, 1] / r2, d[:, 0] / r2], np.c_[d[:, 0] / np.sqrt(r2), d[:, 1] / np.sqrt(r2)]], axis=1)
    jt = np.einsum("kab,kbj->kaj", jp, pol["jac"])
    tau_add = multi["out:tau"] - multi["shadow_tau"]
    minv_tau = np.linalg.solve(multi["M"], tau_add[..., None])[..., 0]
    acc = np.einsum("kaj,kj->ka", jt, minv_tau)
    rel = np.linalg.norm(acc, axis=1) / np.maximum(
        np.linalg.norm(jt, axis=(1, 2)) * np.linalg.norm(minv_tau, axis=1), 1e-300)
    out["null_space"] = {
        "J_Minv_tau_add_rel_max": float(rel.max()),
        "tau_add_max_Nm": float(np.abs(tau_add).max()),
        "ee_task_acceleration_from_tau_add_max": float(np.linalg.norm(acc, axis=1).max()),
    }
    if abs(dt - 1e-3) < 1e-12:
        plot_section5(runs)
    out["_runs"] = runs
    return out


def plot_section5(runs: dict, out_dir: Path = REPORT_DIR):
    """Stick pictures (Figs. 5, 6), the end-effector error and joint 3's y deviation under both modes."""
    out_dir.mkdir(parents=True, exist_ok=True)
    titles = {"conventional": "Fig. 5: conventional impedance control (MuJoCo, FMU via fmpy)",
              "multi_point": "Fig. 6: multi-point impedance control, virtual point at joint 3"}
    files = {"conventional": "fig5_conventional_sticks.png", "multi_point": "fig6_multipoint_sticks.png"}
    for name, rec in runs.items():
        fig, ax = plt.subplots(figsize=(6.2, 6.2))
        sites = rec["sites"]
        t = rec["t"]
        frames = np.flatnonzero(np.isclose(np.mod(t + 1e-9, 0.1), 0.0, atol=1e-6) & (t <= DURATION + 1e-9))
        c = rec["centre"]
        th = np.linspace(0, 2 * np.pi, 300)
        ax.plot(c[0] + RADIUS * np.cos(th), c[1] + RADIUS * np.sin(th), "--", color="tab:red", lw=1.0,
                label="desired circle")
        for k in frames:
            xy = np.vstack([[0.0, 0.0], sites[k, 1:]])
            ax.plot(xy[:, 0], xy[:, 1], "-", color="0.35", lw=0.8, alpha=0.8)
            ax.plot(xy[1:3, 0], xy[1:3, 1], "o", color="0.35", ms=2.5)
        ax.plot(sites[:, 3, 0], sites[:, 3, 1], color="tab:blue", lw=1.2, label="end effector")
        ax.plot(sites[:, 2, 0], sites[:, 2, 1], color="tab:green", lw=1.6, label="joint 3 (virtual point)")
        ax.axhline(sites[0, 2, 1], color="tab:green", ls=":", lw=0.8)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(titles[name], fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(loc="lower left", fontsize=8)
        fig.tight_layout()
        fig.savefig(out_dir / files[name], dpi=120)
        plt.close(fig)
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for name, rec in runs.items():
        m = section5_metrics(rec)
        axes[0].plot(rec["t"], m["ee_error"] * 1e3, label=name.replace("_", "-"))
        axes[1].plot(rec["t"], m["joint3_y_deviation"] * 1e3, label=name.replace("_", "-"))
    axes[0].set_ylabel("end-effector error |X − X_d| (mm)")
    axes[1].set_ylabel("joint 3: y − y(0) (mm)")
    axes[1].set_yscale("symlog", linthresh=0.01)
    axes[1].set_xlabel("t (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_title("Section 5 on MuJoCo (planar3, 1 ms): tracking error and virtual-point deviation", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_dir / "section5_errors.png", dpi=120)
    plt.close(fig)


def null_space_closed_loop(runs_1ms: dict | None = None) -> dict:
    """The end-effector path with and without the sub-task, at Δt = 1 ms and 0.5 ms (MuJoCo step =
    control period): the gap is the discretisation error of the sampled loop (first order in Δt),
    not an effect of τ_add, which has no end-effector component (J M⁻¹ τ_add = 0). `runs_1ms`:
    the two 1 ms runs of `section5()` if at hand."""
    out = {}
    for dt in (1e-3, 0.5e-3):
        if dt == 1e-3 and runs_1ms is not None:
            conv, multi = runs_1ms["conventional"], runs_1ms["multi_point"]
        else:
            conv = planar_run(0, dt=dt, name="nsconv")
            multi = planar_run(1, dt=dt, name="nsmulti")
        gap = np.linalg.norm(conv["pos"][:, 0, :2] - multi["pos"][:, 0, :2], axis=1)
        out[f"dt_{dt * 1e3:g}ms"] = {
            "ee_path_gap_max_m": float(gap.max()),
            "ee_error_max_conventional_m": section5_metrics(conv)["ee_error_max_m"],
            "ee_error_max_multi_point_m": section5_metrics(multi)["ee_error_max_m"],
        }
    out["gap_ratio_half_step"] = out["dt_0.5ms"]["ee_path_gap_max_m"] / out["dt_1ms"]["ee_path_gap_max_m"]
    return out


def integrator_check() -> dict:
    """Section 5 with MuJoCo's RK4 integrator (the torque still held over 1 ms): the tracking error
    drops to the zero-order-hold level the Rust closed loop measures (RK4 plant)."""
    out = {}
    for mode, name in ((0, "conventional"), (1, "multi_point")):
        m = section5_metrics(planar_run(mode, integrator="rk4", name="rk4"))
        out[name] = {k: m[k] for k in ("ee_error_max_m", "joint3_y_dev_max_m", "joint3_x_range_m")}
    return out


# ---------------------------------------------------------------------------------------------
# external force at the end effector: eq. 2
# ---------------------------------------------------------------------------------------------
def target_response(m, b, k, force, dt):
    """x(t_k) of M ẍ + B ẋ + K x = F(t) from rest, F held over each period (F_k, steps x l): the
    exact solution, stepped with the matrix exponential of the first-order system."""
    from scipy.linalg import expm

    l = m.shape[0]
    minv = np.linalg.inv(m)
    aug = np.zeros((3 * l, 3 * l))
    aug[:l, l:2 * l] = np.eye(l)
    aug[l:2 * l, :l] = -minv @ k
    aug[l:2 * l, l:2 * l] = -minv @ b
    aug[l:2 * l, 2 * l:] = minv
    e = expm(aug * dt)
    ad, bd = e[:2 * l, :2 * l], e[:2 * l, 2 * l:]
    state = np.zeros(2 * l)
    out = np.zeros_like(np.asarray(force, float))
    for i, f in enumerate(force):
        out[i] = state[:l]
        state = ad @ state + bd @ f
    return out


def euler_target(m, b, k, force, dt):
    """The same target sampled as MuJoCo integrates (semi-implicit Euler): a_k from eq. 2,
    v_{k+1} = v_k + Δt a_k, x_{k+1} = x_k + Δt v_{k+1}."""
    minv = np.linalg.inv(m)
    x, v = np.zeros(m.shape[0]), np.zeros(m.shape[0])
    out = np.zeros_like(force)
    for i, f in enumerate(force):
        out[i] = x
        a = minv @ (f - b @ v - k @ x)
        v = v + dt * a
        x = x + dt * v
    return out


def external_force(force_world=(0.4, 0.2, 0.0), duration: float = 1.5) -> dict:
    """A constant world force on the last link at the tip point (xfrc_applied), end effector held
    (ee_trajectory = 1): dX against the target response of eq. 2, with and without the sub-task."""
    f = np.asarray(force_world, float)
    out = {}
    runs = {}
    for mode, name in ((0, "conventional"), (1, "multi_point")):
        load = Load(Point(site="tip"), "ee.force", lambda t: f)
        rec = planar_run(mode, duration=duration, trajectory=1, loads=[load], name=f"force{mode}")
        pol = ee_polar(rec)
        x0 = pol["x"][0]
        f_task = polar_force(pol["p"], np.tile(f[:2], (len(pol["p"]), 1)), rec["centre"])
        dx = pol["x"] - x0
        res, scale = eq2_residual(rec, np.tile(x0, (len(dx), 1)), 0 * dx, 0 * dx, f_task)
        cont = target_response(rec["Me"], rec["Be"], rec["Ke"], f_task, 1e-3)
        disc = euler_target(rec["Me"], rec["Be"], rec["Ke"], f_task, 1e-3)
        peak = np.abs(cont).max(0)
        runs[name] = dx
        out[name] = {
            "peak_deviation": peak.tolist(),
            "final_deviation": dx[-1].tolist(),
            "steady_state_F_over_K": (f_task[-1] / np.diag(rec["Ke"])).tolist(),
            "error_vs_continuous_target_rel": (np.abs(dx - cont).max(0) / peak).tolist(),
            "error_vs_sampled_target_rel": (np.abs(dx - disc).max(0) / peak).tolist(),
            "eq2_residual_rel_max": float(res.max() / scale),
            "fmu_dx_gap_max": float(np.abs(rec["out:ee.dx"] - dx).max()),
            "joint3_y_dev_max_m": float(np.abs(rec["pos"][:, 1, 1] - rec["pos"][0, 1, 1]).max()),
            "faults": sorted({int(x) for x in rec["out:fault"]}),
        }
    out["mode_gap_rel"] = (np.abs(runs["conventional"] - runs["multi_point"]).max(0) /
                           np.abs(runs["conventional"]).max(0)).tolist()
    out["force_world_N"] = f.tolist()
    return out


def external_force_joint_torque(force_world=(0.4, 0.2, 0.0), duration: float = 1.5) -> dict:
    """`external_force` (multi-point mode) with the force estimated from the joint torques instead
    of measured: dX at the end against F/K of eq. 2 and against the run with the force measured.
    The force starts at 0.1 s, after the tare window (10/K_W = 50 ms) in which the arm is free."""
    f = np.asarray(force_world, float)
    out = {}
    for sensed, name in ((False, "measured"), (True, "joint_torque")):
        load = Load(Point(site="tip"), "ee.force", lambda t: f if t >= 0.1 else np.zeros(3))
        rec = planar_run(1, duration=duration, trajectory=1, loads=[load], name=f"jt{int(sensed)}", joint_torque=sensed)
        pol = ee_polar(rec)
        f_task = polar_force(pol["p"], np.tile(f[:2], (len(pol["p"]), 1)), rec["centre"])
        dx = pol["x"] - pol["x"][0]
        out[name] = {"final_deviation": dx[-1].tolist(), "steady_state_F_over_K": (f_task[-1] / np.diag(rec["Ke"])).tolist(),
                     "faults": sorted({int(x) for x in rec["out:fault"]}), "status_bits": int(np.bitwise_or.reduce(
                         rec["out:status"].astype(int)))}
    m, j = np.array(out["measured"]["final_deviation"]), np.array(out["joint_torque"]["final_deviation"])
    out["gap_rel"] = (np.abs(j - m) / np.abs(m)).tolist()
    return out


# ---------------------------------------------------------------------------------------------
# acceleration sources
# ---------------------------------------------------------------------------------------------
def acceleration_sources(cutoffs=(400.0, 250.0, 200.0, 100.0)) -> list[dict]:
    """Section 5 (multi-point) with q̈ of eq. 16 from the model, from MuJoCo's qacc of the last
    step (the ddq input), or from filtered differentiation of q̇ at several cutoffs."""
    cases = [("model", 0, None), ("input (MuJoCo qacc, one step old)", 1, None)]
    cases += [(f"filtered {c:g} Hz", 2, c) for c in cutoffs]
    rows = []
    for label, source, cutoff in cases:
        rec = planar_run(1, source=source, cutoff=cutoff, name="acc")
        m = section5_metrics(rec)
        res, scale = eq14_residual(rec, 1, [[0.0, 1.0, 0.0]], rec["Mv"][1:, 1:], rec["Bv"][1:, 1:], rec["Kv"][1:, 1:])
        stable = (m["faults"] == [0] and m["saturated_steps"] == 0 and m["joint3_y_dev_max_m"] < 0.05
                  and bool(np.all(np.abs(rec["dq"][-1]) < 1.0)))
        rows.append({
            "source": label,
            "joint3_y_dev_max_m": m["joint3_y_dev_max_m"],
            "ee_error_max_m": m["ee_error_max_m"],
            "eq14_residual_rel_max": float(res.max() / scale),
            "eq2_residual_rel_max": m["eq2_residual_rel_max"],
            "saturated_steps": m["saturated_steps"],
            "faults": m["faults"],
            "stable": bool(stable),
        })
    return rows


# ---------------------------------------------------------------------------------------------
# Fig. 3 on planar6
# ---------------------------------------------------------------------------------------------
FIG3_Q0 = [0.4, 0.5, -0.4, 0.6, -0.5, 0.4]
FIG3_CASES = {
    "a_redundant": ([("j3", "link3", (0.0, 0.0, 0.0))], 1),
    "b_non_singular": ([("j3", "link3", (0.0, 0.0, 0.0)), ("j5", "link5", (0.0, 0.0, 0.0))], 2),
    "c_over_constrained": ([("j2", "link2", (0.0, 0.0, 0.0)), ("j4", "link4", (0.0, 0.0, 0.0)),
                            ("j5", "link5", (0.0, 0.0, 0.0))], 3),
    "d_singular": ([("p6", "link6", (0.15, 0.0, 0.0))], 4),
}


def fig3_config(identifier: str, points) -> str:
    """A planar6 FMU configuration: Cartesian (x, y) end-effector impedance, points held in x and y."""
    text = f'''model = "MultiPointImpedance"
identifier = "{identifier}"
urdf = "models/planar6.urdf"
mode = "multi_point"
control_period = 0.001
initial_posture = {list(FIG3_Q0)}
[end_effector]
frame = "tip"
[task]
coordinates = "cartesian"
directions = ["x", "y"]
[end_effector_impedance]
inertia = {{ diag = [1.0, 1.0] }}
damping = {{ diag = [10.0, 10.0] }}
stiffness = {{ diag = [100.0, 100.0] }}
[acceleration_source]
kind = "model"
[trajectory]
end_effector = {{ kind = "hold" }}
virtual_points = {{ kind = "hold" }}
'''
    for name, frame, off in points:
        text += f'''[[virtual_points]]
name = "{name}"
frame = "{frame}"
offset = {list(off)}
directions = ["x", "y"]
impedance = {{ inertia = {{ diag = [0.3, 0.3] }}, damping = {{ diag = [6.0, 6.0] }}, stiffness = {{ diag = [60.0, 60.0] }} }}
'''
    return text


def package(configs: dict[str, str], out_dir: Path) -> dict[str, Path]:
    """Writes the configurations and packages them (resources from the repository root)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    files = []
    for ident, text in configs.items():
        p = out_dir / f"{ident}.toml"
        p.write_text(text)
        files.append(str(p))
    # the packager built with the library in target/release (what build/fmus/ was packaged from);
    # without it, cargo builds both
    exe = paths.REPO_ROOT / "target" / "release" / "fmu-package"
    args = ["--no-md", "--out", str(out_dir), "--resources-root", str(paths.REPO_ROOT), *files]
    if exe.is_file() and (paths.REPO_ROOT / "target" / "release" / "libtandem.so").is_file():
        cmd = [str(exe), "--no-build", *args]
    else:
        cmd = ["cargo", "run", "--quiet", "--release", "--bin", "fmu-package", "--", *args]
    r = subprocess.run(cmd, cwd=paths.REPO_ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{r.stdout}\n{r.stderr}")
    return {ident: out_dir / f"{ident}.fmu" for ident in configs}


def fig3(out_dir: Path | None = None, steps: int = 600) -> dict:
    """The four cases of Fig. 3 on MuJoCo's planar6 through the FMU: the rank class output and the
    behaviour Theorem 1 predicts (eq. 2 exact in all four, eq. 14 exact only in (a) and (b)),
    under a constant push on the first virtual point and on the end effector."""
    tmp = None
    if out_dir is None:
        tmp = tempfile.TemporaryDirectory(prefix="tandem-fig3-")
        out_dir = Path(tmp.name)
    configs = {f"Fig3{k.split('_')[0].upper()}": fig3_config(f"Fig3{k.split('_')[0].upper()}", pts)
               for k, (pts, _) in FIG3_CASES.items()}
    fmus = package(configs, out_dir)
    out = {}
    f_vp, f_ee = np.array([1.0, -0.6, 0.0]), np.array([0.5, 0.3, 0.0])
    for (key, (pts, expected)), ident in zip(FIG3_CASES.items(), configs):
        fmu = make_fmu(fmus[ident], ident)
        plant = planar_plant("planar6", FIG3_Q0)
        points = [Point(body=frame, offset=off) for _, frame, off in pts]
        loads = [Load(Point(site="tip"), "ee.force", lambda t: f_ee),
                 Load(Point(body=pts[0][1], offset=pts[0][2]), f"vp.{pts[0][0]}.force", lambda t: f_vp)]
        try:
            rec = closed_loop(plant, fmu, steps * plant.dt, points=points, loads=loads, ee=Point(site="tip"))
            imp = [tuple(matrix_param(fmu, f"vp.{n}.{p}") for p in ("inertia", "damping", "stiffness"))
                   for n, _, _ in pts]
            me, be, ke = (matrix_param(fmu, f"ee.{p}") for p in ("inertia", "damping", "stiffness"))
        finally:
            fmu.free()
        # eq. 2 in (x, y) with MuJoCo's accelerations
        p, jac, jdq = rec["pos"][:, 0, :2], rec["jac"][:, 0, :2], rec["jdq"][:, 0, :2]
        v = np.einsum("kij,kj->ki", jac, rec["dq"])
        a = np.einsum("kij,kj->ki", jac, rec["qacc"]) + jdq
        terms = [a @ me.T, v @ be.T, (p - p[0]) @ ke.T, -np.tile(f_ee[:2], (len(p), 1))]
        eq2 = np.linalg.norm(sum(terms), axis=1).max() / sum(np.linalg.norm(t_, axis=1).max() for t_ in terms)
        # eq. 14 on every virtual point (the first one pushed)
        res_all, scale_all = [], 0.0
        for i, (mv, bv, kv) in enumerate(imp):
            rec["vforce"] = rec["forces"][:, 1] if i == 0 else None
            res, scale = eq14_residual(rec, 1 + i, [[1, 0, 0], [0, 1, 0]], mv, bv, kv)
            res_all.append(res)
            scale_all = max(scale_all, scale)
        rec.pop("vforce", None)
        eq14 = float(np.max(res_all) / scale_all)
        out[key] = {
            "expected_class": expected,
            "rank_classes": sorted({int(x) for x in rec["out:rank_class"]}),
            "jc_rank": sorted({int(x) for x in rec["out:jc_rank"]}),
            "eq2_residual_rel_max": float(eq2),
            "eq14_residual_rel_max": eq14,
            "max_abs_dq": float(np.abs(rec["dq"]).max()),
            "faults": sorted({int(x) for x in rec["out:fault"]}),
            "saturated_steps": int(rec["out:saturated"].sum()),
        }
    if tmp is not None:
        tmp.cleanup()
    return out


# ---------------------------------------------------------------------------------------------
# iiwa14: the elbow held in a plane
# ---------------------------------------------------------------------------------------------
def iiwa14(mode: int, duration: float = 3.5) -> dict:
    """iiwa14 (pose task at the flange, elbow held along world y): 0-1.5 s the flange moves 0.15 m
    along y (quintic, orientation held), 1.5-2.0 s a 5 N push on the flange along z, 2.5-3.0 s a
    10 N push on the elbow along y, then rest."""
    fmu = make_fmu(IIWA_FMU, f"iiwa{mode}", {"mode": mode, "ee_trajectory": 0})
    plant = ArmPlant()
    plant.set_q(fmu.start("q"))
    pos0, rot0 = plant.site_pose("iiwa_link_ee")
    w0 = rotation_log(rot0)
    zero6 = np.zeros(6)

    def desired(t):
        if t >= 1.5:
            return {"ee.x_d": np.r_[pos0 + [0, 0.15, 0], w0], "ee.dx_d": zero6, "ee.ddx_d": zero6}
        s, ds, dds = (float(x) for x in quintic(t, 1.5))
        return {"ee.x_d": np.r_[pos0 + [0, 0.15 * s, 0], w0], "ee.dx_d": np.r_[0, 0.15 * ds, 0, 0, 0, 0],
                "ee.ddx_d": np.r_[0, 0.15 * dds, 0, 0, 0, 0]}

    zero = np.zeros(3)
    ee_push = lambda t: np.array([0.0, 0.0, 5.0]) if 1.5 <= t < 2.0 else zero  # noqa: E731
    elbow_push = lambda t: np.array([0.0, 10.0, 0.0]) if 2.5 <= t < 3.0 else zero  # noqa: E731
    loads = [Load(Point(site="iiwa_link_ee"), "ee.force", ee_push),
             Load(Point(site="iiwa_link_4"), "vp.elbow.force", elbow_push)]
    try:
        rec = closed_loop(plant, fmu, duration, points=[Point(site="iiwa_link_4")], loads=loads,
                          extra_inputs=desired, ee=Point(site="iiwa_link_ee"))
    finally:
        fmu.free()
    return rec


def iiwa14_case() -> dict:
    """The spatial case under both modes: the elbow in its plane, the flange's impedance."""
    runs = {name: iiwa14(mode) for mode, name in ((0, "conventional"), (1, "multi_point"))}
    out = {}
    t = runs["multi_point"]["t"]
    motion, ee_push, elbow_push = t < 1.5, (t >= 1.5) & (t < 2.5), (t >= 2.5) & (t < 3.0)
    for name, rec in runs.items():
        y = rec["pos"][:, 1, 1] - rec["pos"][0, 1, 1]
        dx = rec["out:ee.dx"]
        out[name] = {
            "elbow_y_dev_motion_max_m": float(np.abs(y[motion]).max()),
            "elbow_y_dev_elbow_push_max_m": float(np.abs(y[elbow_push]).max()),
            "flange_dev_motion_max_m": float(np.linalg.norm(dx[motion, :3], axis=1).max()),
            "flange_dev_flange_push_max_m": float(np.abs(dx[ee_push, 2]).max()),
            "flange_dev_elbow_push_max_m": float(np.linalg.norm(dx[elbow_push, :3], axis=1).max()),
            "orientation_dev_max_rad": float(np.linalg.norm(dx[:, 3:], axis=1).max()),
            "final_speed_rad_s": float(np.abs(rec["dq"][-1]).max()),
            "rank_classes": sorted({int(x) for x in rec["out:rank_class"]}),
            "faults": sorted({int(x) for x in rec["out:fault"]}),
            "saturated_steps": int(rec["out:saturated"].sum()),
        }
    # the flange's response to its own 5 N push (z row), both modes and against eq. 2
    # (2 kg, 60 N s/m, 600 N/m), each relative to the deviation just before the push
    k0 = int(np.flatnonzero(ee_push)[0])
    resp = {n: r["out:ee.dx"][ee_push, 2] - r["out:ee.dx"][k0 - 1, 2] for n, r in runs.items()}
    fz = np.where(t[ee_push] < 2.0, 5.0, 0.0)[:, None]
    tgt = target_response(np.array([[2.0]]), np.array([[60.0]]), np.array([[600.0]]), fz, 1e-3)[:, 0]
    peak = np.abs(tgt).max()
    out["flange_push_peak_target_m"] = float(peak)
    out["flange_push_mode_gap_rel"] = float(np.abs(resp["conventional"] - resp["multi_point"]).max() / peak)
    out["flange_push_vs_eq2_rel"] = {n: float(np.abs(r - tgt).max() / peak) for n, r in resp.items()}
    out["flange_motion_dev_mode_gap_m"] = float(np.abs(runs["conventional"]["out:ee.dx"][motion]
                                                       - runs["multi_point"]["out:ee.dx"][motion]).max())
    return out


# ---------------------------------------------------------------------------------------------
# summary
# ---------------------------------------------------------------------------------------------
def _plain(x):
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items() if not k.startswith("_")}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    return x


def write_summary(section: str, data, path: Path = REPORT_DIR / "summary.json") -> Path:
    """Merges `data` under `section` into summary.json (other sections are kept)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    summary = json.loads(path.read_text()) if path.exists() else {}
    summary[section] = _plain(data)
    summary["_reproduce"] = "scripts/reproduce-multipoint (or pytest tests/python/test_multipoint_mujoco.py)"
    path.write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    return path


def acceleration_table(rows: list[dict]) -> str:
    """The acceleration-source rows as a markdown table."""
    lines = ["| q̈ source (eq. 16) | joint-3 y dev. max | EE error max | eq. 14 residual (rel.) | stable |",
             "| --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| {r['source']} | {r['joint3_y_dev_max_m'] * 1e3:.4g} mm | {r['ee_error_max_m'] * 1e3:.4g} mm | "
                     f"{r['eq14_residual_rel_max']:.2e} | {'yes' if r['stable'] else 'no'} |")
    return "\n".join(lines)


def reproduce() -> dict:
    """Every scenario; writes summary.json and the PNGs; returns the summary."""
    results = {}
    s5 = section5()
    runs = s5.pop("_runs")
    results["section5"] = s5
    results["section5_rk4_integrator"] = integrator_check()
    results["null_space"] = {"instantaneous": s5["null_space"], "closed_loop": null_space_closed_loop(runs)}
    results["external_force"] = external_force()
    results["acceleration_sources"] = acceleration_sources()
    results["fig3_planar6"] = fig3()
    results["iiwa14"] = iiwa14_case()
    for k, v in results.items():
        write_summary(k, v)
    (REPORT_DIR / "acceleration_sources.md").write_text(acceleration_table(results["acceleration_sources"]) + "\n")
    return results
