// The main task: what of E the controller makes follow the trajectory.
//
//   position: x = p_BE (m = 3), the rows 0..2 of J_BE (the paper's task);
//   pose:     x = (p_BE, R_BE) (m = 6), every row of J_BE, with the orientation error
//
//   e_o = 2 sgn(eta) eps,   (eta, eps) the unit quaternion of R_d R^T
//
// in B. e_o is theta u to first order for the rotation (angle theta, axis u in B) that takes E
// onto E_d; it has no representation singularity (no Euler angles), and sgn(eta) picks the
// shorter of the quaternion's two rotations. With omega_d, omega the angular velocities in B
// (omega = rows 3..5 of J_BE qd) its rate is
//
//   d/dt e_o = sgn(eta) (eta I - [eps]x) (omega_d - R_d R^T omega),   d/dt eta = -eps . (omega_d - omega) / 2
//
// (R_d R^T leaves eps fixed, so eps . R_d R^T omega = eps . omega). Eq. 9 with the angular
// rows of ed = omega_d - omega gives d/dt ed_o = -kv ed_o - kp e_o, under which
// V = 4 kp (1 - |eta|) + |ed_o|^2 / 2 falls at the rate kv |ed_o|^2: the orientation converges
// from any error but theta = pi exactly.
#pragma once

#include <string>

#include "subtask/types.hpp"

namespace subtask {

// Rows of J_BE that form the task Jacobian: {0, 3} is the position task, {0, 6} the full pose.
struct TaskRows {
  int first = 0;
  int count = 3;
};

enum class Task { position, pose };
// Its name in configs and front ends, "position" or "pose"; and the task of a name (false if none).
const char* task_name(Task task);
bool task_named(const std::string& name, Task& task);
TaskRows task_rows(Task task);

// Desired end-effector motion, in B. x has 3 rows; xd and xdd at least m (3 for the position
// task, 6 for the pose), of which the controller takes the first m.
struct TaskSetpoint {
  VectorM x;    // p_d [m]
  VectorM xd;   // (v_d [m/s], omega_d [rad/s])
  VectorM xdd;  // (a_d [m/s^2], alpha_d [rad/s^2])
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // R_d (E to B); pose task only
};

// e_o of R_BE (the rotation from E to B) against the desired R_d, in B [rad, to first order].
Vector3 orientation_error(const Eigen::Quaterniond& R_d, const Matrix3& R_BE);
// A quaternion as (w, x, y, z), the order of task_setpoint, the C ABI, CSV and Python (Eigen's
// own coeffs() are x, y, z, w).
inline Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
// The angle theta in [0, pi] of the rotation of an orientation error e_o [rad]: |e_o| = 2 sin(theta / 2).
double orientation_error_angle(const Vector3& e_o);

}  // namespace subtask
