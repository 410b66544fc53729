#include "subtask/plant_node/plant_node.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <thread>

#include "ros2/joint_statesPubSubTypes.h"
#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/plant_node/realtime_loop.hpp"

namespace subtask::plant_node {
namespace {

using dds::kExitInterrupted;
using dds::kExitOk;
using dds::kExitUnsafe;
using dds::NodeError;
using StateWriter = dds::Writer<msg::JointState, msg::JointStatePubSubType>;
using StatusWriter = dds::Writer<msg::PlantStatus, msg::PlantStatusPubSubType>;
using TorqueReader = dds::Reader<msg::JointTorque, msg::JointTorquePubSubType>;
using Ros2StateWriter = dds::Writer<sensor_msgs::msg::JointState, sensor_msgs::msg::JointStatePubSubType>;

// Ticks the publisher thread may fall behind the realtime loop (4 s at 1 kHz) before the loop
// drops them; its writers never wait on a reader (dds::realtime_writer_qos()), so only the
// middleware's own stalls (a peer's shared-memory port lock: 1 s) can hold it that long.
constexpr std::size_t kTickQueue = 4096;

msg::PlantStatus to_msg(const PlantTick& tick) {
  msg::PlantStatus m;
  m.k(tick.k);
  m.t(tick.t);
  m.clamped(tick.step.clamped);
  m.outside_limits(tick.step.outside_limits);
  m.over_speed(tick.step.over_speed);
  m.fault(tick.step.fault || tick.step.diverged);
  m.safe_state(safe_state_name(tick.safe_state));
  m.message(tick.message.data());
  m.clamped_steps(tick.clamped_steps);
  m.stale_commands(tick.stale_commands);
  m.period_us(tick.period_us);
  m.jitter_us(tick.jitter_us);
  return m;
}

class PlantNode {
 public:
  PlantNode(const runtime::RunConfig& c, std::unique_ptr<Device> device)
      : config_(c), realtime_(c.mode == dds::Mode::realtime), device_(std::move(device)),
        safety_(c.plant_model, c.safety, c.plant.dt), participant_(c.dds, "plant_node"),
        state_(participant_, dds::topic::kJointState, dds::role_writer_qos(dds::topic::kJointState, "plant", c.mode, c.dds)),
        status_(participant_, dds::topic::kPlantStatus,
                dds::role_writer_qos(dds::topic::kPlantStatus, "plant", c.mode, c.dds)),
        torque_(participant_, dds::topic::kJointTorque, dds::role_reader_qos(dds::topic::kJointTorque, "plant", c.dds),
                [this] { take_newest(); }),
        handshake_(participant_, c, dds::Role::plant), ticks_(realtime_ ? kTickQueue : 1) {
    if (!realtime_ && !device_->can_lockstep()) {
      throw runtime::ConfigError(device_->name() + " cannot step in lockstep: run it with mode realtime");
    }
    if (c.dds.ros2) ros2_states_.emplace(participant_, dds::kRos2JointStates, dds::ros2_joint_states_qos());
    tick_.state = measured_state(*device_, 0, c.plant.dt);
  }

  int run() {
    const dds::DdsConfig& dds = config_.dds;
    if (!dds::wait_for_peers(torque_, 1, dds, "a controller_node (publisher of joint_torque)") ||
        !dds::wait_for_peers(state_, dds::step_subscribers(dds::topic::kJointState, dds), dds,
                             "the subscribers of joint_state (controller_node, trajectory_node and " +
                                 std::to_string(dds.recorders) + " recorder(s))") ||
        !dds::wait_for_peers(status_, dds::step_subscribers(dds::topic::kPlantStatus, dds), dds,
                             "the recorders of plant_status") ||
        !handshake_.start()) {
      return kExitInterrupted;
    }
    int code = realtime_ ? realtime() : lockstep();
    if (code == kExitOk) code = safety_verdict();
    if (code != kExitInterrupted && !final_published_) publish_state(tick_.state, true, tick_.tau);
    if (code == kExitOk) hand_over_final_state();
    dds::wait_acknowledged(config_.dds.peer_timeout, state_, status_, ros2_states_);
    return code;
  }

