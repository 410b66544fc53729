#include "subtask/dds/step_collector.hpp"

#include <algorithm>
#include <thread>
#include <type_traits>

#include "subtask/dds/convert.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/topics.hpp"

namespace subtask::dds {
namespace {

// Whether the front of `queue` is step k; any other step there means samples were lost.
template <typename Q>
bool front_is(const Q& queue, long k, const char* topic) {
  if (queue.empty()) return false;
  if (queue.front().k() != k) {
    throw NodeError(std::string(topic) + " " + std::to_string(queue.front().k()) + " arrived while step " +
                    std::to_string(k) + " was expected: samples were lost");
  }
  return true;
}

enum Queue { kState, kSetpoint, kTorque, kControllerStatus, kPlantStatus };

int queue_of(const std::string& t) {
  if (t == topic::kJointState) return kState;
  if (t == topic::kTaskSetpoint) return kSetpoint;
  if (t == topic::kJointTorque) return kTorque;
  if (t == topic::kControllerStatus) return kControllerStatus;
  if (t == topic::kPlantStatus) return kPlantStatus;
  return -1;
}

// The sample in `cdr`, decoded by the IDL's generated type support.
template <typename PubSub, typename Msg>
Msg decode_as(const std::vector<std::uint8_t>& cdr, const char* topic) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  std::copy(cdr.begin(), cdr.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(cdr.size());
  Msg m;
  bool ok = false;
  try {
    ok = PubSub().deserialize(&payload, &m);
  } catch (const std::exception&) {  // Fast CDR throws for a sequence over its bound
  }
  if (!ok) throw NodeError(std::string("a ") + topic + " sample did not decode as its IDL type");
  return m;
}

// A zero sample of the type, for a step before its first: zero setpoint (R_d = I), torque and
// errors, in the sizes of n joints and the task's m rows.
template <typename Msg>
Msg placeholder(int n, int m_rows) {
  Msg m;
  const auto zeros = [](int size) { return std::vector<double>(static_cast<std::size_t>(size), 0.0); };
  if constexpr (std::is_same_v<Msg, msg::JointTorque>) m.tau(zeros(n));
  if constexpr (std::is_same_v<Msg, msg::ControllerStatus>) {
    m.e(zeros(m_rows));
    m.ed(zeros(m_rows));
    m.eN_dot(zeros(n));
  }
  if constexpr (std::is_same_v<Msg, msg::TaskSetpoint>) {
    m.x(zeros(3));
    m.xd(zeros(m_rows));
    m.xdd(zeros(m_rows));
    if (m_rows == 6) m.orientation({1.0, 0.0, 0.0, 0.0});
  }
  return m;
}

}  // namespace

StepCollector::StepCollector(const runtime::RunConfig& config, runtime::RunRecorder& recorder)
    : config_(config), recorder_(recorder), realtime_(config.mode == Mode::realtime) {}

void StepCollector::offer(const std::string& topic, const std::vector<std::uint8_t>& cdr) {
  const int q = queue_of(topic);
  if (q < 0) return;
  std::lock_guard<std::mutex> lock(inbox_mutex_);
  inbox_.emplace_back(q, cdr);
}

bool StepCollector::collect(Clock::time_point until) {
  // Woken by the period, not by each sample: the collector is not on the lockstep's path.
  while (Clock::now() < until && !stop_requested()) {
    std::this_thread::sleep_for(std::min<Clock::duration>(until - Clock::now(), std::chrono::milliseconds(50)));
  }
  decode();
  record_ready();
  return done_;
}

void StepCollector::decode() {
  std::vector<std::pair<int, std::vector<std::uint8_t>>> arrived;
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    arrived.swap(inbox_);
  }
  for (auto& [q, cdr] : arrived) {
    switch (q) {
      case kState:
        state_q_.push_back(decode_as<msg::JointStatePubSubType, msg::JointState>(cdr, topic::kJointState));
        final_seen_ |= state_q_.back().last();
        break;
      case kSetpoint: setpoint_q_.push_back(decode_as<msg::TaskSetpointPubSubType, msg::TaskSetpoint>(cdr, topic::kTaskSetpoint)); break;
      case kTorque: torque_q_.push_back(decode_as<msg::JointTorquePubSubType, msg::JointTorque>(cdr, topic::kJointTorque)); break;
      case kControllerStatus: cstatus_q_.push_back(decode_as<msg::ControllerStatusPubSubType, msg::ControllerStatus>(cdr, topic::kControllerStatus)); break;
      default:
        pstatus_q_.push_back(decode_as<msg::PlantStatusPubSubType, msg::PlantStatus>(cdr, topic::kPlantStatus));
        tripped_seen_ |= pstatus_q_.back().safe_state().size() != 0;
        break;
    }
  }
}

