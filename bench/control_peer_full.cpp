// The C++ Pinocchio peer of the full dual-arm control step of benches/control.rs
// (`dual_iiwa14/both`, `MultiArmController::step`; scenario dumped by benches/support/dump_full.rs;
// bench/control_peer_full.py is the Python one and lists the step in detail). Written from
// Caccavale & Villani's equations and the documented discrete forms as a Pinocchio user would:
// Pinocchio for FK, J, twist, J̇q̇, CRBA and C q̇ + g; Eigen for the rest (Eigen::Quaterniond for
// the quaternion algebra, unsupported/MatrixFunctions for the ZOH matrix exponential). Built
// from the dumped *parameters* (W, W†, Φ, Γ, the gains in each base frame, the control frames are
// computed here), with the state carried across steps: object and internal impedance
// integrators, wrench filters (seeded with W† [−m_e g; 0] at the first step), quaternion sign
// memories (measured Q_k, error quaternion, object, desired), σ_min warm start, last torque.
//
// Per step: input checks (an invalid input aborts: the fault path is not replicated, the dump
// asserts it is never taken); per arm kinematics and dynamics, L = chol(M), Q_k with η ≥ 0 then
// sign-aligned; filtered wrenches moved to Σ_k's origin; the object pose from each arm, averaged;
// h_e = W h (eq. 4), h_I = h − W† h_e (eq. 6) with the load-sharing W† = [λ_k T_c]; the desired
// motion normalised and sign-aligned; the object impedance (discrete form of eqs. 20-21: previous
// reference accelerations on the right-hand side; exact ZOH transition for translation and for
// the linear part of the rotation in φ = log Q_dr, one Heun pass on the remainder K'ε − Kφ);
// per arm the closed chain (eq. 7), the internal impedance (eqs. 26-28), eqs. 10-11 in the base
// frame and τ = Jᵀ (Λ (a − J̇q̇ − J M⁻¹ τ₀) + h_k) + τ₀ + C q̇ + g with Λ damped by λ² from the
// σ_min estimate (Cholesky of J Jᵀ and warm-started inverse iteration, 12 iterations at the first
// step then 2, as tandem; λ² = 0 away from singularities); torque limits and the rate limit.
// Not replicated (no effect on the torques here): the safe torque tandem keeps ready for the fault
// path, the frozen-sensor counter, the diagnostics, other modes, the built-in trajectory.
//
// Usage: control_peer_full <iiwa14.pin.txt> <dual_iiwa14_full_step.txt>: the model Pinocchio's
// URDF parser built from the arms' URDF (pin.Model.saveToText; every arm of the dump must name the
// same URDF) and the dump of `cargo bench --bench control -- --dump DIR`. Runs the period once
// from a cold start, prints the worst |τ_peer − τ_tandem| (exit 1 above 1e-9 N.m) and of the
// intermediate results tandem reports (object and arm reference poses, filtered wrenches), then times the
// step with the protocol of `--table` (50 ms warm-up, SAMPLES samples of ITERS consecutive steps,
// the state carried on over the replayed period; ns per step: median, p99, min). Compiled by
// scripts/bench-control with -O3, no -march=native (as the Rust crate). Compiled with
// -DEIGEN_RUNTIME_NO_MALLOC and without -DNDEBUG, Eigen asserts if the timed steps allocate.

#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/math.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/serialization.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "peer_inner_loop.hpp"

namespace pin = pinocchio;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Quat = Eigen::Quaterniond;

static constexpr int SAMPLES = 1001;
static constexpr int ITERS = 100;
static constexpr double TOLERANCE = 1e-9;

template <class T> inline __attribute__((always_inline)) void keep(T& value) {
  asm volatile("" : "+r,m"(value) : : "memory");
}

// --- quaternion helpers (Eigen's Hamilton product; {η, ε} = (w, x, y, z))

