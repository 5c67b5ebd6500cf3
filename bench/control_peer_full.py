"""The Python peer of the full dual-arm control step (benches/control.rs `dual_iiwa14/both`,
`MultiArmController::step`; the scenario is dumped by benches/support/dump_full.rs;
bench/control_peer_full.cpp is the C++ one): Pinocchio for the kinematics and dynamics, numpy and
scipy for the rest, written from Caccavale & Villani's equations and the documented discrete forms,
with the state (impedance integrators, wrench filters, quaternion sign memories, σ_min warm start,
last torque) carried across steps. Built from the dumped *parameters*: W, W†, the ZOH transitions,
the gains in each base frame and the control frames are computed here.

One step, world frame unless noted:
1. input checks (finite, joint angles within the limits ± margin, |q̇| ≤ factor · limit, wrench
   and desired motion finite, |Q_d| in [0.5, 2]); an invalid input aborts (the fault path is not
   replicated, the dump asserts it is never taken);
2. per arm: forward kinematics with velocities at q̈ = 0, the control frame Σ_k (flange · grasp
   rotation) and the sensor frame, Σ_k's world-aligned J, twist, classical acceleration J̇q̇, CRBA,
   nonlinear effects, L = chol(M); Q_k from R_k (η ≥ 0, then sign-aligned with the last Q_k);
3. wrench filters seeded at the first step with h_k = W† [−m_e g; 0] (R_e = R_0), moved to the
   sensor frame; then y ← y + (1 − e^{−2π f_c h}) (u − b − y), moved to Σ_k's origin;
4. object pose from each arm (p_e = p_k + R_k ᵉs_k, twist by the inverse of eq. 7), quaternions
   sign-aligned and averaged; h_e = W h (eq. 4), h_I = h − W† h_e (eq. 6) with the documented
   load-sharing W† = [λ_k T_c] (not the Moore-Penrose inverse);
5. desired motion normalised, sign-aligned with the last one (the first with Q_e);
6. object impedance (eqs. 20-21 in the module's discrete form: α_p m_e z̈ + D ż + K z = f_e + m_e g
   − m_e p̈_er⁻, α_ε J_e Δω̇ + D Δω + K'ε = ʳμ_e − J_e Ω̇⁻ − Ω × J_e Ω − α_ε J_e (Ω × Δω)),
   translation by the exact ZOH transition (scipy.linalg.expm of the 9x9 augmented matrix),
   rotation in φ = log Q_dr with the same transition and one Heun pass on the remainder
   K'ε − Kφ; reference Σ_er (eq. 24); the first step starts the impedances at the measured poses
   and only evaluates the accelerations;
7. per arm: Σ_kd = C(Σ_er) (eq. 7), internal impedance (eqs. 26-28, same integrator) to Σ_kr;
8. inner loop in the base frame: a = p̈_r + K_V (ṗ_r − ṗ) + K_P (p_r − p), a_ε = ω̇_r + K_Vε (ω_r − ω)
   + K_Pε R_k ε_{kr,k} (eqs. 10-11, error quaternion sign-continuous) and
   τ = Jᵀ (Λ (a − J̇q̇ − J M⁻¹ τ₀) + h_k) + τ₀ + C q̇ + g, Λ damped by λ² from the σ_min estimate
   (Cholesky of J Jᵀ, inverse iteration warm-started, 12 iterations at the first step then 2: as
   tandem, so λ² is the same function of the same estimate; it is 0 away from singularities);
9. torque limits (URDF efforts) and the torque-rate limit.

Not replicated (no effect on the torques of this scenario): the safe torque g(q) − d q̇ that tandem
keeps ready for the fault path, the frozen-sensor counter, the diagnostics (manipulability,
errors, status bits, messages), other modes, the built-in trajectory.

Usage: python bench/control_peer_full.py build/bench/dual_iiwa14_full_step.txt [repo root]
Prints the worst |τ_peer − τ_tandem| over a cold run of the dumped period (exit 1 above 1e-9 N.m)
and of the intermediate results tandem reports (object and arm reference poses, filtered wrenches),
then `case median p99 min` in ns per step (SAMPLES samples of ITERS consecutive steps after a
warm-up, the state carried on over the replayed period).
"""

