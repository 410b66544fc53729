// plant_node: the simulated arm on DDS. It owns the clock: it publishes joint_state k and
// applies the joint_torque of step k (lockstep), or steps on the wall clock and holds the last
// torque (realtime), publishing plant_status for every step. Its safety supervisor
// (subtask/safety.hpp) takes over when the controller falls silent or a limit is left: the
// plant then holds or brakes the arm, says so in plant_status and on stderr, and exits 3.
#include <algorithm>
#include <optional>
#include <thread>
#include <vector>

#include "ros2/joint_statesPubSubTypes.h"
#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/simbody/simbody_plant.hpp"

namespace subtask::dds {
namespace {

using StateWriter = Writer<msg::JointState, msg::JointStatePubSubType>;
using StatusWriter = Writer<msg::PlantStatus, msg::PlantStatusPubSubType>;
using TorqueReader = Reader<msg::JointTorque, msg::JointTorquePubSubType>;
using Ros2StateWriter = Writer<sensor_msgs::msg::JointState, sensor_msgs::msg::JointStatePubSubType>;

class PlantNode {
 public:
  explicit PlantNode(const runtime::RunConfig& c)
      : config_(c), participant_(c.dds, "plant_node"),
        state_(participant_, topic::kJointState, step_writer_qos(c.dds)),
        status_(participant_, topic::kPlantStatus, step_writer_qos(c.dds)),
        torque_(participant_, topic::kJointTorque, lockstep_reader_qos(c.dds)),
        handshake_(participant_, c, Role::plant),
        plant_(c, simbody::make_plant), effort_(VectorN::Zero(c.model.dof)) {
    if (c.dds.ros2) ros2_states_.emplace(participant_, kRos2JointStates, ros2_joint_states_qos());
  }

  int run() {
    const runtime::DdsConfig& dds = config_.dds;
    if (!wait_for_peers(torque_, 1, dds, "a controller_node (publisher of joint_torque)") ||
        !wait_for_peers(state_, step_subscribers(topic::kJointState, dds), dds,
                        "the subscribers of joint_state (controller_node, trajectory_node and " +
                            std::to_string(dds.recorders) + " recorder(s))") ||
        !wait_for_peers(status_, step_subscribers(topic::kPlantStatus, dds), dds, "the recorders of plant_status") ||
        !handshake_.start()) {
      return kExitInterrupted;
    }
    int code = config_.mode == "lockstep" ? lockstep() : realtime();
    if (code == kExitOk) code = safety_verdict();
    if (code != kExitInterrupted) publish_state(true);
    wait_acknowledged(config_.dds.peer_timeout, state_, status_, ros2_states_);
    return code;
  }

 private:
  // kExitUnsafe, with the reason on stderr, if the supervisor tripped or a limit was left.
  int safety_verdict() const {
    const SafetySupervisor& s = plant_.safety();
    if (s.tripped()) {
      std::fprintf(stderr, "plant_node: ended in its safe state (%s): %s\n", safe_state_name(s.state()), s.reason().c_str());
      return kExitUnsafe;
    }
    if (!s.first_violation().empty()) {
      std::fprintf(stderr, "plant_node: the arm left its limits (plant.enforce_limits is off): %s\n",
                   s.first_violation().c_str());
      return kExitUnsafe;
    }
    return kExitOk;
  }

  void publish_state(bool last) {
    const runtime::JointState state = plant_.state();
    msg::JointState m = to_msg(state, last);
    if (!state_.write(m)) throw NodeError("could not publish joint_state " + std::to_string(m.k()));
    if (ros2_states_ && state.k != ros2_published_k_) {  // once per state, not per repair
      sensor_msgs::msg::JointState r = to_ros2(state, config_.model, effort_);
      if (!ros2_states_->write(r)) throw NodeError("could not publish joint_states " + std::to_string(state.k));
      ros2_published_k_ = state.k;
    }
  }

  // Applies one torque (or the safe state) and fills in what happened (publish_status() sends it).
  void apply(const runtime::JointTorque& torque, msg::PlantStatus& status) {
    const std::int64_t k = plant_.state().k;
    const PlantStepStatus ps = plant_.apply(torque);
    effort_ = torque.tau;
    clamped_steps_ += ps.clamped;
    const SafetySupervisor& safety = plant_.safety();
    if (update_plant_status(k, static_cast<double>(k) * config_.plant.dt, ps, safety, clamped_steps_, status)) {
      std::fprintf(stderr, "plant_node: safe state %s: %s\n", safe_state_name(safety.state()), safety.reason().c_str());
    }
  }

  void publish_status(msg::PlantStatus& status) {
    if (!status_.write(status)) throw NodeError("could not publish plant_status " + std::to_string(status.k()));
  }

