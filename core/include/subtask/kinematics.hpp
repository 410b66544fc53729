// Forward kinematics, the geometric Jacobian J_BE, its time derivative, and its derivative with
// respect to q (the "Jacobian Hessian") with that tensor's time derivative.
//
// Everything is expressed in B. Joint i has unit axis z_i and origin o_i in B; its spatial motion
// axis about B's origin is S_i = (z_i, s_i) with s_i = o_i x z_i. Then column i of J_BE is
// (z_i x (p_BE - o_i), z_i) = (s_i + z_i x p_BE, z_i), and with the body velocities V_i,
// dS_i/dt = V_i x S_i and dS_i/dq_k = S_k x S_i (k < i), which gives every derivative below
// in closed form.
#pragma once

#include <array>

#include "subtask/robot_model.hpp"

namespace subtask {

// Kinematic state of the chain at (q, qd): a workspace filled by the functions below.
struct Kinematics {
  int dof = 0;
  std::array<Matrix3, kMaxJoints> R_BJ;  // orientation of joint frame Ji in B
  std::array<Vector3, kMaxJoints> o_B;   // origin of Ji in B [m]
  std::array<Vector3, kMaxJoints> z_B;   // axis of joint i in B (unit)
  std::array<Vector3, kMaxJoints> s_B;   // o_i x z_i [m]
  Matrix3 R_BE = Matrix3::Identity();
  Vector3 p_BE = Vector3::Zero();  // [m]
  Matrix6N J_BE;                   // rows: linear [m/rad], angular [1]

  // Valid after update_velocity_kinematics().
  VectorN qd;                              // joint velocities [rad/s]
  std::array<Vector3, kMaxJoints> w_B;     // angular velocity of body i in B [rad/s]
  std::array<Vector3, kMaxJoints> v_B;     // linear part of body i's spatial velocity at B's
                                           // origin [m/s]
  std::array<Vector3, kMaxJoints> zdot_B;  // d z_i / dt [1/s]
  std::array<Vector3, kMaxJoints> sdot_B;  // d s_i / dt [m/s]
  Vector6 V_BE = Vector6::Zero();          // (linear [m/s], angular [rad/s]) velocity of E
  Matrix6N Jdot_BE;                        // d J_BE / dt
  Vector6 Jdot_qd = Vector6::Zero();       // Jdot_BE * qd (the Jacobian bias) [m/s^2, rad/s^2]
};

// Poses of every joint frame and of E, and J_BE at q (q.size() == model.dof).
void update_kinematics(const RobotModel& model, const VectorN& q, Kinematics& kin);

// Body velocities, Jdot_BE and Jdot_BE * qd at qd; update_kinematics() first.
void update_velocity_kinematics(const VectorN& qd, Kinematics& kin);

// dJ/dq_k for every k, and optionally its time derivative d/dt (dJ/dq_k) along qd.
struct JacobianHessian {
  int dof = 0;
  std::array<Matrix6N, kMaxJoints> dJ_dq;      // dJ_BE / dq_k, 6 x n each
  std::array<Matrix6N, kMaxJoints> dJ_dq_dot;  // d/dt (dJ_BE / dq_k)
};

// Needs update_kinematics(); `with_time_derivative` needs update_velocity_kinematics() too.
void update_jacobian_hessian(const Kinematics& kin, bool with_time_derivative,
                             JacobianHessian& hessian);

}  // namespace subtask
