// The grid of a parameter sweep: each `--set KEY=V1,V2,...` is an axis (a single value is an
// override every point shares), and the points are every combination, the first axis varying
// slowest. A value may itself hold commas inside brackets (a per-joint list: K_N=[1,2,3,4,5,6,7]).
#pragma once

#include <string>
#include <vector>

namespace subtask::runtime {

struct SweepAxis {
  std::string key;                  // a config key path, "controller.k"
  std::vector<std::string> values;  // as written, "500"
};

struct SweepPoint {
  std::vector<std::string> overrides;  // "controller.k=500", one per axis
  std::string name;  // its folder: the overrides joined by ",", any "/" as "_"
};

struct SweepGrid {
  std::vector<std::string> fixed;  // the single-valued --set, as given
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;
};

// Throws std::invalid_argument naming the --set that is no KEY=VALUE, has an empty value or
// repeats a key.
SweepGrid make_sweep_grid(const std::vector<std::string>& sets);

}  // namespace subtask::runtime