static inline double qdot(const Quat& a, const Quat& b) { return a.coeffs().dot(b.coeffs()); }
static inline Quat qneg(const Quat& a) { return Quat(-a.w(), -a.x(), -a.y(), -a.z()); }
static inline Quat qaligned(const Quat& a, const Quat& ref) { return qdot(a, ref) < 0 ? qneg(a) : a; }
static inline Quat qnormalized(const Quat& a) {
  const double n = a.coeffs().norm();
  return (n > 0 && std::isfinite(n)) ? Quat(a.coeffs() / n) : Quat::Identity();
}
// Q(R) with η ≥ 0
static inline Quat qfrom_matrix(const Mat3& r) {
  Quat q = qnormalized(Quat(r));
  return q.w() < 0 ? qneg(q) : q;
}
// rotation by |φ| about φ/|φ| (Taylor series of sin(θ/2)/θ below 1e-4)
static inline Quat qexp(const Vec3& phi) {
  const double t2 = phi.squaredNorm(), t = std::sqrt(t2);
  double s, c;
  if (t < 1e-4) {
    s = 0.5 - t2 / 48.0;
    c = 1.0 - t2 / 8.0;
  } else {
    s = std::sin(0.5 * t) / t;
    c = std::cos(0.5 * t);
  }
  Quat q;
  q.w() = c;
  q.vec() = phi * s;
  return q;
}
// rotation vector 2 atan2(|ε|, η) ε/|ε| (not folded to the short way)
static inline Vec3 qlog(const Quat& q) {
  const double s = q.vec().norm();
  if (s < 1e-8) return q.vec() * (2.0 / q.w());
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}
// K' ε with K' = 2 (η I + S(ε)) K (eq. 16)
static inline Vec3 elastic_moment(const Quat& q, const Mat3& k) {
  return 2.0 * (q.w() * Mat3::Identity() + pin::skew(q.vec())) * k * q.vec();
}

struct Motion {
  Vec3 pos = Vec3::Zero();
  Quat quat = Quat::Identity();
  Vec3 lin_vel = Vec3::Zero(), ang_vel = Vec3::Zero(), lin_acc = Vec3::Zero(), ang_acc = Vec3::Zero();
};

// exact zero-order-hold discretisation of M ẍ + D ẋ + K x = u: [Φ Γ; 0 I] = exp([A B; 0 0] h)
struct Zoh {
  Mat6 phi;
  Eigen::Matrix<double, 6, 3> gamma;
  Mat3 m_inv, d, k;
  Zoh() = default;
  Zoh(const Mat3& m, const Mat3& d_, const Mat3& k_, double h) : d(d_), k(k_) {
    m_inv = m.inverse();
    Eigen::Matrix<double, 9, 9> aug = Eigen::Matrix<double, 9, 9>::Zero();
    aug.block<3, 3>(0, 3) = Mat3::Identity() * h;
    aug.block<3, 3>(3, 0) = -(m_inv * k) * h;
    aug.block<3, 3>(3, 3) = -(m_inv * d) * h;
    aug.block<3, 3>(3, 6) = m_inv * h;
    const Eigen::Matrix<double, 9, 9> e = aug.exp();
    phi = e.block<6, 6>(0, 0);
    gamma = e.block<6, 3>(0, 6);
  }
  // [x; ẋ] ← Φ [x; ẋ] + Γ u
  inline Vec6 step(const Vec3& x, const Vec3& dx, const Vec3& u) const {
    Vec6 s;
    s << x, dx;
    return phi * s + gamma * u;
  }
};

