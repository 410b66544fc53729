// Records a run: the time series a plot needs (CSV), the summary statistics and the SHA-256 of
// the exact bytes of the (k, q, qd) state stream.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "subtask/runtime/components.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/runtime/sha256.hpp"

namespace subtask::runtime {

// What the plant's safety supervisor (subtask/safety.hpp) did in a run.
struct SafetyReport {
  std::string safe_state;       // "" (never tripped), "hold" or "brake"
  std::string reason;           // why it tripped
  long tripped_at = -1;         // the step that tripped it
  std::string first_violation;  // the first limit left, also when only reported
  long setpoint_held_from = -1;  // realtime: the controller held the arm from this step (no setpoint)
  // Neither tripped nor outside a limit nor held; otherwise the run exits kExitUnsafe (3).
  bool ok() const { return safe_state.empty() && first_violation.empty() && setpoint_held_from < 0; }
  std::string describe() const;  // one line for a person; "" when ok()
};
SafetyReport safety_report(const SafetySupervisor& supervisor);

class RunRecorder {
 public:
  // Writes `dir`/timeseries.csv as it goes (dir is created); an empty dir records no files.
  RunRecorder(const RunConfig& config, const std::string& dir);

  // Every state the plant reports, in order (including the final one).
  void add_state(const JointState& state);
  // One control step: the state it acted on, its inputs and outputs.
  void add_step(const JointState& state, const Setpoint& setpoint, const JointTorque& torque,
                const ControllerStatus& status, const PlantStepStatus& plant_status);

  // The summary (and dir/summary.json); `wall_s` is the run's wall-clock time, `extra` fields
  // are added to it.
  nlohmann::json finish(double wall_s, const SafetyReport& safety,
                        const nlohmann::json& extra = nlohmann::json::object());

 private:
  const RunConfig& config_;
  std::string dir_;
  std::ofstream csv_;
  Sha256 hash_;
  long steps_ = 0;
  Vector3 max_abs_error_ = Vector3::Zero();
  double sum_sq_error_ = 0.0;
  double max_angle_error_ = 0.0, sum_sq_angle_error_ = 0.0;  // pose task: theta [rad]
  double sum_qd_norm_ = 0.0, max_qd_norm_ = 0.0;
  double sum_manip_ = 0.0, min_manip_ = 0.0;
  double final_eN_ = 0.0, max_eN_ = 0.0;
  double max_speed_ratio_ = 0.0;  // max over steps and joints of |qd_i| / velocity limit
  VectorN max_abs_torque_;
  long clamped_steps_ = 0, outside_limit_steps_ = 0, over_speed_steps_ = 0, damped_steps_ = 0;
};

}  // namespace subtask::runtime
