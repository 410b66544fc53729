#include "subtask/dds/step_collector.hpp"

#include <algorithm>
#include <thread>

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

}  // namespace

StepCollector::StepCollector(const runtime::RunConfig& config, runtime::RunRecorder& recorder)
    : config_(config), recorder_(recorder) {}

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
      case kState: state_q_.push_back(decode_as<msg::JointStatePubSubType, msg::JointState>(cdr, topic::kJointState)); break;
      case kSetpoint: setpoint_q_.push_back(decode_as<msg::TaskSetpointPubSubType, msg::TaskSetpoint>(cdr, topic::kTaskSetpoint)); break;
      case kTorque: torque_q_.push_back(decode_as<msg::JointTorquePubSubType, msg::JointTorque>(cdr, topic::kJointTorque)); break;
      case kControllerStatus: cstatus_q_.push_back(decode_as<msg::ControllerStatusPubSubType, msg::ControllerStatus>(cdr, topic::kControllerStatus)); break;
      default: pstatus_q_.push_back(decode_as<msg::PlantStatusPubSubType, msg::PlantStatus>(cdr, topic::kPlantStatus)); break;
    }
  }
}

void StepCollector::record_ready() {
  while (!done_ && front_is(state_q_, next_k_, "joint_state")) {
    const msg::JointState& s = state_q_.front();
    if (s.last()) {
      recorder_.add_state(from_msg(s));
      state_q_.pop_front();
      done_ = true;
      return;
    }
    msg::JointTorque torque;
    msg::ControllerStatus cstatus;
    if (!front_is(setpoint_q_, next_k_, "task_setpoint") || !front_is(pstatus_q_, next_k_, "plant_status") ||
        !take_step_data(next_k_, torque, cstatus)) {
      return;  // the rest of step k is on its way
    }
    const runtime::JointState state = from_msg(s);
    const msg::PlantStatus& ps = pstatus_q_.front();
    PlantStepStatus plant_status;
    plant_status.clamped = ps.clamped();
    plant_status.outside_limits = ps.outside_limits();
    plant_status.fault = ps.fault();
    if (config_.mode == "realtime") {
      periods_us_.push_back(ps.period_us());
      stale_ = ps.stale_commands();
    }
    recorder_.add_state(state);
    recorder_.add_step(state, from_msg(setpoint_q_.front()), from_msg(torque), from_msg(cstatus),
                       plant_status);
    state_q_.pop_front();
    setpoint_q_.pop_front();
    pstatus_q_.pop_front();
    ++next_k_;
  }
}

bool StepCollector::take_step_data(long k, msg::JointTorque& torque, msg::ControllerStatus& status) {
  if (config_.mode == "lockstep") {
    if (!front_is(torque_q_, k, "joint_torque") || !front_is(cstatus_q_, k, "controller_status")) return false;
    torque = std::move(torque_q_.front());
    status = std::move(cstatus_q_.front());
    torque_q_.pop_front();
    cstatus_q_.pop_front();
    return true;
  }
  while (!torque_q_.empty() && torque_q_.front().k() <= k) {
    last_torque_ = std::move(torque_q_.front());
    torque_q_.pop_front();
  }
  while (!cstatus_q_.empty() && cstatus_q_.front().k() <= k) {
    last_status_ = std::move(cstatus_q_.front());
    cstatus_q_.pop_front();
  }
  if (!last_status_ && cstatus_q_.empty()) return false;  // the controller has not answered yet
  // Before the controller's first answer the plant holds zero torque and nothing is measured.
  const auto n = static_cast<std::size_t>(config_.model.dof);
  if (last_torque_) {
    torque = *last_torque_;
  } else {
    torque.tau(std::vector<double>(n, 0.0));
  }
  if (last_status_) {
    status = *last_status_;
  } else {
    status.e(std::vector<double>(3, 0.0));
    status.ed(std::vector<double>(3, 0.0));
    status.eN_dot(std::vector<double>(n, 0.0));
  }
  return true;
}

nlohmann::json StepCollector::realtime_summary() const {
  if (periods_us_.empty()) return nullptr;
  std::vector<double> sorted = periods_us_;
  std::sort(sorted.begin(), sorted.end());
  const auto pct = [&](double p) { return sorted[static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1))]; };
  return {{"period_p50_us", pct(0.5)}, {"period_p99_us", pct(0.99)}, {"period_max_us", sorted.back()},
          {"stale_commands", stale_}, {"ticks", sorted.size()}};
}

}  // namespace subtask::dds
