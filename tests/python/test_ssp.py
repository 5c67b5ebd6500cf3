"""Issue 8, item 2: the SSP system (SystemStructure.ssd with MultiArmImpedance and MultiArmPlant as
resources) run by three co-simulation masters: fmpy's `simulate_ssp`, OSP libcosim
(`CosimExecution.from_ssp_file`) and Ecos (`EcosSimulation`). The three must compute the same
trajectories and the box must reach the goal of the controller's built-in trajectory.

Reproduce: `.venv/bin/python -m pytest -q -s tests/python/test_ssp.py` (after
`cargo run --release --bin fmu-package -- --all --out build/fmus`), or
`PYTHONPATH=python .venv/bin/python -m tandem_sim.ssp --run fmpy --run libcosim --run ecos`.

Tolerances. All three are Jacobi masters stepping the same FMUs at the same 1 ms step, so the
trajectories agree to round-off: fmpy and Ecos bit for bit (measured), libcosim to ~1e-9 N.m in
torque and ~1e-12 rad in joint angle (it keeps time in integer nanoseconds and passes
t_{k+1} - t_k in seconds, so its times and step sizes differ from fmpy's and Ecos's by a few ulps). The bounds
(1 µm, 1e-6 rad, 1e-6 of the quaternion, 1e-4 N.m) are far below anything physical and far above
that round-off. What is compared are outputs (the plant's measurements and object pose, the
controller's torques) at the same communication points: libcosim's observer reports an input as
the value used during the step that ends there, fmpy and Ecos as the value passed on for the next
one, so inputs differ by one step between them by construction.
"""

from __future__ import annotations

import math
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from tandem_sim import ssp  # noqa: E402

STOP = 3.0            # s: the carry ends at 2.0 s, then 1 s of holding
GOAL_POSITION = 1e-3  # m
GOAL_ANGLE = 0.1      # deg
AGREE = {"object.position": 1e-6, "object.quaternion": 1e-6, "q": 1e-6, "dq": 1e-5, "tau": 1e-4}


def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def angle_between(q1, q2) -> float:
    return math.degrees(2.0 * math.acos(min(1.0, abs(float(np.dot(q1, q2))))))


@pytest.fixture(scope="module")
def system(fmu_dir, tmp_path_factory):
    sys_ = ssp.multiarm_system(fmu_dir, stop_time=STOP, controller_params=ssp.carry_parameters())
    path = ssp.write_ssp(sys_, tmp_path_factory.mktemp("ssp") / "MultiArmCarry.ssp")
    return sys_, path


@pytest.fixture(scope="module")
def runs(system):
    _, path = system
    out = {name: runner(path, stop_time=STOP) for name, runner in ssp.RUNNERS.items()}
    print()
    for name, r in out.items():
        print(f"{name:9s} {len(r.time)} steps in {r.wall_time:.1f} s")
    return out


def test_ssp_archive(system, fmu_dir):
    sys_, path = system
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
    assert {"SystemStructure.ssd", "resources/MultiArmImpedance.fmu", "resources/MultiArmPlant.fmu"} <= names
    desc = ssp.read_system(path)  # fmpy's parser validates against the SSP 1.0 schemas
    assert set(desc["components"]) == {"controller", "plant"}
    conns = desc["connections"]
    # 2 arms x (7 q + 7 dq + 3 force + 3 torque) measurements, 2 x 7 torques
    assert len(conns) == 2 * (7 + 7 + 3 + 3) + 2 * 7
    ctrl_inputs = {n for n, kind in desc["components"]["controller"]["connectors"] if kind == "input"}
    plant_inputs = {n for n, kind in desc["components"]["plant"]["connectors"] if kind == "input"}
    assert ctrl_inputs == {c[3] for c in conns if c[2] == "controller"}
    assert plant_inputs == {c[3] for c in conns if c[2] == "plant"} == {f"arm{k}.tau[{i}]" for k in (1, 2) for i in range(1, 8)}
    # the names on both ends are the FMUs' own (connected by name)
    assert all(a_c == b_c for _, a_c, _, b_c in conns)
    assert desc["components"]["controller"]["parameters"]["trajectory.use_builtin"] == ("Boolean", "true")


def _outputs(run):
    return {
        "object.position": run.vector("plant", "object.position"),
        "object.quaternion": run.vector("plant", "object.quaternion"),
        "q": np.hstack([run.vector("plant", f"arm{k}.q") for k in (1, 2)]),
        "dq": np.hstack([run.vector("plant", f"arm{k}.dq") for k in (1, 2)]),
        "tau": np.hstack([run.vector("controller", f"arm{k}.tau") for k in (1, 2)]),
    }


def test_three_masters_agree(runs):
    n = int(round(STOP / ssp.STEP))
    outs = {name: _outputs(r) for name, r in runs.items()}
    for name, r in runs.items():
        assert len(r.time) == n and r.time[-1] == pytest.approx(STOP)
        for key, x in outs[name].items():
            assert np.all(np.isfinite(x)), f"{name}: {key} not finite"
    names = list(runs)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            for key, tol in AGREE.items():
                diff = float(np.abs(outs[a][key] - outs[b][key]).max())
                print(f"{a} vs {b}: max |d {key}| = {diff:.2e} (tolerance {tol:g})")
                assert diff <= tol, f"{a} vs {b}: {key} differs by {diff:.3e} > {tol}"
    # the run is not trivial: the box travels and the arms work
    pos = outs["libcosim"]["object.position"]
    assert np.linalg.norm(pos[-1] - pos[0]) > 0.09
    assert np.abs(outs["libcosim"]["tau"]).max() > 10.0


