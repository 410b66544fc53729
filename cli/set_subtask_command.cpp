// `subtask set-subtask NAME [--config CONFIG] [--set key=value]... [--at-step K] [--kp X] [--kv X]`
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "arguments.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/stop.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/subtask.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask set-subtask NAME [--config CONFIG] [--session NAME] [--set key.path=value]... [--at-step K]\n"
    "                           [--kp X] [--kv X]\n"
    "Tells the running controller_node to switch to subtask NAME (and gains), at step K or at\n"
    "once, and waits until its controller_status shows the command applied (exit 1 if not within\n"
    "dds.peer_timeout; 2 for gains outside the config's ranges). CONFIG supplies the DDS\n"
    "settings (profile, domain, topic prefix) of the run; --session joins a run's session (the one\n"
    "`subtask run` prints; none: the hand-started nodes').\n";

// A command reaches the controller within milliseconds; this many steps past the one it was
// due at (the status of any step before it was taken may still be queued), it was refused.
constexpr long long kApplyWithinSteps = 100000;

// The usage, then every subtask NAME can be, from the registry.
void print_usage(std::FILE* out) {
  std::fputs(kUsage, out);
  std::fputs("subtasks:\n", out);
  for (const SubtaskEntry& e : subtask_registry()) std::fprintf(out, "  %-15s %s\n", e.name, e.description);
}

double number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  const double v = std::stod(text, &used);
  if (used != text.size()) throw UsageError(option + ": '" + text + "' is not a number");
  return v;
}

}  // namespace

int set_subtask_command(const Args& args) {
  std::string name, config_path, at_step_text, kp_text, kv_text;
  std::vector<std::string> overrides;
  long long at_step = -1;
  double kp = -1.0, kv = -1.0;
  runtime::RunConfig config;
  try {
    for (Arguments a(args); a.next();) {
      if (a.flag("--help") || a.flag("-h")) {
        print_usage(stdout);
        return 0;
      }
      if (!a.option("--config", config_path) && !a.option("--set", overrides) && !a.session(overrides) && !a.option("--at-step", at_step_text) &&
          !a.option("--kp", kp_text) && !a.option("--kv", kv_text) && !a.positional(name)) {
        a.unexpected();
      }
    }
    if (name.empty()) throw UsageError("the subtask NAME is missing");
    if (!make_subtask(name, {})) {
      throw UsageError("unknown subtask '" + name + "' (known: " + subtask_name_list() + ")");
    }
    if (!at_step_text.empty()) at_step = static_cast<long long>(number("--at-step", at_step_text));
    if (!kp_text.empty()) runtime::config_key("controller.kp").check(kp = number("--kp", kp_text));
    if (!kv_text.empty()) runtime::config_key("controller.kv").check(kv = number("--kv", kv_text));
    config = load_config_or_defaults(config_path, overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask set-subtask: %s\n", e.what());
    print_usage(stderr);
    return 2;
  }
  dds::install_stop_handlers();
  try {
    dds::Participant participant(config.dds, "subtask_set_subtask");
    dds::Writer<msg::ControllerCommand, msg::ControllerCommandPubSubType> commands(
        participant, dds::topic::kControllerCommand, dds::command_writer_qos());
    dds::Reader<msg::ControllerStatus, msg::ControllerStatusPubSubType> status(
        participant, dds::topic::kControllerStatus, dds::step_reader_qos(config.dds));
    // The controller role is there once its status arrives (a recorder also matches commands).
    // A run that is making progress is waited for as long as it goes on; silence ends the wait.
    msg::ControllerStatus s;
    const auto next_status = [&](const std::string& waiting_for) {
      const dds::Wait w = status.take(s, dds::peer_deadline(config.dds));
      if (w == dds::Wait::timeout) {
        throw dds::NodeError("no controller_status " + waiting_for + " within " +
                             std::to_string(config.dds.peer_timeout) + " s");
      }
      return w == dds::Wait::ok;
    };
    if (!next_status("(is a controller_node running in this session?)")) return dds::kExitInterrupted;
    msg::ControllerCommand cmd;
    cmd.id(static_cast<long long>(std::chrono::system_clock::now().time_since_epoch().count()));
    cmd.apply_at_k(at_step);
    cmd.subtask(name);
    cmd.kp(kp);
    cmd.kv(kv);
    if (!commands.write(cmd)) throw dds::NodeError("could not publish the command");
    // Applied once the controller echoes its id; the writer keeps it for late readers till then.
    while (s.command_id() != cmd.id()) {
      if (s.k() > std::max<long long>(at_step, 0) + kApplyWithinSteps) {
        throw dds::NodeError("controller_status passed step " + std::to_string(s.k()) + " without command " +
                             std::to_string(cmd.id()) + " applied (refused? see the controller_node's messages)");
      }
      if (!next_status("showing command " + std::to_string(cmd.id()) + " applied")) return dds::kExitInterrupted;
    }
    dds::wait_acknowledged(config.dds.peer_timeout, commands);  // recorders of controller_command too
    std::printf("controller_node runs subtask %s since step %lld (command %lld)\n", name.c_str(),
                static_cast<long long>(s.k()), static_cast<long long>(cmd.id()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask set-subtask: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace subtask::cli
