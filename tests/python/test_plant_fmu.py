"""The MultiArmPlant FMU (Rust physics: arms by CRBA forward dynamics, spring-damper grasps,
penalty plate) against the MuJoCo plant of the same scene (scenes/dual_iiwa14.xml).

Open-loop comparisons run without gravity: a fixed-base arm under gravity is open-loop unstable
(an error of 1e-6 rad e-folds every few tens of milliseconds in these postures), so with the same
torque inputs any two correct simulators separate exponentially and a comparison would test
nothing. Without gravity the closed chain is neutrally stable, and the remaining differences are
the grasp model (a 1e6 N/m spring here, MuJoCo's soft weld about 2.6e8 N/m) and time
discretisation. The tolerance against MuJoCo at its nominal 1 ms step is set by MuJoCo itself:
1.5 times the difference between MuJoCo at 1 ms and MuJoCo at 0.1 ms.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import REPO

sys.path.insert(0, str(REPO / "python"))
from tandem_sim.controllers import HoldController  # noqa: E402
from tandem_sim.plant import DualArmPlant  # noqa: E402

DT = 1e-3
T = 2.0
N = int(round(T / DT))
AMPLITUDE = 0.05 * np.array([8.0, 8.0, 4.0, 4.0, 1.0, 0.5, 0.2])  # N.m


def torques(t: float) -> np.ndarray:
    """Smooth, different torques on every joint of both arms (2 x 7)."""
    j = np.arange(7)
    return np.stack([AMPLITUDE * np.sin(2 * np.pi * 0.7 * t + j), -AMPLITUDE * np.sin(2 * np.pi * 0.5 * t + 0.5 * j)])


class PlantFmu:
    def __init__(self, fmu_path, parameters: dict[str, float]):
        md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu_path)),
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName="plant")
        s = self.slave
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        if parameters:
            s.setReal([self.vr[k] for k in parameters], list(parameters.values()))
        s.exitInitializationMode()
        self.tau = [self.vr[f"arm{k}.tau[{j}]"] for k in (1, 2) for j in range(1, 8)]
        self.q = [self.vr[f"arm{k}.q[{j}]"] for k in (1, 2) for j in range(1, 8)]
        self.force = [self.vr[f"arm{k}.ft.force[{j}]"] for k in (1, 2) for j in range(1, 4)]
        self.torque = [self.vr[f"arm{k}.ft.torque[{j}]"] for k in (1, 2) for j in range(1, 4)]
        self.obj = [self.vr[f"object.position[{j}]"] for j in (1, 2, 3)]

    def get(self, vrs):
        return np.array(self.slave.getReal(vrs))

    def step(self, t, tau):
        self.slave.setReal(self.tau, list(np.ravel(tau)))
        self.slave.doStep(t, DT)

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


def mujoco_run(timestep: float) -> tuple[np.ndarray, np.ndarray]:
    plant = DualArmPlant()
    plant.reset()
    plant.model.opt.timestep = timestep
    plant.model.opt.gravity[:] = 0.0
    sub = int(round(DT / timestep))
    q, obj = [plant.q().ravel()], [plant.object_pose()[0].copy()]
    for i in range(N):
        plant.step(torques(i * DT), substeps=sub)
        q.append(plant.q().ravel())
        obj.append(plant.object_pose()[0].copy())
    return np.array(q), np.array(obj)


@pytest.fixture(scope="module")
def plant_fmu_path(fmu_dir):
    return fmu_dir / "MultiArmPlant.fmu"


def test_same_torques_give_the_same_motion_as_mujoco(plant_fmu_path):
    fmu = PlantFmu(plant_fmu_path, {"gravity[1]": 0.0, "gravity[2]": 0.0, "gravity[3]": 0.0})
    q, obj = [fmu.get(fmu.q)], [fmu.get(fmu.obj)]
    for i in range(N):
        fmu.step(i * DT, torques(i * DT))
        q.append(fmu.get(fmu.q))
        obj.append(fmu.get(fmu.obj))
    fmu.close()
    q, obj = np.array(q), np.array(obj)
    q_fine, obj_fine = mujoco_run(1e-4)
    q_nominal, _ = mujoco_run(1e-3)
    travel = np.abs(q_fine - q_fine[0]).max()
    err_fine = np.abs(q - q_fine).max()
    err_nominal = np.abs(q - q_nominal).max()
    mujoco_self = np.abs(q_nominal - q_fine).max()
    obj_err = np.linalg.norm(obj - obj_fine, axis=1).max()
    print(f"travel {travel:.3f} rad; |q - q_mujoco(0.1 ms)| {err_fine:.2e} rad; |q - q_mujoco(1 ms)| "
          f"{err_nominal:.2e} rad; MuJoCo 1 ms vs 0.1 ms {mujoco_self:.2e} rad; object {obj_err:.2e} m")
    assert travel > 0.5, "the torques must move the arms substantially"
    # grasp compliance: ~30 N of internal force over 1e6 N/m is 3e-5 m at the flange, ~5e-5 rad
    assert err_fine < 5e-5
    assert obj_err < 2e-5
    assert err_nominal < 1.5 * mujoco_self


def test_static_hold_reads_the_same_wrenches_as_mujoco(plant_fmu_path):
    """With gravity, the torques that hold MuJoCo's scene still (gravity compensation plus each
    arm's share of the box weight) hold the FMU's scene still, and both read the same wrist wrenches
    (the flange's push on the box, in the flange frame)."""
    plant = DualArmPlant()
    plant.reset()
    hold = HoldController(plant)(0.0, plant.measure())
    fmu = PlantFmu(plant_fmu_path, {})
    for i in range(100):
        fmu.step(i * DT, hold)
        plant.step(hold)
    q_drift = np.abs(fmu.get(fmu.q) - plant.q_home.ravel()).max()
    w_fmu = np.concatenate([fmu.get(fmu.force).reshape(2, 3), fmu.get(fmu.torque).reshape(2, 3)], axis=1)
    w_mj = plant.wrenches()
    fmu.close()
    print(f"after 0.1 s: drift {q_drift:.2e} rad; wrench FMU {w_fmu.round(3).tolist()}; MuJoCo {w_mj.round(3).tolist()}")
    weight_share = 3.0 * 9.81 / 2
    assert q_drift < 1e-3
    # the flange's -x axis points up: each flange pushes the box up with half its weight
    for k in range(2):
        assert w_fmu[k, 0] == pytest.approx(-weight_share, rel=0.02)
        assert np.abs(w_fmu[k] - w_mj[k]).max() < 0.05 * weight_share


def test_non_finite_torque_is_discarded_and_the_plant_does_not_move(plant_fmu_path):
    from fmpy.fmi1 import FMICallException

    fmu = PlantFmu(plant_fmu_path, {})
    q0 = fmu.get(fmu.q)
    bad = np.zeros(14)
    bad[3] = np.nan
    with pytest.raises(FMICallException) as failure:
        fmu.step(0.0, bad)
    assert failure.value.status == 2  # fmi2Discard
    assert np.array_equal(fmu.get(fmu.q), q0)
    fmu.slave.freeInstance()
