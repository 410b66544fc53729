#include "subtask/dds/node.hpp"

#include <cstdio>
#include <vector>

#include "subtask/dds/stop.hpp"
#include "subtask/robot_model.hpp"
#include "subtask/runtime/command_line.hpp"
#include "subtask/runtime/loop_scheduling.hpp"

namespace subtask::dds {

Clock::time_point peer_deadline(const DdsConfig& dds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dds.peer_timeout));
}

int run_node(int argc, char** argv, const std::string& name, const std::string& description,
             const std::function<int(const runtime::RunConfig&)>& body) {
  CLI::App app(description, name);
  app.footer("Runs until the run ends or SIGINT/SIGTERM. Exit codes: 0 done, 1 failed, 2 bad usage or config,\n"
             "3 ended in the plant's safe state, 4 its peers not found at start-up, 130 interrupted.");
  app.set_version_flag("--version", runtime::version_text(name));
  std::string config_path;
  std::vector<std::string> overrides;
  app.add_option("--config", config_path, "the run config (JSON)")->required()->type_name("FILE");
  runtime::add_config_overrides(app, overrides);
  if (const auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  runtime::RunConfig config;
  try {
    config = runtime::load_run_config(config_path, overrides);
    runtime::apply_thread_priority(config.dds.realtime_priority, "dds.realtime_priority");  // before any thread
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return kExitUsage;
  }
  install_stop_handlers();
  try {
    const int code = body(config);
    if (code == kExitInterrupted) std::fprintf(stderr, "%s: interrupted\n", name.c_str());
    return code;
  } catch (const PeersNotFound& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return kExitNoPeers;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return kExitFailure;
  }
}

}  // namespace subtask::dds
