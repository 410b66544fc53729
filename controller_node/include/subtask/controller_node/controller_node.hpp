// The controller node kit: a control law of one's own on DDS with everything the run's
// controller_node does besides the law: the endpoints and their QoS, the start handshake, the
// rules of ControllerLoop (pairing each state with its set point, the lockstep's repair, order
// checks, the realtime hold, commands at their step), answering on the middleware's thread,
// the messages for a silent or departed peer, and shutdown. A controller's main is one call:
//
//   int main(int argc, char** argv) {
//     return subtask::controller_node::run_controller_node(argc, argv, "my_controller", "My law.", make_law);
//   }
//
// The C ABI (subtask_controller_node_run), Python (subtask.run_controller_node) and Rust
// (subtask::run_controller_node) run the same kit around a law of theirs.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "subtask/controller_node/control_law.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::controller_node {

// Makes the law from the loaded config. Its compute() runs on the middleware's thread, one
// call at a time.
using LawFactory = std::function<std::unique_ptr<ControlLaw>(const runtime::RunConfig&)>;

// Parses the node's command line (--config FILE, --session NAME, --set key=value), makes the
// law and runs it as the run's controller until the run ends. Returns the exit code: 0 done, 1
// failed (the law's message, a peer that fell silent or left, a state that was not finite), 2
// bad usage or config, 3 held the arm (realtime set points stopped coming), 4 peers not found,
// 130 interrupted.
int run_controller_node(int argc, char** argv, const std::string& name, const std::string& description,
                        const LawFactory& make_law);

}  // namespace subtask::controller_node
