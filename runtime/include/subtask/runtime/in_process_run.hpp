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

// Called after each step with what the step took and gave (the Python front end keeps them).
using StepObserver = std::function<void(const JointState& state, const Setpoint& setpoint, const JointTorque& torque,
                                        const ControllerStatus& status, const PlantStepStatus& plant_status)>;

// Runs config.steps() steps on the plant `make_plant` makes; writes out_dir/summary.json and
// timeseries.csv unless out_dir is empty. Returns the summary.
nlohmann::json run_in_process(const RunConfig& config, const PlantFactory& make_plant,
                              const std::string& out_dir, const Progress& progress = {},
                              const StepObserver& observer = {});

}  // namespace subtask::runtime
