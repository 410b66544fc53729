// A whole run in one process: plant, controller and trajectory wired by direct calls through
// the same components the DDS nodes use. It is the reference a DDS run is compared against.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "subtask/runtime/components.hpp"

namespace subtask::runtime {

// A run that could not finish (a controller or plant fault); the message names the step.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Called now and then with the fraction done and the latest position error norm [m].
using Progress = std::function<void(double fraction, double error_norm)>;

// One step of an in-process run: the state it started from, what the trajectory, controller and
// plant made of it, the controller's update time and the plant's safety supervisor after it.
struct StepRecord {
  const JointState& state;
  const Setpoint& setpoint;
  const JointTorque& torque;
  const ControllerStatus& status;
  double compute_us;  // wall time of the controller's update [us]
  const PlantStepStatus& plant_status;
  const SafetySupervisor& safety;
};

// Sees a run step by step (the Python front end keeps the steps, `subtask sim` records them).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void step(const StepRecord& step) = 0;  // after each step
  virtual void end(const JointState&) {}          // the run's final state, after the last step
};

// Runs config.steps() steps on the plant of plant.engine (subtask/plant_engine.hpp); writes
// out_dir/summary.json and timeseries.csv unless out_dir is empty. Returns the summary.
nlohmann::json run_in_process(const RunConfig& config, const std::string& out_dir, const Progress& progress = {},
                              RunObserver* observer = nullptr);

}  // namespace subtask::runtime
