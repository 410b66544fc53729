#include "subtask/controller_node/controller_node.hpp"

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "subtask/controller_node/controller_loop.hpp"
#include "subtask/dds/convert.hpp"
#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"

namespace subtask::controller_node {
namespace {

using namespace dds;

// The role's QoS, answering on the listener thread (topics.hpp).
eprosima::fastdds::dds::DataWriterQos answer_qos(const char* topic, const runtime::RunConfig& c) {
  return answer_writer_qos(role_writer_qos(topic, "controller", c.mode, c.dds), c.dds);
}

// The loop's inputs are the node's readers, its outputs the node's writers; the node keeps the
// threads: each step is answered by the thread that brings its last input, as a rule the
// middleware's listener thread, which saves a thread wake-up per round trip (dds_bench's round
// trip variants).
class ControllerNode final : public Inputs, public Outputs {
 public:
  ControllerNode(const runtime::RunConfig& c, ControlLaw& law)
      : config_(c), participant_(c.dds, "controller_node"),
        states_(participant_, topic::kJointState, role_reader_qos(topic::kJointState, "controller", c.dds),
                [this] { on_arrival(); }),
        setpoints_(participant_, topic::kTaskSetpoint, role_reader_qos(topic::kTaskSetpoint, "controller", c.dds),
                   [this] { on_arrival(); }),
        commands_(participant_, topic::kControllerCommand,
                  role_reader_qos(topic::kControllerCommand, "controller", c.dds)),
        torque_(participant_, topic::kJointTorque, answer_qos(topic::kJointTorque, c), c.dds.peer_timeout),
        status_(participant_, topic::kControllerStatus, answer_qos(topic::kControllerStatus, c), c.dds.peer_timeout),
        applied_(participant_, topic::kAppliedCommand,
                 role_writer_qos(topic::kAppliedCommand, "controller", c.mode, c.dds)),
        handshake_(participant_, c, Role::controller), loop_(c, law, *this, *this) {}
  // The middleware's threads may still deliver (a plant sending its state again): from here on
  // they find the node closed.
  ~ControllerNode() override {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }

  int run() {
    const dds::DdsConfig& dds = config_.dds;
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
                 loop_.answered(), static_cast<unsigned long long>(deferred_));
    if (code == kExitOk && loop_.setpoint_held()) {
      std::fprintf(stderr, "controller_node: held the arm from step %lld on: trajectory_node's task_setpoint stopped coming\n",
                   static_cast<long long>(loop_.held_from()));
      code = kExitUnsafe;
    }
    wait_acknowledged(config_.dds.peer_timeout, torque_, status_, applied_);
    return code;
  }

 private:
  // Answers every joint_state until the last one (kExitOk) or a stop request. This thread waits
  // for the run's end, watches for a silent or departed peer, and writes what the listener
  // could not (a full history: the acknowledgements that free it arrive on the listener's
  // thread, which must not wait for them).
  int answer_states() {
    const dds::DdsConfig& dds = config_.dds;
    std::unique_lock<std::mutex> lock(mutex_);
    started_ = true;
    advance();
    long seen = -1;
    ResendSlices slices(dds);
    for (;;) {
      if (error_) std::rethrow_exception(error_);
      if (loop_.outcome()) return *loop_.outcome();
      if (!unsent_.empty()) {  // kept until written: the listener answers nothing meanwhile
        std::vector<Unsent> unsent = unsent_;
        lock.unlock();
        for (Unsent& u : unsent) u();
        lock.lock();
        unsent_.clear();
        advance();
        continue;
      }
      if (loop_.answered() != seen) {
        seen = loop_.answered();
        slices.restart();
      }
      const Wait w = wait_until(cv_, lock, slices.next(), [&] {
        return error_ || loop_.outcome() || !unsent_.empty() || loop_.answered() != seen;
      });
      if (w == Wait::stopped) return kExitInterrupted;
      if (w == Wait::timeout) loop_.check_peers(slices.over(), states_.matched() > 0, setpoints_.matched() > 0);
    }
  }

  // Samples have come (the middleware's thread).
  void on_arrival() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    advance();
    cv_.notify_all();
  }

  // The loop answers as far as the queued samples go (mutex_ held). An error ends the run: it
  // is handed to answer_states().
  void advance() {
    if (!started_ || error_) return;
    try {
      loop_.advance();
    } catch (...) {
      error_ = std::current_exception();
    }
  }

  // Inputs, from the readers.
  bool take_state(StateSample& out) override { return state_from(states_.try_take(state_), out); }
  bool take_newest_state(StateSample& out) override {
    std::size_t skipped = 0;
    return state_from(states_.take_latest(state_, skipped), out);
  }
  bool state_from(bool taken, StateSample& out) {
    if (taken) out = {from_msg(state_), state_.last()};
    return taken;
  }
  bool take_setpoint(runtime::Setpoint& out) override {
    if (!setpoints_.try_take(setpoint_)) return false;
    out = from_msg(setpoint_);
    return true;
  }
  bool take_command(Command& out) override {
    msg::ControllerCommand c;
    if (!commands_.try_take(c)) return false;
    out = {c.id(), c.apply_at_k(), c.subtask().to_string(), c.kp(), c.kv()};
    return true;
  }

  // Outputs, to the writers.
  void torque(const runtime::JointTorque& tau) override {
    torque_msg_ = to_msg(tau);
    send(torque_, torque_msg_, "joint_torque", tau.k);
  }
  void status(const StatusSample& s) override {
    msg::ControllerStatus m = to_msg(s.k, s.t, s.subtask, s.command_id, s.value, s.fault, s.compute_us);
    m.setpoint_held(s.setpoint_held);
    send(status_, m, "controller_status", s.k);
  }
  void applied(const Command& c) override {
    msg::ControllerCommand m;
    m.id(c.id);
    m.apply_at_k(c.apply_at_k);
    m.subtask(c.subtask);
    m.kp(c.kp);
    m.kv(c.kv);
    if (!applied_.write(m)) throw NodeError("could not publish applied_command " + std::to_string(c.id));
  }
  void note(const std::string& line) override { std::fprintf(stderr, "controller_node: %s\n", line.c_str()); }
  bool blocked() const override { return !unsent_.empty(); }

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

  const runtime::RunConfig& config_;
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
  msg::JointState state_;        // the samples as taken, reused
  msg::TaskSetpoint setpoint_;
  msg::JointTorque torque_msg_;

  // Shared by answer_states() and the listener's on_arrival() (mutex_ and closed_ come first).
  ControllerLoop loop_;
  bool started_ = false;                 // answer_states() has begun
  using Unsent = std::function<void()>;  // a write left to answer_states(), in order
  std::vector<Unsent> unsent_;
  std::uint64_t deferred_ = 0;  // times unsent_ began
  std::exception_ptr error_;    // what ended the run, on either thread
};

}  // namespace

int run_controller_node(int argc, char** argv, const std::string& name, const std::string& description,
                        const LawFactory& make_law) {
  return run_node(argc, argv, name, description, [&](const runtime::RunConfig& c) {
    const std::unique_ptr<ControlLaw> law = make_law(c);
    return ControllerNode(c, *law).run();
  });
}

}  // namespace subtask::controller_node

