// The controller update per subtask, and the in-process run's real-time factor at 1 kHz.
// Prints Google Benchmark's table, then one JSON line with the medians.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "median_reporter.hpp"
#include "subtask.h"
#include "subtask/runtime/components.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/simbody/simbody_plant.hpp"

namespace subtask::bench {
namespace {

runtime::RunConfig config(const std::string& subtask) {
  return runtime::load_run_config(SUBTASK_SOURCE_DIR "/configs/paper_sim1.json",
                                  {"controller.subtask=\"" + subtask + "\""});
}

void controller_update(benchmark::State& st, const std::string& subtask) {
  const runtime::RunConfig c = config(subtask);
  runtime::ControllerComponent controller(c);
  const runtime::TrajectoryComponent trajectory(c);
  runtime::JointState state{0, 0.0, c.q0, VectorN::Constant(c.model.dof, 0.1)};
  const runtime::Setpoint sp = trajectory.at(3000);
  runtime::JointTorque out;
  ControllerStatus status;
  for (auto _ : st) {
    controller.compute(state, sp, out, status);
    benchmark::DoNotOptimize(out.tau.data());
  }
}

// The same update through the C ABI (c/include/subtask.h), with the same config, state and
// setpoint: the difference is the ABI's cost.
void c_abi_controller_update(benchmark::State& st, const std::string& subtask) {
  const runtime::RunConfig c = config(subtask);
  subtask_model* model = nullptr;
  subtask_controller* controller = nullptr;
  const VectorN& K_N = c.controller.params.K_N;  // the same value on every joint in the paper's configs
  subtask_controller_params params{subtask.c_str(), c.controller.params.kp, c.controller.params.kv,
                                   K_N.size() > 0 ? K_N[0] : kPaperNullSpaceGain, c.controller.gains.manipulability,
                                   c.controller.params.coriolis_compensation,
                                   c.controller.params.null_space_law == NullSpaceLaw::exact ? SUBTASK_NULL_SPACE_LAW_EXACT
                                                                                             : SUBTASK_NULL_SPACE_LAW_PAPER,
                                   SUBTASK_TASK_POSITION};
  if (subtask_model_load(c.urdf_path.c_str(), nullptr, nullptr, &model) != SUBTASK_OK ||
      subtask_controller_new(model, &params, &controller) != SUBTASK_OK) {
    st.SkipWithError(subtask_last_error());
    return;
  }
  const VectorN qd = VectorN::Constant(c.model.dof, 0.1);
  const runtime::Setpoint sp = runtime::TrajectoryComponent(c).at(3000);
  double tau[kMaxJoints];
  subtask_controller_status status;
  for (auto _ : st) {
    subtask_controller_update(controller, c.q0.data(), qd.data(), sp.value.x.data(), sp.value.xd.data(),
                              sp.value.xdd.data(), tau, &status);
    benchmark::DoNotOptimize(tau);
  }
  subtask_controller_free(controller);
  subtask_model_free(model);
}

void plant_step(benchmark::State& st) {
  const runtime::RunConfig c = config("none");
  simbody::SimbodyPlant plant(c.model, c.plant);
  plant.reset(c.q0, VectorN::Zero(c.model.dof));
  const VectorN tau = VectorN::Constant(c.model.dof, 0.5);
  for (auto _ : st) benchmark::DoNotOptimize(plant.step(tau));
}

// A whole paper run (12 s simulated at 1 kHz); reports the real-time factor.
void in_process_run(benchmark::State& st, const std::string& subtask) {
  const runtime::RunConfig c = config(subtask);
  double rtf = 0.0;
  for (auto _ : st) rtf = runtime::run_in_process(c, "")["real_time_factor"].get<double>();
  st.counters["real_time_factor"] = rtf;
}


}  // namespace
}  // namespace subtask::bench

using subtask::bench::controller_update;
using subtask::bench::c_abi_controller_update;
using subtask::bench::in_process_run;
BENCHMARK_CAPTURE(controller_update, none, "none")->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(controller_update, min_motion, "min_motion")->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(controller_update, manipulability, "manipulability")->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(controller_update, joint_limits, "joint_limits")->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(c_abi_controller_update, manipulability, "manipulability")->Unit(benchmark::kNanosecond);
BENCHMARK(subtask::bench::plant_step)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(in_process_run, none, "none")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(in_process_run, manipulability, "manipulability")->Unit(benchmark::kMillisecond)->Iterations(1);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  subtask::bench::MedianReporter collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  std::printf("%s\n", collector.results.dump().c_str());
  benchmark::Shutdown();
}
