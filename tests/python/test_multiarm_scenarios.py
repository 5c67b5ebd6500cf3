"""Issue 4, item 4: the MultiArmImpedance FMU (Caccavale & Villani) in closed loop with the MuJoCo
dual-iiwa14 plant through fmpy, scenarios (a)-(f). Every figure is measured on MuJoCo (box pose,
plate force, wrist sensors) or compared with an analytic solution; each scenario saves a PNG in
build/reports/multiarm/ and writes its figures to build/reports/multiarm/summary.json.

Reproduce: scripts/test, or `.venv/bin/python -m pytest -q -s tests/python/test_multiarm_scenarios.py`
(after `cargo run --release --bin fmu-package -- --all --out build/fmus`).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from tandem_sim.scenarios import multiarm as ma  # noqa: E402

FAULT_ACTIVE, SATURATED = 1, 64


@pytest.fixture(scope="module", autouse=True)
def fmu_built(fmu_dir):
    assert (fmu_dir / "MultiArmImpedance.fmu").is_file()
    return fmu_dir


def report(name: str, figures: dict) -> dict:
    ma.write_summary(name, figures)
    print(f"\n{name}: " + json.dumps(ma._plain(figures), indent=1))
    assert Path(figures["plot"]).is_file()
    return figures


def no_fault(bits) -> bool:
    return all(b & FAULT_ACTIVE == 0 for b in bits)


def test_a_free_space_every_mode():
    f = report("a_free_space", ma.free_space()["figures"])
    for mode in ma.MODES:
        m = f[mode]
        # README (a): <= 5.7e-5 mm and <= 1.8e-5 deg in every mode
        assert m["final_position_error_mm"] < 1e-4, (mode, m)
        assert m["final_angle_error_deg"] < 4e-5, (mode, m)
        # the box really made the motion (MuJoCo), within the same bounds
        assert abs(m["travelled_m"] - 0.2) < 1e-3 and abs(m["turned_deg"] - 60.0) < 0.1, (mode, m)
        assert no_fault(m["status_bits"]) and m["peak_torque_ratio"] < 1.0, (mode, m)


def test_b_grasp_geometry_error():
    f = report("b_grasp_error", ma.grasp_error()["figures"])
    pos30, pos60 = f["positional wn=30"], f["positional wn=60"]
    imp30, imp60 = f["internal_impedance wn=30"], f["internal_impedance wn=60"]
    literal = f["positional eq.8 literal wn=30"]
    # positional: the internal force grows with the inner-loop gains (k_P x 4 -> about x 4)
    assert pos60["steady_internal_force_N"] > 2.5 * pos30["steady_internal_force_N"] > 2.5 * 10.0
    # README (b): 19.2 N and 76.9 N
    assert abs(pos30["steady_internal_force_N"] - 19.2) < 0.2 and abs(pos60["steady_internal_force_N"] - 76.9) < 0.5
    # the controller's estimate agrees with MuJoCo's sensors (squeeze along the sticks)
    for case in (pos30, pos60, imp30, imp60):
        assert abs(abs(case["steady_squeeze_N"]) - case["steady_internal_force_N"]) < 0.05 * case["steady_internal_force_N"] + 0.05
    # eq. 8 as written (internal part compensated too): unbounded until the torque limits
    assert literal["saturated"] and literal["steady_internal_force_N"] > 10 * pos60["steady_internal_force_N"]
    # internal-force impedance: K_pI x half the stick error, whatever the gains, much smaller
    for imp in (imp30, imp60):
        expected = imp["predicted_internal_impedance_force_N"]
        assert abs(imp["steady_internal_force_N"] - expected) < 0.004 * expected, imp  # README: 1.250 N
        assert imp["steady_internal_force_N"] < pos30["steady_internal_force_N"] / 10
        assert imp["peak_internal_force_N"] < 10.0 and no_fault(imp["status_bits"]) and not imp["saturated"]
        # the object reaches its desired pose (as the arms' kinematics see it) at steady state; the
        # true box sits half the stick error away, which no controller can see
        assert imp["kinematic_position_error_mm"] < 0.01
        assert abs(imp["true_position_error_mm"] - ma.STICK_ERROR / 2 * 1e3) < 0.01


def test_c_contact_with_the_plate():
    f = report("c_contact", ma.contact()["figures"])
    imp, pos = f["object_impedance"], f["positional"]
    assert abs(imp["relative_error_vs_eq22"]) < 5e-4, imp  # README: 34.61 N vs 34.62 N
    assert imp["contact_force_ripple_N"] < 0.5 and no_fault(imp["status_bits"])
    # positional: the plate's own stiffness times the desired depth, much larger
    assert pos["steady_contact_force_N"] > 3.0 * imp["steady_contact_force_N"]
    assert abs(pos["steady_contact_force_N"] / pos["predicted_rigid_N"] - 1.0) < 5e-4  # README: 149.98 N


def test_d_external_wrench_follows_the_target_impedance():
    f = report("d_external_wrench", ma.external_wrench()["figures"])
    assert f["max_deviation_translation_rel"] < 0.05, f
    assert f["max_deviation_rotation_rel"] < 0.05, f
    # README (d): 10.000 mm and 1.910 deg
    assert abs(f["measured_displacement_mm"] / f["static_displacement_mm"] - 1.0) < 5e-4
    assert abs(f["measured_rotation_deg"] / f["static_rotation_deg"] - 1.0) < 5e-4
    assert no_fault(f["status_bits"])


def test_e_large_rotation_about_a_skew_axis():
    f = report("e_large_rotation", ma.large_rotation()["figures"])
    assert abs(f["final_turned_deg"] - 170.0) < 0.1
    assert f["max_angle_error_deg"] < 0.1 and f["final_angle_error_deg"] < 2e-3  # README: 9e-4 deg
    # no sign flip: successive quaternions stay on one hemisphere though the input flips 16 times
    assert f["input_sign_flips"] >= 10
    assert f["min_dot_successive_desired_quaternion"] > 0.999
    assert f["min_dot_successive_measured_quaternion"] > 0.999
    assert f["torques_bit_identical_to_sign_continuous_input"]
    # smooth torques: at most 1 % of a joint's limit per millisecond after the start
    assert f["max_torque_step_ratio"] < 0.01, f
    assert f["peak_torque_ratio"] < 1.0 and no_fault(f["status_bits"]) and SATURATED not in f["status_bits"]


def test_f_model_mismatch_is_stable():
    f = report("f_model_mismatch", ma.model_mismatch()["figures"])
    assert f["nominal"]["final_position_error_mm"] < 1e-2
    for name, m in f.items():
        if name == "plot":
            continue
        assert m["finite"] and no_fault(m["status_bits"]) and m["peak_torque_ratio"] < 1.0, (name, m)
    # object mass off by ±10 %: the object impedance settles Δm g / K_pe below/above the goal
    for name in ("mass +10%", "mass -10%"):
        m = f[name]
        assert abs(m["final_z_offset_mm"] - m["predicted_z_offset_mm"]) < 0.02 * abs(m["predicted_z_offset_mm"]), m
        assert m["final_angle_error_deg"] < 0.01
    # unmodelled joint damping: tracking errors during the motion grow with it, decay at rest
    d1, d5 = f["joint damping 0.1 N.m.s/rad"], f["joint damping 0.5 N.m.s/rad"]
    assert d5["max_angle_error_deg"] > d1["max_angle_error_deg"]
    for m in (d1, d5):
        assert m["final_angle_error_deg"] < 0.1 * m["max_angle_error_deg"]
        assert m["final_position_error_mm"] < 1.0
    # ... and come from joint 7 (0.001 kg m² about the flange axis): without it they are small
    d16 = f["joint damping 0.5 N.m.s/rad on joints 1-6"]
    assert d16["max_angle_error_deg"] < 0.05 * d5["max_angle_error_deg"]
    assert d16["final_position_error_mm"] < 0.1 and d16["final_angle_error_deg"] < 0.01
