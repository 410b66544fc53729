#include "subtask/dds/step_collector.hpp"

#include <algorithm>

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

}  // namespace

StepCollector::StepCollector(Participant& p, const runtime::RunConfig& config,
                             runtime::RunRecorder& recorder)
    : config_(config), recorder_(recorder),
      states_(p, topic::kJointState, step_reader_qos(config.dds)),
      setpoints_(p, topic::kTaskSetpoint, step_reader_qos(config.dds)),
      torques_(p, topic::kJointTorque, step_reader_qos(config.dds)),
      controller_status_(p, topic::kControllerStatus, step_reader_qos(config.dds)),
      plant_status_(p, topic::kPlantStatus, step_reader_qos(config.dds)) {}

bool StepCollector::writers_matched() {
  return states_.matched() > 0 && setpoints_.matched() > 0 && torques_.matched() > 0 &&
         controller_status_.matched() > 0 && plant_status_.matched() > 0;
}

template <typename R, typename Q>
void StepCollector::drain(R& reader, Q& queue) {
  typename Q::value_type sample;
  while (reader.take(sample, Clock::time_point::min()) == Wait::ok) queue.push_back(std::move(sample));
}

bool StepCollector::collect(Clock::time_point until) {
  msg::JointState state;
  if (states_.take(state, until) == Wait::ok) state_q_.push_back(std::move(state));
  drain(states_, state_q_);
  drain(setpoints_, setpoint_q_);
  drain(torques_, torque_q_);
  drain(controller_status_, cstatus_q_);
  drain(plant_status_, pstatus_q_);
  record_ready();
  return done_;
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
