"""Where the time goes in a co-simulation: the MultiArmImpedance controller FMU closed with the
MultiArmPlant FMU (both as packaged in build/fmus/, the plant's outputs wired to the controller's
inputs by name and the torques back), at h = 1 ms.

- fmpy: a plain Python loop with fmpy's FMU2Slave (setReal, doStep, getReal per FMU per step);
  each call group is timed with perf_counter, so the controller's share of the loop is measured
  (it includes the ctypes call overhead, which a C master would not pay).
- libcosim (libcosimpy): the same two FMUs connected in an execution, `step(N)`; steps per second
  of the whole execution, and of an execution holding the controller alone (inputs held).

Usage: python bench/cosim_rate.py [build/fmus] [STEPS]. Prints a markdown table.
"""

import shutil
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FMUS = sys.argv[1] if len(sys.argv) > 1 else "build/fmus"
STEPS = int(sys.argv[2]) if len(sys.argv) > 2 else 5000
H = 1e-3


def open_fmu(path, name):
    md = read_model_description(path)
    d = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return md, s, d


def wiring(md_c, md_p):
    """(plant output vrs, controller input vrs, controller tau vrs, plant tau vrs) by name."""
    c = {v.name: v for v in md_c.modelVariables}
    p = {v.name: v for v in md_p.modelVariables}
    p_out, c_in, c_tau, p_tau = [], [], [], []
    for name, v in c.items():
        if v.causality == "input" and name in p and p[name].causality == "output":
            p_out.append(p[name].valueReference)
            c_in.append(v.valueReference)
        if v.causality == "output" and name in p and p[name].causality == "input":
            c_tau.append(v.valueReference)
            p_tau.append(p[name].valueReference)
    return p_out, c_in, c_tau, p_tau


def fmpy_loop(ctrl_path, plant_path):
    md_c, c, dc = open_fmu(ctrl_path, "ctrl")
    md_p, p, dp = open_fmu(plant_path, "plant")
    p_out, c_in, c_tau, p_tau = wiring(md_c, md_p)
    t_ctrl = t_do = t_plant = 0.0
    t = 0.0
    start = time.perf_counter()
    for _ in range(STEPS):
        t0 = time.perf_counter()
        y = p.getReal(p_out)
        c.setReal(c_in, y)
        ta = time.perf_counter()
        c.doStep(t, H)
        tb = time.perf_counter()
        tau = c.getReal(c_tau)
        t1 = time.perf_counter()
        p.setReal(p_tau, tau)
        p.doStep(t, H)
        t2 = time.perf_counter()
        t_ctrl += t1 - t0
        t_do += tb - ta
        t_plant += t2 - t1
        t += H
    wall = time.perf_counter() - start
    for s in (c, p):
        s.terminate()
        s.freeInstance()
    for d in (dc, dp):
        shutil.rmtree(d, ignore_errors=True)
    return wall, t_ctrl, t_do, t_plant, len(c_in), len(c_tau)


def libcosim(ctrl_path, plant_path, with_plant=True):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_step_size(step_size=int(H * 1e9))
    ci = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=ctrl_path, instance_name="ctrl"))
    if with_plant:
        pi = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=plant_path, instance_name="plant"))
        md_c, md_p = read_model_description(ctrl_path), read_model_description(plant_path)
        p_out, c_in, c_tau, p_tau = wiring(md_c, md_p)
        for a, b in zip(p_out, c_in):
            ex.connect_real_variables(pi, a, ci, b)
        for a, b in zip(c_tau, p_tau):
            ex.connect_real_variables(ci, a, pi, b)
    ex.step(10)
    start = time.perf_counter()
    assert ex.step(STEPS)
    return time.perf_counter() - start


def main():
    ctrl, plant = f"{FMUS}/MultiArmImpedance.fmu", f"{FMUS}/MultiArmPlant.fmu"
    wall, t_c, t_do, t_p, n_in, n_out = fmpy_loop(ctrl, plant)
    rows = [("fmpy loop, controller + plant", STEPS / wall,
             f"doStep {100 * t_do / wall:.0f} % ({1e6 * t_do / STEPS:.1f} µs/step); with fmpy's getReal/setReal "
             f"{100 * t_c / wall:.0f} % ({1e6 * t_c / STEPS:.1f} µs/step)",
             f"plant (set + doStep) {1e6 * t_p / STEPS:.1f} µs/step, rest of the Python loop "
             f"{1e6 * (wall - t_c - t_p) / STEPS:.1f} µs/step")]
    try:
        w2 = libcosim(ctrl, plant, True)
        w1 = libcosim(ctrl, plant, False)
        rows.append(("libcosim, controller + plant", STEPS / w2, f"≈ {100 * w1 / w2:.0f} % (controller alone: {1e6 * w1 / STEPS:.1f} µs/step)", ""))
        rows.append(("libcosim, controller alone", STEPS / w1, "100 %", "inputs held"))
    except ImportError as e:
        rows.append(("libcosim", float("nan"), f"not run: {e}", ""))
    print(f"Controller FMU MultiArmImpedance ({n_in} inputs, {n_out} torques wired) with MultiArmPlant, h = 1 ms, {STEPS} steps.\n")
    print("| master | steps/s | controller share | notes |")
    print("|---|---|---|---|")
    for name, rate, share, note in rows:
        print(f"| {name} | {rate:,.0f} | {share} | {note} |")


if __name__ == "__main__":
    main()
