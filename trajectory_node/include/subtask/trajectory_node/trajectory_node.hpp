// The trajectory node kit: a trajectory of your own on DDS with everything the run's
// trajectory_node does besides the curve: the endpoints and their QoS, the start handshake, the
// flow control (SetpointWindow: the window ahead of the plant, refilled half a window at a time,
// the step filter on joint_state) and the shutdown. A trajectory's main is one call:
//
//   int main(int argc, char** argv) {
//     return subtask::trajectory_node::run_trajectory_node(argc, argv, "my_trajectory", "My curve.", make_curve);
//   }
//
// The C ABI (subtask_trajectory_node_run), Python (subtask.run_trajectory_node) and Rust
// (subtask::run_trajectory_node) run the same kit around a function of theirs.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "subtask/runtime/components.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::trajectory_node {

// The set point of step k (at t = k dt [s]), in B, in the rows of the run's task (xd and xdd of
// size 3 for the position task, 6 for the pose, whose orientation is a unit quaternion). It is
// called in step order, each step once, ahead of the plant; it may throw (std::exception) to
// end the run with its message, and a set point of the wrong size or not finite ends it too.
using SetpointSource = std::function<TaskSetpoint(std::int64_t k, double t)>;
// Makes the source from the loaded config (the run's dt, duration, q0, task, ...).
using SourceFactory = std::function<SetpointSource(const runtime::RunConfig&)>;

// The source's set point of step k (at t = k dt), checked against the run's task: NodeError
// naming the step for a wrong size, a value that is not finite or, for the pose task, an
// orientation that is not a unit quaternion (|q| within 1e-6 of 1), before it goes out.
runtime::Setpoint checked_setpoint(const SetpointSource& source, std::int64_t k, const runtime::RunConfig& config);

// Parses the node's command line (--config FILE, --session NAME, --set key=value), makes the
// source and serves it as the run's trajectory until the run ends. Returns the exit code: 0
// done, 1 failed (the source's message, a peer that fell silent or left), 2 bad usage or
// config, 4 peers not found, 130 interrupted.
int run_trajectory_node(int argc, char** argv, const std::string& name, const std::string& description,
                        const SourceFactory& make_source);

// The trajectory_node's own source: the config's closed curve (runtime::TrajectoryComponent).
SourceFactory closed_curve();

}  // namespace subtask::trajectory_node