  // Joint_state k is sent again while joint_torque k is missing (lockstep_reader_qos()). A
  // controller that stays silent for dds.peer_timeout or leaves is lost: the safe state.
  bool wait_torque(long k, msg::JointTorque& m) {
    try {
      return take_step(torque_, k, m, config_.dds, "controller_node", topic::kJointTorque, [&] {
        publish_state(false);  // the same state again
        ++states_resent_;
      });
    } catch (const NodeError& e) {
      plant_.command_lost(e.what());
      return true;
    }
  }

  int lockstep() {
    msg::JointTorque m;
    msg::PlantStatus status;
    const auto start = Clock::now();
    long k = 0;
    for (; k < config_.steps() && !plant_.safe_phase_over(); ++k) {
      publish_state(false);
      if (k > 0) publish_status(status);  // step k-1's, once step k is under way
      if (!plant_.safety().tripped() && !wait_torque(k, m)) return kExitInterrupted;
      apply(from_msg(m), status);  // in the safe state, the torque is not used
    }
    if (k > 0) publish_status(status);
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    std::fprintf(stderr, "plant_node: lockstep %ld steps in %.3f s (%.0f steps/s; %llu states sent again)\n", k, wall,
                 static_cast<double>(k) / wall, static_cast<unsigned long long>(states_resent_));
    return kExitOk;
  }

  // Steps every dt of wall time with the newest torque; a torque not computed from the latest
  // state is stale (counted) and the previous one is held, as a drive would. Like a drive, it
  // starts its clock only once the controller has answered the first state, and goes to its
  // safe state when no new torque has come for plant.command_timeout.
  int realtime() {
    const auto dt = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.plant.dt));
    const long patience = std::max(1L, std::lround(config_.safety.command_timeout / config_.plant.dt));
    runtime::JointTorque held;
    msg::JointTorque m;
    msg::PlantStatus status;
    std::uint64_t stale = 0;
    std::vector<double> periods;
    periods.reserve(static_cast<std::size_t>(config_.steps()));
    Clock::time_point next, last_tick;
    long k = 0, last_new = 0;  // last_new: the tick of the newest torque
    for (; k < config_.steps() && !plant_.safe_phase_over(); ++k) {
      if (stop_requested()) return kExitInterrupted;
      publish_state(false);
      bool fresh = true;
      if (k == 0) {
        if (!wait_torque(0, m)) return kExitInterrupted;
        held = from_msg(m);
        next = last_tick = Clock::now();
      }
      next += dt;
      std::this_thread::sleep_until(next);
      const auto now = Clock::now();
      // More than a period late (a busy machine): the clock starts again from now. Like a
      // drive, the plant never runs ticks back to back to catch up; the lateness is jitter.
      if (now - next > dt) next = now;
      const double period_us = std::chrono::duration<double, std::micro>(now - last_tick).count();
      last_tick = now;
      if (k > 0 && !plant_.safety().tripped()) {
        std::size_t dropped = 0;
        const bool got = torque_.take_latest(m, dropped) && m.k() > held.k;
        if (got) {
          held = from_msg(m);
          last_new = k;
        }
        fresh = got && m.k() == k;
        if (k - last_new >= patience) {
          plant_.command_lost("controller_node sent no new joint_torque for " + std::to_string(k - last_new) +
                              " ticks (plant.command_timeout " + std::to_string(config_.safety.command_timeout) + " s)");
        }
      }
      stale += !fresh;
      periods.push_back(period_us);
      status.stale_commands(stale);
      status.period_us(period_us);
      status.jitter_us(std::abs(period_us - 1e6 * config_.plant.dt));
      apply(held, status);
      publish_status(status);
    }
    std::sort(periods.begin(), periods.end());
    const auto pct = [&](double p) { return periods[static_cast<std::size_t>(p * static_cast<double>(periods.size() - 1))]; };
    std::fprintf(stderr, "plant_node: realtime period p50 %.1f us, p99 %.1f us, max %.1f us; %llu stale commands of %ld\n",
                 pct(0.5), pct(0.99), periods.back(), static_cast<unsigned long long>(stale), k);
    return kExitOk;
  }

  const runtime::RunConfig& config_;
  Participant participant_;
  StateWriter state_;
  StatusWriter status_;
  TorqueReader torque_;
  Handshake handshake_;
  runtime::PlantComponent plant_;
  std::uint64_t clamped_steps_ = 0;
  std::uint64_t states_resent_ = 0;
  std::optional<Ros2StateWriter> ros2_states_;  // dds.ros2
  std::int64_t ros2_published_k_ = -1;
  VectorN effort_;  // the torque given for the last step [N m]
};

}  // namespace
}  // namespace subtask::dds

int main(int argc, char** argv) {
  return subtask::dds::run_node(argc, argv, "plant_node",
                                "The simulated arm (Simbody) on DDS; it owns the run's clock.",
                                [](const subtask::runtime::RunConfig& c) { return subtask::dds::PlantNode(c).run(); });
}
