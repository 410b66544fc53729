// `subtask sweep CONFIG --set KEY=V1,V2,... [--set ...] [--out DIR] [--jobs N] [--quiet]`: runs
// a grid of in-process runs (sweep_grid.hpp), a worker thread per core, each point in a folder of
// its own with its summary.json and timeseries.csv, and tabulates their summaries (sweep.csv,
// sweep.md) with a figure per metric. Resumable: a point whose summary.json is complete is not
// run again, so an interrupted sweep goes on where it stopped.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "python_script.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "sweep_grid.hpp"

namespace subtask::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct SweepOptions {
  std::string config_path, out = "sweep";
  std::vector<std::string> sets;
  unsigned jobs = 0;  // 0: one per core
  bool quiet = false;
};

// The columns taken from each point's summary.json (docs/recording.md lists its fields):
// a number, or the largest element of an array (max_abs_error_mm: x, y, z).
struct Metric {
  const char* column;
  const char* field;
  double of(const json& summary) const {
    const json& v = summary.at(field);
    if (!v.is_array()) return v.get<double>();
    double largest = v.at(0).get<double>();
    for (const json& e : v) largest = std::max(largest, e.get<double>());
    return largest;
  }
};
const std::vector<Metric> kMetrics{
    {"max_error_mm", "max_abs_error_mm"}, {"rms_error_mm", "rms_error_mm"},
    {"mean_qd_norm", "mean_qd_norm"},     {"max_joint_speed_ratio", "max_joint_speed_ratio"},
    {"mean_manipulability", "mean_manipulability"}, {"min_manipulability", "min_manipulability"},
    {"max_eN_norm", "max_eN_norm"},       {"final_eN_norm", "final_eN_norm"},
};

// A point's summary if its run finished (the summary is written last, whole) and it holds
// every field the tables take; else nothing, and the point runs (again).
std::optional<json> finished(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return std::nullopt;
  json s = json::parse(in, nullptr, false);
  try {
    for (const Metric& m : kMetrics) m.of(s);
    s.at("safety").at("ok").get<bool>();
    s.at("state_sha256").get<std::string>();
  } catch (const json::exception&) {  // discarded (not JSON), cut short, or not a summary
    return std::nullopt;
  }
  return s;
}

// DIR/sweep.json names the sweep a folder holds; another sweep may not resume into it.
bool claim(const fs::path& out, const json& identity) {
  const fs::path file = out / "sweep.json";
  if (fs::exists(file)) {
    std::ifstream in(file);
    const json held = json::parse(in, nullptr, false);
    if (held != identity) {
      std::fprintf(stderr, "subtask sweep: %s holds another sweep (%s), not %s: give another --out\n",
                   file.c_str(), held.is_discarded() ? "not valid JSON" : held.dump().c_str(), identity.dump().c_str());
      return false;
    }
    return true;
  }
  std::ofstream(file) << identity.dump(2) << "\n";
  return true;
}

std::string number(double v, const char* format) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// sweep.csv (full precision) and sweep.md (the table, the fixed overrides and the figures).
void write_tables(const SweepOptions& o, const SweepGrid& grid, const std::vector<json>& summaries) {
  std::ofstream csv(fs::path(o.out) / "sweep.csv"), md(fs::path(o.out) / "sweep.md");
  std::string header, rule;
  for (const SweepAxis& a : grid.axes) {
    csv << a.key << ',';
    header += "| " + a.key + " ";
    rule += "|---";
  }
  for (const Metric& m : kMetrics) {
    csv << m.column << ',';
    header += std::string("| ") + m.column + " ";
    rule += "|---";
  }
  csv << "safe,state_sha256\n";
  md << "# Sweep of " << o.config_path << "\n\n";
  if (!grid.fixed.empty()) {
    md << "Every point with";
    for (const std::string& f : grid.fixed) md << " `" << f << "`";
    md << ".\n\n";
  }
  md << header << "| safe | state_sha256 |\n" << rule << "|---|---|\n";
  for (std::size_t i = 0; i < grid.points.size(); ++i) {
    const json& s = summaries[i];
    for (const std::string& ov : grid.points[i].overrides) {
      const std::string value = ov.substr(ov.find('=') + 1);
      csv << '"' << value << "\",";
      md << "| " << value << " ";
    }
    for (const Metric& m : kMetrics) {
      csv << number(m.of(s), "%.17g") << ',';
      md << "| " << number(m.of(s), "%.4g") << " ";
    }
    const bool safe = s["safety"]["ok"].get<bool>();
    const std::string hash = s["state_sha256"].get<std::string>();
    csv << (safe ? "yes" : "no") << ',' << hash << '\n';
    md << "| " << (safe ? "yes" : "**no**") << " | `" << hash.substr(0, 12) << "` |\n";
  }
  md << "\nEach point's folder (`" << grid.points.front().name << "`, ...) holds its summary.json and "
     << "timeseries.csv.\n";
  for (const Metric& m : kMetrics) md << "\n![" << m.column << "](sweep_" << m.column << ".png)\n";
  if (!csv || !md) throw std::runtime_error(o.out + ": cannot write sweep.csv and sweep.md");
}

