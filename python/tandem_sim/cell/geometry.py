"""Where the cell's parts are: each grasp (the flange frame in the object frame) by the default
rule or as given, the virtual sticks, and the surface's place in front of the object.

Default grasp rule: arm k takes the side face (±x or ±y of the object) whose outward normal points
most towards its base, no two arms the same face; the flange origin is the face's centre (a
cylinder's rim point), its z axis along the inward normal (approaching along the face normal), its
x axis the world's down direction across the approach (the wrist below the approach, as an arm
reaches a table object; the object's −z where the approach is vertical), then
turned by `roll` about z; `standoff` moves it out along the normal (a tool between flange and object).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..urdf import rotation_from_rpy
from .robots import LoadedArm
from .spec import FACES, Cell, CellError


@dataclass
class Grasp:
    # flange origin in the object frame, m (3)
    position: np.ndarray
    # flange axes in the object frame (columns) (3 x 3)
    rotation: np.ndarray
    # the face it holds ("+x", ...) or None for an explicit pose
    face: str | None

    @property
    def stick(self) -> np.ndarray:
        """From the flange origin to the object origin (centre of mass), object frame, m (3)."""
        return -self.position


@dataclass
class Surface:
    # a point of the surface at rest, world (3)
    point: np.ndarray
    # the direction in which the object pushes it, world (3)
    normal: np.ndarray
    stiffness: float
    damping: float
    mass: float
    # distance from the object's centre of mass to the surface along the normal at home, m
    reach: float
    half_width: float


@dataclass
class CellGeometry:
    cell: Cell
    robots: list[LoadedArm]
    grasps: list[Grasp]
    surface: Surface | None

    def flange_target(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Flange k's world pose with the object at home: position (3), rotation (3 x 3)."""
        o = self.cell.object
        r_o = o.rotation
        g = self.grasps[k]
        return o.xyz + r_o @ g.position, r_o @ g.rotation


def rpy_from_rotation(r: np.ndarray) -> np.ndarray:
    """URDF roll-pitch-yaw of R = Rz(y) Ry(p) Rx(r) (3)."""
    pitch = np.arcsin(-np.clip(r[2, 0], -1.0, 1.0))
    if abs(r[2, 0]) < 1 - 1e-12:
        roll, yaw = np.arctan2(r[2, 1], r[2, 2]), np.arctan2(r[1, 0], r[0, 0])
    else:  # gimbal lock: put everything in yaw
        roll, yaw = 0.0, np.arctan2(-r[0, 1], r[1, 1])
    return np.array([roll, pitch, yaw])


def _face_grasp(cell: Cell, face: str, standoff: float, roll: float) -> Grasp:
    o = cell.object
    n = np.asarray(FACES[face], float)
    half = o.size / 2.0
    centre = n * half  # face centre (rim point) from the geometric centre, object frame
    pos = centre - o.com + standoff * n
    z = -n
    # x: the world's down direction across the approach (the object's −z if that is degenerate)
    down = o.rotation.T @ np.array([0.0, 0.0, -1.0])
    x = down - (down @ z) * z
    if np.linalg.norm(x) < 1e-6:
        x = np.array([0.0, 0.0, -1.0]) - z[2] * z
        x = x if np.linalg.norm(x) > 1e-6 else np.array([-1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    rot = np.column_stack([x, y, z]) @ rotation_from_rpy((0.0, 0.0, roll))
    return Grasp(pos, rot, face)


def default_faces(cell: Cell) -> list[str]:
    """Each arm's side face by the default rule (explicit faces kept), no face twice."""
    r_o = cell.object.rotation
    taken = {a.face for a in cell.arms if a.face is not None}
    faces: list[str | None] = [a.face if a.grasp_xyz is None else None for a in cell.arms]
    pending = [k for k, a in enumerate(cell.arms) if a.face is None and a.grasp_xyz is None]
    scores = []
    for k in pending:
        d = cell.arms[k].base_xyz - cell.object.xyz
        d[2] = 0.0
        d = d / (np.linalg.norm(d) or 1.0)
        for f in ("+x", "-x", "+y", "-y"):
            scores.append((float(np.dot(r_o @ np.asarray(FACES[f], float), d)), k, f))
    for _, k, f in sorted(scores, reverse=True):
        if faces[k] is None and f not in taken:
            faces[k] = f
            taken.add(f)
    for k in pending:
        if faces[k] is None:
            raise CellError(f"{cell.path}: {cell.arms[k].name}.grasp: no free side face left for it; give grasp.face or "
                            "an explicit grasp.xyz/rpy")
    return faces


def cell_geometry(cell: Cell, robots: list[LoadedArm]) -> CellGeometry:
    faces = default_faces(cell)
    grasps = []
    for a, face in zip(cell.arms, faces):
        if a.grasp_xyz is not None:
            grasps.append(Grasp(a.grasp_xyz, rotation_from_rpy(a.grasp_rpy), None))
        else:
            grasps.append(_face_grasp(cell, face, a.standoff, a.roll))
    dup = {tuple(np.round(g.position, 6)) for g in grasps}
    if len(dup) < len(grasps):
        raise CellError(f"{cell.path}: two grasps at the same point of the object")
    surface = None
    if cell.surface is not None:
        s = cell.surface
        o = cell.object
        # the object's extent along the normal from its centre of mass (box corners / cylinder rim)
        r_o = o.rotation
        n_obj = r_o.T @ s.normal
        if o.shape == "box":
            extent = float(np.abs(n_obj) @ (o.size / 2))
        else:
            radial = np.linalg.norm(n_obj[:2])
            extent = float(radial * o.size[0] / 2 + abs(n_obj[2]) * o.size[2] / 2)
        extent += float(-(r_o @ o.com) @ s.normal)
        reach = extent + s.gap
        surface = Surface(o.xyz + s.normal * reach, s.normal, s.stiffness, s.damping, s.mass, reach,
                          half_width=float(max(o.size) * 0.8))
    return CellGeometry(cell, robots, grasps, surface)
