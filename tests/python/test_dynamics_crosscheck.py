"""Cross-checks of tandem's rigid-body dynamics against MuJoCo and Pinocchio.

Python never re-implements the dynamics: tandem's numbers come from the real crate through
``target/release/dynamics-probe`` (JSON in, JSON out). For every robot and at ``N_STATES`` seeded
random states (q within the joint limits, q̇ and q̈ uniform), the test compares

    M(q), C(q, q̇) q̇ + g(q), g(q), RNEA(q, q̇, q̈), the end-effector frame's pose, its 6 x n
    Jacobian (world axes, linear rows first) and J̇q̇ (classical acceleration at q̈ = 0),
    and forward dynamics M⁻¹(τ − C q̇ − g)

with MuJoCo (``mj_fullM``, ``qfrc_bias``, ``qfrc_bias`` at q̇ = 0, ``mj_rne``, ``site_xpos``/
``site_xmat``, ``mj_jacSite``, ``mj_jacDot``, ``qacc`` from ``mj_forward`` with ``qfrc_applied``)
and with Pinocchio (``crba``, ``nonLinearEffects``, ``computeGeneralizedGravity``, ``rnea``,
``oMf``, ``getFrameJacobian(LOCAL_WORLD_ALIGNED)``, ``getFrameClassicalAcceleration
(LOCAL_WORLD_ALIGNED)``, ``aba``) to ``REL_TOL`` = 1e-9 relative: the infinity norm of the
difference over max(infinity norm of the reference, 1e-3), so that a reference that is zero, e.g.
the gravity torques of the horizontal planar arm, is met to 1e-12 absolute.

How MuJoCo is made to model the same rigid bodies (checked by assertions below, not assumed):

* it loads the URDF directly through ``mujoco.MjSpec``; ``fusestatic`` is switched off so that
  links attached by fixed joints stay separate bodies welded to their parent (MuJoCo's default
  fuses them; either way their mass moves with the parent, as in tandem, which merges them). The
  end-effector link therefore is its own MuJoCo body, and a site added at its origin (identity
  placement, via ``MjSpec``) gives the frame that ``mj_jacSite`` differentiates. The frame's
  placement is thus MuJoCo's own reading of the URDF, not tandem's;
* the fixed base link's inertia (e.g. ``iiwa_link_0``, 5 kg) is welded to the world in all three
  engines and enters no joint-space quantity;
* joint armature, damping and friction loss are zeroed (MuJoCo adds armature to M and damping
  and friction to the forces; a rigid-body model has none), and constraints (joint limits) are
  disabled so that ``qacc`` is the unconstrained forward dynamics;
* ``balanceinertia`` stays off (the URDF inertias are used as written) and visuals are discarded.

Pinocchio builds its fixed-base model from the same URDF (``buildModelFromUrdf``).

The UR5e is checked a third time, against the figures it was written from: MuJoCo on Menagerie's
MJCF (``tests/python/reference/ur5e_mjcf_reference.xml``, a copy of the development tree's
``../shared/robots/``), with a site at the flange where ``models/ur5e.urdf`` puts ``tool0``.
The reference has no armature, damping or friction (Menagerie's belong to its position servos);
they are zeroed anyway, so that M is the rigid-body M. The probe's ``describe`` answer (joint
limits, link masses, total mass, chain to the flange) is checked against the same MJCF.

tandem's M, C q̇ + g, g, J and J̇q̇ are checked twice per state: from the separate algorithms
(``crba``, ``nonlinear_effects``, ``gravity``, ``forward_kinematics`` + ``forward_velocities``) and
from the fused ``compute_all_terms`` that a control step uses; the reported error is the worse.

Run as a script (``python tests/python/test_dynamics_crosscheck.py``) it prints the worst
relative error of every quantity for every robot and engine.
"""

from __future__ import annotations

import json
import os
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

REPO = Path(__file__).resolve().parents[2]
PROBE = REPO / "target" / "release" / "dynamics-probe"
N_STATES = 120
REL_TOL = 1e-9
ZERO_SCALE = 1e-3