import os
import sys
import time

import numpy as np
import pinocchio as pin
import scipy.linalg
from peer_inner_loop import InnerLoop

SAMPLES = 201
ITERS = 20
TOLERANCE = 1e-9


# --- small helpers: cross product, quaternions {η, ε} as [η, ε_x, ε_y, ε_z] (Hamilton product)


def cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def qmul(a, b):
    return np.concatenate(([a[0] * b[0] - a[1:] @ b[1:]], a[0] * b[1:] + b[0] * a[1:] + cross(a[1:], b[1:])))


def qinv(a):
    return np.array([a[0], -a[1], -a[2], -a[3]])


def qnormalized(a):
    n = np.linalg.norm(a)
    return a / n if n > 0 and np.isfinite(n) else np.array([1.0, 0.0, 0.0, 0.0])


def qaligned(a, ref):
    return -a if a @ ref < 0 else a


def qmatrix(a):
    w, x, y, z = a
    return np.array([
        [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z],
    ])


def qfrom_matrix(r):
    """Q(R) with η ≥ 0 (Eigen's conversion through Pinocchio)."""
    c = pin.Quaternion(r).coeffs()  # x, y, z, w
    q = qnormalized(np.array([c[3], c[0], c[1], c[2]]))
    return -q if q[0] < 0 else q


def qexp(phi):
    """Rotation by |φ| about φ/|φ| (Taylor series of sin(θ/2)/θ below 1e-4)."""
    t2 = phi @ phi
    t = np.sqrt(t2)
    if t < 1e-4:
        s, c = 0.5 - t2 / 48.0, 1.0 - t2 / 8.0
    else:
        s, c = np.sin(0.5 * t) / t, np.cos(0.5 * t)
    return np.concatenate(([c], phi * s))


def qlog(q):
    """Rotation vector 2 atan2(|ε|, η) ε/|ε| (not folded to the short way)."""
    s = np.linalg.norm(q[1:])
    if s < 1e-8:
        return q[1:] * (2.0 / q[0])
    return q[1:] * (2.0 * np.arctan2(s, q[0]) / s)


def elastic_moment(q, k):
    """K' ε with K' = 2 (η I + S(ε)) K (eq. 16)."""
    return 2.0 * (q[0] * np.eye(3) + skew(q[1:])) @ k @ q[1:]


def wrench_at_point(rot, p_from, p_to, w):
    """A wrench at p_from in the frame rot, as [f; μ] at p_to in the parent's axes."""
    f = rot @ w[:3]
    return np.concatenate((f, rot @ w[3:] + cross(p_from - p_to, f)))


class Motion:
    __slots__ = ("pos", "quat", "lin_vel", "ang_vel", "lin_acc", "ang_acc")

    def __init__(self, pos, quat, lin_vel, ang_vel, lin_acc=None, ang_acc=None):
        self.pos, self.quat, self.lin_vel, self.ang_vel = pos, quat, lin_vel, ang_vel
        self.lin_acc = np.zeros(3) if lin_acc is None else lin_acc
        self.ang_acc = np.zeros(3) if ang_acc is None else ang_acc


