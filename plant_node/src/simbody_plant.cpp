#include "subtask/plant/simbody_plant.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "simbody_system.hpp"

namespace subtask::plant {
namespace {

void check_size(const VectorN& v, int dof, const char* what) {
  if (v.size() != 0 && v.size() != dof) {
    throw std::invalid_argument(std::string("plant ") + what + " has " + std::to_string(v.size()) +
                                " values for " + std::to_string(dof) + " joints");
  }
}

}  // namespace

struct SimbodyPlant::Impl {
  Impl(const RobotModel& m, PlantParams p)
      : model(m), params(std::move(p)), sys(m), state(sys.system.realizeTopology()) {
    if (!(params.dt > 0.0 && std::isfinite(params.dt))) {
      throw std::invalid_argument("plant dt must be a positive number of seconds");
    }
    if (params.integrator != "rk4" && params.integrator != "euler") {
      throw std::invalid_argument("plant integrator '" + params.integrator +
                                  "' is not one of rk4, euler");
    }
    check_size(params.viscous, m.dof, "viscous friction");
    check_size(params.coulomb, m.dof, "Coulomb friction");
    check_size(params.disturbance, m.dof, "disturbance bound");
    sys.system.realizeModel(state);
    const int n = m.dof;
    for (SimTK::Vector* v : {&q, &u, &held, &mobility, &qs, &us}) v->resize(n);
    for (SimTK::Vector* v : {&k1, &k2, &k3, &k4}) v->resize(n);
    held = 0.0;
  }

  // udot at (q, u) under the held torque plus friction: Simbody's forward dynamics.
  void acceleration(const SimTK::Vector& q_at, const SimTK::Vector& u_at, SimTK::Vector& udot) {
    state.updQ() = q_at;
    state.updU() = u_at;
    sys.system.realize(state, SimTK::Stage::Dynamics);  // gravity body forces are computed here
    mobility = held;
    for (int i = 0; i < model.dof; ++i) {
      if (params.viscous.size()) mobility[i] -= params.viscous[i] * u_at[i];
      if (params.coulomb.size()) {
        mobility[i] -= params.coulomb[i] * std::tanh(u_at[i] / params.coulomb_velocity);
      }
    }
    sys.matter.calcAccelerationIgnoringConstraints(state, mobility, sys.gravity.getBodyForces(state),
                                                   udot, body_accelerations);
  }

  // One step of dt; for pin joints qdot = u.
  void integrate() {
    const double h = params.dt;
    if (params.integrator == "euler") {
      acceleration(q, u, k1);
      u += h * k1;
      q += h * u;
      return;
    }
    acceleration(q, u, k1);
    us = u + 0.5 * h * k1;
    qs = q + 0.5 * h * u;
    const SimTK::Vector u2 = us;
    acceleration(qs, u2, k2);
    us = u + 0.5 * h * k2;
    qs = q + 0.5 * h * u2;
    const SimTK::Vector u3 = us;
    acceleration(qs, u3, k3);
    us = u + h * k3;
    qs = q + h * u3;
    const SimTK::Vector u4 = us;
    acceleration(qs, u4, k4);
    q += (h / 6.0) * (u + 2.0 * u2 + 2.0 * u3 + u4);
    u += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  const RobotModel& model;
  PlantParams params;
  SimbodySystem sys;
  SimTK::State state;
  std::mt19937 rng;
  long k = 0;
  SimTK::Vector q, u, held, mobility, qs, us, k1, k2, k3, k4;
  SimTK::Vector_<SimTK::SpatialVec> body_accelerations;
  VectorN q_out, qd_out, tau_applied;
};

SimbodyPlant::SimbodyPlant(const RobotModel& model, PlantParams params)
    : impl_(std::make_unique<Impl>(model, std::move(params))) {
  reset(VectorN::Zero(model.dof), VectorN::Zero(model.dof));
}

SimbodyPlant::~SimbodyPlant() = default;

void SimbodyPlant::reset(const VectorN& q, const VectorN& qd) {
  Impl& p = *impl_;
  for (int i = 0; i < p.model.dof; ++i) {
    p.q[i] = q[i];
    p.u[i] = qd[i];
  }
  p.rng.seed(p.params.seed);
  p.k = 0;
  p.q_out = q;
  p.qd_out = qd;
  p.tau_applied.setZero(p.model.dof);
}

PlantStepStatus SimbodyPlant::step(const VectorN& tau) {
  Impl& p = *impl_;
  PlantStepStatus status;
  if (tau.size() != p.model.dof || !tau.allFinite()) {
    status.fault = true;
    return status;
  }
  for (int i = 0; i < p.model.dof; ++i) {
    const double limit = p.model.joint(i).limits.effort;
    const double clamped = std::clamp(tau[i], -limit, limit);
    status.clamped |= clamped != tau[i];
    p.tau_applied[i] = clamped;
    double disturbance = 0.0;
    if (p.params.disturbance.size()) {
      disturbance = std::uniform_real_distribution<double>(-1.0, 1.0)(p.rng) * p.params.disturbance[i];
    }
    p.held[i] = clamped + disturbance;
  }
  const SimTK::Vector q_before = p.q, u_before = p.u;
  bool finite = true;
  try {
    p.integrate();
  } catch (const std::exception&) {  // Simbody refuses non-finite states (e.g. a NaN inertia)
    finite = false;
  }
  for (int i = 0; i < p.model.dof; ++i) finite = finite && std::isfinite(p.q[i]) && std::isfinite(p.u[i]);
  if (!finite) {
    p.q = q_before;
    p.u = u_before;
    status.diverged = true;
    return status;
  }
  ++p.k;
  for (int i = 0; i < p.model.dof; ++i) {
    p.q_out[i] = p.q[i];
    p.qd_out[i] = p.u[i];
    const JointLimits& l = p.model.joint(i).limits;
    status.outside_limits |= p.q_out[i] < l.lower || p.q_out[i] > l.upper;
  }
  return status;
}

long SimbodyPlant::step_index() const { return impl_->k; }
double SimbodyPlant::time() const { return static_cast<double>(impl_->k) * impl_->params.dt; }
const VectorN& SimbodyPlant::q() const { return impl_->q_out; }
const VectorN& SimbodyPlant::qd() const { return impl_->qd_out; }
const VectorN& SimbodyPlant::applied_torque() const { return impl_->tau_applied; }

}  // namespace subtask::plant