void StepCollector::record_ready() {
  while (!done_ && !state_q_.empty()) {
    if (realtime_ && state_q_.front().k() > next_k_) {  // states lost on the way: counted
      note_gap(next_k_, static_cast<long>(state_q_.front().k()) - 1);
      next_k_ = state_q_.front().k();
    }
    if (!front_is(state_q_, next_k_, "joint_state")) return;
    const msg::JointState& s = state_q_.front();
    if (s.last()) {
      recorder_.add_state(from_msg(s));
      state_q_.pop_front();
      done_ = true;
      return;
    }
    if (realtime_) {
      while (!pstatus_q_.empty() && pstatus_q_.front().k() < next_k_) pstatus_q_.pop_front();
      if (!pstatus_q_.empty() && pstatus_q_.front().k() > next_k_) {  // this step's status was lost
        note_gap(next_k_, next_k_);
        state_q_.pop_front();
        ++next_k_;
        continue;
      }
    }
    if (!front_is(pstatus_q_, next_k_, "plant_status")) return;  // the rest of step k is on its way
    const msg::PlantStatus& ps = pstatus_q_.front();
    const bool safe = ps.safe_state().size() != 0;
    const bool newest = takes_newest(safe);
    msg::TaskSetpoint setpoint;
    msg::JointTorque torque;
    msg::ControllerStatus cstatus;
    const bool first_answer_due = waits_first_answer(safe);
    if (!newest && !(front_is(setpoint_q_, next_k_, "task_setpoint") && front_is(torque_q_, next_k_, "joint_torque") &&
                     front_is(cstatus_q_, next_k_, "controller_status"))) {
      return;  // the rest of step k is on its way
    }
    if (!take(setpoint_q_, last_setpoint_, next_k_, newest, false, setpoint) ||
        !take(torque_q_, last_torque_, next_k_, newest, false, torque) ||
        !take(cstatus_q_, last_status_, next_k_, newest, first_answer_due, cstatus)) {
      return;
    }
    note_safety(ps, cstatus);
    PlantStepStatus plant_status;
    plant_status.clamped = ps.clamped();
    plant_status.outside_limits = ps.outside_limits();
    plant_status.over_speed = ps.over_speed();
    plant_status.fault = ps.fault();
    if (realtime_) {
      periods_us_.push_back(ps.period_us());
      stale_ = ps.stale_commands();
    }
    const runtime::JointState state = from_msg(s);
    recorder_.add_state(state);
    recorder_.add_step(state, from_msg(setpoint), from_msg(torque), from_msg(cstatus), plant_status);
    state_q_.pop_front();
    pstatus_q_.pop_front();
    ++next_k_;
  }
}

bool StepCollector::takes_newest(bool safe_state) const {
  return realtime_ || safe_state || (final_seen_ && tripped_seen_);
}

bool StepCollector::waits_first_answer(bool safe_state) const { return realtime_ && !safe_state; }

std::string StepCollector::missing() const {
  // What record_ready() waits for at step next_k_: its state and plant status, and the
  // controller's samples unless the step takes the newest (then only a realtime plant's first
  // answer). Before its plant status has come, a step is in the safe state if the plant has
  // tripped: the safe state latches.
  const bool safe = pstatus_q_.empty() ? tripped_seen_ : pstatus_q_.front().safe_state().size() != 0;
  const bool own = !takes_newest(safe);
  const bool first = waits_first_answer(safe) && !last_status_;
  std::string topics;
  const auto add_if = [&](bool absent, const char* topic) {
    if (absent) topics += (topics.empty() ? "" : ", ") + std::string(topic);
  };
  add_if(state_q_.empty(), topic::kJointState);
  add_if(own && setpoint_q_.empty(), topic::kTaskSetpoint);
  add_if(own && torque_q_.empty(), topic::kJointTorque);
  add_if((own || first) && cstatus_q_.empty(), topic::kControllerStatus);
  add_if(pstatus_q_.empty(), topic::kPlantStatus);
  return topics;
}

template <typename Msg>
bool StepCollector::take(std::deque<Msg>& queue, std::optional<Msg>& last, long k, bool newest, bool wait_first,
                         Msg& out) {
  if (!newest) {  // at the front (record_ready() checked)
    last = std::move(queue.front());
    queue.pop_front();
  } else {
    while (!queue.empty() && queue.front().k() <= k) {
      last = std::move(queue.front());
      queue.pop_front();
    }
    if (!last) {  // nothing at or before step k: zeros (the plant held zero torque)
      if (wait_first && queue.empty()) return false;
      out = placeholder<Msg>(config_.model.dof, task_rows(config_.controller.params.task).count);
      return true;
    }
  }
  out = *last;
  return true;
}

void StepCollector::note_safety(const msg::PlantStatus& ps, const msg::ControllerStatus& cs) {
  if (cs.setpoint_held() && safety_.setpoint_held_from < 0) safety_.setpoint_held_from = static_cast<long>(cs.k());
  // Only the first safe state and the first limit left are kept: nothing to read after them.
  if (!safety_.safe_state.empty() || ps.message().size() == 0) return;
  const std::string message = ps.message().to_string();
  if (ps.safe_state().size() != 0) {
    safety_.safe_state = ps.safe_state().to_string();
    safety_.reason = message;
    safety_.tripped_at = static_cast<long>(ps.k());
    if (safety_.first_violation.empty() && (ps.clamped() || ps.outside_limits() || ps.over_speed())) {
      safety_.first_violation = message;
    }
  } else if (safety_.first_violation.empty()) {
    safety_.first_violation = message;
  }
}

void StepCollector::note_gap(long first, long last) {
  constexpr std::size_t kMaxGapRanges = 1000;  // a summary stays small whatever was lost
  gaps_ += last - first + 1;
  if (!gap_ranges_.empty() && gap_ranges_.back().second + 1 == first) {
    gap_ranges_.back().second = last;
  } else if (gap_ranges_.size() < kMaxGapRanges) {
    gap_ranges_.emplace_back(first, last);
  }
}

nlohmann::json StepCollector::realtime_summary() const {
  if (periods_us_.empty()) return nullptr;
  std::vector<double> sorted = periods_us_;
  std::sort(sorted.begin(), sorted.end());
  const auto pct = [&](double p) { return sorted[static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1))]; };
  return {{"period_p50_us", pct(0.5)}, {"period_p99_us", pct(0.99)}, {"period_max_us", sorted.back()},
          {"stale_commands", stale_}, {"ticks", sorted.size()}, {"gaps", gaps_}, {"gap_steps", gap_ranges_}};
}

}  // namespace subtask::dds
