"""The Python peer of the dual-iiwa14 inner-loop step (benches/control.rs `inner_loop/dual_iiwa14`,
benches/support/dump.rs; bench/control_peer.cpp is the C++ one): Pinocchio for the kinematics and
dynamics, numpy for the rest, written from the equations as a user would.

Per arm: forward kinematics with velocities at q̈ = 0, the control frame's world-aligned J, twist
and classical acceleration J̇q̇, CRBA, nonlinear effects, L = chol(M), Y = L⁻¹ Jᵀ, Λ⁻¹ = Yᵀ Y, the
σ_min estimate of J Jᵀ (Cholesky, warm-started inverse iteration: 12 iterations at the first step,
then 2), damped Λ⁻¹ + λ² I (Cholesky as the positive-definiteness check, numpy.linalg.solve for
every solve: scipy's triangular solver costs more than it saves at these sizes), τ₀ = K (q_d − q) − D q̇ and
τ = Jᵀ (Λ (a − J̇q̇ − Yᵀ L⁻¹ τ₀) + h) + τ₀ + C q̇ + g.

Usage: python bench/control_peer.py models/iiwa14.urdf build/bench/dual_iiwa14_inner_loop.txt
Prints the worst |τ_peer − τ_tandem| over a cold run of the period, then `case median p99 min` in
ns per step (SAMPLES samples of ITERS consecutive steps after a warm-up).
"""

import sys
import time

import numpy as np
import pinocchio as pin
from peer_inner_loop import InnerLoop

SAMPLES = 201
ITERS = 20


def load(path):
    arms, steps, cur, n_arms = [], [], {}, 0
    for line in open(path):
        key, *rest = line.split()
        vals = np.array([float(x) for x in rest]) if key not in ("flange",) else rest
        if key == "arms":
            n_arms = int(vals[0])
        elif key == "steps":
            pass
        elif key == "nv":
            arms.append({})
        elif key == "flange":
            arms[-1]["flange"] = vals[0]
        elif key in ("gravity", "placement", "stiffness", "damping", "posture", "singularity"):
            arms[-1][key] = vals
        else:
            cur[key] = vals
            if key == "tau":
                if not steps or len(steps[-1]) == n_arms:
                    steps.append([])
                steps[-1].append(cur)
                cur = {}
    return arms, steps


class Arm:
    def __init__(self, urdf, spec):
        self.model = pin.buildModelFromUrdf(urdf)
        self.model.gravity.linear = spec["gravity"]
        flange_id = self.model.getFrameId(spec["flange"])
        flange = self.model.frames[flange_id]
        p = spec["placement"]
        x = pin.SE3(p[:9].reshape(3, 3), p[9:12])
        self.frame = self.model.addFrame(
            pin.Frame("control", flange.parentJoint, flange_id, flange.placement * x, pin.FrameType.OP_FRAME)
        )
        self.data = self.model.createData()
        self.k, self.d, self.posture = spec["stiffness"], spec["damping"], spec["posture"]
        self.inner = InnerLoop(*spec["singularity"])
        self.zero = np.zeros(self.model.nv)

    def step(self, q, dq, a, h):
        m, d, f = self.model, self.data, self.frame
        pin.forwardKinematics(m, d, q, dq, self.zero)
        pin.computeJointJacobians(m, d)
        pin.updateFramePlacement(m, d, f)
        J = pin.getFrameJacobian(m, d, f, pin.LOCAL_WORLD_ALIGNED)
        twist = pin.getFrameVelocity(m, d, f, pin.LOCAL_WORLD_ALIGNED)  # noqa: F841 (as the others compute it)
        acc = pin.getFrameClassicalAcceleration(m, d, f, pin.LOCAL_WORLD_ALIGNED)
        bias = np.concatenate([acc.linear, acc.angular])
        M = pin.crba(m, d, q)
        M = np.triu(M) + np.triu(M, 1).T
        nle = pin.nonLinearEffects(m, d, q, dq)
        L = np.linalg.cholesky(M)
        return self.inner.torque(J, L, self.k, self.d, self.posture, q, dq, a, bias, h, nle)


def main():
    urdf, scenario = sys.argv[1], sys.argv[2]
    specs, steps = load(scenario)
    arms = [Arm(urdf, s) for s in specs]
    worst = scale = 0.0
    for s in steps:
        for arm, x in zip(arms, s):
            tau = arm.step(x["q"], x["dq"], x["a"], x["h"])
            worst = max(worst, np.abs(tau - x["tau"]).max())
            scale = max(scale, np.abs(x["tau"]).max())
    print(f"# pinocchio {pin.__version__} Python + numpy {np.__version__}, {SAMPLES} samples x {ITERS} steps, "
          "ns per step: case median p99 min")
    print(f"check max_abs_tau_diff {worst:.3e} max_abs_tau {scale:.3e}")
    i = 0
    t_end = time.perf_counter() + 0.2
    while time.perf_counter() < t_end:
        for arm, x in zip(arms, steps[i]):
            arm.step(x["q"], x["dq"], x["a"], x["h"])
        i = (i + 1) % len(steps)
    per = []
    for _ in range(SAMPLES):
        t = time.perf_counter()
        for _ in range(ITERS):
            for arm, x in zip(arms, steps[i]):
                arm.step(x["q"], x["dq"], x["a"], x["h"])
            i = (i + 1) % len(steps)
        per.append((time.perf_counter() - t) / ITERS * 1e9)
    per.sort()
    print(f"inner_loop/dual_iiwa14 {per[SAMPLES // 2]:.1f} {per[SAMPLES * 99 // 100]:.1f} {per[0]:.1f}")


if __name__ == "__main__":
    main()
