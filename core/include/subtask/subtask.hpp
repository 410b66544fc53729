// What the null-space law spends the arm's self-motion on: a joint-velocity field g(q, qd) and
// its time derivative gdot, usually g = grad f of an objective f(q) (Eq. 26 of the paper).
// A new subtask implements this interface; the controller does not change.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "subtask/kinematics.hpp"
#include "subtask/manipulability.hpp"

namespace subtask {

struct SubtaskInput {
  const RobotModel& model;
  const Kinematics& kin;  // at (q, qd), velocity kinematics included
  const VectorN& q;       // [rad]
  const VectorN& qd;      // [rad/s]
  TaskRows rows;          // the task Jacobian's rows of J_BE
};

class Subtask {
 public:
  virtual ~Subtask() = default;
  virtual std::string name() const = 0;
  // False only for `none`: the null-space acceleration is then zero (no law at all).
  virtual bool active() const { return true; }
  // g [rad/s] and gdot [rad/s^2], both of size n. Must not allocate.
  virtual void evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) = 0;
};

// thetaN_dd = 0: self-motion is left alone (the paper's simulation 1).
class NoSubtask final : public Subtask {
 public:
  static constexpr const char* kName = "none";
  std::string name() const override { return kName; }
  bool active() const override { return false; }
  void evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) override;
};

// f = 0, g = 0: the law drives the null-space velocity to zero, minimising joint motion (5.1).
class MinMotionSubtask final : public Subtask {
 public:
  static constexpr const char* kName = "min_motion";
  std::string name() const override { return kName; }
  void evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) override;
};

// f = k det(J J^T): climbs the manipulability gradient, away from singularities (5.2).
class ManipulabilitySubtask final : public Subtask {
 public:
  explicit ManipulabilitySubtask(double k) : k_(k) {}
  static constexpr const char* kName = "manipulability";
  std::string name() const override { return kName; }
  void evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) override;

 private:
  double k_;  // self-motion gain [1/(s m^6)] for a position task
  JacobianHessian hessian_;
  Manipulability manipulability_;
};

// f = -k / (2n) sum ((q_i - mid_i) / (upper_i - lower_i))^2 (Liegeois): keeps joints near the
// middle of their range.
class JointLimitSubtask final : public Subtask {
 public:
  explicit JointLimitSubtask(double k) : k_(k) {}
  static constexpr const char* kName = "joint_limits";
  std::string name() const override { return kName; }
  void evaluate(const SubtaskInput& in, VectorN& g, VectorN& gdot) override;

 private:
  double k_;  // [rad^2/s] (f is dimensionless per joint)
};

struct SubtaskGains {
  double manipulability = 50.0;  // k of f = k det(J J^T) (the paper's value)
  double joint_limits = 1.0;     // k of the joint-limit cost
};

// A subtask's own gain: its key in a run config's controller section (docs/configuration.md),
// the field of SubtaskGains it sets (whose default is the key's), and its range.
struct SubtaskGain {
  const char* key;  // "k"
  double SubtaskGains::*field;
  double lo, hi;
};

// Every subtask by name: what make_subtask(), the config's allowed values and gain keys, every
// front end's set_gain and the CLI's help are made from. A new subtask is one class and one
// entry here (and a field of SubtaskGains for a gain of its own).
struct SubtaskEntry {
  const char* name;
  const char* description;  // one line, for --help
  std::unique_ptr<Subtask> (*make)(const SubtaskGains& gains);
  std::vector<SubtaskGain> gains;  // the gains it takes
};
const std::vector<SubtaskEntry>& subtask_registry();

// The subtask called `name`; nullptr for a name the registry does not hold.
std::unique_ptr<Subtask> make_subtask(const std::string& name, const SubtaskGains& gains);

// The registry's names, in order, and as one comma-separated line for messages.
std::vector<std::string> subtask_names();
std::string subtask_name_list();

}  // namespace subtask
