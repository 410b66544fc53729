#include "subtask/pseudo_inverse.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace subtask {

void compute_pseudo_inverse(const MatrixMN& J, const DampingParams& params, PseudoInverse& out) {
  const int m = static_cast<int>(J.rows());
  MatrixM A = J * J.transpose();
  // Singular values of J are the square roots of the eigenvalues of J J^T.
  const Eigen::SelfAdjointEigenSolver<MatrixM> eig(A, Eigen::EigenvaluesOnly);
  out.sigma_min = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
  out.det_JJt = std::max(eig.eigenvalues().prod(), 0.0);
  out.damped = out.sigma_min < params.sigma_threshold;
  out.lambda = 0.0;
  if (out.damped) {
    const double ratio = out.sigma_min / params.sigma_threshold;
    out.lambda = params.lambda_max * std::sqrt(1.0 - ratio * ratio);
    A.diagonal().array() += out.lambda * out.lambda;
  }
  // lambda > 0 keeps A positive definite even at sigma_min = 0.
  const Eigen::LLT<MatrixM> llt(A);
  out.A_inv = llt.solve(MatrixM::Identity(m, m));
  out.J_pinv = J.transpose() * out.A_inv;
}

void pseudo_inverse_derivative(const MatrixMN& J, const MatrixMN& Jdot, MatrixNM& Jdot_pinv) {
  const MatrixM A_inv = (J * J.transpose()).llt().solve(MatrixM::Identity(J.rows(), J.rows()));
  const MatrixM Adot = Jdot * J.transpose() + J * Jdot.transpose();
  Jdot_pinv = Jdot.transpose() * A_inv - J.transpose() * (A_inv * Adot * A_inv);
}

}  // namespace subtask
