// `subtask sim CONFIG [--out DIR] [--set key=value]... [--no-record] [--quiet]`
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

#include "subtask/dds/in_process_recorder.hpp"
#include "arguments.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/run_recorder.hpp"

namespace subtask::cli {
namespace {

struct SimOptions {
  std::string config_path, out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool record = true;
};

int simulate(const SimOptions& o) {
  runtime::RunConfig config;
  try {
    config = runtime::load_run_config(o.config_path, o.overrides);
  } catch (const std::exception& e) {  // ConfigError, ModelError, plant parameter errors
    std::fprintf(stderr, "subtask sim: %s\n", e.what());
    return runtime::kExitUsage;
  }
  const bool tty = isatty(STDERR_FILENO) != 0;
  int last_decile = -1;
  const runtime::Progress progress = [&](double fraction, double error) {
    if (o.quiet) return;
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
  std::optional<dds::InProcessRecorder> recording;
  // run.mcap's own failure, which a failure of the other files must not hide.
  const auto recording_failed = [&] {
    if (!recording || recording->error().empty()) return false;
    std::fprintf(stderr, "subtask sim: %s/run.mcap: %s\n", o.out_dir.c_str(), recording->error().c_str());
    return true;
  };
  try {
    if (o.record && !o.out_dir.empty()) {
      std::filesystem::create_directories(o.out_dir);
      recording.emplace(config, o.out_dir + "/run.mcap");
    }
    const nlohmann::json summary = runtime::run_in_process(config, o.out_dir, progress,
                                                           recording ? &*recording : nullptr);
    std::cout << summary.dump(2) << "\n";
    if (recording_failed()) return runtime::kExitFailure;
    const nlohmann::json& safety = summary["safety"];
    if (!safety["ok"].get<bool>()) {
      std::fprintf(stderr, "subtask sim: %s: %s\n", o.config_path.c_str(), safety["message"].get<std::string>().c_str());
      return runtime::kExitUnsafe;
    }
  } catch (const std::runtime_error& e) {  // RunError, a file of --out could not be made or written
    std::fprintf(stderr, "subtask sim: %s: %s\n", o.config_path.c_str(), e.what());
    recording_failed();
    return runtime::kExitFailure;
  }
  return runtime::kExitOk;
}

}  // namespace

Run sim_command(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  app.footer("Runs plant, controller and trajectory in one process, prints the summary as JSON and,\n"
                  "with --out, writes DIR/summary.json, DIR/timeseries.csv and DIR/run.mcap (the topics\n"
                  "`subtask run` records, log times in simulated time). A run whose plant went to its\n"
                  "safe state, or that left a joint limit, exits 3 (the summary's \"safety\" says why).");
  app.add_option("CONFIG", o->config_path, "the run config (JSON; docs/configuration.md lists every key)")->required();
  app.add_option("--out", o->out_dir, "write summary.json, timeseries.csv and run.mcap here")->type_name("DIR");
  runtime::add_set_option(app, o->overrides);
  app.add_flag("--no-record", [o](std::int64_t) { o->record = false; }, "no run.mcap in DIR");
  app.add_flag("--quiet", o->quiet, "no progress on stderr");
  return [o] { return simulate(*o); };
}

}  // namespace subtask::cli
