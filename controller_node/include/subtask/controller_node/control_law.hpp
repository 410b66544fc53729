// What a controller node computes its torques with: the config's general subtask controller
// (controller_node's), or a law of one's own on the controller node kit (controller_node.hpp).
#pragma once

#include <memory>
#include <string>

#include "subtask/runtime/components.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::controller_node {

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  // The torque out.tau [N m] (n values) for `state` with `setpoint` (in B, the run's task
  // rows), and what the law reports of it (status: e and ed of the task's rows and eN_dot of n,
  // or left empty). False if the inputs were not finite: the torque is then zero. May throw
  // (std::exception) to end the run with its message.
  virtual bool compute(const runtime::JointState& state, const runtime::Setpoint& setpoint, runtime::JointTorque& out,
                       ControllerStatus& status) = 0;
  // A controller_command's changes: the subtask `name` ("": unchanged), and the gains kp
  // [1/s^2] and kv [1/s] (< 0: unchanged), already held to the config's ranges. Throws
  // (std::exception) to refuse the command, naming why, and then has changed nothing.
  virtual void command(const std::string& subtask, double kp, double kv) = 0;
  // What controller_status reports as the law's subtask, and its gains now.
  virtual const std::string& subtask() const = 0;
  virtual double kp() const = 0;
  virtual double kv() const = 0;
};

// A law that keeps what it reports itself: the config's subtask and gains, then those of each
// command it applied. Its apply() makes a command's changes, or throws to refuse it (the front
// ends' laws: the C ABI's callbacks, Python's objects).
class CommandedLaw : public ControlLaw {
 public:
  explicit CommandedLaw(const runtime::RunConfig& config);
  void command(const std::string& subtask, double kp, double kv) final;
  const std::string& subtask() const final { return subtask_; }
  double kp() const final { return kp_; }
  double kv() const final { return kv_; }

 protected:
  virtual void apply(const std::string& subtask, double kp, double kv) = 0;

 private:
  std::string subtask_;
  double kp_, kv_;
};

// The config's general subtask controller (Eq. 9 with Eq. 14, the subtask of
// controller.subtask): every command applies.
std::unique_ptr<ControlLaw> subtask_controller_law(const runtime::RunConfig& config);

}  // namespace subtask::controller_node
