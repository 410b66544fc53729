// The manipulability cost w(q) = det(J J^T) of a block of task rows of J_BE, its gradient dw/dq
// and that gradient's time derivative, exact (from the Jacobian Hessian, no finite differences).
#pragma once

#include "subtask/kinematics.hpp"
#include "subtask/task.hpp"

namespace subtask {

struct Manipulability {
  double det = 0.0;        // w = det(J J^T) [m^(2m) for position rows]
  double measure = 0.0;    // sqrt(w), Yoshikawa's manipulability
  VectorN gradient;        // dw/dq
  VectorN gradient_dot;    // d/dt (dw/dq) along qd (only if requested)
  bool valid = false;      // false where J J^T is singular: gradient and gradient_dot are zero
};

// `hessian` from update_jacobian_hessian() with the same `with_time_derivative`.
void compute_manipulability(const Kinematics& kin, const JacobianHessian& hessian, TaskRows rows,
                            bool with_time_derivative, Manipulability& out);

}  // namespace subtask
