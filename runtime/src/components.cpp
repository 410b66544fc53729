#include "subtask/runtime/components.hpp"

#include "subtask/kinematics.hpp"
#include "subtask/plant_engine.hpp"

namespace subtask::runtime {
namespace {

// The trajectory, from E's pose at q0.
ClosedCurveTrajectory trajectory_from_start(const RunConfig& config) {
  Kinematics kin;
  update_kinematics(config.model, config.q0, kin);
  return ClosedCurveTrajectory(kin.p_BE, kin.R_BE, config.trajectory, config.controller.params.task);
}

std::unique_ptr<Subtask> subtask_named(const RunConfig& config, const std::string& name) {
  std::unique_ptr<Subtask> subtask = make_subtask(name, config.controller.gains);
  if (!subtask) {
    throw ConfigError("unknown subtask '" + name + "' (known: " + subtask_name_list() + ")");
  }
  return subtask;
}

}  // namespace

TrajectoryComponent::TrajectoryComponent(const RunConfig& config)
    : dt_(config.plant.dt), curve_(trajectory_from_start(config)) {}

Setpoint TrajectoryComponent::at(std::int64_t k) const {
  Setpoint sp;
  sp.k = k;
  sp.t = static_cast<double>(k) * dt_;
  curve_.sample(sp.t, sp.value);
  return sp;
}

ControllerComponent::ControllerComponent(const RunConfig& config)
    : config_(config),
      controller_(config.model, config.controller.params,
                  subtask_named(config, config.controller.subtask)) {}

bool ControllerComponent::compute(const JointState& state, const Setpoint& setpoint,
                                  JointTorque& out, ControllerStatus& status) {
  out.k = state.k;
  out.t = state.t;
  return controller_.update(state.q, state.qd, setpoint.value, out.tau, status);
}

void ControllerComponent::set_subtask(const std::string& name) {
  controller_.set_subtask(subtask_named(config_, name));
}

PlantComponent::PlantComponent(const RunConfig& config)
    : plant_(make_plant(config.plant_model, config.plant)), safety_(config.plant_model, config.safety, config.plant.dt) {
  plant_->reset(config.q0, VectorN::Zero(config.model.dof));
}

JointState PlantComponent::state() const {
  return JointState{plant_->step_index(), plant_->time(), plant_->q(), plant_->qd()};
}

PlantStepStatus PlantComponent::apply(const JointTorque& torque) { return safety_.step(*plant_, torque.tau); }

void PlantComponent::command_lost(const std::string& reason) {
  safety_.trip(plant_->step_index(), "step " + std::to_string(plant_->step_index()) + ": " + reason);
}

}  // namespace subtask::runtime
