// subtask_plant_node_run(): the plant node kit (plant_node/plant_node.hpp) around a device of
// the caller's callbacks (plant_node/callback_device.hpp).
#include "subtask.h"
#include "subtask/plant_node/callback_device.hpp"
#include "subtask/plant_node/plant_node.hpp"
#include "subtask/runtime/exit_codes.hpp"

extern "C" int subtask_plant_node_run(int argc, char** argv, const subtask_device* device) {
  if (!device || !device->wait_cycle || !device->command) return subtask::runtime::kExitUsage;
  const subtask_device d = *device;
  using subtask::VectorN;
  return subtask::plant_node::run_plant_node(
      argc, argv, "plant_node", "A driver on the plant node kit (the C ABI's subtask_plant_node_run).",
      [d](const subtask::runtime::RunConfig& c) -> std::unique_ptr<subtask::plant_node::Device> {
        const int joints = c.model.dof;
        return std::make_unique<subtask::plant_node::CallbackDevice>(
            d.name ? d.name : "the device",
            [d, joints](double timeout_s, VectorN& q, VectorN& qd) {
              return d.wait_cycle(d.user, timeout_s, joints, q.data(), qd.data()) != 0;
            },
            [d, joints](const VectorN* tau) { d.command(d.user, joints, tau ? tau->data() : nullptr); },
            c);
      });
}
