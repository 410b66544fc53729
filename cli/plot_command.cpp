// `subtask plot RUN_DIR... [--out DIR]`: the paper's figures and a comparison report from
// recorded runs (each RUN_DIR as `subtask run --out` or `subtask sim --out` writes it: run.mcap
// and summary.json).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdlib.h>

#include "arm_frames.hpp"
#include "commands.hpp"
#include "subtask/runtime/python_script.hpp"
#include "subtask/recording/csv_export.hpp"
#include "subtask/runtime/exit_codes.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kDescription =
    "Draws the paper's figures (trajectory, errors, joint velocities, torques, |qd|,\n"
    "manipulability, |eN_dot|) and the arm itself at six instants of each run as PNG files, and\n"
    "writes DIR/report.md with a table comparing the runs. Each RUN_DIR is what `subtask run` or\n"
    "`subtask sim` wrote with --out RUN_DIR (run.mcap and summary.json). Needs /usr/bin/python3\n"
    "with numpy and matplotlib.";

struct PlotOptions {
  std::vector<std::string> runs;
  std::string out = "figures";
  bool keep_csv = false;
};

constexpr int kArmInstants = 6;  // arm poses drawn per run

// Exports each run's recording to CSV (in `csv_root`), then runs the plotting script.
int plot(const PlotOptions& o, const std::string& csv_root) {
  std::vector<std::string> pairs;
  try {
    for (const std::string& run : o.runs) {
      const std::string summary = run + "/summary.json";
      std::ifstream in(summary);
      if (!in) throw std::runtime_error(summary + ": cannot open (is " + run + " a `subtask run --out` or `sim --out` folder?)");
      if (!nlohmann::json::accept(in)) throw std::runtime_error(summary + ": not valid JSON");
      const std::string csv = csv_root + "/" + std::filesystem::path(run).lexically_normal().filename().string();
      const recording::McapContents recording = recording::read_mcap(run + "/run.mcap");
      recording::export_csv(recording, csv);
      if (!write_arm_frames(recording, csv + "/arm_frames.csv", kArmInstants)) {
        std::fprintf(stderr, "subtask plot: %s/run.mcap describes no robot: no arm figure for it\n", run.c_str());
      }
      pairs.push_back(run + ":" + csv);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask plot: %s\n", e.what());
    return runtime::kExitUsage;
  }
  std::vector<std::string> args{o.out};
  args.insert(args.end(), pairs.begin(), pairs.end());
  if (!runtime::run_python_script("subtask plot", "subtask_plot.py", args)) return runtime::kExitFailure;
  return runtime::kExitOk;
}

}  // namespace

Run plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  app.footer(kDescription);
  app.add_option("RUN_DIR", o->runs, "`subtask run --out` or `subtask sim --out` folders")->required();
  app.add_option("--out", o->out, "where the figures and report.md go (default: figures)")->type_name("DIR");
  app.add_flag("--keep-csv", o->keep_csv, "keep each run's recording as CSV, in DIR/csv/RUN (tens of MB)");
  return [o] {
    if (o->keep_csv) return plot(*o, o->out + "/csv");
    std::string scratch = (std::filesystem::temp_directory_path() / "subtask-plot-XXXXXX").string();
    if (!mkdtemp(scratch.data())) throw std::runtime_error("cannot make a scratch folder in " + scratch);
    const int code = plot(*o, scratch);
    std::filesystem::remove_all(scratch);
    return code;
  };
}

}  // namespace subtask::cli
