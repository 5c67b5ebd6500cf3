"""The cell tools (scripts/cell, python/tandem_sim/cell): every example cell in cells/ verifies on
MuJoCo through its generated FMU; every generated and shipped multi-arm FMU passes fmpy's
validation and steps 1 s at its start values with fmi2OK and no status bit; bad cells get one line
naming the cause (never a traceback)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from tandem_sim.cell.verify import verify  # noqa: E402

CELLS = ["dual_iiwa14", "dual_ur5e", "iiwa14_ur5e", "triple_iiwa14"]
# README "Your own cell": the turn each cell reaches, deg, and the home postures' sigma_min(J)
TURN = {"dual_iiwa14": 60, "dual_ur5e": 30, "iiwa14_ur5e": 60, "triple_iiwa14": 30}
SIGMA_MIN = {"dual_ur5e": [0.194, 0.194], "iiwa14_ur5e": [0.236, 0.206], "triple_iiwa14": [0.189, 0.189, 0.184]}


@pytest.fixture(scope="module", params=CELLS)
def verified(request):
    return verify(REPO / "cells" / f"{request.param}.toml")


def _scenario(report, name):
    return next(s for s in report["scenarios"] if s["name"] == name)


def _check(report, scenario, figure):
    s = next(s for s in report["scenarios"] if s["name"] == scenario)
    return next(c for c in s["checks"] if c["figure"].startswith(figure))


def test_cell_verifies(verified):
    failed = [f"{s['name']}: {s['summary']} {s['notes']}" for s in verified["scenarios"] if s["passed"] is False]
    assert verified["passed"] and not failed, failed
    names = {s["name"] for s in verified["scenarios"]}
    assert names == {"free_space", "grasp_error", "contact", "external_wrench", "large_rotation", "mass_error",
                     "perturbed_plant", "joint_torque_sensing"}
    # the perturbed plant with the observer off is reported beside the checks: finite and nonzero
    baseline = _scenario(verified, "perturbed_plant")["baseline"]
    assert all(np.isfinite(v) and v > 0 for k, v in baseline.items() if k != "status_bits"), baseline
    if verified["cell"] == "dual_iiwa14":  # the README's figures, with the observer and without
        checks = {c["figure"]: c["value"] for c in _scenario(verified, "perturbed_plant")["checks"]}
        assert checks["static position error, observer on"] < 1e-4, checks  # 4.6e-5 mm
        assert checks["static orientation error, observer on"] < 2e-5, checks  # 9.5e-6 deg
        assert checks["steady internal force, observer on"] < 3e-4, checks  # 1.1e-4 N
        assert abs(checks["steady contact force, observer on"] - 22.7375) < 2e-3, checks
        assert 12.0 < baseline["peak_position_error_mm"] < 13.2, baseline  # 12.6 mm
    # joint-torque sensing, wrist sensors removed: eq. 22 within 0.1 % (exact plant) and 5 % (perturbed)
    for figure, tol in (("steady contact force, exact plant", 0.001), ("steady contact force, perturbed plant", 0.05)):
        c = _check(verified, "joint_torque_sensing", figure)
        assert c["tolerance"] == tol and c["relative"] and c["error"] <= tol, c
    jt = _scenario(verified, "joint_torque_sensing")
    assert jt["baseline"]["ripple_exact_N"] < 1e-3, jt["baseline"]
    if verified["cell"] == "dual_iiwa14":  # docs/robustness.md's figures
        c = _check(verified, "joint_torque_sensing", "steady contact force, perturbed plant")
        assert abs(c["value"] - 23.010) < 0.05, c
        assert 4.0 < jt["baseline"]["ripple_perturbed_N"] < 5.2, jt["baseline"]  # 4.6 N
    if verified["cell"] == "dual_ur5e":
        assert jt["baseline"]["ripple_perturbed_N"] < 0.1, jt["baseline"]  # 0.045 N
    if verified["cell"] == "triple_iiwa14":  # the tare matters: +0.0 % with it, −5.2 % without
        c = _check(verified, "joint_torque_sensing", "steady contact force, perturbed plant")
        assert c["error"] < 1e-3, c
        assert abs(jt["baseline"]["steady_contact_force_no_tare_N"] - 35.60) < 0.1, jt["baseline"]
        assert 8.0 < jt["baseline"]["ripple_perturbed_N"] < 12.5, jt["baseline"]  # 10.2 N
    # the acceptance tolerances, read back from the report (each check compares MuJoCo with its prediction)
    for figure, tol in (("final position error", 0.01), ("final orientation error", 0.01)):
        c = _check(verified, "free_space", figure)
        assert c["tolerance"] == tol and c["value"] <= tol, c
    c = _check(verified, "grasp_error", "steady internal force")
    assert c["tolerance"] == 0.05 and c["relative"] and c["error"] <= 0.05, c
    c = _check(verified, "contact", "steady contact force")
    assert c["tolerance"] == 0.01 and c["error"] <= 0.01, c
    for figure in ("static displacement", "static rotation"):
        c = _check(verified, "external_wrench", figure)
        assert c["tolerance"] == 0.01 and c["error"] <= 0.01, c
    turn = next(s for s in verified["scenarios"] if s["name"] == "large_rotation")["notes"]
    assert any(n.startswith(f"turn {TURN[verified['cell']]} deg") for n in turn), turn
    if verified["cell"] in SIGMA_MIN:
        sigma = [a["sigma_min"] for a in verified["arms"]]
        assert np.allclose(sigma, SIGMA_MIN[verified["cell"]], atol=5e-4), sigma
    out = Path(verified["dir"])
    assert (out / "report.html").is_file() and (out / "report.json").is_file()
    assert all((out / s["plot"]).is_file() for s in verified["scenarios"] if s["passed"] is not None)


def default_run(path: Path, seconds: float = 1.0) -> tuple[int, int, list]:
    """Steps an FMU at its start values: (non-OK steps, OR of `status` if it has one, log messages)."""
    md = read_model_description(str(path))
    unzipped = extract(str(path))
    messages = []
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="default", fmiCallLogger=None)
    fmu.instantiate(loggingOn=True, callbacks=None)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    status_vr = [v.valueReference for v in md.modelVariables if v.name == "status"]
    real_out = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    h = 1e-3
    bad, bits = 0, 0
    for i in range(int(round(seconds / h))):
        if fmu.fmi2DoStep(fmu.component, i * h, h, 1) != 0:
            bad += 1
        if status_vr:
            bits |= fmu.getInteger(status_vr)[0]
    assert np.all(np.isfinite(fmu.getReal(real_out)))
    fmu.terminate()
    fmu.freeInstance()
    return bad, bits, messages


def generated_fmus() -> list[Path]:
    return sorted((REPO / "build" / "cells").glob("*/fmus/*.fmu"))


def test_generated_and_shipped_fmus_validate_and_run_at_their_start_values(verified, fmu_dir):
    paths = [p for p in generated_fmus() if p.parent.parent.name == verified["cell"]]
    assert len(paths) == 2
    if verified["cell"] == CELLS[0]:
        paths += [fmu_dir / "MultiArmImpedance.fmu", fmu_dir / "MultiArmPlant.fmu"]
    for path in paths:
        assert validate_fmu(str(path)) == [], path
        bad, bits, _ = default_run(path)
        assert (bad, bits) == (0, 0), f"{path.name}: {bad} non-OK steps, status bits {bits}"


def test_the_shipped_cell_file_reproduces_the_shipped_home_posture(repo_root):
    """cells/dual_iiwa14.toml solves to the postures of configs/MultiArmImpedance.toml (made by hand)."""
    import tomllib

    from tandem_sim.cell.build import home

    h = home(repo_root / "cells" / "dual_iiwa14.toml")
    shipped = tomllib.loads((repo_root / "configs" / "MultiArmImpedance.toml").read_text())
    for q, arm in zip(h.q0, shipped["arms"]):
        assert np.max(np.abs(q - np.asarray(arm["q0"]))) < 1e-9


BAD = {
    "unreachable": ("base_xyz = [-0.85, 0.0, 0.0]", "base_xyz = [-2.5, 0.0, 0.0]", "cannot reach its grasp"),
    "unknown frame": ('flange = "iiwa_link_ee"\nbase_xyz = [-0.85', 'flange = "iiwa_tool"\nbase_xyz = [-0.85', "has no frame 'iiwa_tool'"),
    "too heavy": ("mass = 3.0", "mass = 60.0", "too heavy"),
    "wrench convention": ('flange = "iiwa_link_ee"\nbase_xyz = [0.85', 'flange = "iiwa_link_ee"\nwrench = "object_to_flange"\nbase_xyz = [0.85', "is not a wrench convention"),
    "URDF fails to load": (None, None, "'ball'"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_cells_get_one_line(case, tmp_path, repo_root):
    old, new, expected = BAD[case]
    text = (repo_root / "cells" / "dual_iiwa14.toml").read_text().replace("../models/", f"{repo_root}/models/")
    if old is None:
        broken = tmp_path / "broken.urdf"
        broken.write_text((repo_root / "models" / "iiwa14.urdf").read_text().replace('type="revolute"', 'type="ball"', 1))
        text = text.replace(f"{repo_root}/models/iiwa14.urdf", str(broken), 1)
    else:
        assert old in text, old
        text = text.replace(old, new, 1)
    cell = tmp_path / "cell.toml"
    cell.write_text(text)
    env = dict(os.environ, PYTHONPATH=str(repo_root / "python"))
    command = "solve" if case in ("unreachable", "too heavy") else "check"
    out = subprocess.run([sys.executable, "-m", "tandem_sim.cell", command, str(cell)], capture_output=True, text=True,
                         env=env, cwd=repo_root)
    assert out.returncode == 2, (out.stdout, out.stderr)
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in out.stderr, out.stderr
    assert expected in lines[0], lines[0]


@pytest.mark.parametrize("master", ["fmpy", "libcosim"])
@pytest.mark.parametrize("name", ["dual_iiwa14", "dual_ur5e"])
def test_the_cell_ssp_holds_the_object_under_two_masters(name, master):
    """The generated SSP (controller FMU + plant FMU of the same cell) under fmpy and OSP libcosim:
    started at the nominal operating point, the object stays at its home pose (0.1 mm, 0.01°)."""
    from tandem_sim import ssp
    from tandem_sim.cell.build import build
    from tandem_sim.cell.spec import load_cell

    path = build(REPO / "cells" / f"{name}.toml")["ssp"]
    run = ssp.RUNNERS[master](path, stop_time=1.0)
    cell = load_cell(REPO / "cells" / f"{name}.toml")
    pos = run.vector("plant", "object.position")
    quat = run.vector("plant", "object.quaternion")
    drift = np.max(np.linalg.norm(pos - cell.object.xyz, axis=1))
    angle = np.degrees(2 * np.arccos(np.minimum(1.0, np.abs(quat[:, 0]))).max())
    assert drift < 1e-4 and angle < 0.01, (drift, angle)
    status = run[("controller", "status")]
    assert np.all(status == 0), sorted(set(status.astype(int)))


def test_cell_demo_writes_plots_and_frames(tmp_path):
    from tandem_sim.cell.demo import demo

    files = demo(REPO / "cells" / "dual_ur5e.toml", frame_every=1000)
    names = {f.name for f in files}
    assert {"object_pose.png", "joint_torques.png", "contact_force.png", "scene.gif"} <= names
    assert all(f.stat().st_size > 1000 for f in files)
    assert len(list((files[0].parent / "frames").glob("frame_*.png"))) >= 5
