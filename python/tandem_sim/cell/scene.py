"""The cell's MuJoCo scene: N arms with torque motors and wrist force/torque sensors, the object on a
free joint, one weld per grasp, and the optional compliant surface on a slide joint. Names follow
scenes/README.md: arm k's bodies, sites and joints carry the prefix `armk_`, weld k is `graspk`
between the flange site and the object's site `object_graspk`; the sensors are `armk_ft_force` and
`armk_ft_torque` at the wrist-sensor site."""

from __future__ import annotations

import numpy as np

from .. import mjcf
from ..mjcf import ArmStyle, _camera_xyaxes, _scene_root, _sub, _to_xml, fmt, vec, vis
from .geometry import CellGeometry

STYLES = ["1 0.45 0.05 1", "0.95 0.6 0.15 1", "0.85 0.35 0.1 1", "0.9 0.7 0.3 1"]


def _object_body(world, geo: CellGeometry):
    obj = geo.cell.object
    rot = obj.rotation
    body = _sub(world, "body", name="object", pos=vec(obj.xyz), xyaxes=vec(list(rot[:, 0]) + list(rot[:, 1])))
    _sub(body, "freejoint", name="object_free")
    i = obj.inertia
    _sub(body, "inertial", pos="0 0 0", mass=fmt(obj.mass),
         fullinertia=vec([i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2]]))
    centre = -obj.com  # the geometric centre in the object (centre-of-mass) frame
    if obj.shape == "box":
        _sub(body, "geom", name="object_geom", type="box", size=vec(obj.size / 2), pos=vec(centre),
             rgba="0.2 0.45 0.8 1", group="1")
    else:
        _sub(body, "geom", name="object_geom", type="cylinder", size=vec([obj.size[0] / 2, obj.size[2] / 2]),
             pos=vec(centre), rgba="0.2 0.45 0.8 1", group="1")
    _sub(body, "site", name="object_center", size="0.01", group="4")
    for k, g in enumerate(geo.grasps):
        r = g.rotation
        _sub(body, "site", name=f"object_grasp{k + 1}", pos=vec(g.position), xyaxes=vec(list(r[:, 0]) + list(r[:, 1])),
             size="0.01", group="4")
    return body


def _surface(root, world, geo: CellGeometry):
    s = geo.surface
    n = s.normal
    half = np.array([s.half_width, 0.01, s.half_width])
    # plate frame: y along the normal (it slides along its own +y)
    y = n
    x = np.cross(y, [0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.cross(y, [1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    body = _sub(world, "body", name="plate", pos=vec(s.point + n * half[1]), xyaxes=vec(list(x) + list(y)))
    _sub(body, "joint", name="plate_slide", type="slide", axis="0 1 0", stiffness=fmt(s.stiffness),
         damping=fmt(s.damping), springref="0")
    _sub(body, "inertial", pos="0 0 0", mass=fmt(s.mass), diaginertia=vec(mjcf.box_inertia(s.mass, 2 * half)))
    _sub(body, "geom", name="plate_geom", type="box", size=vec(half), rgba="0.55 0.7 0.45 1", group="1")
    _sub(body, "site", name="plate_surface", pos=vec([0.0, -half[1], 0.0]), size="0.01", group="4")
    contact = _sub(root, "contact")
    _sub(contact, "pair", name="object_plate", geom1="object_geom", geom2="plate_geom", condim="1",
         solref="0.002 1", solimp="0.99 0.999 0.001")


def scene_xml(geo: CellGeometry, q_home: list[np.ndarray] | None = None, *, with_surface: bool = True) -> str:
    """MJCF text of the cell (keyframe "home" at `q_home`, the object at its home pose)."""
    cell = geo.cell
    centre = cell.object.xyz
    extent = max(1.0, max(np.linalg.norm(a.base_xyz - centre) for a in cell.arms) * 1.6)
    root, sec = _scene_root(cell.name, str(cell.path.name), timestep=cell.control_period, refsafe=False,
                            center=centre, extent=extent)
    world = sec["worldbody"]
    cam = centre + np.array([-0.5, -1.3, 0.55]) * extent
    _sub(world, "camera", name="overview", pos=vis(cam), xyaxes=vis(_camera_xyaxes(cam, centre - [0, 0, 0.15])))
    actuators, sensors = mjcf._new_sections()
    for k, (arm, loaded) in enumerate(zip(cell.arms, geo.robots)):
        mjcf.add_arm(world, actuators, sensors, loaded.robot, f"arm{k + 1}_", arm.base_xyz, arm.base_rpy,
                     sensor_link=arm.sensor, style=ArmStyle(rgba=STYLES[k % len(STYLES)]))
    _object_body(world, geo)
    if with_surface and geo.surface is not None:
        _surface(root, world, geo)
    equality = _sub(root, "equality")
    for k, arm in enumerate(cell.arms):
        _sub(equality, "weld", name=f"grasp{k + 1}", site1=f"arm{k + 1}_{arm.flange}", site2=f"object_grasp{k + 1}",
             solref="0.002 1", solimp="0.999 0.9999 0.001")
    root.append(actuators)
    root.append(sensors)
    if q_home is not None:
        keyframe = _sub(root, "keyframe")
        rot = cell.object.rotation
        quat = np.empty(4)
        import mujoco

        mujoco.mju_mat2Quat(quat, rot.ravel())
        qpos = np.concatenate([np.concatenate(q_home), cell.object.xyz, quat])
        if with_surface and geo.surface is not None:
            qpos = np.concatenate([qpos, [0.0]])
        _sub(keyframe, "key", name="home", qpos=vec(qpos))
    return _to_xml(root)


def arm_only_xml(geo: CellGeometry, k: int) -> str:
    """One arm of the cell at its base pose, with sites at its frames (the IK's model)."""
    cell = geo.cell
    root, sec = _scene_root(f"{cell.name}_arm{k + 1}", str(cell.path.name), timestep=cell.control_period)
    actuators, sensors = mjcf._new_sections()
    arm = cell.arms[k]
    mjcf.add_arm(sec["worldbody"], actuators, sensors, geo.robots[k].robot, "", arm.base_xyz, arm.base_rpy,
                 sensor_link=None)
    root.append(actuators)
    return _to_xml(root)
