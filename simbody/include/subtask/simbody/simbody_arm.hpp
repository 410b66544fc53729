// The arm as a Simbody MultibodySystem built from a RobotModel: pin joints, the model's mass
// properties and gravity. It is the independent reference the core's dynamics are checked
// against, and the engine of the simulated plant.
//
// Simbody's headers stay inside the implementation (Debian's Simbody was built without NDEBUG,
// and its headers crash realizeTopology() when NDEBUG is defined), so users of this header need
// no Simbody flags.
#pragma once

#include <memory>

#include "subtask/robot_model.hpp"

namespace subtask::simbody {

// 3 x n position Jacobian of E in B.
using Matrix3N = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints>;

class SimbodyArm {
 public:
  explicit SimbodyArm(const RobotModel& model);
  ~SimbodyArm();
  SimbodyArm(const SimbodyArm&) = delete;
  SimbodyArm& operator=(const SimbodyArm&) = delete;

  int dof() const;

  // Simbody's own answers at (q [rad], qd [rad/s]); these allocate (reference use only).
  MatrixN mass_matrix(const VectorN& q);                         // M(q) [kg m^2]
  VectorN gravity_torques(const VectorN& q);                     // G(q) [N m]
  VectorN coriolis_torques(const VectorN& q, const VectorN& qd); // C(q, qd) qd [N m]
  Vector3 end_effector_position(const VectorN& q);               // p_BE [m]
  Matrix3N end_effector_jacobian(const VectorN& q);              // d p_BE / dq [m/rad]
  Vector3 end_effector_bias(const VectorN& q, const VectorN& qd);  // Jdot qd of p_BE [m/s^2]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace subtask::simbody
