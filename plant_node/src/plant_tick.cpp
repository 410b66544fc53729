#include "subtask/plant_node/plant_tick.hpp"

#include <algorithm>

namespace subtask::plant_node {

void describe_safety(const SafetySupervisor& safety, PlantTick& tick) {
  tick.tripped_now = safety.tripped() && tick.safe_state == SafeState::none;
  tick.safe_state = safety.state();
  // The text changes twice at most: to the first limit left, then to the trip's reason.
  if (!tick.tripped_now && (tick.message[0] != '\0' || safety.first_violation().empty())) return;
  const std::string& text = safety.tripped() ? safety.reason() : safety.first_violation();
  const std::size_t n = std::min(text.size(), tick.message.size() - 1);
  std::copy_n(text.data(), n, tick.message.data());
  tick.message[n] = '\0';
}

runtime::JointState measured_state(const Device& device, long k, double dt) {
  return runtime::JointState{k, static_cast<double>(k) * dt, device.q(), device.qd()};
}

void take_step(Device& device, SafetySupervisor& safety, double dt, long k, const VectorN& tau, PlantTick& tick) {
  tick.k = k;
  tick.t = static_cast<double>(k) * dt;
  tick.tau = tau;
  tick.step = safety.step(device, k, tau);
  tick.clamped_steps += tick.step.clamped;
  describe_safety(safety, tick);
  tick.state = measured_state(device, k + 1, dt);
}

}  // namespace subtask::plant_node
