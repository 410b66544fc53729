// Safety supervision of the arm, as a drive's safety controller does it, for any plant
// (simulated or real): every step is checked against the URDF's joint limits, and a fault
// (a limit left, a command lost) latches a safe state until the run ends:
//
//   limits  q_lo,i <= q_i <= q_hi,i,   |qd_i| <= qd_max,i,   |tau_cmd,i| <= tau_max,i
//   hold    tau = G(q) - M(q) qd / T_hold    gravity compensation plus damping from the plant's
//           own model: the joint velocities decay as exp(-t / T_hold) (Coriolis terms aside),
//           T_hold = max(kHoldTimeConstant, 5 dt) so the explicit integrator stays stable
//   brake   every joint locked: q stays, qd = 0
//
// The plant stays in its safe state until the arm is at rest (every |qd_i| <= kRestSpeed) or
// kSafeStopTime has passed, then ends the run, which exits kExitUnsafe (3).
#pragma once

#include <string>

#include "subtask/dynamics.hpp"
#include "subtask/plant.hpp"

namespace subtask {

enum class SafeState { none, hold, brake };
const char* safe_state_name(SafeState s);  // "", "hold", "brake"

inline constexpr double kHoldTimeConstant = 0.05;  // T_hold at dt <= 10 ms [s]
inline constexpr double kRestSpeed = 1e-3;         // at rest below this joint speed [rad/s]
inline constexpr double kSafeStopTime = 1.0;       // the longest safe phase before the run ends [s]

struct SafetyParams {
  // Realtime: the longest wall time without a new torque before the safe state [s]; why 50 ms
  // without a real-time kernel: docs/safety.md. Lockstep: the simulated clock waits for every
  // torque, so a late one cannot move the arm; a controller silent for dds.peer_timeout is lost.
  double command_timeout = 0.05;
  SafeState on_command_loss = SafeState::hold;  // the safe state for every fault
  bool enforce_limits = true;  // false: a limit left is reported (summary, exit code) only
};

// The first limit a command or state leaves, in words ("joint 2 'arm_2_joint': speed 0.52
// rad/s beyond its limit 0.4363 rad/s"); "" when every joint is inside its limits. Joint by
// joint, a torque beyond its effort limit (the cause) comes before position and speed.
// tau_commanded is the torque before the drive's clamping [N m]; empty: not checked.
std::string limit_report(const RobotModel& model, const VectorN& q, const VectorN& qd, const VectorN& tau_commanded);

// The hold torque above.
class HoldTorque {
 public:
  HoldTorque(const RobotModel& model, double dt);
  const VectorN& operator()(const VectorN& q, const VectorN& qd);  // [N m]
  double time_constant() const { return T_; }  // T_hold [s]

 private:
  const RobotModel& model_;
  double T_;
  Kinematics kin_;
  Dynamics dyn_;
  MatrixN M_;
  VectorN tau_;
};

// What the supervisor lets through for one step.
struct SafeCommand {
  bool brake = false;  // every joint locked (the brake safe state)
  VectorN tau;         // otherwise the torque [N m]: the one commanded, or the hold torque
};

// Steps an arm under the commanded torques until a fault, and in the safe state after it.
class SafetySupervisor {
 public:
  SafetySupervisor(const RobotModel& model, const SafetyParams& params, double dt);

  // Step k of `arm`: under tau [N m] until a fault trips it, in the safe state after. A
  // refused torque (not finite, or not one per joint) or a diverged step trips it, and the
  // safe state takes that step; a step that leaves a limit (checked on the arm's state after
  // it) trips it when enforce_limits (the next step is safe). std::runtime_error if holding
  // diverges.
  PlantStepStatus step(Arm& arm, long k, const VectorN& tau);
  PlantStepStatus step(Plant& plant, const VectorN& tau) { return step(plant, plant.step_index(), tau); }
  // Goes to the safe state at step k because of `reason` (the first trip is kept).
  void trip(long k, const std::string& reason);

  SafeState state() const { return state_; }  // none until tripped
  bool tripped() const { return state_ != SafeState::none; }
  const std::string& reason() const { return reason_; }
  long tripped_at() const { return tripped_at_; }  // the step that tripped it; -1: none
  // The first limit left (also when only reported); "" if none.
  const std::string& first_violation() const { return first_violation_; }
  // Tripped, and at step k the arm at rest (joint speeds qd [rad/s]) or kSafeStopTime after
  // the trip: the run should end.
  bool safe_phase_over(long k, const VectorN& qd) const;
  bool safe_phase_over(const Plant& plant) const { return safe_phase_over(plant.step_index(), plant.qd()); }

 private:
  const SafeCommand& command(long k, const Arm& arm, const VectorN& tau);  // tau, or the safe state's
  PlantStepStatus apply(Arm& arm, long k, const SafeCommand& c);
  // Whether (q, qd) after a step under tau leaves a limit (no allocation while inside them).
  bool leaves_limits(const VectorN& q, const VectorN& qd, const VectorN& tau) const;

  const RobotModel& model_;
  SafetyParams params_;
  double dt_;
  HoldTorque hold_;
  SafeCommand command_;
  SafeState state_ = SafeState::none;
  std::string reason_, first_violation_;
  long tripped_at_ = -1;
};

}  // namespace subtask
