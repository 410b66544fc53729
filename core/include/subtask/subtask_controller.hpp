// The general subtask controller (Maarroof, Gezgin, Dede), Eq. 9 with Eq. 14:
//
//   tau = M { J# (xdd_d + kv ed + kp e - Jdot qd) + thetaN_dd } + N
//   thetaN_dd = P gdot - (J+ Jdot J+ + Jdot+) J g + P K_N eN_dot,   eN_dot = P (g - qd)
//
// with e = x_d - x, P = I - J# J, and (J+ Jdot J+ + Jdot+) = P Jdot^T (J J^T)^-1 for J of full
// row rank. The exact law (NullSpaceLaw::exact, docs/null_space_law.md) adds the term
// P Jdot+ J qd that the proof of Eq. 14 (Eq. 15-18) drops:
//
//   thetaN_dd = P gdot - (J+ Jdot J+ + Jdot+) J (g - qd) + P K_N eN_dot
//
// so that P d/dt eN_dot = -K_N eN_dot also while the arm moves (the paper's law holds it only
// with the task at rest). N is gravity (as in the paper), optionally plus Coriolis/centrifugal
// torques. J# is the pseudo-inverse, damped below a smallest singular value so the output stays
// finite.
// For K_N = k I (the paper's choice) P K_N eN_dot = K_N eN_dot exactly; projecting keeps the
// null-space property for any diagonal K_N.
//
// The task is E's position in B (m = 3, the paper's), or its pose (m = 6: e's last three rows
// are the orientation error of subtask/task.hpp, ed's the angular velocity error); the law
// itself is written for any m. update() never allocates and never throws.
#pragma once

#include <memory>
#include <string>

#include "subtask/dynamics.hpp"
#include "subtask/pseudo_inverse.hpp"
#include "subtask/subtask.hpp"
#include "subtask/task.hpp"

namespace subtask {

// The paper's null-space gain, K_N = 100 I [1/s].
inline constexpr double kPaperNullSpaceGain = 100.0;

// Eq. 14 as published, or with the term its proof drops (see the top of this file).
enum class NullSpaceLaw { paper, exact };
// Its name in configs and front ends, "paper" or "exact"; and the law of a name (false if none).
const char* null_space_law_name(NullSpaceLaw law);
bool null_space_law_named(const std::string& name, NullSpaceLaw& law);

struct ControllerParams {
  double kp = 100.0;  // task stiffness [1/s^2] (Kp = kp I)
  double kv = 100.0;  // task damping [1/s] (Kv = kv I)
  VectorN K_N;        // null-space gain diagonal [1/s]; empty: kPaperNullSpaceGain for every joint
  bool coriolis_compensation = false;  // N = G + C qd instead of G
  NullSpaceLaw null_space_law = NullSpaceLaw::paper;
  Task task = Task::position;
  DampingParams damping;
};

struct ControllerStatus {
  VectorM e;            // (p_d - p [m], e_o [rad]) (subtask/task.hpp)
  VectorM ed;           // xd_d - J qd [m/s, rad/s]
  VectorN eN_dot;       // P (g - qd) [rad/s]
  VectorN thetaN_dd;    // null-space acceleration [rad/s^2]
  double manipulability = 0.0;  // sqrt(det(J J^T)) of the task Jacobian
  double sigma_min = 0.0;       // smallest singular value of J
  bool damped = false;          // J# was damped this step
};

class SubtaskController {
 public:
  SubtaskController(const RobotModel& model, ControllerParams params, std::unique_ptr<Subtask> subtask);

  // tau [N m] for state (q [rad], qd [rad/s]) and setpoint; returns false (and zero torque)
  // if an input is not finite or a setpoint vector is not of its task's size.
  bool update(const VectorN& q, const VectorN& qd, const TaskSetpoint& setpoint, VectorN& tau,
              ControllerStatus& status);

  // Takes effect at the next update(); the caller owns the allocation (not the hot path).
  void set_subtask(std::unique_ptr<Subtask> subtask) { subtask_ = std::move(subtask); }
  const Subtask& subtask() const { return *subtask_; }
  ControllerParams& params() { return params_; }
  const ControllerParams& params() const { return params_; }

 private:
  const RobotModel& model_;
  ControllerParams params_;
  std::unique_ptr<Subtask> subtask_;
  // Workspace, reused every step.
  Kinematics kin_;
  Dynamics dyn_;
  PseudoInverse pinv_;
  MatrixN M_, P_;
  VectorN G_, Cqd_, g_, gdot_, g_minus_qd_, qdd_;
};

}  // namespace subtask
