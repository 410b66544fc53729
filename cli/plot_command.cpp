// `subtask plot RUN_DIR... [--out DIR]`: the paper's figures and a comparison report from
// recorded runs (each RUN_DIR as `subtask run --out` writes it: run.mcap and summary.json).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sys/wait.h>

#include "commands.hpp"
#include "subtask/recording/csv_export.hpp"

extern char** environ;

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask plot RUN_DIR... [--out DIR]\n"
    "Draws the paper's figures (trajectory, errors, joint velocities, torques, |qd|,\n"
    "manipulability, |eN_dot|) as PNG files and writes DIR/report.md with a table comparing the\n"
    "runs. Each RUN_DIR is one `subtask run --out RUN_DIR` (run.mcap and summary.json).\n"
    "Default DIR: figures. Needs /usr/bin/python3 with numpy and matplotlib.\n";

constexpr const char* kPython = "/usr/bin/python3";

}  // namespace

int plot_command(const Args& args) {
  std::vector<std::string> runs;
  std::string out = "figures";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (args[i] == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (args[i].rfind("--", 0) != 0) {
      runs.push_back(args[i]);
    } else {
      std::fprintf(stderr, "subtask plot: unexpected argument '%s'\n%s", args[i].c_str(), kUsage);
      return 2;
    }
  }
  if (runs.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  std::vector<std::string> pairs;
  try {
    for (const std::string& run : runs) {
      const std::string summary = run + "/summary.json";
      std::ifstream in(summary);
      if (!in) throw std::runtime_error(summary + ": cannot open (is " + run + " a `subtask run --out` folder?)");
      if (!nlohmann::json::accept(in)) throw std::runtime_error(summary + ": not valid JSON");
      const std::string csv = out + "/csv/" + std::filesystem::path(run).lexically_normal().filename().string();
      recording::export_csv(recording::read_mcap(run + "/run.mcap"), csv);
      pairs.push_back(run + ":" + csv);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask plot: %s\n", e.what());
    return 2;
  }
  const std::string script = SUBTASK_PLOT_SCRIPT;
  std::vector<std::string> argv_s{kPython, script, out};
  argv_s.insert(argv_s.end(), pairs.begin(), pairs.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "subtask plot: cannot run %s\n", kPython);
    return 1;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "subtask plot: %s failed\n", script.c_str());
    return 1;
  }
  return 0;
}

}  // namespace subtask::cli
