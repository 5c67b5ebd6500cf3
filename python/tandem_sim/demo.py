"""The flagship demo: two KUKA iiwa14 carry a box, push it into a compliant plate and retreat, under
the cooperative impedance controller of Caccavale & Villani (build/fmus/MultiArmImpedance.fmu),
co-simulated through fmpy with the MuJoCo plant scenes/dual_iiwa14.xml at 1 ms.

    python -m tandem_sim.demo [--short] [--out build/demo]      (from python/, or scripts/demo)

Writes into the output folder: object_pose.png, internal_wrench.png, contact_force.png,
joint_torques.png, scene.gif with the frames in frames/, figures.json (the key figures) and
index.html showing all of them. Every checked figure is measured on MuJoCo (box pose, plate
slide force, applied torques) or on the controller's status output; the controller's own estimate
of the internal wrench is shown next to the squeeze force measured by MuJoCo's wrist sensors.

The task is the built-in quintic trajectory of configs/MultiArmImpedance.toml (relative
waypoints): carry (lift 5 cm, draw back 5 cm), push (the desired box face ends 2 cm inside the
plate), hold, retreat to the start; `--short` runs the same waypoints on a compressed timeline.
"""

from __future__ import annotations

import argparse
import html
import json
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import paths  # noqa: E402
from .scenarios import multiarm as ma  # noqa: E402

OUT_DIR = paths.BUILD_DIR / "demo"
# status bits that mean the controller was not in nominal operation (see the FMU's `status`):
# fault active, non-finite state, state out of range, invalid wrench, invalid trajectory, sensor
# frozen, numerical failure, bad input shape
FAULT_BITS = 1 | 2 | 4 | 8 | 16 | 256 | 512 | 2048
STATUS_NAMES = {1: "fault active", 2: "non-finite joint state", 4: "joint state out of range", 8: "invalid wrench",
                16: "invalid trajectory", 32: "near singular", 64: "torque saturated", 128: "torque rate limited",
                256: "sensor frozen", 512: "numerical failure", 1024: "recovering", 2048: "bad input shape"}
# wrist-sensor low-pass cutoff of the demo (Hz): the configuration's (configs/MultiArmImpedance.toml).
# Before alpha_eps was raised to 30 the box chattered against the plate at ~125 Hz with 50 Hz and
# the demo ran at 20 Hz; now 50 Hz gives a steadier contact than 20 Hz (less filter lag).
SENSOR_CUTOFF_HZ = 50.0
# relative waypoints of the task (object centre offsets from the start, m), as in the config
CARRY = (0.0, -0.05, 0.05)
PUSH = (0.0, 0.07, 0.05)


@dataclass
class Timeline:
    """Phase lengths of the task, s."""

    start: float = 0.5     # hold at the start pose
    carry: float = 1.5     # free-space motion
    push: float = 2.0      # towards and into the plate
    hold: float = 1.0      # pressing
    retreat: float = 2.0   # back to the start pose
    settle: float = 0.5    # hold at the end

    @property
    def duration(self) -> float:
        return self.start + self.carry + self.push + self.hold + self.retreat + self.settle

    def phases(self) -> list[tuple[str, float, float]]:
        out, t = [], 0.0
        for name in ("start", "carry", "push", "hold", "retreat", "settle"):
            d = getattr(self, name)
            out.append((name, t, t + d))
            t += d
        return out

    def end_of(self, name: str) -> float:
        return dict((n, b) for n, _, b in self.phases())[name]


FULL = Timeline()
SHORT = Timeline(start=0.2, carry=0.8, push=1.0, hold=0.7, retreat=1.0, settle=0.3)


def controller_parameters(tl: Timeline, cutoff_hz: float = SENSOR_CUTOFF_HZ) -> dict:
    """FMU parameters of the demo: mode both (object + internal-force impedance), the task's waypoints."""
    zero = (0.0, 0.0, 0.0)
    return {"mode": ma.MODES["both"], "trajectory.use_builtin": True, "trajectory.start_time": tl.start,
            "arm1.sensor.cutoff_hz": cutoff_hz, "arm2.sensor.cutoff_hz": cutoff_hz,
            **ma.segments((CARRY, zero, tl.carry), (PUSH, zero, tl.push), (PUSH, zero, tl.hold),
                          (zero, zero, tl.retreat))}


