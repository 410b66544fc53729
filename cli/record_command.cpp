// `subtask record [--config CONFIG] [--set key=value]... --out FILE.mcap [--topics a,b] [--until-end]`
#include <chrono>
#include <cstdio>
#include <thread>

#include "arguments.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/recorder.hpp"
#include "subtask/dds/stop.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask record [--config CONFIG] [--session NAME] [--set key.path=value]... --out FILE.mcap\n"
    "                      [--topics joint_state,joint_torque,...] [--until-end]\n"
    "Records the run's topics (all by default) to an MCAP file: CDR payloads as received, the\n"
    "project's IDL as each schema. Stops on SIGINT/SIGTERM or, with --until-end, once the run's\n"
    "final joint_state is in; either way it first records until the run's nodes have left (they\n"
    "leave once their samples are acknowledged), at most dds.peer_timeout. CONFIG supplies the\n"
    "DDS settings; --session\n"
    "joins a run's session (the one `subtask run` prints; none: the hand-started nodes').\n";

constexpr auto kMatchPoll = std::chrono::milliseconds(10);  // until the step topics match

}  // namespace

int record_command(const Args& args) {
  std::string config_path, out, topic_list;
  std::vector<std::string> overrides;
  bool until_end = false;
  runtime::RunConfig config;
  try {
    for (Arguments a(args); a.next();) {
      if (a.flag("--help") || a.flag("-h")) {
        std::fputs(kUsage, stdout);
        return 0;
      }
      if (a.flag("--until-end")) {
        until_end = true;
      } else if (!a.option("--config", config_path) && !a.option("--set", overrides) && !a.session(overrides) && !a.option("--out", out) &&
                 !a.option("--topics", topic_list)) {
        a.unexpected();
      }
    }
    if (out.empty()) throw UsageError("--out is required");
    config = load_config_or_defaults(config_path, overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask record: %s\n%s", e.what(), kUsage);
    return 2;
  }
  const std::vector<std::string> topics = topic_list.empty() ? std::vector<std::string>() : split_list(topic_list);
  dds::install_stop_handlers();
  try {
    dds::Participant participant(config.dds, "subtask_record");
    dds::Recorder recorder(participant, topics, out);
    while (!dds::stop_requested() && !(until_end && recorder.saw_last_state()) && recorder.error().empty()) {
      const bool announced = recorder.announce_when_matched(config);  // a recorder the plant counts
      std::this_thread::sleep_for(announced ? dds::Recorder::kFlushPeriod : kMatchPoll);
      recorder.flush();
    }
    // The run has ended, or it is being stopped (its nodes may still be sending), or the file
    // cannot take more.
    if (recorder.error().empty()) {
      recorder.finish(dds::peer_deadline(config.dds));
    } else {
      recorder.close();
    }
    if (const std::string error = recorder.error(); !error.empty()) {
      std::fprintf(stderr, "subtask record: %s\n", error.c_str());
      return 1;
    }
    std::string counts;
    for (const auto& [topic, n] : recorder.counts()) counts += (counts.empty() ? "" : ", ") + topic + " " + std::to_string(n);
    std::fprintf(stderr, "subtask record: %s: %llu messages (%s)\n", out.c_str(),
                 static_cast<unsigned long long>(recorder.total()), counts.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask record: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace subtask::cli
