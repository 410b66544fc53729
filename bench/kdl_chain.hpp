// The same chain as an Orocos KDL chain, built the way kdl_parser builds one from URDF, so KDL's
// solvers can be timed (and checked) against the core on identical input.
#pragma once

#include <kdl/chain.hpp>

#include "subtask/robot_model.hpp"

namespace subtask::bench {

inline KDL::Frame to_kdl(const Matrix3& R, const Vector3& p) {
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

inline KDL::Chain to_kdl_chain(const RobotModel& model) {
  KDL::Chain chain;
  for (int i = 0; i < model.dof; ++i) {
    const JointModel& j = model.joint(i);
    const KDL::Frame origin = to_kdl(j.R_PJ, j.p_PJ);
    const Vector3 axis = j.R_PJ * j.axis;  // KDL wants the axis in the parent frame
    const BodyInertia& b = j.body;
    const KDL::RotationalInertia I_C(b.I_C(0, 0), b.I_C(1, 1), b.I_C(2, 2), b.I_C(0, 1),
                                     b.I_C(0, 2), b.I_C(1, 2));
    chain.addSegment(KDL::Segment(
        j.name,
        KDL::Joint(j.name, origin.p, KDL::Vector(axis.x(), axis.y(), axis.z()), KDL::Joint::RotAxis),
        origin, KDL::RigidBodyInertia(b.mass, KDL::Vector(b.p_JC.x(), b.p_JC.y(), b.p_JC.z()), I_C)));
  }
  chain.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::None), to_kdl(model.R_JE, model.p_JE)));
  return chain;
}

}  // namespace subtask::bench
