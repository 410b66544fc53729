// subtask_task_setpoint, the C ABI's set point, to and from the core's (either task).
#pragma once

#include "subtask.h"
#include "subtask/subtask_controller.hpp"

namespace subtask::c_abi {

// `in` into `out`, checked: the position rows always, and the pose part (omega, alpha, a
// non-zero orientation) when `task` is the pose task (SUBTASK_E_ARGUMENT if it is not set).
int read_setpoint(const subtask_task_setpoint& in, Task task, TaskSetpoint& out, const char* function);

// A caller's status of an `n`-joint controller of `task` as the core's (e and ed of the task's
// rows, eN_dot, manipulability, sigma_min, damped).
void read_status(const subtask_controller_status& in, Task task, int n, ControllerStatus& out);

// The core's set point (3 or 6 rows) as the C struct: `pose` set for 6 rows.
void write_setpoint(long long k, double t, const TaskSetpoint& in, subtask_task_setpoint& out);

}  // namespace subtask::c_abi
