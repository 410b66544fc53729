#include "subtask/plant_node/simulated_arm.hpp"

#include <thread>

#include "subtask/plant_engine.hpp"

namespace subtask::plant_node {

SimulatedArm::SimulatedArm(const runtime::RunConfig& config, bool realtime)
    : plant_(make_plant(config.plant_model, config.plant)), engine_(config.plant.engine), realtime_(realtime),
      period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.plant.dt))) {
  plant_->reset(config.q0, VectorN::Zero(config.model.dof));
}

bool SimulatedArm::wait_cycle(Clock::time_point deadline) {
  if (!realtime_) return true;
  const Clock::time_point now = Clock::now();
  if (next_ == Clock::time_point{}) next_ = now;  // the clock starts with the first cycle
  next_ += period_;
  if (next_ > deadline) return false;
  std::this_thread::sleep_until(next_);
  const Clock::time_point woke = Clock::now();
  if (woke - next_ > period_) next_ = woke;
  return true;
}

DeviceFactory simulated_arm() {
  return [](const runtime::RunConfig& config) -> std::unique_ptr<Device> {
    return std::make_unique<SimulatedArm>(config, config.mode == dds::Mode::realtime);
  };
}

}  // namespace subtask::plant_node
