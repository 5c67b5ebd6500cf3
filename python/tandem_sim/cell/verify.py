"""`verify`: the scenario suite of a cell, co-simulated on MuJoCo through the cell's controller FMU.
Each scenario compares a MuJoCo measurement with an analytic prediction and a stated tolerance:

- free_space: a quintic move (up by a tenth of the arms' mean reach, capped at 0.1 m, and 10° about
  the vertical); the final pose error, predicted 0, within 0.01 mm and 0.01°;
- grasp_error: the controller's stick of arm 1 is 5 mm too long; with the internal-force impedance
  (eqs. 26-27) the steady internal force of arm 1 is K_pI Δ (N−1)/N (the N internal forces sum to
  zero and the arms hold one rigid object), within 5 %; without it (positional) the inner loops'
  stiffness alone bounds it (reported, with the ratio);
- contact (cells with a surface): the object pushed 2 cm beyond the surface; the steady force is
  eq. 22 in series with the surface, K_pe K_s/(K_pe + K_s) δ, within 1 %;
- external_wrench: a force step then a moment step on the object; the static displacements are
  F/K_pe and M/K_ε within 1 %, and the responses follow the second-order target (eqs. 22-23)
  within 15 % of the static value;
- large_rotation: a turn about the vertical, the largest of 120°, 90°, 60°, 45°, 30°, 20° that every arm
  follows from home (damped least squares continued along the turn, σ_min(J) ≥ 0.12, 0.1 rad from the limits); final pose error within 0.01 mm
  and 0.01°;
- mass ±10 %: the plant's object 10 % heavier and lighter than the controller's model; the object
  settles Δm |g| / K_pe lower or higher, within 5 %.
- perturbed_plant: the plant's links ±10 % (seeded) and joint friction, the controller's model
  unchanged, the disturbance observer on: holding home, the static pose error within 0.05 mm and
  0.01°, the steady internal force within 1 N; the contact force within 2 % of eq. 22; the same
  runs with the observer off reported beside them.
- joint_torque_sensing (cells with a surface): the wrist sensors removed, every arm's wrench from its
  joint torques; the contact force within 0.1 % of eq. 22 on the exact plant, within 5 % on the
  perturbed one (its ripple reported).
Every scenario also fails on a non-OK FMI status, a fault bit, or saturated torques.
"""

from __future__ import annotations

import html
import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..ik import rotation_log  # noqa: E402
from ..scenarios.multiarm import segments, step_response  # noqa: E402
from ..urdf import rotation_from_rpy  # noqa: E402
from .build import build, home  # noqa: E402
from .geometry import cell_geometry  # noqa: E402
from .loop import CellPlant, controller, run  # noqa: E402
from .solve import _ArmKinematics  # noqa: E402
from .spec import CellError  # noqa: E402

STICK_ERROR = 0.005
# status bits that fail a scenario: fault active, bad state/wrench/trajectory, torque saturated,
# sensor frozen, numerical failure, bad input shape
BAD_BITS = 1 | 2 | 4 | 8 | 16 | 64 | 256 | 512 | 2048