 private:
  // kExitUnsafe, with the reason on stderr, if the supervisor tripped or a limit was left.
  int safety_verdict() const {
    if (safety_.tripped()) {
      std::fprintf(stderr, "plant_node: ended in its safe state (%s): %s\n", safe_state_name(safety_.state()),
                   safety_.reason().c_str());
      return kExitUnsafe;
    }
    if (!safety_.first_violation().empty()) {
      std::fprintf(stderr, "plant_node: the arm left its limits (plant.enforce_limits is off): %s\n",
                   safety_.first_violation().c_str());
      return kExitUnsafe;
    }
    return kExitOk;
  }

  // `effort`: the torque given for the step that reached `state` [N m] (empty before step 0).
  void publish_state(const runtime::JointState& state, bool last, const VectorN& effort) {
    msg::JointState m = dds::to_msg(state, last);
    if (!state_.write(m)) throw NodeError("could not publish joint_state " + std::to_string(m.k()));
    if (ros2_states_ && state.k != ros2_published_k_) {  // once per state, not per repair
      const VectorN given = effort.size() ? effort : VectorN::Zero(config_.model.dof);
      sensor_msgs::msg::JointState r = dds::to_ros2(state, config_.model, given);
      if (!ros2_states_->write(r)) throw NodeError("could not publish joint_states " + std::to_string(state.k));
      ros2_published_k_ = state.k;
    }
  }

  // A run that ended well ends well for every node: the nodes read joint_state best effort
  // (docs/topics.md), so the final state goes out again every dds.resend_period until they have
  // left, for dds.peer_timeout at most (recorders keep it once: a step counter only grows).
  void hand_over_final_state() {
    const dds::ResendSlices slices(config_.dds);
    while (state_.wait_left(config_.dds.recorders, slices.next()) == dds::Wait::timeout && !slices.over()) {
      publish_state(tick_.state, true, tick_.tau);
    }
  }

  void publish_status(const PlantTick& tick) {
    msg::PlantStatus m = to_msg(tick);
    if (!status_.write(m)) throw NodeError("could not publish plant_status " + std::to_string(m.k()));
  }

  static void report_trip(const PlantTick& tick) {
    if (tick.tripped_now) {
      std::fprintf(stderr, "plant_node: safe state %s: %s\n", safe_state_name(tick.safe_state), tick.message.data());
    }
  }

  // Joint_state k is sent again while joint_torque k is missing (lockstep_reader_qos()). A
  // controller that stays silent for dds.peer_timeout or leaves is lost: the safe state.
  bool wait_torque(long k, msg::JointTorque& m) {
    try {
      return dds::take_step(torque_, k, m, config_.dds, "controller_node", dds::topic::kJointTorque, [&] {
        publish_state(tick_.state, false, tick_.tau);  // the same state again
        ++states_resent_;
      });
    } catch (const NodeError& e) {
      safety_.trip(k, "step " + std::to_string(k) + ": " + e.what());
      return true;
    }
  }

  int lockstep() {
    msg::JointTorque m;
    const auto start = dds::Clock::now();
    long k = 0;
    for (; k < config_.steps() && !safety_.safe_phase_over(k, device_->qd()); ++k) {
      publish_state(tick_.state, false, tick_.tau);
      if (k > 0) publish_status(tick_);  // step k-1's, once step k is under way
      if (!safety_.tripped() && !wait_torque(k, m)) return kExitInterrupted;
      device_->wait_cycle(dds::Clock::time_point::max());
      take_step(*device_, safety_, config_.plant.dt, k, dds::from_msg(m).tau, tick_);  // safe state: not used
      report_trip(tick_);
    }
    if (k > 0) publish_status(tick_);
    const double wall = std::chrono::duration<double>(dds::Clock::now() - start).count();
    std::fprintf(stderr, "plant_node: lockstep %ld steps in %.3f s (%.0f steps/s; %llu states sent again)\n", k, wall,
                 static_cast<double>(k) / wall, static_cast<unsigned long long>(states_resent_));
    return kExitOk;
  }

  // On the middleware's thread, as each torque arrives (realtime, once the loop runs): the
  // newest into commands_. The lock is the listeners' (they may wait); the loop takes none.
  void take_newest() {
    if (!intake_.load(std::memory_order_acquire)) return;
    std::lock_guard<std::mutex> lock(intake_mutex_);
    msg::JointTorque m;
    std::size_t dropped = 0;
    if (torque_.take_latest(m, dropped)) commands_.write(dds::from_msg(m));
  }