// 6-DOF impedance in displacement form about Σ_d: z = p_d − p_r, Q_dr = Q_r⁻¹ Q_d, Δω = R_rᵀ(ω_d − ω_r)
struct Impedance {
  Zoh t, r;
  Vec3 dp, dp_dot, dp_ddot, dw, dw_dot;
  Quat q_dr;
  Impedance() = default;
  Impedance(const Zoh& t_, const Zoh& r_) : t(t_), r(r_) { reset(); }
  void reset() {
    dp = dp_dot = dp_ddot = dw = dw_dot = Vec3::Zero();
    q_dr = Quat::Identity();
  }
  void start_at(const Motion& d, const Motion& actual) {
    dp = d.pos - actual.pos;
    dp_dot = d.lin_vel - actual.lin_vel;
    dp_ddot.setZero();
    q_dr = actual.quat.conjugate() * d.quat;
    dw = actual.quat.toRotationMatrix().transpose() * (d.ang_vel - actual.ang_vel);
    dw_dot.setZero();
  }
  void refresh(const Vec3& u_p, const Vec3& u_eps) {
    dp_ddot = t.m_inv * (u_p - t.d * dp_dot - t.k * dp);
    dw_dot = r.m_inv * (u_eps - r.d * dw - elastic_moment(q_dr, r.k));
  }
  void advance(const Vec3& u_p, const Vec3& u_eps) {
    const Vec6 x = t.step(dp, dp_dot, u_p);
    dp = x.head<3>();
    dp_dot = x.tail<3>();
    // rotation in φ = log Q_dr: exact transition of M φ̈ + D φ̇ + K φ, Heun on K'ε − Kφ
    const Vec3 phi = qlog(q_dr);
    const Vec3 r0 = elastic_moment(q_dr, r.k) - r.k * phi;
    const Vec3 phi_pred = r.step(phi, dw, u_eps - r0).head<3>();
    const Quat q_pred = qnormalized(qexp(phi_pred - phi) * q_dr);
    const Vec3 r1 = elastic_moment(q_pred, r.k) - r.k * phi_pred;
    const Vec6 y = r.step(phi, dw, u_eps - 0.5 * (r0 + r1));
    q_dr = qnormalized(qexp(y.head<3>() - phi) * q_dr);
    dw = y.tail<3>();
    refresh(u_p, u_eps);
  }
  inline Quat reference_quat(const Quat& q_d) const { return q_d * q_dr.conjugate(); }
  // Σ_r from Σ_d; also R_r
  Motion reference(const Motion& d, Mat3& r_r) const {
    Motion m;
    m.quat = reference_quat(d.quat);
    r_r = m.quat.toRotationMatrix();
    const Vec3 dw_world = r_r * dw;
    m.pos = d.pos - dp;
    m.lin_vel = d.lin_vel - dp_dot;
    m.ang_vel = d.ang_vel - dw_world;
    m.lin_acc = d.lin_acc - dp_ddot;
    m.ang_acc = d.ang_acc - r_r * dw_dot - m.ang_vel.cross(dw_world);
    return m;
  }
};

using Params = std::map<std::string, std::vector<double>>;
using Names = std::map<std::string, std::string>;

static Mat3 mat3(const std::vector<double>& v, size_t off = 0) {
  Mat3 m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = v.at(off + i);
  return m;
}
static Eigen::VectorXd vecx(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()); }
static Vec3 vec3(const std::vector<double>& v) { return Vec3(v.at(0), v.at(1), v.at(2)); }

// the inner-loop workspace and memory (jac, y, tau0, z, tau, llt, σ_min warm start, σ₀, λ²_max)
// come from peer::InnerLoop
struct Arm : peer::InnerLoop {
  pin::Model model;
  pin::Data data;
  pin::FrameIndex control, sensor;
  Mat3 base_rot;
  Vec3 base_pos, stick;
  Quat base_quat;
  Mat3 kp, kv, kpo, kvo;  // gains in the base frame
  double share = 0, gain = 1;
  bool negate = false, posture_from_first = false;
  Vec6 bias;
  Eigen::VectorXd k0, d0, posture, limits, lower, upper, vmax;
  Impedance internal;
  // state carried across steps
  Vec6 filtered = Vec6::Zero();
  bool seeded = false, memory = false, has_output = false;
  Quat quat_memory;
  Eigen::VectorXd tau_out;
  // per-step values and workspace, sized once
  Eigen::VectorXd zero;
  Vec3 pos, sensor_pos;
  Mat3 rot, sensor_rot;
  Quat quat;
  Vec6 twist, bias_acc, h_base;
  Motion world, kr;
};

struct StepInput {
  double time;
  Eigen::Matrix<double, 19, 1> desired;
  std::vector<Eigen::VectorXd> q, dq, tau_ref;
  std::vector<Vec6> wrench;
  // tandem's intermediate results: object reference (pos, quat), per arm Σ_kr (pos, quat) and h_k (world)
  Eigen::Matrix<double, 7, 1> diag_object;
  std::vector<Eigen::Matrix<double, 13, 1>> diag_arm;
};

struct FullStep {
  std::vector<Arm> arms;
  double dt, m_e, alpha_eps, rate, margin, vfactor, max_force, max_moment;
  Vec3 g;
  Mat3 j_e;
  Impedance object;
  bool has_prev = false, has_object_memory = false, has_desired_memory = false, restart = true, started = false;
  Vec3 prev_lin_acc, prev_ang_acc;
  Quat object_memory, desired_memory;
  Eigen::Matrix<double, 6, Eigen::Dynamic> w_mat;
  Eigen::Matrix<double, Eigen::Dynamic, 6> w_pinv;
  Eigen::VectorXd h, h_int;
  Motion obj_ref;