class Scenario:
    def __init__(self, name: str):
        self.name = name
        self.checks: list[dict] = []
        self.notes: list[str] = []
        self.plot: str | None = None
        # measured figures without a prediction (a measurement scenario)
        self.figures: dict = {}
        # figures of the same runs without a feature under test (reported beside the checks)
        self.baseline: dict = {}

    def check(self, figure: str, value: float, prediction: float, tolerance: float, *, relative: bool, unit: str):
        err = abs(value / prediction - 1.0) if relative else abs(value - prediction)
        self.checks.append({"figure": figure, "value": float(value), "prediction": float(prediction),
                            "tolerance": float(tolerance), "relative": relative, "unit": unit,
                            "error": float(err), "passed": bool(err <= tolerance)})

    def health(self, rec: dict, label: str):
        bits = int(np.bitwise_or.reduce(rec["status"]))
        non_ok = int(np.count_nonzero(rec["fmi_status"]))
        self.checks.append({"figure": f"{label}: FMI status not OK (steps)", "value": non_ok, "prediction": 0,
                            "tolerance": 0, "relative": False, "unit": "", "error": non_ok, "passed": non_ok == 0})
        self.checks.append({"figure": f"{label}: status bits", "value": bits, "prediction": 0, "tolerance": 0,
                            "relative": False, "unit": "", "error": bits & BAD_BITS, "passed": (bits & BAD_BITS) == 0})
        self.notes.append(f"{label}: peak torque {100 * rec['tau_ratio'].max():.0f} % of effort")

    def result(self) -> dict:
        # a measurement (figures, no prediction) neither passes nor fails: "passed" is None
        passed = None if self.figures else all(c["passed"] for c in self.checks)
        main = self.checks[0] if self.checks else None
        summary = "; ".join(f"{c['figure']} = {c['value']:.6g}{c['unit']} (prediction {c['prediction']:.6g}, "
                            f"{'rel. ' if c['relative'] else ''}error {c['error']:.3g} <= {c['tolerance']:g})"
                            for c in self.checks if "status" not in c["figure"]) or "; ".join(self.notes)
        return {"name": self.name, "passed": passed, "figure": main and main["value"], "measured": self.figures,
                "baseline": self.baseline,
                "prediction": main and main["prediction"], "tolerance": main and main["tolerance"],
                "checks": self.checks, "notes": self.notes, "plot": self.plot, "summary": summary}


def _pose_error(rec, pos_goal, rot_goal) -> tuple[float, float]:
    pos, rot = rec["pos"][-1], rec["rot"][-1]
    return float(np.linalg.norm(pos - pos_goal)), float(np.degrees(np.linalg.norm(rotation_log(rot_goal @ rot.T))))


class Context:
    def __init__(self, built: dict):
        self.built = built
        self.h = built["home"]
        self.cell = self.h.cell
        self.dt = self.cell.control_period
        self.out = built["dir"]
        self.negate = [a.convention == "object_on_flange" for a in self.cell.arms]
        self.n = len(self.cell.arms)

    def plant(self, surface: bool = False) -> CellPlant:
        p = CellPlant(self.built["scene"], self.negate)
        if p.has_plate and not surface:
            # the surface out of the way: the plate's slide far beyond the object
            p.data.qpos[p._plate_q] = 1.0
            p.model.jnt_stiffness[p.model.dof_jntid[p._plate_v]] = 0.0
            p.set_state()
        return p

    def fmu(self, plant: CellPlant, params: dict | None = None):
        return controller(self.built["controller"], plant, params)

    def save(self, fig, name: str) -> str:
        path = self.out / f"{name}.png"
        fig.tight_layout()
        fig.savefig(path, dpi=90)
        plt.close(fig)
        return path.name


def stiffness(fmu, name: str) -> np.ndarray:
    g = fmu.get(f"object_impedance.{name}.principal")
    u = fmu.get(f"object_impedance.{name}.axes").reshape(3, 3)
    return u.T @ np.diag(g) @ u


