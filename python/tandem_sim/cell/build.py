"""From a cell file to everything a user runs, generated together so that no two parts disagree:
the controller FMU, the plant FMU, the MuJoCo scene and the SSP system, in build/cells/<name>/.

Gains (docs/cells.md): inner loops critically damped at the cell's bandwidth ω_n (k_P = ω_n²,
k_V = 2 ω_n, 2 ω_n² on ε); object impedance with mass 1.5 m_e and stiffness m_e |g| / sag (the
object sags by `weight_sag` under its own weight if the compensation were off), damping ratio 0.9;
rotational inertia α_ε J_e with α_ε = max(1.5, the largest ratio of the arms' operational-space
rotational inertia at the object to J_e), stiffness α_ε J_e,i (6 rad/s)², damping ratio 0.7 (object
axes: the rotational impedance is referred to the reference frame); the
internal impedance as in configs/MultiArmImpedance.toml; the disturbance observer (eq. 8's d̂) at
K_O = 0.2 / T for the control period T."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from .. import paths, ssp
from ..plant import skew
from .geometry import CellGeometry, cell_geometry, rpy_from_rotation
from .robots import load_robots
from .scene import scene_xml
from .solve import ArmPosture, solve
from .spec import Cell, CellError, load_cell

CELLS_BUILD = paths.BUILD_DIR / "cells"
FMU_PACKAGE = paths.REPO_ROOT / "target" / "release" / "fmu-package"
# a joint may need at most this share of its effort to hold the object at rest
HOLD_SHARE = 0.8
ROT_BANDWIDTH = 6.0  # rad/s, object-impedance rotation
# the plant FMU's grasp springs (as configs/MultiArmPlant.toml)
GRASP = {"stiffness": 1e6, "damping": 2000.0, "angular_stiffness": 1e4, "angular_damping": 10.0}
ZETA_P, ZETA_EPS = 0.9, 0.7


@dataclass
class Home:
    cell: Cell
    geo: CellGeometry
    postures: list[ArmPosture]
    # joint torques that hold the object at rest (per arm) and the arms' rotational
    # operational-space inertia at the object, object axes (3 x 3)
    holding: list[np.ndarray]
    lambda_rot: np.ndarray
    # the fastest mode of a grasp spring-damper on one joint of the plant FMU, 1/s
    grasp_omega: float

    @property
    def q0(self) -> list[np.ndarray]:
        return [p.q for p in self.postures]


def out_dir(cell: Cell) -> Path:
    return CELLS_BUILD / cell.name


def _at_rest(geo: CellGeometry, q0: list[np.ndarray]) -> tuple[list[np.ndarray], np.ndarray]:
    """Holding torques g + Jᵀ h_k with h_k = (f_e / N, equal shares of the moment) and Σ_k Λ_k moved to the object."""
    cell = geo.cell
    model = mujoco.MjModel.from_xml_string(scene_xml(geo, q0, with_surface=False))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    for i in range(model.neq):
        data.eq_active[i] = 0
    mujoco.mj_forward(model, data)
    n_arms = len(cell.arms)
    support = -cell.gravity * cell.object.mass
    p_o = cell.object.xyz
    flange_pos, jacs, dofs = [], [], []
    for k, arm in enumerate(cell.arms):
        site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"arm{k + 1}_{arm.flange}")
        jp, jr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
        mujoco.mj_jacSite(model, data, jp, jr, site)
        d = [model.jnt_dofadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"arm{k + 1}_{j.name}")]
             for j in geo.robots[k].robot.moving_joints()]
        flange_pos.append(data.site_xpos[site].copy())
        jacs.append(np.vstack([jp, jr])[:, d])
        dofs.append(d)
    f_k = support / n_arms
    moment = -sum(np.cross(p - p_o, f_k) for p in flange_pos) / n_arms
    full_m = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full_m)
    holding, lam = [], np.zeros((6, 6))
    # the fastest grasp mode of any joint: sqrt((k |J_v,i|² + k_r |J_w,i|²) / M_ii) and the damping
    # rate (d |J_v,i|² + d_r |J_w,i|²) / M_ii, 1/s; the plant FMU's substep keeps both times h
    # below 0.5 (its semi-implicit Euler needs ω h < 2 and, for the damping, rate h < 2)
    omega = 0.0
    for k in range(n_arms):
        m_diag = np.diag(full_m)[dofs[k]]
        v2, w2 = np.sum(jacs[k][:3] ** 2, axis=0), np.sum(jacs[k][3:] ** 2, axis=0)
        stiff = GRASP["stiffness"] * v2 + GRASP["angular_stiffness"] * w2
        damp = GRASP["damping"] * v2 + GRASP["angular_damping"] * w2
        omega = max(omega, float(np.max(np.sqrt(stiff / m_diag))), float(np.max(damp / m_diag)))
    for k in range(n_arms):
        h = np.concatenate([f_k, moment])
        holding.append(data.qfrc_bias[dofs[k]] + jacs[k].T @ h)
        m_k = full_m[np.ix_(dofs[k], dofs[k])]
        lam_k = np.linalg.inv(jacs[k] @ np.linalg.solve(m_k, jacs[k].T) + 1e-9 * np.eye(6))
        t = np.eye(6)
        t[:3, 3:] = -skew(flange_pos[k] - p_o)
        lam += t.T @ lam_k @ t
    r_o = cell.object.rotation
    return holding, r_o.T @ lam[3:, 3:] @ r_o, omega


def home(cell_path: str | Path) -> Home:
    """The cell solved: robots loaded, grasps placed, home postures found, the load checked."""
    cell = load_cell(cell_path)
    robots = load_robots(cell)
    geo = cell_geometry(cell, robots)
    postures = solve(geo)
    holding, lam, omega = _at_rest(geo, [p.q for p in postures])
    for k, (tau, loaded) in enumerate(zip(holding, robots)):
        effort = loaded.robot.effort_limits()
        ratio = np.abs(tau) / effort
        j = int(np.argmax(ratio))
        if ratio[j] > HOLD_SHARE:
            name = loaded.robot.moving_joints()[j].name
            raise CellError(f"{cell.path}: the {cell.object.mass:g} kg object is too heavy for {cell.arms[k].name}: joint "
                            f"{name!r} needs {abs(tau[j]):.1f} N m to hold it at the home posture, "
                            f"{100 * ratio[j]:.0f} % of its {effort[j]:g} N m effort limit (at most {100 * HOLD_SHARE:.0f} %)")
    return Home(cell, geo, postures, holding, lam, omega)


# ------------------------------------------------------------------------------------------ TOML
def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {_toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"no TOML for {v!r}")


def to_toml(doc: dict, header: str) -> str:
    """TOML text: scalars first, then tables, then arrays of tables (values inline)."""
    lines = [f"# {line}" for line in header.splitlines()]
    tables = {k: v for k, v in doc.items() if isinstance(v, dict)}
    arrays = {k: v for k, v in doc.items() if isinstance(v, list) and v and isinstance(v[0], dict)}
    for k, v in doc.items():
        if k not in tables and k not in arrays:
            lines.append(f"{k} = {_toml_value(v)}")
    for k, rows in arrays.items():
        for row in rows:
            lines += ["", f"[[{k}]]"] + [f"{a} = {_toml_value(b)}" for a, b in row.items()]
    for k, table in tables.items():
        lines += ["", f"[{k}]"] + [f"{a} = {_toml_value(b)}" for a, b in table.items()]
    return "\n".join(lines) + "\n"


def _deep_merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        out[k] = _deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def controller_config(h: Home) -> dict:
    cell = h.cell
    o = cell.object
    r_o = o.rotation
    wn = cell.inner_bandwidth
    j_e = np.diag(o.inertia)
    alpha_eps = float(max(1.5, np.max(np.diag(h.lambda_rot) / j_e)))
    k_eps = alpha_eps * j_e * ROT_BANDWIDTH**2
    d_eps_obj = np.diag(2 * ZETA_EPS * np.sqrt(k_eps * alpha_eps * j_e))
    alpha_p = 1.5
    k_p = o.mass * float(np.linalg.norm(cell.gravity)) / cell.weight_sag
    d_p = 2 * ZETA_P * math.sqrt(k_p * alpha_p * o.mass)
    arms = []
    for arm, g, q0 in zip(cell.arms, h.geo.grasps, h.q0):
        arms.append({"urdf": f"models/{arm.urdf.name}", "ee_frame": arm.flange, "sensor_frame": arm.sensor,
                     "base_xyz": arm.base_xyz, "base_rpy": arm.base_rpy,
                     "grasp_rpy": rpy_from_rotation(g.rotation.T), "stick": g.stick,
                     "sensor": {"bias": [0.0] * 6, "negate": arm.convention == "object_on_flange",
                                "source": arm.sensing}, "q0": q0})
    doc = {
        "model": "MultiArmImpedance", "identifier": f"MultiArmImpedance_{cell.name}",
        "control_period": cell.control_period, "mode": cell.mode, "gravity": cell.gravity,
        "arms": arms,
        "object": {"mass": o.mass, "inertia": o.inertia},
        "inner_loop": {"kp_pos": wn * wn, "kv_pos": 2 * wn, "kp_ori": 2 * wn * wn, "kv_ori": 2 * wn},
        "null_space": {"stiffness": 20.0, "damping": 5.0},
        "singularity": {"sigma_threshold": 0.1, "max_damping": 0.1},
        "object_impedance": {"alpha_p": alpha_p, "alpha_eps": alpha_eps, "damping_p": d_p, "stiffness_p": k_p,
                             # the rotational impedance is referred to the reference frame Σ_r
                             # (the object's, at rest): object axes
                             "damping_eps": d_eps_obj,
                             "stiffness_eps": {"principal": k_eps, "axes": np.eye(3)}},
        "internal_impedance": {"mass_p": 10.0, "damping_p": 600.0, "stiffness_p": 500.0, "mass_eps": 0.5,
                               "damping_eps": 20.0, "stiffness_eps": 20.0},
        "limits": {"torque_rate": 20000.0},
        # the joint-torque arms' external-torque observer at K_W T = 0.2, as d̂'s (docs/cells.md)
        "sensing": {"cutoff_hz": 50.0, "wrench_compensation": True, "internal_compensation": "with_internal_impedance",
                    "joint_torque_bandwidth": 0.2 / cell.control_period},
        # eq. 8's d̂ at K_O T = 0.2 (200 rad/s at 1 ms): fast enough to cancel joint friction
        "observer": {"bandwidth": 0.2 / cell.control_period},
        "trajectory": {"use_builtin": False, "start_time": 0.5, "start": "measured", "relative": True,
                       # four slots (held at the start) for a user's or verify's relative waypoints
                       "waypoints": [{"xyz": [0.0, 0.0, 0.0], "rpy": [0.0, 0.0, 0.0], "duration": 1.0}] * 4},
    }
    return _deep_merge(doc, cell.controller)


def plant_config(h: Home) -> dict:
    cell = h.cell
    o = cell.object
    i = o.inertia
    doc = {
        "model": "MultiArmPlant", "identifier": f"MultiArmPlant_{cell.name}", "gravity": cell.gravity,
        "max_substep": min(1e-4, 0.5 / h.grasp_omega), "stop_time": 2.0,
        "arms": [{"urdf": f"models/{a.urdf.name}", "flange_frame": a.flange, "sensor_frame": a.sensor,
                  "sensor_negate": a.convention == "object_on_flange", "base_xyz": a.base_xyz, "base_rpy": a.base_rpy,
                  "q0": q0} for a, q0 in zip(cell.arms, h.q0)],
        "object": {"mass": o.mass, "inertia": [i[0, 0], i[1, 1], i[2, 2]], "inertia_products": [i[0, 1], i[0, 2], i[1, 2]],
                   "size": o.size, "xyz": o.xyz, "rpy": o.rpy},
        "grasp": {**GRASP, "preload": True},
    }
    s = h.geo.surface
    if s is not None:
        doc["plate"] = {"surface_point": s.point, "direction": s.normal, "stiffness": s.stiffness, "damping": s.damping,
                        "mass": s.mass, "contact_stiffness": 1e6, "contact_damping": 500.0}
    return doc


def _package(configs: list[Path], resources: Path, out: Path):
    if not FMU_PACKAGE.is_file():
        raise CellError(f"{FMU_PACKAGE} is missing: run `cargo build --release --bins` (scripts/cell does)")
    run = subprocess.run([str(FMU_PACKAGE), "--no-build", "--no-md", "--resources-root", str(resources), "--out", str(out),
                          *map(str, configs)], capture_output=True, text=True)
    if run.returncode != 0:
        raise CellError(f"fmu-package: {run.stderr.strip().splitlines()[-1] if run.stderr.strip() else run.returncode}")


def build(cell_path: str | Path, h: Home | None = None) -> dict:
    """Writes build/cells/<name>/: controller.toml, plant.toml, scene.xml, geometry.json, fmus/*.fmu, <name>.ssp."""
    h = h or home(cell_path)
    cell = h.cell
    out = out_dir(cell)
    # what a build writes is replaced whole (a report of `verify` stays until verify rewrites it)
    for old in (out / "resources", out / "fmus"):
        if old.exists():
            shutil.rmtree(old)
    (out / "resources" / "models").mkdir(parents=True)
    for a in cell.arms:
        dest = out / "resources" / "models" / a.urdf.name
        if dest.exists() and dest.read_bytes() != a.urdf.read_bytes():
            raise CellError(f"{cell.path}: two different URDFs are named {a.urdf.name}; rename one")
        shutil.copyfile(a.urdf, dest)
    header = f"Generated by scripts/cell build from {cell.path.name}; do not edit (edit the cell file and rebuild)."
    ctrl_path, plant_path = out / "controller.toml", out / "plant.toml"
    ctrl_path.write_text(to_toml(controller_config(h), "MultiArmImpedance for the cell " + cell.name + ".\n" + header))
    plant_path.write_text(to_toml(plant_config(h), "MultiArmPlant for the cell " + cell.name + ".\n" + header))
    (out / "scene.xml").write_text(scene_xml(h.geo, h.q0))
    geometry = {"name": cell.name, "q0": [q.tolist() for q in h.q0],
                "grasps": [{"face": g.face, "pos_in_object": g.position.tolist(), "rot_in_object": g.rotation.tolist()}
                           for g in h.geo.grasps],
                "sigma_min": [float(p.sigma[-1]) for p in h.postures],
                "holding_torque": [t.tolist() for t in h.holding],
                "lambda_rot_object": h.lambda_rot.tolist(),
                "surface": None if h.geo.surface is None else {"point": h.geo.surface.point.tolist(),
                                                               "normal": h.geo.surface.normal.tolist(),
                                                               "reach": h.geo.surface.reach}}
    (out / "geometry.json").write_text(json.dumps(geometry, indent=2) + "\n")
    fmus = out / "fmus"
    _package([ctrl_path, plant_path], out / "resources", fmus)
    system = ssp.multiarm_system(fmus, controller=f"MultiArmImpedance_{cell.name}", plant=f"MultiArmPlant_{cell.name}",
                                 stop_time=2.0)
    ssp_path = ssp.write_ssp(system, out / f"{cell.name}.ssp")
    return {"dir": out, "controller": fmus / f"MultiArmImpedance_{cell.name}.fmu",
            "plant": fmus / f"MultiArmPlant_{cell.name}.fmu", "scene": out / "scene.xml", "ssp": ssp_path, "home": h}
