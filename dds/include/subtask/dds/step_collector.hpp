// Subscribes to every step topic of a run and hands each complete step (state, setpoint,
// torque, controller status, plant status of the same k) to a RunRecorder, checking the step
// counters: in lockstep a gap is a lost sample and ends the run. In realtime mode the
// controller answers only the newest state, so a step is recorded with the newest torque and
// controller status computed at or before it.
#pragma once

#include <deque>
#include <optional>
#include <vector>

#include "subtask/dds/endpoint.hpp"
#include "subtask/runtime/run_recorder.hpp"
#include "subtask/msg/subtaskPubSubTypes.h"

namespace subtask::dds {

class StepCollector {
 public:
  StepCollector(Participant& participant, const runtime::RunConfig& config,
                runtime::RunRecorder& recorder);

  // Takes what has arrived (waiting for a joint_state until `until`) and records the complete
  // steps. True once the final state has been recorded.
  bool collect(Clock::time_point until);

  // Whether every step topic has matched its publisher (then it may announce as a recorder).
  bool writers_matched();

  long steps_recorded() const { return next_k_; }
  // Real-time figures from plant_status: p50/p99/max period [us], stale commands.
  nlohmann::json realtime_summary() const;

 private:
  template <typename R, typename Q>
  void drain(R& reader, Q& queue);
  void record_ready();

  const runtime::RunConfig& config_;
  runtime::RunRecorder& recorder_;
  Reader<msg::JointState, msg::JointStatePubSubType> states_;
  Reader<msg::TaskSetpoint, msg::TaskSetpointPubSubType> setpoints_;
  Reader<msg::JointTorque, msg::JointTorquePubSubType> torques_;
  Reader<msg::ControllerStatus, msg::ControllerStatusPubSubType> controller_status_;
  Reader<msg::PlantStatus, msg::PlantStatusPubSubType> plant_status_;
  std::deque<msg::JointState> state_q_;
  std::deque<msg::TaskSetpoint> setpoint_q_;
  std::deque<msg::JointTorque> torque_q_;
  std::deque<msg::ControllerStatus> cstatus_q_;
  std::deque<msg::PlantStatus> pstatus_q_;
  bool take_step_data(long k, msg::JointTorque& torque, msg::ControllerStatus& status);

  long next_k_ = 0;
  std::optional<msg::JointTorque> last_torque_;
  std::optional<msg::ControllerStatus> last_status_;
  bool done_ = false;
  std::vector<double> periods_us_;
  std::uint64_t stale_ = 0;
};

}  // namespace subtask::dds
