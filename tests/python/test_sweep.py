"""Issue 8, item 4: a small batch sweep of the MultiArmImpedance impedance parameters on a Dask
LocalCluster (2 worker processes), MuJoCo plant, checked for completeness and for physical
consistency with what the impedance equations predict.

Reproduce: `.venv/bin/python -m pytest -q -s tests/python/test_sweep.py` (after
`cargo run --release --bin fmu-package -- --all --out build/fmus`), or the command
`scripts/sweep --grid object_stiffness=750,3000 --grid internal_stiffness=250,1000`.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from tandem_sim import sweep  # noqa: E402

OBJECT_K = (750.0, 3000.0)     # N/m, K_pe
INTERNAL_K = (250.0, 1000.0)   # N/m, K_pI


@pytest.fixture(scope="module")
def table(fmu_dir, tmp_path_factory):
    from distributed import LocalCluster

    points = sweep.grid({"object_stiffness": OBJECT_K, "internal_stiffness": INTERNAL_K})
    task = sweep.Task()
    stem = tmp_path_factory.mktemp("sweep") / "small"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        # the command-line path: a scheduler address, as for a remote cluster
        rows = sweep.run(points, task, fmu=fmu_dir / "MultiArmImpedance.fmu", scheduler=cluster.scheduler_address,
                         progress=False)
    csv_path, md_path = sweep.write_table(rows, stem, task)
    back = sweep.read_csv(csv_path)
    print()
    print(sweep.markdown(back, task))
    return {"points": points, "rows": back, "md": md_path.read_text(), "task": task}


def _row(table, k_obj, k_int):
    (row,) = [r for r in table["rows"] if r["object_stiffness"] == k_obj and r["internal_stiffness"] == k_int]
    return row


def test_table_is_complete(table):
    rows = table["rows"]
    assert len(rows) == len(table["points"]) == 4
    assert [r["index"] for r in rows] == [0, 1, 2, 3]
    for r, p in zip(rows, table["points"]):
        assert r["status"] == "ok", r["status"]
        assert {k: r[k] for k in p} == p
        for name, _ in sweep.FIGURES:
            assert math.isfinite(r[name]), f"row {r['index']}: {name} = {r[name]}"
    # the markdown table has a header, a rule and one line per run
    lines = [ln for ln in table["md"].splitlines() if ln.startswith("|")]
    assert len(lines) == 2 + 4


def test_internal_force_follows_internal_stiffness(table):
    # steady state: each arm's internal impedance takes half the 5 mm stick error, so the arms pull
    # on the box with K_pI e / 2; four times K_pI gives (about) four times the pull
    e = table["task"].stick_error
    for k_obj in OBJECT_K:
        soft, stiff = _row(table, k_obj, INTERNAL_K[0]), _row(table, k_obj, INTERNAL_K[1])
        assert soft["steady_internal_force_N"] < 0 and stiff["steady_internal_force_N"] < 0  # pulling
        assert abs(stiff["steady_internal_force_N"]) > 2.0 * abs(soft["steady_internal_force_N"])
    # out of the stiff contact (K_pe = 750 N/m) the pull is the predicted one within 10 %
    for k_int in INTERNAL_K:
        r = _row(table, OBJECT_K[0], k_int)
        assert r["predicted_internal_force_N"] == pytest.approx(-k_int * e / 2)
        assert r["steady_internal_force_N"] == pytest.approx(r["predicted_internal_force_N"], rel=0.10)


def test_contact_force_follows_object_stiffness(table):
    # eq. 22 in series with the plate: F = K_pe K_p / (K_pe + K_p) d, measured on MuJoCo's plate
    for k_int in INTERNAL_K:
        soft, stiff = _row(table, OBJECT_K[0], k_int), _row(table, OBJECT_K[1], k_int)
        assert stiff["steady_contact_force_N"] > 2.0 * soft["steady_contact_force_N"] > 0
    for r in table["rows"]:
        assert abs(r["contact_force_error_rel"]) < 0.08, r
        assert r["contact_force_error_N"] == pytest.approx(r["steady_contact_force_N"] - r["predicted_contact_force_N"])
        assert r["peak_contact_force_N"] >= r["steady_contact_force_N"]


def test_tracking_and_limits(table):
    # out of contact the box follows the desired path to within the bias that the wrong stick
    # gives the controller's object estimate (about e / 2), and no joint reaches its torque limit
    e_mm = table["task"].stick_error * 1e3
    for r in table["rows"]:
        assert 0.0 < r["tracking_error_mm"] < e_mm
        assert r["final_angle_error_deg"] < 0.5
        assert r["peak_torque_ratio"] < 1.0
        assert r["peak_internal_force_N"] >= abs(r["steady_internal_force_N"])


def test_point_generation_and_validation():
    g = sweep.grid({"object_stiffness": [1.0, 2.0], "internal_damping": [3.0, 4.0, 5.0]})
    assert len(g) == 6 and g[0] == {"object_stiffness": 1.0, "internal_damping": 3.0}
    assert g[-1] == {"object_stiffness": 2.0, "internal_damping": 5.0}
    r1 = sweep.random_sample({"object_stiffness": (100.0, 10000.0)}, 50, seed=7)
    assert r1 == sweep.random_sample({"object_stiffness": (100.0, 10000.0)}, 50, seed=7)
    ks = [p["object_stiffness"] for p in r1]
    assert min(ks) >= 100.0 and max(ks) <= 10000.0
    assert min(ks) < 1000.0 < max(ks)  # log-uniform: both decades are visited
    p = sweep.fmu_parameters({"object_stiffness": 800.0, "internal_damping": 400.0})
    assert p["object_impedance.stiffness_p.principal"] == [800.0] * 3
    assert p["internal_impedance.damping_p"] == [400.0, 0, 0, 0, 400.0, 0, 0, 0, 400.0]
    with pytest.raises(ValueError, match="unknown sweep parameter 'stiffness'"):
        sweep.fmu_parameters({"stiffness": 1.0})
    with pytest.raises(ValueError, match="internal_stiffness = -1.0 must be finite and > 0"):
        sweep.fmu_parameters({"internal_stiffness": -1.0})
    with pytest.raises(ValueError, match=r"range of object_damping: need 0 < lo <= hi, got \[5.0, 1.0\]"):
        sweep.random_sample({"object_damping": (5.0, 1.0)}, 3)
