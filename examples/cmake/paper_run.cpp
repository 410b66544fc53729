// One in-process run of a config, on the installed subtask libraries: the arm, the general
// subtask controller and the trajectory of the config, with Simbody as the plant. Prints the
// summary's tracking error and the state stream's digest (the same as `subtask sim` gives).
#include <algorithm>
#include <cstdio>
#include <exception>

#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/run_config.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: paper_run CONFIG [KEY=VALUE...]\n");
    return 2;
  }
  try {
    const subtask::runtime::RunConfig config = subtask::runtime::load_run_config(argv[1], {argv + 2, argv + argc});
    const nlohmann::json summary = subtask::runtime::run_in_process(config, "");
    double worst = 0.0;  // [mm], over the three axes
    for (const auto& e : summary["max_abs_error_mm"]) worst = std::max(worst, e.get<double>());
    std::printf("%ld steps, max |e| %.4f mm, state_sha256 %s\n", summary["steps"].get<long>(), worst,
                summary["state_sha256"].get<std::string>().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paper_run: %s\n", e.what());
    return 1;
  }
  return 0;
}
