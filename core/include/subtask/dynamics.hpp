// Rigid-body dynamics of the chain: M(q) (composite rigid body algorithm), inverse dynamics
// (recursive Newton-Euler), gravity torques G(q) and Coriolis/centrifugal torques C(q, qd) qd,
// so that  M qdd + C qd + G = tau.
//
// Spatial vectors are expressed in B about B's origin (angular part first), so the spatial
// inertia of a subtree is the plain sum of its bodies' inertias.
#pragma once

#include <array>

#include "subtask/kinematics.hpp"

namespace subtask {

// Spatial inertia about B's origin: mass m [kg], first moment h = m p_BC [kg m], rotational
// inertia about the origin I_O [kg m^2], all in B.
struct SpatialInertia {
  double m = 0.0;
  Vector3 h = Vector3::Zero();
  Matrix3 I_O = Matrix3::Zero();
};

// Workspace for the dynamics functions; update() it after update_kinematics() at the same q.
class Dynamics {
 public:
  // Each body's spatial inertia at the current configuration.
  void update(const RobotModel& model, const Kinematics& kin);

  // Joint-space mass matrix M(q), n x n [kg m^2].
  void mass_matrix(const Kinematics& kin, MatrixN& M);
  // Gravity torques G(q) for gravity g_B [m/s^2] [N m].
  void gravity_torques(const Kinematics& kin, const Vector3& g_B, VectorN& G);
  // C(q, qd) qd [N m]; kin must hold velocity kinematics at the same qd.
  void coriolis_torques(const Kinematics& kin, VectorN& Cqd);
  // tau = M qdd + C qd + G [N m]; kin must hold velocity kinematics at qd.
  void inverse_dynamics(const Kinematics& kin, const VectorN& qdd, const Vector3& g_B,
                        VectorN& tau);

 private:
  // Recursive Newton-Euler; qdd == nullptr means zero accelerations.
  void rnea(const Kinematics& kin, const VectorN* qdd, const Vector3& g_B, VectorN& tau);
  void accumulate_composites();

  int dof_ = 0;
  std::array<SpatialInertia, kMaxJoints> body_;
  std::array<SpatialInertia, kMaxJoints> composite_;  // body i and everything outboard
  std::array<Vector6, kMaxJoints> force_;              // RNEA scratch
};

}  // namespace subtask
