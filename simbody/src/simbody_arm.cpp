#include "subtask/simbody/simbody_arm.hpp"

#include "simbody_system.hpp"

namespace subtask::simbody {

struct SimbodyArm::Impl {
  explicit Impl(const RobotModel& model) : sys(model), state(sys.system.realizeTopology()) {}

  void set(const VectorN& q, const VectorN& qd, SimTK::Stage stage) {
    for (int i = 0; i < sys.dof; ++i) {
      state.updQ()[i] = q[i];
      state.updU()[i] = qd.size() == 0 ? 0.0 : qd[i];
    }
    sys.system.realize(state, stage);
  }

  VectorN residual(const SimTK::Vector_<SimTK::SpatialVec>& body_forces) {
    SimTK::Vector out;
    sys.matter.calcResidualForceIgnoringConstraints(state, SimTK::Vector(), body_forces,
                                                    SimTK::Vector(), out);
    VectorN tau(sys.dof);
    for (int i = 0; i < sys.dof; ++i) tau[i] = out[i];
    return tau;
  }

  SimbodySystem sys;
  SimTK::State state;
};

SimbodyArm::SimbodyArm(const RobotModel& model) : impl_(std::make_unique<Impl>(model)) {}
SimbodyArm::~SimbodyArm() = default;

int SimbodyArm::dof() const { return impl_->sys.dof; }

MatrixN SimbodyArm::mass_matrix(const VectorN& q) {
  impl_->set(q, VectorN(), SimTK::Stage::Position);
  SimTK::Matrix M;
  impl_->sys.matter.calcM(impl_->state, M);
  MatrixN out(dof(), dof());
  for (int r = 0; r < dof(); ++r)
    for (int c = 0; c < dof(); ++c) out(r, c) = M(r, c);
  return out;
}

VectorN SimbodyArm::gravity_torques(const VectorN& q) {
  // With qd = 0 and qdd = 0 the residual M qdd + C qd - f_gravity is G.
  impl_->set(q, VectorN(), SimTK::Stage::Dynamics);
  return impl_->residual(impl_->sys.gravity.getBodyForces(impl_->state));
}

VectorN SimbodyArm::coriolis_torques(const VectorN& q, const VectorN& qd) {
  impl_->set(q, qd, SimTK::Stage::Velocity);
  return impl_->residual(SimTK::Vector_<SimTK::SpatialVec>());
}

Vector3 SimbodyArm::end_effector_position(const VectorN& q) {
  impl_->set(q, VectorN(), SimTK::Stage::Position);
  const SimTK::Vec3 p = impl_->sys.last_body().findStationLocationInGround(impl_->state, impl_->sys.p_JE);
  return {p[0], p[1], p[2]};
}

Matrix3N SimbodyArm::end_effector_jacobian(const VectorN& q) {
  impl_->set(q, VectorN(), SimTK::Stage::Position);
  SimTK::Matrix JS;
  impl_->sys.matter.calcStationJacobian(impl_->state, impl_->sys.mobods.back(), impl_->sys.p_JE, JS);
  Matrix3N out(3, dof());
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < dof(); ++c) out(r, c) = JS(r, c);
  return out;
}

Vector3 SimbodyArm::end_effector_bias(const VectorN& q, const VectorN& qd) {
  impl_->set(q, qd, SimTK::Stage::Velocity);
  const SimTK::Vec3 b =
      impl_->sys.matter.calcBiasForStationJacobian(impl_->state, impl_->sys.mobods.back(), impl_->sys.p_JE);
  return {b[0], b[1], b[2]};
}

}  // namespace subtask::simbody
