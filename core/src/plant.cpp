#include "subtask/plant.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "subtask/named.hpp"

namespace subtask {
namespace {

void check_size(const VectorN& v, int dof, const char* what) {
  if (v.size() != 0 && v.size() != dof) {
    throw std::invalid_argument(std::string("plant ") + what + " has " + std::to_string(v.size()) +
                                " values for " + std::to_string(dof) + " joints");
  }
}

}  // namespace

const char* integrator_name(Integrator integrator) { return integrator == Integrator::euler ? "euler" : "rk4"; }

bool integrator_named(const std::string& name, Integrator& integrator) {
  return value_named(name, {Integrator::rk4, Integrator::euler}, integrator_name, integrator);
}

FixedStepPlant::FixedStepPlant(const RobotModel& model, PlantParams params)
    : model_(model), params_(std::move(params)) {
  if (!(params_.dt > 0.0 && std::isfinite(params_.dt))) {
    throw std::invalid_argument("plant dt must be a positive number of seconds");
  }
  check_size(params_.viscous, model.dof, "viscous friction");
  check_size(params_.coulomb, model.dof, "Coulomb friction");
  check_size(params_.disturbance, model.dof, "disturbance bound");
  held_.setZero(model.dof);
  reset(VectorN::Zero(model.dof), VectorN::Zero(model.dof));
}

void FixedStepPlant::reset(const VectorN& q, const VectorN& qd) {
  q_ = q;
  qd_ = qd;
  rng_.seed(params_.seed);
  k_ = 0;
  tau_applied_.setZero(model_.dof);
}

void FixedStepPlant::acceleration(const VectorN& q, const VectorN& qd, VectorN& qdd) {
  tau_stage_ = held_;
  for (int i = 0; i < model_.dof; ++i) {
    if (params_.viscous.size()) tau_stage_[i] -= params_.viscous[i] * qd[i];
    if (params_.coulomb.size()) tau_stage_[i] -= params_.coulomb[i] * std::tanh(qd[i] / params_.coulomb_velocity);
  }
  forward_dynamics(q, qd, tau_stage_, qdd);
}

// One step of dt on (q_, qd_); for revolute joints qdot = qd.
void FixedStepPlant::integrate() {
  const double h = params_.dt;
  if (params_.integrator == Integrator::euler) {
    acceleration(q_, qd_, k1_);
    qd_ += h * k1_;
    q_ += h * qd_;
    return;
  }
  acceleration(q_, qd_, k1_);
  u2_ = qd_ + 0.5 * h * k1_;
  qs_ = q_ + 0.5 * h * qd_;
  acceleration(qs_, u2_, k2_);
  u3_ = qd_ + 0.5 * h * k2_;
  qs_ = q_ + 0.5 * h * u2_;
  acceleration(qs_, u3_, k3_);
  u4_ = qd_ + h * k3_;
  qs_ = q_ + h * u3_;
  acceleration(qs_, u4_, k4_);
  q_ += (h / 6.0) * (qd_ + 2.0 * u2_ + 2.0 * u3_ + u4_);
  qd_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
}

PlantStepStatus FixedStepPlant::step(const VectorN& tau) {
  PlantStepStatus status;
  if (tau.size() != model_.dof || !tau.allFinite()) {
    status.fault = true;
    return status;
  }
  for (int i = 0; i < model_.dof; ++i) {
    const double limit = model_.joint(i).limits.effort;
    const double clamped = std::clamp(tau[i], -limit, limit);
    status.clamped |= clamped != tau[i];
    tau_applied_[i] = clamped;
    double disturbance = 0.0;
    if (params_.disturbance.size()) {
      disturbance = std::uniform_real_distribution<double>(-1.0, 1.0)(rng_) * params_.disturbance[i];
    }
    held_[i] = clamped + disturbance;
  }
  const VectorN q_before = q_, qd_before = qd_;
  bool finite = true;
  try {
    integrate();
  } catch (const std::exception&) {  // an engine that refuses a non-finite state
    finite = false;
  }
  if (!finite || !q_.allFinite() || !qd_.allFinite()) {
    q_ = q_before;
    qd_ = qd_before;
    status.diverged = true;
    return status;
  }
  ++k_;
  check_state_limits(status);
  return status;
}

PlantStepStatus FixedStepPlant::step_braked() {
  qd_.setZero();
  tau_applied_.setZero();
  ++k_;
  PlantStepStatus status;
  check_state_limits(status);
  return status;
}

void FixedStepPlant::check_state_limits(PlantStepStatus& status) const {
  for (int i = 0; i < model_.dof; ++i) {
    const JointLimits& l = model_.joint(i).limits;
    status.outside_limits |= q_[i] < l.lower || q_[i] > l.upper;
    status.over_speed |= std::abs(qd_[i]) > l.velocity;
  }
}

CorePlant::CorePlant(const RobotModel& model, PlantParams params) : FixedStepPlant(model, std::move(params)) {}

void CorePlant::forward_dynamics(const VectorN& q, const VectorN& qd, const VectorN& tau, VectorN& qdd) {
  update_kinematics(model_, q, kin_);
  update_velocity_kinematics(qd, kin_);
  dyn_.update(model_, kin_);
  dyn_.mass_matrix(kin_, M_);
  dyn_.gravity_torques(kin_, model_.gravity_B, G_);
  dyn_.coriolis_torques(kin_, Cqd_);
  qdd = M_.llt().solve(tau - Cqd_ - G_);
}

}  // namespace subtask
