"""The inner-loop torque both Python Pinocchio peers share (bench/control_peer.py, the inner-loop
step; bench/control_peer_full.py, the full step), from the Jacobian J, the Cholesky factor L of M
and C q̇ + g: Y = L⁻¹ Jᵀ, Λ⁻¹ = Yᵀ Y, the σ_min estimate of J Jᵀ (Cholesky and warm-started inverse
iteration: 12 iterations at the first step, then 2), λ² = λ²_max (1 − (σ/σ₀)²)² below σ₀ (λ²_max if
Λ⁻¹ + λ² I is not positive definite), τ₀ = K (q_d − q) − D q̇ and
τ = Jᵀ (Λ (a − J̇q̇ − Yᵀ L⁻¹ τ₀) + h) + τ₀ + C q̇ + g.

numpy.linalg.solve for every solve (Cholesky only as the positive-definiteness check): at these
sizes scipy's triangular and Cholesky solvers cost more in call overhead than they save.
"""

import numpy as np


class InnerLoop:
    """σ₀, λ²_max and the σ_min warm start of one arm."""

    def __init__(self, sigma_threshold, max_damping):
        self.sigma_threshold, self.max_damping = sigma_threshold, max_damping
        self.v = np.full(6, 1 / np.sqrt(6))
        self.warm = False

    def torque(self, J, L, stiffness, damping, posture, q, dq, a, bias, h, nle):
        Y = np.linalg.solve(L, J.T)
        lambda_inv = Y.T @ Y
        jjt = J @ J.T
        sigma = 0.0
        try:
            lj = np.linalg.cholesky(jjt)
            w = np.prod(np.diag(lj))  # noqa: F841 (manipulability, as tandem reports it)
            v = self.v
            for _ in range(2 if self.warm else 12):
                v = np.linalg.solve(jjt, v)
                nv = np.linalg.norm(v)
                if not (nv > 0 and np.isfinite(nv)):
                    v = np.full(6, 1 / np.sqrt(6))
                    break
                v = v / nv
            self.warm, self.v = True, v
            sigma = np.sqrt(max(0.0, v @ jjt @ v))
        except np.linalg.LinAlgError:
            pass
        lam2 = 0.0
        if sigma < self.sigma_threshold:
            u = 1 - (sigma / self.sigma_threshold) ** 2
            lam2 = self.max_damping * u * u
        try:
            np.linalg.cholesky(lambda_inv + lam2 * np.eye(6))
        except np.linalg.LinAlgError:
            lam2 = max(lam2, self.max_damping)
        tau0 = stiffness * (posture - q) - damping * dq
        z = np.linalg.solve(L, tau0)
        f = np.linalg.solve(lambda_inv + lam2 * np.eye(6), a - bias - Y.T @ z) + h
        return J.T @ f + tau0 + nle
