// Hands each complete step of a run (state, setpoint, torque, controller status, plant status
// of the same k) to a RunRecorder, checking the step counters: in lockstep a gap is a lost
// sample and ends the run. In realtime mode the controller answers only the newest state, so a
// step is recorded with the newest torque and controller status computed at or before it.
// Samples come as CDR bytes from a Recorder's tap (recorder.hpp), which has passed over
// repeated steps already.
#pragma once

#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "subtask/dds/endpoint.hpp"
#include "subtask/runtime/run_recorder.hpp"
#include "subtask/msg/subtaskPubSubTypes.h"

namespace subtask::dds {

class StepCollector {
 public:
  StepCollector(const runtime::RunConfig& config, runtime::RunRecorder& recorder);

  // A sample of `topic` (a Recorder's tap; any thread). Other topics are ignored.
  void offer(const std::string& topic, const std::vector<std::uint8_t>& cdr);

  // Waits until `until` (or a stop request), then decodes what has arrived and records the
  // complete steps. True once the final state has been recorded. Throws NodeError for a lost
  // sample or one that does not decode.
  bool collect(Clock::time_point until);

  long steps_recorded() const { return next_k_; }
  // Real-time figures from plant_status: p50/p99/max period [us], stale commands.
  nlohmann::json realtime_summary() const;

 private:
  void decode();
  void record_ready();
  bool take_step_data(long k, msg::JointTorque& torque, msg::ControllerStatus& status);

  const runtime::RunConfig& config_;
  runtime::RunRecorder& recorder_;
  std::mutex inbox_mutex_;
  std::vector<std::pair<int, std::vector<std::uint8_t>>> inbox_;  // (queue index, CDR), in arrival order
  std::deque<msg::JointState> state_q_;
  std::deque<msg::TaskSetpoint> setpoint_q_;
  std::deque<msg::JointTorque> torque_q_;
  std::deque<msg::ControllerStatus> cstatus_q_;
  std::deque<msg::PlantStatus> pstatus_q_;

  long next_k_ = 0;
  std::optional<msg::JointTorque> last_torque_;
  std::optional<msg::ControllerStatus> last_status_;
  bool done_ = false;
  std::vector<double> periods_us_;
  std::uint64_t stale_ = 0;
};

}  // namespace subtask::dds
