// `subtask run CONFIG [--out DIR] [--set key=value]...`: the three nodes as separate processes.
#include <cstdio>
#include <algorithm>
#include <cctype>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <unistd.h>

#include "child_processes.hpp"
#include "live_feed.hpp"
#include "shm_cleanup.hpp"
#include "arguments.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/recorder.hpp"
#include "subtask/dds/step_collector.hpp"
#include "subtask/dds/stop.hpp"
#include "subtask/runtime/loop_scheduling.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kDescription =
    "Starts plant_node, controller_node and trajectory_node as separate processes (with --local,\n"
    "only those named: the others run elsewhere, e.g. on another host), records every step over\n"
    "DDS, prints the summary as JSON and, with --out, writes DIR/summary.json and\n"
    "DIR/timeseries.csv (the same files as `subtask sim`) and DIR/run.mcap (every topic, recorded\n"
    "as `subtask record` does; --no-record leaves it out). Nodes that do not find each other\n"
    "within dds.peer_timeout are started again, three starts in all. A run that makes no progress\n"
    "for dds.peer_timeout, or Ctrl-C, stops every node (exit code 1 or 130); a node that fails is\n"
    "named, and the run goes on until the plant has brought the arm to its safe state. A run that\n"
    "ends in the safe state or leaves a joint limit exits 3, with the summary. Each run has a DDS\n"
    "session of its own (run-PID, printed on stderr), so runs side by side never see each other;\n"
    "--session NAME joins nodes started elsewhere with the same --session.";

struct RunOptions {
  std::string config_path, out_dir;
  std::vector<std::string> overrides;
  std::vector<std::string> local{"plant_node", "controller_node", "trajectory_node"};
  std::string plant_program;  // --plant: started in plant_node's place (a driver on the kit)
  std::string live;           // --live ADDR:PORT: the run served to Foxglove while it runs
  bool record = true;
  bool quiet = false;
};

constexpr double kStartupGrace = 5.0;  // [s] process start and discovery, on top of peer_timeout
// [s] between SIGTERM and SIGKILL, beyond dds.peer_timeout (a stopped node's wait for its
// readers' acknowledgements)
constexpr double kStopGrace = 2.0;
// [s] beyond dds.peer_timeout before a silent run counts as stalled: the plant's own watchdog
// waits peer_timeout for a torque, then publishes its safe state, which must win the race (the
// stall check is the backstop for a plant that stopped publishing).
constexpr double kStallGrace = 2.0;
// How often the nodes are started before a run whose nodes do not find each other fails. Fast
// DDS 2.9.1 leaves about 1 secure start-up in 25 stalled on a loaded machine, and a fresh start
// gets past it (docs/security.md). Nothing has moved then: the plant steps after the handshake.
constexpr int kStartAttempts = 3;

// "step 3000 of 12000, 2950 steps/s, 3 s to go", redrawn on a terminal twice a second.
class ProgressLine {
 public:
  ProgressLine(long total, bool on) : total_(total), on_(on) {}
  void show(long step, dds::Clock::time_point first_step) {
    const auto now = dds::Clock::now();
    if (!on_ || step == 0 || now - shown_ < std::chrono::milliseconds(500)) return;
    shown_ = now;
    const double rate = static_cast<double>(step) / std::max(1e-3, std::chrono::duration<double>(now - first_step).count());
    std::fprintf(stderr, "\rsubtask run: step %ld of %ld, %.0f steps/s, %.0f s to go ", step, total_, rate,
                 static_cast<double>(total_ - step) / std::max(rate, 1e-9));
    drawn_ = true;
  }
  // Ends the line before anything else goes to stderr.
  void end() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }

 private:
  long total_;
  bool on_;
  bool drawn_ = false;
  dds::Clock::time_point shown_{};
};

// How a start of the nodes ended.
struct Outcome {
  int code = 0;            // the exit code
  bool killed = false;     // a node died of a signal (its shared memory is left behind)
  bool unstarted = false;  // it failed before the first step: the nodes did not find each other
};

