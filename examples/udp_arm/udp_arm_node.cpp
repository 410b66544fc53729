// udp_arm_node: the example driver. The plant node kit (plant_node.hpp) around the arm of
// udp_arm_device (SUBTASK_UDP_ARM_PORT); `subtask run --plant udp_arm_node` runs it in the
// simulated plant's place.
#include "subtask/plant_node/plant_node.hpp"
#include "udp_arm.hpp"

int main(int argc, char** argv) {
  return subtask::plant_node::run_plant_node(
      argc, argv, "udp_arm_node", "The example arm of udp_arm_device as the run's plant (realtime only).",
      [](const subtask::runtime::RunConfig& c) {
        return std::make_unique<subtask::udp_arm::UdpArm>(c, subtask::udp_arm::device_port_from_environment());
      });
}
