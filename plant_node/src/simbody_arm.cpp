#include "subtask/plant/simbody_arm.hpp"

#include <Eigen/Geometry>
#include <Simbody.h>
#include <vector>

namespace subtask::plant {
namespace {

SimTK::Vec3 to_simtk(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

SimTK::Rotation to_rotation(const Matrix3& R) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
  return SimTK::Rotation(m, true);
}

}  // namespace

struct SimbodyArm::Impl {
  explicit Impl(const RobotModel& model)
      : matter(system), forces(system), gravity(forces, matter, to_simtk(model.gravity_B)),
        dof(model.dof), p_JE(to_simtk(model.p_JE)) {
    SimTK::MobilizedBody parent = matter.Ground();
    for (int i = 0; i < model.dof; ++i) {
      const JointModel& joint = model.joint(i);
      const BodyInertia& b = joint.body;
      SimTK::Mat33 I_C;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) I_C(r, c) = b.I_C(r, c);
      const SimTK::Vec3 com = to_simtk(b.p_JC);
      const SimTK::Body::Rigid body(SimTK::MassProperties(
          b.mass, com, SimTK::Inertia(I_C).shiftFromMassCenter(com, b.mass)));
      // A pin turns about the common z axis of F (on the parent) and M (on the body); rotate
      // both so that z is the joint axis, which keeps the body frame equal to Ji.
      const Matrix3 R_align =
          Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), joint.axis).toRotationMatrix();
      const SimTK::Transform X_PF(to_rotation(joint.R_PJ * R_align), to_simtk(joint.p_PJ));
      const SimTK::Transform X_BM(to_rotation(R_align), SimTK::Vec3(0));
      parent = SimTK::MobilizedBody::Pin(parent, X_PF, body, X_BM);
      mobods.push_back(parent.getMobilizedBodyIndex());
    }
    state = system.realizeTopology();
  }

  void set(const VectorN& q, const VectorN& qd, SimTK::Stage stage) {
    for (int i = 0; i < dof; ++i) {
      state.updQ()[i] = q[i];
      state.updU()[i] = qd.size() == 0 ? 0.0 : qd[i];
    }
    system.realize(state, stage);
  }

  VectorN residual(const SimTK::Vector_<SimTK::SpatialVec>& body_forces) {
    SimTK::Vector out;
    matter.calcResidualForceIgnoringConstraints(state, SimTK::Vector(), body_forces,
                                                SimTK::Vector(), out);
    VectorN tau(dof);
    for (int i = 0; i < dof; ++i) tau[i] = out[i];
    return tau;
  }

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::Gravity gravity;
  int dof;
  SimTK::Vec3 p_JE;  // E on the last body
  std::vector<SimTK::MobilizedBodyIndex> mobods;
  SimTK::State state;
};

SimbodyArm::SimbodyArm(const RobotModel& model) : impl_(std::make_unique<Impl>(model)) {}
SimbodyArm::~SimbodyArm() = default;

int SimbodyArm::dof() const { return impl_->dof; }

MatrixN SimbodyArm::mass_matrix(const VectorN& q) {
  impl_->set(q, VectorN(), SimTK::Stage::Position);
  SimTK::Matrix M;
  impl_->matter.calcM(impl_->state, M);
  MatrixN out(dof(), dof());
  for (int r = 0; r < dof(); ++r)
    for (int c = 0; c < dof(); ++c) out(r, c) = M(r, c);
  return out;
}

VectorN SimbodyArm::gravity_torques(const VectorN& q) {
  // With qd = 0 and qdd = 0 the residual M qdd + C qd - f_gravity is G.
  impl_->set(q, VectorN(), SimTK::Stage::Dynamics);
  return impl_->residual(impl_->gravity.getBodyForces(impl_->state));
}

VectorN SimbodyArm::coriolis_torques(const VectorN& q, const VectorN& qd) {
  impl_->set(q, qd, SimTK::Stage::Velocity);
  return impl_->residual(SimTK::Vector_<SimTK::SpatialVec>());
}

Vector3 SimbodyArm::end_effector_position(const VectorN& q) {
  impl_->set(q, VectorN(), SimTK::Stage::Position);
  const SimTK::Vec3 p = impl_->matter.getMobilizedBody(impl_->mobods.back())
                            .findStationLocationInGround(impl_->state, impl_->p_JE);
  return {p[0], p[1], p[2]};
}

Matrix3N SimbodyArm::end_effector_jacobian(const VectorN& q) {
  impl_->set(q, VectorN(), SimTK::Stage::Position);
  SimTK::Matrix JS;
  impl_->matter.calcStationJacobian(impl_->state, impl_->mobods.back(), impl_->p_JE, JS);
  Matrix3N out(3, dof());
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < dof(); ++c) out(r, c) = JS(r, c);
  return out;
}

Vector3 SimbodyArm::end_effector_bias(const VectorN& q, const VectorN& qd) {
  impl_->set(q, qd, SimTK::Stage::Velocity);
  const SimTK::Vec3 b =
      impl_->matter.calcBiasForStationJacobian(impl_->state, impl_->mobods.back(), impl_->p_JE);
  return {b[0], b[1], b[2]};
}

}  // namespace subtask::plant