// Starts the local nodes, records the run and watches it (and serves it to `live`, if any).
Outcome supervise(const runtime::RunConfig& config, const RunOptions& o, LiveFeed* live) {
  Outcome outcome;
  runtime::RunRecorder summary(config, o.out_dir);
  dds::StepCollector collector(config, summary);
  // One set of readers for the collector and the MCAP file: a second reader process costs
  // every writer a send per sample (recorded runs went 1.5-1.7x faster without it).
  dds::Participant participant(config.dds, "subtask_run");
  dds::RecorderOptions readers;  // which feed --live from their tap as well
  readers.tap_frames = live != nullptr;
  dds::Recorder recorder(participant, {}, o.record ? o.out_dir + "/run.mcap" : "",
                         [&](const std::string& topic, const std::vector<std::uint8_t>& cdr, std::uint64_t time_ns) {
                           collector.offer(topic, cdr);
                           if (live) live->offer(topic, cdr, time_ns);
                         },
                         readers);
  recorder.describe_robot(config);

  const auto now = [] { return dds::Clock::now(); };
  const auto launched = now();
  ChildProcesses nodes;
  // However the run ends, a node that died of a signal left its shared memory behind.
  const auto ending = [&](int code) {
    for (const auto& c : nodes.children()) outcome.killed |= c.signal != 0;
    outcome.code = code;
    return outcome;
  };
  std::vector<std::string> node_args{"--config", o.config_path};
  for (const std::string& override : o.overrides) node_args.insert(node_args.end(), {"--set", override});
  for (const std::string& node : o.local) {
    const bool driver = node == "plant_node" && !o.plant_program.empty();
    nodes.start(node, driver ? o.plant_program : executable_dir() + "/" + node, node_args);
  }

  ProgressLine progress(config.steps(), !o.quiet && isatty(STDERR_FILENO));
  const auto fail = [&](const std::string& why) {
    progress.end();
    std::fprintf(stderr, "subtask run: %s\n", why.c_str());
    outcome.killed |= nodes.stop_all(config.dds.peer_timeout + kStopGrace);
    recorder.finish(dds::peer_deadline(config.dds));
    return ending(1);
  };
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
        if (recorded == 0) {
          first_step = now();
          // When start-up (discovery, and under DDS Security authentication) is over: what a
          // log needs, and the moment a participant may join without racing it (docs/security.md).
          if (!o.quiet) {
            std::fprintf(stderr, "subtask run: stepping (the nodes found each other in %.1f s)\n",
                         std::chrono::duration<double>(first_step - launched).count());
          }
        }
        recorded = collector.steps_recorded();
        last_progress = now();
        stall_limit = config.dds.peer_timeout + kStallGrace;
        progress.show(recorded, first_step);
      }
      if (const auto f = nodes.reap(); f && !failed && f->code != dds::kExitUnsafe) {
        outcome.unstarted = recorded == 0 && f->code == dds::kExitNoPeers;
        if (f->name == "plant_node") return fail(f->describe());  // nothing else can stop the arm
        failed = f;
        progress.end();
        std::fprintf(stderr, "subtask run: %s; waiting for the plant's safe state\n", f->describe().c_str());
        safe_deadline = now() + std::chrono::duration_cast<dds::Clock::duration>(std::chrono::duration<double>(
                                    config.dds.peer_timeout + kSafeStopTime + kStartupGrace));
      }
      if (done) break;
      if (dds::stop_requested()) {
        fail("interrupted");
        return ending(dds::kExitInterrupted);
      }
      if (failed && now() > safe_deadline) return fail(failed->describe());
      if (std::chrono::duration<double>(now() - last_progress).count() > stall_limit) {
        outcome.unstarted = recorded == 0;
        char why[96];
        std::snprintf(why, sizeof why, "no step recorded for %g s (at step %ld)", stall_limit, recorded);
        return fail(why);
      }
      if (!nodes.children().empty() && nodes.all_exited()) {
        // Their last samples may still wait in this process's readers (a launcher on a busy
        // machine lags behind): take them while they keep coming (within kStallGrace of each
        // other) before calling the run cut short.
        const auto grace = std::chrono::duration_cast<dds::Clock::duration>(std::chrono::duration<double>(kStallGrace));
        for (auto last_new = now(); !done && now() - last_new < grace;) {
          const long before = collector.steps_recorded();
          done = collector.collect(now() + std::chrono::milliseconds(50));
          if (collector.steps_recorded() != before) last_new = now();
        }
        if (!done) {
          return fail("the nodes ended before the run's final state (step " + std::to_string(collector.steps_recorded()) +
                      " has no " + collector.missing() + ")");
        }
        break;
      }
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  const double wall = std::chrono::duration<double>(now() - first_step).count();
  progress.end();
  // Every node's end waits up to dds.peer_timeout for its last samples' acknowledgements. One
  // still running after that is stopped and named; a run that ended in the safe state still
  // reports that first (exit 3), as the arm's state is what the run's outcome is about.
  const double exit_wait = config.dds.peer_timeout + kStartupGrace;
  std::string lingering;
  if (!nodes.wait_all(exit_wait)) {
    char within[48];
    std::snprintf(within, sizeof within, " within %g s of the run's end", exit_wait);
    lingering = nodes.running() + " did not exit" + within;
    outcome.killed |= nodes.stop_all(config.dds.peer_timeout + kStopGrace);
  }
  nodes.reap();
  const runtime::SafetyReport& safety = collector.safety();
  if (!lingering.empty() && safety.ok()) return fail(lingering);
  for (const auto& c : nodes.children()) {
    if (!failed && c.failed() && !c.stopped && !(c.code == dds::kExitUnsafe && !safety.ok())) failed = c;
  }
  if (failed && safety.ok()) return fail(failed->describe());
  recorder.finish(dds::peer_deadline(config.dds));
  if (const std::string error = recorder.error(); !error.empty()) return fail("run.mcap: " + error);
  nlohmann::json extra{{"mode", dds::mode_name(config.mode)}, {"dds_profile", config.dds.profile}};
  if (config.mode == dds::Mode::realtime) extra["realtime"] = collector.realtime_summary();
  std::cout << summary.finish(wall, safety, extra).dump(2) << "\n";
  if (safety.ok()) return ending(0);
  std::fprintf(stderr, "subtask run: %s%s%s\n", safety.describe().c_str(),
               failed ? ("; " + failed->describe()).c_str() : "", lingering.empty() ? "" : ("; " + lingering).c_str());
  return ending(dds::kExitUnsafe);
}

