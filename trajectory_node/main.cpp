// trajectory_node: streams the desired end-effector motion. It keeps task_setpoint up to a
// window of steps ahead of the newest joint_state, so the controller never waits for it, and
// refills half the window at a time, so the controller takes setpoints in bursts rather than
// one wake-up per step. In realtime mode the window spans kRealtimeLead of wall time: a
// realtime controller that finds no setpoint holds the arm for the rest of the run. It reads joint_state through the step filter (step_filter.hpp) from
// the step that calls for the next refill on, so the plant sends it one state per refill.
#include <algorithm>
#include <cmath>

#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"

namespace subtask::dds {
namespace {

constexpr std::int64_t kWindow = 64;       // lockstep [steps]
constexpr double kRealtimeLead = 0.25;     // [s]; a process descheduled this long still keeps up
constexpr std::int64_t kMaxWindow = 512;   // < the step QoS's max_samples

int run(const runtime::RunConfig& c) {
  Participant participant(c.dds, "trajectory_node");
  Reader<msg::JointState, msg::JointStatePubSubType> states(participant, topic::kJointState,
                                                            lockstep_reader_qos(c.dds), 0);
  // In realtime no reader that lags (a recorder) may hold the stream up (topics.hpp).
  Writer<msg::TaskSetpoint, msg::TaskSetpointPubSubType> setpoints(
      participant, topic::kTaskSetpoint, mode_writer_qos(c.mode, c.dds, step_writer_qos(c.dds)));
  Handshake handshake(participant, c, Role::trajectory);
  const runtime::TrajectoryComponent trajectory(c);
  const std::int64_t window =
      c.mode == runtime::Mode::lockstep ? kWindow : std::clamp<std::int64_t>(std::lround(kRealtimeLead / c.plant.dt), kWindow, kMaxWindow);
  std::int64_t next = 0;  // the first step not published yet
  const auto publish_until = [&](std::int64_t end) {
    for (; next < std::min<std::int64_t>(end, c.steps()); ++next) {
      msg::TaskSetpoint m = to_msg(trajectory.at(next));
      if (!setpoints.write(m)) throw NodeError("could not publish task_setpoint " + std::to_string(next));
    }
    // The state that calls for the next refill, or once all are out, the final one.
    states.pass_from(next < c.steps() ? next - window / 2 : c.steps());
  };
  // The first window goes out before this node confirms the start, so that a realtime plant,
  // which steps on the wall clock from then on, never outruns it (docs/topics.md).
  if (!wait_for_peers(states, 1, c.dds, "a plant_node (publisher of joint_state)") ||
      !wait_for_peers(setpoints, step_subscribers(topic::kTaskSetpoint, c.dds), c.dds,
                      "the subscribers of task_setpoint (controller_node and recorders)") ||
      !handshake.start([&] { publish_until(window); })) {
    return kExitInterrupted;
  }
  msg::JointState state;
  int code = kExitOk;
  for (;;) {
    if (!take_state(states, state, c.steps(), c.dds, [&] { return next == c.steps(); })) {
      code = kExitInterrupted;
      break;
    }
    if (state.last()) break;
    if (next <= state.k() + window / 2) publish_until(state.k() + window);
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
