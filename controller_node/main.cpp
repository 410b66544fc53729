// controller_node: the general subtask controller on DDS. For every joint_state it takes the
// task_setpoint of the same step, applies due controller_commands (each also published on
// applied_command), and answers with the joint_torque and controller_status of that step. In
// realtime mode a setpoint that has not come in time is not waited for: the controller holds
// the last desired position at zero velocity for the rest of the run and exits 3.
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"

namespace subtask::dds {
namespace {

// In realtime the answers are held to the plant loop's rule: no reader that lags (a recorder)
// can make a write wait; it loses the oldest samples for itself alone (topics.hpp).
eprosima::fastdds::dds::DataWriterQos answer_qos(const runtime::RunConfig& c) {
  return mode_writer_qos(c.mode, c.dds, answer_writer_qos(c.dds));
}

class ControllerNode {
 public:
  explicit ControllerNode(const runtime::RunConfig& c)
      : config_(c), participant_(c.dds, "controller_node"),
        states_(participant_, topic::kJointState, lockstep_reader_qos(c.dds), [this] { on_arrival(); }),
        setpoints_(participant_, topic::kTaskSetpoint, step_reader_qos(c.dds), [this] { on_arrival(); }),
        commands_(participant_, topic::kControllerCommand, command_reader_qos()),
        torque_(participant_, topic::kJointTorque, answer_qos(c), c.dds.peer_timeout),
        status_(participant_, topic::kControllerStatus, answer_qos(c), c.dds.peer_timeout),
        applied_(participant_, topic::kAppliedCommand, event_writer_qos(c.dds)),
        handshake_(participant_, c, Role::controller),
        controller_(c), subtask_(c.controller.subtask),
        kp_key_(runtime::config_key("controller.kp")), kv_key_(runtime::config_key("controller.kv")) {}
  // The middleware's threads may still deliver (a plant sending its state again): from here on
  // they find the node closed.
  ~ControllerNode() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }

  int run() {
    const runtime::DdsConfig& dds = config_.dds;
    if (!wait_for_peers(states_, 1, dds, "a plant_node (publisher of joint_state)") ||
        !wait_for_peers(setpoints_, 1, dds, "a trajectory_node (publisher of task_setpoint)") ||
        !wait_for_peers(torque_, step_subscribers(topic::kJointTorque, dds), dds,
                        "the subscribers of joint_torque (plant_node and recorders)") ||
        !wait_for_peers(status_, step_subscribers(topic::kControllerStatus, dds), dds,
                        "the recorders of controller_status") ||
        !handshake_.start()) {
      return kExitInterrupted;
    }
    int code = answer_states();
    std::fprintf(stderr, "controller_node: %ld steps answered (%llu times a lagging reader's full history deferred a write)\n",
                 answered_, static_cast<unsigned long long>(deferred_));
    if (code == kExitOk && setpoint_held_) {
      std::fprintf(stderr, "controller_node: held the arm from step %lld on: trajectory_node's task_setpoint stopped coming\n",
                   static_cast<long long>(held_from_));
      code = kExitUnsafe;
    }
    wait_acknowledged(config_.dds.peer_timeout, torque_, status_, applied_);
    return code;
  }

 private:
  // Answers every joint_state until the last one (kExitOk) or a stop request. Each step is
  // answered by the thread that brings its last input: as a rule the middleware's listener
  // thread, which saves a thread wake-up per round trip (dds_bench's round trip variants).
  // This thread waits for the run's end, watches for a silent or departed peer, and writes what
  // the listener could not (a full history: the acknowledgements that free it arrive on the
  // listener's thread, which must not wait for them).
  int answer_states() {
    const runtime::DdsConfig& dds = config_.dds;
    std::unique_lock<std::mutex> lock(mutex_);
    started_ = true;
    advance();
    long seen = -1;
    auto give_up = peer_deadline(dds);
    for (;;) {
      if (error_) std::rethrow_exception(error_);
      if (outcome_) return *outcome_;
      if (!unsent_.empty()) {  // kept until written: the listener answers nothing meanwhile
        std::vector<Unsent> unsent = unsent_;
        lock.unlock();
        for (Unsent& u : unsent) u();
        lock.lock();
        unsent_.clear();
        advance();
        continue;
      }
      if (answered_ != seen) {
        seen = answered_;
        give_up = peer_deadline(dds);
      }
      const Wait w = wait_until(cv_, lock, std::min(give_up, Clock::now() + resend_interval(dds)), [&] {
        return error_ || outcome_ || !unsent_.empty() || answered_ != seen;
      });
      if (w == Wait::stopped) return kExitInterrupted;
      if (w == Wait::timeout) check_peers(Clock::now() >= give_up);
    }
  }

  // Samples have come (the middleware's thread).
  void on_arrival() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    advance();
    cv_.notify_all();
  }

  // Answers as far as the queued samples go, without waiting (mutex_ held). An error ends the
  // run: it is handed to answer_states().
  void advance() {
    if (!started_ || error_ || outcome_ || !unsent_.empty()) return;
    try {
      while (advance_one()) {
      }
    } catch (...) {
      error_ = std::current_exception();
    }
  }

