// The plant node on DDS for any device (device.hpp): its endpoints, the start handshake, the
// lockstep and realtime protocols (docs/topics.md), the safety supervisor and the command
// watchdog (docs/safety.md), telemetry and shutdown. A driver's main is one call:
//
//   int main(int argc, char** argv) {
//     return subtask::plant_node::run_plant_node(argc, argv, "my_arm_node", "My arm on DDS.", make_my_arm);
//   }
//
// Lockstep (devices that can_lockstep()): the node publishes joint_state k, waits for
// joint_torque k (sending the state again every dds.resend_period) and steps the device with it.
// Realtime: the device paces the loop (realtime_loop.hpp); the loop never touches the
// middleware: torques reach it through a LatestValue filled on the middleware's thread, and its
// samples leave through a SampleQueue drained by a publisher thread whose writers keep the
// newest samples (a reader that lags loses the oldest, for itself alone; the recording names
// the steps it lacks).
#pragma once

#include <string>

#include "subtask/plant_node/device.hpp"

namespace subtask::plant_node {

// Parses the node's command line (--config FILE, --session NAME, --set key=value), makes the
// device and runs it as the run's plant until the run ends. Returns the exit code: 0 done, 1
// failed, 2 bad usage, config or scheduling, 3 ended in the safe state or left a limit, 4 peers
// not found, 130 interrupted.
int run_plant_node(int argc, char** argv, const std::string& name, const std::string& description,
                   const DeviceFactory& make_device);

}  // namespace subtask::plant_node
