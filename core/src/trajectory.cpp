#include "subtask/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace subtask {

ClosedCurveTrajectory::ClosedCurveTrajectory(const Vector3& p0, const Matrix3& R0, const ClosedCurveParams& params,
                                             Task task)
    : p0_(p0), R0_(R0), params_(params), task_(task) {
  R0_.normalize();
  params_.tilt_axis.normalize();
}

void ClosedCurveTrajectory::sample(double t, TaskSetpoint& out) const {
  const double T = params_.duration;
  const double tau = std::clamp(t / T, 0.0, 1.0);
  const double t2 = tau * tau;
  const double t3 = t2 * tau;
  // sigma and its derivatives with respect to tau.
  const double sigma = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
  const double dsigma = t2 * (30.0 - 60.0 * tau + 30.0 * t2);
  const double ddsigma = tau * (60.0 - 180.0 * tau + 120.0 * t2);
  const double two_pi = 2.0 * M_PI;
  const double s = two_pi * sigma;
  const double sd = two_pi * dsigma / T;
  const double sdd = two_pi * ddsigma / (T * T);

  const double r = params_.radius;
  const double h = params_.height;
  const Vector3 c(r * (1.0 - std::cos(s)), r * std::sin(s), h * std::sin(2.0 * s));
  const Vector3 dc(r * std::sin(s), r * std::cos(s), 2.0 * h * std::cos(2.0 * s));
  const Vector3 ddc(r * std::cos(s), -r * std::sin(s), -4.0 * h * std::sin(2.0 * s));
  const Vector3 v = dc * sd;
  const Vector3 acc = ddc * sd * sd + dc * sdd;
  out.x = p0_ + c;
  if (task_ == Task::position) {
    out.orientation = R0_;
    out.xd = v;
    out.xdd = acc;
    return;
  }
  const double a = params_.tilt;
  const Vector3& u = params_.tilt_axis;
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(a * std::sin(s), u)) * R0_;
  out.xd.resize(6);
  out.xdd.resize(6);
  out.xd << v, u * (a * std::cos(s) * sd);
  out.xdd << acc, u * (a * (std::cos(s) * sdd - std::sin(s) * sd * sd));
}

}  // namespace subtask
