#include "boundary.hpp"

#include <algorithm>
#include <vector>

#include "subtask/runtime/run_config.hpp"

namespace subtask::c_abi {
namespace {
thread_local std::string last_error;
}  // namespace

int fail(int code, const std::string& message) {
  try {
    last_error = message;
  } catch (...) {  // no memory for the message: the code still says what kind of failure
  }
  return code;
}

int load_config(const char* function, const char* path, const char* const* overrides, int count,
                runtime::RunConfig& out) {
  if (!path) return null_argument(function, "config_path");
  if (count > 0 && !overrides) return null_argument(function, "overrides");
  std::vector<std::string> sets;
  for (int i = 0; i < count; ++i) {
    if (!overrides[i]) return null_argument(function, "an override");
    sets.emplace_back(overrides[i]);
  }
  try {
    out = runtime::load_run_config(path, sets);
  } catch (const std::exception& e) {  // ConfigError, ModelError
    return fail(SUBTASK_E_FILE, std::string(function) + ": " + e.what());
  }
  return SUBTASK_OK;
}

void write_run_info(const runtime::RunConfig& config, subtask_run_info& out) {
  out.dt = config.plant.dt;
  out.steps = config.steps();
  out.n = config.model.dof;
  std::copy(config.q0.begin(), config.q0.end(), out.q0);
  out.peer_timeout = config.dds.peer_timeout;
  out.subtask = config.controller.subtask.c_str();
  out.task = config.controller.params.task == Task::pose ? SUBTASK_TASK_POSE : SUBTASK_TASK_POSITION;
}

}  // namespace subtask::c_abi

extern "C" const char* subtask_last_error(void) { return subtask::c_abi::last_error.c_str(); }
