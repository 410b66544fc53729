// The command line of every program here (the `subtask` CLI and the nodes), on CLI11: one
// parser, the same conventions. --help and --version print on stdout and exit 0; a usage error
// prints its message and a one-line hint on stderr and exits 2.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "subtask/runtime/exit_codes.hpp"

namespace subtask::runtime {

// "subtask 0.1.0 (git 1a2b3c4)": the CMake project version and, built from git, the revision.
std::string version_text(const std::string& program);
// "0.1.0": the CMake project version alone (Python's subtask.__version__).
const char* version();

// --set key.path=value (repeatable) into `overrides`, in the order given.
void add_set_option(CLI::App& app, std::vector<std::string>& overrides);
// --set, then --session NAME as the override dds.session=NAME: a DDS program's config options.
void add_config_overrides(CLI::App& app, std::vector<std::string>& overrides);

// Parses argv into `app` (which has --version): nullopt to go on, or the exit code to end with
// (0 after --help or --version, kExitUsage after a usage error).
std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv);

}  // namespace subtask::runtime