def _stiffness(fmu, name: str) -> np.ndarray:
    axes = fmu.get(f"{name}.axes").reshape(3, 3)
    return axes.T @ np.diag(fmu.get(f"{name}.principal")) @ axes


# ---------------------------------------------------------------------------------------------
# the run
# ---------------------------------------------------------------------------------------------
def run(tl: Timeline, frame_every: int, cutoff_hz: float = SENSOR_CUTOFF_HZ, progress: bool = True) -> dict:
    """Closed loop of the whole task; returns the recorded series, the scene qpos at every
    `frame_every`-th step, and the figures of the plant and controller the analysis needs."""
    plant = ma.plant(plate=True)
    fmu = ma.controller(controller_parameters(tl, cutoff_hz), name="demo", plant=plant)
    k_object = _stiffness(fmu, "object_impedance.stiffness_p")
    plate = plant.geometry()["plate"]
    info = {
        "object_stiffness_y_N_per_m": float(k_object[1, 1]),
        "plate_stiffness_N_per_m": plate["stiffness"],
        "plate_surface_y_m": float(plant.site_pose("plate_surface")[0][1]),
        "object_half_y_m": float(plant.model.geom_size[plant._object_geom][1]),
        "effort_limits": plant.effort_limits.tolist(),
    }
    steps = int(round(tl.duration / ma.DT))
    frames, squeeze = [], np.zeros(steps)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=steps, desc="co-simulation (fmpy + MuJoCo, 1 ms)", unit="step", mininterval=0.25,
                   file=sys.stderr, dynamic_ncols=True)

    def on_step(k, t, pl):
        # the independent internal-force figure: squeeze along the box's x axis from MuJoCo's sensors
        f = [pl.flange_pose(j)[1] @ pl.wrenches()[j][:3] for j in range(2)]
        squeeze[k] = ma.squeeze_force(f, pl.object_rotation())
        if k % frame_every == 0:
            frames.append((t, pl.data.qpos.copy()))
        if bar is not None:
            bar.update(1)

    t0 = time.perf_counter()
    try:
        rec = ma.closed_loop(plant, fmu, tl.duration, on_step=on_step)
    finally:
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - t0
    fmu.free()
    rec["squeeze"] = squeeze[:len(rec["t"])]
    return {"rec": rec, "frames": frames, "info": info, "sim_wall_s": wall, "model": plant.model}


# ---------------------------------------------------------------------------------------------
# figures
# ---------------------------------------------------------------------------------------------
def contact_prediction(desired_y, info) -> np.ndarray:
    """Static force of the object impedance in series with the plate for the commanded penetration
    δ = max(0, y_d + b − s) (b: box half-depth, s: plate surface at rest): F = K_p K_e / (K_p + K_e) δ (N)."""
    k_p, k_e = info["object_stiffness_y_N_per_m"], info["plate_stiffness_N_per_m"]
    depth = np.maximum(0.0, np.asarray(desired_y) + info["object_half_y_m"] - info["plate_surface_y_m"])
    return k_p * k_e / (k_p + k_e) * depth


