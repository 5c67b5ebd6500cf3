"""Measurement faults between plant and controller (for closed-loop fault tests): a wrist wrench
sensor that freezes at its last value or drops to zero from a given time on."""

from __future__ import annotations

from typing import Callable

import numpy as np


def wrench_sensor_fault(controller_step: Callable, arm: int, kind: str, t_start: float,
                        t_end: float = np.inf) -> Callable:
    """Wrap `controller_step(t, measurements)` so that arm `arm`'s "wrench" measurement is frozen
    ("freeze": the last value before t_start) or zero ("zero") for t_start <= t < t_end."""
    if kind not in ("freeze", "zero"):
        raise ValueError(f"fault kind = {kind!r}: expected 'freeze' or 'zero'")
    held: dict[str, np.ndarray] = {}

    def faulty(t: float, measurements: dict):
        wrench = np.array(measurements["wrench"], dtype=float)
        if t_start <= t < t_end:
            if kind == "zero":
                wrench[arm] = 0.0
            else:
                wrench[arm] = held.setdefault("value", wrench[arm].copy())
        else:
            # remember the healthy reading the fault will freeze
            held["value"] = wrench[arm].copy()
        return controller_step(t, dict(measurements, wrench=wrench))

    return faulty
