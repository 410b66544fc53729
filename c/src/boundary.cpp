#include "boundary.hpp"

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

}  // namespace subtask::c_abi

extern "C" const char* subtask_last_error(void) { return subtask::c_abi::last_error.c_str(); }
