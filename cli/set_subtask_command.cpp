// `subtask set-subtask NAME [--config CONFIG] [--set key=value]... [--at-step K] [--kp X] [--kv X]`
#include <cstdio>

#include "arguments.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/stop.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/subtask.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask set-subtask NAME [--config CONFIG] [--set key.path=value]... [--at-step K]\n"
    "                           [--kp X] [--kv X]\n"
    "Tells the running controller_node to switch to subtask NAME (and gains), at step K or at\n"
    "once, and waits until its controller_status shows the switch. CONFIG supplies the DDS\n"
    "settings (profile, domain, topic prefix) of the run.\n";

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
        std::fputs(kUsage, stdout);
        return 0;
      }
      if (!a.option("--config", config_path) && !a.option("--set", overrides) && !a.option("--at-step", at_step_text) &&
          !a.option("--kp", kp_text) && !a.option("--kv", kv_text) && !a.positional(name)) {
        a.unexpected();
      }
    }
    if (name.empty()) throw UsageError("the subtask NAME is missing");
    if (!make_subtask(name, {})) {
      throw UsageError("unknown subtask '" + name + "' (known: " + subtask_names() + ")");
    }
    if (!at_step_text.empty()) at_step = static_cast<long long>(number("--at-step", at_step_text));
    if (!kp_text.empty()) kp = number("--kp", kp_text);
    if (!kv_text.empty()) kv = number("--kv", kv_text);
    config = load_config_or_defaults(config_path, overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask set-subtask: %s\n%s", e.what(), kUsage);
    return 2;
  }
  dds::install_stop_handlers();
  try {
    dds::Participant participant(config.dds, "subtask_set_subtask");
    dds::Writer<msg::ControllerCommand, msg::ControllerCommandPubSubType> commands(
        participant, dds::topic::kControllerCommand, dds::command_writer_qos());
    dds::Reader<msg::ControllerStatus, msg::ControllerStatusPubSubType> status(
        participant, dds::topic::kControllerStatus, dds::step_reader_qos());
    if (!dds::wait_for_peers(commands, 1, config.dds, "a controller_node (subscriber of controller_command)")) {
      return dds::kExitInterrupted;
    }
    msg::ControllerCommand cmd;
    cmd.id(static_cast<long long>(dds::Clock::now().time_since_epoch().count()));
    cmd.apply_at_k(at_step);
    cmd.subtask(name);
    cmd.kp(kp);
    cmd.kv(kv);
    if (!commands.write(cmd) || !commands.wait_acknowledged(config.dds.peer_timeout)) {
      throw dds::NodeError("the controller_node did not acknowledge the command");
    }
    msg::ControllerStatus s;
    const auto deadline = dds::peer_deadline(config.dds);
    for (;;) {
      const dds::Wait w = status.take(s, deadline);
      if (w == dds::Wait::stopped) return dds::kExitInterrupted;
      if (w == dds::Wait::timeout) {
        throw dds::NodeError("controller_status did not show subtask '" + name + "' within " +
                             std::to_string(config.dds.peer_timeout) + " s");
      }
      if (s.subtask().to_string() == name && (at_step < 0 || s.k() >= at_step)) break;
    }
    std::printf("controller_node runs subtask %s since step %lld\n", name.c_str(), static_cast<long long>(s.k()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask set-subtask: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace subtask::cli