  // The publisher thread: writes every tick the loop queued (plant_status k, joint_state k+1)
  // until the loop is done and the queue empty. A write that fails stops the loop.
  void publish_ticks() {
    PlantTick tick;
    try {
      for (;;) {
        const bool done = loop_done_.load(std::memory_order_acquire);
        if (ticks_.pop(tick, done ? dds::Clock::now() : dds::Clock::now() + std::chrono::milliseconds(50))) {
          report_trip(tick);
          publish_state(tick.state, tick.final, tick.tau);  // first: the controller waits for it
          publish_status(tick);
          if (tick.final) final_published_.store(true, std::memory_order_release);
        } else if (done) {
          return;
        }
      }
    } catch (const std::exception& e) {
      publisher_error_ = e.what();  // read only after the thread is joined
      publisher_failed_.store(true, std::memory_order_release);
    }
  }

  // The device paces the loop (realtime_loop.hpp); like a drive, the clock starts only once
  // the controller has answered the first state.
  int realtime() {
    msg::JointTorque m;
    publish_state(tick_.state, false, tick_.tau);
    if (!wait_torque(0, m)) return kExitInterrupted;
    const runtime::JointTorque first = dds::from_msg(m);
    intake_.store(true, std::memory_order_release);
    take_newest();  // what came while the first was awaited
    RealtimeLoop loop(*device_, safety_, config_, commands_, ticks_, "controller_node");
    std::thread publisher([this] { publish_ticks(); });
    RealtimeReport report;
    try {
      runtime::apply_loop_scheduling(config_.loop);
      report = loop.run(first, tick_.state, [this] {
        return dds::stop_requested() || publisher_failed_.load(std::memory_order_acquire);
      });
    } catch (...) {
      loop_done_.store(true, std::memory_order_release);
      publisher.join();
      throw;
    }
    loop_done_.store(true, std::memory_order_release);
    publisher.join();
    if (publisher_failed_.load()) throw NodeError(publisher_error_);
    if (loop.stopped()) return kExitInterrupted;
    std::fprintf(stderr,
                 "plant_node: realtime period p50 %.1f us, p99 %.1f us, max %.1f us; %llu stale commands of %ld; "
                 "longest wait for a new joint_torque %.1f ms; %llu ticks not published (the publisher fell behind)\n",
                 report.period_p50_us, report.period_p99_us, report.period_max_us,
                 static_cast<unsigned long long>(report.stale), report.ticks, 1e3 * report.longest_silence,
                 static_cast<unsigned long long>(report.unpublished));
    // The final state, in case its tick found no room (the loop's copy is not this thread's).
    tick_.state = measured_state(*device_, report.ticks, config_.plant.dt);
    tick_.tau = loop.held().tau;
    return kExitOk;
  }

  const runtime::RunConfig& config_;
  const bool realtime_;
  std::unique_ptr<Device> device_;
  SafetySupervisor safety_;
  dds::Participant participant_;
  StateWriter state_;
  StatusWriter status_;
  std::atomic<bool> intake_{false};  // realtime: torques go to commands_ (before torque_ exists)
  std::mutex intake_mutex_;
  runtime::LatestValue<runtime::JointTorque> commands_;
  TorqueReader torque_;
  dds::Handshake handshake_;
  runtime::SampleQueue<PlantTick> ticks_;
  std::atomic<bool> loop_done_{false}, publisher_failed_{false};
  std::atomic<bool> final_published_{false};  // realtime: the last tick carried the final state
  std::string publisher_error_;
  PlantTick tick_;  // lockstep: the step just taken; both: the state to publish next
  std::uint64_t states_resent_ = 0;
  std::optional<Ros2StateWriter> ros2_states_;  // dds.ros2
  std::int64_t ros2_published_k_ = -1;
};

}  // namespace

int run_plant_node(int argc, char** argv, const std::string& name, const std::string& description,
                   const DeviceFactory& make_device) {
  return dds::run_node(argc, argv, name, description, [&](const runtime::RunConfig& c) {
    try {
      return PlantNode(c, make_device(c)).run();
    } catch (const runtime::ConfigError& e) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
      return dds::kExitUsage;
    }
  });
}

}  // namespace subtask::plant_node
