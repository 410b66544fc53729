// A second implementation of Eq. 9 and Eq. 14, written for clarity, not speed, to check the
// controller against. It shares nothing with the controller but the RobotModel: its own forward
// kinematics and Jacobian (z_i x (p_E - o_i)), the textbook Jacobian derivative
// dJ_i/dq_k = z_k x J_i (k <= i), z_i x J_k (k > i), explicit inverses, J+ and d/dt J+ as
// written in the paper, and Simbody's M, G and C qd.
//
//   tau       = M { J+ (xdd_d + kv ed + kp e - Jdot qd) + thetaN_dd } + N            (Eq. 9)
//   eN_dot    = (I - J+ J) g - thetaN_dot,  thetaN_dot = (I - J+ J) qd             (Eq. 13, 4)
//   thetaN_dd = (I - J+ J) gdot - (J+ Jdot J+ + Jdot+) J g + K_N eN_dot           (Eq. 14)
//
// Two documented departures of the project's controller are mirrored on purpose: the K_N term
// is projected, P K_N eN_dot (equal to the paper's for K_N = k I), and below the damping
// threshold J# = J^T (J J^T + lambda^2 I)^-1 replaces J+, with the Jdot term written as
// P Jdot^T (J J^T + lambda^2 I)^-1 J g (the paper's form for lambda = 0).
#pragma once

#include <string>

#include "subtask/simbody/simbody_arm.hpp"
#include "subtask/pseudo_inverse.hpp"

namespace subtask::reference {

struct Gains {
  double kp = 100.0, kv = 100.0;  // [1/s^2], [1/s]
  VectorN K_N;                    // diagonal [1/s]
  double k_manipulability = 50.0;
  double k_joint_limits = 1.0;
  bool coriolis = false;
  DampingParams damping;
};

// Every term of one update, each in joint space.
struct Terms {
  Vector3 e, ed;          // [m], [m/s]
  VectorN eN_dot;         // [rad/s]
  VectorN g, gdot;        // the subtask's field [rad/s] and its rate [rad/s^2]
  VectorN qdd_task;       // J+ (xdd_d + kv ed + kp e - Jdot qd) [rad/s^2]
  VectorN P_gdot;         // (I - J+ J) gdot
  VectorN jdot_term;      // (J+ Jdot J+ + Jdot+) J g, subtracted
  VectorN kn_term;        // P K_N eN_dot
  VectorN thetaN_dd;      // [rad/s^2]
  Eigen::MatrixXd M;      // Simbody's mass matrix [kg m^2]
  VectorN N;              // G (+ C qd) [N m]
  VectorN tau;            // [N m]
  double manipulability = 0.0;  // sqrt(det(J J^T))
  double sigma_min = 0.0;       // from an SVD of J
  double lambda = 0.0;          // damping factor used
  bool damped = false;
};

class ReferenceController {
 public:
  explicit ReferenceController(const RobotModel& model) : model_(model), simbody_(model) {}

  Terms update(const std::string& subtask, const Gains& gains, const VectorN& q, const VectorN& qd,
               const Vector3& x_d, const Vector3& xd_d, const Vector3& xdd_d);

  // Position of E and the 3 x n position Jacobian, from the model alone.
  Vector3 position(const VectorN& q) const;
  Eigen::MatrixXd jacobian(const VectorN& q) const;
  // d/dt J along qd, from the textbook Jacobian derivative.
  Eigen::MatrixXd jacobian_dot(const VectorN& q, const VectorN& qd) const;
  // k grad det(J J^T), from Jacobi's formula and the textbook Jacobian derivative.
  Eigen::VectorXd manipulability_gradient(const VectorN& q, double k) const;

 private:
  struct Frames;
  Frames frames(const VectorN& q) const;
  Eigen::MatrixXd jacobian_derivative(const Frames& f, int k) const;  // dJ / dq_k

  const RobotModel& model_;
  simbody::SimbodyArm simbody_;
};

}  // namespace subtask::reference
