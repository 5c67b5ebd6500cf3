"""Pinocchio's Python bindings on the kernels of benches/dynamics.rs, for reference only: every call
crosses the Python/C++ boundary (0.1-0.4 µs each, several per kernel), so these are not the fair
peer; bench/pinocchio_peer.cpp is. Same state and protocol (50 ms warm-up, SAMPLES samples of
ITERS calls, median and minimum per call), fewer calls per sample because each is slower.

Usage: python bench/pinocchio_python.py models/iiwa14.urdf  ->  "kernel median_ns min_ns" lines
"""

import sys
import time

import numpy as np
import pinocchio as pin

SAMPLES, ITERS = 401, 50


def main(urdf: str):
    model = pin.buildModelFromUrdf(urdf)
    data = model.createData()
    fid = model.getFrameId("iiwa_link_ee")
    q = np.array([0.3, -0.5, 0.8, -1.2, 0.4, 0.9, -0.6])
    v = np.array([0.5, -0.4, 0.3, -0.2, 0.6, -0.7, 0.8])
    a = np.array([1.0, -1.0, 0.5, -0.5, 2.0, -2.0, 0.3])
    zero = np.zeros(7)
    tau = pin.rnea(model, data, q, v, a).copy()
    LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    pin.crba(model, data, q)

    def fk():
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, fid)

    def jacobian():
        pin.computeFrameJacobian(model, data, q, fid, LWA)

    def jdotqdot():
        pin.forwardKinematics(model, data, q, v, zero)
        pin.getFrameClassicalAcceleration(model, data, fid, LWA)

    def cholesky():
        pin.cholesky.decompose(model, data)
        pin.cholesky.solve(model, data, tau)

    def all_terms():
        pin.crba(model, data, q)
        pin.nonLinearEffects(model, data, q, v)
        pin.computeGeneralizedGravity(model, data, q)

    def control_step():
        pin.forwardKinematics(model, data, q, v, zero)
        pin.getFrameClassicalAcceleration(model, data, fid, LWA)
        pin.computeJointJacobians(model, data)
        pin.updateFramePlacement(model, data, fid)
        pin.getFrameJacobian(model, data, fid, LWA)
        pin.nonLinearEffects(model, data, q, v)
        pin.crba(model, data, q)

    kernels = {
        "fk": fk,
        "jacobian": jacobian,
        "jdotqdot": jdotqdot,
        "rnea": lambda: pin.rnea(model, data, q, v, a),
        "crba": lambda: pin.crba(model, data, q),
        "cholesky": cholesky,
        "nle": lambda: pin.nonLinearEffects(model, data, q, v),
        "gravity": lambda: pin.computeGeneralizedGravity(model, data, q),
        "all_terms": all_terms,
        "compute_all_terms": lambda: pin.computeAllTerms(model, data, q, v),
        "forward_dynamics": lambda: pin.aba(model, data, q, v, tau),
        "control_step": control_step,
    }
    print(f"# pinocchio python {pin.__version__}, {SAMPLES} samples x {ITERS} calls, ns per call: kernel median min")
    for name, kernel in kernels.items():
        start = time.perf_counter()
        while time.perf_counter() - start < 0.05:
            kernel()
        per_call = []
        for _ in range(SAMPLES):
            t = time.perf_counter_ns()
            for _ in range(ITERS):
                kernel()
            per_call.append((time.perf_counter_ns() - t) / ITERS)
        per_call.sort()
        print(f"{name} {per_call[SAMPLES // 2]:.2f} {per_call[0]:.2f}")
    # the bare cost of crossing into the bindings (a property read, minus the empty loop), for the
    # note under the table
    n = 200000
    t = time.perf_counter_ns()
    for _ in range(n):
        pass
    empty = time.perf_counter_ns() - t
    t = time.perf_counter_ns()
    for _ in range(n):
        model.nv  # noqa: B018
    print(f"binding_overhead {(time.perf_counter_ns() - t - empty) / n:.2f} 0")

if __name__ == "__main__":
    main(sys.argv[1])
