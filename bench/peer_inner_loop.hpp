// The inner-loop torque both C++ Pinocchio peers share (bench/control_peer.cpp, the inner-loop
// step; bench/control_peer_full.cpp, the full step), on the factors the caller has computed:
// Y = L⁻¹ Jᵀ, Λ⁻¹ = Yᵀ Y, the σ_min estimate of J Jᵀ (Cholesky and warm-started inverse
// iteration: 12 iterations at the first step, then 2), λ² = λ²_max (1 − (σ/σ₀)²)² below σ₀,
// Λ⁻¹ + λ² I (λ²_max if that is not positive definite), τ₀ = K (q_d − q) − D q̇ and
// τ = Jᵀ (Λ (a − J̇q̇ − Yᵀ L⁻¹ τ₀) + h) + τ₀ + C q̇ + g.
#pragma once

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace peer {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Workspace and memory of one arm's inner loop (sized by the caller once: no allocation per step).
struct InnerLoop {
  Mat6X jac;                                   // J of the control frame, world-aligned, (6 x n)
  Eigen::Matrix<double, Eigen::Dynamic, 6> y;  // L⁻¹ Jᵀ, (n x 6)
  Eigen::VectorXd tau0, z, tau;                // (n)
  Eigen::LLT<Eigen::MatrixXd> llt;             // M = L Lᵀ
  Vec6 singular_vector = Vec6::Constant(1.0 / std::sqrt(6.0));
  bool warm = false;
  double sigma_threshold = 0, max_damping = 0;
};

// τ into il.tau; `llt` must hold the Cholesky factor of M(q) and `jac` the Jacobian.
inline void torque(InnerLoop& il, const Eigen::VectorXd& stiffness, const Eigen::VectorXd& damping,
                   const Eigen::VectorXd& posture, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                   const Vec6& a, const Vec6& bias, const Vec6& h, const Eigen::VectorXd& nle) {
  const auto& llt = il.llt;
  il.y = il.jac.transpose();
  llt.matrixL().solveInPlace(il.y);
  const Mat6 lambda_inv = il.y.transpose() * il.y;
  const Mat6 jjt = il.jac * il.jac.transpose();
  double sigma = 0;
  Eigen::LLT<Mat6> lj(jjt);
  if (lj.info() == Eigen::Success) {
    Vec6 v = il.singular_vector;
    const int iterations = il.warm ? 2 : 12;
    il.warm = true;
    for (int i = 0; i < iterations; ++i) {
      v = lj.solve(v);
      const double nv = v.norm();
      if (!(nv > 0 && std::isfinite(nv))) {
        v = Vec6::Constant(1.0 / std::sqrt(6.0));
        break;
      }
      v /= nv;
    }
    il.singular_vector = v;
    sigma = std::sqrt(std::max(0.0, v.dot(jjt * v)));
  }
  double lambda2 = 0;
  if (sigma < il.sigma_threshold) {
    const double u = 1 - (sigma / il.sigma_threshold) * (sigma / il.sigma_threshold);
    lambda2 = il.max_damping * u * u;
  }
  Eigen::LLT<Mat6> lc(lambda_inv + lambda2 * Mat6::Identity());
  if (lc.info() != Eigen::Success) lc.compute(lambda_inv + std::max(lambda2, il.max_damping) * Mat6::Identity());
  il.tau0 = stiffness.cwiseProduct(posture - q) - damping.cwiseProduct(dq);
  il.z = il.tau0;
  llt.matrixL().solveInPlace(il.z);
  const Vec6 f = lc.solve(a - bias - il.y.transpose() * il.z) + h;
  il.tau.noalias() = il.jac.transpose() * f;
  il.tau += il.tau0 + nle;
}

}  // namespace peer
