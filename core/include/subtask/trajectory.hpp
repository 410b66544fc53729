// The desired end-effector path: a smooth closed 3-D curve through the start position.
//
// The paper's figure of its trajectory is lost, so this one is chosen to match its description
// (x-y-z motion, slow, starting at rest at the end-effector position of q0):
//
//   p(s) = p0 + ( r (1 - cos s),  r sin s,  h sin 2s ),   s in [0, 2 pi]
//
// a loop of diameter 2r (0.1 m) that moves toward the base and rises and dips twice per turn.
// The path parameter follows the quintic rest-to-rest law s(t) = 2 pi sigma(t / T),
// sigma(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, so velocity and acceleration are zero at t = 0 and
// t = T; after T the set point stays at p0. All derivatives are analytic. With the defaults
// (T = 10 s, r = 0.05 m, h = 0.02 m) the peak speed is 0.08 m/s, and the LWA 4D's joints stay
// below 93 % of their speed limits when the controller starts at q0 (the elbow is the fastest).
// The quintic peaks at 1.875 times the mean rate, where a septic (zero jerk too) peaks at 2.19
// and pushes the elbow past its limit at T = 10 s.
//
// The orientation (which only the pose task follows) swings about a fixed axis u of B, bounded
// by the tilt a:
//
//   R_d(s) = Rot(u, a sin s) R0,   omega_d = u a cos(s) sd,   alpha_d = u a (cos(s) sdd - sin(s) sd^2)
//
// from and back to the start orientation R0 at rest (one swing each way per turn). A position
// task's set point leaves it out (R_d stays R0; xd, xdd have the three position rows).
#pragma once

#include <cmath>

#include "subtask/task.hpp"

namespace subtask {

struct ClosedCurveParams {
  double duration = 10.0;  // T [s]
  double radius = 0.05;    // r [m]
  double height = 0.02;    // h [m]
  double tilt = 10.0 * M_PI / 180.0;     // a [rad]
  Vector3 tilt_axis = Vector3::UnitX();  // u in B (made unit)
};

class ClosedCurveTrajectory {
 public:
  // p0, R0: start (and end) position [m] and orientation (E to B) of E in B; the set points are
  // for `task`.
  ClosedCurveTrajectory(const Vector3& p0, const Matrix3& R0, const ClosedCurveParams& params, Task task);

  // The set point at time t [s] (xd, xdd of the task's size, 3 or 6); t outside [0, T] holds the
  // start pose at rest.
  void sample(double t, TaskSetpoint& out) const;

  const ClosedCurveParams& params() const { return params_; }

 private:
  Vector3 p0_;
  Eigen::Quaterniond R0_;
  ClosedCurveParams params_;
  Task task_;
};

}  // namespace subtask