  // One joint_state answered (true) or what it needs has not come yet (false).
  bool advance_one() {
    if (!waiting_) {
      msg::JointState state;
      if (!states_.try_take(state)) return false;
      if (!lockstep_) {  // realtime: answer the newest state only
        std::size_t skipped = 0;
        msg::JointState newer;
        if (!state.last() && states_.take_latest(newer, skipped)) state = newer;
      }
      if (next_state_ > 0 && state.k() == next_state_ - 1) {  // answered already: the same torque
        ++repeats_;
        send(torque_, last_torque_, "joint_torque", state.k());
        return unsent_.empty();
      }
      check_order(state);
      if (state.last()) {
        outcome_ = kExitOk;
        return false;
      }
      waiting_ = state;
    }
    runtime::Setpoint sp;
    if (!setpoint_for(waiting_->k(), sp)) return false;
    const msg::JointState state = *waiting_;
    waiting_.reset();
    step(state, sp);
    ++answered_;
    repeats_ = 0;
    return unsent_.empty();
  }

  // The peer a step waits for after dds.peer_timeout of silence (`silent`) or, at any time,
  // once it has left: NodeError naming it. A plant that left once the controller had answered
  // every step counts as the final state, which may have been lost on the way.
  void check_peers(bool silent) {
    if (waiting_) {
      const std::string k = std::to_string(waiting_->k());
      if (setpoints_.matched() == 0) throw NodeError("trajectory_node left before it sent task_setpoint for step " + k);
      if (silent) {
        throw NodeError("trajectory_node sent no task_setpoint for step " + k + " within " +
                        std::to_string(config_.dds.peer_timeout) + " s");
      }
      return;
    }
    if (states_.matched() == 0) {
      if (next_state_ != config_.steps()) throw NodeError("plant_node left before the run's final state");
      outcome_ = kExitOk;
      return;
    }
    if (!silent) return;
    const std::string within = " within " + std::to_string(config_.dds.peer_timeout) + " s";
    if (next_state_ == 0) throw PeersNotFound("plant_node sent no joint_state" + within);  // nothing moved yet
    if (repeats_ == 0) throw NodeError("plant_node sent no joint_state" + within);
    // The plant's repair: it resends a state while the torque it waits for does not come.
    throw NodeError("plant_node sent joint_state " + std::to_string(next_state_ - 1) + " " + std::to_string(repeats_) +
                    " times more and no newer one" + within + ": joint_torque " + std::to_string(next_state_ - 1) +
                    " does not reach it");
  }

  // Writes at once if the history has room, else leaves it, and every write after it, to
  // answer_states().
  template <typename W, typename Msg>
  void send(W& writer, Msg& m, const char* topic, std::int64_t k) {
    if (unsent_.empty() && writer.try_write(m)) return;
    deferred_ += unsent_.empty();
    unsent_.push_back([&writer, m, topic, k]() mutable {
      if (!writer.write(m)) throw NodeError(std::string("could not publish ") + topic + " " + std::to_string(k));
    });
  }

