// `subtask sweep CONFIG --set KEY=V1,V2,... [--set ...] [--out DIR] [--jobs N] [--point I]
// [--list] [--quiet]`: the points of a sweep (subtask/runtime/sweep.hpp) on worker threads, or
// one point (a task of a job array), then the tables and figures over them.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/runtime/sweep.hpp"

namespace subtask::cli {
namespace {

struct SweepOptions {
  std::string config_path, out = "sweep";
  std::vector<std::string> sets;
  unsigned jobs = 0;  // 0: one per core
  std::optional<std::size_t> point;
  bool list = false, quiet = false;
};

// Runs the points of `todo` on `workers` threads; the failures, each naming its point.
std::vector<std::string> run_points(const runtime::Sweep& sweep, const std::vector<std::size_t>& todo,
                                    unsigned workers, bool quiet) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // the messages and the failures
  std::vector<std::string> failures;
  std::size_t finished_count = 0;
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers; ++w) {
    threads.emplace_back([&] {
      for (std::size_t t; (t = next++) < todo.size();) {
        const std::string& name = sweep.grid().points[todo[t]].name;
        const auto start = std::chrono::steady_clock::now();
        std::string error;
        try {
          sweep.run(todo[t]);
        } catch (const std::exception& e) {  // RunError, a folder that cannot be written
          error = e.what();
        }
        std::lock_guard<std::mutex> lock(mutex);
        ++finished_count;
        if (!error.empty()) failures.push_back(name + ": " + error);
        if (!quiet || !error.empty()) {
          std::fprintf(stderr, "[sweep %zu/%zu] %s: %s (%.1f s)\n", finished_count, todo.size(), name.c_str(),
                       error.empty() ? "done" : error.c_str(),
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  return failures;
}

int sweep(const SweepOptions& o) {
  std::optional<runtime::Sweep> sweep;
  try {
    sweep.emplace(o.config_path, o.sets, o.out);
    if (o.point && *o.point >= sweep->size()) {
      throw std::invalid_argument("--point " + std::to_string(*o.point) + ": the sweep has " +
                                  std::to_string(sweep->size()) + " points, 0 to " + std::to_string(sweep->size() - 1));
    }
    if (o.list) {
      for (std::size_t i = 0; i < sweep->size(); ++i) std::printf("%zu %s\n", i, sweep->grid().points[i].name.c_str());
      return runtime::kExitOk;
    }
    sweep->claim();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "subtask sweep: %s\n", e.what());
    return runtime::kExitUsage;
  } catch (const std::exception& e) {  // a folder that cannot be written
    std::fprintf(stderr, "subtask sweep: %s\n", e.what());
    return runtime::kExitFailure;
  }

  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < sweep->size(); ++i) {
    if ((!o.point || *o.point == i) && !sweep->finished(i)) todo.push_back(i);
  }
  const std::size_t total = o.point ? 1 : sweep->size();
  const unsigned workers = std::max(1u, std::min<unsigned>(o.jobs ? o.jobs : std::thread::hardware_concurrency(),
                                                           static_cast<unsigned>(todo.size())));
  if (!o.quiet) {
    std::fprintf(stderr, "[sweep] %zu point%s: %zu done before, %zu to run on %u worker%s\n", total,
                 total == 1 ? "" : "s", total - todo.size(), todo.size(), workers, workers == 1 ? "" : "s");
  }
  const std::vector<std::string> failures = run_points(*sweep, todo, workers, o.quiet);
  if (!failures.empty()) {
    std::fprintf(stderr, "subtask sweep: %zu of %zu points did not finish (run the sweep again to retry them):\n",
                 failures.size(), total);
    for (const std::string& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
    return runtime::kExitFailure;
  }
  if (o.point) return runtime::kExitOk;  // the tables are the job of a run without --point
  try {
    sweep->tabulate();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask sweep: %s\n", e.what());
    return runtime::kExitFailure;
  }
  std::printf("%s\n", (std::filesystem::path(o.out) / "sweep.md").c_str());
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
      "--point I runs point I alone (a task of a job array; --list numbers them) and no tables.\n"
      "A point that left its limits is a result (safe: no); exit 1 if a point could not run.\n"
      "Needs /usr/bin/python3 with numpy and matplotlib for the figures.");
  app.add_option("CONFIG", o->config_path, "the run config (JSON; docs/configuration.md lists every key)")->required();
  app.add_option("--set", o->sets, "a key and its values, e.g. --set controller.k=0,50,500 (repeatable)")
      ->type_name("KEY=V1,V2,...")
      ->required();
  app.add_option("--out", o->out, "where the points and tables go (default: sweep)")->type_name("DIR");
  app.add_option("--jobs", o->jobs, "worker threads (default: one per core)")->check(CLI::Range(1u, 256u));
  app.add_option("--point", o->point, "run only point I (0 is the first row of sweep.csv) and write no tables")
      ->type_name("I");
  app.add_flag("--list", o->list, "print each point's number and folder, run nothing");
  app.add_flag("--quiet", o->quiet, "no progress on stderr");
  return [o] { return sweep(*o); };
}

}  // namespace subtask::cli
