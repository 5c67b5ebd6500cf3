"""The cooperative impedance FMU "MultiArmImpedance" (Caccavale & Villani) on MuJoCo, driven by fmpy.

Every scenario co-simulates build/fmus/MultiArmImpedance.fmu (through `tandem_sim.fmu.Fmu`) with
the MuJoCo plant scenes/dual_iiwa14*.xml (`DualArmPlant`) at the 1 ms step: at t_k the FMU gets the
joint states and the wrist wrenches (MuJoCo's sensors, after mj_forward), fmi2DoStep(t_k, 1 ms)
computes the torques, which MuJoCo holds over [t_k, t_k + 1 ms]. Every figure the checks use comes
from MuJoCo (box pose, plate force, applied torques) or from an analytic solution, never from the
controller alone; the controller's own diagnostics (internal wrench, object pose from the
kinematics) are recorded too and reported next to the truth.

    from tandem_sim.scenarios import multiarm as ma
    a = ma.free_space()             # {"figures": {...}, "series": {mode: {...}}}
    ma.write_summary("free_space", a["figures"])

Scenarios (issue 4, item 4): `free_space` (a), `grasp_error` (b), `contact` (c), `external_wrench`
(d), `large_rotation` (e), `model_mismatch` (f). Each returns its figures and recorded series,
saves a PNG in build/reports/multiarm/ and is reproduced by `reproduce()`
(python -m tandem_sim.scenarios.multiarm, from python/).

Building blocks for other studies (flagship demo, reliability, batch sweeps): `controller`
(an instantiated, initialised FMU), `plant`, `closed_loop` (the co-simulation with a recorder,
per-step hooks and an optional external desired trajectory), `segments` (the built-in waypoint
trajectory as parameters), `quintic_rotation` (a desired trajectory for the inputs).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Callable, Iterable, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .. import paths  # noqa: E402
from ..fmu import Fmu  # noqa: E402
from ..plant import DualArmPlant, quat_to_rot, rot_to_quat  # noqa: E402

FMU_PATH = paths.BUILD_DIR / "fmus" / "MultiArmImpedance.fmu"
REPORT_DIR = paths.BUILD_DIR / "reports" / "multiarm"
SUMMARY = REPORT_DIR / "summary.json"
DT = 1e-3
MODES = {"positional": 0, "object_impedance": 1, "internal_impedance": 2, "both": 3}
# the FMU's inputs fed from the plant, in the order of `_measurement_vector`
PLANT_INPUTS = [f"arm{k}.{s}" for k in (1, 2) for s in ("q", "dq", "ft.force", "ft.torque")]
DESIRED_INPUTS = ["desired.position", "desired.quaternion", "desired.velocity", "desired.omega",
                  "desired.acceleration", "desired.angular_acceleration"]
# FMU outputs recorded at every step
RECORDED_OUTPUTS = [
    "arm1.tau", "arm2.tau", "status", "fault_phase", "object.position", "object.quaternion",
    "object.desired.position", "object.desired.quaternion", "object.reference.position",
    "object.reference.quaternion", "object.wrench.force", "object.wrench.torque", "object.angle_error",
    "arm1.internal.force", "arm1.internal.torque", "arm2.internal.force", "arm2.internal.torque",
    "arm1.internal.force_norm", "arm2.internal.force_norm", "arm1.saturated", "arm2.saturated",
]
STATUS_FAULT_ACTIVE = 1
STATUS_SATURATED = 64


# ---------------------------------------------------------------------------------------------
# quaternions (w, x, y, z)
# ---------------------------------------------------------------------------------------------
def quat_mul(a, b) -> np.ndarray:
    """Hamilton product a * b (4)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw])


def quat_axis_angle(axis, angle: float) -> np.ndarray:
    u = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * u])


def quat_angle(q1, q2) -> np.ndarray:
    """Rotation angle between orientations q1 and q2 (rows of (n x 4) or single), rad, sign-blind."""
    d = np.abs(np.sum(np.atleast_2d(q1) * np.atleast_2d(q2), axis=-1))
    return 2.0 * np.arccos(np.clip(d, 0.0, 1.0))


def rpy_quat(rpy) -> np.ndarray:
    """URDF roll-pitch-yaw (R = Rz(y) Ry(p) Rx(r)) as a quaternion."""
    r, p, y = rpy
    qx = quat_axis_angle([1, 0, 0], r)
    qy = quat_axis_angle([0, 1, 0], p)
    qz = quat_axis_angle([0, 0, 1], y)
    return quat_mul(qz, quat_mul(qy, qx))


def rotation_vector_rpy(phi) -> np.ndarray:
    """Roll-pitch-yaw of the rotation exp(S(phi)) (3)."""
    angle = float(np.linalg.norm(phi))
    rot = quat_to_rot(quat_axis_angle(phi, angle) if angle > 0 else np.array([1.0, 0, 0, 0]))
    pitch = math.asin(-max(-1.0, min(1.0, rot[2, 0])))
    return np.array([math.atan2(rot[2, 1], rot[2, 2]), pitch, math.atan2(rot[1, 0], rot[0, 0])])