  // Every command received is applied once, in the order received, at the step it names (or
  // at once), between two updates. Commands are untrusted input: an unknown subtask or a gain
  // outside the config's range is refused whole, with a message.
  void apply_commands(std::int64_t k) {
    msg::ControllerCommand cmd;
    while (commands_.try_take(cmd)) {
      if (cmd.id() <= 0 || !seen_.insert(cmd.id()).second) continue;  // no id, or had it already
      pending_.push_back(cmd);
    }
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->apply_at_k() > k) {
        ++it;
        continue;
      }
      apply(*it, k);
      it = pending_.erase(it);
    }
  }

  void apply(const msg::ControllerCommand& c, std::int64_t k) {
    const std::string name = c.subtask().to_string();
    try {
      if (c.kp() >= 0) kp_key_.check(c.kp());
      if (c.kv() >= 0) kv_key_.check(c.kv());
      if (!name.empty()) {
        controller_.set_subtask(name);
        subtask_ = name;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "controller_node: step %lld: refused command %lld: %s\n", static_cast<long long>(k),
                   static_cast<long long>(c.id()), e.what());
      return;
    }
    if (c.kp() >= 0) controller_.params().kp = c.kp();
    if (c.kv() >= 0) controller_.params().kv = c.kv();
    command_id_ = c.id();
    msg::ControllerCommand applied = c;
    applied.apply_at_k(k);
    if (!applied_.write(applied)) throw NodeError("could not publish applied_command " + std::to_string(c.id()));
    std::fprintf(stderr, "controller_node: step %lld: command %lld: subtask %s, kp %g, kv %g\n",
                 static_cast<long long>(k), static_cast<long long>(c.id()), subtask_.c_str(),
                 controller_.params().kp, controller_.params().kv);
  }

  // States come from one plant, in order (with gaps in realtime mode): anything else, such as
  // a second plant publishing in this session, ends the run instead of being answered.
  void check_order(const msg::JointState& s) {
    if (lockstep_ ? s.k() != next_state_ : s.k() < next_state_) {
      throw NodeError("joint_state " + std::to_string(s.k()) + " arrived while step " + std::to_string(next_state_) +
                      " was expected: " +
                      (s.k() < next_state_ ? "is a second plant_node publishing in this session?" : "samples were lost"));
    }
    next_state_ = s.k() + 1;
  }

  // Lockstep (and the first realtime step): task_setpoint k, false until it has come. Realtime:
  // setpoint k if it has come (the trajectory publishes ahead); once one is missing, the last
  // desired position at zero velocity, from then on.
  bool setpoint_for(std::int64_t k, runtime::Setpoint& sp) {
    msg::TaskSetpoint m;
    if (lockstep_ || k == 0) {
      if (!try_take_step(setpoints_, k, m, topic::kTaskSetpoint)) return false;
      sp = last_setpoint_ = from_msg(m);
      return true;
    }
    if (setpoint_held_) {
      while (setpoints_.try_take(m)) {  // late setpoints are not used: the reader is kept empty
      }
    } else {
      while ((ahead_.empty() || ahead_.back().k() < k) && setpoints_.try_take(m)) ahead_.push_back(m);
      while (!ahead_.empty() && ahead_.front().k() < k) ahead_.pop_front();
      if (!ahead_.empty() && ahead_.front().k() == k) {
        sp = last_setpoint_ = from_msg(ahead_.front());
        return true;
      }
      setpoint_held_ = true;
      held_from_ = k;
      last_setpoint_.value.xd.setZero();
      last_setpoint_.value.xdd.setZero();
      std::fprintf(stderr, "controller_node: step %lld: no task_setpoint in time: holding the last desired pose\n",
                   static_cast<long long>(k));
    }
    sp = last_setpoint_;
    sp.k = k;
    return true;
  }

  void step(const msg::JointState& m, const runtime::Setpoint& sp) {
    const runtime::JointState state = from_msg(m);
    apply_commands(state.k);
    const auto start = Clock::now();
    runtime::JointTorque torque;
    const bool ok = controller_.compute(state, sp, torque, status_value_);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    last_torque_ = to_msg(torque);
    msg::ControllerStatus status = to_msg(state.k, state.t, subtask_, command_id_, status_value_, !ok, us);
    status.setpoint_held(setpoint_held_);
    send(torque_, last_torque_, "joint_torque", state.k);
    send(status_, status, "controller_status", state.k);
    if (!ok) throw NodeError("step " + std::to_string(state.k) + ": the joint_state was not finite");
  }

  const runtime::RunConfig& config_;
  const bool lockstep_ = config_.mode == "lockstep";  // else realtime
  // Before the readers, so that they outlive what their listener calls (~ControllerNode).
  std::mutex mutex_;
  std::condition_variable cv_;  // a step answered, an unsent write, the end or an error
  bool closed_ = false;         // the node is going away
  Participant participant_;
  Reader<msg::JointState, msg::JointStatePubSubType> states_;
  Reader<msg::TaskSetpoint, msg::TaskSetpointPubSubType> setpoints_;
  Reader<msg::ControllerCommand, msg::ControllerCommandPubSubType> commands_;
  Writer<msg::JointTorque, msg::JointTorquePubSubType> torque_;
  Writer<msg::ControllerStatus, msg::ControllerStatusPubSubType> status_;
  Writer<msg::ControllerCommand, msg::ControllerCommandPubSubType> applied_;
  Handshake handshake_;
  runtime::ControllerComponent controller_;
  std::string subtask_;
  const runtime::KeyInfo& kp_key_;  // the ranges a command's gains must obey
  const runtime::KeyInfo& kv_key_;
  ControllerStatus status_value_;
  std::vector<msg::ControllerCommand> pending_;  // received, not yet due, in arrival order
  std::set<long long> seen_;                      // ids received
  long long command_id_ = 0;                      // the last applied
  std::int64_t next_state_ = 0;                   // the step of the joint_state due next
  msg::JointTorque last_torque_;                  // the answer to state next_state_ - 1
  runtime::Setpoint last_setpoint_;               // the one used last
  std::deque<msg::TaskSetpoint> ahead_;           // realtime: setpoints taken, not yet due
  bool setpoint_held_ = false;                    // realtime: holding since step held_from_
  std::int64_t held_from_ = -1;

  // Shared by answer_states() and the listener's on_arrival() (mutex_ and closed_ come first).
  bool started_ = false;                    // answer_states() has begun
  std::optional<msg::JointState> waiting_;  // taken, waiting for its task_setpoint
  long answered_ = 0;                       // steps answered
  long repeats_ = 0;                        // joint_states answered again since the last step
  using Unsent = std::function<void()>;     // a write left to answer_states(), in order
  std::vector<Unsent> unsent_;
  std::uint64_t deferred_ = 0;  // times unsent_ began
  std::optional<int> outcome_;  // the exit code, once the run has ended
  std::exception_ptr error_;    // what ended the run on the listener's thread
};

}  // namespace
}  // namespace subtask::dds

int main(int argc, char** argv) {
  return subtask::dds::run_node(argc, argv, "controller_node",
                                "The general subtask controller on DDS.",
                                [](const subtask::runtime::RunConfig& c) { return subtask::dds::ControllerNode(c).run(); });
}
