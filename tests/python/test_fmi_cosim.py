"""GravityPD in two system-level masters, OSP libcosim (integer-nanosecond time) and Ecos,
driven with the same inputs as fmpy's FMU2Slave.

Tolerance: exact equality. τ at a tick is a deterministic function of the inputs held at that
tick (GravityPD has no other state), all masters hand the FMU the same IEEE doubles, and the
same binary computes it. The only master-dependent quantity is the communication time (libcosim
converts integer nanoseconds to seconds, fmpy and Ecos accumulate doubles); the difference is
below 1e-15 s, far inside the FMU's communication-point tolerance and the tick tolerance
ε = 1e-6·Ts = 1 ns, so every master runs exactly the same ticks."""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy import extract

N = 7
STEPS = 200


def vec(name):
    return [f"{name}[{i}]" for i in range(1, N + 1)]


def inputs(k, h):
    t = k * h
    j = np.arange(1, N + 1)
    return {"q": 0.4 * np.sin(3.0 * j * t), "dq": 1.2 * j * np.cos(3.0 * j * t), "q_d": 0.05 * j}


@pytest.fixture(scope="module")
def gravity_pd(fmu_dir):
    path = fmu_dir / "GravityPD.fmu"
    md = read_model_description(str(path))
    return path, {v.name: v.valueReference for v in md.modelVariables}, md


def fmpy_run(path, vr, md, h):
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier="GravityPD", instanceName="ref")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    out, t = [], 0.0
    for k in range(STEPS):
        for name, x in inputs(k, h).items():
            fmu.setReal([vr[n] for n in vec(name)], list(x))
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(fmu.getReal([vr[n] for n in vec("tau")]))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(out)


@pytest.mark.parametrize("step_ns", [1_000_000, 500_000, 2_000_000])
def test_libcosim_steps_the_fmu_like_fmpy(gravity_pd, step_ns):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    path, vr, md = gravity_pd
    h = step_ns * 1e-9
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=step_ns)
    index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(path), instance_name="ctrl"))
    names = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    assert names == {k: v for k, v in vr.items()}, "libcosim reads the same variables and references"
    manipulator = CosimManipulator.create_override()
    observer = CosimObserver.create_last_value()
    execution.add_manipulator(manipulator=manipulator)
    execution.add_observer(observer=observer)
    out = []
    for k in range(STEPS):
        for name, x in inputs(k, h).items():
            manipulator.slave_real_values(index, [vr[n] for n in vec(name)], list(x))
        assert execution.step()
        out.append(observer.last_real_values(index, [vr[n] for n in vec("tau")]))
    assert execution.status().current_time == STEPS * step_ns
    cosim = np.array(out)
    reference = fmpy_run(path, vr, md, h)
    assert np.abs(reference).max() > 10.0, "a non-trivial torque history"
    assert np.array_equal(cosim, reference)


@pytest.mark.parametrize("h", [1e-3, 0.5e-3])
def test_ecos_steps_the_fmu_like_fmpy(gravity_pd, h):
    from ecospy import EcosSimulation, EcosSimulationStructure

    path, vr, md = gravity_pd
    out = []
    with EcosSimulationStructure() as structure:
        structure.add_model("ctrl", str(path))
        with EcosSimulation(structure=structure, step_size=h) as sim:
            sim.init()
            for k in range(STEPS):
                for name, x in inputs(k, h).items():
                    for n, xi in zip(vec(name), x):
                        sim.set_real(f"ctrl::{n}", float(xi))
                sim.step()
                out.append([sim.get_real(f"ctrl::{n}") for n in vec("tau")])
            assert sim.get_time() == pytest.approx(STEPS * h, abs=1e-12)
            sim.terminate()
    ecos = np.array(out)
    reference = fmpy_run(path, vr, md, h)
    assert np.array_equal(ecos, reference)
