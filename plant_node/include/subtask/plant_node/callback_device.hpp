// A device of two callbacks: the shape of a driver written in another language (the C ABI's
// subtask_device, and through it Rust's Device; Python's). Each cycle the kit calls `wait`
// (block for the arm's next cycle and fill in the measured state), then `command`. The first
// cycle comes in the constructor, so that the run starts from the state the arm measured.
#pragma once

#include <functional>
#include <string>

#include "subtask/plant_node/device.hpp"

namespace subtask::plant_node {

class CallbackDevice final : public Device {
 public:
  // Blocks for at most timeout_s [s] until the arm's next cycle begins and fills in q [rad] and
  // qd [rad/s], which come sized to the robot's joints; false if the arm was silent.
  using Wait = std::function<bool(double timeout_s, VectorN& q, VectorN& qd)>;
  // This cycle's command through the supervisor: tau [N m], or nullptr to brake every joint.
  // Must not block.
  using Command = std::function<void(const VectorN* tau)>;

  // Waits up to dds.peer_timeout for the first cycle; std::runtime_error naming the device if
  // none comes or its state is not finite.
  CallbackDevice(std::string name, Wait wait, Command command, const runtime::RunConfig& config);

  std::string name() const override { return name_; }
  bool can_lockstep() const override { return false; }
  // A measured state that is not finite ends the cycles (the kit's safe state, naming it) and
  // is not taken: q() and qd() keep the last finite one.
  bool wait_cycle(Clock::time_point deadline) override;
  PlantStepStatus step(const VectorN& tau) override;
  PlantStepStatus step_braked() override;
  const VectorN& q() const override { return q_; }
  const VectorN& qd() const override { return qd_; }
  std::string fault() const override { return fault_; }

 private:
  bool take(double timeout_s);

  std::string name_;
  Wait wait_;
  Command command_;
  VectorN q_, qd_;                  // the newest finite measured state
  VectorN q_measured_, qd_measured_;  // what the last wait filled in
  std::string fault_;
};

}  // namespace subtask::plant_node
