// Runs one of the project's Python scripts (installed with the data files) on Debian's
// interpreter, which has numpy and matplotlib.
#pragma once

#include <string>
#include <vector>

namespace subtask::runtime {

inline constexpr const char* kPython = "/usr/bin/python3";

// Runs python/`script` with `args` and waits for it; false (after a message on stderr naming
// `command`) if it could not start or did not exit 0.
bool run_python_script(const std::string& command, const std::string& script, const std::vector<std::string>& args);

}  // namespace subtask::runtime
