"""The cell's robots as both sides read them: the crate's URDF loader (through the `dynamics-probe`
binary, so the controller's own parser decides what is accepted) and the scene builder's reader."""

from __future__ import annotations

import json
import subprocess
from dataclasses import dataclass
from pathlib import Path

from .. import paths
from ..urdf import Robot, load_urdf
from .spec import ArmSpec, Cell, CellError

PROBE = paths.REPO_ROOT / "target" / "release" / "dynamics-probe"


@dataclass
class LoadedArm:
    spec: ArmSpec
    # the scene builder's reading of the URDF
    robot: Robot
    # the crate's reading: {"nv", "joints", "frames", ...} (dynamics-probe "describe")
    described: dict


def describe(urdf: Path, frame: str) -> dict:
    """What the crate's loader reads from `urdf`; CellError with its one-line message if it refuses."""
    if not PROBE.is_file():
        raise CellError(f"{PROBE} is missing: run `cargo build --release --bins` (scripts/cell does)")
    req = json.dumps({"urdf": str(urdf), "frame": frame, "describe": True})
    out = subprocess.run([str(PROBE)], input=req, capture_output=True, text=True)
    if out.returncode != 0:
        msg = out.stderr.strip().splitlines()[-1] if out.stderr.strip() else f"exit status {out.returncode}"
        msg = msg.removeprefix("dynamics-probe: ")
        # the probe names the file itself where the URDF or the frame is the cause
        raise CellError(msg if msg.startswith(f"{urdf}: ") else f"{urdf}: {msg}")
    return json.loads(out.stdout)


UNKNOWN_FRAME = "does not exist; known frames: "


def load_robots(cell: Cell) -> list[LoadedArm]:
    """Loads every arm's URDF with both readers and checks its frames, joints and efforts."""
    arms = []
    for a in cell.arms:
        try:
            d = describe(a.urdf, a.flange)
        except CellError as e:
            # the probe refuses a flange that is not a frame, listing the frames
            if UNKNOWN_FRAME not in str(e):
                raise
            frames = str(e).split(UNKNOWN_FRAME, 1)[1]
            raise CellError(f"{cell.path}: {a.name}.flange: {a.urdf.name} has no frame {a.flange!r} "
                            f"(its frames: {frames})") from None
        frames = d["frames"]
        for key, frame in (("flange", a.flange), ("sensor", a.sensor)):
            if frame not in frames:
                raise CellError(f"{cell.path}: {a.name}.{key}: {a.urdf.name} has no frame {frame!r} "
                                f"(its frames: {', '.join(frames)})")
        if d["nv"] < 6:
            raise CellError(f"{cell.path}: {a.name}: {a.urdf.name} has {d['nv']} moving joints; holding an object "
                            "in six degrees of freedom needs at least 6")
        try:
            robot = load_urdf(a.urdf)
        except Exception as e:  # the crate accepted it; the scene reader must too
            raise CellError(f"{a.urdf}: the scene builder cannot read it: {e}") from None
        names = [j.name for j in robot.moving_joints()]
        if names != d["joints"]:
            raise CellError(f"{a.urdf}: the crate and the scene builder order the joints differently "
                            f"({d['joints']} vs {names})")
        for j in robot.moving_joints():
            if j.limit is None or not j.limit.effort > 0:
                raise CellError(f"{a.urdf}: joint {j.name!r} has no <limit effort> > 0 (a torque-controlled arm needs one)")
        arms.append(LoadedArm(a, robot, d))
    return arms


def summary(arm: LoadedArm) -> str:
    """The `check` printout of one arm: joints with limits and efforts, frames, total mass."""
    r = arm.robot
    mass = sum(i.mass for i in r.links.values() if i is not None)
    lines = [f"{arm.spec.name}: {arm.spec.urdf} ({r.name}), {arm.described['nv']} joints, {mass:.3f} kg in all, "
             f"flange {arm.spec.flange!r}, sensor {arm.spec.sensor!r} ({arm.spec.convention})"]
    for j in r.moving_joints():
        lim = j.limit
        lines.append(f"  {j.name:<24} {j.kind:<10} [{lim.lower:+.4f}, {lim.upper:+.4f}] rad   effort {lim.effort:g} N m"
                     f"   velocity {lim.velocity:g} rad/s")
    lines.append(f"  frames: {', '.join(arm.described['frames'])}")
    return "\n".join(lines)