  // W (6 x 6N, eq. 4) with o_k = −R_e ᵉs_k and the load-sharing W† = [λ_k T_c] (6N x 6)
  void grasp_matrices(const Mat3& r_e) {
    Vec3 c = Vec3::Zero();
    for (auto& a : arms) c += a.share * (-(r_e * a.stick));
    Mat6 t_c = Mat6::Identity();
    t_c.block<3, 3>(3, 0) = -pin::skew(c);
    for (size_t k = 0; k < arms.size(); ++k) {
      auto wk = w_mat.block<6, 6>(0, 6 * k);
      wk.setIdentity();
      wk.block<3, 3>(3, 0) = pin::skew(Vec3(-(r_e * arms[k].stick)));
      w_pinv.block<6, 6>(6 * k, 0) = arms[k].share * t_c;
    }
  }

  void check(const StepInput& in) const {
    for (size_t k = 0; k < arms.size(); ++k) {
      const Arm& a = arms[k];
      const auto &q = in.q[k], &dq = in.dq[k];
      const Vec6& w = in.wrench[k];
      bool ok = q.allFinite() && dq.allFinite() && w.allFinite();
      ok = ok && (q.array() >= a.lower.array() - margin).all() && (q.array() <= a.upper.array() + margin).all();
      ok = ok && (dq.array().abs() <= vfactor * a.vmax.array()).all();
      ok = ok && w.head<3>().norm() <= max_force && w.tail<3>().norm() <= max_moment;
      if (!ok) throw std::runtime_error("invalid input (the fault path is not replicated)");
    }
    const double nq = in.desired.segment<4>(3).norm();
    if (!in.desired.allFinite() || !(nq >= 0.5 && nq <= 2.0)) throw std::runtime_error("invalid desired motion");
  }

  void kinematics(Arm& a, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    auto& m = a.model;
    auto& d = a.data;
    pin::forwardKinematics(m, d, q, dq, a.zero);
    pin::computeJointJacobians(m, d);
    pin::updateFramePlacement(m, d, a.control);
    pin::updateFramePlacement(m, d, a.sensor);
    pin::getFrameJacobian(m, d, a.control, pin::LOCAL_WORLD_ALIGNED, a.jac);
    const pin::Motion v = pin::getFrameVelocity(m, d, a.control, pin::LOCAL_WORLD_ALIGNED);
    const pin::Motion acc = pin::getFrameClassicalAcceleration(m, d, a.control, pin::LOCAL_WORLD_ALIGNED);
    a.twist << v.linear(), v.angular();
    a.bias_acc << acc.linear(), acc.angular();
    pin::crba(m, d, q, pin::Convention::WORLD);
    d.M.triangularView<Eigen::StrictlyLower>() = d.M.transpose().triangularView<Eigen::StrictlyLower>();
    pin::nonLinearEffects(m, d, q, dq);
    a.llt.compute(d.M);
    if (a.llt.info() != Eigen::Success) throw std::runtime_error("M not positive definite");
    a.pos = d.oMf[a.control].translation();
    a.rot = d.oMf[a.control].rotation();
    a.sensor_pos = d.oMf[a.sensor].translation();
    a.sensor_rot = d.oMf[a.sensor].rotation();
    a.quat = qfrom_matrix(a.rot);
    if (a.memory) a.quat = qaligned(a.quat, a.quat_memory);
    if (a.posture_from_first) {
      a.posture = q;
      a.posture_from_first = false;
    }
  }

  // eqs. 10-11 and the inner-loop torque, arm base frame, into a.tau
  void torque(Arm& a, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Motion& ref) {
    Quat q_err = a.quat.conjugate() * ref.quat;
    if (q_err.w() < 0) q_err = qneg(q_err);  // short way on every period
    a.quat_memory = a.quat;
    a.memory = true;
    Vec6 acc;
    acc.head<3>() = ref.lin_acc + a.kv * (ref.lin_vel - a.twist.head<3>()) + a.kp * (ref.pos - a.pos);
    acc.tail<3>() = ref.ang_acc + a.kvo * (ref.ang_vel - a.twist.tail<3>()) + a.kpo * (a.rot * q_err.vec());
    peer::torque(a, a.k0, a.d0, a.posture, q, dq, acc, a.bias_acc, a.h_base, a.data.nle);
  }

