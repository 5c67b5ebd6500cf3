// The fair peer of benches/dynamics.rs: the same kernels on the same URDF and state, timed with
// the same protocol (50 ms warm-up, SAMPLES samples of ITERS calls, median and minimum ns per
// call), using Pinocchio's C++ templates compiled into this file with the same optimisation level
// as the Rust crate (-O3, baseline x86-64: no -march=native on either side).
//
// Build and run: scripts/bench-dynamics (compiles against the headers and libraries of the `pin`
// wheel, Eigen from Debian's libeigen3-dev). Usage: pinocchio_peer <model.txt>, the model that
// Pinocchio's own URDF parser built from models/iiwa14.urdf, saved by `pin.Model.saveToText`
// (the wheel ships the urdfdom libraries but not the urdfdom_headers that the C++ parser needs).
//
// Output: "check_tau ..." (RNEA at the benchmark state, compared with tandem's by the script so
// that a broken build cannot pass unnoticed) then "kernel median min" lines.

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/cholesky.hpp>
#include <pinocchio/algorithm/compute-all-terms.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/serialization.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace pin = pinocchio;

static constexpr int SAMPLES = 1001;
static constexpr int ITERS = 100;

// Keeps the compiler from discarding or hoisting work (as Rust's black_box).
template <class T> inline __attribute__((always_inline)) void keep(T const& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}
template <class T> inline __attribute__((always_inline)) void keep(T& value) {
  asm volatile("" : "+r,m"(value) : : "memory");
}

template <class F> static void time_kernel(const char* name, F&& kernel) {
  using clock = std::chrono::steady_clock;
  auto start = clock::now();
  while (clock::now() - start < std::chrono::milliseconds(50))
    for (int i = 0; i < 100; ++i) kernel();
  std::vector<double> per_call(SAMPLES);
  for (int s = 0; s < SAMPLES; ++s) {
    auto t = clock::now();
    for (int i = 0; i < ITERS; ++i) kernel();
    per_call[s] = std::chrono::duration<double, std::nano>(clock::now() - t).count() / ITERS;
  }
  std::sort(per_call.begin(), per_call.end());
  std::printf("%s %.2f %.2f\n", name, per_call[SAMPLES / 2], per_call[0]);
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <model.txt>\n", argv[0]);
    return 2;
  }
  pin::Model model;
  model.loadFromText(argv[1]);
  pin::Data data(model);
  const auto fid = model.getFrameId("iiwa_link_ee");
  Eigen::VectorXd q(7), v(7), a(7);
  q << 0.3, -0.5, 0.8, -1.2, 0.4, 0.9, -0.6;
  v << 0.5, -0.4, 0.3, -0.2, 0.6, -0.7, 0.8;
  a << 1.0, -1.0, 0.5, -0.5, 2.0, -2.0, 0.3;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd tau = pin::rnea(model, data, q, v, a);
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 7);
  Eigen::VectorXd rhs(7);
  pin::crba(model, data, q, pin::Convention::WORLD);

  std::printf("# pinocchio %s, %d samples x %d calls, ns per call: kernel median min\n", PINOCCHIO_VERSION, SAMPLES, ITERS);
  std::printf("check_tau");
  for (int i = 0; i < 7; ++i) std::printf(" %.12e", tau[i]);
  std::printf("\n");

  // joint placements + the flange frame (tandem's fk also places all 10 link frames)
  time_kernel("fk", [&] {
    keep(q);
    pin::forwardKinematics(model, data, q);
    pin::updateFramePlacement(model, data, fid);
    keep(data.oMf[fid]);
  });
  // FK + 6 x 7 frame Jacobian in world-aligned axes
  time_kernel("jacobian", [&] {
    keep(q);
    pin::computeFrameJacobian(model, data, q, fid, pin::LOCAL_WORLD_ALIGNED, jac);
    keep(jac);
  });
  // FK with velocities and q̈ = 0, then the classical acceleration of the flange
  time_kernel("jdotqdot", [&] {
    keep(q);
    keep(v);
    pin::forwardKinematics(model, data, q, v, zero);
    auto acc = pin::getFrameClassicalAcceleration(model, data, fid, pin::LOCAL_WORLD_ALIGNED);
    keep(acc);
  });
  time_kernel("rnea", [&] {
    keep(q);
    keep(v);
    keep(a);
    keep(pin::rnea(model, data, q, v, a));
  });
  // both conventions are timed; the table uses the faster one (upper triangle only, as Pinocchio fills it)
  time_kernel("crba_local", [&] {
    keep(q);
    keep(pin::crba(model, data, q, pin::Convention::LOCAL));
  });
  time_kernel("crba", [&] {
    keep(q);
    keep(pin::crba(model, data, q, pin::Convention::WORLD));
  });
  // sparse (tree-aware) M = Uᵀ D U and one solve, M computed beforehand
  time_kernel("cholesky", [&] {
    pin::cholesky::decompose(model, data);
    rhs = tau;
    keep(rhs);
    pin::cholesky::solve(model, data, rhs);
    keep(rhs);
  });
  time_kernel("nle", [&] {
    keep(q);
    keep(v);
    keep(pin::nonLinearEffects(model, data, q, v));
  });
  time_kernel("gravity", [&] {
    keep(q);
    keep(pin::computeGeneralizedGravity(model, data, q));
  });
  // same outputs as tandem's compute_all_terms (M, C q̇ + g, g); Pinocchio has no fused call
  // limited to these
  time_kernel("all_terms", [&] {
    keep(q);
    keep(v);
    pin::crba(model, data, q, pin::Convention::WORLD);
    pin::nonLinearEffects(model, data, q, v);
    pin::computeGeneralizedGravity(model, data, q);
    keep(data.M);
    keep(data.nle);
    keep(data.g);
  });
  // Pinocchio's fused call: also all joint Jacobians, CoM and its Jacobian, centroidal map, energies
  time_kernel("compute_all_terms", [&] {
    keep(q);
    keep(v);
    pin::computeAllTerms(model, data, q, v);
    keep(data.M);
  });
  time_kernel("forward_dynamics", [&] {
    keep(q);
    keep(v);
    keep(tau);
    keep(pin::aba(model, data, q, v, tau));
  });
  time_kernel("forward_dynamics_crba", [&] {
    keep(q);
    keep(v);
    pin::crba(model, data, q, pin::Convention::WORLD);
    pin::nonLinearEffects(model, data, q, v);
    pin::cholesky::decompose(model, data);
    rhs = tau - data.nle;
    pin::cholesky::solve(model, data, rhs);
    keep(rhs);
  });
  // a controller step: FK + velocities, J and J̇q̇ of the flange, C q̇ + g, M
  time_kernel("control_step", [&] {
    keep(q);
    keep(v);
    pin::forwardKinematics(model, data, q, v, zero);
    auto acc = pin::getFrameClassicalAcceleration(model, data, fid, pin::LOCAL_WORLD_ALIGNED);
    pin::computeJointJacobians(model, data);
    pin::updateFramePlacement(model, data, fid);
    pin::getFrameJacobian(model, data, fid, pin::LOCAL_WORLD_ALIGNED, jac);
    pin::nonLinearEffects(model, data, q, v);
    pin::crba(model, data, q, pin::Convention::WORLD);
    keep(acc);
    keep(jac);
    keep(data.nle);
    keep(data.M);
  });
  return 0;
}
