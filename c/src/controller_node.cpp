// subtask_controller_node_run(): the controller node kit (controller_node/controller_node.hpp)
// around a control law of the caller's callbacks.
#include <stdexcept>

#include "boundary.hpp"
#include "controller.hpp"
#include "model.hpp"
#include "setpoint.hpp"
#include "subtask.h"
#include "subtask/controller_node/controller_node.hpp"
#include "subtask/runtime/exit_codes.hpp"

namespace {

using subtask::runtime::NodeError;

class CallbackLaw final : public subtask::controller_node::CommandedLaw {
 public:
  CallbackLaw(const subtask_control_law& law, const subtask::runtime::RunConfig& c)
      : CommandedLaw(c), law_(law), task_(c.controller.params.task), dof_(c.model.dof), model_(c.model),
        controller_(c) {
    if (!law_.start) return;
    subtask_run_info run{};
    subtask::c_abi::write_run_info(c, run);
    if (const int code = law_.start(law_.user, &run, &model_, &controller_); code != 0) {
      throw NodeError("the law's start callback returned " + std::to_string(code));
    }
  }

  bool compute(const subtask::runtime::JointState& state, const subtask::runtime::Setpoint& setpoint,
               subtask::runtime::JointTorque& out, subtask::ControllerStatus& status) override {
    out.tau = subtask::VectorN::Zero(dof_);
    if (!state.q.allFinite() || !state.qd.allFinite()) return false;  // as the subtask controller answers it
    subtask_joint_state s{};
    s.k = state.k;
    s.t = state.t;
    s.n = dof_;
    std::copy(state.q.begin(), state.q.end(), s.q);
    std::copy(state.qd.begin(), state.qd.end(), s.qd);
    subtask_task_setpoint sp;
    subtask::c_abi::write_setpoint(setpoint.k, setpoint.t, setpoint.value, sp);
    subtask_controller_status st{};
    if (const int code = law_.update(law_.user, &s, &sp, out.tau.data(), &st); code != 0) {
      throw NodeError("step " + std::to_string(state.k) + ": the law's update callback returned " + std::to_string(code));
    }
    if (!out.tau.allFinite()) throw NodeError("step " + std::to_string(state.k) + ": the law's torque is not finite");
    subtask::c_abi::read_status(st, task_, dof_, status);
    return true;
  }

 private:
  void apply(const std::string& subtask, double kp, double kv) override {
    if (!law_.command) throw std::runtime_error("this controller's law takes no commands");
    if (const int code = law_.command(law_.user, subtask.c_str(), kp, kv); code != 0) {
      throw std::runtime_error("the law's command callback refused it (" + std::to_string(code) + ")");
    }
  }

  const subtask_control_law law_;
  const subtask::Task task_;
  const int dof_;
  subtask_model model_;            // lent to the law for the run
  subtask_controller controller_;  // the config's, lent likewise
};

}  // namespace

extern "C" int subtask_controller_node_run(int argc, char** argv, const subtask_control_law* law) {
  if (!law || !law->update) return subtask::runtime::kExitUsage;
  const subtask_control_law l = *law;
  return subtask::controller_node::run_controller_node(
      argc, argv, "controller_node", "A controller on the controller node kit (the C ABI's subtask_controller_node_run).",
      [l](const subtask::runtime::RunConfig& c) -> std::unique_ptr<subtask::controller_node::ControlLaw> {
        return std::make_unique<CallbackLaw>(l, c);
      });
}