  void step(const StepInput& in) {
    check(in);
    const size_t n = arms.size();
    for (size_t k = 0; k < n; ++k) kinematics(arms[k], in.q[k], in.dq[k]);
    if (!std::all_of(arms.begin(), arms.end(), [](const Arm& a) { return a.seeded; })) {
      // h_k = W† [−m_e g; 0] with R_e = R_0, moved to each sensor frame
      grasp_matrices(arms[0].base_rot * arms[0].rot);
      Vec6 weight;
      weight << -m_e * g, Vec3::Zero();
      h.noalias() = w_pinv * weight;
      for (size_t k = 0; k < n; ++k) {
        Arm& a = arms[k];
        if (a.seeded) continue;
        const Vec3 f = a.base_rot.transpose() * h.segment<3>(6 * k);
        const Vec3 mu = a.base_rot.transpose() * h.segment<3>(6 * k + 3);
        a.filtered << a.sensor_rot.transpose() * f, a.sensor_rot.transpose() * (mu - (a.sensor_pos - a.pos).cross(f));
        a.seeded = true;
      }
    }
    // measured control frames, wrenches and the object as each arm sees it
    bool has_ref = has_object_memory;
    Quat quat_ref = object_memory;
    Vec3 p_sum = Vec3::Zero(), v_sum = Vec3::Zero(), w_sum = Vec3::Zero();
    Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
    for (size_t k = 0; k < n; ++k) {
      Arm& a = arms[k];
      const Mat3& rb = a.base_rot;
      const Mat3 r_world = rb * a.rot;
      a.world.pos = rb * a.pos + a.base_pos;
      a.world.quat = a.base_quat * a.quat;
      a.world.lin_vel = rb * a.twist.head<3>();
      a.world.ang_vel = rb * a.twist.tail<3>();
      Vec6 u = in.wrench[k] - a.bias;
      if (a.negate) u = -u;
      a.filtered += (u - a.filtered) * a.gain;
      const Vec3 f = a.sensor_rot * a.filtered.head<3>();
      a.h_base << f, a.sensor_rot * a.filtered.tail<3>() + (a.sensor_pos - a.pos).cross(f);
      h.segment<3>(6 * k) = rb * a.h_base.head<3>();
      h.segment<3>(6 * k + 3) = rb * a.h_base.tail<3>();
      const Vec3 o = -(r_world * a.stick);
      Quat qk = a.world.quat;
      if (has_ref) qk = qaligned(qk, quat_ref);
      else {
        quat_ref = qk;
        has_ref = true;
      }
      p_sum += a.world.pos - o;
      v_sum += a.world.lin_vel - a.world.ang_vel.cross(o);
      w_sum += a.world.ang_vel;
      q_sum += qk.coeffs();
    }
    Quat q_e = qnormalized(Quat(q_sum));  // coeffs order (x, y, z, w) on both sides
    if (has_object_memory) q_e = qaligned(q_e, object_memory);
    object_memory = q_e;
    has_object_memory = true;
    Motion measured;
    measured.pos = p_sum / n;
    measured.quat = q_e;
    measured.lin_vel = v_sum / n;
    measured.ang_vel = w_sum / n;
    grasp_matrices(q_e.toRotationMatrix());
    const Vec6 h_e = w_mat * h;
    h_int.noalias() = h - w_pinv * h_e;
    // desired object motion
    Motion d;
    const auto& dv = in.desired;
    d.pos = dv.segment<3>(0);
    d.quat = qnormalized(Quat(dv[3], dv[4], dv[5], dv[6]));
    d.lin_vel = dv.segment<3>(7);
    d.ang_vel = dv.segment<3>(10);
    d.lin_acc = dv.segment<3>(13);
    d.ang_acc = dv.segment<3>(16);
    if (has_desired_memory) d.quat = qaligned(d.quat, desired_memory);
    else if (qdot(d.quat, q_e) < 0) d.quat = qneg(d.quat);
    desired_memory = d.quat;
    has_desired_memory = true;
    // object impedance (discrete form of eqs. 20-21), reference Σ_er (eq. 24)
    const bool rs = restart;
    restart = false;
    if (rs) {
      object.reset();
      has_prev = false;
      object.start_at(d, measured);
    }
    const bool advance = started && !rs;
    const Vec3 lin_acc = has_prev ? prev_lin_acc : d.lin_acc;
    const Vec3 ang_acc = has_prev ? prev_ang_acc : d.ang_acc;
    const Vec3 u_p = h_e.head<3>() + g * m_e - lin_acc * m_e;
    const Mat3 rt = object.reference_quat(d.quat).toRotationMatrix().transpose();
    const Vec3 omega = rt * d.ang_vel - object.dw;
    const Vec3 u_eps = rt * h_e.tail<3>() - j_e * (rt * ang_acc) - omega.cross(j_e * omega) -
                       alpha_eps * (j_e * omega.cross(object.dw));
    if (advance) object.advance(u_p, u_eps);
    else object.refresh(u_p, u_eps);
    Mat3 r_er;
    obj_ref = object.reference(d, r_er);
    prev_lin_acc = obj_ref.lin_acc;
    prev_ang_acc = obj_ref.ang_acc;
    has_prev = true;
    for (size_t k = 0; k < n; ++k) {
      Arm& a = arms[k];
      // closed chain (eq. 7), internal impedance (eqs. 26-28)
      const Vec3 o = -(r_er * a.stick);
      const Vec3& w = obj_ref.ang_vel;
      Motion kd = obj_ref;
      kd.pos = obj_ref.pos + o;
      kd.lin_vel = obj_ref.lin_vel + w.cross(o);
      kd.lin_acc = obj_ref.lin_acc + obj_ref.ang_acc.cross(o) + w.cross(w.cross(o));
      Impedance& imp = a.internal;
      if (rs) imp.start_at(kd, a.world);
      const Vec3 f_i = h_int.segment<3>(6 * k);
      const Vec3 mu_r = imp.reference_quat(kd.quat).toRotationMatrix().transpose() * h_int.segment<3>(6 * k + 3);
      if (advance) imp.advance(f_i, mu_r);
      else imp.refresh(f_i, mu_r);
      Mat3 r_kr;
      const Motion& kr = a.kr = imp.reference(kd, r_kr);
      // Σ_kr in the base frame, inner loop, limits
      const Mat3 rbt = a.base_rot.transpose();
      Motion ref;
      ref.pos = rbt * (kr.pos - a.base_pos);
      ref.quat = a.base_quat.conjugate() * kr.quat;
      ref.lin_vel = rbt * kr.lin_vel;
      ref.ang_vel = rbt * kr.ang_vel;
      ref.lin_acc = rbt * kr.lin_acc;
      ref.ang_acc = rbt * kr.ang_acc;
      torque(a, in.q[k], in.dq[k], ref);
      if (!a.tau.allFinite()) throw std::runtime_error("non-finite torque");
      a.tau = a.tau.cwiseMax(-a.limits).cwiseMin(a.limits);
      if (a.has_output) {
        const double s = rate * dt;
        a.tau = a.tau_out + (a.tau - a.tau_out).cwiseMax(-s).cwiseMin(s);
      }
      a.tau_out = a.tau;
      a.has_output = true;
    }
    started = true;
  }
};

