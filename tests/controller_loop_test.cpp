// The controller node's rules without middleware (controller_node/controller_loop.hpp), fed by
// hand: each state answered once with the controller's own torque, a state sent again answered
// with the same torque, states and set points out of order refused by name, commands applied
// once, in order, at their step and refused whole when out of range, the realtime hold of a
// missing set point, nothing answered while the outputs are blocked, and the message for each
// silent or departed peer.
#include <gtest/gtest.h>

#include <deque>

#include "subtask/controller_node/controller_loop.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "test_support.hpp"

namespace subtask::controller_node {
namespace {

using runtime::NodeError;

runtime::RunConfig config(std::vector<std::string> overrides = {}) {
  return runtime::load_run_config(test::source_path("configs/paper_sim3.json"), overrides);
}

// Queues the test fills, and everything the loop answered.
class Fake final : public Inputs, public Outputs {
 public:
  bool take_state(StateSample& out) override { return pop(states, out); }
  bool take_newest_state(StateSample& out) override {
    if (states.empty()) return false;
    out = states.back();
    states.clear();
    return true;
  }
  bool take_setpoint(runtime::Setpoint& out) override { return pop(setpoints, out); }
  bool take_command(Command& out) override { return pop(commands, out); }

  void torque(const runtime::JointTorque& tau) override { torques.push_back(tau); }
  void status(const StatusSample& s) override {
    statuses.push_back({s.k, s.subtask, s.command_id, s.fault, s.setpoint_held});
  }
  void applied(const Command& c) override { applied_commands.push_back(c); }
  void note(const std::string& line) override { notes.push_back(line); }
  bool blocked() const override { return block; }

  std::deque<StateSample> states;
  std::deque<runtime::Setpoint> setpoints;
  std::deque<Command> commands;
  struct Status {
    std::int64_t k;
    std::string subtask;
    long long command_id;
    bool fault, setpoint_held;
  };
  std::vector<runtime::JointTorque> torques;
  std::vector<Status> statuses;
  std::vector<Command> applied_commands;
  std::vector<std::string> notes;
  bool block = false;

 private:
  template <typename T>
  static bool pop(std::deque<T>& q, T& out) {
    if (q.empty()) return false;
    out = q.front();
    q.pop_front();
    return true;
  }
};

// The plant's state of step k: the initial pose, moving a little with k.
StateSample state(const runtime::RunConfig& c, std::int64_t k, bool last = false) {
  const VectorN qd = VectorN::Constant(c.model.dof, 0.01 * static_cast<double>(k));
  return {runtime::JointState{k, k * c.plant.dt, c.q0 + 0.001 * qd, qd}, last};
}

struct Session {
  explicit Session(std::vector<std::string> overrides = {})
      : c(config(std::move(overrides))), trajectory(c), law(subtask_controller_law(c)), loop(c, *law, io, io),
        reference(c) {}
  void add_state(std::int64_t k, bool last = false) { io.states.push_back(state(c, k, last)); }
  void add_setpoint(std::int64_t k) { io.setpoints.push_back(trajectory.at(k)); }
  // The torque the controller itself gives for state k with set point k, in a run that has
  // answered steps 0 .. k-1 the same way.
  runtime::JointTorque expected(std::int64_t k) {
    runtime::JointTorque tau;
    ControllerStatus status;
    reference.compute(state(c, k).state, trajectory.at(k), tau, status);
    return tau;
  }

