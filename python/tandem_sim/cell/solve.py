"""The home posture: every flange on its grasp with the object at its home pose.

Per arm, on MuJoCo's kinematics of that arm alone: damped least squares from several starts
(the preferred posture if given, the middle of the joint ranges, then seeded random postures),
each kept inside the joint ranges shrunk by a margin; a redundant arm then climbs the log
manipulability Σ log σ_i(J) in the null space of J (re-projected onto the grasp after every
step). A preferred posture's branch is taken when it reaches the grasp; otherwise, of the postures that
reach it, the one with the largest σ_min(J) wins, discounted within `COMFORT` of a joint limit;
its link origins must stay above the arm's base plane (a posture through the floor is refused)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..ik import site_pose_error
from .geometry import CellGeometry
from .scene import arm_only_xml
from .spec import CellError

# smallest distance to a joint limit a home posture keeps, rad (or the range's 10 %, if smaller)
LIMIT_MARGIN = 0.15
# a grasp counts as reached below this pose residual (m, rad)
REACHED = 1e-10
STARTS = 24


@dataclass
class ArmPosture:
    q: np.ndarray
    # singular values of the flange Jacobian [v; w] (world), largest first
    sigma: np.ndarray
    # distance of each joint to its nearer limit, rad (inf for continuous joints)
    margin: np.ndarray
    # log manipulability Σ log σ_i
    manipulability: float


class _ArmKinematics:
    def __init__(self, geo: CellGeometry, k: int):
        self.model = mujoco.MjModel.from_xml_string(arm_only_xml(geo, k))
        self.data = mujoco.MjData(self.model)
        self.site = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, geo.cell.arms[k].flange)
        self.n = self.model.nq
        lo, hi = self.model.jnt_range[:, 0].copy(), self.model.jnt_range[:, 1].copy()
        limited = self.model.jnt_limited.astype(bool)
        lo[~limited], hi[~limited] = -np.pi, np.pi
        self.lo, self.hi, self.limited = lo, hi, limited
        margin = np.minimum(LIMIT_MARGIN, 0.1 * (hi - lo))
        self.lo_m, self.hi_m = lo + margin, hi - margin
        self.body_ids = [b for b in range(1, self.model.nbody)]
        self.base_z = float(self.model.body_pos[1][2])

    def jac(self, q) -> np.ndarray:
        self.data.qpos[:] = q
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)
        jp, jr = np.zeros((3, self.n)), np.zeros((3, self.n))
        mujoco.mj_jacSite(self.model, self.data, jp, jr, self.site)
        return np.vstack([jp, jr])

    def error(self, q, target) -> np.ndarray:
        self.data.qpos[:] = q
        mujoco.mj_kinematics(self.model, self.data)
        return site_pose_error(self.model, self.data, self.site, *target)

    def project(self, q, target, iters: int = 300) -> tuple[np.ndarray, float]:
        """Damped least squares onto the target inside the shrunk ranges; (q, residual)."""
        for _ in range(iters):
            e = self.error(q, target)
            r = float(np.linalg.norm(e))
            if r < REACHED * 1e-2:
                break
            j = self.jac(q)
            lam2 = 1e-6 if r < 1e-3 else 1e-2
            dq = j.T @ np.linalg.solve(j @ j.T + lam2 * np.eye(6), e)
            s = np.max(np.abs(dq))
            if s > 0.3:
                dq *= 0.3 / s
            q = np.clip(q + dq, self.lo_m, self.hi_m)
        return q, float(np.linalg.norm(self.error(q, target)))

    def manipulability(self, q) -> float:
        s = np.linalg.svd(self.jac(q), compute_uv=False)
        return float(np.sum(np.log(np.maximum(s, 1e-12))))

    def climb(self, q, target, steps: int = 40) -> np.ndarray:
        """Null-space ascent of the log manipulability (redundant arms)."""
        if self.n <= 6:
            return q
        h = 1e-6
        for _ in range(steps):
            w0 = self.manipulability(q)
            grad = np.array([(self.manipulability(q + h * e) - w0) / h for e in np.eye(self.n)])
            j = self.jac(q)
            null = np.eye(self.n) - np.linalg.pinv(j) @ j
            step = null @ grad
            norm = np.linalg.norm(step)
            if norm < 1e-6:
                break
            q_next, r = self.project(np.clip(q + 0.05 * step / max(norm, 1.0), self.lo_m, self.hi_m), target)
            if r > REACHED or self.manipulability(q_next) <= w0:
                break
            q = q_next
        return q

    def above_base(self, q) -> bool:
        self.data.qpos[:] = q
        mujoco.mj_kinematics(self.model, self.data)
        return bool(np.all(self.data.xpos[self.body_ids[1:], 2] >= self.base_z - 1e-6))

    def posture(self, q) -> ArmPosture:
        s = np.linalg.svd(self.jac(q), compute_uv=False)
        margin = np.where(self.limited, np.minimum(q - self.lo, self.hi - q), np.inf)
        return ArmPosture(q, s, margin, float(np.sum(np.log(s))))


# postures closer than this to a joint limit score proportionally less, rad
COMFORT = 0.5


def score(p: ArmPosture) -> float:
    """σ_min(J), discounted near the joint limits: the ranking of reached postures."""
    return float(p.sigma[-1] * min(1.0, float(np.min(p.margin)) / COMFORT))


def solve_arm(geo: CellGeometry, k: int, starts: int = STARTS) -> ArmPosture:
    kin = _ArmKinematics(geo, k)
    target = geo.flange_target(k)
    arm = geo.cell.arms[k]
    rng = np.random.default_rng(1234 + k)
    seeds = []
    if arm.q_preferred is not None:
        if arm.q_preferred.shape != (kin.n,):
            raise CellError(f"{geo.cell.path}: {arm.name}.q_preferred has {arm.q_preferred.size} values, "
                            f"the arm has {kin.n} joints")
        seeds.append(arm.q_preferred)
    seeds.append(0.5 * (kin.lo_m + kin.hi_m))
    seeds += [rng.uniform(kin.lo_m, kin.hi_m) for _ in range(starts)]
    best, best_residual = None, np.inf
    for i, seed in enumerate(seeds):
        if i == 1 and best is not None and arm.q_preferred is not None:
            break  # the preferred posture's branch reached the grasp: the user's choice stands
        q, r = kin.project(np.clip(seed, kin.lo_m, kin.hi_m), target)
        best_residual = min(best_residual, r)
        if r > REACHED or not kin.above_base(q):
            continue
        q = kin.climb(q, target)
        p = kin.posture(q)
        if best is None or score(p) > score(best):
            best = p
    if best is None:
        pos, _ = target
        raise CellError(f"{geo.cell.path}: {arm.name} cannot reach its grasp at {np.round(pos, 4).tolist()} m "
                        f"(best pose residual {best_residual:.3g} m/rad from {len(seeds)} starts, joint limits with a "
                        f"{LIMIT_MARGIN} rad margin): move its base or the object")
    return best


def solve(geo: CellGeometry) -> list[ArmPosture]:
    return [solve_arm(geo, k) for k in range(len(geo.cell.arms))]


def posture_report(geo: CellGeometry, postures: list[ArmPosture]) -> str:
    lines = []
    for arm, p, loaded in zip(geo.cell.arms, postures, geo.robots):
        names = [j.name for j in loaded.robot.moving_joints()]
        lines.append(f"{arm.name}: sigma_min(J) = {p.sigma[-1]:.4f} (sigma_max {p.sigma[0]:.3f}), "
                     f"log manipulability {p.manipulability:.3f}")
        for name, q, m in zip(names, p.q, p.margin):
            lines.append(f"  {name:<24} q0 = {q:+.5f} rad   margin to limit {m:.3f} rad")
    return "\n".join(lines)
