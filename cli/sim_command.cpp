// `subtask sim CONFIG [--out DIR] [--set key=value]... [--quiet]`
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include "subtask/simbody/simbody_plant.hpp"
#include "arguments.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/run_recorder.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask sim CONFIG [--out DIR] [--set key.path=value]... [--quiet]\n"
    "Runs plant, controller and trajectory in one process, prints the summary as JSON and, with\n"
    "--out, writes DIR/summary.json and DIR/timeseries.csv. A run whose plant went to its safe\n"
    "state, or that left a joint limit, exits 3 (the summary's \"safety\" says why).\n";

}  // namespace

int sim_command(const Args& args) {
  std::string config_path, out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  try {
    for (Arguments a(args); a.next();) {
      if (a.flag("--help") || a.flag("-h")) {
        std::fputs(kUsage, stdout);
        return 0;
      }
      if (a.flag("--quiet")) {
        quiet = true;
      } else if (!a.option("--out", out_dir) && !a.option("--set", overrides) && !a.positional(config_path)) {
        a.unexpected();
      }
    }
    if (config_path.empty()) throw UsageError("CONFIG is missing");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "subtask sim: %s\n%s", e.what(), kUsage);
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
    const nlohmann::json summary = runtime::run_in_process(config, simbody::make_plant, out_dir, progress);
    std::cout << summary.dump(2) << "\n";
    const nlohmann::json& safety = summary["safety"];
    if (!safety["ok"].get<bool>()) {
      std::fprintf(stderr, "subtask sim: %s: %s\n", config_path.c_str(), safety["message"].get<std::string>().c_str());
      return runtime::kExitUnsafe;
    }
  } catch (const runtime::RunError& e) {
    std::fprintf(stderr, "subtask sim: %s: %s\n", config_path.c_str(), e.what());
    return 1;
  }
  return 0;
}

}  // namespace subtask::cli
