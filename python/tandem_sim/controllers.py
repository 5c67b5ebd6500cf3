"""Reference controllers in Python for checking the plants (they read the plant's own model, so they
are references, not products): gravity compensation with the object's weight shared through J^T,
plus an optional joint-space PD."""

from __future__ import annotations

import numpy as np

from .plant import DualArmPlant, skew


def load_share_wrenches(flange_positions, center, wrench) -> np.ndarray:
    """Minimum-norm flange wrenches h_k (world, moment about each flange) whose sum moved to `center`
    equals `wrench`: h = G^+ w with G_k = [[I, 0], [S(p_k - c), I]] (N x 6)."""
    blocks = []
    for p in flange_positions:
        g = np.eye(6)
        g[3:, :3] = skew(np.asarray(p) - np.asarray(center))
        blocks.append(g)
    grasp = np.hstack(blocks)
    return (np.linalg.pinv(grasp) @ np.asarray(wrench, float)).reshape(len(blocks), 6)


class HoldController:
    """tau_k = (C qdot + g)_k + J_k^T h_k + Kp (q_ref - q) - Kd qdot for each arm of a DualArmPlant,
    where h_k is arm k's share of the support wrench [-m g; 0] of the object at its centre of mass.
    Kp = Kd = 0 gives pure gravity compensation (the arms and the object float)."""

    def __init__(self, plant: DualArmPlant, kp=0.0, kd=0.0, q_ref=None, object_mass: float | None = None):
        self.plant = plant
        self.kp = np.broadcast_to(np.asarray(kp, float), (7,))
        self.kd = np.broadcast_to(np.asarray(kd, float), (7,))
        self.q_ref = plant.q_home.copy() if q_ref is None else np.asarray(q_ref, float).reshape(2, 7)
        self.object_mass = plant.object_mass() if object_mass is None else object_mass
        self.gravity = plant.model.opt.gravity.copy()

    def shares(self) -> np.ndarray:
        p = self.plant
        flanges = [p.flange_pose(k)[0] for k in range(2)]
        support = np.concatenate([-self.object_mass * self.gravity, np.zeros(3)])
        return load_share_wrenches(flanges, p.object_pose()[0], support)

    def __call__(self, t: float, meas: dict) -> np.ndarray:
        p = self.plant
        shares = self.shares()
        q, dq = meas["q"], meas["dq"]
        tau = np.empty((2, 7))
        for k in range(2):
            tau[k] = (p.arm_bias(k) + p.jacobian(k).T @ shares[k] + self.kp * (self.q_ref[k] - q[k])
                      - self.kd * dq[k])
        return tau
