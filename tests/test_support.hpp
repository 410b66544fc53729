// Shared helpers for the tests: the project's robot, seeded random states, tolerance checks.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "subtask/robot_model.hpp"
#include "subtask/urdf_loader.hpp"
#include "temp_path.hpp"

namespace subtask::test {

inline std::string source_path(const std::string& relative) {
  return std::string(SUBTASK_SOURCE_DIR) + "/" + relative;
}

// Whether this build runs under the sanitizers, where a test may shorten a long numeric run:
// that pass looks for memory errors, which the first seconds of a run already exercise.
#ifdef SUBTASK_TEST_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

inline const RobotModel& lwa4d() {
  static const RobotModel model = load_urdf(source_path("robots/lwa4d.urdf"));
  return model;
}

// The second arm (robots/panda.urdf): published kinematics and identified dynamics.
inline const RobotModel& panda() {
  static const RobotModel model = load_urdf(source_path("robots/panda.urdf"));
  return model;
}

// An arm by its file's name: "lwa4d" or "panda".
inline const RobotModel& arm(const std::string& name) { return name == "panda" ? panda() : lwa4d(); }

// Seeded random joint states: q inside the limits, qd up to `speed` [rad/s] per joint.
class RandomStates {
 public:
  explicit RandomStates(const RobotModel& model, unsigned seed = 42) : model_(model), rng_(seed) {}

  VectorN q() {
    VectorN out(model_.dof);
    for (int i = 0; i < model_.dof; ++i) {
      const JointLimits& l = model_.joint(i).limits;
      out[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng_);
    }
    return out;
  }
  VectorN qd(double speed = 1.0) {
    VectorN out(model_.dof);
    for (int i = 0; i < model_.dof; ++i) {
      out[i] = std::uniform_real_distribution<double>(-speed, speed)(rng_);
    }
    return out;
  }

 private:
  const RobotModel& model_;
  std::mt19937 rng_;
};

// max|a - b| <= abs + rel * max|b|: relative to the value's scale, absolute where it is ~0.
template <typename A, typename B>
::testing::AssertionResult close(const A& a, const B& b, double rel, double abs = 1e-12) {
  const double err = (a - b).cwiseAbs().maxCoeff();
  const double scale = b.cwiseAbs().maxCoeff();
  if (err <= abs + rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " exceeds " << abs << " + " << rel
                                       << " * " << scale << "\nactual:\n"
                                       << a << "\nexpected:\n"
                                       << b;
}

}  // namespace subtask::test
