// `subtask run CONFIG [--out DIR] [--set key=value]...`: the three nodes as separate processes.
#include <cstdio>
#include <algorithm>
#include <iostream>
#include <optional>
#include <unistd.h>

#include "child_processes.hpp"
#include "shm_cleanup.hpp"
#include "arguments.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/recorder.hpp"
#include "subtask/dds/step_collector.hpp"
#include "subtask/dds/stop.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask run CONFIG [--out DIR] [--session NAME] [--set key.path=value]... [--local NODE,...]\n"
    "                   [--no-record]\n"
    "Starts plant_node, controller_node and trajectory_node as separate processes (with --local,\n"
    "only those named: the others run elsewhere, e.g. on another host), records every\n"
    "step over DDS, prints the summary as JSON and, with --out, writes DIR/summary.json and\n"
    "DIR/timeseries.csv (the same files as `subtask sim`) and DIR/run.mcap (every topic, recorded\n"
    "as `subtask record` does; --no-record leaves it out). A run that makes no progress for\n"
    "dds.peer_timeout, or Ctrl-C, stops every node (exit code 1 or 130); a node that fails is\n"
    "named, and the run goes on until the plant has brought the arm to its safe state. A run that\n"
    "ends in the safe state or leaves a joint limit exits 3, with the summary. Each run has a DDS\n"
    "session of its own (run-PID, printed on stderr), so runs side by side never see each other;\n"
    "--session NAME joins nodes started elsewhere with the same --session.\n";

constexpr double kStartupGrace = 5.0;  // [s] process start and discovery, on top of peer_timeout
constexpr double kStopGrace = 2.0;     // [s] between SIGTERM and SIGKILL

// Starts the local nodes, records the run and watches it; sets `killed` if a node died of a
// signal (its shared memory is then left behind).
int supervise(const runtime::RunConfig& config, const std::string& config_path,
              const std::vector<std::string>& overrides, const std::vector<std::string>& local,
              const std::string& out_dir, bool record, bool& killed);

}  // namespace