# ---------------------------------------------------------------------------------------------
# Helpers (kept in this file; tests/python/conftest.py belongs to the FMI tests)
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Case:
    """One robot/frame/gravity combination to cross-check."""

    name: str
    urdf: str
    frame: str
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)
    seed: int = 0


CASES = [
    Case("iiwa14", "models/iiwa14.urdf", "iiwa_link_ee", seed=14),
    Case("ur5e", "models/ur5e.urdf", "tool0", seed=55),
    # planar3 moves in the horizontal plane: with gravity along -z its gravity torques are zero, so
    # a second case puts gravity in the plane of motion to give g(q) something to compare.
    Case("planar3", "models/planar3.urdf", "tip", seed=3),
    Case("planar3-g-in-plane", "models/planar3.urdf", "tip", gravity=(0.0, -9.81, 0.0), seed=33),
    # test models of the Rust suite: a branched tree with skewed revolute, prismatic and continuous
    # joints, off-diagonal inertias with rotated origins and merged fixed links; and a cart-pole
    Case("tree-tool", "tests/dynamics/urdf/tree.urdf", "tool", gravity=(1.0, -2.0, -9.81), seed=5),
    Case("tree-sensor", "tests/dynamics/urdf/tree.urdf", "sensor", seed=6),
    Case("cartpole", "tests/dynamics/urdf/cartpole.urdf", "pole", seed=7),
]


def rel_err(ours, ref) -> float:
    """‖ours − ref‖∞ / max(‖ref‖∞, ZERO_SCALE): relative, absolute for (numerically) zero references."""
    ours, ref = np.asarray(ours, dtype=float), np.asarray(ref, dtype=float)
    assert ours.shape == ref.shape, f"shape {ours.shape} vs {ref.shape}"
    return float(np.max(np.abs(ours - ref))) / max(float(np.max(np.abs(ref))), ZERO_SCALE)


def probe_call(request: dict):
    if not PROBE.exists():
        pytest.fail(f"{PROBE} is missing: build it with `cargo build --release --bins`")
    out = subprocess.run([str(PROBE)], input=json.dumps(request), capture_output=True, text=True, check=False)
    assert out.returncode == 0, f"dynamics-probe failed: {out.stderr}"
    return json.loads(out.stdout)


def describe(urdf: Path, frame: str) -> dict:
    """The probe's description of the robot, with the chain to `frame`."""
    return probe_call({"urdf": str(urdf), "frame": frame, "describe": True})


def joint_names(urdf: Path, frame: str) -> list[str]:
    """tandem's movable joints, in its coordinate order."""
    return describe(urdf, frame)["joints"]


def random_states(urdf: Path, frame: str, seed: int, n: int) -> list[dict]:
    """Seeded states in tandem's joint order: q uniform inside the joint limits (±π where
    unlimited), q̇ uniform in ±2, q̈ in ±5. The limits are Pinocchio's reading of the URDF."""
    model = pin.buildModelFromUrdf(str(urdf))
    names = joint_names(urdf, frame)
    lo, hi = [], []
    for name in names:
        joint = model.joints[model.getJointId(name)]
        l, u = (model.lowerPositionLimit[joint.idx_q], model.upperPositionLimit[joint.idx_q]) if joint.nq == 1 else (-np.inf, np.inf)
        finite = np.isfinite(l) and np.isfinite(u) and u - l < 1e10
        lo.append(l if finite else -np.pi)
        hi.append(u if finite else np.pi)
    rng = np.random.default_rng(seed)
    return [
        {"q": rng.uniform(lo, hi).tolist(), "v": rng.uniform(-2, 2, len(names)).tolist(),
         "a": rng.uniform(-5, 5, len(names)).tolist()}
        for _ in range(n)
    ]


def run_probe(urdf: Path, frame: str, gravity, states: list[dict]) -> list[dict]:
    """tandem's results for `states`, from the release probe binary (built by scripts/test)."""
    results = probe_call({"urdf": str(urdf), "frame": frame, "gravity": list(gravity), "states": states})
    assert len(results) == len(states)
    return results


