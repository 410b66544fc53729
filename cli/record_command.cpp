// `subtask record [--config CONFIG] [--set key=value]... --out FILE.mcap [--topics a,b] [--follow]`
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "arguments.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/recorder.hpp"
#include "subtask/dds/stop.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/runtime/loop_scheduling.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kDescription =
    "Records a run's topics (all by default) to an MCAP file: CDR payloads as received, the\n"
    "project's IDL as each schema. Stops once the run's final joint_state is in (with --follow,\n"
    "only on SIGINT/SIGTERM: several runs of one session in one file); either way it first\n"
    "records until the run's nodes have left (they leave once their samples are acknowledged),\n"
    "at most dds.peer_timeout. Without --follow, a run not found within dds.peer_timeout exits 4\n"
    "(no file), and one whose nodes all leave before its final state exits 1 (the file kept).\n"
    "CONFIG supplies the DDS settings; --session joins a run's session (the one `subtask run`\n"
    "prints; none: the hand-started nodes').";

struct RecordOptions {
  std::string config_path, out;
  std::vector<std::string> overrides, topics;  // no topics: all
  bool follow = false;
};

constexpr auto kMatchPoll = std::chrono::milliseconds(10);  // until the step topics match

int record(const RecordOptions& o) {
  runtime::RunConfig config;
  try {
    config = load_config_or_defaults(o.config_path, o.overrides);
    runtime::apply_thread_priority(config.dds.realtime_priority, "dds.realtime_priority");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask record: %s\n", e.what());
    return runtime::kExitUsage;
  }
  dds::install_stop_handlers();
  try {
    dds::Participant participant(config.dds, "subtask_record");
    dds::Recorder recorder(participant, o.topics, o.out);
    if (!o.config_path.empty()) recorder.describe_robot(config);  // the defaults may not be the run's arm
    // Without --follow every wait has a deadline: the run appears within dds.peer_timeout, and
    // ends with its final state or when its nodes have all left.
    const dds::Clock::time_point find_by = dds::peer_deadline(config.dds);
    bool left_early = false;
    while (!dds::stop_requested() && !(!o.follow && recorder.saw_last_state()) && recorder.error().empty()) {
      const bool announced = recorder.announce_when_matched(config);  // a recorder the plant counts
      if (!o.follow && !announced && dds::Clock::now() >= find_by) {
        recorder.close();
        std::filesystem::remove(o.out);  // it holds nothing
        std::fprintf(stderr, "subtask record: no run in session '%s' within dds.peer_timeout (%g s): start it first, "
                     "or record with --follow\n", config.dds.session.c_str(), config.dds.peer_timeout);
        return runtime::kExitNoPeers;
      }
      if (!o.follow && announced && !recorder.step_writers_present()) {
        left_early = true;
        break;
      }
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
    std::fprintf(stderr, "subtask record: %s: %llu messages (%s)\n", o.out.c_str(),
                 static_cast<unsigned long long>(recorder.total()), counts.c_str());
    if (left_early) {
      std::fprintf(stderr, "subtask record: the run's nodes left before its final state\n");
      return runtime::kExitFailure;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask record: %s\n", e.what());
    return 1;
  }
  return runtime::kExitOk;
}

}  // namespace

Run record_command(CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  app.footer(kDescription);
  app.add_option("--config", o->config_path, "the run's config: its DDS settings, and the arm the file describes")
      ->type_name("CONFIG");
  runtime::add_config_overrides(app, o->overrides);
  app.add_option("--out", o->out, "the MCAP file to write")->required()->type_name("FILE.mcap");
  std::vector<std::string> names;
  for (const dds::TopicInfo& t : dds::project_topics()) names.push_back(t.topic);
  app.add_option("--topics", o->topics, "record only these (default: every topic)")
      ->delimiter(',')
      ->type_name("TOPIC,...")
      ->check(CLI::IsMember(names));
  app.add_flag("--follow", o->follow, "go on after the run's end, until SIGINT/SIGTERM");
  return [o] { return record(*o); };
}

}  // namespace subtask::cli
