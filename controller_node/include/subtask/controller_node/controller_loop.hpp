// The controller node's rules, without middleware: for every joint_state it takes the
// task_setpoint of the same step, applies the controller_commands due, and answers with the
// joint_torque and controller_status of that step. The node feeds it from its DDS readers and
// writes what it answers; a test feeds it by hand (tests/controller_loop_test.cpp). The rules
// are the topic contract's (docs/topics.md: Lockstep, Realtime, Commands):
//   - lockstep: every state in order (one plant), each answered once; a state sent again (the
//     plant's repair of a lost torque) is answered with the same torque;
//   - realtime: the newest state only. A set point that has not come when its state is
//     answered is not waited for: the last desired position is held at zero velocity for the
//     rest of the run (and the node exits 3);
//   - commands: each id applied once, in the order received, at the step it names (at once if
//     that has passed), between two updates; one with an unknown subtask or a gain outside the
//     config's range is refused whole, with a note.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "subtask/controller_node/control_law.hpp"
#include "subtask/runtime/components.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::controller_node {

// A joint_state as received: the plant's state of step k, or its final state (`last`).
struct StateSample {
  runtime::JointState state;
  bool last = false;
};

// A controller_command as received (idl/subtask.idl).
struct Command {
  long long id = 0;             // > 0; each id is applied once
  std::int64_t apply_at_k = 0;  // the step it takes effect at; in an applied one, the step it did
  std::string subtask;          // "": unchanged
  double kp = -1.0;             // [1/s^2]; < 0: unchanged
  double kv = -1.0;             // [1/s]; < 0: unchanged
};

// The controller_status of one step.
struct StatusSample {
  std::int64_t k = 0;
  double t = 0.0;  // [s]
  const std::string& subtask;
  long long command_id;          // the last command applied (0: none)
  const ControllerStatus& value;
  bool fault;                    // the state was not finite: the torque is zero
  double compute_us;             // wall time of the update [us]
  bool setpoint_held;            // realtime: holding the last desired position
};

// Where the loop takes its samples from, in arrival order (a node: its readers).
class Inputs {
 public:
  virtual ~Inputs() = default;
  virtual bool take_state(StateSample& out) = 0;         // lockstep: the oldest; false if none
  virtual bool take_newest_state(StateSample& out) = 0;  // realtime: the newest, dropping older ones
  virtual bool take_setpoint(runtime::Setpoint& out) = 0;
  virtual bool take_command(Command& out) = 0;
};

// Where its answers go, in order (a node: its writers). An output may throw NodeError.
class Outputs {
 public:
  virtual ~Outputs() = default;
  virtual void torque(const runtime::JointTorque& tau) = 0;
  virtual void status(const StatusSample& status) = 0;
  virtual void applied(const Command& command) = 0;  // apply_at_k: the step it took effect at
  virtual void note(const std::string& line) = 0;    // for the node's log ("step 5: ...")
  // True while answers are held back (a writer's history had no room): the loop answers no
  // further state until it is false again.
  virtual bool blocked() const = 0;
};

class ControllerLoop {
 public:
  // Answers with `law` (which it keeps until it is destroyed).
  ControllerLoop(const runtime::RunConfig& config, ControlLaw& law, Inputs& in, Outputs& out);

  // Answers as far as the inputs go, without waiting, until the outputs are blocked or the run
  // has ended. NodeError for a broken rule: states out of order (another plant, lost samples),
  // a lost set point, a state that is not finite (answered with zero torque first).
  void advance();
  // The run's exit code once it has ended (the final state has come): kExitOk.
  std::optional<int> outcome() const { return outcome_; }
  // After `silent` (dds.peer_timeout without an answer), or at any time with a peer gone: the
  // NodeError naming the peer a step waits for (PeersNotFound before step 0). A plant gone
  // once every step was answered ends the run (its final state may have been lost).
  void check_peers(bool silent, bool plant_present, bool trajectory_present);

  long answered() const { return answered_; }           // steps answered
  bool setpoint_held() const { return setpoint_held_; }  // realtime: holding since held_from()
  std::int64_t held_from() const { return held_from_; }

 private:
  bool advance_one();  // one state answered (true), or what it needs has not come (false)
  void check_order(const runtime::JointState& s);
  bool setpoint_for(std::int64_t k, runtime::Setpoint& sp);
  void apply_commands(std::int64_t k);
  void apply(const Command& c, std::int64_t k);
  void step(const runtime::JointState& state, const runtime::Setpoint& sp);

  const runtime::RunConfig& config_;
  const bool lockstep_;  // else realtime
  Inputs& in_;
  Outputs& out_;
  ControlLaw& law_;
  // The config's ranges of a command's gains, looked up once: never in the answer path.
  const runtime::KeyInfo& kp_key_;
  const runtime::KeyInfo& kv_key_;
  ControllerStatus status_value_;
  std::vector<Command> pending_;        // received, not yet due, in arrival order
  std::set<long long> seen_;            // ids received
  long long command_id_ = 0;            // the last applied
  std::int64_t next_state_ = 0;         // the step of the joint_state due next
  runtime::JointTorque last_torque_;    // the answer to state next_state_ - 1
  runtime::Setpoint last_setpoint_;     // the one used last
  std::deque<runtime::Setpoint> ahead_;  // realtime: set points taken, not yet due
  bool setpoint_held_ = false;
  std::int64_t held_from_ = -1;
  std::optional<runtime::JointState> waiting_;  // taken, waiting for its task_setpoint
  long answered_ = 0;
  long repeats_ = 0;  // states answered again since the last step
  std::optional<int> outcome_;
};

}  // namespace subtask::controller_node
