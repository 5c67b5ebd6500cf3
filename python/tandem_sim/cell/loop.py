"""A cell's MuJoCo plant (build/cells/<name>/scene.xml, any number of arms, any joint counts) and
its co-simulation with the cell's controller FMU through fmpy at the control period: at t_k the
FMU gets every arm's joint state and wrist reading (in the cell's sensor convention), DoStep(t_k, dt)
gives the torques, MuJoCo holds them over [t_k, t_k + dt]."""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Sequence

import mujoco
import numpy as np

from ..fmu import Fmu
from ..plant import Plant, _id
from .spec import CellError

OBJ = mujoco.mjtObj


class CellPlant(Plant):
    """The cell's scene: arms `arm1_` ... `armN_`, the object on a free joint, an optional plate."""

    def __init__(self, scene: str | Path, negate: Sequence[bool]):
        model = mujoco.MjModel.from_xml_path(str(scene))
        n = len(negate)
        self.n_arms = n
        # MuJoCo's sensors read the wrench the flange applies to the object; a cell whose sensors
        # report the opposite gets the negated reading, as its real sensor would give it
        self.sign = [-1.0 if s else 1.0 for s in negate]
        # False: the arms have no wrist sensors, their readings are NaN (joint-torque sensing)
        self.wrist = True
        self.uadr = [[a for a in range(model.nu) if model.actuator(a).name.startswith(f"arm{k + 1}_")] for k in range(n)]
        joints = [[model.actuator_trnid[a, 0] for a in row] for row in self.uadr]
        self.qadr = [np.array([model.jnt_qposadr[j] for j in row]) for row in joints]
        self.vadr = [np.array([model.jnt_dofadr[j] for j in row]) for row in joints]
        self.effort = [model.actuator_ctrlrange[row, 1].copy() for row in self.uadr]
        sens = [(_id(model, OBJ.mjOBJ_SENSOR, f"arm{k + 1}_ft_force"), _id(model, OBJ.mjOBJ_SENSOR, f"arm{k + 1}_ft_torque"))
                for k in range(n)]
        self._sensor_adr = [(model.sensor_adr[f], model.sensor_adr[t]) for f, t in sens]
        self._sensor_site = [model.sensor_objid[f] for f, _ in sens]
        self.object_id = _id(model, OBJ.mjOBJ_BODY, "object")
        self._free_v = model.jnt_dofadr[_id(model, OBJ.mjOBJ_JOINT, "object_free")]
        plate = mujoco.mj_name2id(model, OBJ.mjOBJ_JOINT, "plate_slide")
        self.has_plate = plate >= 0
        if self.has_plate:
            self._plate_q, self._plate_v = model.jnt_qposadr[plate], model.jnt_dofadr[plate]
        super().__init__(model)

    def q(self, k: int) -> np.ndarray:
        return self.data.qpos[self.qadr[k]].copy()

    def dq(self, k: int) -> np.ndarray:
        return self.data.qvel[self.vadr[k]].copy()

    def reading(self, k: int) -> np.ndarray:
        """Arm k's wrist reading [f; μ], sensor frame, moment about the sensor origin, cell convention (6)."""
        if not self.wrist:
            return np.full(6, np.nan)
        f, t = self._sensor_adr[k]
        sd = self.data.sensordata
        return self.sign[k] * np.concatenate([sd[f:f + 3], sd[t:t + 3]])

    def joint_torque(self, k: int) -> np.ndarray:
        """Arm k's link-side joint torques, N m (n): what its joint torque sensors read (`link_torques`)."""
        return self.link_torques()[self.vadr[k]]

    def sensor_rotation(self, k: int) -> np.ndarray:
        return self.data.site_xmat[self._sensor_site[k]].reshape(3, 3).copy()

    def ctrl(self, torques: Sequence[np.ndarray]) -> np.ndarray:
        u = np.zeros(self.model.nu)
        for row, tau in zip(self.uadr, torques):
            u[row] = tau
        return u

    def hold(self, torques: Sequence[np.ndarray]):
        """Sets the motor torques without stepping (the readings then are those under them)."""
        self.data.ctrl[:] = self.ctrl(torques)
        mujoco.mj_forward(self.model, self.data)

    def object_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Object centre of mass (3) and orientation (3 x 3), world."""
        return self.data.xpos[self.object_id].copy(), self.data.xmat[self.object_id].reshape(3, 3).copy()

    def plate_force(self) -> float:
        """−K x − D ẋ of the plate's slide: the surface's force on the object along its normal, N."""
        if not self.has_plate:
            return 0.0
        j = self.model.dof_jntid[self._plate_v]
        x, xd = self.data.qpos[self._plate_q], self.data.qvel[self._plate_v]
        return float(-self.model.jnt_stiffness[j] * x - self.model.dof_damping[self._plate_v] * xd)

    def measure(self) -> dict:
        return self.inputs()

    def perturb(self, seed: int, mass_spread: float = 0.1, viscous: float = 0.5, coulomb: float = 0.5) -> dict:
        """A real arm is not its model: every arm link's mass and inertia times a factor drawn
        uniformly from 1 ± `mass_spread` (seeded), and on every arm joint viscous friction
        `viscous` (N m s/rad, MuJoCo damping) and Coulomb friction `coulomb` (N m, frictionloss).
        Returns the factors by body name."""
        rng = np.random.default_rng(seed)
        factors = {}
        for b in range(self.model.nbody):
            name = mujoco.mj_id2name(self.model, OBJ.mjOBJ_BODY, b) or ""
            if name.startswith("arm") and self.model.body_mass[b] > 0:
                f = float(rng.uniform(1.0 - mass_spread, 1.0 + mass_spread))
                self.model.body_mass[b] *= f
                self.model.body_inertia[b] *= f
                factors[name] = f
        for v in np.concatenate(self.vadr):
            self.model.dof_damping[v] = viscous
            self.model.dof_frictionloss[v] = coulomb
        mujoco.mj_forward(self.model, self.data)
        return factors

    def inputs(self) -> dict:
        out = {}
        for k in range(self.n_arms):
            r = self.reading(k)
            out.update({f"arm{k + 1}.q": self.q(k), f"arm{k + 1}.dq": self.dq(k), f"arm{k + 1}.ft.force": r[:3],
                        f"arm{k + 1}.ft.torque": r[3:], f"arm{k + 1}.joint_torque": self.joint_torque(k)})
        return out


def controller(fmu_path: Path, plant: CellPlant, parameters: dict | None = None, name: str = "cell") -> Fmu:
    """The cell's controller FMU initialised on the plant's measurements (a few fixed-point passes
    so that the first readings are those under the first torques)."""
    try:
        fmu = Fmu(fmu_path, name=name)
    except Exception as e:  # the FMU logged why on the logger (printed above)
        raise CellError(f"{Path(fmu_path).name} does not instantiate ({e}); its log says why") from None
    n = plant.n_arms

    def settle(f: Fmu):
        for _ in range(3):
            plant.hold([f.get(f"arm{k + 1}.tau") for k in range(n)])
            f.set({k: list(map(float, v)) for k, v in plant.inputs().items()})

    values = dict(parameters or {})
    values.update({k: list(map(float, v)) for k, v in plant.inputs().items()})
    fmu.initialize(parameters=values, in_initialization=settle)
    plant.hold([fmu.get(f"arm{k + 1}.tau") for k in range(n)])
    return fmu


def run(plant: CellPlant, fmu: Fmu, duration: float, dt: float, *, outputs: Sequence[str] = (),
        on_step: Callable[[int, float, CellPlant], None] | None = None, frame_every: int = 0) -> dict:
    """Co-simulates for `duration` s; returns per-step series (t, object pose, plate force, torques,
    status, the FMU `outputs`, and every `frame_every`-th qpos as "frames")."""
    n = plant.n_arms
    inputs = [f"arm{k + 1}.{s}" for k in range(n) for s in ("q", "dq", "ft.force", "ft.torque", "joint_torque")]
    taus = [f"arm{k + 1}.tau" for k in range(n)]
    fmu.bind(inputs, taus + ["status"] + list(outputs))
    steps = int(round(duration / dt))
    substeps = int(round(dt / plant.dt))
    rec = {"t": np.zeros(steps), "pos": np.zeros((steps, 3)), "rot": np.zeros((steps, 3, 3)), "status": np.zeros(steps, int),
           "plate_force": np.zeros(steps), "tau_ratio": np.zeros(steps), "fmi_status": np.zeros(steps, int)}
    extra: dict[str, list] = {name: [] for name in outputs}
    frames = []
    t0 = fmu.time
    for i in range(steps):
        t = t0 + i * dt
        out = fmu.step(t, dt, plant.inputs())
        tau = [out[name] for name in taus]
        rec["t"][i] = t
        rec["pos"][i], rec["rot"][i] = plant.object_pose()
        rec["status"][i] = out["status"]
        rec["fmi_status"][i] = fmu.last_status
        rec["plate_force"][i] = plant.plate_force()
        rec["tau_ratio"][i] = max(float(np.max(np.abs(tk) / e)) for tk, e in zip(tau, plant.effort))
        for name in outputs:
            extra[name].append(np.asarray(out[name], float))
        if frame_every and i % frame_every == 0:
            frames.append(plant.data.qpos.copy())
        if on_step is not None:
            on_step(i, t, plant)
        plant.step(plant.ctrl(tau), substeps)
    rec.update({k: np.array(v) for k, v in extra.items()})
    rec["frames"] = np.array(frames)
    return rec
