// What the trajectory node kit lets out of a source of one's own (trajectory_node.hpp): the set
// point of step k at t = k dt, as given, and a NodeError naming the step for the wrong rows, a
// value that is not finite, or a pose orientation that is not a unit quaternion.
#include <gtest/gtest.h>

#include <cmath>

#include "subtask/runtime/exit_codes.hpp"
#include "subtask/trajectory_node/trajectory_node.hpp"
#include "test_support.hpp"

namespace subtask::trajectory_node {
namespace {

runtime::RunConfig config(const char* name) { return runtime::load_run_config(test::source_path(name)); }

// A source that gives `sp` for every step, and records the t it was asked for.
SetpointSource giving(const TaskSetpoint& sp, double* asked_t) {
  return [sp, asked_t](std::int64_t, double t) {
    *asked_t = t;
    return sp;
  };
}

TaskSetpoint at_rest(int rows) {
  return {Vector3(0.3, 0.1, 0.5), VectorM::Zero(rows), VectorM::Zero(rows), Eigen::Quaterniond::Identity()};
}

std::string refusal(const SetpointSource& source, const runtime::RunConfig& c) {
  try {
    checked_setpoint(source, 7, c);
  } catch (const runtime::NodeError& e) {
    return e.what();
  }
  return "";
}

TEST(SetpointSource, GivesTheSourcesSetPointAtItsStepsTime) {
  const runtime::RunConfig c = config("configs/paper_sim1.json");
  double t = -1.0;
  const TaskSetpoint sp = at_rest(3);
  const runtime::Setpoint out = checked_setpoint(giving(sp, &t), 250, c);
  EXPECT_EQ(out.k, 250);
  EXPECT_EQ(out.t, 250 * c.plant.dt);
  EXPECT_EQ(t, out.t);
  EXPECT_EQ(out.value.x, sp.x);
}

TEST(SetpointSource, RefusesWrongRowsAndValuesThatAreNotFiniteNamingTheStep) {
  const runtime::RunConfig position = config("configs/paper_sim1.json");
  const runtime::RunConfig pose = config("configs/pose_sim3.json");
  double t;
  EXPECT_EQ(refusal(giving(at_rest(6), &t), position),
            "the trajectory's set point for step 7 has 3 x, 6 xd, 6 xdd values; the run's task needs 3, 3, 3");
  EXPECT_EQ(refusal(giving(at_rest(3), &t), pose),
            "the trajectory's set point for step 7 has 3 x, 3 xd, 3 xdd values; the run's task needs 3, 6, 6");
  TaskSetpoint nan = at_rest(3);
  nan.xdd[1] = std::nan("");
  EXPECT_EQ(refusal(giving(nan, &t), position), "the trajectory's set point for step 7 is not finite");
  TaskSetpoint unnormalized = at_rest(6);
  unnormalized.orientation = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(refusal(giving(unnormalized, &t), pose),
            "the trajectory's set point for step 7 has an orientation that is not a unit quaternion (norm 2.000000)");
  EXPECT_EQ(refusal(giving(at_rest(6), &t), pose), "");
}

}  // namespace
}  // namespace subtask::trajectory_node
