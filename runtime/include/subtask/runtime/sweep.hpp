// A parameter sweep (docs/sweeps.md): a config run for every point of a grid of `--set`s
// (sweep_grid.hpp), each point in a folder of its own, DIR/KEY=V,..., with the summary.json and
// timeseries.csv of `subtask sim --out`, and tables and figures over them. The folder is all the
// points share, so they may run anywhere: threads of `subtask sweep`, the tasks of a job array
// (`subtask sweep --point I`), Dask workers (Python's subtask.sweep). A point whose summary.json
// is complete is finished and not run again, which is how a stopped sweep resumes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "subtask/runtime/run_config.hpp"
#include "subtask/runtime/sweep_grid.hpp"

namespace subtask::runtime {

class Sweep {
 public:
  // The grid of `sets` over the config at `config_path`, every point's config loaded, so that a
  // bad value ends nothing midway. Throws std::invalid_argument naming the --set or the point
  // ("point controller.k=-5: ..."), or when no --set has two values. Touches no file.
  Sweep(std::string config_path, std::vector<std::string> sets, std::string out_dir);

  std::size_t size() const { return grid_.points.size(); }
  const SweepGrid& grid() const { return grid_; }
  // Point i's overrides as `subtask sim --set` takes them: the fixed ones, then its own.
  std::vector<std::string> overrides(std::size_t i) const;
  std::string folder(std::size_t i) const;  // out_dir/NAME

  // Creates out_dir and names this sweep in out_dir/sweep.json (the config's absolute path and
  // the --sets), written whole at once so that the tasks of a job array may all start together.
  // Throws std::invalid_argument if the folder holds another sweep, naming both.
  void claim() const;
  // Whether point i's summary.json is complete: written whole, with every field the tables take.
  bool finished(std::size_t i) const;
  // Runs point i in this process into its folder. Throws RunError (in_process_run.hpp), or
  // std::runtime_error for a folder that cannot be written.
  void run(std::size_t i) const;
  // out_dir/sweep.csv and sweep.md over every point, then a figure per metric (sweep_METRIC.png,
  // python/subtask_sweep_plot.py on Debian's Python). Throws std::runtime_error naming a point
  // that has not finished, a file that cannot be written or a figure that failed.
  void tabulate() const;

 private:
  std::string config_path_, out_dir_;
  std::vector<std::string> sets_;
  SweepGrid grid_;
  std::vector<RunConfig> configs_;  // one per point
};

}  // namespace subtask::runtime
