// A Google Benchmark reporter that prints the usual table and keeps, per benchmark, the median
// real time (or the single run's, without repetitions) and its counters, for a JSON line.
#pragma once

#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>
#include <string>

namespace subtask::bench {

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (median || (run.run_type == Run::RT_Iteration && run.repetitions <= 1)) {
        auto& entry = results[run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args)];
        entry["ns"] = run.GetAdjustedRealTime();
        for (const auto& [name, counter] : run.counters) entry[name] = counter.value;
      }
    }
  }
  // {"name": {"ns": median real time [ns], counter: value, ...}, ...}
  nlohmann::json results = nlohmann::json::object();
};

}  // namespace subtask::bench
