// subtask_trajectory_node_run(): the trajectory node kit (trajectory_node/trajectory_node.hpp)
// around set point callbacks of the caller's.
#include "boundary.hpp"
#include "model.hpp"
#include "setpoint.hpp"
#include "subtask.h"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/trajectory_node/trajectory_node.hpp"

using subtask::runtime::NodeError;

extern "C" int subtask_trajectory_node_run(int argc, char** argv, const subtask_trajectory* trajectory) {
  if (!trajectory || !trajectory->setpoint) return subtask::runtime::kExitUsage;
  const subtask_trajectory traj = *trajectory;
  return subtask::trajectory_node::run_trajectory_node(
      argc, argv, "trajectory_node", "A trajectory on the trajectory node kit (the C ABI's subtask_trajectory_node_run).",
      [traj](const subtask::runtime::RunConfig& c) -> subtask::trajectory_node::SetpointSource {
        if (traj.start) {
          subtask_run_info run{};
          subtask::c_abi::write_run_info(c, run);
          subtask_model model(c.model);
          if (const int code = traj.start(traj.user, &run, &model); code != 0) {
            throw NodeError("the trajectory's start callback returned " + std::to_string(code));
          }
        }
        const subtask::Task task = c.controller.params.task;
        return [traj, task](std::int64_t k, double t) {
          subtask_task_setpoint out{};
          out.k = k;
          out.t = t;
          const std::string step = " for step " + std::to_string(k);
          if (const int code = traj.setpoint(traj.user, k, t, &out); code != 0) {
            throw NodeError("the trajectory's setpoint callback returned " + std::to_string(code) + step);
          }
          subtask::TaskSetpoint sp;
          if (subtask::c_abi::read_setpoint(out, task, sp, "the trajectory's setpoint callback") != SUBTASK_OK) {
            throw NodeError(subtask_last_error() + step);
          }
          return sp;
        };
      });
}
