#include "subtask/runtime/run_recorder.hpp"

#include <cerrno>
#include <cstring>

#include <charconv>
#include <cmath>
#include <filesystem>

namespace subtask::runtime {
namespace {

// name_0, name_1, ...: the columns of `subtask export --csv` (and the Python front end's names).
void columns(std::ofstream& out, const char* name, int n) {
  for (int i = 0; i < n; ++i) out << ',' << name << '_' << i;
}

// ",x": the shortest text that reads back as exactly x (std::to_chars; printf's %.17g spent
// half the launcher's time at 4000 steps/s).
void value(std::ofstream& out, double x) {
  char text[32];
  text[0] = ',';
  const auto [end, error] = std::to_chars(text + 1, text + sizeof text, x);
  out.write(text, end - text);
}

template <typename V>
void values(std::ofstream& out, const V& v) {
  for (int i = 0; i < v.size(); ++i) value(out, v[i]);
}

nlohmann::json to_json(const VectorN& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

SafetyReport safety_report(const SafetySupervisor& supervisor) {
  return {safe_state_name(supervisor.state()), supervisor.reason(), supervisor.tripped_at(),
          supervisor.first_violation()};
}

std::string SafetyReport::describe() const {
  std::string text;
  if (!safe_state.empty()) text = "the plant went to its safe state (" + safe_state + "): " + reason;
  if (safe_state.empty() && !first_violation.empty()) text = "the arm left its limits: " + first_violation;
  if (setpoint_held_from >= 0) {
    text += (text.empty() ? "" : "; ") + std::string("the controller held the arm from step ") +
            std::to_string(setpoint_held_from) + " on (no task_setpoint in time)";
  }
  return text;
}

RunRecorder::RunRecorder(const RunConfig& config, const std::string& dir)
    : config_(config), dir_(dir), max_abs_torque_(VectorN::Zero(config.model.dof)) {
  if (dir_.empty()) return;
  std::filesystem::create_directories(dir_);
  csv_.open(dir_ + "/timeseries.csv");
  if (!csv_) throw std::runtime_error(dir_ + "/timeseries.csv: cannot write");
  const int n = config.model.dof;
  csv_ << "k,t";
  columns(csv_, "q", n);
  columns(csv_, "qd", n);
  columns(csv_, "tau", n);
  const int m = task_rows(config.controller.params.task).count;
  for (const char* name : {"x", "x_d"}) columns(csv_, name, 3);
  columns(csv_, "xd_d", m);  // (v_d, omega_d) for the pose task
  columns(csv_, "xdd_d", m);
  columns(csv_, "e", m);     // (position, orientation e_o)
  if (m == 6) columns(csv_, "orientation_d", 4);  // R_d as a quaternion (w, x, y, z)
  columns(csv_, "eN_dot", n);
  csv_ << ",eN_dot_norm,manipulability,sigma_min,damped,qd_norm,clamped\n";
}

void RunRecorder::add_state(const JointState& state) {
  hash_.update(&state.k, sizeof state.k);
  hash_.update(state.q.data(), sizeof(double) * static_cast<std::size_t>(state.q.size()));
  hash_.update(state.qd.data(), sizeof(double) * static_cast<std::size_t>(state.qd.size()));
}

void RunRecorder::add_step(const JointState& state, const Setpoint& sp, const JointTorque& torque,
                           const ControllerStatus& status, const PlantStepStatus& ps) {
  const int n = config_.model.dof;
  ++steps_;
  const Vector3 e = status.e.head<3>();
  max_abs_error_ = max_abs_error_.cwiseMax(e.cwiseAbs());
  sum_sq_error_ += e.squaredNorm();
  const bool pose = status.e.size() == 6;
  if (pose) {
    const double angle = orientation_error_angle(status.e.tail<3>());
    max_angle_error_ = std::max(max_angle_error_, angle);
    sum_sq_angle_error_ += angle * angle;
  }
  const double qd_norm = state.qd.norm();
  sum_qd_norm_ += qd_norm;
  max_qd_norm_ = std::max(max_qd_norm_, qd_norm);
  sum_manip_ += status.manipulability;
  min_manip_ = steps_ == 1 ? status.manipulability : std::min(min_manip_, status.manipulability);
  final_eN_ = status.eN_dot.norm();
  max_eN_ = std::max(max_eN_, final_eN_);
  for (int i = 0; i < n; ++i) {
    max_speed_ratio_ =
        std::max(max_speed_ratio_, std::abs(state.qd[i]) / config_.model.joint(i).limits.velocity);
  }
  max_abs_torque_ = max_abs_torque_.cwiseMax(torque.tau.cwiseAbs());
  clamped_steps_ += ps.clamped;
  outside_limit_steps_ += ps.outside_limits;
  over_speed_steps_ += ps.over_speed;
  damped_steps_ += status.damped;

  if (!csv_.is_open()) return;
  csv_ << state.k;
  value(csv_, state.t);
  values(csv_, state.q);
  values(csv_, state.qd);
  values(csv_, torque.tau);
  values(csv_, (sp.value.x - e).eval());
  values(csv_, sp.value.x);
  values(csv_, sp.value.xd);
  values(csv_, sp.value.xdd);
  values(csv_, status.e);
  if (pose) values(csv_, wxyz(sp.value.orientation));
  values(csv_, status.eN_dot);
  value(csv_, final_eN_);
  value(csv_, status.manipulability);
  value(csv_, status.sigma_min);
  csv_ << ',' << status.damped;
  value(csv_, qd_norm);
  csv_ << ',' << ps.clamped << '\n';
}

nlohmann::json RunRecorder::finish(double wall_s, const SafetyReport& safety, const nlohmann::json& extra) {
  const double steps = static_cast<double>(std::max(steps_, 1L));
  const double simulated = static_cast<double>(steps_) * config_.plant.dt;
  nlohmann::json s;
  s["config"] = config_.source;
  s["subtask"] = config_.controller.subtask;
  s["null_space_law"] = null_space_law_name(config_.controller.params.null_space_law);
  s["dt"] = config_.plant.dt;
  s["steps"] = steps_;
  s["max_abs_error_mm"] = {1e3 * max_abs_error_.x(), 1e3 * max_abs_error_.y(), 1e3 * max_abs_error_.z()};
  s["rms_error_mm"] = 1e3 * std::sqrt(sum_sq_error_ / steps);
  s["task"] = task_name(config_.controller.params.task);
  if (config_.controller.params.task == Task::pose) {
    s["max_orientation_error_deg"] = max_angle_error_ * 180.0 / M_PI;
    s["rms_orientation_error_deg"] = std::sqrt(sum_sq_angle_error_ / steps) * 180.0 / M_PI;
  }
  s["mean_qd_norm"] = sum_qd_norm_ / steps;
  s["max_qd_norm"] = max_qd_norm_;
  s["max_joint_speed_ratio"] = max_speed_ratio_;
  s["min_manipulability"] = min_manip_;
  s["mean_manipulability"] = sum_manip_ / steps;
  s["final_eN_norm"] = final_eN_;
  s["max_eN_norm"] = max_eN_;
  s["max_abs_torque"] = to_json(max_abs_torque_);
  VectorN velocity(config_.model.dof), effort(config_.model.dof);
  for (int i = 0; i < config_.model.dof; ++i) {
    velocity[i] = config_.model.joint(i).limits.velocity;
    effort[i] = config_.model.joint(i).limits.effort;
  }
  s["velocity_limits"] = to_json(velocity);
  s["effort_limits"] = to_json(effort);
  s["clamped_steps"] = clamped_steps_;
  s["outside_limit_steps"] = outside_limit_steps_;
  s["over_speed_steps"] = over_speed_steps_;
  s["safety"] = {{"ok", safety.ok()},
                 {"message", safety.describe()},
                 {"safe_state", safety.safe_state},
                 {"reason", safety.reason},
                 {"tripped_at_step", safety.tripped_at},
                 {"first_limit_violation", safety.first_violation},
                 {"setpoint_held_from_step", safety.setpoint_held_from}};
  s["damped_steps"] = damped_steps_;
  s["wall_s"] = wall_s;
  s["real_time_factor"] = wall_s > 0.0 ? simulated / wall_s : 0.0;
  s["state_sha256"] = hash_.hex_digest();
  s["plant_model"] = config_.plant_model_differs.empty() ? "the controller's" : "differs: " + config_.plant_model_differs;
  s["plant_robot_digest"] = config_.plant_robot_digest;
  s.update(extra);
  if (!dir_.empty()) {
    csv_.close();
    std::ofstream out(dir_ + "/summary.json");
    out << s.dump(2) << "\n";
    out.close();
    // Each file that did not reach the disk whole is named (a full disk cuts them all short).
    std::string failed;
    if (!csv_) failed += dir_ + "/timeseries.csv";
    if (!out) failed += (failed.empty() ? "" : ", ") + dir_ + "/summary.json";
    if (!failed.empty()) throw std::runtime_error(failed + ": cannot write (" + std::strerror(errno) + ")");
  }
  return s;
}

}  // namespace subtask::runtime
