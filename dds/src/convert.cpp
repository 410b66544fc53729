#include "subtask/dds/convert.hpp"

#include <cmath>

namespace subtask::dds {
namespace {

template <typename V>
std::vector<double> seq(const V& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

template <typename V>
V vec(const std::vector<double>& s) {
  V v(static_cast<Eigen::Index>(s.size()));
  for (std::size_t i = 0; i < s.size(); ++i) v[static_cast<Eigen::Index>(i)] = s[i];
  return v;
}

}  // namespace

msg::JointState to_msg(const runtime::JointState& s, bool last) {
  msg::JointState m;
  m.k(s.k);
  m.t(s.t);
  m.last(last);
  m.q(seq(s.q));
  m.qd(seq(s.qd));
  return m;
}

msg::JointTorque to_msg(const runtime::JointTorque& t) {
  msg::JointTorque m;
  m.k(t.k);
  m.t(t.t);
  m.tau(seq(t.tau));
  return m;
}

msg::TaskSetpoint to_msg(const runtime::Setpoint& s) {
  msg::TaskSetpoint m;
  m.k(s.k);
  m.t(s.t);
  m.x(seq(s.value.x));
  m.xd(seq(s.value.xd));
  m.xdd(seq(s.value.xdd));
  if (s.value.xd.size() == 6) m.orientation(seq(wxyz(s.value.orientation)));  // the pose task's
  return m;
}

msg::ControllerStatus to_msg(std::int64_t k, double t, const std::string& subtask, std::int64_t command_id,
                             const ControllerStatus& s, bool fault, double compute_us) {
  msg::ControllerStatus m;
  m.command_id(command_id);
  m.k(k);
  m.t(t);
  m.subtask(subtask);
  m.e(seq(s.e));
  m.ed(seq(s.ed));
  m.eN_dot(seq(s.eN_dot));
  m.manipulability(s.manipulability);
  m.sigma_min(s.sigma_min);
  m.damped(s.damped);
  m.fault(fault);
  m.compute_us(compute_us);
  return m;
}

bool update_plant_status(std::int64_t k, double t, const PlantStepStatus& ps, const SafetySupervisor& safety,
                         std::uint64_t clamped_steps, msg::PlantStatus& status) {
  const auto bounded = [](const std::string& text) { return text.substr(0, 128); };  // message's bound
  status.k(k);
  status.t(t);
  status.clamped(ps.clamped);
  status.outside_limits(ps.outside_limits);
  status.over_speed(ps.over_speed);
  status.fault(ps.fault || ps.diverged);
  status.clamped_steps(clamped_steps);
  if (safety.tripped() && status.safe_state().size() == 0) {
    status.safe_state(safe_state_name(safety.state()));
    status.message(bounded(safety.reason()));
    return true;
  }
  if (status.message().size() == 0 && !safety.first_violation().empty()) status.message(bounded(safety.first_violation()));
  return false;
}

sensor_msgs::msg::JointState to_ros2(const runtime::JointState& s, const RobotModel& model, const VectorN& effort) {
  sensor_msgs::msg::JointState m;
  const std::int64_t ns = std::llround(s.t * 1e9);
  m.header().stamp().sec(static_cast<std::int32_t>(ns / 1000000000));
  m.header().stamp().nanosec(static_cast<std::uint32_t>(ns % 1000000000));
  m.header().frame_id(model.base_link);
  std::vector<std::string> names;
  for (int i = 0; i < model.dof; ++i) names.push_back(model.joint(i).name);
  m.name(names);
  m.position(seq(s.q));
  m.velocity(seq(s.qd));
  m.effort(seq(effort));
  return m;
}

runtime::JointState from_msg(const msg::JointState& m) {
  return runtime::JointState{m.k(), m.t(), vec<VectorN>(m.q()), vec<VectorN>(m.qd())};
}

runtime::JointTorque from_msg(const msg::JointTorque& m) {
  return runtime::JointTorque{m.k(), m.t(), vec<VectorN>(m.tau())};
}

runtime::Setpoint from_msg(const msg::TaskSetpoint& m) {
  runtime::Setpoint s{m.k(), m.t(), TaskSetpoint{vec<VectorM>(m.x()), vec<VectorM>(m.xd()), vec<VectorM>(m.xdd())}};
  const auto& o = m.orientation();
  // Without one, a pose controller refuses the set point (not finite) instead of taking R_d = I.
  s.value.orientation = o.size() == 4 ? Eigen::Quaterniond(o[0], o[1], o[2], o[3])
                                      : Eigen::Quaterniond(Eigen::Vector4d::Constant(std::nan("")));
  return s;
}

ControllerStatus from_msg(const msg::ControllerStatus& m) {
  ControllerStatus s;
  s.e = vec<VectorM>(m.e());
  s.ed = vec<VectorM>(m.ed());
  s.eN_dot = vec<VectorN>(m.eN_dot());
  s.manipulability = m.manipulability();
  s.sigma_min = m.sigma_min();
  s.damped = m.damped();
  return s;
}

}  // namespace subtask::dds
