"""Closed-loop runner: any controller callable against a plant, at a fixed control period, with a
recorder of time series."""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np


class Recorder:
    """Time series of a closed loop, one row per control period, buffers allocated once.

    Row k holds the time t_k, the measurements the controller received at t_k, the torques it returned
    (held over [t_k, t_k + dt]), the plant's ground truth at t_k (`truth=True`) and whatever `extra`
    returns (a callable (t, measurements, torques, plant) -> dict of arrays, e.g. FMU diagnostics).
    """

    def __init__(self, truth: bool = True, extra: Callable | None = None):
        self.truth = truth
        self.extra = extra
        self._buffers: dict[str, np.ndarray] = {}
        self._rows = 0
        self.count = 0

    def begin(self, rows: int):
        self._rows = rows
        self._buffers = {}
        self.count = 0

    def _store(self, k: int, values: dict):
        for name, value in values.items():
            arr = np.asarray(value, dtype=float)
            buf = self._buffers.get(name)
            if buf is None:
                buf = self._buffers[name] = np.full((self._rows,) + arr.shape, np.nan)
            buf[k] = arr

    def record(self, k: int, t: float, measurements: dict, torques, plant):
        row = {"t": t, "tau": torques}
        row.update(measurements)
        if self.truth:
            row.update(plant.truth())
        if self.extra is not None:
            row.update(self.extra(t, measurements, torques, plant))
        self._store(k, row)
        self.count = k + 1

    @property
    def arrays(self) -> dict[str, np.ndarray]:
        """Every series as an array (rows recorded, ...)."""
        return {name: buf[:self.count] for name, buf in self._buffers.items()}

    def __getitem__(self, name: str) -> np.ndarray:
        return self._buffers[name][:self.count]

    def keys(self):
        return self._buffers.keys()

    def save_npz(self, path: str | Path):
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(path, **self.arrays)


def run_loop(plant, controller_step: Callable, duration: float, dt: float | None = None,
             recorder: Recorder | None = None, progress: bool | str = False,
             on_step: Callable | None = None) -> Recorder:
    """Run `controller_step(t, measurements) -> torques` against `plant` for `duration` seconds.

    The controller is called at t_k = t_0 + k dt with the plant's measurements at t_k; its torques are
    held for dt (= an integer number of plant steps, default one) while the plant integrates, and the
    measurements at t_{k+1} describe the state after that integration. `on_step(k, t, plant)` runs
    after each period (disturbances, scripted events). `progress` shows a tqdm bar (a string is its label).
    """
    dt = plant.dt if dt is None else float(dt)
    substeps = int(round(dt / plant.dt))
    if substeps < 1 or abs(substeps * plant.dt - dt) > 1e-9 * dt:
        raise ValueError(f"control period dt = {dt} s must be a positive multiple of the plant step {plant.dt} s")
    if not (np.isfinite(duration) and duration > 0):
        raise ValueError(f"duration = {duration} s must be finite and > 0")
    steps = int(round(duration / dt))
    recorder = recorder if recorder is not None else Recorder()
    recorder.begin(steps)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=steps, desc=progress if isinstance(progress, str) else "closed loop", unit="step",
                   mininterval=0.5, leave=False)
    t0 = plant.time
    measurements = plant.measure()
    try:
        for k in range(steps):
            t = t0 + k * dt
            torques = controller_step(t, measurements)
            recorder.record(k, t, measurements, torques, plant)
            plant.step(torques, substeps)
            if on_step is not None:
                on_step(k, t + dt, plant)
            measurements = plant.measure()
            if bar is not None:
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    return recorder