class Impedance:
    """M ẍ + D ẋ + K x = u in displacement form about Σ_d, translation and rotation."""

    def __init__(self, mt, dt_, kt, mr, dr, kr, h):
        self.parts = []
        for m, d, k in ((mt, dt_, kt), (mr, dr, kr)):
            mi = np.linalg.inv(m)
            aug = np.zeros((9, 9))
            aug[0:3, 3:6] = np.eye(3) * h
            aug[3:6, 0:3] = -(mi @ k) * h
            aug[3:6, 3:6] = -(mi @ d) * h
            aug[3:6, 6:9] = mi * h
            e = scipy.linalg.expm(aug)
            self.parts.append((e[:6, :6].copy(), e[:6, 6:9].copy(), mi, d, k))
        self.reset()

    def reset(self):
        z = np.zeros(3)
        self.dp, self.dp_dot, self.dp_ddot = z, z, z
        self.q_dr = np.array([1.0, 0.0, 0.0, 0.0])
        self.dw, self.dw_dot = z, z

    def start_at(self, desired, actual):
        self.dp = desired.pos - actual.pos
        self.dp_dot = desired.lin_vel - actual.lin_vel
        self.dp_ddot = np.zeros(3)
        self.q_dr = qmul(qinv(actual.quat), desired.quat)
        self.dw = qmatrix(actual.quat).T @ (desired.ang_vel - actual.ang_vel)
        self.dw_dot = np.zeros(3)

    def advance(self, u_p, u_eps):
        (phi_t, gam_t, _, _, _), (phi_r, gam_r, _, _, k) = self.parts
        x = phi_t @ np.concatenate((self.dp, self.dp_dot)) + gam_t @ u_p
        self.dp, self.dp_dot = x[:3], x[3:]
        # rotation in φ = log Q_dr: exact transition of M φ̈ + D φ̇ + K φ, Heun on K'ε − Kφ
        phi = qlog(self.q_dr)
        s0 = np.concatenate((phi, self.dw))
        r0 = elastic_moment(self.q_dr, k) - k @ phi
        phi_pred = (phi_r @ s0 + gam_r @ (u_eps - r0))[:3]
        q_pred = qnormalized(qmul(qexp(phi_pred - phi), self.q_dr))
        r1 = elastic_moment(q_pred, k) - k @ phi_pred
        x = phi_r @ s0 + gam_r @ (u_eps - 0.5 * (r0 + r1))
        self.q_dr = qnormalized(qmul(qexp(x[:3] - phi), self.q_dr))
        self.dw = x[3:]
        self.refresh(u_p, u_eps)

    def refresh(self, u_p, u_eps):
        (_, _, mti, dt_, kt), (_, _, mri, dr, kr) = self.parts
        self.dp_ddot = mti @ (u_p - dt_ @ self.dp_dot - kt @ self.dp)
        self.dw_dot = mri @ (u_eps - dr @ self.dw - elastic_moment(self.q_dr, kr))

    def reference_quat(self, q_d):
        return qmul(q_d, qinv(self.q_dr))

    def reference(self, d):
        quat = self.reference_quat(d.quat)
        r = qmatrix(quat)
        dw_world = r @ self.dw
        ang_vel = d.ang_vel - dw_world
        m = Motion(d.pos - self.dp, quat, d.lin_vel - self.dp_dot, ang_vel,
                   d.lin_acc - self.dp_ddot, d.ang_acc - r @ self.dw_dot - cross(ang_vel, dw_world))
        return m, r


def load(path):
    head, arms, steps = {}, [], []
    cur = None
    for line in open(path):
        key, *rest = line.split()
        if key in ("urdf", "ee_frame", "sensor_frame") or (key == "posture" and rest[0] == "first_state"):
            arms[-1][key] = rest[0]
            continue
        vals = np.array([float(x) for x in rest])
        if key == "arm":
            arms.append({})
        elif key == "time":
            cur = {"time": vals[0], "arms": []}
            steps.append(cur)
        elif key == "limits_active":
            head[key] = vals
        elif cur is not None:
            if key == "q":
                cur["arms"].append({})
            if key in ("desired", "diag_object"):
                cur[key] = vals
            else:
                cur["arms"][-1][key] = vals
        elif arms:
            arms[-1][key] = vals
        else:
            head[key] = vals
    return head, arms, steps


