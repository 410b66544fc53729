#include "subtask/subtask.hpp"

namespace subtask {
namespace {
constexpr double kMaxSubtaskGain = 1e9;  // a bound on input, not a tuning limit
}  // namespace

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

const std::vector<SubtaskEntry>& subtask_registry() {
  static const std::vector<SubtaskEntry> registry{
      {NoSubtask::kName, "no null-space law: self-motion is left alone (the paper's simulation 1)",
       [](const SubtaskGains&) -> std::unique_ptr<Subtask> { return std::make_unique<NoSubtask>(); }, {}},
      {MinMotionSubtask::kName, "g = 0: drives the null-space velocity to zero (section 5.1)",
       [](const SubtaskGains&) -> std::unique_ptr<Subtask> { return std::make_unique<MinMotionSubtask>(); }, {}},
      {ManipulabilitySubtask::kName, "g = k grad det(J J^T): away from singularities (section 5.2)",
       [](const SubtaskGains& g) -> std::unique_ptr<Subtask> {
         return std::make_unique<ManipulabilitySubtask>(g.manipulability);
       },
       {{"k", &SubtaskGains::manipulability, 0.0, kMaxSubtaskGain}}},
      {JointLimitSubtask::kName, "keeps joints near the middle of their range (Liegeois)",
       [](const SubtaskGains& g) -> std::unique_ptr<Subtask> {
         return std::make_unique<JointLimitSubtask>(g.joint_limits);
       },
       {{"joint_limit_gain", &SubtaskGains::joint_limits, 0.0, kMaxSubtaskGain}}},
  };
  return registry;
}

std::unique_ptr<Subtask> make_subtask(const std::string& name, const SubtaskGains& gains) {
  for (const SubtaskEntry& e : subtask_registry()) {
    if (name == e.name) return e.make(gains);
  }
  return nullptr;
}

std::vector<std::string> subtask_names() {
  std::vector<std::string> names;
  for (const SubtaskEntry& e : subtask_registry()) names.emplace_back(e.name);
  return names;
}

std::string subtask_name_list() {
  std::string list;
  for (const std::string& n : subtask_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace subtask
