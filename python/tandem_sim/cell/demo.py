"""`demo`: the cell carries its object (up and turned), pushes it into the surface if it has one,
and brings it back, co-simulated on MuJoCo through the cell's controller FMU. Writes into
build/cells/<name>/demo/: object_pose.png, joint_torques.png, contact_force.png (with a surface),
frames/*.png and scene.gif (MuJoCo's renderer, or matplotlib where no GL backend works)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from ..render import render_trajectory, save_gif  # noqa: E402
from ..scenarios.multiarm import segments  # noqa: E402
from .build import build, home  # noqa: E402
from .loop import CellPlant, controller, run  # noqa: E402


def demo(cell_path: str | Path, frame_every: int = 100) -> list[Path]:
    built = build(cell_path, home(cell_path))
    h = built["home"]
    cell = h.cell
    out = built["dir"] / "demo"
    out.mkdir(parents=True, exist_ok=True)
    plant = CellPlant(built["scene"], [a.convention == "object_on_flange" for a in cell.arms])
    lift = [0.0, 0.0, 0.05]
    goals = [(lift, [0.0, 0.0, 0.2], 1.5)]
    if h.geo.surface is not None:
        push = list(np.asarray(lift) + h.geo.surface.normal * (cell.surface.gap + 0.02))
        goals += [(push, [0.0, 0.0, 0.0], 2.0), (push, [0.0, 0.0, 0.0], 1.0)]
    goals.append(([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 2.0))
    fmu = controller(built["controller"], plant, {"trajectory.use_builtin": True, "trajectory.start_time": 0.5,
                                                  **segments(*goals)})
    duration = 0.5 + sum(g[2] for g in goals) + 0.5
    rec = run(plant, fmu, duration, cell.control_period, frame_every=frame_every,
              outputs=[f"arm{k + 1}.tau" for k in range(len(cell.arms))])
    fmu.free()
    files = []
    t = rec["t"]
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for i, axis in enumerate("xyz"):
        ax.plot(t, rec["pos"][:, i] - rec["pos"][0, i], label=f"object {axis} − start (MuJoCo)")
    ax.set(xlabel="t (s)", ylabel="m", title=f"{cell.name}: object position")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "object_pose.png", dpi=90)
    plt.close(fig)
    files.append(out / "object_pose.png")
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for k, e in enumerate(plant.effort):
        tau = rec[f"arm{k + 1}.tau"]
        ax.plot(t, np.max(np.abs(tau) / e, axis=1), label=f"arm{k + 1}: max |τ_i| / effort_i")
    ax.set(xlabel="t (s)", ylabel="share of effort", title=f"{cell.name}: joint torques")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "joint_torques.png", dpi=90)
    plt.close(fig)
    files.append(out / "joint_torques.png")
    if h.geo.surface is not None:
        fig, ax = plt.subplots(figsize=(8, 3.5))
        ax.plot(t, -rec["plate_force"], label="surface force (MuJoCo)")
        ax.set(xlabel="t (s)", ylabel="N", title=f"{cell.name}: contact force")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / "contact_force.png", dpi=90)
        plt.close(fig)
        files.append(out / "contact_force.png")
    frames, _ = render_trajectory(plant.model, rec["frames"], out / "frames", width=480, height=360)
    files.append(save_gif(frames, out / "scene.gif", fps=10))
    return files
