"""The cell file: a user's arms, object, grasps, surface and gains, read from one TOML file
(cells/TEMPLATE.toml documents every key). Every mistake becomes a `CellError` with one line
naming the file, the key and the cause.

Frames: the world is the cell's frame (z up, gravity −z unless given). The object frame has its
origin at the object's centre of mass and its axes along the box's edges (a cylinder's axis is z).
A grasp is the flange frame's pose in the object frame.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..urdf import rotation_from_rpy

# the wrench conventions a wrist sensor may have; the controller's own is "flange_on_object"
CONVENTIONS = ("flange_on_object", "object_on_flange")
# where an arm's wrench comes from: its wrist sensor, or its joint torque sensors (no wrist sensor)
SENSING = ("wrist_ft", "joint_torque")
MODES = ("positional", "object_impedance", "internal_impedance", "both")
FACES = {"+x": (1, 0, 0), "-x": (-1, 0, 0), "+y": (0, 1, 0), "-y": (0, -1, 0), "+z": (0, 0, 1), "-z": (0, 0, -1)}


class CellError(ValueError):
    """A cell that cannot be used; the message is one line that names the cause."""


@dataclass
class ArmSpec:
    # arm name in the FMUs: arm1, arm2, ...
    name: str
    # URDF file, absolute
    urdf: Path
    # grasp (flange) frame: a URDF link
    flange: str
    # wrist-sensor frame: a URDF link (default: the flange)
    sensor: str
    # what the sensor reports: one of CONVENTIONS
    convention: str
    # base pose in the world: xyz (m), roll-pitch-yaw (rad)
    base_xyz: np.ndarray
    base_rpy: np.ndarray
    # one of SENSING
    sensing: str = "wrist_ft"
    # grasp: the face ("+x", ...), a standoff along its normal (m) and a roll about the approach (rad),
    # or an explicit flange pose in the object frame
    face: str | None = None
    standoff: float = 0.0
    roll: float = 0.0
    grasp_xyz: np.ndarray | None = None
    grasp_rpy: np.ndarray | None = None
    # preferred posture for the inverse kinematics (rad), or None
    q_preferred: np.ndarray | None = None


@dataclass
class ObjectSpec:
    shape: str  # "box" or "cylinder"
    # box edge lengths (m, 3); a cylinder: (2 r, 2 r, length)
    size: np.ndarray
    mass: float
    # inertia about the centre of mass, object frame (3 x 3), kg m^2
    inertia: np.ndarray
    # centre of mass relative to the geometric centre, object frame, m (3)
    com: np.ndarray
    # home pose of the object frame (centre of mass): xyz (m), rpy (rad)
    xyz: np.ndarray
    rpy: np.ndarray

    @property
    def rotation(self) -> np.ndarray:
        return rotation_from_rpy(self.rpy)


@dataclass
class SurfaceSpec:
    # unit direction in which the object pushes the surface, world (3)
    normal: np.ndarray
    # free gap between the object's face and the surface at the home pose, m
    gap: float
    # spring K (N/m), damper D (N s/m) and mass (kg) of the surface's slide
    stiffness: float
    damping: float
    mass: float


@dataclass
class Cell:
    name: str
    path: Path
    arms: list[ArmSpec]
    object: ObjectSpec
    surface: SurfaceSpec | None
    mode: str
    gravity: np.ndarray
    control_period: float
    # gain-rule inputs (docs/cells.md): inner bandwidth (rad/s), object-impedance settling
    inner_bandwidth: float
    weight_sag: float
    # the controller TOML tables the user gives explicitly (merged over the derived ones)
    controller: dict = field(default_factory=dict)
    # verify: scenario sizes (m, rad) or None for the derived ones
    verify: dict = field(default_factory=dict)


def _err(path: Path, key: str, cause: str) -> CellError:
    return CellError(f"{path}: {key}: {cause}")


def _vec(path: Path, table: dict, key: str, n: int, where: str, default=None) -> np.ndarray | None:
    if key not in table:
        if default is None:
            return None
        return np.asarray(default, float)
    v = table[key]
    try:
        a = np.asarray(v, float)
    except (TypeError, ValueError):
        raise _err(path, f"{where}{key}", f"expected {n} numbers, got {v!r}") from None
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise _err(path, f"{where}{key}", f"expected {n} finite numbers, got {v!r}")
    return a


def _positive(path: Path, table: dict, key: str, where: str, default=None) -> float:
    v = table.get(key, default)
    if v is None:
        raise _err(path, f"{where}{key}", "missing")
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not (math.isfinite(v) and v > 0):
        raise _err(path, f"{where}{key}", f"must be a positive number, got {v!r}")
    return float(v)


def _known(path: Path, table: dict, keys: set[str], where: str):
    extra = sorted(set(table) - keys)
    if extra:
        raise _err(path, where.rstrip(".") or "top level", f"unknown key {extra[0]!r} (known: {', '.join(sorted(keys))})")


def _object(path: Path, t: dict) -> ObjectSpec:
    w = "object."
    _known(path, t, {"shape", "size", "radius", "length", "mass", "inertia", "com", "xyz", "rpy"}, w)
    shape = t.get("shape", "box")
    mass = _positive(path, t, "mass", w)
    if shape == "box":
        size = _vec(path, t, "size", 3, w)
        if size is None or np.any(size <= 0):
            raise _err(path, w + "size", "a box needs size = [a, b, c] > 0 (m)")
        a, b, c = size
        inertia = mass / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])
    elif shape == "cylinder":
        r, length = _positive(path, t, "radius", w), _positive(path, t, "length", w)
        size = np.array([2 * r, 2 * r, length])
        side = mass * (3 * r * r + length * length) / 12.0
        inertia = np.diag([side, side, mass * r * r / 2.0])
    else:
        raise _err(path, w + "shape", f"{shape!r} is not a shape: use \"box\" or \"cylinder\"")
    com = _vec(path, t, "com", 3, w, default=[0.0, 0.0, 0.0])
    if "inertia" in t:
        raw = t["inertia"]
        try:
            m = np.asarray(raw, float)
        except (TypeError, ValueError):
            m = np.zeros(0)
        if m.shape == (3,):
            m = np.diag(m)
        if m.shape != (3, 3) or not np.all(np.isfinite(m)):
            raise _err(path, w + "inertia", f"expected [Ixx, Iyy, Izz] or a 3 x 3 matrix, got {raw!r}")
        if not np.allclose(m, m.T, atol=1e-12) or np.linalg.eigvalsh(m).min() <= 0:
            raise _err(path, w + "inertia", "must be symmetric positive definite (kg m^2)")
        ev = np.linalg.eigvalsh(m)
        if ev[0] + ev[1] < ev[2] * (1 - 1e-9):
            raise _err(path, w + "inertia", f"principal moments {ev.round(6).tolist()} break the triangle inequality")
        inertia = m
    xyz = _vec(path, t, "xyz", 3, w)
    if xyz is None:
        raise _err(path, w + "xyz", "missing: the object's home position (m)")
    return ObjectSpec(shape, size, mass, inertia, com, xyz, _vec(path, t, "rpy", 3, w, default=[0.0, 0.0, 0.0]))


def _arm(path: Path, k: int, t: dict) -> ArmSpec:
    w = f"arms[{k}]."
    _known(path, t, {"urdf", "flange", "sensor", "wrench", "sensing", "base_xyz", "base_rpy", "grasp", "q_preferred"}, w)
    if "urdf" not in t:
        raise _err(path, w + "urdf", "missing: the arm's URDF file")
    urdf = (path.parent / t["urdf"]).resolve()
    if not urdf.is_file():
        raise _err(path, w + "urdf", f"no such file {urdf}")
    if "flange" not in t:
        raise _err(path, w + "flange", "missing: the URDF link the object is grasped at")
    convention = t.get("wrench", "flange_on_object")
    if convention not in CONVENTIONS:
        raise _err(path, w + "wrench", f"{convention!r} is not a wrench convention: use one of {', '.join(CONVENTIONS)} "
                   "(the wrench the flange applies to the object, or the object to the flange, as the sensor reports it)")
    base_xyz = _vec(path, t, "base_xyz", 3, w, default=[0.0, 0.0, 0.0])
    base_rpy = _vec(path, t, "base_rpy", 3, w, default=[0.0, 0.0, 0.0])
    sensing = t.get("sensing", "wrist_ft")
    if sensing not in SENSING:
        raise _err(path, w + "sensing", f"{sensing!r} is not a sensing source: use one of {', '.join(SENSING)}")
    arm = ArmSpec(f"arm{k + 1}", urdf, t["flange"], t.get("sensor", t["flange"]), convention, base_xyz, base_rpy,
                  sensing=sensing)
    g = t.get("grasp", {})
    if not isinstance(g, dict):
        raise _err(path, w + "grasp", "expected a table, e.g. { face = \"-x\" }")
    _known(path, g, {"face", "standoff", "roll", "xyz", "rpy"}, w + "grasp.")
    if "xyz" in g or "rpy" in g:
        arm.grasp_xyz = _vec(path, g, "xyz", 3, w + "grasp.", default=[0.0, 0.0, 0.0])
        arm.grasp_rpy = _vec(path, g, "rpy", 3, w + "grasp.", default=[0.0, 0.0, 0.0])
    else:
        face = g.get("face")
        if face is not None and face not in FACES:
            raise _err(path, w + "grasp.face", f"{face!r}: use one of {', '.join(FACES)}")
        arm.face = face
        arm.standoff = float(g.get("standoff", 0.0))
        arm.roll = float(g.get("roll", 0.0))
    if "q_preferred" in t:
        arm.q_preferred = np.asarray(t["q_preferred"], float)
    return arm


def load_cell(path: str | Path) -> Cell:
    """Reads and checks a cell file (the URDFs are checked by `robots.load_robots`)."""
    path = Path(path).resolve()
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise CellError(f"{path}: no such cell file") from None
    except tomllib.TOMLDecodeError as e:
        raise CellError(f"{path}: not valid TOML: {e}") from None
    _known(path, data, {"name", "mode", "gravity", "control_period", "arms", "object", "surface", "gains", "controller",
                        "verify"}, "")
    name = data.get("name", path.stem)
    if not isinstance(name, str) or not name.replace("_", "").isalnum():
        raise _err(path, "name", f"{name!r}: letters, digits and _ only (it names the FMUs)")
    arms_t = data.get("arms", [])
    if not isinstance(arms_t, list) or len(arms_t) < 2:
        raise _err(path, "arms", f"a cell needs at least two [[arms]], found {len(arms_t) if isinstance(arms_t, list) else 0}")
    if len(arms_t) > 8:
        raise _err(path, "arms", f"{len(arms_t)} arms: at most 8")
    arms = [_arm(path, k, t) for k, t in enumerate(arms_t)]
    if "object" not in data:
        raise _err(path, "object", "missing [object]")
    obj = _object(path, data["object"])
    surface = None
    if "surface" in data:
        s = data["surface"]
        _known(path, s, {"normal", "gap", "stiffness", "damping", "mass"}, "surface.")
        n = _vec(path, s, "normal", 3, "surface.")
        if n is None or np.linalg.norm(n) < 1e-9:
            raise _err(path, "surface.normal", "missing or zero: the direction in which the object pushes the surface")
        surface = SurfaceSpec(n / np.linalg.norm(n), float(s.get("gap", 0.05)), _positive(path, s, "stiffness", "surface."),
                              _positive(path, s, "damping", "surface."), _positive(path, s, "mass", "surface.", 0.5))
    mode = data.get("mode", "both")
    if mode not in MODES:
        raise _err(path, "mode", f"{mode!r}: use one of {', '.join(MODES)}")
    gains = data.get("gains", {})
    _known(path, gains, {"inner_bandwidth", "weight_sag"}, "gains.")
    gravity = _vec(path, data, "gravity", 3, "", default=[0.0, 0.0, -9.81])
    return Cell(name, path, arms, obj, surface, mode, gravity, _positive(path, data, "control_period", "", 0.001),
                _positive(path, gains, "inner_bandwidth", "gains.", 30.0), _positive(path, gains, "weight_sag", "gains.", 0.02),
                data.get("controller", {}), data.get("verify", {}))
