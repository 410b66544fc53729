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

PlantStepStatus SafetySupervisor::step(Plant& plant, const VectorN& tau) {
  if (tripped()) return safe_step(plant);
  const long k = plant.step_index();
  const PlantStepStatus s = plant.step(tau);
  if (s.fault || s.diverged) {  // nothing was integrated: the safe state takes this step
    trip(k, "step " + std::to_string(k) + ": " +
                (s.fault ? "refused a torque that was not finite" : "the integration diverged (the step was undone)"));
    PlantStepStatus safe = safe_step(plant);
    safe.fault = s.fault;
    safe.diverged = s.diverged;
    return safe;
  }
  if (s.clamped || s.outside_limits || s.over_speed) {
    if (first_violation_.empty()) {
      first_violation_ = "step " + std::to_string(k) + ": " + limit_report(model_, plant.q(), plant.qd(), tau);
    }
    if (params_.enforce_limits) trip(k, first_violation_);
  }
  return s;
}

PlantStepStatus SafetySupervisor::safe_step(Plant& plant) {
  if (state_ == SafeState::brake) return plant.step_braked();
  const PlantStepStatus s = plant.step(hold_(plant.q(), plant.qd()));
  if (s.diverged) {
    throw std::runtime_error("step " + std::to_string(plant.step_index()) + ": the plant diverged holding the arm");
  }
  return s;
}

bool SafetySupervisor::safe_phase_over(const Plant& plant) const {
  if (!tripped()) return false;
  const bool at_rest = (plant.qd().array().abs() <= kRestSpeed).all();
  return at_rest || static_cast<double>(plant.step_index() - tripped_at_) * dt_ >= kSafeStopTime;
}

}  // namespace subtask