  runtime::RunConfig c;
  runtime::TrajectoryComponent trajectory;
  Fake io;
  std::unique_ptr<ControlLaw> law;
  ControllerLoop loop;
  runtime::ControllerComponent reference;
};

TEST(ControllerLoop, AnswersEachStateWithItsSetpointAsTheControllerDoes) {
  Session r;
  r.add_state(0);
  r.loop.advance();
  EXPECT_TRUE(r.io.torques.empty());  // set point 0 has not come: nothing to answer yet
  r.add_setpoint(0);
  r.add_setpoint(1);
  r.loop.advance();
  ASSERT_EQ(r.io.torques.size(), 1u);
  EXPECT_EQ(r.io.torques[0].tau, r.expected(0).tau);  // bit for bit
  r.add_state(1);
  r.loop.advance();
  ASSERT_EQ(r.io.torques.size(), 2u);
  EXPECT_EQ(r.io.torques[1].k, 1);
  EXPECT_EQ(r.io.torques[1].tau, r.expected(1).tau);
  ASSERT_EQ(r.io.statuses.size(), 2u);
  EXPECT_EQ(r.io.statuses[1].subtask, "manipulability");
  EXPECT_FALSE(r.io.statuses[1].fault);
  EXPECT_EQ(r.loop.answered(), 2);
  EXPECT_FALSE(r.loop.outcome());
  r.add_state(2, true);
  r.loop.advance();
  EXPECT_EQ(r.loop.outcome(), runtime::kExitOk);
  EXPECT_EQ(r.io.torques.size(), 2u);  // the final state is not answered
}

TEST(ControllerLoop, AStateSentAgainGetsTheSameTorqueAndNoNewStatus) {
  Session r;
  r.add_setpoint(0);
  r.add_state(0);
  r.add_state(0);
  r.add_state(0);
  r.loop.advance();
  ASSERT_EQ(r.io.torques.size(), 3u);
  EXPECT_EQ(r.io.torques[1].tau, r.io.torques[0].tau);
  EXPECT_EQ(r.io.torques[2].k, 0);
  EXPECT_EQ(r.io.statuses.size(), 1u);
  EXPECT_EQ(r.loop.answered(), 1);
  // Silent after two repeats: the plant's repair is not getting through.
  try {
    r.loop.check_peers(true, true, true);
    ADD_FAILURE() << "no error";
  } catch (const NodeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "plant_node sent joint_state 0 2 times more and no newer one within 10.000000 s: joint_torque 0 does "
              "not reach it");
  }
}

TEST(ControllerLoop, StatesAndSetpointsOutOfOrderEndTheRunNamingWhy) {
  Session lockstep;
  lockstep.add_setpoint(0);
  lockstep.add_state(0);
  lockstep.add_state(2);
  EXPECT_THROW(
      {
        try {
          lockstep.loop.advance();
        } catch (const NodeError& e) {
          EXPECT_STREQ(e.what(), "joint_state 2 arrived while step 1 was expected: samples were lost");
          throw;
        }
      },
      NodeError);

  Session realtime({"mode=realtime"});
  realtime.add_setpoint(0);
  realtime.add_setpoint(5);
  realtime.add_state(0);
  realtime.loop.advance();
  realtime.add_state(3);  // a gap is fine in realtime ...
  realtime.loop.advance();
  realtime.add_state(2);  // ... an older state is another plant
  try {
    realtime.loop.advance();
    ADD_FAILURE() << "no error";
  } catch (const NodeError& e) {
    EXPECT_STREQ(e.what(), "joint_state 2 arrived while step 4 was expected: is a second plant_node publishing in this "
                           "session?");
  }

  Session lost_setpoint;
  lost_setpoint.add_setpoint(1);
  lost_setpoint.add_state(0);
  try {
    lost_setpoint.loop.advance();
    ADD_FAILURE() << "no error";
  } catch (const NodeError& e) {
    EXPECT_STREQ(e.what(), "task_setpoint 1 arrived while step 0 was expected: samples were lost");
  }
}

TEST(ControllerLoop, RealtimeAnswersTheNewestStateOnly) {
  Session r({"mode=realtime"});
  for (int k = 0; k < 4; ++k) r.add_setpoint(k);
  r.add_state(0);
  r.loop.advance();
  r.add_state(1);
  r.add_state(2);
  r.add_state(3);
  r.loop.advance();
  ASSERT_EQ(r.io.torques.size(), 2u);
  EXPECT_EQ(r.io.torques[1].k, 3);
  EXPECT_FALSE(r.loop.setpoint_held());
}

TEST(ControllerLoop, RealtimeHoldsTheLastDesiredPositionOnceASetpointIsLate) {
  Session r({"mode=realtime"});
  r.add_setpoint(0);
  r.add_setpoint(1);
  r.add_state(0);
  r.loop.advance();
  r.add_state(1);
  r.loop.advance();
  r.add_state(2);  // set point 2 has not come: not waited for
  r.loop.advance();
  ASSERT_EQ(r.io.torques.size(), 3u);
  EXPECT_TRUE(r.loop.setpoint_held());
  EXPECT_EQ(r.loop.held_from(), 2);
  ASSERT_EQ(r.io.notes.size(), 1u);
  EXPECT_EQ(r.io.notes[0], "step 2: no task_setpoint in time: holding the last desired pose");
  // The hold: set point 1's position at zero velocity and acceleration, latched.
  runtime::Setpoint held = r.trajectory.at(1);
  held.k = 2;
  held.value.xd.setZero();
  held.value.xdd.setZero();
  runtime::ControllerComponent reference(r.c);
  runtime::JointTorque tau;
  ControllerStatus status;
  reference.compute(state(r.c, 2).state, held, tau, status);
  EXPECT_EQ(r.io.torques[2].tau, tau.tau);
  EXPECT_TRUE(r.io.statuses[2].setpoint_held);
  r.add_setpoint(3);  // late: not used
  r.add_state(3);
  r.loop.advance();
  EXPECT_TRUE(r.io.setpoints.empty());
  EXPECT_TRUE(r.io.statuses[3].setpoint_held);
}

TEST(ControllerLoop, CommandsApplyOnceInOrderAtTheirStepAndAreRefusedWhole) {
  Session r;
  r.io.commands.push_back({7, 2, "min_motion", 150.0, -1.0});
  r.io.commands.push_back({7, 0, "none", -1.0, -1.0});        // the same id again: ignored
  r.io.commands.push_back({8, 0, "", -1.0, 120.0});           // due at once
  r.io.commands.push_back({9, 0, "", 2e6, -1.0});             // kp out of range: refused whole
  r.io.commands.push_back({10, 1, "fastest", 130.0, -1.0});   // unknown subtask: refused whole
  r.io.commands.push_back({0, 0, "none", -1.0, -1.0});        // no id: ignored
  for (int k = 0; k < 4; ++k) {
    r.add_setpoint(k);
    r.add_state(k);
  }
  r.loop.advance();
  ASSERT_EQ(r.io.applied_commands.size(), 2u);
  EXPECT_EQ(r.io.applied_commands[0].id, 8);
  EXPECT_EQ(r.io.applied_commands[0].apply_at_k, 0);
  EXPECT_EQ(r.io.applied_commands[1].id, 7);
  EXPECT_EQ(r.io.applied_commands[1].apply_at_k, 2);
  EXPECT_EQ(r.io.statuses[0].command_id, 8);
  EXPECT_EQ(r.io.statuses[1].command_id, 8);
  EXPECT_EQ(r.io.statuses[1].subtask, "manipulability");
  EXPECT_EQ(r.io.statuses[2].command_id, 7);
  EXPECT_EQ(r.io.statuses[2].subtask, "min_motion");
  const std::vector<std::string> expected_notes{
      "step 0: command 8: subtask manipulability, kp 100, kv 120",
      "step 0: refused command 9: controller.kp: 2e+06 is outside the allowed range [0, 1e+06]",
      "step 1: refused command 10: unknown subtask 'fastest' (known: none, min_motion, manipulability, joint_limits)",
      "step 2: command 7: subtask min_motion, kp 150, kv 120"};
  EXPECT_EQ(r.io.notes, expected_notes);
  // Step 2 on runs min_motion with kp 150 and kv 120: the controller's own torque for it.
  runtime::RunConfig changed = config({"controller.subtask=min_motion", "controller.kp=150", "controller.kv=120"});
  runtime::ControllerComponent reference(changed);
  runtime::JointTorque tau;
  ControllerStatus status;
  reference.compute(state(r.c, 3).state, r.trajectory.at(3), tau, status);
  EXPECT_EQ(r.io.torques[3].tau, tau.tau);
}

// A law of one's own (the kit's ControlLaw): its torque and its subtask are what the loop
// answers, the gains' ranges are held for it, a refusal is a note, and its error ends the run.
class ConstantLaw final : public ControlLaw {
 public:
  bool compute(const runtime::JointState& state, const runtime::Setpoint&, runtime::JointTorque& out,
               ControllerStatus&) override {
    if (state.k == 2) throw std::runtime_error("the law gave up");
    out.tau = VectorN::Constant(7, 1.5);
    return true;
  }
  void command(const std::string& subtask, double, double) override {
    if (subtask == "mine") throw std::runtime_error("no such mode");
    ++commands;
  }
  const std::string& subtask() const override { return name; }
  double kp() const override { return 1.0; }
  double kv() const override { return 2.0; }

