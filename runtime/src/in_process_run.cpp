#include "subtask/runtime/in_process_run.hpp"

#include <chrono>

#include "subtask/runtime/components.hpp"
#include "subtask/runtime/run_recorder.hpp"

namespace subtask::runtime {

nlohmann::json run_in_process(const RunConfig& config, const std::string& out_dir, const Progress& progress,
                              RunObserver* observer) {
  TrajectoryComponent trajectory(config);
  ControllerComponent controller(config);
  PlantComponent plant(config);
  RunRecorder recorder(config, out_dir);

  const long steps = config.steps();
  const long report_every = std::max(1L, steps / 100);
  JointTorque torque;
  ControllerStatus status;
  const auto start = std::chrono::steady_clock::now();
  // A run the supervisor tripped ends once its safe phase is over.
  for (long k = 0; k < steps && !plant.safe_phase_over(); ++k) {
    const JointState state = plant.state();
    recorder.add_state(state);
    const Setpoint setpoint = trajectory.at(state.k);
    const auto update_start = std::chrono::steady_clock::now();
    if (!controller.compute(state, setpoint, torque, status)) {
      throw RunError("step " + std::to_string(k) + ": the controller got a non-finite input");
    }
    const double compute_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - update_start).count();
    const PlantStepStatus ps = plant.apply(torque);
    recorder.add_step(state, setpoint, torque, status, ps);
    if (observer) observer->step({state, setpoint, torque, status, compute_us, ps, plant.safety()});
    if (progress && (k % report_every == 0)) {
      progress(static_cast<double>(k) / static_cast<double>(steps), status.e.norm());
    }
  }
  const JointState final_state = plant.state();
  recorder.add_state(final_state);
  if (observer) observer->end(final_state);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) progress(1.0, status.e.norm());
  return recorder.finish(wall, safety_report(plant.safety()));
}

}  // namespace subtask::runtime