@dataclass(frozen=True)
class Order:
    """Maps tandem's joint order to an engine's: engine index of tandem's joint i is perm[i]."""

    perm: np.ndarray

    def to_engine(self, x) -> np.ndarray:
        out = np.zeros(len(self.perm))
        out[self.perm] = x
        return out

    def to_ours(self, ref: dict) -> dict:
        p = self.perm
        out = dict(ref)
        out["M"] = ref["M"][np.ix_(p, p)]
        out["J"] = ref["J"][:, p]
        for k in ("nle", "gravity", "tau", "qdd"):
            out[k] = ref[k][p]
        return out


def mujoco_model(urdf: Path, frame: str, gravity) -> tuple[mujoco.MjModel, int]:
    """MuJoCo model of the URDF with the frame's link kept as a body carrying a site at its origin."""
    spec = mujoco.MjSpec.from_file(str(urdf))
    spec.compiler.fusestatic = False
    spec.compiler.balanceinertia = False
    spec.compiler.discardvisual = True
    return rigid_model_with_site(spec, frame, [0, 0, 0], [1, 0, 0, 0], gravity)


def rigid_model_with_site(spec: mujoco.MjSpec, body_name: str, pos, quat, gravity) -> tuple[mujoco.MjModel, int]:
    """Compiles `spec` with a site at (pos, quat) in body `body_name`, armature, damping, friction
    loss and constraints off, and `gravity`; returns the model and the site's id."""
    body = spec.body(body_name)
    assert body is not None, f"MuJoCo has no body '{body_name}'"
    body.add_site(name="tandem_frame", pos=pos, quat=quat)
    model = spec.compile()
    model.dof_armature[:] = 0.0
    model.dof_damping[:] = 0.0
    model.dof_frictionloss[:] = 0.0
    model.opt.gravity[:] = gravity
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    assert model.nv == model.nq, "fixed-base arm expected (nq = nv)"
    assert np.all(np.isin(model.jnt_type, [mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE]))
    return model, mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "tandem_frame")


def mujoco_order(model: mujoco.MjModel, names: list[str]) -> Order:
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in names]
    assert min(ids) >= 0, f"MuJoCo lacks one of the joints {names}"
    assert all(model.jnt_qposadr[i] == model.jnt_dofadr[i] for i in ids)
    return Order(np.array([model.jnt_dofadr[i] for i in ids]))


def mujoco_eval(model: mujoco.MjModel, site: int, order: Order, state: dict, tau) -> dict:
    """MuJoCo's values of every compared quantity at one state, in tandem's joint order."""
    nv = model.nv
    q, v, a = (order.to_engine(state[k]) for k in ("q", "v", "a"))
    tau = order.to_engine(tau)
    d = mujoco.MjData(model)
    d.qpos[:], d.qvel[:] = q, v
    mujoco.mj_forward(model, d)
    M = np.zeros((nv, nv))
    mujoco.mj_fullM(model, d, M)
    nle = d.qfrc_bias.copy()
    jacp, jacr = np.zeros((3, nv)), np.zeros((3, nv))
    mujoco.mj_jacSite(model, d, jacp, jacr, site)
    J = np.vstack([jacp, jacr])
    djp, djr = np.zeros((3, nv)), np.zeros((3, nv))
    mujoco.mj_jacDot(model, d, djp, djr, d.site_xpos[site], model.site_bodyid[site])
    dJdq = np.concatenate([djp @ v, djr @ v])
    pos, rot = d.site_xpos[site].copy(), d.site_xmat[site].reshape(3, 3).copy()
    d.qacc[:] = a
    tau_rne = np.zeros(nv)
    mujoco.mj_rne(model, d, 1, tau_rne)
    # forward dynamics: the torques tandem's RNEA produced, applied as generalised forces
    d.qfrc_applied[:] = tau
    mujoco.mj_forward(model, d)
    qdd = d.qacc.copy()
    d0 = mujoco.MjData(model)
    d0.qpos[:] = q
    mujoco.mj_forward(model, d0)
    return order.to_ours({"M": M, "nle": nle, "gravity": d0.qfrc_bias.copy(), "tau": tau_rne, "J": J,
                          "dJdq": dJdq, "position": pos, "rotation": rot, "qdd": qdd})


