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

constexpr const char* kDescription =
    "Tells the running controller_node to switch to subtask NAME (and gains), at step K or at\n"
    "once, and waits until its controller_status shows the command applied (exit 1 if not within\n"
    "dds.peer_timeout; 2 for gains outside the config's ranges). CONFIG supplies the DDS\n"
    "settings (profile, domain, topic prefix) of the run; --session joins a run's session (the one\n"
    "`subtask run` prints; none: the hand-started nodes').";

struct CommandOptions {
  std::string name, config_path;
  std::vector<std::string> overrides;
  long long at_step = -1;  // -1: at once
  double kp = -1.0, kv = -1.0;  // < 0: unchanged
};

// A command reaches the controller within milliseconds; this many steps past the one it was
// due at (the status of any step before it was taken may still be queued), it was refused.
constexpr long long kApplyWithinSteps = 100000;

// Every subtask NAME can be, from the registry.
std::string subtask_list() {
  std::string text = "Subtasks:\n";
  for (const SubtaskEntry& e : subtask_registry()) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-15s %s\n", e.name, e.description);
    text += line;
  }
  return text;
}

int send_command(const CommandOptions& o) {
  runtime::RunConfig config;
  double kp = o.kp, kv = o.kv;
  try {
    if (kp >= 0) runtime::config_key("controller.kp").check(kp);
    if (kv >= 0) runtime::config_key("controller.kv").check(kv);
    config = load_config_or_defaults(o.config_path, o.overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask set-subtask: %s\n", e.what());
    return runtime::kExitUsage;
  }
  // A command lives for a second. Over UDP it never opens the run's shared-memory ports: a
  // process that opens one runs Fast DDS's health check of its listener, which under load
  // can hold the opener up or, with the listener stalled, remove the port (docs/safety.md).
  if (config.dds.profile == "loopback") config.dds.profile = "udp_loopback";
  dds::install_stop_handlers();
  try {
    dds::Participant participant(config.dds, "subtask_set_subtask");
    dds::Writer<msg::ControllerCommand, msg::ControllerCommandPubSubType> commands(
        participant, dds::topic::kControllerCommand,
        dds::role_writer_qos(dds::topic::kControllerCommand, "operator", config.mode, config.dds));
    dds::Reader<msg::ControllerStatus, msg::ControllerStatusPubSubType> status(
        participant, dds::topic::kControllerStatus, dds::role_reader_qos(dds::topic::kControllerStatus, "operator", config.dds));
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
    cmd.apply_at_k(o.at_step);
    cmd.subtask(o.name);
    cmd.kp(kp);
    cmd.kv(kv);
    if (!commands.write(cmd)) throw dds::NodeError("could not publish the command");
    // Applied once the controller echoes its id; the writer keeps it for late readers till then.
    while (s.command_id() != cmd.id()) {
      if (s.k() > std::max<long long>(o.at_step, 0) + kApplyWithinSteps) {
        throw dds::NodeError("controller_status passed step " + std::to_string(s.k()) + " without command " +
                             std::to_string(cmd.id()) + " applied (refused? see the controller_node's messages)");
      }
      if (!next_status("showing command " + std::to_string(cmd.id()) + " applied")) return dds::kExitInterrupted;
    }
    dds::wait_acknowledged(config.dds.peer_timeout, commands);  // recorders of controller_command too
    std::printf("controller_node runs subtask %s since step %lld (command %lld)\n", o.name.c_str(),
                static_cast<long long>(s.k()), static_cast<long long>(cmd.id()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask set-subtask: %s\n", e.what());
    return 1;
  }
  return runtime::kExitOk;
}

}  // namespace

Run set_subtask_command(CLI::App& app) {
  auto o = std::make_shared<CommandOptions>();
  app.footer(std::string(kDescription) + "\n\n" + subtask_list());
  std::vector<std::string> names;
  for (const SubtaskEntry& e : subtask_registry()) names.emplace_back(e.name);
  app.add_option("NAME", o->name, "the subtask to switch to")->required()->check(CLI::IsMember(names));
  app.add_option("--config", o->config_path, "the run's config, for its DDS settings")->type_name("CONFIG");
  runtime::add_config_overrides(app, o->overrides);
  app.add_option("--at-step", o->at_step, "apply at this step (default: at once)")->type_name("K")->check(CLI::NonNegativeNumber);
  app.add_option("--kp", o->kp, "the new position gain [1/s^2]")->type_name("X");
  app.add_option("--kv", o->kv, "the new velocity gain [1/s]")->type_name("X");
  return [o] { return send_command(*o); };
}

}  // namespace subtask::cli
