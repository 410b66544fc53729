#include "simbody_system.hpp"

#include <Eigen/Geometry>

namespace subtask::simbody {
namespace {

SimTK::Vec3 to_simtk(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

SimTK::Mat33 to_mat33(const Matrix3& R) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
  return m;
}

}  // namespace

SimbodySystem::SimbodySystem(const RobotModel& model)
    : matter(system), forces(system), gravity(forces, matter, to_simtk(model.gravity_B)),
      dof(model.dof), p_JE(to_simtk(model.p_JE)) {
  SimTK::MobilizedBody parent = matter.Ground();
  for (int i = 0; i < model.dof; ++i) {
    const JointModel& joint = model.joint(i);
    const BodyInertia& b = joint.body;
    const SimTK::Vec3 com = to_simtk(b.p_JC);
    const SimTK::Body::Rigid body(SimTK::MassProperties(
        b.mass, com, SimTK::Inertia(to_mat33(b.I_C)).shiftFromMassCenter(com, b.mass)));
    // A pin turns about the common z axis of F (on the parent) and M (on the body); rotate both
    // so that z is the joint axis, which keeps the body frame equal to Ji.
    const Matrix3 R_align =
        Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), joint.axis).toRotationMatrix();
    const SimTK::Transform X_PF(SimTK::Rotation(to_mat33(joint.R_PJ * R_align), true),
                                to_simtk(joint.p_PJ));
    const SimTK::Transform X_BM(SimTK::Rotation(to_mat33(R_align), true), SimTK::Vec3(0));
    parent = SimTK::MobilizedBody::Pin(parent, X_PF, body, X_BM);
    mobods.push_back(parent.getMobilizedBodyIndex());
  }
}

}  // namespace subtask::simbody