def pinocchio_model(urdf: Path, frame: str, gravity) -> tuple[pin.Model, int]:
    model = pin.buildModelFromUrdf(str(urdf))
    model.gravity.linear = np.array(gravity, dtype=float)
    assert model.existFrame(frame), f"Pinocchio has no frame '{frame}'"
    return model, model.getFrameId(frame)


def pinocchio_order(model: pin.Model, names: list[str]) -> Order:
    assert all(model.existJointName(n) for n in names), f"Pinocchio lacks one of the joints {names}"
    return Order(np.array([model.joints[model.getJointId(n)].idx_v for n in names]))


def pinocchio_configuration(model: pin.Model, names: list[str], q) -> np.ndarray:
    """Pinocchio's q: unbounded (continuous) joints are stored as (cos θ, sin θ)."""
    out = np.zeros(model.nq)
    for name, angle in zip(names, q):
        joint = model.joints[model.getJointId(name)]
        if joint.nq == 2:
            out[joint.idx_q:joint.idx_q + 2] = np.cos(angle), np.sin(angle)
        else:
            out[joint.idx_q] = angle
    return out


def pinocchio_eval(model: pin.Model, fid: int, order: Order, names: list[str], state: dict, tau) -> dict:
    """Pinocchio's values of every compared quantity at one state, in tandem's joint order."""
    data = model.createData()
    q = pinocchio_configuration(model, names, state["q"])
    v, a, tau = (order.to_engine(x) for x in (state["v"], state["a"], tau))
    M = pin.crba(model, data, q).copy()
    M = np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle
    nle = pin.nonLinearEffects(model, data, q, v).copy()
    g = pin.computeGeneralizedGravity(model, data, q).copy()
    tau_rne = pin.rnea(model, data, q, v, a).copy()
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    J = pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED).copy()
    pose = data.oMf[fid]
    pin.forwardKinematics(model, data, q, v, np.zeros(model.nv))
    dJdq = pin.getFrameClassicalAcceleration(model, data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED).vector.copy()
    qdd = pin.aba(model, data, q, v, np.asarray(tau)).copy()
    return order.to_ours({"M": M, "nle": nle, "gravity": g, "tau": tau_rne, "J": J, "dJdq": dJdq,
                          "position": pose.translation.copy(), "rotation": pose.rotation.copy(), "qdd": qdd})


QUANTITIES = ["M", "nle", "gravity", "tau", "J", "dJdq", "position", "rotation", "qdd"]


@dataclass
class Worst:
    """Worst relative error per quantity over all states, and where it happened."""

    err: dict = field(default_factory=lambda: {k: 0.0 for k in QUANTITIES})
    at: dict = field(default_factory=lambda: {k: -1 for k in QUANTITIES})
    absolute: dict = field(default_factory=lambda: {k: 0.0 for k in QUANTITIES})

    def update(self, ours: dict, ref: dict, index: int):
        for k in QUANTITIES:
            # the separate algorithms and, where it provides the quantity, the fused compute_all_terms
            candidates = [ours[k]] + ([ours["all_terms"][k]] if k in ours.get("all_terms", {}) else [])
            for value in candidates:
                self.absolute[k] = max(self.absolute[k], float(np.max(np.abs(np.subtract(value, ref[k])))))
                e = rel_err(value, ref[k])
                if not e <= self.err[k]:  # also catches NaN
                    self.err[k], self.at[k] = e, index


def crosscheck(case: Case) -> dict[str, Worst]:
    """Worst errors of tandem against MuJoCo and Pinocchio for one case."""
    urdf = REPO / case.urdf
    states = random_states(urdf, case.frame, case.seed, N_STATES)
    ours = run_probe(urdf, case.frame, case.gravity, states)
    mj_model, site = mujoco_model(urdf, case.frame, case.gravity)
    pin_model, fid = pinocchio_model(urdf, case.frame, case.gravity)
    names = joint_names(urdf, case.frame)
    assert mj_model.nv == pin_model.nv == len(ours[0]["tau"]) == len(names)
    mj_order, pin_order = mujoco_order(mj_model, names), pinocchio_order(pin_model, names)
    worst = {"mujoco": Worst(), "pinocchio": Worst(), "qdd=a": Worst()}
    for i, (s, o) in enumerate(zip(states, ours)):
        worst["mujoco"].update(o, mujoco_eval(mj_model, site, mj_order, s, o["tau"]), i)
        worst["pinocchio"].update(o, pinocchio_eval(pin_model, fid, pin_order, names, s, o["tau"]), i)
        e = rel_err(o["qdd"], s["a"])
        if not e <= worst["qdd=a"].err["qdd"]:
            worst["qdd=a"].err["qdd"], worst["qdd=a"].at["qdd"] = e, i
    return worst


