// Hands each complete step of a run (state, setpoint, torque, controller status, plant status
// of the same k) to a RunRecorder, checking the step counters: in lockstep a gap is a lost
// sample and ends the run. In realtime mode the controller answers only the newest state, so a
// step is recorded with the newest setpoint, torque and controller status at or before it, and
// states lost on the way are counted (a realtime plant never waits for a reader). Steps in the
// plant's safe state are recorded the same way: the controller may be gone. What the safety
// supervisor did is read off plant_status and controller_status (safety()).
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
  // For a message about a run cut short: the topics step steps_recorded() waits for and has no
  // sample of yet, as "joint_torque, controller_status".
  std::string missing() const;
  const runtime::SafetyReport& safety() const { return safety_; }
  // Real-time figures from plant_status: p50/p99/max period [us], stale commands, gaps.
  nlohmann::json realtime_summary() const;

 private:
  void decode();
  void record_ready();
  // Step k's sample of a queue: the front, which is step k, or (`newest`) the newest at or
  // before k (zeros before the first, unless `wait_first`). False while it has not come.
  template <typename Msg>
  bool take(std::deque<Msg>& queue, std::optional<Msg>& last, long k, bool newest, bool wait_first, Msg& out);
  void note_safety(const msg::PlantStatus& ps, const msg::ControllerStatus& cs);
  // A lockstep step has all of its samples; realtime and safe-state steps take the newest, as
  // do the last steps of a run that ended in the safe state (a node that died before it may
  // have taken samples with it). `safe_state`: the step's plant_status is in the safe state.
  bool takes_newest(bool safe_state) const;
  // A realtime plant waits for the controller's first answer before its clock starts.
  bool waits_first_answer(bool safe_state) const;

  const runtime::RunConfig& config_;
  runtime::RunRecorder& recorder_;
  std::mutex inbox_mutex_;
  std::vector<std::pair<int, std::vector<std::uint8_t>>> inbox_;  // (queue index, CDR), in arrival order
  std::deque<msg::JointState> state_q_;
  std::deque<msg::TaskSetpoint> setpoint_q_;
  std::deque<msg::JointTorque> torque_q_;
  std::deque<msg::ControllerStatus> cstatus_q_;
  std::deque<msg::PlantStatus> pstatus_q_;

  const bool realtime_;
  long next_k_ = 0;
  std::optional<msg::TaskSetpoint> last_setpoint_;
  std::optional<msg::JointTorque> last_torque_;
  std::optional<msg::ControllerStatus> last_status_;
  runtime::SafetyReport safety_;
  bool final_seen_ = false;    // the plant's final state has arrived
  bool tripped_seen_ = false;  // a plant_status in the safe state has arrived
  bool done_ = false;
  std::vector<double> periods_us_;
  std::uint64_t stale_ = 0;
  long gaps_ = 0;  // realtime: steps not recorded (samples lost on the way)
  // realtime: which, as ranges [first, last] in order (the first kMaxGapRanges)
  std::vector<std::pair<long, long>> gap_ranges_;
  void note_gap(long first, long last);
};

}  // namespace subtask::dds
