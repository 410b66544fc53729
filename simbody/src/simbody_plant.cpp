#include "subtask/simbody/simbody_plant.hpp"

#include "simbody_system.hpp"
#include "subtask/plant_engine.hpp"

namespace subtask::simbody {

struct SimbodyPlant::Impl {
  explicit Impl(const RobotModel& m) : sys(m), state(sys.system.realizeTopology()) {
    sys.system.realizeModel(state);
    for (SimTK::Vector* v : {&q, &u, &mobility, &udot}) v->resize(m.dof);
  }
  SimbodySystem sys;
  SimTK::State state;
  SimTK::Vector q, u, mobility, udot;
  SimTK::Vector_<SimTK::SpatialVec> body_accelerations;
};

SimbodyPlant::SimbodyPlant(const RobotModel& model, PlantParams params)
    : FixedStepPlant(model, std::move(params)), impl_(std::make_unique<Impl>(model)) {}

SimbodyPlant::~SimbodyPlant() = default;

void SimbodyPlant::forward_dynamics(const VectorN& q, const VectorN& qd, const VectorN& tau, VectorN& qdd) {
  Impl& p = *impl_;
  const int n = model_.dof;
  for (int i = 0; i < n; ++i) {
    p.q[i] = q[i];
    p.u[i] = qd[i];
    p.mobility[i] = tau[i];
  }
  p.state.updQ() = p.q;  // Simbody throws for a non-finite state
  p.state.updU() = p.u;
  p.sys.system.realize(p.state, SimTK::Stage::Dynamics);  // gravity body forces are computed here
  p.sys.matter.calcAccelerationIgnoringConstraints(p.state, p.mobility, p.sys.gravity.getBodyForces(p.state),
                                                   p.udot, p.body_accelerations);
  qdd.resize(n);
  for (int i = 0; i < n; ++i) qdd[i] = p.udot[i];
}

namespace {
const PlantEngineRegistration simbody_engine{
    "simbody", [](const RobotModel& m, const PlantParams& p) { return std::make_unique<SimbodyPlant>(m, p); }};
}  // namespace

}  // namespace subtask::simbody
