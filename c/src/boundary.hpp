// What every C ABI function does at the boundary: checks its inputs, catches every exception,
// and turns outcomes into status codes and the thread's last error message.
#pragma once

#include <exception>
#include <new>
#include <string>

#include "subtask.h"
#include "subtask/robot_model.hpp"
#include "subtask/types.hpp"

namespace subtask::runtime {
struct RunConfig;
}  // namespace subtask::runtime

namespace subtask::c_abi {

// Records `message` as the thread's last error; returns `code`.
int fail(int code, const std::string& message);

// Runs `body` (which returns a status code); an exception becomes a code and a message.
template <typename Body>
int guarded(const char* function, Body body) noexcept {
  try {
    return body();
  } catch (const ModelError& e) {
    return fail(SUBTASK_E_FILE, std::string(function) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return fail(SUBTASK_E_FAILED, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(SUBTASK_E_FAILED, std::string(function) + ": " + e.what());
  } catch (...) {
    return fail(SUBTASK_E_FAILED, std::string(function) + ": an unknown error");
  }
}

// SUBTASK_E_ARGUMENT: "FUNCTION: WHAT is NULL".
inline int null_argument(const char* function, const char* what) {
  return fail(SUBTASK_E_ARGUMENT, std::string(function) + ": " + what + " is NULL");
}

// `n` values into `out`: SUBTASK_E_ARGUMENT if NULL, SUBTASK_E_NOT_FINITE if one is not
// finite, with "FUNCTION: WHAT ..." as the message.
template <typename Vector>
int read_values(int n, const double* values, Vector& out, const char* function, const char* what) {
  if (!values) return null_argument(function, what);
  out = Eigen::Map<const Eigen::VectorXd>(values, n);
  if (!out.allFinite()) return fail(SUBTASK_E_NOT_FINITE, std::string(function) + ": " + what + " is not finite");
  return SUBTASK_OK;
}

// The config at `path` with `count` overrides ("key=value", as --set): SUBTASK_E_ARGUMENT for
// a NULL, SUBTASK_E_FILE (naming the file and key) for a config that does not read.
int load_config(const char* function, const char* path, const char* const* overrides, int count,
                runtime::RunConfig& out);

// What `config` runs, for the caller; its strings live as long as `config`.
void write_run_info(const runtime::RunConfig& config, subtask_run_info& out);

}  // namespace subtask::c_abi
