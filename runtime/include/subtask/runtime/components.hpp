// The three components of a run, as the DDS nodes and the in-process run both use them. They
// exchange plain samples that mirror the IDL topics; each sample carries the step index k and
// the simulated time t = k dt.
#pragma once

#include <cstdint>
#include <memory>

#include "subtask/plant.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::runtime {

struct JointState {
  std::int64_t k = 0;
  double t = 0.0;  // [s]
  VectorN q;       // [rad]
  VectorN qd;      // [rad/s]
};

struct JointTorque {
  std::int64_t k = 0;
  double t = 0.0;
  VectorN tau;  // [N m]
};

struct Setpoint {
  std::int64_t k = 0;
  double t = 0.0;
  TaskSetpoint value;  // in B
};

// Streams the desired end-effector motion, in the rows of the run's task (xd and xdd of size 3
// for the position task, 6 for the pose).
class TrajectoryComponent {
 public:
  explicit TrajectoryComponent(const RunConfig& config);
  Setpoint at(std::int64_t k) const;  // for step k, at t = k dt

 private:
  double dt_;
  ClosedCurveTrajectory curve_;
};

// Runs the subtask controller on each state.
class ControllerComponent {
 public:
  explicit ControllerComponent(const RunConfig& config);
  // False if the inputs were not finite (tau is then zero).
  bool compute(const JointState& state, const Setpoint& setpoint, JointTorque& out,
               ControllerStatus& status);
  // Switches the subtask; throws ConfigError for an unknown name.
  void set_subtask(const std::string& name);
  ControllerParams& params() { return controller_.params(); }  // gains, changeable between steps
  const ControllerParams& params() const { return controller_.params(); }

 private:
  const RunConfig& config_;
  SubtaskController controller_;
};

// Owns the arm and its clock, under its safety supervisor (subtask/safety.hpp); starts it at
// the config's q0, at rest. The arm is config.plant_model on the plant.engine of the program's
// engines (subtask/plant_engine.hpp).
class PlantComponent {
 public:
  explicit PlantComponent(const RunConfig& config);
  JointState state() const;
  // One step under `torque`, or in the safe state once a fault has tripped it.
  PlantStepStatus apply(const JointTorque& torque);
  // The command was lost (`reason` names who fell silent): the safe state from this step on.
  void command_lost(const std::string& reason);
  const SafetySupervisor& safety() const { return safety_; }
  // In the safe state and done with it: the run ends (kExitUnsafe).
  bool safe_phase_over() const { return safety_.safe_phase_over(*plant_); }

 private:
  std::unique_ptr<Plant> plant_;
  SafetySupervisor safety_;
};

}  // namespace subtask::runtime
