// trajectory_node: streams the desired end-effector motion on DDS, as far ahead as
// SetpointWindow (subtask/trajectory_node/setpoint_window.hpp) says.
#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/trajectory_node/setpoint_window.hpp"

namespace subtask::dds {
namespace {

int run(const runtime::RunConfig& c) {
  Participant participant(c.dds, "trajectory_node");
  Reader<msg::JointState, msg::JointStatePubSubType> states(participant, topic::kJointState,
                                                            lockstep_reader_qos(c.dds), 0);
  // In realtime no reader that lags (a recorder) may hold the stream up (topics.hpp).
  Writer<msg::TaskSetpoint, msg::TaskSetpointPubSubType> setpoints(
      participant, topic::kTaskSetpoint, mode_writer_qos(c.mode, c.dds, step_writer_qos(c.dds)));
  Handshake handshake(participant, c, Role::trajectory);
  const runtime::TrajectoryComponent trajectory(c);
  trajectory_node::SetpointWindow window(c);
  const auto publish_until = [&](std::int64_t end) {
    for (std::int64_t k = window.next(); k < end; ++k) {
      msg::TaskSetpoint m = to_msg(trajectory.at(k));
      if (!setpoints.write(m)) throw NodeError("could not publish task_setpoint " + std::to_string(k));
    }
    window.published_until(end);
    states.pass_from(window.refill_state());
  };
  // The first window goes out before this node confirms the start, so that a realtime plant,
  // which steps on the wall clock from then on, never outruns it (docs/topics.md).
  if (!wait_for_peers(states, 1, c.dds, "a plant_node (publisher of joint_state)") ||
      !wait_for_peers(setpoints, step_subscribers(topic::kTaskSetpoint, c.dds), c.dds,
                      "the subscribers of task_setpoint (controller_node and recorders)") ||
      !handshake.start([&] { publish_until(window.first_end()); })) {
    return kExitInterrupted;
  }
  msg::JointState state;
  int code = kExitOk;
  for (;;) {
    if (!take_state(states, state, c.steps(), c.dds, [&] { return window.all_published(); })) {
      code = kExitInterrupted;
      break;
    }
    if (state.last()) break;
    if (const auto end = window.due_after(state.k())) publish_until(*end);
  }
  wait_acknowledged(c.dds.peer_timeout, setpoints);
  return code;
}

}  // namespace
}  // namespace subtask::dds

int main(int argc, char** argv) {
  return subtask::dds::run_node(argc, argv, "trajectory_node",
                                "Streams the desired end-effector trajectory on DDS.", subtask::dds::run);
}