// `word` as one word of a POSIX shell's command line.
std::string shell_word(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_-.,=/:+@%", c);
  });
  if (plain) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// What a node started elsewhere joins with: the session, the recorders, and this launcher's own
// --set arguments (the handshake refuses a node that runs another experiment).
std::string join_arguments(const runtime::RunConfig& config, const std::vector<std::string>& overrides) {
  std::string args = "--session " + shell_word(config.dds.session) + " --set dds.recorders=" +
                     std::to_string(config.dds.recorders);
  for (const std::string& o : overrides) {
    if (o.rfind("dds.session=", 0) == 0 || o.rfind("dds.recorders=", 0) == 0) continue;
    args += " --set " + shell_word(o);
  }
  return args;
}

int launch(RunOptions o) {
  o.record = o.record && !o.out_dir.empty();
  // The launcher's readers (its step collector and MCAP recorder share them); first, so that a
  // user's --set dds.recorders=N (counting recorders of their own) wins.
  o.overrides.insert(o.overrides.begin(), "dds.recorders=1");
  runtime::RunConfig config;
  try {
    config = runtime::load_run_config(o.config_path, o.overrides);
    runtime::apply_thread_priority(config.dds.realtime_priority, "dds.realtime_priority");  // its nodes' too
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask run: %s\n", e.what());
    return runtime::kExitUsage;
  }
  if (config.dds.session.empty()) {  // a session of its own, unless told to join one
    config.dds.session = (config.dds.ros2 ? "run_" : "run-") + std::to_string(getpid());  // ROS 2 names have no '-'
    o.overrides.push_back("dds.session=" + config.dds.session);
  }
  std::fprintf(stderr, "subtask run: session %s (a node started elsewhere joins with %s)\n", config.dds.session.c_str(),
               join_arguments(config, o.overrides).c_str());
  std::optional<LiveServer> live;
  LiveFeed* feed = nullptr;
  if (!o.live.empty()) {
    try {
      live.emplace(parse_listen_address(o.live), "subtask run (session '" + config.dds.session + "')");
      feed = &live->add_session(config);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "subtask run: --live %s\n", e.what());
      return runtime::kExitUsage;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "subtask run: %s\n", e.what());
      return runtime::kExitFailure;
    }
    std::fprintf(stderr, "subtask run: live at ws://%s:%u (Foxglove: Open connection, Foxglove WebSocket)\n",
                 o.live.substr(0, o.live.rfind(':')).c_str(), live->server().port());
  }
  // A live client gets the run's last samples before the server closes (at most 3 s).
  const auto served = [&](int code) {
    if (live) live->server().drain(std::chrono::steady_clock::now() + std::chrono::seconds(3));
    return code;
  };
  dds::install_stop_handlers();
  // Nodes started elsewhere cannot be started again from here.
  const bool all_local = std::set<std::string>(o.local.begin(), o.local.end()).size() == 3;
  for (int attempt = 1;; ++attempt) {
    const Outcome outcome = supervise(config, o, feed);
    if (outcome.killed) clean_shared_memory(config.dds.domain);
    if (!outcome.unstarted || !all_local || attempt == kStartAttempts || dds::stop_requested()) {
      return served(outcome.code);
    }
    std::fprintf(stderr, "subtask run: the nodes did not find each other; starting them again (attempt %d of %d)\n",
                 attempt + 1, kStartAttempts);
  }
}

}  // namespace

Run run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.footer(kDescription);
  app.add_option("CONFIG", o->config_path, "the run config (JSON; docs/configuration.md lists every key)")->required();
  app.add_option("--out", o->out_dir, "write summary.json, timeseries.csv and run.mcap here")->type_name("DIR");
  runtime::add_config_overrides(app, o->overrides);
  app.add_option("--local", o->local, "start only these nodes here (default: all three)")
      ->delimiter(',')
      ->type_name("NODE,...")
      ->check(CLI::IsMember({"plant_node", "controller_node", "trajectory_node"}));
  app.add_option("--plant", o->plant_program,
                 "start this program in plant_node's place, with the same arguments (a driver on the plant node kit: "
                 "docs/drivers.md)")
      ->type_name("PROGRAM");
  app.add_flag("--no-record", [o](std::int64_t) { o->record = false; }, "no run.mcap in DIR");
  app.add_option("--live", o->live,
                 "serve the run while it runs over Foxglove's WebSocket protocol (docs/live.md), as `subtask view` "
                 "does, from this launcher's own readers")
      ->type_name("ADDR:PORT")
      ->expected(0, 1)
      ->default_str("127.0.0.1:8765");
  app.add_flag("--quiet", o->quiet, "no progress on stderr (the 'stepping' line, and the progress line on a terminal)");
  return [o] { return launch(*o); };
}

}  // namespace subtask::cli
