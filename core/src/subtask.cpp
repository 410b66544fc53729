#include "subtask/subtask.hpp"

namespace subtask {

void NoSubtask::evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) {
  g.setZero(in.kin.dof);
  gdot.setZero(in.kin.dof);
}

void MinMotionSubtask::evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) {
  g.setZero(in.kin.dof);
  gdot.setZero(in.kin.dof);
}

void ManipulabilitySubtask::evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) {
  update_jacobian_hessian(in.kin, true, hessian_);
  compute_manipulability(in.kin, hessian_, in.rows, true, manipulability_);
  g = k_ * manipulability_.gradient;
  gdot = k_ * manipulability_.gradient_dot;
}

void JointLimitSubtask::evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) {
  const int n = in.kin.dof;
  g.resize(n);
  gdot.resize(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& l = in.model.joint(i).limits;
    const double range = l.upper - l.lower;
    const double scale = -k_ / (n * range * range);
    g[i] = scale * (in.q[i] - 0.5 * (l.upper + l.lower));
    gdot[i] = scale * in.qd[i];
  }
}

std::unique_ptr<Subtask> make_subtask(const std::string& name, const SubtaskGains& gains) {
  if (name == "none") return std::make_unique<NoSubtask>();
  if (name == "min_motion") return std::make_unique<MinMotionSubtask>();
  if (name == "manipulability") return std::make_unique<ManipulabilitySubtask>(gains.manipulability);
  if (name == "joint_limits") return std::make_unique<JointLimitSubtask>(gains.joint_limits);
  return nullptr;
}

const char* subtask_names() { return "none, min_motion, manipulability, joint_limits"; }

}  // namespace subtask
