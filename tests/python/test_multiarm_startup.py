"""Start-up and contact stability of MultiArmImpedance on the MuJoCo plant (fixes of the start-up
transient and of the plate chatter; docs/contact_stability.md).

- The FMU's outputs are calculated at initialization, the harness initialises it on the plant's
  measurements and lets the plant hold those torques: the first wrist reading is the held load
  (half the 3 kg box each, 14.715 N up, world) and the first 50 ms show no internal-force or
  squeeze transient. Before: first reading (-3.6, -0.9, -2.1) N, peaks 7.7 N / 12.5 N (mode both).
- The linear loop model finds the shipped alpha_eps = 1.5 unstable and the default 30 stable
  against both plants' contacts at the default 50 Hz cutoff, as the closed loops show.

Reproduce: `.venv/bin/python -m pytest -q -s tests/python/test_multiarm_startup.py`.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from tandem_sim import contact_stability as cs  # noqa: E402
from tandem_sim import startup  # noqa: E402
from tandem_sim.scenarios import multiarm as ma  # noqa: E402


@pytest.mark.parametrize("mode", ["positional", "both"])
def test_no_start_up_transient(fmu_dir, mode):
    f = startup.first_window(ma.plant(), {"mode": ma.MODES[mode], "trajectory.start_time": 0.2,
                                          **ma.segments(ma.FREE_MOTION)}, 0.05, fmu_dir / "MultiArmImpedance.fmu")
    print(f"\n{mode}: {f}")
    half_weight = 3.0 * 9.81 / 2.0
    for k, force in enumerate(f["first_wrist_force_world_N"]):
        np.testing.assert_allclose(force, [0.0, 0.0, half_weight], atol=0.05, err_msg=f"arm {k + 1}")
    assert f["peak_internal_force_N"] < 0.1, f
    assert f["peak_squeeze_N"] < 0.1, f


def test_linear_model_bounds():
    for name, (k, d) in cs.rotational_contacts().items():
        old = dict(cs.ROTATION_IMPEDANCE, alpha=1.5, damping=1.5)
        assert cs.spectral_radius(50.0, k, d, impedance=old, **cs.ROTATION)[0] > 1.0, name
        assert cs.spectral_radius(50.0, k, d, impedance=cs.ROTATION_IMPEDANCE, **cs.ROTATION)[0] < 1.0, name
        assert cs.ROTATION_IMPEDANCE["alpha"] > cs.min_alpha(50.0, k, d, cs.ROTATION_IMPEDANCE, **cs.ROTATION)
    k, d = cs.mujoco_contact()
    assert cs.bound(k, d, **cs.MUJOCO) == float("inf"), "translation along y: stable at every cutoff"