class Arm:
    def __init__(self, spec, head, root):
        self.model = pin.buildModelFromUrdf(os.path.join(root, spec["urdf"]))
        r_base = pin.rpy.rpyToMatrix(*spec["base_rpy"])
        self.base_rot, self.base_pos = r_base, spec["base_xyz"]
        self.base_quat = qfrom_matrix(r_base)
        self.model.gravity.linear = r_base.T @ head["gravity"]
        fid = self.model.getFrameId(spec["ee_frame"])
        flange = self.model.frames[fid]
        grasp = pin.SE3(pin.rpy.rpyToMatrix(*spec["grasp_rpy"]), np.zeros(3))
        self.control = self.model.addFrame(
            pin.Frame("control", flange.parentJoint, fid, flange.placement * grasp, pin.FrameType.OP_FRAME))
        self.sensor = self.model.getFrameId(spec["sensor_frame"])
        self.data = self.model.createData()
        self.zero = np.zeros(self.model.nv)
        g = head["gains"].reshape(4, 3, 3)
        self.kp, self.kv, self.kpo, self.kvo = (r_base.T @ k @ r_base for k in g)
        self.stick, self.share = spec["stick"], spec["share"][0]
        self.limits = spec["torque_limits"]
        self.k0, self.d0 = spec["null_stiffness"], spec["null_damping"]
        self.posture = None if isinstance(spec["posture"], str) else spec["posture"]
        s = spec["sensor"]
        self.bias, self.negate = s[:6], s[7] != 0
        c, h = s[6], head["dt"][0]
        self.gain = -np.expm1(-2 * np.pi * c * h) if c > 0 and np.isfinite(c) else 1.0
        self.inner = InnerLoop(*head["singularity"])
        ip, ie = head["internal_p"].reshape(3, 3, 3), head["internal_eps"].reshape(3, 3, 3)
        self.internal = Impedance(*ip, *ie, h)
        # state carried across steps
        self.filtered, self.seeded = np.zeros(6), False
        self.quat_memory = None
        self.tau_out = None

    def kinematics(self, q, dq):
        m, d = self.model, self.data
        pin.forwardKinematics(m, d, q, dq, self.zero)
        pin.computeJointJacobians(m, d)
        pin.updateFramePlacement(m, d, self.control)
        pin.updateFramePlacement(m, d, self.sensor)
        self.J = pin.getFrameJacobian(m, d, self.control, pin.LOCAL_WORLD_ALIGNED)
        v = pin.getFrameVelocity(m, d, self.control, pin.LOCAL_WORLD_ALIGNED)
        a = pin.getFrameClassicalAcceleration(m, d, self.control, pin.LOCAL_WORLD_ALIGNED)
        self.twist = np.concatenate((v.linear, v.angular))
        self.bias_acc = np.concatenate((a.linear, a.angular))
        M = pin.crba(m, d, q)
        self.M = np.triu(M) + np.triu(M, 1).T
        self.nle = pin.nonLinearEffects(m, d, q, dq)
        self.L = np.linalg.cholesky(self.M)
        x = d.oMf[self.control]
        self.pos, self.rot = x.translation.copy(), x.rotation.copy()
        s = d.oMf[self.sensor]
        self.sensor_pos, self.sensor_rot = s.translation.copy(), s.rotation.copy()
        self.quat = qfrom_matrix(self.rot)
        if self.quat_memory is not None:
            self.quat = qaligned(self.quat, self.quat_memory)
        if self.posture is None:
            self.posture = q.copy()

    def seed(self, h_world):
        """Filter state from the wrench h_k (world, at Σ_k's origin), moved to the sensor frame."""
        h = np.concatenate((self.base_rot.T @ h_world[:3], self.base_rot.T @ h_world[3:]))
        rt = self.sensor_rot.T
        self.filtered = np.concatenate((rt @ h[:3], rt @ (h[3:] - cross(self.sensor_pos - self.pos, h[:3]))))
        self.seeded = True

    def torque(self, q, dq, ref, h):
        """Eqs. 10-11 and the inner-loop torque, arm base frame."""
        q_err = qmul(qinv(self.quat), ref.quat)
        if q_err[0] < 0:  # short way on every period (the controller's tie rule at η = 0 aside)
            q_err = -q_err
        self.quat_memory = self.quat
        a_p = ref.lin_acc + self.kv @ (ref.lin_vel - self.twist[:3]) + self.kp @ (ref.pos - self.pos)
        a_o = ref.ang_acc + self.kvo @ (ref.ang_vel - self.twist[3:]) + self.kpo @ (self.rot @ q_err[1:])
        a = np.concatenate((a_p, a_o))
        return self.inner.torque(
            self.J, self.L, self.k0, self.d0, self.posture, q, dq, a, self.bias_acc, h, self.nle
        )


