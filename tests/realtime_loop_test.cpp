// The realtime plant loop without middleware (plant_node/realtime_loop.hpp), on scripted
// devices: the watchdog counts wall time, not ticks; the loop's own stall does not trip it while
// the controller answers; a publisher that takes nothing never holds the loop up; a device that
// stops cycling ends in the safe state naming it; the supervisor's brake reaches the device; an
// answer within the window drives its own state's cycle; a
// device of callbacks (the other languages' drivers) refuses a state that is not finite.
#include <gtest/gtest.h>

#include <thread>

#include "subtask/plant_node/callback_device.hpp"
#include "subtask/plant_node/realtime_loop.hpp"
#include "subtask/plant_node/simulated_arm.hpp"
#include "subtask/plant_engine.hpp"
#include "test_support.hpp"

namespace subtask::plant_node {
namespace {

runtime::RunConfig config(std::vector<std::string> overrides) {
  overrides.push_back("mode=realtime");
  return runtime::load_run_config(test::source_path("configs/paper_sim1.json"), overrides);
}

// An arm that holds still, cycles every `period` of wall time (but for the scripted stalls)
// and answers each state as a controller would, unless `answering` is off.
class ScriptedArm : public Device {
 public:
  ScriptedArm(const runtime::RunConfig& c, runtime::LatestValue<runtime::JointTorque>& commands,
              std::chrono::microseconds period)
      : commands_(commands), period_(period), q_(c.q0), qd_(VectorN::Zero(c.model.dof)), tau_(VectorN::Zero(c.model.dof)) {}

  std::string name() const override { return "the scripted arm"; }
  bool can_lockstep() const override { return false; }
  bool wait_cycle(Clock::time_point) override {
    if (cycle_ == silent_from) return false;
    std::this_thread::sleep_for(cycle_ == stall_at ? stall : period_);
    // Tick k's cycle: the controller has answered state k (published by tick k - 1).
    if (answering) commands_.write(runtime::JointTorque{cycle_, 0.0, tau_});
    ++cycle_;
    return true;
  }
  PlantStepStatus step(const VectorN&) override {
    ++torque_steps;
    return {};
  }
  PlantStepStatus step_braked() override {
    ++braked_steps;
    return {};
  }
  const VectorN& q() const override { return q_; }
  const VectorN& qd() const override { return qd_; }

  bool answering = true;
  long stall_at = -1;                       // the cycle that takes `stall` instead of a period
  Clock::duration stall{};
  long silent_from = -1;                    // from this cycle on, no cycle begins
  long torque_steps = 0, braked_steps = 0;

