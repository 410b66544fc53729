// Immutable description of a serial chain of revolute joints: geometry, limits, inertia.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "subtask/types.hpp"

namespace subtask {

// A model that cannot be built: the message names the source and the problem.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JointLimits {
  double lower = 0.0;     // [rad]
  double upper = 0.0;     // [rad]
  double velocity = 0.0;  // |qd| bound [rad/s]
  double effort = 0.0;    // |tau| bound [N m]
};

// Mass properties of the rigid body that joint i moves, in frame Ji.
struct BodyInertia {
  double mass = 0.0;                          // [kg]
  Vector3 p_JC = Vector3::Zero();             // centre of mass in Ji [m]
  Matrix3 I_C = Matrix3::Zero();              // rotational inertia about C, axes of Ji [kg m^2]
};

// Joint i: T_B,Ji = T_B,J(i-1) * [R_PJ, p_PJ] * Rot(axis, q_i), with J0 = B.
struct JointModel {
  std::string name;
  std::string link;                    // the URDF link whose frame Ji is (the joint's child)
  Matrix3 R_PJ = Matrix3::Identity();  // orientation of Ji (q_i = 0) in the previous joint frame
  Vector3 p_PJ = Vector3::Zero();      // origin of Ji in the previous joint frame [m]
  Vector3 axis = Vector3::UnitZ();     // unit rotation axis in Ji
  JointLimits limits;
  BodyInertia body;  // the body moved by this joint (fixed children merged in)
};

struct RobotModel {
  std::string name;
  std::string base_link;  // frame B
  std::string tip_link;   // the link whose frame, with the tool offset, is E
  int dof = 0;
  std::array<JointModel, kMaxJoints> joints;
  Matrix3 R_JE = Matrix3::Identity();  // E in the last joint frame (tip link and tool offset)
  Vector3 p_JE = Vector3::Zero();      // [m]
  Vector3 gravity_B = Vector3(0.0, 0.0, -9.81);  // gravitational acceleration in B [m/s^2]

  const JointModel& joint(int i) const { return joints[static_cast<std::size_t>(i)]; }
};

}  // namespace subtask
