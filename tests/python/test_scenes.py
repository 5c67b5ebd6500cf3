"""The MuJoCo scenes and the Python harness: MJCF dynamics against Pinocchio on the URDF, the IK
keyframe, the wrench-sensor convention, the plate's force model, the closed loop, the renderer."""

import json
import re
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

import mujoco  # noqa: E402
import pinocchio as pin  # noqa: E402

from tandem_sim import mjcf, paths  # noqa: E402
from tandem_sim.controllers import HoldController, load_share_wrenches  # noqa: E402
from tandem_sim.loop import Recorder, run_loop  # noqa: E402
from tandem_sim.plant import ArmPlant, DualArmPlant, PlanarArmPlant, shift_wrench  # noqa: E402

ARTIFACTS = REPO / "build" / "test_scenes"


@pytest.fixture(scope="module")
def dual():
    return DualArmPlant()


@pytest.fixture(scope="module")
def geometry():
    return json.loads((paths.SCENES_DIR / "dual_iiwa14.json").read_text())


def rel_err(a, b):
    return np.linalg.norm(np.asarray(a) - np.asarray(b)) / max(np.linalg.norm(b), 1e-300)


def pin_model(urdf):
    model = pin.buildModelFromUrdf(str(urdf))
    return model, model.createData()


def pin_terms(model, data, q, v):
    mass = pin.crba(model, data, q)
    mass = np.triu(mass) + np.triu(mass, 1).T
    return mass, pin.nonLinearEffects(model, data, q, v).copy()


def pose_matrix(pos, rot):
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = rot, pos
    return t


# ------------------------------------------------------------------------------------------- files


def _split_key(text):
    keys = re.findall(r'qpos="([^"]*)"', text)
    return re.sub(r'qpos="[^"]*"', 'qpos="..."', text), [np.array(k.split(), float) for k in keys]


