#include "subtask/plant_node/callback_device.hpp"

#include <algorithm>
#include <stdexcept>

namespace subtask::plant_node {

CallbackDevice::CallbackDevice(std::string name, Wait wait, Command command, const runtime::RunConfig& config)
    : name_(std::move(name)), wait_(std::move(wait)), command_(std::move(command)),
      q_(VectorN::Zero(config.model.dof)), qd_(VectorN::Zero(config.model.dof)),
      q_measured_(VectorN::Zero(config.model.dof)), qd_measured_(VectorN::Zero(config.model.dof)) {
  if (!take(config.dds.peer_timeout)) {
    throw std::runtime_error(name_ + (fault_.empty() ? " began no cycle within dds.peer_timeout (" +
                                                           std::to_string(config.dds.peer_timeout) + " s)"
                                                     : " " + fault_));
  }
}

bool CallbackDevice::take(double timeout_s) {
  if (!fault_.empty() || !wait_(timeout_s, q_measured_, qd_measured_)) return false;
  if (!q_measured_.allFinite() || !qd_measured_.allFinite()) {
    fault_ = "measured a state that is not finite";
    return false;
  }
  q_ = q_measured_;
  qd_ = qd_measured_;
  return true;
}

bool CallbackDevice::wait_cycle(Clock::time_point deadline) {
  return take(std::max(0.0, std::chrono::duration<double>(deadline - Clock::now()).count()));
}

PlantStepStatus CallbackDevice::step(const VectorN& tau) {
  command_(&tau);
  return {};
}

PlantStepStatus CallbackDevice::step_braked() {
  command_(nullptr);
  return {};
}

}  // namespace subtask::plant_node
