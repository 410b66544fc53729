// `subtask sim CONFIG [--out DIR] [--set key=value]... [--quiet]`
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "commands.hpp"
#include "subtask/runtime/in_process_run.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask sim CONFIG [--out DIR] [--set key.path=value]... [--quiet]\n"
    "Runs plant, controller and trajectory in one process, prints the summary as JSON and, with\n"
    "--out, writes DIR/summary.json and DIR/timeseries.csv.\n";

}  // namespace

int sim_command(const Args& args) {
  std::string config_path, out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--out" && has_value) {
      out_dir = args[++i];
    } else if (a == "--set" && has_value) {
      overrides.push_back(args[++i]);
    } else if (a == "--quiet") {
      quiet = true;
    } else if (config_path.empty() && a.rfind("--", 0) != 0) {
      config_path = a;
    } else {
      std::fprintf(stderr, "subtask sim: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (config_path.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }

  runtime::RunConfig config;
  try {
    config = runtime::load_run_config(config_path, overrides);
  } catch (const std::exception& e) {  // ConfigError, ModelError, plant parameter errors
    std::fprintf(stderr, "subtask sim: %s\n", e.what());
    return 2;
  }

  const bool tty = isatty(STDERR_FILENO) != 0;
  int last_decile = -1;
  const runtime::Progress progress = [&](double fraction, double error) {
    if (quiet) return;
    if (tty) {
      std::fprintf(stderr, "\r[sim %s] %5.1f %%  |e| = %.4f mm ", config.controller.subtask.c_str(),
                   100.0 * fraction, 1e3 * error);
      if (fraction >= 1.0) std::fputc('\n', stderr);
    } else if (static_cast<int>(fraction * 10) > last_decile) {
      last_decile = static_cast<int>(fraction * 10);
      std::fprintf(stderr, "[sim %s] %3.0f %%  |e| = %.4f mm\n", config.controller.subtask.c_str(),
                   100.0 * fraction, 1e3 * error);
    }
  };
  try {
    const nlohmann::json summary = runtime::run_in_process(config, out_dir, progress);
    std::cout << summary.dump(2) << "\n";
  } catch (const runtime::RunError& e) {
    std::fprintf(stderr, "subtask sim: %s: %s\n", config_path.c_str(), e.what());
    return 1;
  }
  return 0;
}

}  // namespace subtask::cli