# ---------------------------------------------------------------------------------------------
# building blocks
# ---------------------------------------------------------------------------------------------
def plant(plate: bool = False, **options) -> DualArmPlant:
    """The dual-iiwa14 MuJoCo plant at its home keyframe (scene options: see mjcf.DualArmOptions)."""
    if not options and plate:
        return DualArmPlant()
    if not options:
        return DualArmPlant(paths.SCENES_DIR / "dual_iiwa14_noplate.xml")
    return DualArmPlant(plate=plate, **options)


def segments(*goals, count: int = 4) -> dict:
    """Parameters of the built-in trajectory: `goals` are (xyz, rpy, duration) offsets from the
    measured start (relative waypoints); the FMU's remaining waypoint slots (it has `count`) hold
    the last goal."""
    if not goals or len(goals) > count:
        raise ValueError(f"1 to {count} goals, got {len(goals)}")
    params = {}
    last = goals[-1]
    for i in range(count):
        xyz, rpy, duration = goals[i] if i < len(goals) else (last[0], last[1], 0.5)
        params[f"trajectory.waypoint{i + 1}.xyz"] = list(map(float, xyz))
        params[f"trajectory.waypoint{i + 1}.rpy"] = list(map(float, rpy))
        params[f"trajectory.waypoint{i + 1}.duration"] = float(duration)
    return params


def controller(parameters: dict | None = None, name: str = "multiarm", fmu_path: Path = FMU_PATH,
               start_time: float = 0.0) -> Fmu:
    """The FMU instantiated, its parameters set and initialised (inputs/outputs bound for `closed_loop`)."""
    fmu = Fmu(fmu_path, name=name)
    fmu.initialize(start_time=start_time, parameters=parameters or {})
    return fmu


def quintic(t: float, duration: float) -> tuple[float, float, float]:
    """s = 10 τ³ − 15 τ⁴ + 6 τ⁵ with τ = clamp(t / duration, 0, 1), and ṡ, s̈."""
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    if t >= duration:
        return 1.0, 0.0, 0.0
    x = t / duration
    return (x**3 * (10 - 15 * x + 6 * x * x), 30 * x * x * (1 - x) ** 2 / duration,
            60 * x * (1 - 3 * x + 2 * x * x) / duration**2)


def quintic_rotation(start_pos, start_quat, axis, angle: float, t0: float, duration: float,
                     flip_every: float | None = None) -> Callable[[float], dict]:
    """Desired object motion for the FMU's inputs: the start pose rotated about the world axis `axis`
    by s(t) `angle` (quintic from t0 over `duration`), position fixed. With `flip_every` (s) the
    quaternion's sign alternates every that many seconds (the same orientation, as a tracker may
    deliver it)."""
    u = np.asarray(axis, float) / np.linalg.norm(axis)
    q0 = np.asarray(start_quat, float)
    p0 = np.asarray(start_pos, float)

    def desired(t: float) -> dict:
        s, ds, dds = quintic(t - t0, duration)
        q = quat_mul(quat_axis_angle(u, s * angle), q0)
        if flip_every is not None and int(math.floor(t / flip_every)) % 2 == 1:
            q = -q
        return {"desired.position": p0, "desired.quaternion": q, "desired.velocity": np.zeros(3),
                "desired.omega": u * ds * angle, "desired.acceleration": np.zeros(3),
                "desired.angular_acceleration": u * dds * angle}

    return desired


def closed_loop(plant: DualArmPlant, fmu: Fmu, duration: float, *, desired: Callable[[float], dict] | None = None,
                on_step: Callable[[int, float, DualArmPlant], None] | None = None,
                outputs: Sequence[str] = RECORDED_OUTPUTS, stop_on_fault: bool = False) -> dict:
    """Co-simulates `fmu` with `plant` for `duration` s at 1 ms and returns the recorded series.

    At t_k: the plant's measurements go to the FMU (and `desired(t_k)`, if given, to its desired.*
    inputs), DoStep(t_k, dt), the torques are applied over [t_k, t_k + dt]; `on_step(k, t_k, plant)`
    runs before the plant steps (disturbances). Row k of every series is at t_k: the FMU outputs of
    that step, and the plant's truth at t_k (box pose and twist, plate force, torques applied).
    """
    inputs = list(PLANT_INPUTS) + (DESIRED_INPUTS if desired is not None else [])
    fmu.bind(inputs, list(outputs))
    steps = int(round(duration / DT))
    t0 = fmu.time
    rec: dict[str, np.ndarray] = {}

    def store(k, name, value):
        arr = rec.get(name)
        if arr is None:
            value = np.asarray(value, float)
            arr = rec[name] = np.full((steps,) + value.shape, np.nan)
        arr[k] = value

    for k in range(steps):
        t = t0 + k * DT
        q, dq, w = plant.q(), plant.dq(), plant.wrenches()
        inp = {"arm1.q": q[0], "arm1.dq": dq[0], "arm1.ft.force": w[0, :3], "arm1.ft.torque": w[0, 3:],
               "arm2.q": q[1], "arm2.dq": dq[1], "arm2.ft.force": w[1, :3], "arm2.ft.torque": w[1, 3:]}
        if desired is not None:
            inp.update(desired(t))
        out = fmu.step(t, DT, inp)
        tau = np.vstack([out["arm1.tau"], out["arm2.tau"]])
        pos, quat = plant.object_pose()
        store(k, "t", t)
        store(k, "object_pos", pos)
        store(k, "object_quat", quat)
        store(k, "object_twist", plant.object_twist())
        store(k, "q", q)
        if plant.has_plate:
            store(k, "plate_force", plant.plate_force())
            store(k, "plate_x", plant.plate_state()[0])
        store(k, "tau", tau)
        for name in outputs:
            if name not in ("arm1.tau", "arm2.tau"):
                store(k, name, out[name])
        if on_step is not None:
            on_step(k, t, plant)
        plant.step(tau)
        if stop_on_fault and out["status"] & STATUS_FAULT_ACTIVE:
            rec = {n: a[:k + 1] for n, a in rec.items()}
            break
    rec["messages"] = list(fmu.messages)
    return rec


