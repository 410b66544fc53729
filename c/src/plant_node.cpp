// subtask_plant_node_run(): the plant node kit (plant_node/plant_node.hpp) around a device of
// callbacks.
#include <cmath>
#include <stdexcept>

#include "subtask.h"
#include "subtask/plant_node/plant_node.hpp"
#include "subtask/runtime/exit_codes.hpp"

namespace subtask::c_abi {
namespace {

class CallbackDevice final : public plant_node::Device {
 public:
  CallbackDevice(const subtask_device& d, const runtime::RunConfig& config)
      : d_(d), q_(VectorN::Zero(config.model.dof)), qd_(VectorN::Zero(config.model.dof)) {
    if (!d_.wait_cycle(d_.user, config.dds.peer_timeout, q_.data(), qd_.data())) {
      throw std::runtime_error(name() + " began no cycle within dds.peer_timeout (" +
                               std::to_string(config.dds.peer_timeout) + " s)");
    }
    if (!q_.allFinite() || !qd_.allFinite()) throw std::runtime_error(name() + " measured a state that is not finite");
  }
  std::string name() const override { return d_.name ? d_.name : "the device"; }
  bool can_lockstep() const override { return false; }
  bool wait_cycle(plant_node::Clock::time_point deadline) override {
    const double left = std::chrono::duration<double>(deadline - plant_node::Clock::now()).count();
    return d_.wait_cycle(d_.user, std::max(0.0, left), q_.data(), qd_.data()) != 0;
  }
  PlantStepStatus step(const VectorN& tau) override {
    d_.command(d_.user, tau.data());
    return {};
  }
  PlantStepStatus step_braked() override {
    d_.command(d_.user, nullptr);
    return {};
  }
  const VectorN& q() const override { return q_; }
  const VectorN& qd() const override { return qd_; }

 private:
  subtask_device d_;
  VectorN q_, qd_;  // as the device measured them
};

}  // namespace
}  // namespace subtask::c_abi

extern "C" int subtask_plant_node_run(int argc, char** argv, const subtask_device* device) {
  if (!device || !device->wait_cycle || !device->command) return subtask::runtime::kExitUsage;
  const subtask_device d = *device;
  return subtask::plant_node::run_plant_node(
      argc, argv, "plant_node", "A driver on the plant node kit (the C ABI's subtask_plant_node_run).",
      [d](const subtask::runtime::RunConfig& c) -> std::unique_ptr<subtask::plant_node::Device> {
        return std::make_unique<subtask::c_abi::CallbackDevice>(d, c);
      });
}
