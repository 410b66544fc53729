#include "setpoint.hpp"

#include "boundary.hpp"

namespace subtask::c_abi {

int read_setpoint(const subtask_task_setpoint& in, Task task, TaskSetpoint& out, const char* f) {
  int code = read_values(3, in.x, out.x, f, "setpoint x");
  if (code == SUBTASK_OK) code = read_values(3, in.xd, out.xd, f, "setpoint xd");
  if (code == SUBTASK_OK) code = read_values(3, in.xdd, out.xdd, f, "setpoint xdd");
  if (code != SUBTASK_OK || task == Task::position) return code;
  if (!in.pose) return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": the pose task needs the set point's pose part (pose = 0)");
  Vector3 omega, alpha;
  Eigen::Vector4d q;
  code = read_values(3, in.omega, omega, f, "setpoint omega");
  if (code == SUBTASK_OK) code = read_values(3, in.alpha, alpha, f, "setpoint alpha");
  if (code == SUBTASK_OK) code = read_values(4, in.orientation, q, f, "setpoint orientation");
  if (code != SUBTASK_OK) return code;
  if (q.norm() == 0.0) return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": setpoint orientation is zero");
  out.xd.conservativeResize(6);
  out.xdd.conservativeResize(6);
  out.xd.tail<3>() = omega;
  out.xdd.tail<3>() = alpha;
  out.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return SUBTASK_OK;
}

void read_status(const subtask_controller_status& in, Task task, int n, ControllerStatus& out) {
  const int rows = task_rows(task).count;
  out.e.resize(rows);
  out.ed.resize(rows);
  out.e.head<3>() = Eigen::Map<const Vector3>(in.e);
  out.ed.head<3>() = Eigen::Map<const Vector3>(in.ed);
  if (rows == 6) {
    out.e.tail<3>() = Eigen::Map<const Vector3>(in.e_o);
    out.ed.tail<3>() = Eigen::Map<const Vector3>(in.ed_o);
  }
  out.eN_dot = Eigen::Map<const Eigen::VectorXd>(in.eN_dot, n);
  out.manipulability = in.manipulability;
  out.sigma_min = in.sigma_min;
  out.damped = in.damped != 0;
}

void write_setpoint(long long k, double t, const TaskSetpoint& in, subtask_task_setpoint& out) {
  out = subtask_task_setpoint{};
  out.k = k;
  out.t = t;
  Eigen::Map<Vector3>{out.x} = in.x.head<3>();
  Eigen::Map<Vector3>{out.xd} = in.xd.head<3>();
  Eigen::Map<Vector3>{out.xdd} = in.xdd.head<3>();
  if (in.xd.size() != 6) return;
  out.pose = 1;
  Eigen::Map<Vector3>{out.omega} = in.xd.tail<3>();
  Eigen::Map<Vector3>{out.alpha} = in.xdd.tail<3>();
  Eigen::Map<Eigen::Vector4d>{out.orientation} = wxyz(in.orientation);
}

}  // namespace subtask::c_abi