static std::vector<double> numbers(std::istringstream& in) {
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <model.txt> <dual_iiwa14_full_step.txt>\n", argv[0]);
    return 2;
  }
  std::ifstream file(argv[2]);
  if (!file) {
    std::fprintf(stderr, "cannot read %s\n", argv[2]);
    return 2;
  }
  Params head;
  std::vector<Params> arm_params;
  std::vector<Names> arm_names;
  std::vector<StepInput> steps;
  int n_arms = 0, n_steps = 0;
  std::string text, key;
  while (std::getline(file, text)) {
    std::istringstream in(text);
    in >> key;
    if (key == "arms") in >> n_arms;
    else if (key == "steps") in >> n_steps;
    else if (key == "arm") {
      arm_params.emplace_back();
      arm_names.emplace_back();
    } else if (key == "urdf" || key == "ee_frame" || key == "sensor_frame") {
      in >> arm_names.back()[key];
    } else if (key == "posture" && text.find("first_state") != std::string::npos) {
      arm_names.back()[key] = "first_state";
    } else if (key == "time") {
      steps.emplace_back();
      steps.back().time = numbers(in).at(0);
    } else if (!steps.empty()) {
      auto v = numbers(in);
      StepInput& s = steps.back();
      if (key == "desired") s.desired = Eigen::Map<Eigen::Matrix<double, 19, 1>>(v.data());
      else if (key == "q") s.q.push_back(vecx(v));
      else if (key == "dq") s.dq.push_back(vecx(v));
      else if (key == "wrench") s.wrench.push_back(Eigen::Map<Vec6>(v.data()));
      else if (key == "tau") s.tau_ref.push_back(vecx(v));
      else if (key == "diag_object") s.diag_object = Eigen::Map<Eigen::Matrix<double, 7, 1>>(v.data());
      else if (key == "diag_arm") s.diag_arm.push_back(Eigen::Map<Eigen::Matrix<double, 13, 1>>(v.data()));
    } else if (!arm_params.empty()) arm_params.back()[key] = numbers(in);
    else head[key] = numbers(in);
  }
  bool complete = true;
  for (const auto& s : steps)
    complete = complete && (int)s.q.size() == n_arms && (int)s.dq.size() == n_arms && (int)s.wrench.size() == n_arms &&
               (int)s.tau_ref.size() == n_arms && (int)s.diag_arm.size() == n_arms;
  if ((int)steps.size() != n_steps || (int)arm_params.size() != n_arms || n_arms < 2 || !complete) {
    std::fprintf(stderr, "bad scenario file: %zu steps, %zu arms\n", steps.size(), arm_params.size());
    return 1;
  }
  FullStep c;
  c.dt = head.at("dt").at(0);
  c.g = vec3(head.at("gravity"));
  c.m_e = head.at("object_mass").at(0);
  c.j_e = mat3(head.at("object_inertia"));
  const double alpha_p = head.at("alpha").at(0);
  c.alpha_eps = head.at("alpha").at(1);
  c.rate = head.at("torque_rate").at(0);
  const auto& val = head.at("validity");
  c.margin = val.at(0);
  c.vfactor = val.at(1);
  c.max_force = val.at(2);
  c.max_moment = val.at(3);
  c.object = Impedance(
      Zoh(Mat3::Identity() * alpha_p * c.m_e, mat3(head.at("object_damping_p")), mat3(head.at("object_stiffness_p")), c.dt),
      Zoh(c.j_e * c.alpha_eps, mat3(head.at("object_damping_eps")), mat3(head.at("object_stiffness_eps")), c.dt));
  const auto &ip = head.at("internal_p"), &ie = head.at("internal_eps");
  const Zoh zoh_ip(mat3(ip, 0), mat3(ip, 9), mat3(ip, 18), c.dt), zoh_ie(mat3(ie, 0), mat3(ie, 9), mat3(ie, 18), c.dt);
  const auto& gains = head.at("gains");
  c.arms.resize(n_arms);
  for (int k = 0; k < n_arms; ++k) {
    Arm& a = c.arms[k];
    const Params& p = arm_params[k];
    const Names& nm = arm_names[k];
    if (nm.at("urdf") != arm_names[0].at("urdf")) {
      std::fprintf(stderr, "every arm must use the URDF of the model file\n");
      return 2;
    }
    a.model.loadFromText(argv[1]);
    a.base_rot = pin::rpy::rpyToMatrix(p.at("base_rpy")[0], p.at("base_rpy")[1], p.at("base_rpy")[2]);
    a.base_pos = vec3(p.at("base_xyz"));
    a.base_quat = qfrom_matrix(a.base_rot);
    a.model.gravity.linear(a.base_rot.transpose() * c.g);
    const auto fid = a.model.getFrameId(nm.at("ee_frame"));
    const pin::Frame flange = a.model.frames[fid];
    const auto& gr = p.at("grasp_rpy");
    const pin::SE3 grasp(pin::rpy::rpyToMatrix(gr[0], gr[1], gr[2]), Vec3::Zero());
    a.control = a.model.addFrame(pin::Frame("control", flange.parentJoint, fid, flange.placement * grasp, pin::OP_FRAME));
    a.sensor = a.model.getFrameId(nm.at("sensor_frame"));
    a.data = pin::Data(a.model);
    const Mat3& rb = a.base_rot;
    a.kp = rb.transpose() * mat3(gains, 0) * rb;
    a.kv = rb.transpose() * mat3(gains, 9) * rb;
    a.kpo = rb.transpose() * mat3(gains, 18) * rb;
    a.kvo = rb.transpose() * mat3(gains, 27) * rb;
    a.stick = vec3(p.at("stick"));
    a.share = p.at("share").at(0);
    a.limits = vecx(p.at("torque_limits"));
    a.k0 = vecx(p.at("null_stiffness"));
    a.d0 = vecx(p.at("null_damping"));
    a.posture_from_first = nm.count("posture") > 0;
    if (!a.posture_from_first) a.posture = vecx(p.at("posture"));
    const auto& s = p.at("sensor");
    a.bias = Eigen::Map<const Vec6>(s.data());
    const double cutoff = s.at(6);
    a.gain = (cutoff > 0 && std::isfinite(cutoff)) ? -std::expm1(-2 * M_PI * cutoff * c.dt) : 1.0;
    a.negate = s.at(7) != 0;
    a.sigma_threshold = head.at("singularity").at(0);
    a.max_damping = head.at("singularity").at(1);
    a.internal = Impedance(zoh_ip, zoh_ie);
    a.lower = a.model.lowerPositionLimit;
    a.upper = a.model.upperPositionLimit;
    a.vmax = a.model.velocityLimit;
    const int nv = a.model.nv;
    a.jac = Mat6X::Zero(6, nv);
    a.y.resize(nv, 6);
    a.tau0.resize(nv);
    a.z.resize(nv);
    a.tau.resize(nv);
    a.tau_out = Eigen::VectorXd::Zero(nv);
    a.zero = Eigen::VectorXd::Zero(nv);
    a.llt = Eigen::LLT<Eigen::MatrixXd>(nv);
    if (a.posture_from_first) a.posture = Eigen::VectorXd::Zero(nv);
  }
  c.w_mat = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 6 * n_arms);
  c.w_pinv = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(6 * n_arms, 6);
  c.h = Eigen::VectorXd::Zero(6 * n_arms);
  c.h_int = Eigen::VectorXd::Zero(6 * n_arms);
  // cold run over the period: the torques against tandem's
  double worst = 0, scale = 0, worst_ref = 0, worst_h = 0;
  auto pose = [](const Motion& m) {
    Eigen::Matrix<double, 7, 1> x;
    x << m.pos, m.quat.w(), m.quat.vec();
    return x;
  };
  for (auto& s : steps) {
    c.step(s);
    worst_ref = std::max(worst_ref, (pose(c.obj_ref) - s.diag_object).cwiseAbs().maxCoeff());
    for (int k = 0; k < n_arms; ++k) {
      const Arm& a = c.arms[k];
      worst = std::max(worst, (a.tau_out - s.tau_ref[k]).cwiseAbs().maxCoeff());
      scale = std::max(scale, s.tau_ref[k].cwiseAbs().maxCoeff());
      worst_ref = std::max(worst_ref, (pose(a.kr) - s.diag_arm[k].head<7>()).cwiseAbs().maxCoeff());
      worst_h = std::max(worst_h, (c.h.segment<6>(6 * k) - s.diag_arm[k].tail<6>()).cwiseAbs().maxCoeff());
    }
  }
  std::printf("# pinocchio %s C++, %d samples x %d steps, ns per step: case median p99 min\n", PINOCCHIO_VERSION,
              SAMPLES, ITERS);
  std::printf("check max_abs_tau_diff %.3e max_abs_tau %.3e steps %zu max_abs_reference_diff %.3e max_abs_wrench_diff %.3e\n",
              worst, scale, steps.size(), worst_ref, worst_h);
  if (!(worst <= TOLERANCE)) {
    std::fprintf(stderr, "FAIL: |tau_peer - tau_tandem| = %.3e > %.0e N.m\n", worst, TOLERANCE);
    return 1;
  }
  using clock = std::chrono::steady_clock;
  size_t i = 0;
  auto one = [&] {
    c.step(steps[i]);
    for (auto& a : c.arms) keep(a.tau_out);
    i = (i + 1) % steps.size();
  };
#ifdef EIGEN_RUNTIME_NO_MALLOC
  // debug build (-DEIGEN_RUNTIME_NO_MALLOC, without -DNDEBUG): Eigen asserts on any heap allocation
  Eigen::internal::set_is_malloc_allowed(false);
#endif
  auto start = clock::now();
  while (clock::now() - start < std::chrono::milliseconds(50)) one();
  std::vector<double> per(SAMPLES);
  for (int s = 0; s < SAMPLES; ++s) {
    auto t = clock::now();
    for (int j = 0; j < ITERS; ++j) one();
    per[s] = std::chrono::duration<double, std::nano>(clock::now() - t).count() / ITERS;
  }
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(true);
#endif
  std::sort(per.begin(), per.end());
  std::printf("full_step/dual_iiwa14 %.1f %.1f %.1f\n", per[SAMPLES / 2], per[SAMPLES * 99 / 100], per[0]);
  return 0;
}
