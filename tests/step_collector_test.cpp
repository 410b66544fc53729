// The launcher's StepCollector: which samples make a step, what it records, and what it names
// when a step is incomplete or samples were lost. Samples are offered as CDR, as a Recorder's
// tap hands them over.
#include <gtest/gtest.h>

#include "subtask/dds/node.hpp"
#include "subtask/dds/step_collector.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::dds {
namespace {

template <typename PubSub, typename Msg>
std::vector<std::uint8_t> cdr(Msg m) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}

class StepCollectorTest : public ::testing::Test {
 protected:
  explicit StepCollectorTest(const std::string& mode = "lockstep")
      : config_(runtime::load_run_config(SUBTASK_SOURCE_DIR "/configs/paper_sim1.json", {"mode=" + mode})),
        recorder_(config_, ""), collector_(config_, recorder_) {}

  void state(long k, bool last = false) {
    msg::JointState m;
    m.k(k);
    m.t(0.001 * static_cast<double>(k));
    m.last(last);
    m.q(std::vector<double>(7, 0.1));
    m.qd(std::vector<double>(7, 0.0));
    collector_.offer(topic::kJointState, cdr<msg::JointStatePubSubType>(m));
  }
  void setpoint(long k) {
    msg::TaskSetpoint m;
    m.k(k);
    m.x({0.1, 0.2, 0.3});
    m.xd({0.0, 0.0, 0.0});
    m.xdd({0.0, 0.0, 0.0});
    collector_.offer(topic::kTaskSetpoint, cdr<msg::TaskSetpointPubSubType>(m));
  }
  void torque(long k) {
    msg::JointTorque m;
    m.k(k);
    m.tau(std::vector<double>(7, 1.0));
    collector_.offer(topic::kJointTorque, cdr<msg::JointTorquePubSubType>(m));
  }
  void controller_status(long k) {
    msg::ControllerStatus m;
    m.k(k);
    m.e({0.0, 0.0, 0.0});
    m.ed({0.0, 0.0, 0.0});
    m.eN_dot(std::vector<double>(7, 0.0));
    collector_.offer(topic::kControllerStatus, cdr<msg::ControllerStatusPubSubType>(m));
  }
  void plant_status(long k, const std::string& safe_state = "") {
    msg::PlantStatus m;
    m.k(k);
    m.safe_state(safe_state);
    if (!safe_state.empty()) m.message("controller_node sent no new joint_torque");
    collector_.offer(topic::kPlantStatus, cdr<msg::PlantStatusPubSubType>(m));
  }
  void whole_step(long k) {
    state(k);
    setpoint(k);
    torque(k);
    controller_status(k);
    plant_status(k);
  }
  bool collect() { return collector_.collect(Clock::now()); }

  runtime::RunConfig config_;
  runtime::RunRecorder recorder_;
  StepCollector collector_;
};

TEST_F(StepCollectorTest, RecordsWholeStepsUntilTheFinalState) {
  whole_step(0);
  whole_step(1);
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.steps_recorded(), 2);
  state(2, true);
  EXPECT_TRUE(collect());
}

TEST_F(StepCollectorTest, AStepWaitsForEachOfItsSamplesAndNamesTheMissingOnes) {
  EXPECT_EQ(collector_.missing(), "joint_state, task_setpoint, joint_torque, controller_status, plant_status");
  state(0);
  setpoint(0);
  plant_status(0);
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.steps_recorded(), 0);
  EXPECT_EQ(collector_.missing(), "joint_torque, controller_status");
  torque(0);
  controller_status(0);
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.steps_recorded(), 1);
}

TEST_F(StepCollectorTest, ASkippedStepIsALostSample) {
  whole_step(0);
  whole_step(2);
  try {
    collect();
    FAIL() << "a gap was accepted";
  } catch (const NodeError& e) {
    EXPECT_STREQ(e.what(), "joint_state 2 arrived while step 1 was expected: samples were lost");
  }
}

TEST_F(StepCollectorTest, AStepInTheSafeStateNeedsNoControllerSamples) {
  whole_step(0);
  state(1);
  plant_status(1, "hold");
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.steps_recorded(), 2);  // step 1 took step 0's torque and status
  EXPECT_EQ(collector_.safety().safe_state, "hold");
  EXPECT_EQ(collector_.safety().tripped_at, 1);
  state(2);
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.missing(), "plant_status");  // not the controller's topics: it is gone
}

class RealtimeStepCollectorTest : public StepCollectorTest {
 protected:
  RealtimeStepCollectorTest() : StepCollectorTest("realtime") {}
};

TEST_F(RealtimeStepCollectorTest, StatesLostOnTheWayAreCountedNotFatal) {
  whole_step(0);
  state(3);
  plant_status(3);
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.steps_recorded(), 4);  // 0, then 3 with the newest controller samples
  EXPECT_EQ(collector_.realtime_summary()["gaps"], 2);
}

TEST_F(RealtimeStepCollectorTest, OnlyTheControllersFirstAnswerIsWaitedFor) {
  state(0);
  plant_status(0);
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.missing(), "controller_status");  // the plant's clock waits for it
  controller_status(0);
  state(1);
  EXPECT_FALSE(collect());
  EXPECT_EQ(collector_.missing(), "plant_status");
}

}  // namespace
}  // namespace subtask::dds