# The UR5e against the MJCF its figures come from
# ---------------------------------------------------------------------------------------------

UR5E = Case("ur5e-vs-mjcf", "models/ur5e.urdf", "tool0", seed=56)
UR5E_MJCF = REPO / "tests" / "python" / "reference" / "ur5e_mjcf_reference.xml"
# the flange as the reference describes it: 0.0996 m along wrist_3_link's +y, z along that +y,
# i.e. turned -pi/2 about x (MuJoCo quat w, x, y, z)
UR5E_FLANGE = ([0.0, 0.0996, 0.0], [np.sqrt(0.5), -np.sqrt(0.5), 0.0, 0.0])
UR5E_EFFORT = {"shoulder_pan_joint": 150, "shoulder_lift_joint": 150, "elbow_joint": 150,
               "wrist_1_joint": 28, "wrist_2_joint": 28, "wrist_3_joint": 28}


def ur5e_mjcf_model(gravity) -> tuple[mujoco.MjModel, int]:
    spec = mujoco.MjSpec.from_file(str(UR5E_MJCF))
    return rigid_model_with_site(spec, "wrist_3_link", *UR5E_FLANGE, gravity)


def crosscheck_ur5e_mjcf() -> Worst:
    urdf = REPO / UR5E.urdf
    states = random_states(urdf, UR5E.frame, UR5E.seed, N_STATES)
    ours = run_probe(urdf, UR5E.frame, UR5E.gravity, states)
    model, site = ur5e_mjcf_model(UR5E.gravity)
    order = mujoco_order(model, joint_names(urdf, UR5E.frame))
    worst = Worst()
    for i, (s, o) in enumerate(zip(states, ours)):
        worst.update(o, mujoco_eval(model, site, order, s, o["tau"]), i)
    return worst


# ---------------------------------------------------------------------------------------------
# Tests
# ---------------------------------------------------------------------------------------------

_cache: dict[str, dict[str, Worst]] = {}


def _worst(case: Case) -> dict[str, Worst]:
    if case.name not in _cache:
        _cache[case.name] = {"mujoco-mjcf": crosscheck_ur5e_mjcf()} if case is UR5E else crosscheck(case)
    return _cache[case.name]


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
@pytest.mark.parametrize("engine", ["mujoco", "pinocchio"])
def test_dynamics_agree_with_engine(case: Case, engine: str):
    worst = _worst(case)[engine]
    bad = {k: (worst.err[k], worst.at[k]) for k in QUANTITIES if not worst.err[k] <= REL_TOL}
    assert not bad, f"{case.name} vs {engine}: (worst relative error, state index) above {REL_TOL}: {bad}"


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_forward_dynamics_inverts_rnea(case: Case):
    worst = _worst(case)["qdd=a"]
    assert worst.err["qdd"] <= REL_TOL, f"FD(RNEA(q, v, a)) differs from a by {worst.err['qdd']:.3e}"


def test_random_states_cover_the_workspace():
    """The comparison is meaningful only if the states are not degenerate (e.g. all zeros)."""
    for case in CASES:
        states = random_states(REPO / case.urdf, case.frame, case.seed, N_STATES)
        q = np.array([s["q"] for s in states])
        v = np.array([s["v"] for s in states])
        assert q.std(axis=0).min() > 0.05 and v.std(axis=0).min() > 0.5, case.name


