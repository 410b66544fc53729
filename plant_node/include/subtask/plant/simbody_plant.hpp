// The simulated arm: Simbody's forward dynamics (its articulated-body operator,
// calcAccelerationIgnoringConstraints, with its gravity force element), integrated at a fixed
// step dt with the joint torque held over each step (zero-order hold, like a drive), as the
// paper's fixed-step Simulink model does. Friction is evaluated at every integrator stage; the
// disturbance is drawn once per step. Torques are clamped to the effort limits; joint position
// limits are reported (no hard stops); a non-finite torque is refused and the state kept.
//
// The fixed-step loop is ours rather than a SimTK::Integrator: on Debian's Simbody (built with
// its checks on) stepping an RK3 Integrator costs about 100 us and applying torque through
// DiscreteForces another 65 us, while four calls of the operator cost about 45 us.
#pragma once

#include <memory>
#include <string>

#include "subtask/robot_model.hpp"

namespace subtask::plant {

struct PlantParams {
  double dt = 1e-3;                // step [s]
  std::string integrator = "rk4";  // "rk4" (classic Runge-Kutta) or "euler" (semi-implicit)
  // Friction is integrated explicitly: keep b_i dt / I_i below about 2.5 (I_i the inertia seen
  // by joint i; the LWA 4D's wrist joint 7 sees only 2e-5 kg m^2), and likewise c_i / v for
  // Coulomb friction, or the step diverges (reported, never integrated into the state).
  VectorN viscous;         // viscous friction b [N m s/rad] per joint; empty: none
  VectorN coulomb;         // Coulomb friction c [N m] per joint; empty: none
  double coulomb_velocity = 0.05;  // v, the tanh smoothing of Coulomb friction [rad/s]
  VectorN disturbance;     // bound of the additive disturbance xi_d [N m]; empty: none
  unsigned seed = 1;       // of the disturbance sequence
};

// What happened in one step.
struct PlantStepStatus {
  bool fault = false;           // the torque was not finite: nothing was integrated
  bool diverged = false;        // the step produced a non-finite state: it was undone
  bool clamped = false;         // some joint torque exceeded its effort limit and was clamped
  bool outside_limits = false;  // after the step some joint is outside its position range
};

class SimbodyPlant {
 public:
  // Throws std::invalid_argument for bad parameters (dt, integrator, vector sizes).
  SimbodyPlant(const RobotModel& model, PlantParams params);
  ~SimbodyPlant();
  SimbodyPlant(const SimbodyPlant&) = delete;
  SimbodyPlant& operator=(const SimbodyPlant&) = delete;

  // Starts at t = 0, step 0, at (q [rad], qd [rad/s]).
  void reset(const VectorN& q, const VectorN& qd);
  // Integrates one step of dt under tau [N m] (clamped to the effort limits).
  PlantStepStatus step(const VectorN& tau);

  long step_index() const;
  double time() const;     // [s], exactly step_index * dt
  const VectorN& q() const;   // [rad]
  const VectorN& qd() const;  // [rad/s]
  const VectorN& applied_torque() const;  // the last step's clamped torque [N m]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace subtask::plant
