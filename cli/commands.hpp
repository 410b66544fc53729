// Subcommands of the `subtask` program. Each declares its arguments on `app`, its CLI11
// subcommand, and returns what runs it once they are parsed; that returns the exit code
// (subtask/runtime/exit_codes.hpp: 0 success, 1 failure, 2 bad usage or input, 3 unsafe).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace subtask::cli {

using Run = std::function<int()>;

Run model_command(CLI::App& app);
Run sim_command(CLI::App& app);
Run sweep_command(CLI::App& app);
Run run_command(CLI::App& app);
Run set_subtask_command(CLI::App& app);
Run record_command(CLI::App& app);
Run info_command(CLI::App& app);
Run export_command(CLI::App& app);
Run recover_command(CLI::App& app);
Run plot_command(CLI::App& app);
Run clean_shm_command(CLI::App& app);
Run security_command(CLI::App& app);
Run view_command(CLI::App& app);

}  // namespace subtask::cli
