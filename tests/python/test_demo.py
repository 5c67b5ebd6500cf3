"""Issue 8, item 3: the flagship demo (scripts/demo). Runs the short demo (python -m tandem_sim.demo
--short) into a temporary folder, then checks that every output exists and that the run's key
figures are physically right: the box (MuJoCo) reaches its goal, the steady contact force (MuJoCo's
plate slide) matches the object impedance in series with the plate, no torque exceeds its limit and
the controller never reports a fault.

Reproduce: `.venv/bin/python -m pytest -q tests/python/test_demo.py` (builds the FMUs if missing).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

# tolerances (the issue-4 acceptance figures for the free-space motion and the contact)
POSITION_TOL_MM = 1.0
ANGLE_TOL_DEG = 0.1
CONTACT_REL_TOL = 0.05
CONTACT_RIPPLE_N = 0.5
# a rigid grasp with the controller's exact geometry: the internal force stays near zero once the
# controller has started (the start-up transient is reported separately)
INTERNAL_FORCE_TASK_N = 2.0


@pytest.fixture(scope="module")
def demo(fmu_dir, tmp_path_factory):
    assert (fmu_dir / "MultiArmImpedance.fmu").is_file()
    out = tmp_path_factory.mktemp("demo")
    env = dict(os.environ, PYTHONPATH=str(REPO / "python") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    res = subprocess.run([sys.executable, "-m", "tandem_sim.demo", "--short", "--no-progress", "--out", str(out)],
                         cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, f"demo failed:\n{res.stdout}\n{res.stderr}"
    print(res.stdout)
    return out, json.loads((out / "figures.json").read_text())


def test_outputs_exist(demo):
    out, fig = demo
    for name in ("object_pose.png", "internal_wrench.png", "contact_force.png", "joint_torques.png", "scene.gif"):
        path = out / name
        assert path.is_file() and path.stat().st_size > 10_000, name
        assert path.read_bytes()[:4] in (b"\x89PNG", b"GIF8"), name
    frames = sorted((out / "frames").glob("frame_*.png"))
    assert len(frames) == fig["render"]["frames"] >= 10
    page = (out / "index.html").read_text()
    for name in fig["plots"].values():
        assert f'src="{name}"' in page
    assert 'src="scene.gif"' in page
    # the key figures and the prediction's formula are on the page
    assert f"{fig['contact_force_N']:.3f} N / {fig['contact_force_predicted_N']:.3f} N" in page
    assert f"{fig['final_position_error_mm']:.4f} mm" in page
    assert "K_pe K_plate / (K_pe + K_plate)" in page
    assert fig["render"]["backend"] in ("egl", "osmesa", "glfw", "matplotlib")


def test_object_reaches_its_goals(demo):
    _, fig = demo
    # after the carry (free space) and at the end, back at the start pose after the retreat
    assert fig["carry_position_error_mm"] < POSITION_TOL_MM and fig["carry_angle_error_deg"] < ANGLE_TOL_DEG, fig
    assert fig["final_position_error_mm"] < POSITION_TOL_MM and fig["final_angle_error_deg"] < ANGLE_TOL_DEG, fig
    assert fig["max_position_error_carry_mm"] < 2.0 * POSITION_TOL_MM, fig


def test_contact_force_matches_the_impedance_prediction(demo):
    _, fig = demo
    # the box really pressed into the plate: 20 mm commanded, the plate yielded by F / K_plate
    assert fig["commanded_penetration_mm"] > 10.0 and fig["plate_deflection_mm"] > 1.0, fig
    assert fig["contact_force_predicted_N"] > 10.0, fig
    assert abs(fig["contact_force_relative_error"]) < CONTACT_REL_TOL, fig
    assert fig["contact_force_ripple_N"] < CONTACT_RIPPLE_N, fig


def test_torques_within_limits_and_no_fault(demo):
    _, fig = demo
    assert fig["peak_torque_ratio"] < 1.0, fig
    assert "torque saturated" not in fig["status_seen"], fig
    assert not fig["fault"], fig
    assert max(fig["peak_internal_force_task_N"]) < INTERNAL_FORCE_TASK_N, fig