def true_object_error(rec: dict, k: int = -1) -> tuple[float, float]:
    """MuJoCo box pose vs the desired pose the FMU used, at row k: (m, deg)."""
    dp = np.linalg.norm(rec["object_pos"][k] - rec["object.desired.position"][k])
    da = quat_angle(rec["object_quat"][k], rec["object.desired.quaternion"][k])[0]
    return float(dp), float(np.degrees(da))


def torque_smoothness(rec: dict, limits, skip: float = 0.05) -> dict:
    """Largest per-step torque change (N.m) and its ratio to the joint's limit, after `skip` s."""
    tau = rec["tau"]
    k0 = int(round(skip / DT))
    d = np.abs(np.diff(tau[k0:], axis=0))
    ratio = d / np.asarray(limits)[None, None, :] if d.size else np.zeros((1, 2, 7))
    return {"max_step_Nm": float(d.max()) if d.size else 0.0, "max_step_ratio": float(ratio.max())}


# ---------------------------------------------------------------------------------------------
# reporting
# ---------------------------------------------------------------------------------------------
def _plain(x):
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return _plain(x.tolist())
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(x) else str(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    return x


def write_summary(section: str, figures: dict, path: Path = SUMMARY) -> Path:
    """Merges `figures` under `section` into build/reports/multiarm/summary.json."""
    path.parent.mkdir(parents=True, exist_ok=True)
    data = json.loads(path.read_text()) if path.is_file() else {}
    data[section] = _plain(figures)
    path.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    return path


def _save(fig, name: str) -> Path:
    REPORT_DIR.mkdir(parents=True, exist_ok=True)
    path = REPORT_DIR / name
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def gains(wn: float) -> dict:
    """Inner-loop gains of natural frequency wn (rad/s), critically damped: k_P = wn² (2 wn² on ε,
    whose small-angle stiffness is half), k_V = 2 wn (FMU parameters)."""
    eye = np.eye(3).ravel()
    return {"inner_loop.kp_pos": list(wn * wn * eye), "inner_loop.kv_pos": list(2 * wn * eye),
            "inner_loop.kp_ori": list(2 * wn * wn * eye), "inner_loop.kv_ori": list(2 * wn * eye)}


def squeeze_force(plant_rec_forces, rot_object) -> float:
    """Internal (squeeze) force along the object's x axis from the two wrist sensors' forces in
    the world: ((f_1 − f_2) · x_o) / 2, positive when the flanges press the box (N)."""
    f1, f2 = plant_rec_forces
    return float(np.dot(f1 - f2, rot_object[:, 0]) / 2.0)


def _effort(plant: DualArmPlant) -> np.ndarray:
    return plant.effort_limits[0]


def _status_bits(rec) -> list[int]:
    return sorted({int(s) for s in rec["status"]})


def step_response(m: float, d: float, k: float, t) -> np.ndarray:
    """x(t) of m ẍ + d ẋ + k x = 1 (t ≥ 0) from rest (any damping ratio), array like t."""
    t = np.maximum(np.asarray(t, float), 0.0)
    wn = math.sqrt(k / m)
    z = d / (2.0 * math.sqrt(k * m))
    if abs(z - 1.0) < 1e-9:
        return (1.0 - np.exp(-wn * t) * (1.0 + wn * t)) / k
    if z < 1.0:
        wd = wn * math.sqrt(1.0 - z * z)
        return (1.0 - np.exp(-z * wn * t) * (np.cos(wd * t) + z / math.sqrt(1.0 - z * z) * np.sin(wd * t))) / k
    s = math.sqrt(z * z - 1.0)
    r1, r2 = -wn * (z - s), -wn * (z + s)
    return (1.0 + (r2 * np.exp(r1 * t) - r1 * np.exp(r2 * t)) / (r1 - r2)) / k


# ---------------------------------------------------------------------------------------------
# (a) free space
# ---------------------------------------------------------------------------------------------
FREE_MOTION = ([0.0, 0.0, -0.2], [math.pi / 3, 0.0, 0.0], 2.0)   # 0.2 m down, 60° about x, 2 s


def free_space(modes: Iterable[str] = tuple(MODES), settle: float = 1.0, start: float = 0.2,
               motion=FREE_MOTION, plot: bool = True) -> dict:
    """(a) 0.2 m translation plus 60° rotation in 2 s (built-in quintic), then `settle` s of hold;
    the MuJoCo box pose against the final desired pose in every mode."""
    figures, series = {}, {}
    duration = start + motion[2] + settle
    for mode in modes:
        p = plant()
        fmu = controller({"mode": MODES[mode], "trajectory.start_time": start, **segments(motion)})
        rec = closed_loop(p, fmu, duration)
        fmu.free()
        dp, da = true_object_error(rec)
        err_p = np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1)
        err_a = np.degrees(quat_angle(rec["object_quat"], rec["object.desired.quaternion"]))
        travelled = float(np.linalg.norm(rec["object_pos"][-1] - rec["object_pos"][0]))
        turned = float(np.degrees(quat_angle(rec["object_quat"][-1], rec["object_quat"][0])[0]))
        figures[mode] = {
            "final_position_error_mm": dp * 1e3, "final_angle_error_deg": da,
            "max_position_error_mm": float(err_p.max() * 1e3), "max_angle_error_deg": float(err_a.max()),
            "travelled_m": travelled, "turned_deg": turned,
            "peak_internal_force_N": float(np.maximum(rec["arm1.internal.force_norm"], rec["arm2.internal.force_norm"]).max()),
            "peak_torque_ratio": float((np.abs(rec["tau"]) / _effort(p)).max()),
            "status_bits": _status_bits(rec),
        }
        series[mode] = rec
    if plot:
        fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
        for mode, rec in series.items():
            t = rec["t"]
            axes[0].plot(t, rec["object_pos"][:, 2], label=mode)
            axes[1].semilogy(t, np.maximum(np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1) * 1e3, 1e-6), label=mode)
            axes[2].semilogy(t, np.maximum(np.degrees(quat_angle(rec["object_quat"], rec["object.desired.quaternion"])), 1e-6), label=mode)
        rec0 = next(iter(series.values()))
        axes[0].plot(rec0["t"], rec0["object.desired.position"][:, 2], "k--", lw=1, label="desired")
        axes[0].set_ylabel("box z (m)")
        axes[1].set_ylabel("|p_d − p| (mm)")
        axes[2].set_ylabel("angle error (deg)")
        for ax in axes[1:]:
            ax.axhline(1.0 if ax is axes[1] else 0.1, color="r", ls=":", lw=1)
        for ax in axes:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, loc="best")
        axes[0].set_title("(a) free space: 0.2 m down + 60° about x in 2 s (MuJoCo box vs desired)")
        axes[-1].set_xlabel("t (s)")
        figures["plot"] = str(_save(fig, "a_free_space.png"))
    return {"figures": figures, "series": series}