class FullStep:
    def __init__(self, head, specs, root):
        self.dt = head["dt"][0]
        self.g = head["gravity"]
        self.arms = [Arm(s, head, root) for s in specs]
        self.m_e, self.j_e = head["object_mass"][0], head["object_inertia"].reshape(3, 3)
        self.alpha_p, self.alpha_eps = head["alpha"]
        self.object = Impedance(np.eye(3) * self.alpha_p * self.m_e, head["object_damping_p"].reshape(3, 3),
                                head["object_stiffness_p"].reshape(3, 3), self.j_e * self.alpha_eps,
                                head["object_damping_eps"].reshape(3, 3), head["object_stiffness_eps"].reshape(3, 3),
                                self.dt)
        self.rate = head["torque_rate"][0]
        self.margin, self.vfactor, self.max_force, self.max_moment = head["validity"]
        self.prev_acc = None
        self.object_memory = self.desired_memory = None
        self.restart, self.started = True, False

    def grasp_matrices(self, r_e):
        """W (6 x 6N, eq. 4) with o_k = p_k − p_e = −R_e ᵉs_k, and W† = [λ_k T_c] (6N x 6)."""
        n = len(self.arms)
        offsets = [-(r_e @ a.stick) for a in self.arms]
        c = sum(a.share * o for a, o in zip(self.arms, offsets))
        W, Wp = np.zeros((6, 6 * n)), np.zeros((6 * n, 6))
        t_c = np.eye(6)
        t_c[3:, :3] = -skew(c)
        for k, (a, o) in enumerate(zip(self.arms, offsets)):
            W[:, 6 * k:6 * k + 6] = np.eye(6)
            W[3:, 6 * k:6 * k + 3] = skew(o)
            Wp[6 * k:6 * k + 6] = a.share * t_c
        return W, Wp

    def check(self, desired, inputs):
        for k, (a, x) in enumerate(zip(self.arms, inputs)):
            m = a.model
            q, dq, w = x["q"], x["dq"], x["wrench"]
            bad = (not np.all(np.isfinite(q)) or not np.all(np.isfinite(dq)) or not np.all(np.isfinite(w))
                   or np.any(q < m.lowerPositionLimit - self.margin) or np.any(q > m.upperPositionLimit + self.margin)
                   or np.any(np.abs(dq) > self.vfactor * m.velocityLimit)
                   or np.linalg.norm(w[:3]) > self.max_force or np.linalg.norm(w[3:]) > self.max_moment)
            if bad:
                raise ValueError(f"arm {k}: invalid input (the fault path is not replicated)")
        nq = np.linalg.norm(desired[3:7])
        if not np.all(np.isfinite(desired)) or not 0.5 <= nq <= 2.0:
            raise ValueError("invalid desired motion")

    def step(self, desired_vec, inputs):
        self.check(desired_vec, inputs)
        arms = self.arms
        n = len(arms)
        for a, x in zip(arms, inputs):
            a.kinematics(x["q"], x["dq"])
        if not all(a.seeded for a in arms):
            # h_k = W† [−m_e g; 0] with R_e = R_0
            _, Wp = self.grasp_matrices(arms[0].base_rot @ arms[0].rot)
            h = Wp @ np.concatenate((-self.m_e * self.g, np.zeros(3)))
            for k, a in enumerate(arms):
                if not a.seeded:
                    a.seed(h[6 * k:6 * k + 6])
        # measured control frames, wrenches and the object as each arm sees it
        h = np.zeros(6 * n)
        quat_ref = self.object_memory
        p_sum, v_sum, w_sum, q_sum = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(4)
        for k, (a, x) in enumerate(zip(arms, inputs)):
            rb = a.base_rot
            r_world = rb @ a.rot
            a.world = Motion(rb @ a.pos + a.base_pos, qmul(a.base_quat, a.quat), rb @ a.twist[:3], rb @ a.twist[3:])
            u = x["wrench"] - a.bias
            if a.negate:
                u = -u
            a.filtered = a.filtered + (u - a.filtered) * a.gain
            a.h_base = wrench_at_point(a.sensor_rot, a.sensor_pos, a.pos, a.filtered)
            h[6 * k:6 * k + 3], h[6 * k + 3:6 * k + 6] = rb @ a.h_base[:3], rb @ a.h_base[3:]
            a.h_world = h[6 * k:6 * k + 6]
            o = -(r_world @ a.stick)
            qk = a.world.quat
            if quat_ref is None:
                quat_ref = qk
            else:
                qk = qaligned(qk, quat_ref)
            p_sum = p_sum + a.world.pos - o
            v_sum = v_sum + a.world.lin_vel - cross(a.world.ang_vel, o)
            w_sum = w_sum + a.world.ang_vel
            q_sum = q_sum + qk
        q_e = qnormalized(q_sum)
        if self.object_memory is not None:
            q_e = qaligned(q_e, self.object_memory)
        self.object_memory = q_e
        measured = Motion(p_sum / n, q_e, v_sum / n, w_sum / n)
        W, Wp = self.grasp_matrices(qmatrix(q_e))
        h_e = W @ h
        h_int = h - Wp @ h_e
        # desired object motion
        dv = desired_vec
        d = Motion(dv[0:3], qnormalized(dv[3:7]), dv[7:10], dv[10:13], dv[13:16], dv[16:19])
        if self.desired_memory is not None:
            d.quat = qaligned(d.quat, self.desired_memory)
        elif d.quat @ q_e < 0:
            d.quat = -d.quat
        self.desired_memory = d.quat
        # object impedance (discrete form of eqs. 20-21), reference Σ_er (eq. 24)
        restart, self.restart = self.restart, False
        obj = self.object
        if restart:
            obj.reset()
            self.prev_acc = None
            obj.start_at(d, measured)
        advance = self.started and not restart
        lin_acc, ang_acc = self.prev_acc if self.prev_acc is not None else (d.lin_acc, d.ang_acc)
        u_p = h_e[:3] + self.g * self.m_e - lin_acc * self.m_e
        rt = qmatrix(obj.reference_quat(d.quat)).T
        omega = rt @ d.ang_vel - obj.dw
        j = self.j_e
        u_eps = rt @ h_e[3:] - j @ (rt @ ang_acc) - cross(omega, j @ omega) - self.alpha_eps * (j @ cross(omega, obj.dw))
        if advance:
            obj.advance(u_p, u_eps)
        else:
            obj.refresh(u_p, u_eps)
        obj_ref, r_er = obj.reference(d)
        self.obj_ref = obj_ref
        self.prev_acc = (obj_ref.lin_acc, obj_ref.ang_acc)
        taus = []
        for k, (a, x) in enumerate(zip(arms, inputs)):
            # closed chain (eq. 7), internal impedance (eqs. 26-28)
            o = -(r_er @ a.stick)
            w = obj_ref.ang_vel
            kd = Motion(obj_ref.pos + o, obj_ref.quat, obj_ref.lin_vel + cross(w, o), w,
                        obj_ref.lin_acc + cross(obj_ref.ang_acc, o) + cross(w, cross(w, o)), obj_ref.ang_acc)
            imp = a.internal
            if restart:
                imp.start_at(kd, a.world)
            hi = h_int[6 * k:6 * k + 6]
            mu_r = qmatrix(imp.reference_quat(kd.quat)).T @ hi[3:]
            if advance:
                imp.advance(hi[:3], mu_r)
            else:
                imp.refresh(hi[:3], mu_r)
            kr, _ = imp.reference(kd)
            a.kr = kr
            # Σ_kr in the base frame, inner loop, limits
            rbt = a.base_rot.T
            ref = Motion(rbt @ (kr.pos - a.base_pos), qmul(qinv(a.base_quat), kr.quat), rbt @ kr.lin_vel,
                         rbt @ kr.ang_vel, rbt @ kr.lin_acc, rbt @ kr.ang_acc)
            tau = a.torque(x["q"], x["dq"], ref, a.h_base)
            if not np.all(np.isfinite(tau)):
                raise ValueError(f"arm {k}: non-finite torque")
            tau = np.clip(tau, -a.limits, a.limits)
            if a.tau_out is not None:
                step = self.rate * self.dt
                tau = a.tau_out + np.clip(tau - a.tau_out, -step, step)
            a.tau_out = tau
            taus.append(tau)
        self.started = True
        return taus


