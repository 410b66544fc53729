// Subcommands of the `subtask` program. Each takes the arguments after its name and returns the
// process exit code (0 success, 1 runtime failure, 2 bad usage or input).
#pragma once

#include <string>
#include <vector>

namespace subtask::cli {

using Args = std::vector<std::string>;

int model_command(const Args& args);
int sim_command(const Args& args);
int run_command(const Args& args);
int set_subtask_command(const Args& args);
int record_command(const Args& args);
int info_command(const Args& args);
int export_command(const Args& args);
int recover_command(const Args& args);
int plot_command(const Args& args);
int clean_shm_command(const Args& args);
int security_command(const Args& args);

}  // namespace subtask::cli
