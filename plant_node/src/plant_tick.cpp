#include "subtask/plant_node/plant_tick.hpp"

#include <algorithm>

namespace subtask::plant_node {

void describe_safety(const SafetySupervisor& safety, PlantTick& tick) {
  tick.tripped_now = safety.tripped() && tick.safe_state == SafeState::none;
  tick.safe_state = safety.state();
  const std::string& text = safety.tripped() ? safety.reason() : safety.first_violation();
  const std::size_t n = std::min(text.size(), tick.message.size() - 1);
  std::copy_n(text.data(), n, tick.message.data());
  tick.message[n] = '\0';
}

}  // namespace subtask::plant_node