def key_figures(result: dict, tl: Timeline) -> dict:
    rec, info = result["rec"], result["info"]
    t = rec["t"]
    lim = np.asarray(info["effort_limits"])

    def at(time_s):
        return min(int(round(time_s / ma.DT)), len(t) - 1)

    err_p = np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1)
    err_a = np.degrees(ma.quat_angle(rec["object_quat"], rec["object.desired.quaternion"]))
    k_carry = at(tl.end_of("carry"))
    hold0, hold1 = tl.end_of("push"), tl.end_of("hold")
    # steady window: the last half of the hold
    win = (t >= 0.5 * (hold0 + hold1)) & (t < hold1)
    force = -rec["plate_force"]
    predicted = contact_prediction(rec["object.desired.position"][:, 1], info)
    f_meas, f_pred = float(force[win].mean()), float(predicted[win].mean())
    ratio = np.abs(rec["tau"]) / lim[None, :, :]
    bits = 0
    for s in rec["status"].astype(int):
        bits |= int(s)
    start = rec["object_pos"][0]
    goal = start + np.asarray(PUSH)
    return {
        "simulated_s": float(t[-1] + ma.DT), "steps": int(len(t)),
        "final_position_error_mm": float(err_p[-1] * 1e3), "final_angle_error_deg": float(err_a[-1]),
        "carry_position_error_mm": float(err_p[k_carry] * 1e3), "carry_angle_error_deg": float(err_a[k_carry]),
        "max_position_error_carry_mm": float(err_p[(t >= tl.start) & (t < tl.end_of("carry"))].max() * 1e3),
        "max_position_error_startup_mm": float(err_p[t < tl.start].max() * 1e3),
        "peak_internal_force_N": [float(rec["arm1.internal.force_norm"].max()), float(rec["arm2.internal.force_norm"].max())],
        # after the initial hold: without the start-up transient of the controller (filter and references settling)
        "peak_internal_force_task_N": [float(rec[f"arm{k}.internal.force_norm"][t >= tl.start].max()) for k in (1, 2)],
        "peak_internal_torque_Nm": [float(np.linalg.norm(rec[f"arm{k}.internal.torque"], axis=1).max()) for k in (1, 2)],
        "peak_squeeze_mujoco_N": float(np.abs(rec["squeeze"]).max()),
        "contact_force_N": f_meas, "contact_force_predicted_N": f_pred,
        "contact_force_relative_error": f_meas / f_pred - 1.0 if f_pred > 0 else float("nan"),
        "contact_force_ripple_N": float(force[win].max() - force[win].min()),
        "peak_contact_force_N": float(force.max()),
        "commanded_penetration_mm": float((goal[1] + info["object_half_y_m"] - info["plate_surface_y_m"]) * 1e3),
        "box_y_in_contact_mm": float(rec["object_pos"][win, 1].mean() * 1e3),
        "plate_deflection_mm": float(rec["plate_x"][win].mean() * 1e3),
        "peak_torque_ratio": float(ratio.max()),
        "peak_torque_ratio_per_arm": [float(ratio[:, k].max()) for k in range(2)],
        "peak_torque_joint": [int(np.unravel_index(np.argmax(ratio[:, k]), ratio[:, k].shape)[1]) + 1 for k in range(2)],
        "status_bits_seen": bits,
        "status_seen": [name for b, name in STATUS_NAMES.items() if bits & b],
        "fault": bool(bits & FAULT_BITS),
        "sim_wall_s": result["sim_wall_s"],
        "object_stiffness_N_per_m": info["object_stiffness_y_N_per_m"],
        "plate_stiffness_N_per_m": info["plate_stiffness_N_per_m"],
        "timeline_s": asdict(tl),
    }


def _shade(ax, tl: Timeline):
    colors = {"carry": "#e8f0fb", "push": "#fbeee0", "hold": "#f8dede", "retreat": "#e6f4e6"}
    for name, a, b in tl.phases():
        if name in colors:
            ax.axvspan(a, b, color=colors[name], lw=0, zorder=0)


def _phase_labels(ax, tl: Timeline):
    for name, a, b in tl.phases():
        if name in ("carry", "push", "hold", "retreat"):
            ax.text(0.5 * (a + b), 1.02, name, transform=ax.get_xaxis_transform(), ha="center", fontsize=8)


def _save(fig, path: Path) -> str:
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path.name


