// `subtask`: the project's command-line program, one executable with subcommands.
#include <cstdio>
#include <exception>
#include <functional>
#include <map>

#include "commands.hpp"

namespace {

struct Command {
  std::function<int(const subtask::cli::Args&)> run;
  const char* summary;
};

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table{
      {"model", {subtask::cli::model_command, "print a URDF chain's limits and kinematics as JSON"}},
      {"sim", {subtask::cli::sim_command, "run plant, controller and trajectory in one process"}},
      {"run", {subtask::cli::run_command, "run the three DDS nodes as processes and record the run"}},
      {"set-subtask", {subtask::cli::set_subtask_command, "switch the running controller's subtask (and gains)"}},
      {"record", {subtask::cli::record_command, "record the run's topics to an MCAP file"}},
      {"info", {subtask::cli::info_command, "topics, counts, time span and step gaps of a recording"}},
      {"export", {subtask::cli::export_command, "a recording as one CSV per topic"}},
      {"recover", {subtask::cli::recover_command, "rescue the complete chunks of a recording cut short"}},
      {"plot", {subtask::cli::plot_command, "the paper's figures and a report from recorded runs"}},
      {"clean-shm", {subtask::cli::clean_shm_command, "remove what killed DDS participants left in /dev/shm"}},
      {"security", {subtask::cli::security_command, "make the CA, identities and permissions of a secure run"}},
  };
  return table;
}

void usage(std::FILE* out) {
  std::fprintf(out, "usage: subtask COMMAND [ARGS...]\n\ncommands:\n");
  for (const auto& [name, command] : commands()) {
    std::fprintf(out, "  %-12s %s\n", name.c_str(), command.summary);
  }
  std::fprintf(out, "\n'subtask COMMAND --help' describes one command.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(stdout);
    return 0;
  }
  const auto it = commands().find(name);
  if (it == commands().end()) {
    std::fprintf(stderr, "subtask: unknown command '%s'\n\n", name.c_str());
    usage(stderr);
    return 2;
  }
  try {
    return it->second.run(subtask::cli::Args(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask %s: %s\n", name.c_str(), e.what());
    return 1;
  }
}
