// The simulated arm as a device (device.hpp): the plant of plant.engine (subtask/plant_engine.hpp) that starts at the config's
// q0, at rest. In lockstep each cycle is one step, taken at once; in realtime a cycle begins
// every plant.dt of wall time, and a cycle more than a period late starts the clock again from
// then: like a drive, the arm never runs cycles back to back to catch up (the lateness is
// jitter, reported by the node).
#pragma once

#include "subtask/plant_node/device.hpp"
#include "subtask/runtime/components.hpp"

namespace subtask::plant_node {

class SimulatedArm final : public Device {
 public:
  // `realtime`: paced by the wall clock; otherwise by the steps.
  SimulatedArm(const runtime::RunConfig& config, bool realtime);

  std::string name() const override { return "the simulated arm (" + engine_ + ")"; }
  bool can_lockstep() const override { return true; }
  bool state_follows_step() const override { return true; }
  bool wait_cycle(Clock::time_point deadline) override;
  PlantStepStatus step(const VectorN& tau) override { return plant_->step(tau); }
  PlantStepStatus step_braked() override { return plant_->step_braked(); }
  const VectorN& q() const override { return plant_->q(); }
  const VectorN& qd() const override { return plant_->qd(); }

 private:
  std::unique_ptr<Plant> plant_;
  std::string engine_;
  bool realtime_;
  Clock::duration period_;
  Clock::time_point next_{};  // the next cycle's start; zero before the first
};

// The factory of the simulated arm: paced by the wall clock in realtime mode.
DeviceFactory simulated_arm();

}  // namespace subtask::plant_node
