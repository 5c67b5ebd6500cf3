"""GravityPD through fmpy: simulate_fmu with an input table checked against Pinocchio, FMU2Slave
stepped by hand with FMU-state round trips, and variable communication steps."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy import extract

N = 7
DT = 1e-3


@pytest.fixture(scope="module")
def gravity_pd(fmu_dir):
    path = fmu_dir / "GravityPD.fmu"
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    return path, md, vr, start


def vec(name):
    return [f"{name}[{i}]" for i in range(1, N + 1)]


def trajectory(t):
    """q, dq, q_d, dq_d at time t (arrays of 7); joint 6 is driven into its torque limit."""
    k = np.arange(1, N + 1)
    q = 0.4 * np.sin(2.0 * k * t)
    dq = 0.8 * k * np.cos(2.0 * k * t)
    q_d = 0.1 * k / N + np.where(k == 6, 1.0, 0.0)
    dq_d = np.zeros(N)
    return q, dq, q_d, dq_d


def reference_torque(robot, data, start, q, dq, q_d, dq_d):
    """τ = clamp(g(q) + Kp (q_d − q) + Kd (dq_d − dq), ±τ_max), with g from Pinocchio."""
    kp = np.array([start[n] for n in vec("Kp")])
    kd = np.array([start[n] for n in vec("Kd")])
    lim = np.array([start[n] for n in vec("tau_max")])
    g = pin.computeGeneralizedGravity(robot, data, q)
    return np.clip(g + kp * (q_d - q) + kd * (dq_d - dq), -lim, lim)


def test_simulate_fmu_with_an_input_table_matches_pinocchio(gravity_pd, repo_root):
    path, md, vr, start = gravity_pd
    times = np.arange(0, 201) * DT
    names = vec("q") + vec("dq") + vec("q_d") + vec("dq_d")
    table = np.zeros(len(times), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    table["time"] = times
    for i, t in enumerate(times):
        row = np.concatenate(trajectory(t))
        for n, x in zip(names, row):
            table[n][i] = x
    result = simulate_fmu(str(path), start_time=0.0, stop_time=0.2, step_size=DT, output_interval=DT, input=table,
                          output=vec("tau") + ["saturated"])
    assert len(result) == len(times)
    robot = pin.buildModelFromUrdf(str(repo_root / "models" / "iiwa14.urdf"))
    data = robot.createData()
    tau = np.column_stack([result[n] for n in vec("tau")])
    # the row at t_k holds the torque of the tick at t_(k-1), computed from the inputs at t_(k-1)
    errors = []
    saturated = 0
    for k in range(1, len(times)):
        expected = reference_torque(robot, data, start, *trajectory(times[k - 1]))
        errors.append(np.max(np.abs(tau[k] - expected)))
        saturated += int(result["saturated"][k] > 0)
    np.testing.assert_array_equal(tau[0], np.zeros(N))  # before the first step: start value 0
    # both sides evaluate the same formula in double precision; g(q) comes from two different
    # rigid-body algorithms (tandem's subtree-moment gravity vs Pinocchio's RNEA), whose
    # results agree to ~1e-13 N.m for torques of ~100 N.m
    print(f"max |tau - tau_pinocchio| = {max(errors):.3e} N.m over {len(errors)} steps")
    assert max(errors) < 1e-9, max(errors)
    assert saturated == len(times) - 1, "joint 6 is at its limit in every step"


def slave(path, name="slave"):
    md = read_model_description(str(path))
    unzipdir = extract(str(path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def step_inputs(fmu, vr, t):
    q, dq, q_d, dq_d = trajectory(t)
    fmu.setReal([vr[n] for n in vec("q")], list(q))
    fmu.setReal([vr[n] for n in vec("dq")], list(dq))
    fmu.setReal([vr[n] for n in vec("q_d")], list(q_d))


def run(fmu, vr, t, n, h=DT):
    out = []
    for _ in range(n):
        step_inputs(fmu, vr, t)
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(fmu.getReal([vr[n] for n in vec("tau")]))
    return t, np.array(out)


def test_fmu2slave_state_round_trips_continue_bit_identically(gravity_pd):
    path, md, vr, _ = gravity_pd
    fmu = slave(path)
    t, _ = run(fmu, vr, 0.0, 100)
    state = fmu.getFMUState()
    t_end, first = run(fmu, vr, t, 50)
    fmu.setFMUState(state)
    _, second = run(fmu, vr, t, 50)
    assert np.array_equal(first, second)
    # serialize, deserialize, restore
    blob = fmu.serializeFMUState(state)
    assert isinstance(blob, bytes) and len(blob) > 100
    fmu.freeFMUState(state)
    restored = fmu.deSerializeFMUstate(blob)
    fmu.setFMUState(restored)
    _, third = run(fmu, vr, t, 50)
    assert np.array_equal(first, third)
    # a second instance restores the serialized state of the first
    other = slave(path, "other")
    other.setFMUState(other.deSerializeFMUstate(blob))
    _, fourth = run(other, vr, t, 50)
    assert np.array_equal(first, fourth)
    for f in (fmu, other):
        f.terminate()
        f.freeInstance()


def test_variable_communication_steps(gravity_pd):
    """Inputs change every 5 ms; any split of the 5 ms blocks gives the same torques there."""
    path, md, vr, _ = gravity_pd

    def run_blocks(pattern):
        fmu = slave(path)
        t = 0.0
        at_blocks = []
        for block in range(30):
            for h in pattern[block % len(pattern)]:
                step_inputs(fmu, vr, block * 5e-3)
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                t += h
            at_blocks.append(fmu.getReal([vr[n] for n in vec("tau")]))
        fmu.terminate()
        fmu.freeInstance()
        return np.array(at_blocks)

    fixed = run_blocks([[1e-3] * 5])
    varied = run_blocks([[0.3e-3, 1.2e-3, 0.5e-3, 2.0e-3, 1.0e-3], [5e-3], [2.5e-3, 2.5e-3], [0.7e-3, 0.7e-3, 3.6e-3]])
    assert np.array_equal(fixed, varied)
