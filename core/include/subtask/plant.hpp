// The simulated (or real) arm as the rest of the system sees it: a state, one step under a
// torque, and what happened in that step. FixedStepPlant is the shared fixed-step simulation
// around any forward dynamics qdd = FD(q, qd, tau); CorePlant uses the core's own M, C qd, G.
//
// A step holds the torque over dt (zero-order hold, like a drive, as the paper's fixed-step
// Simulink model does), clamps it to the effort limits, adds optional friction (evaluated at
// every integrator stage) and a seeded disturbance (drawn once per step), reports joints outside
// their position range (no hard stops) or beyond their velocity limit, refuses a non-finite torque and undoes a diverged step.
#pragma once

#include <memory>
#include <random>
#include <string>

#include "subtask/dynamics.hpp"

namespace subtask {

// The plant's fixed-step integrator: classic Runge-Kutta, or semi-implicit Euler.
enum class Integrator { rk4, euler };
const char* integrator_name(Integrator integrator);  // "rk4", "euler": the config's names
bool integrator_named(const std::string& name, Integrator& integrator);

struct PlantParams {
  std::string engine = "simbody";  // forward dynamics: "simbody", "core" or "mujoco" (subtask/plant_engine.hpp)
  // The URDF text the model was read from, for an engine that compiles the description itself
  // (mujoco); the others step the model. Empty: not known.
  std::string robot_description;
  double dt = 1e-3;                // step [s]
  Integrator integrator = Integrator::rk4;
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
  bool over_speed = false;      // after the step some joint is faster than its velocity limit
};

// What the safety supervisor steps (subtask/safety.hpp): an arm, simulated or real, by its
// measured state and one step under a command. A simulated arm integrates the step at once; a
// real one sends the command for its next cycle, and its state is the newest measured.
class Arm {
 public:
  virtual ~Arm() = default;
  // One step under tau [N m].
  virtual PlantStepStatus step(const VectorN& tau) = 0;
  // One step with every joint locked by its brake: q stays, qd = 0, no torque.
  virtual PlantStepStatus step_braked() = 0;
  virtual const VectorN& q() const = 0;   // [rad]
  virtual const VectorN& qd() const = 0;  // [rad/s]
};

// A simulated arm: steps of dt on a clock of its own.
class Plant : public Arm {
 public:
  // Starts at t = 0, step 0, at (q [rad], qd [rad/s]).
  virtual void reset(const VectorN& q, const VectorN& qd) = 0;
  virtual long step_index() const = 0;
  virtual double time() const = 0;                   // [s], exactly step_index * dt
  virtual const VectorN& applied_torque() const = 0; // the last step's clamped torque [N m]
};

class FixedStepPlant : public Plant {
 public:
  // Throws std::invalid_argument for bad parameters (dt, vector sizes).
  FixedStepPlant(const RobotModel& model, PlantParams params);

  void reset(const VectorN& q, const VectorN& qd) override;
  PlantStepStatus step(const VectorN& tau) override;
  PlantStepStatus step_braked() override;
  long step_index() const override { return k_; }
  double time() const override { return static_cast<double>(k_) * params_.dt; }
  const VectorN& q() const override { return q_; }
  const VectorN& qd() const override { return qd_; }
  const VectorN& applied_torque() const override { return tau_applied_; }

 protected:
  // qdd [rad/s^2] at (q, qd) under the joint torque tau [N m] (friction included); may throw
  // for a state the engine refuses.
  virtual void forward_dynamics(const VectorN& q, const VectorN& qd, const VectorN& tau, VectorN& qdd) = 0;
  const RobotModel& model_;

 private:
  void acceleration(const VectorN& q, const VectorN& qd, VectorN& qdd);  // held torque + friction
  void integrate();
  void check_state_limits(PlantStepStatus& status) const;  // outside_limits, over_speed

  PlantParams params_;
  std::mt19937 rng_;
  long k_ = 0;
  VectorN q_, qd_, tau_applied_, held_, tau_stage_;
  VectorN k1_, k2_, k3_, k4_, qs_, u2_, u3_, u4_;
};

// Forward dynamics from the core: M qdd = tau - C qd - G.
class CorePlant final : public FixedStepPlant {
 public:
  CorePlant(const RobotModel& model, PlantParams params);

 private:
  void forward_dynamics(const VectorN& q, const VectorN& qd, const VectorN& tau, VectorN& qdd) override;

  Kinematics kin_;
  Dynamics dyn_;
  MatrixN M_;
  VectorN G_, Cqd_;
};

}  // namespace subtask