int sweep(const SweepOptions& o) {
  SweepGrid grid;
  std::vector<runtime::RunConfig> configs;  // one per point, all loaded first: a bad value ends nothing midway
  try {
    grid = make_sweep_grid(o.sets);
    if (grid.axes.empty()) throw std::invalid_argument("nothing to sweep: give a --set KEY=V1,V2,...");
    for (const SweepPoint& p : grid.points) {
      std::vector<std::string> overrides = grid.fixed;
      overrides.insert(overrides.end(), p.overrides.begin(), p.overrides.end());
      try {
        configs.push_back(runtime::load_run_config(o.config_path, overrides));
      } catch (const std::exception& e) {
        throw std::invalid_argument("point " + p.name + ": " + e.what());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask sweep: %s\n", e.what());
    return runtime::kExitUsage;
  }
  fs::create_directories(o.out);
  if (!claim(o.out, json{{"config", fs::absolute(o.config_path).lexically_normal().string()}, {"set", o.sets}})) {
    return runtime::kExitUsage;
  }

  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < grid.points.size(); ++i) {
    if (!finished(fs::path(o.out) / grid.points[i].name)) todo.push_back(i);
  }
  const unsigned workers = std::max(1u, std::min<unsigned>(o.jobs ? o.jobs : std::thread::hardware_concurrency(),
                                                           static_cast<unsigned>(todo.size())));
  if (!o.quiet) {
    std::fprintf(stderr, "[sweep] %zu points: %zu done before, %zu to run on %u worker%s\n", grid.points.size(),
                 grid.points.size() - todo.size(), todo.size(), workers, workers == 1 ? "" : "s");
  }
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // the messages and the failures
  std::vector<std::string> failures;
  std::size_t finished_count = 0;
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers; ++w) {
    threads.emplace_back([&] {
      for (std::size_t t; (t = next++) < todo.size();) {
        const SweepPoint& p = grid.points[todo[t]];
        const auto start = std::chrono::steady_clock::now();
        std::string error;
        try {
          const fs::path dir = fs::path(o.out) / p.name;
          fs::create_directories(dir);
          runtime::run_in_process(configs[todo[t]], dir.string());
        } catch (const std::exception& e) {  // RunError, a folder that cannot be written
          error = e.what();
        }
        std::lock_guard<std::mutex> lock(mutex);
        ++finished_count;
        if (!error.empty()) failures.push_back(p.name + ": " + error);
        if (!o.quiet || !error.empty()) {
          std::fprintf(stderr, "[sweep %zu/%zu] %s: %s (%.1f s)\n", finished_count, todo.size(), p.name.c_str(),
                       error.empty() ? "done" : error.c_str(),
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  if (!failures.empty()) {
    std::fprintf(stderr, "subtask sweep: %zu of %zu points did not finish (run the sweep again to retry them):\n",
                 failures.size(), grid.points.size());
    for (const std::string& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
    return runtime::kExitFailure;
  }
  std::vector<json> summaries;
  for (const SweepPoint& p : grid.points) summaries.push_back(*finished(fs::path(o.out) / p.name));
  write_tables(o, grid, summaries);
  if (!run_python_script("subtask sweep", "subtask_sweep_plot.py",
                         {(fs::path(o.out) / "sweep.csv").string(), o.out, std::to_string(grid.axes.size())})) {
    return runtime::kExitFailure;
  }
  std::printf("%s\n", (fs::path(o.out) / "sweep.md").c_str());
  return runtime::kExitOk;
}

}  // namespace

Run sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  app.footer(
      "Runs CONFIG in process for every combination of the --set values (KEY=V1,V2,...; a single\n"
      "value applies to every point), a worker thread per core, each point in DIR/KEY=V,...\n"
      "with its summary.json and timeseries.csv. Writes DIR/sweep.csv and DIR/sweep.md (a row per\n"
      "point: error, joint motion, manipulability, |eN_dot|, whether it stayed in its limits) and\n"
      "DIR/sweep_METRIC.png against the first swept key. Run again, it skips the finished points.\n"
      "A point that left its limits is a result (safe: no); exit 1 if a point could not run.\n"
      "Needs /usr/bin/python3 with numpy and matplotlib for the figures.");
  app.add_option("CONFIG", o->config_path, "the run config (JSON; docs/configuration.md lists every key)")->required();
  app.add_option("--set", o->sets, "a key and its values, e.g. --set controller.k=0,50,500 (repeatable)")
      ->type_name("KEY=V1,V2,...")
      ->required();
  app.add_option("--out", o->out, "where the points and tables go (default: sweep)")->type_name("DIR");
  app.add_option("--jobs", o->jobs, "worker threads (default: one per core)")->check(CLI::Range(1u, 256u));
  app.add_flag("--quiet", o->quiet, "no progress on stderr");
  return [o] { return sweep(*o); };
}

}  // namespace subtask::cli
