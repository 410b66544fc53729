#include "subtask/dds/node.hpp"

#include <cstdio>
#include <vector>

#include "subtask/dds/stop.hpp"
#include "subtask/robot_model.hpp"

namespace subtask::dds {

Clock::time_point peer_deadline(const runtime::DdsConfig& dds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dds.peer_timeout));
}

int run_node(int argc, char** argv, const std::string& name, const std::string& description,
             const std::function<int(const runtime::RunConfig&)>& body) {
  const std::string usage = "usage: " + name +
                            " --config FILE [--session NAME] [--set key.path=value]...\n" + description +
                            "\nRuns until the run ends or SIGINT/SIGTERM. Exit codes: 0 done, 1 "
                            "failed, 2 bad usage or config, 130 interrupted.\n";
  std::string config_path;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(usage.c_str(), stdout);
      return kExitOk;
    } else if (a == "--config" && i + 1 < argc) {
      config_path = argv[++i];
    } else if (a == "--set" && i + 1 < argc) {
      overrides.emplace_back(argv[++i]);
    } else if (a == "--session" && i + 1 < argc) {
      overrides.emplace_back(std::string("dds.session=") + argv[++i]);
    } else {
      std::fprintf(stderr, "%s: unexpected argument '%s'\n%s", name.c_str(), a.c_str(), usage.c_str());
      return kExitUsage;
    }
  }
  if (config_path.empty()) {
    std::fprintf(stderr, "%s: --config is required\n%s", name.c_str(), usage.c_str());
    return kExitUsage;
  }
  runtime::RunConfig config;
  try {
    config = runtime::load_run_config(config_path, overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return kExitUsage;
  }
  install_stop_handlers();
  try {
    const int code = body(config);
    if (code == kExitInterrupted) std::fprintf(stderr, "%s: interrupted\n", name.c_str());
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
    return kExitFailure;
  }
}

}  // namespace subtask::dds