 private:
  runtime::LatestValue<runtime::JointTorque>& commands_;
  Clock::duration period_;
  long cycle_ = 0;
  VectorN q_, qd_, tau_;
};

struct Rig {
  explicit Rig(std::vector<std::string> overrides, std::chrono::microseconds period = std::chrono::microseconds(1000),
               std::size_t queue = 4096)
      : c(config(std::move(overrides))), safety(c.model, c.safety, c.plant.dt), ticks(queue), arm(c, commands, period) {}
  RealtimeReport run() {
    RealtimeLoop loop(arm, safety, c, commands, ticks, "controller_node");
    const runtime::JointTorque first{0, 0.0, VectorN::Zero(c.model.dof)};
    return loop.run(first, runtime::JointState{0, 0.0, c.q0, VectorN::Zero(c.model.dof)}, [] { return false; });
  }
  runtime::RunConfig c;
  SafetySupervisor safety;
  runtime::LatestValue<runtime::JointTorque> commands;
  runtime::SampleQueue<PlantTick> ticks;
  ScriptedArm arm;
};

// Cycles 5 ms apart against a 20 ms timeout: the watchdog trips after 20 ms of wall time, about
// four cycles, where counting its own 1 ms ticks would have taken twenty. A busy machine only
// makes cycles longer, so fewer.
TEST(RealtimeLoop, TheWatchdogCountsWallTimeNotTicks) {
  Rig rig({"plant.command_timeout=0.02", "duration=1"}, std::chrono::microseconds(5000));
  rig.arm.answering = false;
  const RealtimeReport r = rig.run();
  ASSERT_TRUE(rig.safety.tripped());
  EXPECT_GE(rig.safety.tripped_at(), 1);
  EXPECT_LE(rig.safety.tripped_at(), 5);
  EXPECT_NE(rig.safety.reason().find("controller_node sent no new joint_torque for"), std::string::npos) << rig.safety.reason();
  EXPECT_GE(r.longest_silence, 0.02);
  EXPECT_EQ(rig.safety.state(), SafeState::hold);
}

// The loop itself held for 100 ms (five timeouts) while the controller answered: the newest
// command waits for it, so the watchdog does not trip, and the wait is reported.
TEST(RealtimeLoop, ALoopStallWithTheControllerAnsweringDoesNotTrip) {
  Rig rig({"plant.command_timeout=0.02", "duration=0.2"});
  rig.arm.stall_at = 50;
  rig.arm.stall = std::chrono::milliseconds(100);
  const RealtimeReport r = rig.run();
  EXPECT_FALSE(rig.safety.tripped()) << rig.safety.reason();
  EXPECT_EQ(r.ticks, 200);
  EXPECT_GE(r.longest_silence, 0.1);
}

// Nobody takes the ticks (a publisher thread stuck in the middleware): the run still ends, and
// what found no room is counted.
TEST(RealtimeLoop, APublisherThatTakesNothingNeverHoldsTheLoop) {
  Rig rig({"duration=0.3"}, std::chrono::microseconds(1000), 16);
  const RealtimeReport r = rig.run();
  EXPECT_EQ(r.ticks, 300);
  EXPECT_EQ(r.unpublished, 300u - 16u);
  EXPECT_FALSE(rig.safety.tripped());
  EXPECT_EQ(r.stale, 0u);  // every command answered its state
}

TEST(RealtimeLoop, ADeviceThatStopsCyclingEndsInTheSafeStateNamingIt) {
  Rig rig({"plant.command_timeout=0.05", "duration=1"});
  rig.arm.silent_from = 30;
  const RealtimeReport r = rig.run();
  EXPECT_TRUE(r.device_lost);
  EXPECT_EQ(r.ticks, 31);  // the 30 it cycled, and the one that names the trip
  PlantTick t;
  for (int i = 0; i < 31; ++i) ASSERT_TRUE(rig.ticks.pop(t, Clock::now()));
  EXPECT_TRUE(t.final);
  EXPECT_EQ(t.safe_state, SafeState::hold);
  EXPECT_TRUE(t.tripped_now);
  ASSERT_TRUE(rig.safety.tripped());
  EXPECT_NE(rig.safety.reason().find("the scripted arm began no cycle"), std::string::npos) << rig.safety.reason();
}

// With plant.on_command_loss = brake, the device gets brake commands from the trip on.
TEST(RealtimeLoop, TheSupervisorsBrakeReachesTheDevice) {
  Rig rig({"plant.command_timeout=0.02", "plant.on_command_loss=brake", "duration=0.5"});
  rig.arm.answering = false;
  const RealtimeReport r = rig.run();
  ASSERT_EQ(rig.safety.state(), SafeState::brake);
  EXPECT_GT(rig.arm.braked_steps, 0);
  EXPECT_EQ(rig.arm.torque_steps + rig.arm.braked_steps, r.ticks);
  EXPECT_LT(r.ticks, 500);  // at rest at once: the safe phase ends the run early
}

// A real arm's state comes with its cycle: the loop publishes it and waits, until the answer
// window closes (18 of the 20 ms here, generous on a busy machine), for the controller that
// answers only what it was sent. Each answer then drives the cycle of its own state.
TEST(RealtimeLoop, AnAnswerWithinTheWindowDrivesTheCycleOfItsState) {
  Rig rig({"plant.dt=0.02", "plant.answer_window=0.9", "plant.command_timeout=1", "duration=0.4"},
          std::chrono::microseconds(20000));
  rig.arm.answering = false;
  std::thread controller([&] {
    PlantTick t;
    do {
      if (!rig.ticks.pop(t, Clock::now() + std::chrono::seconds(30))) return;
      rig.commands.write(runtime::JointTorque{t.state.k, t.state.t, VectorN::Zero(rig.c.model.dof)});
    } while (!t.final);
  });
  const RealtimeReport r = rig.run();
  controller.join();
  EXPECT_EQ(r.ticks, 20);
  EXPECT_EQ(r.stale, 0u);
  EXPECT_FALSE(rig.safety.tripped()) << rig.safety.reason();
}

// Every tick reaches the queue in order with its state (k + 1) and its status (k); the last
// one's state is the run's final state.
TEST(RealtimeLoop, TicksCarryStepKsStatusAndStateKPlusOne) {
  Rig rig({"duration=0.05"});
  rig.run();
  PlantTick t;
  for (long k = 0; k < 50; ++k) {
    ASSERT_TRUE(rig.ticks.pop(t, Clock::now()));
    EXPECT_EQ(t.k, k);
    EXPECT_EQ(t.state.k, k + 1);
    EXPECT_DOUBLE_EQ(t.state.t, static_cast<double>(k + 1) * 1e-3);
    EXPECT_EQ(t.final, k == 49);  // the run's final state, sent as joint_state.last
  }
  EXPECT_FALSE(rig.ticks.pop(t, Clock::now()));
}

// The simulated arm as a device steps exactly as the plant it wraps.
TEST(SimulatedArm, StepsAsItsPlant) {
  const runtime::RunConfig c = runtime::load_run_config(test::source_path("configs/paper_sim1.json"));
  SimulatedArm arm(c, false);
  auto plant = make_plant(c.model, c.plant);
  plant->reset(c.q0, VectorN::Zero(c.model.dof));
  const VectorN tau = VectorN::Constant(c.model.dof, 0.5);
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(arm.wait_cycle(Clock::now()));  // lockstep: at once, whatever the deadline
    arm.step(tau);
    plant->step(tau);
  }
  EXPECT_EQ(arm.q(), plant->q());
  EXPECT_EQ(arm.qd(), plant->qd());
  EXPECT_TRUE(arm.can_lockstep());
}

// A driver's callbacks: the first cycle comes in the constructor; a measured state that is not
// finite is not taken and ends the cycles, naming why; a brake reaches the driver as nullptr.
TEST(CallbackDevice, RefusesAStateThatIsNotFiniteAndKeepsTheLastFinite) {
  const runtime::RunConfig c = config({"dds.peer_timeout=0.1"});
  double measured = 0.5;
  std::vector<bool> braked;
  CallbackDevice arm(
      "the callback arm",
      [&](double, VectorN& q, VectorN& qd) {
        q.setConstant(measured);
        qd.setZero();
        return true;
      },
      [&](const VectorN* tau) { braked.push_back(tau == nullptr); }, c);
  EXPECT_EQ(arm.q(), VectorN::Constant(c.model.dof, 0.5));
  arm.step(VectorN::Zero(c.model.dof));
  arm.step_braked();
  EXPECT_EQ(braked, (std::vector<bool>{false, true}));
  measured = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(arm.wait_cycle(Clock::now()));
  EXPECT_EQ(arm.fault(), "measured a state that is not finite");
  EXPECT_EQ(arm.q(), VectorN::Constant(c.model.dof, 0.5));
  measured = 0.25;
  EXPECT_FALSE(arm.wait_cycle(Clock::now())) << "a device that measured garbage stays silent";
}

TEST(CallbackDevice, ADriverThatNeverCyclesIsNamedWithItsTimeout) {
  const runtime::RunConfig c = config({"dds.peer_timeout=0.1"});
  try {
    CallbackDevice arm(
        "the callback arm", [](double, VectorN&, VectorN&) { return false; }, [](const VectorN*) {}, c);
    FAIL() << "a device without a first cycle was made";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the callback arm began no cycle within dds.peer_timeout (0.100000 s)");
  }
}

}  // namespace
}  // namespace subtask::plant_node
