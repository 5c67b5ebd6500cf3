"""Start-up transient of MultiArmImpedance on the MuJoCo plant: the peak internal force (the
controller's |f_Ik|) and the peak squeeze MuJoCo's wrist sensors measure in the first `window` s of
the free-space scenario (a) in every mode and of the flagship demo, plus the first wrist reading.

    python -m tandem_sim.startup [--fmu build/fmus/MultiArmImpedance.fmu] [--window 0.05]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from . import demo
from .scenarios import multiarm as ma


def first_window(plant, parameters: dict, window: float = 0.05, fmu_path: Path = ma.FMU_PATH) -> dict:
    """Closed loop over [0, window]: peaks of the controller's internal force and of MuJoCo's squeeze."""
    import inspect

    extra = {"plant": plant} if "plant" in inspect.signature(ma.controller).parameters else {}
    fmu = ma.controller(parameters, name="startup", fmu_path=fmu_path, **extra)
    squeeze, first = [], []

    def on_step(k, t, pl):
        f = [pl.flange_pose(j)[1] @ pl.wrenches()[j][:3] for j in range(2)]
        squeeze.append(ma.squeeze_force(f, pl.object_rotation()))
        if k == 0:
            first.append([(pl.flange_pose(j)[1] @ pl.wrenches()[j][:3]).tolist() for j in range(2)])

    rec = ma.closed_loop(plant, fmu, window, on_step=on_step)
    fmu.free()
    f_int = np.maximum(rec["arm1.internal.force_norm"], rec["arm2.internal.force_norm"])
    return {"peak_internal_force_N": float(f_int.max()), "t_peak_internal_s": float(rec["t"][np.argmax(f_int)]),
            "peak_squeeze_N": float(np.abs(squeeze).max()), "t_peak_squeeze_s": float(rec["t"][np.argmax(np.abs(squeeze))]),
            "first_wrist_force_world_N": first[0],
            "box_drop_mm": float((rec["object_pos"][0, 2] - rec["object_pos"][:, 2].min()) * 1e3)}


def measure(window: float = 0.05, fmu_path: Path = ma.FMU_PATH) -> dict:
    out = {}
    for mode in ma.MODES:
        out[f"free_space/{mode}"] = first_window(
            ma.plant(), {"mode": ma.MODES[mode], "trajectory.start_time": 0.2, **ma.segments(ma.FREE_MOTION)},
            window, fmu_path)
    for cutoff in sorted({demo.SENSOR_CUTOFF_HZ, 20.0, 50.0}):
        out[f"demo/cutoff={cutoff:g}"] = first_window(ma.plant(plate=True), demo.controller_parameters(demo.FULL, cutoff),
                                                      window, fmu_path)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, default=ma.FMU_PATH)
    ap.add_argument("--window", type=float, default=0.05)
    a = ap.parse_args(argv)
    print(json.dumps(measure(a.window, a.fmu), indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