def test_object_reaches_goal(runs, system, fmu_dir):
    plant = ssp.FmuInterface(fmu_dir / "MultiArmPlant.fmu")
    start = plant.start("object.xyz0")
    assert np.allclose(plant.start("object.rpy0"), 0.0)  # the goal orientation below assumes it
    xyz, rpy, _ = ssp.CARRY
    goal_pos = start + np.asarray(xyz)
    assert rpy[0] == rpy[1] == 0.0
    goal_quat = np.array([math.cos(rpy[2] / 2), 0.0, 0.0, math.sin(rpy[2] / 2)])  # about world z
    for name, r in runs.items():
        pos = r.vector("plant", "object.position")[-1]
        quat = r.vector("plant", "object.quaternion")[-1]
        err_p, err_a = float(np.linalg.norm(pos - goal_pos)), angle_between(quat, goal_quat)
        desired = r.vector("controller", "object.desired.position")[-1]
        print(f"{name:9s} goal error {err_p * 1e3:.3f} mm, {err_a:.4f} deg; contact force max "
              f"{r.vector('plant', 'plate.contact_force').max():.2f} N")
        assert np.allclose(desired, goal_pos, atol=1e-9)  # the controller's trajectory ended there
        assert err_p < GOAL_POSITION and err_a < GOAL_ANGLE, (name, err_p, err_a)
        # the carry stays clear of the plate
        assert r.vector("plant", "plate.contact_force").max() == 0.0


def test_fmpy_verbatim_starts_from_zero_inputs(system):
    """simulate_ssp as shipped feeds 0.0 to every input at the first step; Ecos, given the same
    start, computes the same numbers, and that start differs from the propagated one."""
    _, path = system
    stop = 0.2
    verbatim = ssp.run_fmpy(path, stop_time=stop, initial_outputs=False)
    ecos_zero = ssp.run_ecos(path, stop_time=stop, first_inputs_zero=True)
    ecos = ssp.run_ecos(path, stop_time=stop)
    a, b, c = _outputs(verbatim), _outputs(ecos_zero), _outputs(ecos)
    for key in AGREE:
        assert float(np.abs(a[key] - b[key]).max()) <= AGREE[key], key
    jump = float(np.abs(a["tau"][0] - c["tau"][0]).max())
    print(f"first-step torque, zero start vs propagated start: max difference {jump:.1f} N.m")
    assert jump > 1.0


def test_shipped_trajectory_into_the_plate(fmu_dir, tmp_path):
    """The controller's shipped waypoints: carry, then push the box 2 cm (desired) into the plate
    and hold (4.0 s to 5.0 s). The masters agree to round-off until the first contact; the contact
    force must be steady over the last half of the hold (it chattered with alpha_eps = 1.5, see
    docs/contact_stability.md); the test compares means over the hold: the box's position and the plate's spring
    force K_p x against eq. 22 in series with the plate, F = K_pe K_p / (K_pe + K_p) d."""
    import tomllib

    stop = 5.0
    path = ssp.build(fmu_dir, tmp_path / "MultiArmConfig.ssp", stop_time=stop, trajectory="config")
    runs = {name: runner(path, stop_time=stop) for name, runner in ssp.RUNNERS.items()}
    cfg = tomllib.loads((REPO / "configs" / "MultiArmPlant.toml").read_text())
    k_plate = float(cfg["plate"]["stiffness"])
    assert cfg["plate"]["direction"] == [0.0, 1.0, 0.0]
    surface_y, half_y = float(cfg["plate"]["surface_point"][1]), float(cfg["object"]["size"][1]) / 2
    ctrl = ssp.FmuInterface(fmu_dir / "MultiArmImpedance.fmu")
    assert np.allclose(ctrl.start("object_impedance.stiffness_p.axes"), np.eye(3).ravel())
    k_obj = float(ctrl.start("object_impedance.stiffness_p.principal")[1])
    hold = slice(int(round(4.0 / ssp.STEP)), int(round(5.0 / ssp.STEP)))
    outs = {name: _outputs(r) for name, r in runs.items()}
    first = {name: int(np.argmax(r.vector("plant", "plate.contact_force") > 0.0)) for name, r in runs.items()}
    print()
    assert len(set(first.values())) == 1 and list(first.values())[0] > 0, first
    k0 = list(first.values())[0]
    names = list(runs)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            for key, tol in AGREE.items():
                assert float(np.abs(outs[a][key][:k0] - outs[b][key][:k0]).max()) <= tol, (a, b, key)
    means = {}
    for name, r in runs.items():
        desired_y = float(r.vector("controller", "object.desired.position")[hold, 1].mean())
        depth = desired_y + half_y - surface_y
        predicted = k_obj * k_plate / (k_obj + k_plate) * depth
        spring = k_plate * float(r.vector("plant", "plate.x")[hold].mean())
        box_y = float(r.vector("plant", "object.position")[hold, 1].mean())
        cf = r.vector("plant", "plate.contact_force")[hold]
        means[name] = box_y
        print(f"{name:9s} first contact at {r.time[k0]:.3f} s; hold: plate force K_p x = {spring:.2f} N vs eq. 22 "
              f"{predicted:.2f} N ({spring / predicted - 1:+.1%}); contact force {cf.min():.0f}..{cf.max():.0f} N, "
              f"mean {cf.mean():.2f} N; box y {box_y * 1e3:.2f} mm")
        assert depth == pytest.approx(0.02, abs=1e-3)
        assert spring == pytest.approx(predicted, rel=0.10)
        # steady contact (alpha_eps = 30, docs/contact_stability.md; 1.5 chattered: 1 to 198 N)
        tail = cf[len(cf) // 2:]
        assert tail.max() - tail.min() < 0.05 * tail.mean(), (name, tail.min(), tail.max())
    assert max(means.values()) - min(means.values()) < 0.5e-3