def test_mujoco_model_is_rigid_and_matches_the_urdf_masses():
    """MuJoCo's import kept every mass of the URDF and added no armature, damping or friction."""
    import xml.etree.ElementTree as ET

    for case in CASES:
        urdf = REPO / case.urdf
        model, _ = mujoco_model(urdf, case.frame, case.gravity)
        masses = sum(float(m.get("value")) for m in ET.parse(urdf).getroot().iter("mass"))
        assert abs(model.body_mass.sum() - masses) < 1e-12
        assert not model.dof_armature.any() and not model.dof_damping.any() and not model.dof_frictionloss.any()


def test_comparison_detects_a_model_difference():
    """Negative control: 0.01 kg.m2 of MuJoCo armature, or a gravity tandem was not told about, is caught."""
    case = CASES[0]
    urdf = REPO / case.urdf
    states = random_states(urdf, case.frame, case.seed + 1, 3)
    ours = run_probe(urdf, case.frame, (0.0, 0.0, -9.80), states)
    model, site = mujoco_model(urdf, case.frame, case.gravity)
    order = mujoco_order(model, joint_names(urdf, case.frame))
    ref = mujoco_eval(model, site, order, states[0], ours[0]["tau"])
    assert rel_err(ours[0]["gravity"], ref["gravity"]) > 1e-4
    model.dof_armature[:] = 0.01
    ref = mujoco_eval(model, site, order, states[0], ours[0]["tau"])
    assert rel_err(ours[0]["M"], ref["M"]) > 1e-3


def test_ur5e_agrees_with_mujoco_on_the_menagerie_mjcf():
    worst = _worst(UR5E)["mujoco-mjcf"]
    bad = {k: (worst.err[k], worst.at[k]) for k in QUANTITIES if not worst.err[k] <= REL_TOL}
    assert not bad, f"ur5e vs MuJoCo on {UR5E_MJCF.name}: (worst relative error, state index) above {REL_TOL}: {bad}"


def test_ur5e_mjcf_reference_is_rigid_and_is_the_shared_copy():
    """The reference adds nothing to the rigid bodies (so zeroing is no loss), and is the development
    tree's file where that tree is present."""
    model = mujoco.MjModel.from_xml_path(str(UR5E_MJCF))
    assert not model.dof_armature.any() and not model.dof_damping.any() and not model.dof_frictionloss.any()
    assert model.nu == 0 and model.nv == 6
    common = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--path-format=absolute", "--git-common-dir"],
                            capture_output=True, text=True, check=False).stdout.strip()
    candidates = [REPO.parent / "shared" / "robots", Path(common).parent.parent / "shared" / "robots"] if common else []
    shared = [c / UR5E_MJCF.name for c in candidates if (c / UR5E_MJCF.name).exists()]
    if not shared:
        pytest.skip("no ../shared/robots/ next to this tree (a git clone has only the copy)")
    assert shared[0].read_bytes() == UR5E_MJCF.read_bytes(), f"{UR5E_MJCF} differs from {shared[0]}"


def test_ur5e_comparison_detects_menageries_flange():
    """Negative control: Menagerie's attachment_site, 0.4 mm beyond UR's flange, is caught."""
    urdf = REPO / UR5E.urdf
    states = random_states(urdf, UR5E.frame, UR5E.seed + 1, 3)
    ours = run_probe(urdf, UR5E.frame, UR5E.gravity, states)
    spec = mujoco.MjSpec.from_file(str(UR5E_MJCF))
    model, site = rigid_model_with_site(spec, "wrist_3_link", [0.0, 0.1, 0.0], UR5E_FLANGE[1], UR5E.gravity)
    ref = mujoco_eval(model, site, mujoco_order(model, joint_names(urdf, UR5E.frame)), states[0], ours[0]["tau"])
    assert rel_err(ours[0]["position"], ref["position"]) > 1e-4 and rel_err(ours[0]["J"], ref["J"]) > 1e-4
    assert rel_err(ours[0]["M"], ref["M"]) < REL_TOL


DESCRIBE_KEYS = {"robot", "nv", "joints", "frames", "joint_details", "total_mass", "links", "frame", "chain"}


