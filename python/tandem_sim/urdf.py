"""A small URDF reader: the rigid-body figures (joints, origins, axes, limits, inertials) that the
MJCF builders copy, so that the MuJoCo plant and the Rust controller read one source."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class Origin:
    # translation of the child frame in the parent frame, m (3)
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    # fixed-axis roll-pitch-yaw of the child frame, R = Rz(y) Ry(p) Rx(r), rad (3)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)

    # homogeneous transform parent_T_child (4 x 4)
    def matrix(self) -> np.ndarray:
        t = np.eye(4)
        t[:3, :3] = rotation_from_rpy(self.rpy)
        t[:3, 3] = self.xyz
        return t


@dataclass(frozen=True)
class Inertial:
    origin: Origin
    # mass, kg
    mass: float
    # inertia about the centre of mass in the inertial frame: ixx, iyy, izz, ixy, ixz, iyz, kg m^2
    inertia: tuple[float, float, float, float, float, float]


@dataclass(frozen=True)
class Limit:
    lower: float
    upper: float
    # |tau| bound, N m (or N for prismatic joints)
    effort: float
    # |qdot| bound, rad/s (or m/s)
    velocity: float


@dataclass(frozen=True)
class Joint:
    name: str
    # "revolute", "continuous", "prismatic" or "fixed"
    kind: str
    parent: str
    child: str
    origin: Origin
    # unit axis in the child frame (3)
    axis: tuple[float, float, float]
    limit: Limit | None


@dataclass
class Robot:
    name: str
    links: dict[str, Inertial | None]
    joints: list[Joint]
    root: str
    children: dict[str, list[Joint]] = field(default_factory=dict)

    # actuated joints in depth-first order from the root (the order of q)
    def moving_joints(self) -> list[Joint]:
        out: list[Joint] = []

        def visit(link: str) -> None:
            for j in self.children.get(link, []):
                if j.kind != "fixed":
                    out.append(j)
                visit(j.child)

        visit(self.root)
        return out

    def effort_limits(self) -> np.ndarray:
        return np.array([j.limit.effort for j in self.moving_joints()])

    def position_limits(self) -> np.ndarray:
        return np.array([[j.limit.lower, j.limit.upper] for j in self.moving_joints()])


# R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention (3 x 3)
def rotation_from_rpy(rpy) -> np.ndarray:
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def _floats(text: str | None, n: int, default: float, what: str) -> tuple[float, ...]:
    if text is None:
        return (default,) * n
    vals = tuple(float(v) for v in text.split())
    if len(vals) != n:
        raise ValueError(f"URDF attribute {what}: expected {n} numbers, got {text!r}")
    return vals


def _origin(elem: ET.Element | None, what: str) -> Origin:
    if elem is None:
        return Origin()
    return Origin(_floats(elem.get("xyz"), 3, 0.0, f"{what}/origin/xyz"), _floats(elem.get("rpy"), 3, 0.0, f"{what}/origin/rpy"))


def parse_urdf(text: str) -> Robot:
    root_elem = ET.fromstring(text)
    if root_elem.tag != "robot":
        raise ValueError(f"URDF root element is <{root_elem.tag}>, expected <robot>")
    links: dict[str, Inertial | None] = {}
    for link in root_elem.findall("link"):
        name = link.get("name")
        inert = link.find("inertial")
        if inert is None:
            links[name] = None
            continue
        mass = float(inert.find("mass").get("value"))
        i = inert.find("inertia")
        inertia = tuple(float(i.get(k, "0")) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz"))
        links[name] = Inertial(_origin(inert.find("origin"), f"link {name} inertial"), mass, inertia)
    joints: list[Joint] = []
    for j in root_elem.findall("joint"):
        name, kind = j.get("name"), j.get("type")
        lim = j.find("limit")
        limit = None
        if lim is not None:
            limit = Limit(float(lim.get("lower", "0")), float(lim.get("upper", "0")), float(lim.get("effort", "0")),
                          float(lim.get("velocity", "0")))
        axis_elem = j.find("axis")
        axis = _floats(axis_elem.get("xyz") if axis_elem is not None else None, 3, 0.0, f"joint {name} axis")
        if axis_elem is None:
            axis = (1.0, 0.0, 0.0)
        joints.append(Joint(name, kind, j.find("parent").get("link"), j.find("child").get("link"),
                            _origin(j.find("origin"), f"joint {name}"), axis, limit))
    child_links = {j.child for j in joints}
    roots = [name for name in links if name not in child_links]
    if len(roots) != 1:
        raise ValueError(f"URDF must have one root link, found {roots}")
    children: dict[str, list[Joint]] = {}
    for j in joints:
        children.setdefault(j.parent, []).append(j)
    return Robot(root_elem.get("name"), links, joints, roots[0], children)


def load_urdf(path: str | Path) -> Robot:
    return parse_urdf(Path(path).read_text())
