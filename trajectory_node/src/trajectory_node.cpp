#include "subtask/trajectory_node/trajectory_node.hpp"

#include <cmath>

#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/trajectory_node/setpoint_window.hpp"

namespace subtask::trajectory_node {

using runtime::NodeError;

runtime::Setpoint checked_setpoint(const SetpointSource& source, std::int64_t k, const runtime::RunConfig& c) {
  const double t = static_cast<double>(k) * c.plant.dt;
  runtime::Setpoint sp{k, t, source(k, t)};
  TaskSetpoint& v = sp.value;
  const Eigen::Index m = task_rows(c.controller.params.task).count;
  const std::string at = "the trajectory's set point for step " + std::to_string(k);
  if (v.x.size() != 3 || v.xd.size() != m || v.xdd.size() != m) {
    throw NodeError(at + " has " + std::to_string(v.x.size()) + " x, " + std::to_string(v.xd.size()) + " xd, " +
                    std::to_string(v.xdd.size()) + " xdd values; the run's task needs 3, " + std::to_string(m) +
                    ", " + std::to_string(m));
  }
  if (!v.x.allFinite() || !v.xd.allFinite() || !v.xdd.allFinite() || !v.orientation.coeffs().allFinite()) {
    throw NodeError(at + " is not finite");
  }
  if (m == 6 && std::abs(v.orientation.norm() - 1.0) > 1e-6) {
    throw NodeError(at + " has an orientation that is not a unit quaternion (norm " +
                    std::to_string(v.orientation.norm()) + ")");
  }
  return sp;
}

namespace {

int serve(const runtime::RunConfig& c, const SetpointSource& source) {
  using namespace dds;
  Participant participant(c.dds, "trajectory_node");
  Reader<msg::JointState, msg::JointStatePubSubType> states(
      participant, topic::kJointState, role_reader_qos(topic::kJointState, "trajectory", c.dds), 0);
  Writer<msg::TaskSetpoint, msg::TaskSetpointPubSubType> setpoints(
      participant, topic::kTaskSetpoint, role_writer_qos(topic::kTaskSetpoint, "trajectory", c.mode, c.dds));
  Handshake handshake(participant, c, Role::trajectory);
  SetpointWindow window(c);
  const auto publish_until = [&](std::int64_t end) {
    for (std::int64_t k = window.next(); k < end; ++k) {
      msg::TaskSetpoint m = to_msg(checked_setpoint(source, k, c));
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

int run_trajectory_node(int argc, char** argv, const std::string& name, const std::string& description,
                        const SourceFactory& make_source) {
  return dds::run_node(argc, argv, name, description,
                       [&](const runtime::RunConfig& c) { return serve(c, make_source(c)); });
}

SourceFactory closed_curve() {
  return [](const runtime::RunConfig& c) -> SetpointSource {
    const auto curve = std::make_shared<const runtime::TrajectoryComponent>(c);
    return [curve](std::int64_t k, double) { return curve->at(k).value; };
  };
}

}  // namespace subtask::trajectory_node
