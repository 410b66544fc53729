// `subtask`: the project's command-line program, one executable with subcommands (CLI11).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <vector>

#include "commands.hpp"
#include "subtask/runtime/command_line.hpp"

namespace {

using subtask::cli::Run;

struct Command {
  const char* name;
  const char* summary;
  Run (*define)(CLI::App&);
};

const std::vector<Command>& commands() {
  using namespace subtask::cli;
  static const std::vector<Command> table{
      {"model", "print a URDF chain's limits and kinematics as JSON", model_command},
      {"sim", "run plant, controller and trajectory in one process", sim_command},
      {"sweep", "run a grid of in-process runs over config values and tabulate them", sweep_command},
      {"run", "run the three DDS nodes as processes and record the run", run_command},
      {"set-subtask", "switch the running controller's subtask (and gains)", set_subtask_command},
      {"record", "record a run's topics to an MCAP file", record_command},
      {"view", "serve a run live to Foxglove over its WebSocket protocol", view_command},
      {"info", "topics, counts, time span and step gaps of a recording", info_command},
      {"export", "a recording as one CSV per topic", export_command},
      {"recover", "rescue the complete chunks of a recording cut short", recover_command},
      {"plot", "the paper's figures and a report from recorded runs", plot_command},
      {"clean-shm", "remove what killed DDS participants left in /dev/shm", clean_shm_command},
      {"security", "make the CA, identities and permissions of a secure run", security_command},
  };
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("The general subtask controller on a simulated redundant arm: simulations, DDS runs, "
               "recordings.\n'subtask help COMMAND' (or 'subtask COMMAND --help') describes one command.",
               "subtask");
  app.set_version_flag("--version", subtask::runtime::version_text("subtask"));
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Run>> runs;
  std::vector<std::string> names;
  for (const Command& c : commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    runs.emplace_back(sub, c.define(*sub));
    names.emplace_back(c.name);
  }
  std::vector<std::string> topic;  // a command and its subcommands: `subtask help security init`
  CLI::App* help = app.add_subcommand("help", "describe a command (or, without one, the program)");
  help->add_option("COMMAND", topic, "a command");
  // CLI11 would call a mistyped command a missing one.
  if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end() &&
      std::string(argv[1]) != "help") {
    std::fprintf(stderr, "subtask: unknown command '%s'\nRun 'subtask --help' for the commands.\n", argv[1]);
    return subtask::runtime::kExitUsage;
  }
  if (const auto code = subtask::runtime::parse_command_line(app, argc, argv)) return *code;

  if (help->parsed()) {
    const CLI::App* described = &app;
    std::string path = "subtask";
    for (const std::string& word : topic) {
      try {
        described = described->get_subcommand(word);
      } catch (const CLI::OptionNotFound&) {
        std::fprintf(stderr, "subtask help: '%s' has no command '%s'\n", path.c_str(), word.c_str());
        return subtask::runtime::kExitUsage;
      }
      path += " " + word;
    }
    std::fputs(app.get_formatter()->make_help(described, path, CLI::AppFormatMode::Normal).c_str(), stdout);
    return 0;
  }
  for (const auto& [sub, run] : runs) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "subtask %s: %s\n", sub->get_name().c_str(), e.what());
      return subtask::runtime::kExitFailure;
    }
  }
  return subtask::runtime::kExitUsage;  // require_subcommand(1) leaves none unparsed
}