def main():
    path = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    head, specs, steps = load(path)
    ctrl = FullStep(head, specs, root)
    worst = scale = worst_ref = worst_h = 0.0
    for s in steps:
        taus = ctrl.step(s["desired"], s["arms"])
        r = ctrl.obj_ref
        worst_ref = max(worst_ref, np.abs(np.concatenate((r.pos, r.quat)) - s["diag_object"]).max())
        for tau, x, a in zip(taus, s["arms"], ctrl.arms):
            worst = max(worst, np.abs(tau - x["tau"]).max())
            scale = max(scale, np.abs(x["tau"]).max())
            # intermediate results tandem reports: Σ_kr (pose) and h_k (world)
            worst_ref = max(worst_ref, np.abs(np.concatenate((a.kr.pos, a.kr.quat)) - x["diag_arm"][:7]).max())
            worst_h = max(worst_h, np.abs(a.h_world - x["diag_arm"][7:]).max())
    print(f"# pinocchio {pin.__version__} Python + numpy {np.__version__} + scipy {scipy.__version__}, "
          f"{SAMPLES} samples x {ITERS} steps, ns per step: case median p99 min")
    print(f"check max_abs_tau_diff {worst:.3e} max_abs_tau {scale:.3e} steps {len(steps)} "
          f"max_abs_reference_diff {worst_ref:.3e} max_abs_wrench_diff {worst_h:.3e}")
    if not worst <= TOLERANCE:
        print(f"FAIL: |tau_peer - tau_tandem| = {worst:.3e} > {TOLERANCE:.0e} N.m", file=sys.stderr)
        sys.exit(1)
    i = 0
    t_end = time.perf_counter() + 0.2
    while time.perf_counter() < t_end:
        ctrl.step(steps[i]["desired"], steps[i]["arms"])
        i = (i + 1) % len(steps)
    per = []
    for _ in range(SAMPLES):
        t = time.perf_counter()
        for _ in range(ITERS):
            ctrl.step(steps[i]["desired"], steps[i]["arms"])
            i = (i + 1) % len(steps)
        per.append((time.perf_counter() - t) / ITERS * 1e9)
    per.sort()
    print(f"full_step/dual_iiwa14 {per[SAMPLES // 2]:.1f} {per[SAMPLES * 99 // 100]:.1f} {per[0]:.1f}")


if __name__ == "__main__":
    main()
