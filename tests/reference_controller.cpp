#include "reference_controller.hpp"

#include <Eigen/Dense>
#include <stdexcept>
#include <vector>

namespace subtask::reference {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct ReferenceController::Frames {
  std::vector<Vector3> o, z;  // joint origins and axes in B
  Vector3 p_E;
};

ReferenceController::Frames ReferenceController::frames(const VectorN& q) const {
  Frames f;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < model_.dof; ++i) {
    const JointModel& j = model_.joint(i);
    Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();
    fixed.linear() = j.R_PJ;
    fixed.translation() = j.p_PJ;
    T = T * fixed;
    f.o.push_back(T.translation());
    f.z.push_back(T.linear() * j.axis);
    T = T * Eigen::AngleAxisd(q[i], j.axis);
  }
  f.p_E = T * model_.p_JE;
  return f;
}

Vector3 ReferenceController::position(const VectorN& q) const { return frames(q).p_E; }

MatrixXd ReferenceController::jacobian(const VectorN& q) const {
  const Frames f = frames(q);
  MatrixXd J(3, model_.dof);
  for (int i = 0; i < model_.dof; ++i) J.col(i) = f.z[i].cross(f.p_E - f.o[i]);
  return J;
}

MatrixXd ReferenceController::jacobian_derivative(const Frames& f, int k) const {
  MatrixXd dJ(3, model_.dof);
  for (int i = 0; i < model_.dof; ++i) {
    const Vector3 J_i = f.z[i].cross(f.p_E - f.o[i]);
    const Vector3 J_k = f.z[k].cross(f.p_E - f.o[k]);
    dJ.col(i) = k <= i ? Vector3(f.z[k].cross(J_i)) : Vector3(f.z[i].cross(J_k));
  }
  return dJ;
}

MatrixXd ReferenceController::jacobian_dot(const VectorN& q, const VectorN& qd) const {
  const Frames f = frames(q);
  MatrixXd Jdot = MatrixXd::Zero(3, model_.dof);
  for (int k = 0; k < model_.dof; ++k) Jdot += jacobian_derivative(f, k) * qd[k];
  return Jdot;
}

VectorXd ReferenceController::manipulability_gradient(const VectorN& q, double k) const {
  // d det(A) / dq_j = det(A) tr(A^-1 dA/dq_j), A = J J^T.
  const Frames f = frames(q);
  const MatrixXd J = jacobian(q);
  const MatrixXd A = J * J.transpose();
  const MatrixXd A_inv = A.inverse();
  VectorXd grad(model_.dof);
  for (int j = 0; j < model_.dof; ++j) {
    const MatrixXd dJ = jacobian_derivative(f, j);
    grad[j] = A.determinant() * (A_inv * (dJ * J.transpose() + J * dJ.transpose())).trace();
  }
  return k * grad;
}

Terms ReferenceController::update(const std::string& subtask, const Gains& gains, const VectorN& q,
                                  const VectorN& qd, const Vector3& x_d, const Vector3& xd_d,
                                  const Vector3& xdd_d) {
  const int n = model_.dof;
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd J = jacobian(q);
  const MatrixXd Jdot = jacobian_dot(q, qd);
  const Eigen::JacobiSVD<MatrixXd> svd(J);
  Terms t;
  t.sigma_min = svd.singularValues()[2];
  t.manipulability = std::sqrt((J * J.transpose()).determinant());

  // Nakamura's variable damping below the threshold.
  t.damped = t.sigma_min < gains.damping.sigma_threshold;
  const double r = t.sigma_min / gains.damping.sigma_threshold;
  t.lambda = t.damped ? gains.damping.lambda_max * std::sqrt(1.0 - r * r) : 0.0;
  const MatrixXd A_inv = (J * J.transpose() + t.lambda * t.lambda * MatrixXd::Identity(3, 3)).inverse();
  const MatrixXd J_pinv = J.transpose() * A_inv;
  const MatrixXd P = I - J_pinv * J;

  // Main task (Eq. 9).
  t.e = x_d - position(q);
  t.ed = xd_d - J * qd;
  t.qdd_task = J_pinv * (xdd_d + gains.kv * t.ed + gains.kp * t.e - Jdot * qd);

  // The subtask's field g and its rate.
  VectorXd g = VectorXd::Zero(n), gdot = VectorXd::Zero(n);
  if (subtask == "manipulability") {
    g = manipulability_gradient(q, gains.k_manipulability);
    // g depends on q only: gdot = dg/dq qd, by a Richardson-extrapolated central difference.
    const auto central = [&](double h) {
      return VectorXd((manipulability_gradient(q + h * qd, gains.k_manipulability) -
                       manipulability_gradient(q - h * qd, gains.k_manipulability)) / (2 * h));
    };
    const double h = 1e-3;
    gdot = (4.0 * central(h / 2) - central(h)) / 3.0;
  } else if (subtask == "joint_limits") {
    // f = -k/(2n) sum ((q_i - mid_i) / range_i)^2.
    for (int i = 0; i < n; ++i) {
      const JointLimits& l = model_.joint(i).limits;
      const double range = l.upper - l.lower;
      g[i] = -gains.k_joint_limits / n * (q[i] - (l.upper + l.lower) / 2) / (range * range);
      gdot[i] = -gains.k_joint_limits / n * qd[i] / (range * range);
    }
  } else if (subtask != "none" && subtask != "min_motion") {
    throw std::invalid_argument("reference: unknown subtask " + subtask);
  }
  t.g = g;
  t.gdot = gdot;

  // Subtask (Eq. 13-14).
  const VectorXd thetaN_dot = P * qd;
  t.eN_dot = P * g - thetaN_dot;
  MatrixXd jdot_factor;  // (J+ Jdot J+ + Jdot+), or its damped stand-in
  if (t.damped) {
    jdot_factor = P * Jdot.transpose() * A_inv;
  } else {
    const MatrixXd Jdot_pinv = Jdot.transpose() * A_inv -
                               J.transpose() * A_inv * (Jdot * J.transpose() + J * Jdot.transpose()) * A_inv;
    jdot_factor = J_pinv * Jdot * J_pinv + Jdot_pinv;
  }
  t.P_gdot = P * gdot;
  t.jdot_term = jdot_factor * J * g;
  t.kn_term = P * gains.K_N.asDiagonal() * t.eN_dot;
  if (subtask == "none") {
    t.P_gdot.setZero(n);
    t.jdot_term.setZero(n);
    t.kn_term.setZero(n);
  }
  t.thetaN_dd = t.P_gdot - t.jdot_term + t.kn_term;

  t.M = simbody_.mass_matrix(q);
  t.N = simbody_.gravity_torques(q);
  if (gains.coriolis) t.N += simbody_.coriolis_torques(q, qd);
  t.tau = t.M * (t.qdd_task + t.thetaN_dd) + t.N;
  return t;
}

}  // namespace subtask::reference
