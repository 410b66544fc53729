#include "subtask/safety.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace subtask {

const char* safe_state_name(SafeState s) {
  switch (s) {
    case SafeState::hold: return "hold";
    case SafeState::brake: return "brake";
    default: return "";
  }
}

std::string limit_report(const RobotModel& model, const VectorN& q, const VectorN& qd, const VectorN& tau_commanded) {
  std::ostringstream out;
  for (int i = 0; i < model.dof; ++i) {
    const JointLimits& l = model.joint(i).limits;
    out << "joint " << i + 1 << " '" << model.joint(i).name << "': ";
    if (tau_commanded.size() == model.dof && !(std::abs(tau_commanded[i]) <= l.effort)) {  // the cause first
      out << "commanded torque " << tau_commanded[i] << " N m beyond its limit " << l.effort << " N m";
    } else if (q[i] < l.lower || q[i] > l.upper) {
      out << "position " << q[i] << " rad outside its range [" << l.lower << ", " << l.upper << "] rad";
    } else if (std::abs(qd[i]) > l.velocity) {
      out << "speed " << std::abs(qd[i]) << " rad/s beyond its limit " << l.velocity << " rad/s";
    } else {
      out.str("");
      continue;
    }
    return out.str();
  }
  return "";
}

HoldTorque::HoldTorque(const RobotModel& model, double dt)
    : model_(model), T_(std::max(kHoldTimeConstant, 5.0 * dt)) {}

const VectorN& HoldTorque::operator()(const VectorN& q, const VectorN& qd) {
  update_kinematics(model_, q, kin_);
  dyn_.update(model_, kin_);
  dyn_.mass_matrix(kin_, M_);
  dyn_.gravity_torques(kin_, model_.gravity_B, tau_);
  tau_.noalias() -= M_ * qd / T_;
  return tau_;
}

SafetySupervisor::SafetySupervisor(const RobotModel& model, const SafetyParams& params, double dt)
    : model_(model), params_(params), dt_(dt), hold_(model, dt) {}

void SafetySupervisor::trip(long k, const std::string& reason) {
  if (tripped()) return;
  state_ = params_.on_command_loss;
  reason_ = reason;
  tripped_at_ = k;
}

bool SafetySupervisor::leaves_limits(const VectorN& q, const VectorN& qd, const VectorN& tau) const {
  for (int i = 0; i < model_.dof; ++i) {
    const JointLimits& l = model_.joint(i).limits;
    if (!(std::abs(tau[i]) <= l.effort) || q[i] < l.lower || q[i] > l.upper || std::abs(qd[i]) > l.velocity) return true;
  }
  return false;
}

const SafeCommand& SafetySupervisor::command(long k, const Arm& arm, const VectorN& tau) {
  if (!tripped()) {
    if (tau.size() == model_.dof && tau.allFinite()) {
      command_.brake = false;
      command_.tau = tau;
      return command_;
    }
    trip(k, "step " + std::to_string(k) + ": refused a torque that was not finite" +
                (tau.size() == model_.dof ? "" : " (" + std::to_string(tau.size()) + " values for " +
                                                     std::to_string(model_.dof) + " joints)"));
  }
  command_.brake = state_ == SafeState::brake;
  if (!command_.brake) command_.tau = hold_(arm.q(), arm.qd());
  return command_;
}

PlantStepStatus SafetySupervisor::apply(Arm& arm, long k, const SafeCommand& c) {
  const bool safe = tripped();
  const PlantStepStatus s = c.brake ? arm.step_braked() : arm.step(c.tau);
  if (s.diverged && safe) {
    throw std::runtime_error("step " + std::to_string(k) + ": the plant diverged holding the arm");
  }
  return s;
}

PlantStepStatus SafetySupervisor::step(Arm& arm, long k, const VectorN& tau) {
  const bool commanded = !tripped();
  PlantStepStatus s = apply(arm, k, command(k, arm, tau));
  if (commanded && tripped()) {  // refused: the safe state took this step
    s.fault = true;
    return s;
  }
  if (!commanded) return s;
  if (s.diverged) {  // undone: the safe state takes this step
    trip(k, "step " + std::to_string(k) + ": the integration diverged (the step was undone)");
    PlantStepStatus safe = apply(arm, k, command(k, arm, tau));
    safe.diverged = true;
    return safe;
  }
  if (leaves_limits(arm.q(), arm.qd(), tau)) {
    if (first_violation_.empty()) {
      first_violation_ = "step " + std::to_string(k) + ": " + limit_report(model_, arm.q(), arm.qd(), tau);
    }
    if (params_.enforce_limits) trip(k, first_violation_);
  }
  return s;
}

bool SafetySupervisor::safe_phase_over(long k, const VectorN& qd) const {
  if (!tripped()) return false;
  const bool at_rest = (qd.array().abs() <= kRestSpeed).all();
  return at_rest || static_cast<double>(k - tripped_at_) * dt_ >= kSafeStopTime;
}

}  // namespace subtask