def plots(result: dict, tl: Timeline, out: Path) -> dict[str, str]:
    rec, info = result["rec"], result["info"]
    t = rec["t"]
    names = {}
    # object pose vs desired
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    for i, c in enumerate("xyz"):
        ax = axes[i]
        _shade(ax, tl)
        ax.plot(t, rec["object_pos"][:, i] * 1e3, lw=1.4, label="box (MuJoCo)")
        ax.plot(t, rec["object.desired.position"][:, i] * 1e3, "k--", lw=1.0, label="desired")
        ax.plot(t, rec["object.reference.position"][:, i] * 1e3, ":", color="tab:red", lw=1.2,
                label="reference after the object impedance")
        ax.set_ylabel(f"{c} (mm)")
        ax.grid(alpha=0.3)
    surface = (info["plate_surface_y_m"] - info["object_half_y_m"]) * 1e3
    axes[1].axhline(surface, color="tab:green", lw=0.8, label="box face touches the plate")
    axes[1].legend(fontsize=7, loc="upper left")
    _shade(axes[3], tl)
    axes[3].semilogy(t, np.maximum(np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1) * 1e3, 1e-4),
                     label="|p_d − p| (mm)")
    axes[3].semilogy(t, np.maximum(np.degrees(ma.quat_angle(rec["object_quat"], rec["object.desired.quaternion"])), 1e-5),
                     label="angle error (deg)")
    axes[3].set_ylabel("error")
    axes[3].legend(fontsize=7)
    axes[3].grid(alpha=0.3, which="both")
    axes[3].set_xlabel("t (s)")
    _phase_labels(axes[0], tl)
    axes[0].set_title("object pose: MuJoCo box vs desired (the offset in contact is the impedance's yield)", pad=16)
    names["object_pose"] = _save(fig, out / "object_pose.png")

    # internal wrench per arm
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for k in (1, 2):
        ax = axes[k - 1]
        _shade(ax, tl)
        f = rec[f"arm{k}.internal.force"]
        for i, c in enumerate("xyz"):
            ax.plot(t, f[:, i], lw=1.0, label=f"f_I{k},{c}")
        ax.plot(t, rec[f"arm{k}.internal.force_norm"], "k", lw=1.2, label=f"|f_I{k}|")
        ax.set_ylabel(f"arm {k} internal force (N)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=4, loc="upper left")
    ax = axes[2]
    _shade(ax, tl)
    for k in (1, 2):
        ax.plot(t, np.linalg.norm(rec[f"arm{k}.internal.torque"], axis=1), lw=1.0, label=f"|μ_I{k}| (N m), controller")
    ax.plot(t, rec["squeeze"], lw=1.0, color="tab:purple", label="squeeze (N), MuJoCo wrist sensors")
    ax.set_ylabel("internal moment / squeeze")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    ax.set_xlabel("t (s)")
    _phase_labels(axes[0], tl)
    axes[0].set_title("internal wrench of each arm (controller's h_I = V V† h), and the squeeze MuJoCo measures", pad=16)
    names["internal_wrench"] = _save(fig, out / "internal_wrench.png")

    # contact force vs prediction
    fig, ax = plt.subplots(figsize=(9, 3.8))
    _shade(ax, tl)
    ax.plot(t, -rec["plate_force"], lw=1.4, label="measured: K x + D ẋ of the plate slide (MuJoCo)")
    ax.plot(t, contact_prediction(rec["object.desired.position"][:, 1], info), "k--", lw=1.0,
            label="predicted: K_pe K_plate / (K_pe + K_plate) × commanded penetration")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("contact force (N)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    _phase_labels(ax, tl)
    names["contact_force"] = _save(fig, out / "contact_force.png")

    # joint torques against their limits
    lim = np.asarray(info["effort_limits"])
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for k in range(2):
        ax = axes[k]
        _shade(ax, tl)
        for j in range(lim.shape[1]):
            ax.plot(t, rec["tau"][:, k, j] / lim[k, j], lw=0.9, label=f"joint {j + 1} ({lim[k, j]:g} N m)")
        ax.axhline(1.0, color="r", ls=":", lw=1)
        ax.axhline(-1.0, color="r", ls=":", lw=1)
        ax.set_ylim(-1.1, 1.1)
        ax.set_ylabel(f"arm {k + 1}: τ / limit")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5, ncol=4, loc="lower left")
    axes[1].set_xlabel("t (s)")
    _phase_labels(axes[0], tl)
    axes[0].set_title("joint torques as a fraction of their limits (URDF efforts)", pad=16)
    names["joint_torques"] = _save(fig, out / "joint_torques.png")
    return names


def animation(result: dict, out: Path, width: int, height: int, fps: float) -> dict:
    """Frames of the recorded scene (MuJoCo's renderer, or matplotlib where no GL backend works)."""
    import mujoco
    from PIL import Image

    from .render import SceneRenderer, save_gif

    model = result["model"]
    data = mujoco.MjData(model)
    frame_dir = out / "frames"
    frame_dir.mkdir(parents=True, exist_ok=True)
    for old in frame_dir.glob("frame_*.png"):
        old.unlink()
    images = []
    t0 = time.perf_counter()
    # a view across the push direction, so that the box's approach to the plate shows
    camera = mujoco.MjvCamera()
    camera.lookat[:] = (0.0, 0.05, 0.5)
    camera.azimuth, camera.elevation, camera.distance = 60.0, -25.0, 2.1
    with SceneRenderer(model, width, height) as renderer:
        if renderer._renderer is not None:
            # software GL here: shadows and reflections double the time per frame
            flags = renderer._renderer.scene.flags
            flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
            flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        for i, (_, qpos) in enumerate(result["frames"]):
            data.qpos[:] = qpos
            mujoco.mj_forward(model, data)
            img = renderer.render(data, camera if renderer.backend != "matplotlib" else "overview")
            Image.fromarray(img).save(frame_dir / f"frame_{i:04d}.png")
            images.append(img)
        backend, error = renderer.backend, renderer.error
    save_gif(images, out / "scene.gif", fps=fps)
    times = [t for t, _ in result["frames"]]
    return {"backend": backend, "error": error, "frames": len(images), "render_wall_s": time.perf_counter() - t0,
            "gif": "scene.gif", "frame_dir": "frames", "frame_times_s": times}


# ---------------------------------------------------------------------------------------------
# the page
# ---------------------------------------------------------------------------------------------
def _pair(values, fmt: str, unit: str) -> str:
    """'a unit / b unit' of two per-arm values."""
    return " / ".join(f"{v:{fmt}} {unit}" for v in values)


def write_html(out: Path, fig: dict, plot_files: dict, anim: dict, short: bool) -> Path:
    f = fig
    pose = "{:.4f} mm, {:.5f}°".format
    joints = " / ".join(f"{r:.3f} (joint {j})" for r, j in zip(f["peak_torque_ratio_per_arm"], f["peak_torque_joint"]))
    contact = (f"{f['contact_force_N']:.3f} N / {f['contact_force_predicted_N']:.3f} N "
               f"({100 * f['contact_force_relative_error']:+.2f} %)")
    walls = f"{f['sim_wall_s']:.1f} s / {anim['render_wall_s']:.1f} s / {f['wall_s']:.1f} s"
    renderer = anim["backend"] + (f" (MuJoCo not used: {anim['error']})" if anim["backend"] == "matplotlib" else "")
    rows = [
        ("final object pose error (after the retreat)", pose(f["final_position_error_mm"], f["final_angle_error_deg"])),
        ("object pose error at the end of the carry", pose(f["carry_position_error_mm"], f["carry_angle_error_deg"])),
        ("largest position error during the carry; during the initial hold",
         f"{f['max_position_error_carry_mm']:.3f} mm; {f['max_position_error_startup_mm']:.3f} mm"),
        ("peak internal force, arm 1 / arm 2 (controller)", _pair(f["peak_internal_force_N"], ".2f", "N")),
        ("peak internal force after the initial hold, arm 1 / arm 2", _pair(f["peak_internal_force_task_N"], ".2f", "N")),
        ("peak internal moment, arm 1 / arm 2 (controller)", _pair(f["peak_internal_torque_Nm"], ".3f", "N m")),
        ("peak squeeze between the flanges (MuJoCo sensors)", f"{f['peak_squeeze_mujoco_N']:.2f} N"),
        ("steady contact force: measured / predicted", contact),
        ("contact force ripple (peak to peak, steady window)", f"{f['contact_force_ripple_N']:.3f} N"),
        ("commanded penetration; plate deflection",
         f"{f['commanded_penetration_mm']:.1f} mm; {f['plate_deflection_mm']:.2f} mm"),
        ("peak |τ| / limit, arm 1 / arm 2", joints),
        ("controller status bits seen", ", ".join(f["status_seen"]) or "none"),
        ("fault", "yes" if f["fault"] else "no"),
        ("simulated time; steps", f"{f['simulated_s']:.2f} s; {f['steps']} × 1 ms"),
        ("wall time: co-simulation / rendering / whole demo", walls),
        ("renderer", renderer),
    ]
    table = "\n".join(f"<tr><th>{html.escape(a)}</th><td>{html.escape(b)}</td></tr>" for a, b in rows)
    k_e, k_p = fig["object_stiffness_N_per_m"], fig["plate_stiffness_N_per_m"]
    tl = fig["timeline_s"]
    phases = ", ".join(f"{k} {v:g} s" for k, v in tl.items())
    images = "\n".join(f'<figure><img src="{html.escape(f)}" alt="{html.escape(n)}"><figcaption>{html.escape(n.replace("_", " "))}'
                       f"</figcaption></figure>" for n, f in plot_files.items())
    stills = ""
    times = anim.get("frame_times_s", [])
    if times:
        picks = []
        for label, at in (("end of the carry", tl["start"] + tl["carry"]),
                          ("pressing", tl["start"] + tl["carry"] + tl["push"] + 0.5 * tl["hold"]), ("end", times[-1])):
            i = int(np.argmin(np.abs(np.asarray(times) - at)))
            picks.append(f'<figure style="display:inline-block;margin:0 6px"><img src="{anim["frame_dir"]}/frame_{i:04d}.png" '
                         f'width="300" alt="{label}"><figcaption>{label}, t = {times[i]:.2f} s</figcaption></figure>')
        stills = "".join(picks)
    page = f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>tandem: cooperative impedance control demo</title>
<style>
body {{ font-family: sans-serif; max-width: 980px; margin: 2em auto; color: #222; line-height: 1.45; }}
table {{ border-collapse: collapse; margin: 1em 0; }} th, td {{ border: 1px solid #ccc; padding: 4px 8px; text-align: left; }}
th {{ background: #f4f4f4; font-weight: normal; }} img {{ max-width: 100%; }} figure {{ margin: 1.5em 0; }}
code {{ background: #f4f4f4; padding: 0 3px; }}
</style></head><body>
<h1>Two iiwa14 carrying a box under cooperative impedance control{' (short run)' if short else ''}</h1>
<p>The controller is the FMI 2.0 co-simulation FMU <code>MultiArmImpedance</code> (Caccavale &amp; Villani:
object impedance and internal-force impedance through the grasp matrix, mode <code>both</code>), loaded by
fmpy and stepped every 1 ms against the MuJoCo plant <code>scenes/dual_iiwa14.xml</code> (torque motors, box
welded to both flanges, wrist force/torque sensors, a plate on a spring-damper slide). The FMU runs its
built-in quintic trajectory through relative waypoints: carry (lift 5 cm, draw back 5 cm), push (the
desired box face ends {fig['commanded_penetration_mm']:.0f} mm inside the plate), hold, retreat to the start.
Phases: {html.escape(phases)}. Wrist-sensor low-pass cutoff {SENSOR_CUTOFF_HZ:g} Hz.</p>
<h2>Key figures</h2>
<table>{table}</table>
<p><b>Contact force prediction.</b> At rest the object impedance (eq. 22 at steady state) and the plate
act in series: K_pe (y_d − y) = F = K_plate x with x the plate's deflection, so
<code>F = K_pe K_plate / (K_pe + K_plate) · δ</code> with δ = y_d + b − s the commanded penetration (y_d the
desired box centre, b = half the box depth, s the plate surface at rest); here K_pe = {k_e:g} N/m (object
stiffness along y), K_plate = {k_p:g} N/m, so F = {k_e * k_p / (k_e + k_p):.1f} N/m × δ. The measured force is
K x + D ẋ of MuJoCo's plate slide (frictionless contact, so this is the whole contact force at rest),
averaged over the second half of the hold. The pose errors are MuJoCo's box against the desired pose; the
internal wrench is the controller's estimate, the squeeze (the force pair along the box's x axis) comes
from MuJoCo's wrist sensors. The internal-force peak in the first ~20 ms is a start-up transient: the plant
starts with zero torques, so the first wrist readings (which initialise the sensor filter) are those of
arms falling with the box, not of a static hold; it has decayed before the carry starts.</p>
<h2>Scene</h2>
<p><img src="{html.escape(anim['gif'])}" alt="animation"><br>{anim['frames']} frames
({html.escape(anim['backend'])}); single frames in <code>{html.escape(anim['frame_dir'])}/</code>.</p>
<p>{stills}</p>
<h2>Plots</h2>
{images}
<p>Figures as JSON: <code>figures.json</code>.</p>
</body></html>
"""
    path = out / "index.html"
    path.write_text(page)
    return path


# ---------------------------------------------------------------------------------------------
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="tandem_sim.demo", description=__doc__.split("\n\n")[0])
    ap.add_argument("--short", action="store_true", help="compressed timeline and fewer, smaller frames (CI)")
    ap.add_argument("--out", type=Path, default=OUT_DIR, help=f"output folder (default {OUT_DIR})")
    ap.add_argument("--fps", type=float, default=None, help="animation frames per simulated second")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)
    t_start = time.perf_counter()
    if not ma.FMU_PATH.is_file():
        print(f"error: {ma.FMU_PATH} is missing; build it with "
              "`cargo run --release --bin fmu-package -- --all --out build/fmus`", file=sys.stderr)
        return 2
    tl = SHORT if args.short else FULL
    fps = args.fps or (5.0 if args.short else 10.0)
    width, height = (400, 300) if args.short else (640, 480)
    frame_every = max(1, int(round(1.0 / (fps * ma.DT))))
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    result = run(tl, frame_every, progress=not args.no_progress)
    fig = key_figures(result, tl)
    plot_files = plots(result, tl, out)
    print(f"rendering {len(result['frames'])} frames ...", file=sys.stderr)
    anim = animation(result, out, width, height, fps=fps)
    fig["render"] = anim
    fig["wall_s"] = time.perf_counter() - t_start
    fig["plots"] = plot_files
    fig["short"] = bool(args.short)
    (out / "figures.json").write_text(json.dumps(ma._plain(fig), indent=2, sort_keys=True) + "\n")
    page = write_html(out, fig, plot_files, anim, args.short)
    print(f"final object pose error    {fig['final_position_error_mm']:.4f} mm, {fig['final_angle_error_deg']:.5f} deg\n"
          f"peak internal force        arm 1 {fig['peak_internal_force_N'][0]:.2f} N, arm 2 {fig['peak_internal_force_N'][1]:.2f} N "
          f"(after the initial hold {fig['peak_internal_force_task_N'][0]:.2f} N, {fig['peak_internal_force_task_N'][1]:.2f} N)\n"
          f"contact force              {fig['contact_force_N']:.3f} N measured, {fig['contact_force_predicted_N']:.3f} N predicted "
          f"({100 * fig['contact_force_relative_error']:+.2f} %)\n"
          f"peak |tau| / limit         {fig['peak_torque_ratio']:.3f}\n"
          f"status                     {', '.join(fig['status_seen']) or 'nominal'}{' (FAULT)' if fig['fault'] else ''}\n"
          f"wall time                  {fig['wall_s']:.1f} s (co-simulation {fig['sim_wall_s']:.1f} s, "
          f"rendering {anim['render_wall_s']:.1f} s, {anim['backend']})\n"
          f"open {page}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