# ---------------------------------------------------------------------------------------------
# (b) grasp geometry error
# ---------------------------------------------------------------------------------------------
STICK_ERROR = 0.005


def grasp_error(wns: Sequence[float] = (30.0, 60.0), duration: float = 2.0, literal_duration: float = 0.5,
                plot: bool = True) -> dict:
    """(b) The controller's stick of arm 1 is 5 mm too long (arm1.stick = (0.155, 0, 0)); the plant
    holds still. Cases: positional (eq. 12) with the shipped compensation (J^T h_M: the internal
    part is left to the inner loops' stiffness) at each gain; positional with eq. 8 literally
    (J^T h, internal part compensated too) at the first gain, for `literal_duration` s; the
    internal-force impedance at each gain. Internal force: the controller's |f_I1| and the squeeze
    from MuJoCo's sensors."""
    cases = [(f"positional wn={wn:g}", 0, wn, 1, duration) for wn in wns]
    cases.append((f"positional eq.8 literal wn={wns[0]:g}", 0, wns[0], 0, literal_duration))
    cases += [(f"internal_impedance wn={wn:g}", 2, wn, 2, duration) for wn in wns]
    figures, series = {}, {}
    for name, mode, wn, comp, dur in cases:
        p = plant()
        params = {"mode": mode, "arm1.stick": [0.15 + STICK_ERROR, 0.0, 0.0], "sensing.internal_compensation": comp,
                  **gains(wn), **segments(([0, 0, 0], [0, 0, 0], 1.0))}
        fmu = controller(params)
        axes_i = fmu.get("internal_impedance.stiffness_p.axes").reshape(3, 3)
        # K_pI along the sticks (world x at the start): each arm's reference yields half the error
        fmu_stiffness_x = float((axes_i.T @ np.diag(fmu.get("internal_impedance.stiffness_p.principal")) @ axes_i)[0, 0])
        squeeze = []

        def measure(k, t, pl):
            rot = pl.object_rotation()
            f = [pl.flange_pose(j)[1] @ pl.wrenches()[j][:3] for j in range(2)]
            squeeze.append(squeeze_force(f, rot))

        rec = closed_loop(p, fmu, dur, on_step=measure)
        fmu.free()
        rec["squeeze"] = np.array(squeeze)
        fi = np.maximum(rec["arm1.internal.force_norm"], rec["arm2.internal.force_norm"])
        tail = slice(-200, None)
        k_pi = fmu_stiffness_x
        figures[name] = {
            "mode": mode, "wn": wn, "internal_compensation": comp, "duration_s": dur,
            "predicted_internal_impedance_force_N": k_pi * STICK_ERROR / 2.0,
            "peak_internal_force_N": float(fi.max()), "peak_internal_force_time_s": float(rec["t"][int(np.argmax(fi))]),
            "steady_internal_force_N": float(fi[tail].mean()),
            "peak_squeeze_N": float(np.abs(rec["squeeze"]).max()), "steady_squeeze_N": float(rec["squeeze"][tail].mean()),
            "kinematic_position_error_mm": float(np.linalg.norm(rec["object.position"][-1] - rec["object.desired.position"][-1]) * 1e3),
            "true_position_error_mm": true_object_error(rec)[0] * 1e3,
            "true_angle_error_deg": true_object_error(rec)[1],
            "peak_torque_ratio": float((np.abs(rec["tau"]) / _effort(p)).max()),
            "saturated": bool(np.any(rec["status"].astype(int) & STATUS_SATURATED)),
            "status_bits": _status_bits(rec),
        }
        series[name] = rec
    if plot:
        fig, ax = plt.subplots(figsize=(8, 4.2))
        for name, rec in series.items():
            fi = np.maximum(rec["arm1.internal.force_norm"], rec["arm2.internal.force_norm"])
            ax.semilogy(rec["t"], np.maximum(fi, 1e-3), label=name)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("internal force |f_I| (N)")
        ax.set_title("(b) controller's stick 5 mm too long: internal force (controller's estimate)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        figures["plot"] = str(_save(fig, "b_grasp_error.png"))
    return {"figures": figures, "series": series}


# ---------------------------------------------------------------------------------------------
# (c) contact with the compliant plate
# ---------------------------------------------------------------------------------------------
def contact(push: float = 0.08, modes: Sequence[str] = ("object_impedance", "positional"), start: float = 0.2,
            move: float = 1.5, hold: float = 1.8, plot: bool = True) -> dict:
    """(c) The desired box moves `push` m along +y (the plate's surface is 5 cm beyond the box's +y
    face, so the desired face ends push − 0.05 m inside it) and holds. Steady contact force (MuJoCo:
    −K x − D ẋ of the plate's slide) against eq. 22 in series with the plate: F = K_pe K_p/(K_pe + K_p) δ."""
    figures, series = {}, {}
    duration = start + move + hold
    for mode in modes:
        p = plant(plate=True)
        geo = p.geometry()["plate"]
        fmu = controller({"mode": MODES[mode], "trajectory.start_time": start, **segments(([0, push, 0], [0, 0, 0], move))})
        k_pe = fmu.get("object_impedance.stiffness_p.principal")
        axes = fmu.get("object_impedance.stiffness_p.axes").reshape(3, 3)
        k_matrix = axes.T @ np.diag(k_pe) @ axes
        rec = closed_loop(p, fmu, duration)
        fmu.free()
        y0 = float(rec["object_pos"][0, 1])
        surface = 0.125
        half = 0.075
        depth = (y0 + push + half) - surface
        k_p, k_e = float(geo["stiffness"]), float(k_matrix[1, 1])
        tail = slice(-500, None)
        force = -rec["plate_force"]
        figures[mode] = {
            "steady_contact_force_N": float(force[tail].mean()),
            "contact_force_ripple_N": float(force[tail].max() - force[tail].min()),
            "peak_contact_force_N": float(force.max()),
            "desired_depth_m": depth,
            "predicted_eq22_series_N": k_e * k_p / (k_e + k_p) * depth,
            "predicted_rigid_N": k_p * depth,
            "final_box_y_m": float(rec["object_pos"][-1, 1]),
            "peak_torque_ratio": float((np.abs(rec["tau"]) / _effort(p)).max()),
            "status_bits": _status_bits(rec),
        }
        f = figures[mode]
        f["relative_error_vs_eq22"] = f["steady_contact_force_N"] / f["predicted_eq22_series_N"] - 1.0
        series[mode] = rec
    if plot:
        fig, axes_ = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for mode, rec in series.items():
            axes_[0].plot(rec["t"], -rec["plate_force"], label=f"{mode} (MuJoCo plate)")
            axes_[1].plot(rec["t"], rec["object_pos"][:, 1] * 1e3, label=mode)
        for mode in modes:
            axes_[0].axhline(figures[mode]["predicted_eq22_series_N"], color="k", ls="--", lw=1)
        axes_[0].axhline(figures[modes[0]]["predicted_rigid_N"], color="gray", ls=":", lw=1)
        rec0 = series[modes[0]]
        axes_[1].plot(rec0["t"], rec0["object.desired.position"][:, 1] * 1e3, "k--", lw=1, label="desired")
        axes_[1].axhline((0.125 - 0.075) * 1e3, color="gray", ls=":", lw=1, label="plate surface")
        axes_[0].set_ylabel("contact force (N)")
        axes_[1].set_ylabel("box y (mm)")
        axes_[0].set_title("(c) push into the plate: eq. 22 in series with the plate (dashed), rigid (dotted)")
        for ax in axes_:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes_[1].set_xlabel("t (s)")
        figures["plot"] = str(_save(fig, "c_contact.png"))
    return {"figures": figures, "series": series}


# ---------------------------------------------------------------------------------------------
# (d) external wrench on the object
# ---------------------------------------------------------------------------------------------
def external_wrench(force: float = 15.0, moment: float = 1.0, mode: str = "object_impedance",
                    on: float = 0.5, length: float = 1.0, gap: float = 0.5, plot: bool = True) -> dict:
    """(d) MuJoCo xfrc_applied on the box: a force step `force` N along +y during [on, on + length],
    then a moment step `moment` N.m about z during [on + length + gap, ... + length]; the box's
    displacement against the analytic response of the target impedance (eqs. 22-23): mass α_p m_e,
    damping D_pe, stiffness K_pe along y; inertia α_ε J_zz, D_εe, K_εe about z (principal axes)."""
    p = plant()
    fmu = controller({"mode": MODES[mode], **segments(([0, 0, 0], [0, 0, 0], 1.0))})
    m_e = float(fmu.get("object.mass"))
    alpha_p, alpha_e = float(fmu.get("object_impedance.alpha_p")), float(fmu.get("object_impedance.alpha_eps"))
    d_p = fmu.get("object_impedance.damping_p").reshape(3, 3)
    d_e = fmu.get("object_impedance.damping_eps").reshape(3, 3)
    inertia = fmu.get("object.inertia").reshape(3, 3)

    def stiffness(name):
        g = fmu.get(f"object_impedance.{name}.principal")
        u = fmu.get(f"object_impedance.{name}.axes").reshape(3, 3)
        return u.T @ np.diag(g) @ u

    k_p, k_e = stiffness("stiffness_p"), stiffness("stiffness_eps")
    t_f0, t_f1 = on, on + length
    t_m0, t_m1 = t_f1 + gap, t_f1 + gap + length
    duration = t_m1 + gap

    def disturb(k, t, pl):
        w = np.zeros(6)
        if t_f0 <= t < t_f1:
            w[1] = force
        if t_m0 <= t < t_m1:
            w[5] = moment
        pl.apply_object_wrench(w)

    rec = closed_loop(p, fmu, duration, on_step=disturb)
    fmu.free()
    t = rec["t"]
    y = rec["object_pos"][:, 1] - rec["object_pos"][int(round((t_f0 - 0.05) / DT)), 1]
    q0 = rec["object_quat"][int(round((t_m0 - 0.05) / DT))]
    # yaw of the box relative to q0 (rotation about z; the other components stay ~0)
    rel = np.array([quat_mul(np.concatenate([[q0[0]], -q0[1:]]), q) for q in rec["object_quat"]])
    yaw = 2.0 * np.arctan2(rel[:, 3], rel[:, 0])
    m_t, d_t, k_t = alpha_p * m_e, float(d_p[1, 1]), float(k_p[1, 1])
    j_r, d_r, k_r = alpha_e * float(inertia[2, 2]), float(d_e[2, 2]), float(k_e[2, 2])
    y_model = force * (step_response(m_t, d_t, k_t, t - t_f0) - step_response(m_t, d_t, k_t, t - t_f1))
    yaw_model = moment * (step_response(j_r, d_r, k_r, t - t_m0) - step_response(j_r, d_r, k_r, t - t_m1))
    win_f = (t >= t_f0) & (t < t_m0)
    win_m = (t >= t_m0)
    static_f, static_m = force / k_t, moment / k_r
    on_f = (t >= t_f1 - 0.1) & (t < t_f1)
    on_m = (t >= t_m1 - 0.1) & (t < t_m1)
    figures = {
        "mode": mode, "force_N": force, "moment_Nm": moment,
        "target_translation": {"mass_kg": m_t, "damping_Ns_per_m": d_t, "stiffness_N_per_m": k_t,
                               "damping_ratio": d_t / (2 * math.sqrt(k_t * m_t))},
        "target_rotation": {"inertia_kgm2": j_r, "damping_Nms_per_rad": d_r, "stiffness_Nm_per_rad": k_r,
                            "damping_ratio": d_r / (2 * math.sqrt(k_r * j_r))},
        "static_displacement_mm": static_f * 1e3,
        "measured_displacement_mm": float(y[on_f].mean() * 1e3),
        "max_deviation_translation_rel": float(np.abs(y - y_model)[win_f].max() / static_f),
        "static_rotation_deg": math.degrees(static_m),
        "measured_rotation_deg": float(np.degrees(yaw[on_m].mean())),
        "max_deviation_rotation_rel": float(np.abs(yaw - yaw_model)[win_m].max() / static_m),
        "status_bits": _status_bits(rec),
    }
    rec["y_rel"], rec["y_model"], rec["yaw_rel"], rec["yaw_model"] = y, y_model, yaw, yaw_model
    if plot:
        fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        axes[0].plot(t, y * 1e3, label="MuJoCo box y")
        axes[0].plot(t, y_model * 1e3, "k--", lw=1, label="target impedance (analytic)")
        axes[0].set_ylabel("Δy (mm)")
        axes[1].plot(t, np.degrees(yaw), label="MuJoCo box yaw")
        axes[1].plot(t, np.degrees(yaw_model), "k--", lw=1, label="target impedance (analytic)")
        axes[1].set_ylabel("Δyaw (deg)")
        axes[0].set_title(f"(d) {force:g} N along y, then {moment:g} N.m about z (xfrc_applied), mode {mode}")
        for ax in axes:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[1].set_xlabel("t (s)")
        figures["plot"] = str(_save(fig, "d_external_wrench.png"))
    return {"figures": figures, "series": {mode: rec}}


# ---------------------------------------------------------------------------------------------
# (e) large rotation
# ---------------------------------------------------------------------------------------------
ROTATION_AXIS = (1.0, 0.25, 0.25)


def large_rotation(angle_deg: float = 170.0, axis=ROTATION_AXIS, mode: str = "both", start: float = 0.2,
                   move: float = 3.0, settle: float = 0.8, flip_every: float | None = 0.25,
                   compare_without_flips: bool = True, plot: bool = True) -> dict:
    """(e) The desired orientation turns by `angle_deg` about the skew world axis `axis` through the
    box centre (quintic, `move` s), fed through the desired.* inputs; with `flip_every` the input
    quaternion changes sign every that many seconds (q and −q are the same orientation). Checks: the
    box turns the full angle, the controller's desired and measured quaternions stay sign-continuous,
    the torques are smooth, and (with `compare_without_flips`) the torques are bit-identical to a run
    fed the sign-continuous quaternion."""
    duration = start + move + settle
    runs = {}
    for flips in ([flip_every, None] if (compare_without_flips and flip_every) else [flip_every]):
        p = plant()
        pos, quat = p.object_pose()
        des = quintic_rotation(pos, quat, axis, math.radians(angle_deg), start, move, flip_every=flips)
        fmu = controller({"mode": MODES[mode], "trajectory.use_builtin": False})
        rec = closed_loop(p, fmu, duration, desired=des, outputs=RECORDED_OUTPUTS + ["arm1.sigma_min", "arm2.sigma_min"])
        fmu.free()
        rec["q0"] = quat
        runs["flipped" if flips else "continuous"] = rec
    rec = runs["flipped" if flip_every else "continuous"]
    lim = plant().effort_limits[0]
    turned = np.degrees(quat_angle(rec["object_quat"], rec["q0"]))
    err = np.degrees(quat_angle(rec["object_quat"], rec["object.desired.quaternion"]))

    def min_dot(qs):
        return float(np.min(np.sum(qs[1:] * qs[:-1], axis=1)))

    smooth = torque_smoothness(rec, lim)
    k0 = int(round(start / DT))
    figures = {
        "angle_deg": angle_deg, "axis": list(np.asarray(axis) / np.linalg.norm(axis)), "mode": mode,
        "input_sign_flips": (int(duration / flip_every) if flip_every else 0),
        "final_turned_deg": float(turned[-1]), "max_turned_deg": float(turned.max()),
        "max_angle_error_deg": float(err.max()), "final_angle_error_deg": float(err[-1]),
        "final_position_error_mm": true_object_error(rec)[0] * 1e3,
        "min_dot_successive_desired_quaternion": min_dot(rec["object.desired.quaternion"]),
        "min_dot_successive_measured_quaternion": min_dot(rec["object.quaternion"]),
        "max_torque_step_Nm": smooth["max_step_Nm"], "max_torque_step_ratio": smooth["max_step_ratio"],
        "max_torque_step_during_motion_Nm": float(np.abs(np.diff(rec["tau"][k0:], axis=0)).max()),
        "peak_torque_ratio": float((np.abs(rec["tau"]) / lim).max()),
        "min_sigma": float(min(rec["arm1.sigma_min"].min(), rec["arm2.sigma_min"].min())),
        "joint7_range_rad": [[float(rec["q"][:, k, 6].min()), float(rec["q"][:, k, 6].max())] for k in range(2)],
        "status_bits": _status_bits(rec),
    }
    if "continuous" in runs and "flipped" in runs:
        a, b = runs["flipped"]["tau"], runs["continuous"]["tau"]
        figures["torques_bit_identical_to_sign_continuous_input"] = bool(np.array_equal(a, b))
        figures["max_torque_difference_to_sign_continuous_input_Nm"] = float(np.abs(a - b).max())
    if plot:
        fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
        t = rec["t"]
        axes[0].plot(t, turned, label="MuJoCo box: angle from start")
        axes[0].plot(t, np.degrees(quat_angle(rec["object.desired.quaternion"], rec["q0"])), "k--", lw=1, label="desired")
        axes[0].set_ylabel("rotation (deg)")
        if flip_every:
            fed = quintic_rotation(rec["object_pos"][0], rec["q0"], axis, math.radians(angle_deg), start, move,
                                   flip_every=flip_every)
            axes[1].plot(t, [fed(tt)["desired.quaternion"][0] for tt in t], color="0.7", lw=0.8,
                         label="η fed to desired.quaternion (sign flipped)")
        axes[1].plot(t, rec["object.desired.quaternion"][:, 0], label="controller's desired η (aligned)")
        axes[1].plot(t, rec["object.quaternion"][:, 0], ":", label="measured η")
        axes[1].set_ylabel("η")
        for j in range(7):
            axes[2].plot(t, rec["tau"][:, 0, j] / lim[j], lw=0.8)
        axes[2].set_ylabel("arm 1 τ / limit")
        u = np.asarray(axis, float) / np.linalg.norm(axis)
        axes[0].set_title(f"(e) {angle_deg:g}° about ({u[0]:.3f}, {u[1]:.3f}, {u[2]:.3f}), input sign flipped every {flip_every} s")
        for ax in axes:
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        axes[1].legend(fontsize=7)
        axes[2].set_xlabel("t (s)")
        figures["plot"] = str(_save(fig, "e_large_rotation.png"))
    return {"figures": figures, "series": runs}


# ---------------------------------------------------------------------------------------------
# (f) model mismatch
# ---------------------------------------------------------------------------------------------
def model_mismatch(cases=(("mass +10%", {"object_mass_scale": 1.1}), ("mass -10%", {"object_mass_scale": 0.9}),
                          ("joint damping 0.1 N.m.s/rad", {"joint_damping": 0.1}),
                          ("joint damping 0.5 N.m.s/rad", {"joint_damping": 0.5}),
                          ("joint damping 0.5 N.m.s/rad on joints 1-6", {"joint_damping": (0.5,) * 6 + (0.0,)})),
                   mode: str = "both", start: float = 0.2, settle: float = 1.0, motion=FREE_MOTION,
                   plot: bool = True) -> dict:
    """(f) The free-space motion of (a) with a plant the controller does not model exactly: box
    mass (and inertia) off by ±10 %, or viscous damping on the arm joints. Reports the tracking
    and final errors; the object impedance's static offset is predicted as Δm g / K_pe. The
    damping on joint 7 dominates: the flange's rotational inertia about its axis is 0.001 kg m²
    (the URDF has no rotor inertia), so the inner loop resists a torque there with only
    Λ k_Pε / 2 ≈ 0.9 N.m/rad; with the same damping on joints 1-6 only the errors stay tiny."""
    figures, series = {}, {}
    duration = start + motion[2] + settle
    for name, options in (("nominal", {}),) + tuple(cases):
        p = plant(**options)
        fmu = controller({"mode": MODES[mode], "trajectory.start_time": start, **segments(motion)})
        k_z = float((fmu.get("object_impedance.stiffness_p.axes").reshape(3, 3).T
                     @ np.diag(fmu.get("object_impedance.stiffness_p.principal"))
                     @ fmu.get("object_impedance.stiffness_p.axes").reshape(3, 3))[2, 2])
        m_model = float(fmu.get("object.mass"))
        rec = closed_loop(p, fmu, duration)
        fmu.free()
        err_p = np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1)
        err_a = np.degrees(quat_angle(rec["object_quat"], rec["object.desired.quaternion"]))
        dz = float(rec["object_pos"][-1, 2] - rec["object.desired.position"][-1, 2])
        dm = p.object_mass() - m_model
        figures[name] = {
            "plant_object_mass_kg": p.object_mass(),
            "final_position_error_mm": float(err_p[-1] * 1e3), "final_angle_error_deg": float(err_a[-1]),
            "final_z_offset_mm": dz * 1e3,
            "predicted_z_offset_mm": (-dm * 9.81 / k_z * 1e3) if MODES[mode] in (1, 3) else 0.0,
            "max_position_error_mm": float(err_p.max() * 1e3), "max_angle_error_deg": float(err_a.max()),
            "peak_internal_force_N": float(np.maximum(rec["arm1.internal.force_norm"], rec["arm2.internal.force_norm"]).max()),
            "peak_torque_ratio": float((np.abs(rec["tau"]) / _effort(p)).max()),
            "finite": bool(np.all(np.isfinite(rec["tau"])) and np.all(np.isfinite(rec["object_pos"]))),
            "status_bits": _status_bits(rec),
        }
        series[name] = rec
    if plot:
        fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for name, rec in series.items():
            axes[0].plot(rec["t"], np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1) * 1e3, label=name)
            axes[1].plot(rec["t"], np.degrees(quat_angle(rec["object_quat"], rec["object.desired.quaternion"])), label=name)
        axes[0].set_ylabel("|p_d − p| (mm)")
        axes[1].set_ylabel("angle error (deg)")
        axes[0].set_title(f"(f) model mismatch, mode {mode}: the motion of (a)")
        for ax in axes:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[1].set_xlabel("t (s)")
        figures["plot"] = str(_save(fig, "f_model_mismatch.png"))
    return {"figures": figures, "series": series}


SCENARIOS = {"a_free_space": free_space, "b_grasp_error": grasp_error, "c_contact": contact,
             "d_external_wrench": external_wrench, "e_large_rotation": large_rotation,
             "f_model_mismatch": model_mismatch}


def reproduce(names: Iterable[str] = tuple(SCENARIOS)) -> dict:
    """Runs the scenarios, writes build/reports/multiarm/summary.json and the PNGs; returns the figures."""
    out = {}
    for name in names:
        out[name] = SCENARIOS[name]()["figures"]
        write_summary(name, out[name])
    return out


if __name__ == "__main__":  # python -m tandem_sim.scenarios.multiarm (from python/)
    print(json.dumps(_plain(reproduce()), indent=2))
