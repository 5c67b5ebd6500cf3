// The C++ Pinocchio peer of the dual-iiwa14 inner-loop step of benches/control.rs
// (`inner_loop/dual_iiwa14`, see benches/support/dump.rs), written from the equations as a
// Pinocchio user would: per arm, forward kinematics with velocities at q̈ = 0, the control
// frame's world-aligned Jacobian, twist and classical acceleration (J̇q̇), CRBA, nonlinear
// effects, Eigen Cholesky of M, Y = L⁻¹ Jᵀ, Λ⁻¹ = Yᵀ Y, the σ_min estimate of J Jᵀ (Cholesky and
// warm-started inverse iteration, 12 iterations at the first step then 2, as tandem), damped
// Λ⁻¹ + λ² I, the posture torque τ₀ = K (q_d − q) − D q̇ and
// τ = Jᵀ (Λ (a − J̇q̇ − Yᵀ L⁻¹ τ₀) + h) + τ₀ + C q̇ + g.
//
// Usage: control_peer <iiwa14.pin.txt> <dual_iiwa14_inner_loop.txt>: the model Pinocchio's URDF
// parser built from models/iiwa14.urdf (saved by pin.Model.saveToText) and the scenario dumped by
// `cargo bench --bench control -- --dump DIR` (inputs and tandem's torques). Runs the period once
// from a cold start, prints the worst |τ_peer − τ_tandem|, then times the step with the protocol
// of `--table` (50 ms warm-up, SAMPLES samples of ITERS consecutive steps, ns per step: median,
// p99, min). Compiled by scripts/bench-control with -O3, no -march=native (as the Rust crate).

#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/serialization.hpp>

#include <Eigen/Cholesky>

#include "peer_inner_loop.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

static constexpr int SAMPLES = 1001;
static constexpr int ITERS = 100;

template <class T> inline __attribute__((always_inline)) void keep(T& value) {
  asm volatile("" : "+r,m"(value) : : "memory");
}

// the inner-loop workspace and memory (jac, y, tau0, z, tau, llt, σ_min warm start) come from
// peer::InnerLoop
struct Arm : peer::InnerLoop {
  pin::Model model;
  pin::Data data;
  pin::FrameIndex frame;
  Eigen::VectorXd stiffness, damping, posture;
  Eigen::VectorXd zero;  // q̈ = 0 for the kinematics pass
};

struct StepInput {
  Eigen::VectorXd q, dq, tau_ref;
  Vec6 a, h;
};

static std::vector<double> numbers(std::istringstream& in) {
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

static Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size());
}

