#include "subtask/controller_node/control_law.hpp"

namespace subtask::controller_node {
namespace {

class SubtaskControllerLaw final : public ControlLaw {
 public:
  explicit SubtaskControllerLaw(const runtime::RunConfig& config)
      : controller_(config), subtask_(config.controller.subtask) {}

  bool compute(const runtime::JointState& state, const runtime::Setpoint& setpoint, runtime::JointTorque& out,
               ControllerStatus& status) override {
    return controller_.compute(state, setpoint, out, status);
  }
  void command(const std::string& subtask, double kp, double kv) override {
    if (!subtask.empty()) {  // an unknown name throws here, before any change
      controller_.set_subtask(subtask);
      subtask_ = subtask;
    }
    if (kp >= 0) controller_.params().kp = kp;
    if (kv >= 0) controller_.params().kv = kv;
  }
  const std::string& subtask() const override { return subtask_; }
  double kp() const override { return controller_.params().kp; }
  double kv() const override { return controller_.params().kv; }

 private:
  runtime::ControllerComponent controller_;
  std::string subtask_;
};

}  // namespace

CommandedLaw::CommandedLaw(const runtime::RunConfig& config)
    : subtask_(config.controller.subtask), kp_(config.controller.params.kp), kv_(config.controller.params.kv) {}

void CommandedLaw::command(const std::string& subtask, double kp, double kv) {
  apply(subtask, kp, kv);
  if (!subtask.empty()) subtask_ = subtask;
  if (kp >= 0) kp_ = kp;
  if (kv >= 0) kv_ = kv;
}

std::unique_ptr<ControlLaw> subtask_controller_law(const runtime::RunConfig& config) {
  return std::make_unique<SubtaskControllerLaw>(config);
}

}  // namespace subtask::controller_node
