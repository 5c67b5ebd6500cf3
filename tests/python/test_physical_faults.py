"""Issue 7, item 7: physical faults in closed loop. The MultiArmImpedance FMU (mode "both": object
and internal-force impedance) holds and moves the box with the two iiwa14 of the MuJoCo plant
(scenes/dual_iiwa14_noplate.xml) through fmpy at 1 ms, while

- arm 1's wrist wrench sensor freezes at its last reading (`test_frozen_wrist_sensor`),
- arm 1's wrist wrench sensor drops to zero (`test_wrist_sensor_drops_to_zero`),
- the torque limits are lowered so that a fast lift saturates them (`test_torque_saturation`),
- the box is lifted until both arms are close to their stretched singularity (`test_near_singularity`).

Each test checks, on MuJoCo's truth: the torques applied are finite and within the limits; the
box pose stays bounded (figures below); the internal force (from MuJoCo's wrist sensors:
|f_1 − f_2| / 2 in world axes, the force part of the internal wrench for equal load shares) stays
within the bound the test states and explains; and the fault is reported through the `status`
output bits and once in the log. Figures go to build/reports/faults/summary.json.

What the controller does (src/control/multi_arm/safety.rs): a frozen or zero sensor (bit-identical
readings for fault.frozen_periods = 100 periods) sets status bit 256 and `armK.sensor_frozen` and
is logged once; it is a warning, not a fault: the control law keeps running on the frozen reading.
Saturation sets bit 64 and `armK.saturated` and clips each torque to its limit; near a singularity
bit 32 and `armK.near_singular` are set and damped least squares is active.

Reproduce: `.venv/bin/python -m pytest -q -s tests/python/test_physical_faults.py` (after
`cargo run --release --bin fmu-package -- --all --out build/fmus`).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from tandem_sim.scenarios import multiarm as ma  # noqa: E402

FAULT_ACTIVE, NEAR_SINGULAR, SATURATED, SENSOR_FROZEN = 1, 32, 64, 256
FROZEN_PERIODS = 100                 # fault.frozen_periods (configs/MultiArmImpedance.toml)
SUMMARY = ma.paths.BUILD_DIR / "reports" / "faults" / "summary.json"
T_FAULT = 0.3                        # s: the sensor faults start here, during the hold
LIFT = ([0.0, 0.0, 0.1], [0.0, 0.0, 0.0], 1.0)   # built-in motion: 0.1 m up in 1 s, from t = 0.4 s
OUTPUTS = ma.RECORDED_OUTPUTS + ["arm1.sensor_frozen", "arm2.sensor_frozen", "arm1.near_singular",
                                 "arm2.near_singular", "arm1.sigma_min", "arm2.sigma_min"]


@pytest.fixture(scope="module", autouse=True)
def fmu_built(fmu_dir):
    assert (fmu_dir / "MultiArmImpedance.fmu").is_file()
    return fmu_dir


class FaultySensor:
    """The plant as the controller sees it: arm `arm`'s wrist wrench frozen at its reading at
    t_start ("freeze") or zero ("zero") from t_start on; everything else is the plant itself."""

    def __init__(self, plant, arm: int, kind: str, t_start: float):
        self.plant, self.arm, self.kind, self.t_start = plant, arm, kind, t_start
        self.held = None

    def __getattr__(self, name):
        return getattr(self.plant, name)

    def wrenches(self):
        w = self.plant.wrenches()
        if self.plant.time >= self.t_start - 1e-9:
            if self.kind == "zero":
                w[self.arm] = 0.0
            else:
                if self.held is None:
                    self.held = w[self.arm].copy()
                w[self.arm] = self.held
        return w


def run(params: dict, duration: float, fault: str | None = None, t_fault: float = T_FAULT) -> dict:
    """Closed loop; adds MuJoCo's internal force `f_int` (N), the faulty sensor's force error
    `sensor_error` (N, truth − what the controller got) and the torque limits in force."""
    plant = ma.plant()
    seen = FaultySensor(plant, 0, fault, t_fault) if fault else plant
    fmu = ma.controller(params)
    limits = np.vstack([fmu.get("arm1.torque_limits"), fmu.get("arm2.torque_limits")])
    k_pe = np.asarray(fmu.get("object_impedance.stiffness_p.principal"), float)
    f_int, err, err_m = [], [], []

    def measure(k, t, _seen):
        # MuJoCo's own sensors (closed_loop passes the plant as the controller sees it)
        true = plant.wrenches()
        f = [plant.flange_pose(j)[1] @ true[j][:3] for j in range(2)]
        f_int.append(np.linalg.norm(f[0] - f[1]) / 2.0)
        err.append(np.linalg.norm(true[0][:3] - seen.wrenches()[0][:3]) if fault else 0.0)
        err_m.append(np.linalg.norm(true[0][3:] - seen.wrenches()[0][3:]) if fault else 0.0)

    rec = ma.closed_loop(seen, fmu, duration, on_step=measure, outputs=OUTPUTS)
    fmu.free()
    rec.update(f_int=np.array(f_int), sensor_error=np.array(err), sensor_moment_error=np.array(err_m), limits=limits,
               k_pe=k_pe)
    rec["status"] = rec["status"].astype(int)
    return rec


def common_checks(name: str, rec: dict) -> dict:
    """Torques finite and within the limits (MuJoCo's applied torques = the FMU's outputs)."""
    tau = rec["tau"]
    assert np.isfinite(tau).all(), name
    ratio = np.abs(tau) / rec["limits"][None]
    assert ratio.max() <= 1.0 + 1e-12, (name, ratio.max())
    pos_err = np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1)
    ang_err = np.degrees(ma.quat_angle(rec["object_quat"], rec["object.desired.quaternion"]))
    return {"peak_torque_ratio": float(ratio.max()), "max_position_error_mm": float(pos_err.max() * 1e3),
            "final_position_error_mm": float(pos_err[-1] * 1e3), "max_angle_error_deg": float(ang_err.max()),
            "final_angle_error_deg": float(ang_err[-1]), "status_bits": sorted({int(s) for s in rec["status"]})}


def warnings_with(rec: dict, text: str) -> list[tuple[str, str, str]]:
    return [m for m in rec["messages"] if text in m[2]]


def report(name: str, figures: dict) -> None:
    SUMMARY.parent.mkdir(parents=True, exist_ok=True)
    data = json.loads(SUMMARY.read_text()) if SUMMARY.is_file() else {}
    data[name] = ma._plain(figures)
    SUMMARY.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    print(f"\n{name}: " + json.dumps(ma._plain(figures), indent=1))


@pytest.fixture(scope="module")
def healthy():
    """The same lift without any fault (static torques for the saturation test)."""
    return run({"trajectory.start_time": 0.4, **ma.segments(LIFT)}, 1.8)


@pytest.fixture(scope="module")
def positional():
    """The same lift under the positional controller (mode 0: no wrench feedback at all), the
    reference for the sensor-fault bounds."""
    return run({"mode": ma.MODES["positional"], "trajectory.start_time": 0.4, **ma.segments(LIFT)}, 1.8)


def check_sensor_fault(name: str, kind: str, healthy: dict, positional: dict) -> tuple[dict, dict]:
    rec = run({"trajectory.start_time": 0.4, **ma.segments(LIFT)}, 1.8, fault=kind)
    fig = common_checks(name, rec)
    k0 = int(round(T_FAULT / ma.DT))
    st = rec["status"]
    # reported: bit 256 and arm1.sensor_frozen from FROZEN_PERIODS identical readings on, never
    # before; arm 2 not flagged; the fault policy is not engaged (a warning, not a fault)
    flagged = np.flatnonzero(st & SENSOR_FROZEN)
    assert flagged.size and k0 + FROZEN_PERIODS - 1 <= flagged[0] <= k0 + FROZEN_PERIODS + 1, (name, flagged[:3])
    assert (st[flagged[0]:] & SENSOR_FROZEN).all(), name
    assert (rec["arm1.sensor_frozen"][flagged[0]:] == 1).all() and not rec["arm2.sensor_frozen"].any(), name
    assert not (st & FAULT_ACTIVE).any(), (name, fig["status_bits"])
    lines = warnings_with(rec, "wrench sensor frozen")
    assert len(lines) == 1 and lines[0][0] == "Warning" and "arm 0 wrench sensor frozen" in lines[0][2], rec["messages"]
    # internal force. With arm 1's reading wrong, the internal-force impedance no longer sees
    # what it does: it acts on a wrong estimate, i.e. it is a positional controller (mode 0, which
    # ignores the sensors) whose references are offset until its stiffness balances the estimate.
    # The estimate is off by the internal part of the sensor's force error e (a projection of
    # (e, 0), so at most |e|). Bound: the positional controller's internal force on the same
    # motion plus max |e| over the fault.
    win = slice(k0, None)
    e_max = float(rec["sensor_error"][win].max())
    peak, peak_healthy = float(rec["f_int"][win].max()), float(healthy["f_int"][win].max())
    peak_pos = float(positional["f_int"][win].max())
    bound = peak_pos + e_max
    assert peak <= bound, (name, peak, bound)
    # box pose: the object impedance sees a wrench error of at most |e| and yields K_pe^-1 |e|;
    # the bound uses the softest principal stiffness
    pos_bound_mm = 1e3 * e_max / rec["k_pe"].min()
    assert fig["max_position_error_mm"] <= pos_bound_mm + 1.0, (name, fig["max_position_error_mm"], pos_bound_mm)
    fig.update(flagged_after_periods=int(flagged[0] - k0), peak_internal_force_N=peak,
               peak_internal_force_healthy_N=peak_healthy, peak_internal_force_positional_N=peak_pos,
               max_sensor_force_error_N=e_max, max_sensor_moment_error_Nm=float(rec["sensor_moment_error"][win].max()),
               internal_force_bound_N=bound, final_internal_force_N=float(rec["f_int"][-1]),
               final_sensor_force_error_N=float(rec["sensor_error"][-1]), position_error_bound_mm=pos_bound_mm + 1.0,
               log=lines[0][2])
    return rec, fig


def test_frozen_wrist_sensor(healthy, positional):
    rec, fig = check_sensor_fault("frozen wrist sensor", "freeze", healthy, positional)
    report("frozen_wrist_sensor", fig)


def test_wrist_sensor_drops_to_zero(healthy, positional):
    rec, fig = check_sensor_fault("wrist sensor drops to zero", "zero", healthy, positional)
    # the error is what arm 1 really carries: seeing no load on arm 1, the object impedance takes
    # the missing wrench for an external one and yields, which shifts load onto arm 1, so at rest
    # it carries more than its half share of the box weight (3 kg in the scene), but not all (the
    # disturbance observer ignores repeated readings, so it does not supply the unseen load)
    weight = 3.0 * 9.81
    assert 0.5 * weight < fig["final_sensor_force_error_N"] < weight, fig
    report("wrist_sensor_zero", fig)


def test_torque_saturation(healthy):
    """Torque limits 1.3 x the static holding torque (at least 2 N.m), then a 0.15 m lift in
    0.4 s that needs more: the torques are clipped to the limits, bit 64 and armK.saturated
    report it, the log says it once per arm. Internal force bound: saturation makes the arms'
    flanges lag their references unequally and the rigid grasp turns the difference into
    internal force; the internal-force impedance must keep it below what the positional
    controller (mode 0, no internal-force control) produces under the same limits, and bring it
    back to below 1 N at rest."""
    k_static = int(round(0.35 / ma.DT))
    static = np.abs(healthy["tau"][k_static])
    limits = np.maximum(1.3 * static, 2.0)
    params = {"arm1.torque_limits": list(limits[0]), "arm2.torque_limits": list(limits[1]),
              "trajectory.start_time": 0.3, **ma.segments(([0.0, 0.0, 0.15], [0.0, 0.0, 0.0], 0.4))}
    rec = run(params, 2.0)
    positional = run({**params, "mode": ma.MODES["positional"]}, 2.0)
    fig = common_checks("torque saturation", rec)
    assert np.allclose(rec["limits"], limits), "the lowered limits are in force"
    st = rec["status"]
    k_move = int(round(0.3 / ma.DT))
    sat = (st[k_move:] & SATURATED) != 0
    assert sat.sum() > 50, "the lift saturates the torques"
    assert np.array_equal(sat, (rec["arm1.saturated"][k_move:] + rec["arm2.saturated"][k_move:]) > 0)
    # a saturated step outputs exactly the limit on some joint
    k_sat = k_move + int(np.flatnonzero(sat)[0])
    assert np.isclose(np.abs(rec["tau"][k_sat]) / limits, 1.0).any()
    lines = warnings_with(rec, "torque saturated")
    assert len(lines) == 2 and {("arm 0" in m[2], "arm 1" in m[2]) for m in lines} == {(True, False), (False, True)} \
        or (len(lines) == 1 and "arm 0" in lines[0][2] and "arm 1" in lines[0][2]), rec["messages"]
    assert all(m[0] == "Warning" for m in lines)
    assert not (st & FAULT_ACTIVE).any(), fig["status_bits"]
    # box: tracks within 20 mm during the saturated lift, within 0.1 mm at rest
    assert fig["max_position_error_mm"] < 20.0 and fig["final_position_error_mm"] < 0.1, fig
    win = slice(k_move, None)
    peak, peak_pos = float(rec["f_int"][win].max()), float(positional["f_int"][win].max())
    assert peak < peak_pos and rec["f_int"][-1] < 1.0, (peak, peak_pos, rec["f_int"][-1])
    fig.update(saturated_steps=int(sat.sum()), limits_Nm=limits.tolist(), peak_internal_force_N=peak,
               peak_internal_force_positional_N=peak_pos, final_internal_force_N=float(rec["f_int"][-1]),
               final_internal_force_positional_N=float(positional["f_int"][-1]), log=[m[2] for m in lines])
    report("torque_saturation", fig)


def test_near_singularity():
    """The box lifted 0.45 m in 1.5 s: both arms approach their stretched singularity (smallest
    singular value of J below singularity.sigma_threshold = 0.1); damped least squares keeps the
    joint accelerations bounded at the cost of tracking, so the box stays within 30 mm of the
    desired pose. Internal force bound: the arms' tracking errors differ near the singularity and
    the rigid grasp turns the difference into internal force; the internal-force impedance must
    keep its peak below, and its value at rest under a fifth of, what the positional controller
    (no internal-force control) gives on the same motion."""
    params = {"trajectory.start_time": 0.2, **ma.segments(([0.0, 0.0, 0.45], [0.0, 0.0, 0.0], 1.5))}
    rec = run(params, 2.5)
    positional = run({**params, "mode": ma.MODES["positional"]}, 2.5)
    fig = common_checks("near singularity", rec)
    st = rec["status"]
    sigma = np.minimum(rec["arm1.sigma_min"], rec["arm2.sigma_min"])
    near = (st & NEAR_SINGULAR) != 0
    assert sigma.min() < 0.07 and near.any(), (sigma.min(), fig["status_bits"])
    # the bit is exactly the outputs' near_singular flags, which follow sigma_min < 0.1
    assert np.array_equal(near, (rec["arm1.near_singular"] + rec["arm2.near_singular"]) > 0)
    assert np.array_equal(rec["arm1.near_singular"] > 0, rec["arm1.sigma_min"] < 0.1)
    lines = warnings_with(rec, "near a singularity")
    assert len(lines) == 1 and "arm 0 near a singularity" in lines[0][2] and "arm 1 near a singularity" in lines[0][2], \
        rec["messages"]
    assert lines[0][0] == "Warning" and not (st & FAULT_ACTIVE).any()
    assert fig["max_position_error_mm"] < 30.0 and fig["max_angle_error_deg"] < 1.0, fig
    k0 = int(round(0.2 / ma.DT))
    peak, peak_pos = float(rec["f_int"][k0:].max()), float(positional["f_int"][k0:].max())
    final, final_pos = float(rec["f_int"][-1]), float(positional["f_int"][-1])
    assert peak < peak_pos and final < 0.2 * final_pos, (peak, peak_pos, final, final_pos)
    fig.update(min_sigma=float(sigma.min()), near_singular_steps=int(near.sum()), peak_internal_force_N=peak,
               peak_internal_force_positional_N=peak_pos, final_internal_force_N=final,
               final_internal_force_positional_N=final_pos, log=lines[0][2])
    report("near_singularity", fig)