  std::string name = "constant";
  int commands = 0;
};

TEST(ControllerLoop, AnyLawAnswersAndItsRefusalsAndErrorsAreNamed) {
  const runtime::RunConfig c = config();
  const runtime::TrajectoryComponent trajectory(c);
  ConstantLaw law;
  Fake io;
  ControllerLoop loop(c, law, io, io);
  io.commands.push_back({1, 0, "", 2e6, -1.0});    // out of the config's range: never reaches the law
  io.commands.push_back({2, 0, "mine", -1.0, -1.0});  // refused by the law
  io.commands.push_back({3, 1, "", 120.0, -1.0});     // applied
  for (std::int64_t k = 0; k < 3; ++k) {
    io.setpoints.push_back(trajectory.at(k));
    io.states.push_back(state(c, k));
  }
  try {
    loop.advance();
    FAIL() << "the law's error did not end the run";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the law gave up");
  }
  ASSERT_EQ(io.torques.size(), 2u);
  EXPECT_EQ(io.torques[1].tau, VectorN::Constant(7, 1.5));
  EXPECT_EQ(io.torques[1].k, 1);
  EXPECT_EQ(io.statuses[1].subtask, "constant");
  EXPECT_EQ(io.statuses[1].command_id, 3);
  EXPECT_EQ(law.commands, 1);
  const std::vector<std::string> expected_notes{
      "step 0: refused command 1: controller.kp: 2e+06 is outside the allowed range [0, 1e+06]",
      "step 0: refused command 2: no such mode", "step 1: command 3: subtask constant, kp 1, kv 2"};
  EXPECT_EQ(io.notes, expected_notes);
}

TEST(ControllerLoop, NothingIsAnsweredWhileTheOutputsAreBlocked) {
  Session r;
  for (int k = 0; k < 3; ++k) {
    r.add_setpoint(k);
    r.add_state(k);
  }
  r.io.block = true;
  r.loop.advance();
  EXPECT_TRUE(r.io.torques.empty());
  r.io.block = false;
  r.loop.advance();
  EXPECT_EQ(r.io.torques.size(), 3u);
}

TEST(ControllerLoop, AStateThatIsNotFiniteIsAnsweredWithZeroTorqueThenEndsTheRun) {
  Session r;
  r.add_setpoint(0);
  StateSample s = state(r.c, 0);
  s.state.q[3] = std::nan("");
  r.io.states.push_back(s);
  try {
    r.loop.advance();
    ADD_FAILURE() << "no error";
  } catch (const NodeError& e) {
    EXPECT_STREQ(e.what(), "step 0: the joint_state was not finite");
  }
  ASSERT_EQ(r.io.torques.size(), 1u);
  EXPECT_TRUE(r.io.torques[0].tau.isZero());
  EXPECT_TRUE(r.io.statuses[0].fault);
}

// check_peers(silent, plant present, trajectory present): the message for each peer a step waits for.
std::string peer_error(Session& r, bool silent, bool plant, bool trajectory) {
  try {
    r.loop.check_peers(silent, plant, trajectory);
  } catch (const runtime::PeersNotFound& e) {
    return std::string("(no peers) ") + e.what();
  } catch (const NodeError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerLoop, ASilentOrDepartedPeerIsNamed) {
  Session r({"duration=0.003"});  // 3 steps
  EXPECT_EQ(peer_error(r, false, true, true), "");
  EXPECT_EQ(peer_error(r, true, true, true), "(no peers) plant_node sent no joint_state within 10.000000 s");
  r.add_state(0);
  r.loop.advance();  // waiting for set point 0
  EXPECT_EQ(peer_error(r, false, true, false), "trajectory_node left before it sent task_setpoint for step 0");
  EXPECT_EQ(peer_error(r, true, true, true), "trajectory_node sent no task_setpoint for step 0 within 10.000000 s");
  r.add_setpoint(0);
  r.loop.advance();
  EXPECT_EQ(peer_error(r, true, true, true), "plant_node sent no joint_state within 10.000000 s");
  EXPECT_EQ(peer_error(r, false, false, true), "plant_node left before the run's final state");
  for (int k = 1; k < 3; ++k) {
    r.add_setpoint(k);
    r.add_state(k);
  }
  r.loop.advance();
  EXPECT_FALSE(r.loop.outcome());
  EXPECT_EQ(peer_error(r, false, false, true), "");  // every step answered: its final state was lost
  EXPECT_EQ(r.loop.outcome(), runtime::kExitOk);
}

}  // namespace
}  // namespace subtask::controller_node
