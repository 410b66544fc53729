#include "subtask/manipulability.hpp"

#include <Eigen/Cholesky>

namespace subtask {

// With A = J J^T, B = A^-1 J:  dw/dq_k = 2 w <B, dJ/dq_k>  (Jacobi's formula, <.,.> Frobenius),
// and d/dt of it follows from wdot = 2 w <B, Jdot> and Bdot = A^-1 (Jdot - Adot B).
void compute_manipulability(const Kinematics& kin, const JacobianHessian& hessian, TaskRows rows,
                            bool with_time_derivative, Manipulability& out) {
  const int n = kin.dof;
  const int m = rows.count;
  out.gradient.setZero(n);
  out.gradient_dot.setZero(with_time_derivative ? n : 0);

  const auto J = kin.J_BE.middleRows(rows.first, m);
  const MatrixM A = J * J.transpose();
  const Eigen::LLT<MatrixM> llt(A);
  out.valid = llt.info() == Eigen::Success;
  if (!out.valid) {
    out.det = 0.0;
    out.measure = 0.0;
    return;
  }
  const auto& L = llt.matrixL();
  double sqrt_det = 1.0;
  for (int r = 0; r < m; ++r) sqrt_det *= L(r, r);
  const double w = sqrt_det * sqrt_det;
  out.det = w;
  out.measure = sqrt_det;

  const MatrixMN B = llt.solve(J);
  for (int k = 0; k < n; ++k) {
    const auto H = hessian.dJ_dq[static_cast<std::size_t>(k)].middleRows(rows.first, m);
    out.gradient[k] = 2.0 * w * B.cwiseProduct(H).sum();
  }
  if (!with_time_derivative) return;

  const auto Jdot = kin.Jdot_BE.middleRows(rows.first, m);
  const double wdot = 2.0 * w * B.cwiseProduct(Jdot).sum();
  const MatrixM Adot = Jdot * J.transpose() + J * Jdot.transpose();
  const MatrixMN Bdot = llt.solve(Jdot - Adot * B);
  for (int k = 0; k < n; ++k) {
    const auto idx = static_cast<std::size_t>(k);
    const auto H = hessian.dJ_dq[idx].middleRows(rows.first, m);
    const auto Hdot = hessian.dJ_dq_dot[idx].middleRows(rows.first, m);
    out.gradient_dot[k] = 2.0 * wdot * B.cwiseProduct(H).sum() +
                          2.0 * w * (Bdot.cwiseProduct(H).sum() + B.cwiseProduct(Hdot).sum());
  }
}

}  // namespace subtask