def free_space(c: Context) -> Scenario:
    s = Scenario("free_space")
    reach = np.mean([np.linalg.norm(a.base_xyz - c.cell.object.xyz) for a in c.cell.arms])
    lift = min(0.1, 0.1 * reach)
    turn = math.radians(10.0)
    p = c.plant()
    pos0, rot0 = p.object_pose()
    fmu = c.fmu(p, {"trajectory.use_builtin": True, "trajectory.start_time": 0.2,
                    **segments(([0.0, 0.0, lift], [0.0, 0.0, turn], 1.5))})
    rec = run(p, fmu, 4.0, c.dt)
    fmu.free()
    goal_pos, goal_rot = pos0 + [0.0, 0.0, lift], rotation_from_rpy((0.0, 0.0, turn)) @ rot0
    e_p, e_r = _pose_error(rec, goal_pos, goal_rot)
    s.check("final position error", e_p * 1e3, 0.0, 0.01, relative=False, unit=" mm")
    s.check("final orientation error", e_r, 0.0, 0.01, relative=False, unit=" deg")
    s.health(rec, "move")
    s.notes.append(f"move: {lift * 1e3:.0f} mm up and 10 deg about z in 1.5 s")
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(rec["t"], (rec["pos"][:, 2] - pos0[2]) * 1e3, label="MuJoCo object z − z0")
    ax.axhline(lift * 1e3, color="k", ls="--", lw=1, label="goal")
    ax.set(xlabel="t (s)", ylabel="mm", title=f"free space ({c.cell.name})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    s.plot = c.save(fig, "free_space")
    return s


def _internal_force_arm1(p: CellPlant) -> np.ndarray:
    """f_1 − Σ f_k / N from the wrist sensors, world (3): arm 1's internal force (equal shares)."""
    f = [p.sensor_rotation(k) @ (p.reading(k)[:3] * p.sign[k]) for k in range(p.n_arms)]
    return f[0] - sum(f) / p.n_arms


def grasp_error(c: Context) -> Scenario:
    s = Scenario("grasp_error")
    stick = c.h.geo.grasps[0].stick
    u = stick / np.linalg.norm(stick)
    series = {}
    for mode in ("internal_impedance", "positional"):
        p = c.plant()
        fmu = c.fmu(p, {"mode": {"positional": 0, "internal_impedance": 2}[mode], "arm1.stick": list(stick + STICK_ERROR * u)})
        k_pi = float(np.mean(fmu.get("internal_impedance.stiffness_p.principal")))
        forces = []
        rec = run(p, fmu, 2.0, c.dt, on_step=lambda i, t, pl: forces.append(np.linalg.norm(_internal_force_arm1(pl))))
        fmu.free()
        f = np.array(forces)
        series[mode] = (rec["t"], f)
        steady = float(f[-200:].mean())
        if mode == "internal_impedance":
            pred = k_pi * STICK_ERROR * (c.n - 1) / c.n
            s.check("steady internal force, internal impedance", steady, pred, 0.05, relative=True, unit=" N")
            with_imp = steady
        else:
            s.notes.append(f"positional (no internal impedance): steady internal force {steady:.2f} N, "
                           f"{steady / with_imp:.1f} x the impedance's")
        s.health(rec, mode)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for mode, (t, f) in series.items():
        ax.semilogy(t, np.maximum(f, 1e-3), label=mode)
    ax.axhline(s.checks[0]["prediction"], color="k", ls="--", lw=1, label="K_pI Δ (N−1)/N")
    ax.set(xlabel="t (s)", ylabel="|f_I1| (N, MuJoCo sensors)", title=f"stick of arm 1 5 mm too long ({c.cell.name})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    s.plot = c.save(fig, "grasp_error")
    return s


def contact(c: Context) -> Scenario:
    s = Scenario("contact")
    surf = c.h.geo.surface
    steady, pred, rec = _contact_run(c, perturb=False)
    force = -rec["plate_force"]
    s.check("steady contact force", steady, pred, 0.01, relative=True, unit=" N")
    s.health(rec, "push")
    s.notes.append(f"desired face 20 mm beyond the surface; surface {surf.stiffness:g} N/m; "
                   f"ripple {np.ptp(force[-500:]):.3f} N")
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(rec["t"], force, label="MuJoCo plate force")
    ax.axhline(pred, color="k", ls="--", lw=1, label="eq. 22 in series with the surface")
    ax.set(xlabel="t (s)", ylabel="N", title=f"contact ({c.cell.name})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    s.plot = c.save(fig, "contact")
    return s


def external_wrench(c: Context) -> Scenario:
    s = Scenario("external_wrench")
    p = c.plant()
    fmu = c.fmu(p, {"mode": 1})
    o = c.cell.object
    r_o = o.rotation
    k_p = stiffness(fmu, "stiffness_p")
    # the rotational impedance is referred to the object (reference) frame: to the world
    k_e = r_o @ stiffness(fmu, "stiffness_eps") @ r_o.T
    m_t = float(fmu.get("object_impedance.alpha_p")) * o.mass
    d_p = fmu.get("object_impedance.damping_p").reshape(3, 3)
    d_e = r_o @ fmu.get("object_impedance.damping_eps").reshape(3, 3) @ r_o.T
    j_t = float(fmu.get("object_impedance.alpha_eps")) * (o.rotation @ o.inertia @ o.rotation.T)
    force = 0.5 * o.mass * float(np.linalg.norm(c.cell.gravity))
    moment = 0.05 * float(k_e[2, 2])
    on, length, gap = 0.3, 2.0, 0.3
    t_f0, t_f1, t_m0 = on, on + length, on + length + gap
    t_m1 = t_m0 + length

    def disturb(i, t, pl):
        w = np.zeros(6)
        if t_f0 <= t < t_f1:
            w[1] = force
        if t_m0 <= t < t_m1:
            w[5] = moment
        pl.apply_wrench("object", w)

    rec = run(p, fmu, t_m1 + 0.3, c.dt, on_step=disturb)
    fmu.free()
    t = rec["t"]
    # the wrench set after step i acts over [t_i + dt, ...]
    i0 = int(round((t_f0 - 0.05) / c.dt))
    y = rec["pos"][:, 1] - rec["pos"][i0, 1]
    r0 = rec["rot"][int(round((t_m0 - 0.05) / c.dt))]
    yaw = np.array([rotation_log(r @ r0.T)[2] for r in rec["rot"]])
    on_f = (t >= t_f1 - 0.1) & (t < t_f1)
    on_m = (t >= t_m1 - 0.1) & (t < t_m1)
    static_f, static_m = force / float(k_p[1, 1]), moment / float(k_e[2, 2])
    s.check("static displacement", float(y[on_f].mean()) * 1e3, static_f * 1e3, 0.01, relative=True, unit=" mm")
    s.check("static rotation", math.degrees(float(yaw[on_m].mean())), math.degrees(static_m), 0.01, relative=True, unit=" deg")
    y_model = force * (step_response(m_t, d_p[1, 1], k_p[1, 1], t - t_f0 - c.dt)
                       - step_response(m_t, d_p[1, 1], k_p[1, 1], t - t_f1 - c.dt))
    yaw_model = moment * (step_response(j_t[2, 2], d_e[2, 2], k_e[2, 2], t - t_m0 - c.dt)
                          - step_response(j_t[2, 2], d_e[2, 2], k_e[2, 2], t - t_m1 - c.dt))
    dev_f = float(np.abs(y - y_model)[(t >= t_f0) & (t < t_m0)].max() / static_f)
    dev_m = float(np.abs(yaw - yaw_model)[t >= t_m0].max() / static_m)
    s.check("translation response vs second-order target (max deviation / static)", dev_f, 0.0, 0.15, relative=False, unit="")
    s.check("rotation response vs second-order target (max deviation / static)", dev_m, 0.0, 0.15, relative=False, unit="")
    s.health(rec, "wrench")
    s.notes.append(f"{force:.2f} N along y, then {moment:.3f} N m about z; K_pe = {k_p[1, 1]:.1f} N/m, K_eps,z = {k_e[2, 2]:.2f} N m/rad")
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    axes[0].plot(t, y * 1e3, label="MuJoCo")
    axes[0].plot(t, y_model * 1e3, "k--", lw=1, label="target impedance")
    axes[0].set_ylabel("Δy (mm)")
    axes[1].plot(t, np.degrees(yaw), label="MuJoCo")
    axes[1].plot(t, np.degrees(yaw_model), "k--", lw=1, label="target impedance")
    axes[1].set(ylabel="Δyaw (deg)", xlabel="t (s)")
    axes[0].set_title(f"external wrench ({c.cell.name})")
    for ax in axes:
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    s.plot = c.save(fig, "external_wrench")
    return s


def _reachable_turn(c: Context) -> float:
    """The largest turn about the vertical that every arm follows from its home posture (damped
    least squares continued in 5° steps, pulled towards home in the null space as the controller's
    posture task pulls) with
    σ_min(J) 20 % above the controller's damping threshold and 0.1 rad from every joint limit, rad."""
    import copy

    sigma_floor = 0.12  # the controller starts damping at 0.1; its own path differs from this one
    kins = [_ArmKinematics(c.h.geo, k) for k in range(c.n)]
    for deg in (120.0, 90.0, 60.0, 45.0, 30.0, 20.0):
        ok = True
        qs = [q.copy() for q in c.h.q0]
        for a in np.arange(5.0, deg + 1e-9, 5.0):
            cell = copy.deepcopy(c.cell)
            cell.object.rpy = _rpy(rotation_from_rpy((0.0, 0.0, math.radians(a))) @ cell.object.rotation)
            geo = cell_geometry(cell, c.h.geo.robots)
            for k, kin in enumerate(kins):
                qs[k], residual = kin.project(qs[k], geo.flange_target(k))
                for _ in range(5):  # the posture task's pull towards home, in the null space of J
                    j = kin.jac(qs[k])
                    null = np.eye(kin.n) - np.linalg.pinv(j) @ j
                    qs[k], residual = kin.project(qs[k] + 0.5 * null @ (c.h.q0[k] - qs[k]), geo.flange_target(k))
                post = kin.posture(qs[k])
                if residual > 1e-8 or post.sigma[-1] < sigma_floor or np.min(post.margin) < 0.1:
                    ok = False
                    break
            if not ok:
                break
        if ok:
            return math.radians(deg)
    return 0.0


def _rpy(r):
    from .geometry import rpy_from_rotation

    return rpy_from_rotation(r)


def large_rotation(c: Context) -> Scenario:
    s = Scenario("large_rotation")
    angle = _reachable_turn(c)
    if angle == 0.0:
        s.notes.append("no turn of 20 deg or more about the vertical is reachable by every arm")
        s.checks.append({"figure": "reachable turn", "value": 0, "prediction": 30, "tolerance": 0, "relative": False,
                         "unit": " deg", "error": 30, "passed": False})
        return s
    tried = []
    while True:
        p = c.plant()
        pos0, rot0 = p.object_pose()
        fmu = c.fmu(p, {"trajectory.use_builtin": True, "trajectory.start_time": 0.2,
                        **segments(([0.0, 0.0, 0.0], [0.0, 0.0, angle], 3.0))})
        rec = run(p, fmu, 5.0, c.dt, outputs=[f"arm{k + 1}.sigma_min" for k in range(c.n)])
        fmu.free()
        # the controller's own path may pass closer to a singularity than the kinematic one:
        # a turn on which it damps (status bit 32) is halved, down to 20 deg
        if not np.any(rec["status"] & 32) or angle <= math.radians(20.0) + 1e-9:
            break
        tried.append(f"{math.degrees(angle):.0f} deg (damped near a singularity)")
        angle = max(angle / 2, math.radians(20.0))
    if tried:
        s.notes.append("turns tried first: " + ", ".join(tried))
    e_p, e_r = _pose_error(rec, pos0, rotation_from_rpy((0.0, 0.0, angle)) @ rot0)
    s.check("final position error", e_p * 1e3, 0.0, 0.01, relative=False, unit=" mm")
    s.check("final orientation error", e_r, 0.0, 0.01, relative=False, unit=" deg")
    s.health(rec, "turn")
    sig = min(float(rec[f"arm{k + 1}.sigma_min"].min()) for k in range(c.n))
    s.notes.append(f"turn {math.degrees(angle):.0f} deg about z in 3 s; smallest sigma_min on the way {sig:.3f}")
    yaw = np.degrees([rotation_log(r @ rot0.T)[2] for r in rec["rot"]])
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(rec["t"], yaw, label="MuJoCo object yaw")
    ax.axhline(math.degrees(angle), color="k", ls="--", lw=1, label="goal")
    ax.set(xlabel="t (s)", ylabel="deg", title=f"large rotation ({c.cell.name})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    s.plot = c.save(fig, "large_rotation")
    return s


def mass_error(c: Context) -> Scenario:
    s = Scenario("mass_error")
    fig, ax = plt.subplots(figsize=(7, 3.5))
    g = float(np.linalg.norm(c.cell.gravity))
    for scale in (1.1, 0.9):
        p = c.plant()
        # mass and inertia scaled in place (mj_setConst would recompute the welds at qpos0)
        i = p.object_id
        p.model.body_mass[i] *= scale
        p.model.body_inertia[i] *= scale
        p.set_state()
        z0 = p.object_pose()[0][2]
        fmu = c.fmu(p, {"mode": 1})
        k_z = float(stiffness(fmu, "stiffness_p")[2, 2])
        rec = run(p, fmu, 2.5, c.dt)
        fmu.free()
        dz = float(rec["pos"][-300:, 2].mean() - z0)
        pred = -(scale - 1.0) * c.cell.object.mass * g / k_z
        s.check(f"static sag, mass x{scale:g}", dz * 1e3, pred * 1e3, 0.05, relative=True, unit=" mm")
        s.health(rec, f"mass x{scale:g}")
        ax.plot(rec["t"], (rec["pos"][:, 2] - z0) * 1e3, label=f"mass x{scale:g}")
        ax.axhline(pred * 1e3, color="k", ls="--", lw=1)
    ax.set(xlabel="t (s)", ylabel="Δz (mm)", title=f"object mass ±10 % in the plant only ({c.cell.name})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    s.plot = c.save(fig, "mass_error")
    return s


# the plant perturbation of `perturbed_plant` and what the observer must hold under it
PERTURB_SEED = 17
PERTURBED_POSITION_MM = 0.05
PERTURBED_ORIENTATION_DEG = 0.01
PERTURBED_INTERNAL_N = 1.0
PERTURBED_CONTACT_REL = 0.02


def _contact_run(c: Context, perturb: bool, params: dict | None = None, wrist: bool = True) -> tuple[float, float, dict]:
    """The contact push (see `contact`): (steady plate force, eq. 22 in series with the surface, record);
    `wrist` False removes the wrist sensors (NaN readings)."""
    surf = c.h.geo.surface
    depth = 0.02
    p = c.plant(surface=True)
    p.wrist = wrist
    if perturb:
        p.perturb(seed=PERTURB_SEED)
    push = surf.normal * (c.cell.surface.gap + depth)
    fmu = c.fmu(p, {"mode": 1, "trajectory.use_builtin": True, "trajectory.start_time": 0.2,
                    **segments((list(push), [0.0, 0.0, 0.0], 1.5)), **(params or {})})
    k_e = float(surf.normal @ stiffness(fmu, "stiffness_p") @ surf.normal)
    rec = run(p, fmu, 3.5, c.dt)
    fmu.free()
    k_s = surf.stiffness
    return float(-rec["plate_force"][-500:].mean()), k_e * k_s / (k_e + k_s) * depth, rec


def perturbed_plant(c: Context) -> Scenario:
    """The plant's arm links ±10 % in mass and inertia (seeded) with joint friction (0.5 N m s/rad
    viscous, 0.5 N m Coulomb), the controller's model unchanged, the disturbance observer on (d̂ of
    eq. 8 at the configured bandwidth): holding home, the static object pose error within 0.05 mm
    and 0.01° and the steady internal force of arm 1 within 1 N; with a surface, the contact force
    within 2 % of eq. 22 in series with the surface. The same runs with the observer off are
    reported beside them (`baseline`), not judged."""
    s = Scenario("perturbed_plant")
    goal = (c.cell.object.xyz, c.cell.object.rotation)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for on in (True, False):
        label = "observer on" if on else "observer off"
        p = c.plant()
        factors = p.perturb(seed=PERTURB_SEED)
        fmu = c.fmu(p, None if on else {"observer.bandwidth": 0.0})
        forces = []
        rec = run(p, fmu, 3.0, c.dt, on_step=lambda i, t, pl: forces.append(np.linalg.norm(_internal_force_arm1(pl))))
        fmu.free()
        e_p, e_r = _pose_error(rec, *goal)
        f_int = float(np.mean(forces[-300:]))
        ax.plot(rec["t"], np.linalg.norm(rec["pos"] - goal[0], axis=1) * 1e3, label=f"position error, {label}")
        if on:
            s.check("static position error, observer on", e_p * 1e3, 0.0, PERTURBED_POSITION_MM, relative=False, unit=" mm")
            s.check("static orientation error, observer on", e_r, 0.0, PERTURBED_ORIENTATION_DEG, relative=False,
                    unit=" deg")
            s.check("steady internal force, observer on", f_int, 0.0, PERTURBED_INTERNAL_N, relative=False, unit=" N")
            s.health(rec, "hold, observer on")
            s.notes.append(f"link factors {min(factors.values()):.3f}..{max(factors.values()):.3f} (seed {PERTURB_SEED})")
        else:
            bits = int(np.bitwise_or.reduce(rec["status"]))
            peak = float(np.max(np.linalg.norm(rec["pos"] - goal[0], axis=1)))
            s.baseline.update({"static_position_error_mm": e_p * 1e3, "static_orientation_error_deg": e_r,
                               "peak_position_error_mm": peak * 1e3, "steady_internal_force_N": f_int,
                               "status_bits": bits})
            s.notes.append(f"observer off: pose error at the end {e_p * 1e3:.3f} mm, {e_r:.4f} deg (peak {peak * 1e3:.2f} mm); internal "
                           f"force {f_int:.2f} N; status bits {bits}")
    if c.h.geo.surface is not None:
        steady, pred, rec = _contact_run(c, perturb=True)
        s.check("steady contact force, observer on", steady, pred, PERTURBED_CONTACT_REL, relative=True, unit=" N")
        s.health(rec, "push, observer on")
        off, _, _ = _contact_run(c, perturb=True, params={"observer.bandwidth": 0.0})
        s.baseline["steady_contact_force_N"] = off
        s.notes.append(f"observer off: steady contact force {off:.3f} N against eq. 22's {pred:.3f} N")
    ax.set(xlabel="t (s)", ylabel="mm", yscale="log", title=f"perturbed plant, holding home ({c.cell.name})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    s.plot = c.save(fig, "perturbed_plant")
    return s


# joint-torque sensing: the contact force against eq. 22 on the exact and on the perturbed plant
JOINT_TORQUE_EXACT_REL = 0.001
JOINT_TORQUE_PERTURBED_REL = 0.05


def joint_torque_sensing(c: Context) -> Scenario:
    """Every arm's wrench from its joint torque sensors (`armK.sensing.source` = 1: the external-torque
    observer and J^T's damped least-squares inverse), the wrist sensors removed (their inputs NaN).
    The contact push: on the exact plant the steady force within 0.1 % of eq. 22 in series with the
    surface, on the perturbed plant of `perturbed_plant` within 5 %. Joint torques cannot tell a
    link-mass error from a wrench: the ripple it leaves with friction is reported, not judged."""
    s = Scenario("joint_torque_sensing")
    jt = {f"arm{k + 1}.sensing.source": 1 for k in range(c.n)}
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for perturb, tol in ((False, JOINT_TORQUE_EXACT_REL), (True, JOINT_TORQUE_PERTURBED_REL)):
        label = "perturbed plant" if perturb else "exact plant"
        steady, pred, rec = _contact_run(c, perturb, jt, wrist=False)
        force = -rec["plate_force"]
        s.check(f"steady contact force, {label}", steady, pred, tol, relative=True, unit=" N")
        s.health(rec, f"push, {label}")
        ripple = float(np.ptp(force[-500:]))
        s.baseline[f"ripple_{'perturbed' if perturb else 'exact'}_N"] = ripple
        s.notes.append(f"{label}: steady {steady:.4f} N against eq. 22's {pred:.4f} N, ripple of the last 0.5 s {ripple:.3f} N")
        ax.plot(rec["t"], force, label=f"MuJoCo plate force, {label}")
        if perturb:
            ax.axhline(pred, color="k", ls="--", lw=1, label="eq. 22 in series with the surface")
            # what the tare of the link-model error does: the same push without it, reported
            off, _, _ = _contact_run(c, True, {**jt, "sensing.joint_torque_tare": False}, wrist=False)
            s.baseline["steady_contact_force_no_tare_N"] = off
            s.notes.append(f"perturbed plant without the tare: steady {off:.4f} N ({(off / pred - 1) * 100:+.2f} %)")
    ax.set(xlabel="t (s)", ylabel="N", title=f"joint-torque sensing, no wrist sensors ({c.cell.name})")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    s.plot = c.save(fig, "joint_torque_sensing")
    return s


SCENARIOS = {"free_space": free_space, "grasp_error": grasp_error, "contact": contact,
             "external_wrench": external_wrench, "large_rotation": large_rotation, "mass_error": mass_error,
             "perturbed_plant": perturbed_plant, "joint_torque_sensing": joint_torque_sensing}


def write_report(c: Context, results: list[dict]) -> dict:
    report = {"cell": c.cell.name, "cell_file": str(c.cell.path),
              "passed": all(r["passed"] for r in results if r["passed"] is not None),
              "arms": [{"name": a.name, "urdf": a.urdf.name, "q0": q.tolist(), "sigma_min": float(p.sigma[-1])}
                       for a, q, p in zip(c.cell.arms, c.h.q0, c.h.postures)],
              "scenarios": results, "dir": str(c.out)}
    (c.out / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    rows = []
    for r in results:
        checks = "".join(f"<li>{'✔' if k['passed'] else '✘'} {html.escape(k['figure'])}: {k['value']:.6g}{html.escape(k['unit'])} "
                         f"(prediction {k['prediction']:.6g}, tolerance {k['tolerance']:g}{' relative' if k['relative'] else ''})</li>"
                         for k in r["checks"])
        notes = "".join(f"<li>{html.escape(n)}</li>" for n in r["notes"])
        img = f'<img src="{r["plot"]}" width="640">' if r["plot"] else ""
        verdict = "MEASURED" if r["passed"] is None else "PASS" if r["passed"] else "FAIL"
        rows.append(f"<h2>{verdict}: {r['name']}</h2><ul>{checks}{notes}</ul>{img}")
    (c.out / "report.html").write_text(
        f"<!doctype html><html><head><meta charset='utf-8'><title>{c.cell.name}</title></head><body>"
        f"<h1>Cell {html.escape(c.cell.name)}: {'passed' if report['passed'] else 'FAILED'}</h1>{''.join(rows)}</body></html>\n")
    return report


def verify(cell_path: str | Path, only: list[str] | None = None) -> dict:
    """Builds the cell, runs its scenarios and writes build/cells/<name>/report.{json,html} and PNGs."""
    built = build(cell_path, home(cell_path))
    c = Context(built)
    results = []
    for name, fn in SCENARIOS.items():
        if only and name not in only:
            continue
        if name in ("contact", "joint_torque_sensing") and c.h.geo.surface is None:
            continue
        results.append(fn(c).result())
    return write_report(c, results)
