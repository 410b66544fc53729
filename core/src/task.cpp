#include "subtask/task.hpp"

#include <algorithm>
#include <cmath>

#include "subtask/named.hpp"

namespace subtask {

const char* task_name(Task task) { return task == Task::pose ? "pose" : "position"; }

bool task_named(const std::string& name, Task& task) {
  return value_named(name, {Task::position, Task::pose}, task_name, task);
}

TaskRows task_rows(Task task) { return task == Task::pose ? TaskRows{0, 6} : TaskRows{0, 3}; }

Vector3 orientation_error(const Eigen::Quaterniond& R_d, const Matrix3& R_BE) {
  // The unit quaternion of R_d R^T, the rotation that takes E onto E_d (in B).
  const Eigen::Quaterniond q = (R_d.normalized() * Eigen::Quaterniond(R_BE).conjugate()).normalized();
  return (q.w() < 0.0 ? -2.0 : 2.0) * q.vec();
}

double orientation_error_angle(const Vector3& e_o) { return 2.0 * std::asin(std::min(1.0, e_o.norm() / 2.0)); }

}  // namespace subtask
