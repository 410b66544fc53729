#include "subtask/controller_node/controller_loop.hpp"

#include <chrono>
#include <cstdio>

#include "subtask/runtime/exit_codes.hpp"

namespace subtask::controller_node {

using runtime::NodeError;

ControllerLoop::ControllerLoop(const runtime::RunConfig& config, ControlLaw& law, Inputs& in, Outputs& out)
    : config_(config),
      lockstep_(config.mode == dds::Mode::lockstep),
      in_(in),
      out_(out),
      law_(law),
      kp_key_(runtime::config_key("controller.kp")),
      kv_key_(runtime::config_key("controller.kv")) {}

void ControllerLoop::advance() {
  while (!outcome_ && !out_.blocked() && advance_one()) {
  }
}

bool ControllerLoop::advance_one() {
  if (!waiting_) {
    StateSample sample;
    // Realtime answers the newest state only; lockstep answers every one in order.
    if (!(lockstep_ ? in_.take_state(sample) : in_.take_newest_state(sample))) return false;
    const runtime::JointState& state = sample.state;
    if (next_state_ > 0 && state.k == next_state_ - 1) {  // answered already: the same torque
      ++repeats_;
      out_.torque(last_torque_);
      return true;
    }
    check_order(state);
    if (sample.last) {
      outcome_ = runtime::kExitOk;
      return false;
    }
    waiting_ = state;
  }
  runtime::Setpoint sp;
  if (!setpoint_for(waiting_->k, sp)) return false;
  const runtime::JointState state = *waiting_;
  waiting_.reset();
  step(state, sp);
  ++answered_;
  repeats_ = 0;
  return true;
}

void ControllerLoop::check_peers(bool silent, bool plant_present, bool trajectory_present) {
  const std::string within = " within " + std::to_string(config_.dds.peer_timeout) + " s";
  if (waiting_) {
    const std::string k = std::to_string(waiting_->k);
    if (!trajectory_present) throw NodeError("trajectory_node left before it sent task_setpoint for step " + k);
    if (silent) throw NodeError("trajectory_node sent no task_setpoint for step " + k + within);
    return;
  }
  if (!plant_present) {
    if (next_state_ != config_.steps()) throw NodeError("plant_node left before the run's final state");
    outcome_ = runtime::kExitOk;
    return;
  }
  if (!silent) return;
  if (next_state_ == 0) throw runtime::PeersNotFound("plant_node sent no joint_state" + within);  // nothing moved
  if (repeats_ == 0) throw NodeError("plant_node sent no joint_state" + within);
  // The plant's repair: it resends a state while the torque it waits for does not come.
  throw NodeError("plant_node sent joint_state " + std::to_string(next_state_ - 1) + " " + std::to_string(repeats_) +
                  " times more and no newer one" + within + ": joint_torque " + std::to_string(next_state_ - 1) +
                  " does not reach it");
}

void ControllerLoop::check_order(const runtime::JointState& s) {
  // One plant, in order (with gaps in realtime): anything else, such as a second plant
  // publishing in this session, ends the run instead of being answered.
  if (lockstep_ ? s.k != next_state_ : s.k < next_state_) {
    throw NodeError("joint_state " + std::to_string(s.k) + " arrived while step " + std::to_string(next_state_) +
                    " was expected: " +
                    (s.k < next_state_ ? "is a second plant_node publishing in this session?" : "samples were lost"));
  }
  next_state_ = s.k + 1;
}

bool ControllerLoop::setpoint_for(std::int64_t k, runtime::Setpoint& sp) {
  runtime::Setpoint m;
  if (lockstep_ || k == 0) {  // set point k, waited for; an older one is passed over
    while (in_.take_setpoint(m)) {
      if (m.k > k) {
        throw NodeError("task_setpoint " + std::to_string(m.k) + " arrived while step " + std::to_string(k) +
                        " was expected: samples were lost");
      }
      if (m.k == k) {
        sp = last_setpoint_ = m;
        return true;
      }
    }
    return false;
  }
  if (setpoint_held_) {
    while (in_.take_setpoint(m)) {  // late set points are not used: the input is kept empty
    }
  } else {
    while ((ahead_.empty() || ahead_.back().k < k) && in_.take_setpoint(m)) ahead_.push_back(m);
    while (!ahead_.empty() && ahead_.front().k < k) ahead_.pop_front();
    if (!ahead_.empty() && ahead_.front().k == k) {
      sp = last_setpoint_ = ahead_.front();
      return true;
    }
    setpoint_held_ = true;
    held_from_ = k;
    last_setpoint_.value.xd.setZero();
    last_setpoint_.value.xdd.setZero();
    out_.note("step " + std::to_string(k) + ": no task_setpoint in time: holding the last desired pose");
  }
  sp = last_setpoint_;
  sp.k = k;
  return true;
}

void ControllerLoop::apply_commands(std::int64_t k) {
  Command c;
  while (in_.take_command(c)) {
    if (c.id <= 0 || !seen_.insert(c.id).second) continue;  // no id, or had it already
    pending_.push_back(c);
  }
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->apply_at_k > k) {
      ++it;
      continue;
    }
    apply(*it, k);
    it = pending_.erase(it);
  }
}

void ControllerLoop::apply(const Command& c, std::int64_t k) {
  try {  // the gains' ranges are the config's, whatever the law; the law checks the rest first
    if (c.kp >= 0) kp_key_.check(c.kp);
    if (c.kv >= 0) kv_key_.check(c.kv);
    law_.command(c.subtask, c.kp, c.kv);
  } catch (const std::exception& e) {
    out_.note("step " + std::to_string(k) + ": refused command " + std::to_string(c.id) + ": " + e.what());
    return;
  }
  command_id_ = c.id;
  Command applied = c;
  applied.apply_at_k = k;
  out_.applied(applied);
  char line[160];
  std::snprintf(line, sizeof line, "step %lld: command %lld: subtask %s, kp %g, kv %g", static_cast<long long>(k), c.id,
                law_.subtask().c_str(), law_.kp(), law_.kv());
  out_.note(line);
}

void ControllerLoop::step(const runtime::JointState& state, const runtime::Setpoint& sp) {
  apply_commands(state.k);
  const auto start = std::chrono::steady_clock::now();
  const bool ok = law_.compute(state, sp, last_torque_, status_value_);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  last_torque_.k = state.k;
  last_torque_.t = state.t;
  out_.torque(last_torque_);
  out_.status(StatusSample{state.k, state.t, law_.subtask(), command_id_, status_value_, !ok, us, setpoint_held_});
  if (!ok) throw NodeError("step " + std::to_string(state.k) + ": the joint_state was not finite");
}

}  // namespace subtask::controller_node