def test_describe_ur5e_matches_the_mjcf():
    """Limits, masses and the chain to the flange, as the probe reports them, against the MJCF."""
    d = describe(REPO / UR5E.urdf, "tool0")
    assert set(d) == DESCRIBE_KEYS
    model = mujoco.MjModel.from_xml_path(str(UR5E_MJCF))
    mj_joints = [model.joint(i).name for i in range(model.njnt)]
    assert d["robot"] == "ur5e" and d["nv"] == 6 and d["joints"] == mj_joints
    assert [j["name"] for j in d["joint_details"]] == mj_joints
    for j in d["joint_details"]:
        assert set(j) == {"name", "type", "lower", "upper", "effort", "velocity"}
        lower, upper = model.joint(j["name"]).range
        assert (j["type"], j["lower"], j["upper"]) == ("revolute", lower, upper), j
        assert (j["effort"], j["velocity"]) == (UR5E_EFFORT[j["name"]], 3.14), j
    # every MJCF body is a link of the same mass, moved by the MJCF body's joint; the URDF's root
    # and flange are massless
    links = {link["name"]: link for link in d["links"]}
    assert len(links) == len(d["links"]) == model.nbody - 1 + 2
    for b in range(1, model.nbody):
        body = model.body(b)
        moved_by = model.joint(model.body_jntadr[b]).name if model.body_jntnum[b] else None
        assert links[body.name]["mass"] == body.mass[0] and links[body.name]["moved_by"] == moved_by, body.name
    assert links["base_link"] == {"name": "base_link", "mass": 0.0, "moved_by": None}
    assert links["tool0"] == {"name": "tool0", "mass": 0.0, "moved_by": "wrist_3_joint"}
    assert abs(d["total_mass"] - model.body_mass.sum()) < 1e-12 and abs(d["total_mass"] - 20.9949) < 1e-12
    chain = d["chain"]
    assert chain[0]["parent"] == "base_link" and chain[-1]["child"] == "tool0" and d["frame"] == "tool0"
    assert all(a["child"] == b["parent"] for a, b in zip(chain, chain[1:]))
    assert [c["joint"] for c in chain if c["type"] != "fixed"] == mj_joints
    assert [c["type"] for c in chain].count("fixed") == 2


def test_describe_reports_absent_limits_as_null():
    """tree.urdf's j_spin is continuous with no effort or velocity limit."""
    d = describe(REPO / "tests/dynamics/urdf/tree.urdf", "tool")
    spin = next(j for j in d["joint_details"] if j["name"] == "j_spin")
    assert spin == {"name": "j_spin", "type": "continuous", "lower": None, "upper": None, "effort": None,
                    "velocity": None}
    assert {j["type"] for j in d["joint_details"]} == {"revolute", "continuous", "prismatic"}


def test_probe_refuses_an_unknown_frame_listing_the_known_ones():
    for describing in (True, False):
        request = {"urdf": str(REPO / UR5E.urdf), "frame": "tool1", "describe": describing, "states": []}
        out = subprocess.run([str(PROBE)], input=json.dumps(request), capture_output=True, text=True, check=False)
        assert out.returncode == 2 and out.stdout == ""
        lines = out.stderr.splitlines()
        assert len(lines) == 1 and "frame 'tool1' does not exist" in lines[0] and "models/ur5e.urdf" in lines[0]
        known = lines[0].split("known frames: ")[1].split(", ")
        assert known == describe(REPO / UR5E.urdf, "tool0")["frames"]


def summary() -> str:
    lines = ["| robot | engine | " + " | ".join(QUANTITIES) + " |", "|---|---|" + "---|" * len(QUANTITIES)]
    for case in CASES + [UR5E]:
        for engine, worst in _worst(case).items():
            cells = [f"{worst.err[k]:.1e}" if worst.at[k] >= 0 or engine != "qdd=a" else "" for k in QUANTITIES]
            lines.append(f"| {case.name} | {engine} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(f"tandem vs MuJoCo {mujoco.__version__} and Pinocchio {pin.__version__}: worst relative error over "
          f"{N_STATES} seeded random states per robot (tolerance {REL_TOL:g})\n")
    print(summary())
    absolute = _worst(UR5E)["mujoco-mjcf"].absolute
    print(f"\n{UR5E.name}, worst absolute error: " + ", ".join(f"{k} {v:.1e}" for k, v in absolute.items()))