int run_command(const Args& args) {
  std::string config_path, out_dir, local_list;
  std::vector<std::string> overrides;
  std::vector<std::string> local{"plant_node", "controller_node", "trajectory_node"};
  bool record = true;
  try {
    for (Arguments a(args); a.next();) {
      if (a.flag("--help") || a.flag("-h")) {
        std::fputs(kUsage, stdout);
        return 0;
      }
      if (a.flag("--no-record")) {
        record = false;
      } else if (!a.option("--out", out_dir) && !a.option("--set", overrides) && !a.session(overrides) && !a.option("--local", local_list) &&
                 !a.positional(config_path)) {
        a.unexpected();
      }
    }
    if (config_path.empty()) throw UsageError("CONFIG is missing");
    if (!local_list.empty()) {
      const std::vector<std::string> names = split_list(local_list);
      for (const std::string& n : names) {
        if (std::find(local.begin(), local.end(), n) == local.end()) {
          throw UsageError("--local: '" + n + "' is not one of plant_node, controller_node, trajectory_node");
        }
      }
      local = names;
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "subtask run: %s\n%s", e.what(), kUsage);
    return 2;
  }
  record = record && !out_dir.empty();
  // The launcher's readers (its step collector and MCAP recorder share them); first, so that a
  // user's --set dds.recorders=N (counting recorders of their own) wins.
  overrides.insert(overrides.begin(), "dds.recorders=1");
  runtime::RunConfig config;
  try {
    config = runtime::load_run_config(config_path, overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask run: %s\n", e.what());
    return 2;
  }
  if (config.dds.session.empty()) {  // a session of its own, unless told to join one
    config.dds.session = "run-" + std::to_string(getpid());
    overrides.push_back("dds.session=" + config.dds.session);
  }
  std::fprintf(stderr, "subtask run: session %s (a node started elsewhere joins with --session %s --set dds.recorders=%d)\n",
               config.dds.session.c_str(), config.dds.session.c_str(), config.dds.recorders);
  dds::install_stop_handlers();
  bool killed = false;
  const int code = supervise(config, config_path, overrides, local, out_dir, record, killed);
  if (killed) clean_shared_memory(config.dds.domain);
  return code;
}

namespace {

int supervise(const runtime::RunConfig& config, const std::string& config_path,
              const std::vector<std::string>& overrides, const std::vector<std::string>& local,
              const std::string& out_dir, bool record, bool& killed) {
  runtime::RunRecorder summary(config, out_dir);
  dds::StepCollector collector(config, summary);
  // One set of readers for the collector and the MCAP file: a second reader process costs
  // every writer a send per sample (recorded runs went 1.5-1.7x faster without it).
  dds::Participant participant(config.dds, "subtask_run");
  dds::Recorder recorder(participant, {}, record ? out_dir + "/run.mcap" : "",
                         [&](const std::string& topic, const std::vector<std::uint8_t>& cdr) { collector.offer(topic, cdr); });

  ChildProcesses nodes;
  std::vector<std::string> node_args{"--config", config_path};
  for (const std::string& o : overrides) node_args.insert(node_args.end(), {"--set", o});
  for (const std::string& node : local) nodes.start(node, executable_dir() + "/" + node, node_args);

  const auto fail = [&](const std::string& why) {
    std::fprintf(stderr, "subtask run: %s\n", why.c_str());
    killed |= nodes.stop_all(kStopGrace);
    for (const auto& c : nodes.children()) killed |= c.signal != 0;
    recorder.finish(dds::peer_deadline(config.dds));
    return 1;
  };
  const auto now = [] { return dds::Clock::now(); };
  auto last_progress = now();
  auto last_flush = now();
  double stall_limit = config.dds.peer_timeout + kStartupGrace;
  std::chrono::steady_clock::time_point first_step;
  long recorded = 0;
  // A controller or trajectory that fails does not end the run at once: the plant notices the
  // silence and brings the arm to its safe state first (within dds.peer_timeout and
  // kSafeStopTime), which is recorded.
  std::optional<ChildProcesses::Child> failed;
  dds::Clock::time_point safe_deadline;
  try {
    for (bool done = false; !done;) {
      recorder.announce_when_matched(config);  // as the recorder the plant counts
      done = collector.collect(now() + std::chrono::milliseconds(10));
      if (now() - last_flush >= dds::Recorder::kFlushPeriod) {
        recorder.flush();
        last_flush = now();
        if (const std::string error = recorder.error(); !error.empty()) return fail("run.mcap: " + error);
      }
      if (collector.steps_recorded() != recorded) {
        if (recorded == 0) first_step = now();
        recorded = collector.steps_recorded();
        last_progress = now();
        stall_limit = config.dds.peer_timeout;
      }
      if (const auto f = nodes.reap(); f && !failed && f->code != dds::kExitUnsafe) {
        if (f->name == "plant_node") return fail(f->describe());  // nothing else can stop the arm
        failed = f;
        std::fprintf(stderr, "subtask run: %s; waiting for the plant's safe state\n", f->describe().c_str());
        safe_deadline = now() + std::chrono::duration_cast<dds::Clock::duration>(std::chrono::duration<double>(
                                    config.dds.peer_timeout + kSafeStopTime + kStartupGrace));
      }
      if (done) break;
      if (dds::stop_requested()) {
        fail("interrupted");
        return dds::kExitInterrupted;
      }
      if (failed && now() > safe_deadline) return fail(failed->describe());
      if (std::chrono::duration<double>(now() - last_progress).count() > stall_limit) {
        return fail("no step recorded for " + std::to_string(stall_limit) + " s (at step " +
                    std::to_string(recorded) + ")");
      }
      if (!nodes.children().empty() && nodes.all_exited()) return fail("the nodes ended before the run's final state");
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  const double wall = std::chrono::duration<double>(now() - first_step).count();
  if (!nodes.wait_all(config.dds.peer_timeout + kStartupGrace)) return fail("the nodes did not exit after the run");
  nodes.reap();
  const runtime::SafetyReport& safety = collector.safety();
  for (const auto& c : nodes.children()) {
    if (!failed && c.failed() && !(c.code == dds::kExitUnsafe && !safety.ok())) failed = c;
  }
  if (failed && safety.ok()) return fail(failed->describe());
  recorder.finish(dds::peer_deadline(config.dds));
  if (const std::string error = recorder.error(); !error.empty()) return fail("run.mcap: " + error);
  nlohmann::json extra{{"mode", config.mode}, {"dds_profile", config.dds.profile}};
  if (config.mode == "realtime") extra["realtime"] = collector.realtime_summary();
  std::cout << summary.finish(wall, safety, extra).dump(2) << "\n";
  if (safety.ok()) return 0;
  std::fprintf(stderr, "subtask run: %s%s\n", safety.describe().c_str(),
               failed ? ("; " + failed->describe()).c_str() : "");
  return dds::kExitUnsafe;
}

}  // namespace
}  // namespace subtask::cli
