// What the subcommands share beyond CLI11 (subtask/runtime/command_line.hpp).
#pragma once

#include <string>
#include <vector>

#include "commands.hpp"
#include "subtask/runtime/command_line.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::cli {

// The run config of `path` with `overrides`, or the defaults (for the DDS settings) without one.
inline runtime::RunConfig load_config_or_defaults(const std::string& path, const std::vector<std::string>& overrides) {
  if (!path.empty()) return runtime::load_run_config(path, overrides);
  nlohmann::json root = nlohmann::json::object();
  for (const std::string& o : overrides) runtime::apply_override(root, o);
  return runtime::parse_run_config(root, "(defaults)", ".");
}

}  // namespace subtask::cli