// one inner-loop step of one arm
static void step(Arm& arm, const StepInput& in) {
  auto& m = arm.model;
  auto& d = arm.data;
  pin::forwardKinematics(m, d, in.q, in.dq, arm.zero);
  pin::computeJointJacobians(m, d);
  pin::updateFramePlacement(m, d, arm.frame);
  pin::getFrameJacobian(m, d, arm.frame, pin::LOCAL_WORLD_ALIGNED, arm.jac);
  const pin::Motion twist = pin::getFrameVelocity(m, d, arm.frame, pin::LOCAL_WORLD_ALIGNED);
  keep(const_cast<pin::Motion&>(twist));
  const pin::Motion acc = pin::getFrameClassicalAcceleration(m, d, arm.frame, pin::LOCAL_WORLD_ALIGNED);
  Vec6 bias;
  bias << acc.linear(), acc.angular();
  pin::crba(m, d, in.q, pin::Convention::WORLD);
  d.M.triangularView<Eigen::StrictlyLower>() = d.M.transpose().triangularView<Eigen::StrictlyLower>();
  pin::nonLinearEffects(m, d, in.q, in.dq);
  arm.llt.compute(d.M);
  peer::torque(arm, arm.stiffness, arm.damping, arm.posture, in.q, in.dq, in.a, bias, in.h, d.nle);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <model.txt> <dual_iiwa14_inner_loop.txt>\n", argv[0]);
    return 2;
  }
  std::ifstream file(argv[2]);
  std::string text, key;
  std::vector<Arm> arms;
  std::vector<std::vector<StepInput>> steps;  // [step][arm]
  int n_arms = 0, n_steps = 0, arm_k = -1, in_arm = 0;
  StepInput cur;
  while (std::getline(file, text)) {
    std::istringstream in(text);
    in >> key;
    if (key == "arms") in >> n_arms;
    else if (key == "steps") in >> n_steps;
    else if (key == "nv") {
      arms.emplace_back();
      ++arm_k;
      arms[arm_k].model.loadFromText(argv[1]);
    } else if (key == "flange") {
      std::string flange;
      in >> flange;
      Arm& a = arms[arm_k];
      auto fid = a.model.getFrameId(flange);
      const pin::Frame& f = a.model.frames[fid];
      (void)f;
      a.frame = fid;  // placement added at "placement"
    } else if (key == "gravity") {
      auto g = numbers(in);
      arms[arm_k].model.gravity.linear() << g[0], g[1], g[2];
    } else if (key == "placement") {
      auto p = numbers(in);
      Arm& a = arms[arm_k];
      Eigen::Matrix3d r;
      r << p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8];
      const pin::Frame flange = a.model.frames[a.frame];
      const pin::SE3 x(r, Eigen::Vector3d(p[9], p[10], p[11]));
      a.frame = a.model.addFrame(pin::Frame("control", flange.parentJoint, a.frame, flange.placement * x, pin::OP_FRAME));
    } else if (key == "stiffness") arms[arm_k].stiffness = vec(numbers(in));
    else if (key == "damping") arms[arm_k].damping = vec(numbers(in));
    else if (key == "posture") arms[arm_k].posture = vec(numbers(in));
    else if (key == "singularity") {
      auto s = numbers(in);
      arms[arm_k].sigma_threshold = s[0];
      arms[arm_k].max_damping = s[1];
    } else if (key == "q") cur.q = vec(numbers(in));
    else if (key == "dq") cur.dq = vec(numbers(in));
    else if (key == "a") cur.a = vec(numbers(in));
    else if (key == "h") cur.h = vec(numbers(in));
    else if (key == "tau") {
      cur.tau_ref = vec(numbers(in));
      if (in_arm == 0) steps.emplace_back();
      steps.back().push_back(cur);
      in_arm = (in_arm + 1) % n_arms;
    }
  }
  if ((int)steps.size() != n_steps || (int)arms.size() != n_arms) {
    std::fprintf(stderr, "bad scenario file: %zu steps, %zu arms\n", steps.size(), arms.size());
    return 1;
  }
  for (auto& a : arms) {
    a.data = pin::Data(a.model);
    const int n = a.model.nv;
    a.jac = Mat6X::Zero(6, n);
    a.y.resize(n, 6);
    a.tau0.resize(n);
    a.z.resize(n);
    a.tau.resize(n);
    a.zero = Eigen::VectorXd::Zero(n);
    a.llt = Eigen::LLT<Eigen::MatrixXd>(n);
  }
  // cold run over the period: the torques against tandem's
  double worst = 0, scale = 0;
  for (auto& s : steps)
    for (int k = 0; k < n_arms; ++k) {
      step(arms[k], s[k]);
      worst = std::max(worst, (arms[k].tau - s[k].tau_ref).cwiseAbs().maxCoeff());
      scale = std::max(scale, s[k].tau_ref.cwiseAbs().maxCoeff());
    }
  std::printf("# pinocchio %s C++, %d samples x %d steps, ns per step: case median p99 min\n", PINOCCHIO_VERSION,
              SAMPLES, ITERS);
  std::printf("check max_abs_tau_diff %.3e max_abs_tau %.3e\n", worst, scale);
  using clock = std::chrono::steady_clock;
  size_t i = 0;
  auto one = [&] {
    auto& s = steps[i];
    for (int k = 0; k < n_arms; ++k) {
      step(arms[k], s[k]);
      keep(arms[k].tau);
    }
    i = (i + 1) % steps.size();
  };
  auto start = clock::now();
  while (clock::now() - start < std::chrono::milliseconds(50)) one();
  std::vector<double> per(SAMPLES);
  for (int s = 0; s < SAMPLES; ++s) {
    auto t = clock::now();
    for (int j = 0; j < ITERS; ++j) one();
    per[s] = std::chrono::duration<double, std::nano>(clock::now() - t).count() / ITERS;
  }
  std::sort(per.begin(), per.end());
  std::printf("inner_loop/dual_iiwa14 %.1f %.1f %.1f\n", per[SAMPLES / 2], per[SAMPLES * 99 / 100], per[0]);
  return 0;
}
