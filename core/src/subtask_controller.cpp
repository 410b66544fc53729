#include "subtask/subtask_controller.hpp"

#include <algorithm>
#include <cmath>

#include "subtask/named.hpp"

namespace subtask {

const char* null_space_law_name(NullSpaceLaw law) { return law == NullSpaceLaw::exact ? "exact" : "paper"; }

bool null_space_law_named(const std::string& name, NullSpaceLaw& law) {
  return value_named(name, {NullSpaceLaw::paper, NullSpaceLaw::exact}, null_space_law_name, law);
}

SubtaskController::SubtaskController(const RobotModel& model, ControllerParams params,
                                     std::unique_ptr<Subtask> subtask)
    : model_(model), params_(std::move(params)), subtask_(std::move(subtask)) {
  if (params_.K_N.size() == 0) params_.K_N = VectorN::Constant(model.dof, kPaperNullSpaceGain);
}

bool SubtaskController::update(const VectorN& q, const VectorN& qd, const TaskSetpoint& sp,
                               VectorN& tau, ControllerStatus& status) {
  const int n = model_.dof;
  const TaskRows rows = task_rows(params_.task);
  const int m = rows.count;
  if (!q.allFinite() || !qd.allFinite() || sp.x.size() != 3 || sp.xd.size() < m || sp.xdd.size() < m ||
      !sp.x.allFinite() || !sp.xd.head(m).allFinite() || !sp.xdd.head(m).allFinite() ||
      (params_.task == Task::pose && !(sp.orientation.coeffs().allFinite() && sp.orientation.norm() > 0.0))) {
    tau.setZero(n);
    return false;
  }
  update_kinematics(model_, q, kin_);
  update_velocity_kinematics(qd, kin_);
  dyn_.update(model_, kin_);
  dyn_.mass_matrix(kin_, M_);
  dyn_.gravity_torques(kin_, model_.gravity_B, G_);

  const auto J = kin_.J_BE.topRows(m);
  const auto Jdot = kin_.Jdot_BE.topRows(m);
  compute_pseudo_inverse(J, params_.damping, pinv_);
  status.sigma_min = pinv_.sigma_min;
  status.damped = pinv_.damped;
  status.manipulability = std::sqrt(pinv_.det_JJt);

  // Main task (Eq. 9).
  status.e.resize(m);
  status.e.head<3>() = sp.x - kin_.p_BE;
  if (params_.task == Task::pose) status.e.tail<3>() = orientation_error(sp.orientation, kin_.R_BE);
  status.ed = sp.xd.head(m) - J * qd;
  qdd_ = pinv_.J_pinv * (sp.xdd.head(m) + params_.kv * status.ed + params_.kp * status.e - kin_.Jdot_qd.head(m));

  // Subtask (Eq. 13-14).
  P_ = MatrixN::Identity(n, n) - pinv_.J_pinv * J;
  if (subtask_->active()) {
    subtask_->evaluate(SubtaskInput{model_, kin_, q, qd, rows}, g_, gdot_);
    status.eN_dot = P_ * (g_ - qd);
    // The vector J maps in the middle term: g (Eq. 14), or g - qd (the exact law).
    const VectorN& v = params_.null_space_law == NullSpaceLaw::exact ? (g_minus_qd_ = g_ - qd) : g_;
    status.thetaN_dd = P_ * (gdot_ - Jdot.transpose() * (pinv_.A_inv * (J * v)) +
                             params_.K_N.cwiseProduct(status.eN_dot));
  } else {
    status.eN_dot = -(P_ * qd);
    status.thetaN_dd.setZero(n);
  }
  qdd_ += status.thetaN_dd;

  tau = M_ * qdd_ + G_;
  if (params_.coriolis_compensation) {
    dyn_.coriolis_torques(kin_, Cqd_);
    tau += Cqd_;
  }
  return true;
}

}  // namespace subtask