def _assert_close_tree(a, b, where="json"):
    if isinstance(a, dict):
        assert a.keys() == b.keys(), where
        for k in a:
            _assert_close_tree(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _assert_close_tree(x, y, f"{where}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= 1e-9 * max(1.0, abs(b)), f"{where}: {a} != {b}"
    else:
        assert a == b, f"{where}: {a!r} != {b!r}"


def test_committed_scenes_are_generated_from_the_urdf():
    """scenes/* equal what scripts/gen-scenes writes now (keyframes to 1e-9: the IK is iterative)."""
    for name, text in mjcf.generate_all().items():
        committed = (paths.SCENES_DIR / name).read_text()
        if name.endswith(".json"):
            _assert_close_tree(json.loads(text), json.loads(committed), name)
            continue
        body_new, keys_new = _split_key(text)
        body_old, keys_old = _split_key(committed)
        assert body_new == body_old, f"{name} is out of date: run scripts/gen-scenes"
        for kn, ko in zip(keys_new, keys_old):
            np.testing.assert_allclose(kn, ko, atol=1e-9)


def test_motors_and_limits_come_from_the_urdf(dual):
    from tandem_sim.urdf import load_urdf

    robot = load_urdf(paths.IIWA14_URDF)
    m = dual.model
    for k in range(2):
        np.testing.assert_array_equal(dual.effort_limits[k], robot.effort_limits())
        for a, lim in zip(dual.uadr[k], robot.effort_limits()):
            np.testing.assert_array_equal(m.actuator_ctrlrange[a], [-lim, lim])
            np.testing.assert_array_equal(m.actuator_forcerange[a], [-lim, lim])
            assert m.actuator_gear[a, 0] == 1.0 and m.actuator_biastype[a] == 0  # a pure torque motor
        jids = m.dof_jntid[dual.vadr[k]]
        np.testing.assert_array_equal(m.jnt_range[jids], robot.position_limits())
        # nominal plant: no armature, damping or friction loss on the arms
        assert not np.any(m.dof_armature[dual.vadr[k]])
        assert not np.any(m.dof_damping[dual.vadr[k]])
        assert not np.any(m.dof_frictionloss[dual.vadr[k]])
    assert m.opt.timestep == 0.001
    np.testing.assert_array_equal(m.opt.gravity, [0, 0, -9.81])
    assert m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_REFSAFE


# ---------------------------------------------------------------------------------- dynamics


def _random_states(rng, lower, upper, n=20):
    for _ in range(n):
        yield rng.uniform(lower, upper), rng.uniform(-1.5, 1.5, size=len(lower))


@pytest.mark.parametrize("arm", [0, 1])
def test_dual_scene_arm_dynamics_equal_pinocchio(dual, arm):
    """M(q) and C qdot + g of each arm of the dual scene equal Pinocchio's on models/iiwa14.urdf."""
    model, data = pin_model(paths.IIWA14_URDF)
    plant = DualArmPlant()
    plant.set_weld_active(False)
    rng = np.random.default_rng(7 + arm)
    worst_m = worst_b = 0.0
    for q, v in _random_states(rng, model.lowerPositionLimit, model.upperPositionLimit):
        qs, vs = plant.q_home.copy(), np.zeros((2, 7))
        qs[arm], vs[arm] = q, v
        qs[1 - arm] = rng.uniform(model.lowerPositionLimit, model.upperPositionLimit)
        vs[1 - arm] = rng.uniform(-1, 1, 7)
        plant.set_arm_state(qs, vs)
        mass_ref, bias_ref = pin_terms(model, data, q, v)
        worst_m = max(worst_m, rel_err(plant.arm_mass_matrix(arm), mass_ref))
        worst_b = max(worst_b, rel_err(plant.arm_bias(arm), bias_ref))
        # the arms do not couple through the tree
        assert not np.any(plant.mass_matrix()[np.ix_(plant.vadr[0], plant.vadr[1])])
    assert worst_m < 1e-9 and worst_b < 1e-9, (worst_m, worst_b)


@pytest.mark.parametrize("scene,urdf", [("iiwa14", paths.IIWA14_URDF), ("planar3", paths.PLANAR3_URDF),
                                        ("planar6", paths.PLANAR6_URDF)])
def test_single_arm_scene_dynamics_equal_pinocchio(scene, urdf):
    model, data = pin_model(urdf)
    plant = ArmPlant(paths.SCENES_DIR / f"{scene}.xml")
    assert plant.joint_names == [model.names[i] for i in range(1, model.njoints)]
    lower = np.maximum(model.lowerPositionLimit, -3.0)
    upper = np.minimum(model.upperPositionLimit, 3.0)
    for q, v in _random_states(np.random.default_rng(3), lower, upper):
        plant.set_q(q, v)
        mass_ref, bias_ref = pin_terms(model, data, q, v)
        assert rel_err(plant.arm_mass_matrix(), mass_ref) < 1e-9
        assert rel_err(plant.arm_bias(), bias_ref) < 1e-9
        # gravity acts about z-joints of the planar arms not at all
        if scene != "iiwa14":
            assert np.allclose(pin.computeGeneralizedGravity(model, data, q), 0.0, atol=1e-12)


def test_flange_pose_and_jacobian_equal_pinocchio(dual, geometry):
    """World flange pose = base pose (from the scene figures) x Pinocchio FK; Jacobians likewise."""
    model, data = pin_model(paths.IIWA14_URDF)
    fid = model.getFrameId("iiwa_link_ee")
    plant = DualArmPlant()
    rng = np.random.default_rng(11)
    from tandem_sim.urdf import rotation_from_rpy

    bases = [pose_matrix(a["base_xyz"], rotation_from_rpy(a["base_rpy"])) for a in geometry["arms"]]
    for _ in range(5):
        qs = rng.uniform(model.lowerPositionLimit, model.upperPositionLimit, size=(2, 7))
        plant.set_arm_state(qs)
        for k in range(2):
            pin.forwardKinematics(model, data, qs[k])
            pin.updateFramePlacements(model, data)
            ref = bases[k] @ data.oMf[fid].homogeneous
            pos, rot = plant.flange_pose(k)
            np.testing.assert_allclose(pos, ref[:3, 3], atol=1e-12)
            np.testing.assert_allclose(rot, ref[:3, :3], atol=1e-12)
            pin.computeJointJacobians(model, data, qs[k])
            jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            rb = bases[k][:3, :3]
            np.testing.assert_allclose(plant.jacobian(k), np.vstack([rb @ jac[:3], rb @ jac[3:]]), atol=1e-12)


def test_planar_sites_and_jacobian_are_analytic():
    plant = PlanarArmPlant("planar3")
    q = np.array([0.3, -0.7, 1.1])
    plant.set_q(q)
    angles = np.cumsum(q)
    joint3 = 0.4 * np.array([np.cos(angles[0]) + np.cos(angles[1]), np.sin(angles[0]) + np.sin(angles[1])])
    tip = joint3 + 0.4 * np.array([np.cos(angles[2]), np.sin(angles[2])])
    np.testing.assert_allclose(plant.site_xy("link3"), joint3, atol=1e-14)
    np.testing.assert_allclose(plant.site_xy("tip"), tip, atol=1e-14)
    jac = np.zeros((2, 3))
    for i in range(3):
        jac[0, i] = -0.4 * np.sum(np.sin(angles[i:]))
        jac[1, i] = 0.4 * np.sum(np.cos(angles[i:]))
    np.testing.assert_allclose(plant.planar_jacobian("tip"), jac, atol=1e-14)
    np.testing.assert_allclose(plant.planar_jacobian("tip", with_angle=True)[2], [1, 1, 1], atol=1e-14)
    six = PlanarArmPlant("planar6")
    assert six.n == 6 and all(mujoco.mj_name2id(six.model, mujoco.mjtObj.mjOBJ_SITE, f"link{i}") >= 0 for i in range(1, 7))
    elbow = ArmPlant()
    assert elbow.jacobian("iiwa_link_4").shape == (6, 7)


# ---------------------------------------------------------------------------------- keyframe


def test_keyframe_is_unstrained_elbow_up_and_inside_limits(dual, geometry):
    plant = DualArmPlant()
    plant.reset()
    viol = plant.weld_violation()
    assert viol[:, 0].max() < 1e-6 and viol[:, 1].max() < 1e-6, viol
    assert viol.max() < 1e-10  # the IK converges far below the bound
    np.testing.assert_allclose(plant.q_home, [a["q0"] for a in geometry["arms"]], atol=1e-12)
    lim = dual.model.jnt_range[dual.model.dof_jntid[dual.vadr[0]]][:, 1]
    for k in range(2):
        q = plant.q_home[k]
        assert np.all(np.abs(q) < lim - 0.3), q  # > 17 deg from every limit
        # elbow up: joint 4 above the shoulder-wrist line
        shoulder = plant.site_pose(f"arm{k + 1}_iiwa_link_2")[0]
        elbow = plant.site_pose(f"arm{k + 1}_iiwa_link_4")[0]
        wrist = plant.site_pose(f"arm{k + 1}_iiwa_link_6")[0]
        s = (elbow[0] - shoulder[0]) / (wrist[0] - shoulder[0])
        assert elbow[2] > shoulder[2] + s * (wrist[2] - shoulder[2]) + 0.1
        # far from singular: smallest singular value of the flange Jacobian
        assert np.linalg.svd(plant.jacobian(k), compute_uv=False)[-1] > 0.15
    # the box centre is where the figures say, both sticks point from the flange into the box
    np.testing.assert_allclose(plant.object_pose()[0], geometry["object"]["xyz"], atol=1e-15)
    np.testing.assert_allclose(plant.sticks(), [g["stick_object_frame"] for g in geometry["grasps"]], atol=1e-15)
    for k in range(2):
        pos, rot = plant.flange_pose(k)
        np.testing.assert_allclose(pos + rot @ np.array(geometry["grasps"][k]["stick_flange_frame"]),
                                   plant.object_pose()[0], atol=1e-9)


def test_scene_variants_rebuild_an_unstrained_keyframe():
    plant = DualArmPlant(plate=False, grasp_offsets=((0.0, 0.005, 0.0), (0.0, 0.0, 0.0)), joint_damping=0.5,
                         object_mass_scale=1.1)
    assert not plant.has_plate and plant.plate_force() == 0.0
    assert plant.weld_violation().max() < 1e-10
    np.testing.assert_allclose(plant.sticks()[0], [0.15, -0.005, 0.0], atol=1e-15)
    assert plant.object_mass() == pytest.approx(3.3)
    np.testing.assert_allclose(plant.model.dof_damping[plant.vadr.ravel()], 0.5)


# ------------------------------------------------------------------------------------ sensors


def test_sensor_reads_the_weight_share_in_static_hold(dual):
    """Gravity compensation + J^T (weight share): each sensor reads the share, in its own frame; the
    wrenches moved to the box centre balance gravity."""
    plant = DualArmPlant()
    controller = HoldController(plant)
    run_loop(plant, controller, 0.3)
    m, g = plant.object_mass(), plant.model.opt.gravity
    centre = plant.object_pose()[0]
    weight = m * 9.81
    for k in range(2):
        _, rot = plant.flange_pose(k)
        share_sensor = np.concatenate([rot.T @ [0, 0, weight / 2], np.zeros(3)])
        h = plant.wrenches()[k]
        assert np.linalg.norm(h[:3] - share_sensor[:3]) < 0.01 * weight / 2, h
        assert np.linalg.norm(h[3:]) < 0.01 * weight / 2 * 0.15, h
    # the flange frame's -x is up: half the weight shows on the sensor's x axis, negative
    assert plant.wrenches()[0][0] == pytest.approx(-weight / 2, rel=1e-3)
    total = sum(plant.wrench_world(k, point=centre) for k in range(2))
    assert np.linalg.norm(total[:3] + m * g) < 0.01 * weight
    assert np.linalg.norm(total[3:]) < 0.01 * weight * 0.15
    # the box stayed where it was
    assert np.linalg.norm(plant.object_pose()[0] - np.asarray(mjcf.DualArmOptions().object_center)) < 1e-4


def test_sensor_wrenches_balance_the_box_newton_euler_in_motion():
    """Sum of the flange wrenches at the box centre = [m (a - g); I alpha + w x I w] while it moves.

    The force part holds to round-off; the moment part to |f_k| x (weld position violation), since a
    soft weld applies its force at the flange site on one side and at the grasp site on the other."""
    plant = DualArmPlant(plate=False)
    controller = HoldController(plant)
    rng = np.random.default_rng(5)
    push = rng.uniform(-1, 1, size=(2, 7)) * np.array([20, 20, 10, 10, 0, 0, 0])
    checked = 0
    for step in range(200):
        tau = controller(plant.time, plant.measure()) + push * np.sin(20 * plant.time + np.arange(7))
        plant.step(tau)
        if step % 10 != 9:
            continue
        m, g = plant.object_mass(), plant.model.opt.gravity
        rot = plant.object_rotation()
        inertia = rot @ plant.object_inertia() @ rot.T
        twist, acc = plant.object_twist(), plant.object_acceleration()
        w = twist[3:]
        expected = np.concatenate([m * (acc[:3] - g), inertia @ acc[3:] + np.cross(w, inertia @ w)])
        centre = plant.object_pose()[0]
        total = sum(plant.wrench_world(k, point=centre) for k in range(2))
        assert np.linalg.norm(acc[:3]) > 1.0 and np.linalg.norm(acc[3:]) > 1.0  # the box really moves
        assert np.linalg.norm(total[:3] - expected[:3]) < 1e-9 * np.linalg.norm(expected[:3])
        viol = plant.weld_violation()[:, 0]
        bound = sum(np.linalg.norm(plant.wrenches()[k][:3]) * viol[k] for k in range(2))
        assert np.linalg.norm(total[3:] - expected[3:]) <= bound + 1e-9
        # a flipped sign convention would miss by twice the weight
        assert np.linalg.norm(-total[:3] - expected[:3]) > m * 9.81
        checked += 1
    assert checked == 20


def test_step_has_no_delay():
    """After step(), sensors, sites and constraint forces are those of the integrated state."""
    plant = DualArmPlant()
    tau = HoldController(plant)(0.0, plant.measure()) + 5.0
    v_before = plant.data.qvel.copy()
    plant.step(tau)
    # semi-implicit Euler without damping: v1 = v0 + dt a0, with a0 the acceleration the step used
    np.testing.assert_allclose(plant.data.qvel, v_before + plant.dt * plant.qacc_step, atol=1e-12)
    fresh = mujoco.MjData(plant.model)
    fresh.qpos[:], fresh.qvel[:], fresh.ctrl[:] = plant.data.qpos, plant.data.qvel, plant.data.ctrl
    mujoco.mj_forward(plant.model, fresh)
    np.testing.assert_allclose(plant.data.sensordata, fresh.sensordata, rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(plant.data.site_xpos, fresh.site_xpos, atol=1e-15)
    with pytest.raises(ValueError, match=r"torques\[3\] = nan"):
        plant.step(np.where(np.arange(14) == 3, np.nan, 0.0))
    with pytest.raises(ValueError, match="13 values"):
        plant.step(np.zeros(13))


@pytest.mark.parametrize("axis,magnitude,bound", [(0, 50.0, 1e8), (1, 50.0, 1e8), (3, 5.0, 1e5), (5, 5.0, 1e5)])
def test_welds_are_stiff(axis, magnitude, bound):
    """A self-equilibrated internal wrench (+h at the box centre from arm 1, -h from arm 2) strains each
    weld by |h| / K: translational K > 1e8 N/m, rotational K > 1e5 N m/rad; the box stays put and
    the sensors read the internal wrench."""
    plant = DualArmPlant(plate=False)
    hold = HoldController(plant, kd=[5.0, 5.0, 3.0, 3.0, 1.0, 0.5, 0.2])
    h = np.zeros(6)
    h[axis] = magnitude

    def squeeze(t, meas):
        tau = hold(t, meas)
        centre = plant.object_pose()[0]
        for k, sign in enumerate((1.0, -1.0)):
            tau[k] += plant.jacobian(k).T @ shift_wrench(sign * h, centre, plant.flange_pose(k)[0])
        return tau

    run_loop(plant, squeeze, 0.3)
    viol = plant.weld_violation()
    strain = viol[:, 0] if axis < 3 else viol[:, 1]
    assert np.all(strain > 0) and np.all(magnitude / strain > bound), strain
    assert np.linalg.norm(plant.object_pose()[0] - np.asarray(mjcf.DualArmOptions().object_center)) < 1e-5
    centre = plant.object_pose()[0]
    shares = hold.shares()
    for k, sign in enumerate((1.0, -1.0)):
        expected = shift_wrench(shares[k], plant.flange_pose(k)[0], centre) + sign * h
        np.testing.assert_allclose(plant.wrench_world(k, point=centre), expected, atol=0.01 * magnitude)


# ------------------------------------------------------------------------------------- plate


def test_plate_displacement_is_force_over_stiffness(geometry):
    """Push the box into the plate with 20 N (xfrc_applied): the slide settles at F / K."""
    plant = DualArmPlant()
    stiffness = geometry["plate"]["stiffness"]
    model_plate = plant.geometry()["plate"]
    assert (model_plate["stiffness"], model_plate["damping"], model_plate["mass"]) == (5000.0, 50.0, 0.5)
    assert stiffness == model_plate["stiffness"] and geometry["plate"]["damping"] == model_plate["damping"]
    force = 20.0
    plant.apply_object_wrench([0.0, force, 0.0, 0.0, 0.0, 0.0])
    run_loop(plant, HoldController(plant, kd=[5.0, 5.0, 3.0, 3.0, 1.0, 0.5, 0.2]), 2.5)
    x, xdot = plant.plate_state()
    assert x == pytest.approx(force / stiffness, rel=0.01)
    assert abs(xdot) < 1e-3
    assert plant.plate_force() == pytest.approx(-force, rel=0.01)
    # MuJoCo's own contact solution says the same force on the box
    np.testing.assert_allclose(plant.contact_force_solver(), plant.contact_force(), atol=0.01 * force)
    np.testing.assert_allclose(plant.contact_force(), [0.0, -force, 0.0], atol=0.01 * force)
    # the plate started where the figures say: surface = box face + gap
    face = plant.object_pose()[0][1] + geometry["object"]["size"][1] / 2
    assert face == pytest.approx(geometry["plate"]["surface_point"][1] + x, abs=1e-4)


# ------------------------------------------------------------------------------- closed loop


def test_closed_loop_joint_pd_holds_the_box():
    """Joint PD + gravity compensation from the keyframe, a 10 N push on the box for 0.2 s: the box
    comes back and the welds stay tight."""
    plant = DualArmPlant(plate=False)
    # gains scaled down towards the light wrist links: Kd dt / I must stay well below 2 at a 1 ms step
    controller = HoldController(plant, kp=[600, 600, 300, 300, 100, 50, 20], kd=[60, 60, 30, 30, 5, 2, 0.5])
    start = plant.object_pose()[0]

    def disturbance(k, t, p):
        p.apply_object_wrench([10.0, 0.0, -5.0, 0.0, 0.0, 0.0] if t < 0.2 else np.zeros(6))

    rec = run_loop(plant, controller, 1.0, recorder=Recorder(), on_step=disturbance)
    drift = np.linalg.norm(rec["object_pos"] - start, axis=1)
    assert drift.max() > 1e-4  # the push moved it
    assert drift.max() < 5e-3 and drift[-1] < 2e-5
    assert rec["weld_violation"][..., 0].max() < 2e-6 and rec["weld_violation"][..., 1].max() < 1e-4
    assert np.abs(plant.q() - plant.q_home).max() < 1e-4
    assert rec["t"].shape == (1000,) and rec["tau"].shape == (1000, 2, 7) and rec["wrench"].shape == (1000, 2, 6)


def test_run_loop_timing_and_substeps():
    plant = DualArmPlant(plate=False)
    calls = []
    controller = HoldController(plant)

    def step(t, meas):
        calls.append(t)
        return controller(t, meas)

    rec = run_loop(plant, step, 0.02, dt=0.002)
    assert len(calls) == 10 and calls == [k * 0.002 for k in range(10)]
    assert plant.time == pytest.approx(0.02, abs=1e-12)
    np.testing.assert_array_equal(rec["t"], calls)
    with pytest.raises(ValueError, match="multiple of the plant step"):
        run_loop(plant, step, 0.01, dt=0.0015)


def test_runtime_damping_mass_and_external_wrench():
    plant = DualArmPlant(plate=False)
    plant.set_joint_damping(0.7)
    qvel = np.zeros(plant.model.nv)
    qvel[plant.vadr.ravel()] = np.linspace(-1, 1, 14)
    plant.set_state(qvel=qvel)
    np.testing.assert_allclose(plant.data.qfrc_passive[plant.vadr.ravel()], -0.7 * np.linspace(-1, 1, 14), atol=1e-12)
    plant.set_object_mass_scale(0.9)
    assert plant.object_mass() == pytest.approx(2.7)
    np.testing.assert_allclose(plant.object_inertia(), 0.9 * np.diag(mjcf.box_inertia(3.0, (0.3, 0.15, 0.15))),
                               atol=1e-15)
    point = plant.object_pose()[0] + [0.1, 0.0, 0.0]
    plant.apply_object_wrench([0.0, 0.0, 2.0, 0.0, 0.0, 0.0], point=point)
    np.testing.assert_allclose(plant.data.xfrc_applied[plant.object_id], [0, 0, 2, 0, -0.2, 0], atol=1e-15)
    plant.clear_wrenches()
    assert not plant.data.xfrc_applied.any()
    # load sharing: the pseudo-inverse split reproduces the wrench it shares
    p = [np.array([-0.15, 0, 0.5]), np.array([0.15, 0.02, 0.5])]
    w = np.array([1.0, -2.0, 29.0, 0.3, 0.1, -0.2])
    shares = load_share_wrenches(p, [0, 0, 0.5], w)
    np.testing.assert_allclose(sum(shift_wrench(h, pk, [0, 0, 0.5]) for h, pk in zip(shares, p)), w, atol=1e-12)


def test_torques_saturate_at_the_urdf_effort_limits():
    plant = DualArmPlant(plate=False)
    command = np.full((2, 7), 1000.0)
    command[1] *= -1
    plant.step(command)
    applied = plant.applied_torques()[plant.uadr]
    np.testing.assert_array_equal(applied, [plant.effort_limits[0], -plant.effort_limits[1]])
    assert plant.truth()["tau_applied"].shape == (2, 7)


def test_wrench_sensor_faults_freeze_or_zero_one_arm():
    from tandem_sim.faults import wrench_sensor_fault

    seen = []

    def controller(t, meas):
        seen.append(np.array(meas["wrench"]))
        return np.zeros((2, 7))

    def meas(value):
        return {"q": np.zeros((2, 7)), "dq": np.zeros((2, 7)), "wrench": np.full((2, 6), value)}

    frozen = wrench_sensor_fault(controller, 1, "freeze", t_start=0.002, t_end=0.004)
    for k in range(6):
        frozen(k * 0.001, meas(float(k)))
    np.testing.assert_array_equal([w[1, 0] for w in seen], [0, 1, 1, 1, 4, 5])
    np.testing.assert_array_equal([w[0, 0] for w in seen], [0, 1, 2, 3, 4, 5])
    seen.clear()
    zeroed = wrench_sensor_fault(controller, 0, "zero", t_start=0.001)
    for k in range(3):
        zeroed(k * 0.001, meas(7.0))
    np.testing.assert_array_equal([w[0, 0] for w in seen], [7, 0, 0])
    with pytest.raises(ValueError, match="fault kind"):
        wrench_sensor_fault(controller, 0, "drift", 0.0)


# ------------------------------------------------------------------------------ plots, pictures


def test_renderer_produces_a_png():
    from PIL import Image

    from tandem_sim.render import SceneRenderer, save_png

    plant = DualArmPlant()
    with SceneRenderer(plant.model, 320, 240) as renderer:
        frame = renderer.render(plant.data, "overview")
        backend = renderer.backend
    print(f"render backend: {backend}")
    assert frame.shape == (240, 320, 3) and frame.std() > 10
    path = save_png(frame, ARTIFACTS / f"dual_overview_{backend}.png")
    img = np.asarray(Image.open(path))
    assert img.shape == (240, 320, 3) and len(np.unique(img.reshape(-1, 3), axis=0)) > 50


def test_matplotlib_fallback_and_gif():
    from PIL import Image

    from tandem_sim.render import draw_matplotlib, render_trajectory, save_gif, save_png

    plant = DualArmPlant()
    img = draw_matplotlib(plant.model, plant.data, 320, 240)
    assert img.shape == (240, 320, 3) and img.std() > 5
    save_png(img, ARTIFACTS / "dual_fallback.png")
    qpos = np.repeat(plant.data.qpos[None], 3, axis=0)
    qpos[:, plant.qadr[0, 0]] += [0.0, 0.1, 0.2]
    frames, backend = render_trajectory(plant.model, qpos, ARTIFACTS / "frames", width=160, height=120)
    assert len(frames) == 3 and not np.array_equal(frames[0], frames[2])
    gif = save_gif(frames, ARTIFACTS / "dual.gif", fps=10)
    with Image.open(gif) as anim:
        assert anim.n_frames == 3


def test_plot_helpers_write_pngs():
    from tandem_sim.plots import plot_series, plot_torques, plot_tracking

    t = np.linspace(0, 1, 50)
    a = np.stack([np.sin(t), np.cos(t)], axis=1)
    for path in [plot_tracking(ARTIFACTS / "tracking.png", t, a, a + 0.01, labels=["x", "y"], units="m"),
                 plot_series(ARTIFACTS / "series.png", t, {"f": t, "g": t ** 2}),
                 plot_torques(ARTIFACTS / "torques.png", t, a * 100, [320, 176])]:
        assert path.stat().st_size > 5000
