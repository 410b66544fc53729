// The pose task (m = 6): the orientation error of core/include/subtask/task.hpp, its rate, and
// the paper's three simulations with it (configs/pose_sim*.json).
#include <cmath>
#include <map>

#include "subtask/runtime/in_process_run.hpp"
#include "subtask/task.hpp"
#include "subtask/trajectory.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

using test::close;
using test::lwa4d;

Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

TEST(OrientationError, IsTheRotationThatTakesEOntoItsTarget) {
  const Matrix3 R = Eigen::AngleAxisd(0.7, Vector3(0.2, 1, -0.4).normalized()).toRotationMatrix();
  EXPECT_TRUE(close(orientation_error(Eigen::Quaterniond(R), R), Vector3::Zero().eval(), 0, 1e-15));
  const Vector3 u = Vector3(1, -2, 3).normalized();
  for (const double theta : {1e-4, 0.3, 1.5, 3.0}) {
    const Eigen::Quaterniond R_d(Eigen::AngleAxisd(theta, u).toRotationMatrix() * R);  // turned in B
    const Vector3 e_o = orientation_error(R_d, R);
    EXPECT_TRUE(close(e_o, (2 * std::sin(theta / 2) * u).eval(), 0, 1e-14)) << theta;
    EXPECT_NEAR(orientation_error_angle(e_o), theta, 1e-12);
    // The quaternion's other sign is the same orientation.
    EXPECT_TRUE(close(orientation_error(Eigen::Quaterniond(-R_d.coeffs()), R), e_o, 0, 1e-15));
  }
  // Beyond pi the shorter rotation, about -u.
  const Eigen::Quaterniond far(Eigen::AngleAxisd(3.5, u).toRotationMatrix() * R);
  EXPECT_TRUE(close(orientation_error(far, R), (-2 * std::sin((2 * M_PI - 3.5) / 2) * u).eval(), 0, 1e-14));
  // Small errors are theta u to first order.
  const Eigen::Quaterniond near(Eigen::AngleAxisd(1e-6, u).toRotationMatrix() * R);
  EXPECT_TRUE(close(orientation_error(near, R), (1e-6 * u).eval(), 0, 1e-15));
}

// d/dt e_o = sgn(eta) (eta I - [eps]x) (omega_d - R_d R^T omega) with omega = rows 3..5 of J_BE qd,
// against central differences of e_o along random motions and the pose trajectory.
TEST(OrientationError, RateMatchesFiniteDifferencesAlongTheMotion) {
  test::RandomStates states(lwa4d(), 11);
  Kinematics kin;
  update_kinematics(lwa4d(), states.q(), kin);
  const ClosedCurveTrajectory curve(kin.p_BE, kin.R_BE, ClosedCurveParams{10.0, 0.05, 0.02, 0.6, Vector3(1, 1, 0)},
                                    Task::pose);
  const auto e_o = [&](const VectorN& q, double t) {
    Kinematics k;
    update_kinematics(lwa4d(), q, k);
    TaskSetpoint sp;
    curve.sample(t, sp);
    return orientation_error(sp.orientation, k.R_BE);
  };
  double largest = 0;
  for (int s = 0; s < 100; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    const double t = 0.1 * s;
    update_kinematics(lwa4d(), q, kin);
    TaskSetpoint sp;
    curve.sample(t, sp);
    const Eigen::Quaterniond error = (sp.orientation * Eigen::Quaterniond(kin.R_BE).conjugate()).normalized();
    const double sign = error.w() < 0 ? -1.0 : 1.0;
    const Vector3 omega = kin.J_BE.bottomRows(3) * qd;
    const Vector3 omega_d = sp.xd.tail<3>();
    const Vector3 rate =
        sign * (error.w() * Matrix3::Identity() - skew(error.vec())) * (omega_d - error.toRotationMatrix() * omega);
    constexpr double h = 1e-6;
    const Vector3 numeric = (e_o(q + h * qd, t + h) - e_o(q - h * qd, t - h)) / (2 * h);
    ASSERT_TRUE(close(numeric, rate, 1e-6, 1e-8)) << "state " << s;
    largest = std::max(largest, rate.norm());
  }
  EXPECT_GT(largest, 0.1);
}

// The paper's three simulations with the pose task (configs/pose_sim1..3.json: none,
// min_motion, manipulability) and the fourth subtask, run once for the claims below.
const nlohmann::json& pose_summary(const std::string& subtask) {
  static const std::map<std::string, std::string> config_of{
      {"none", "pose_sim1"}, {"min_motion", "pose_sim2"}, {"manipulability", "pose_sim3"}, {"joint_limits", "pose_sim1"}};
  static std::map<std::string, nlohmann::json> cache;
  auto it = cache.find(subtask);
  if (it == cache.end()) {
    const runtime::RunConfig config = runtime::load_run_config(
        test::source_path("configs/" + config_of.at(subtask) + ".json"), {"controller.subtask=" + subtask});
    it = cache.emplace(subtask, runtime::run_in_process(config, "")).first;
  }
  return it->second;
}

class PoseTask : public ::testing::TestWithParam<std::string> {};

// Measured: 0.061-0.068 mm and 0.0150-0.0161 deg for all four subtasks.
TEST_P(PoseTask, TracksWithinHalfAMillimetreAndATenthOfADegree) {
  const nlohmann::json& s = pose_summary(GetParam());
  EXPECT_EQ(s["task"], "pose");
  EXPECT_TRUE(s["safety"]["ok"].get<bool>()) << s["safety"];
  EXPECT_EQ(s["clamped_steps"], 0);
  for (int axis = 0; axis < 3; ++axis) EXPECT_LT(s["max_abs_error_mm"][axis].get<double>(), 0.5) << axis;
  EXPECT_LT(s["max_orientation_error_deg"].get<double>(), 0.1);
  // It did turn: a run that ignored the orientation would be 10 deg off.
  EXPECT_GT(s["max_orientation_error_deg"].get<double>(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Subtasks, PoseTask, ::testing::Values("none", "min_motion", "manipulability", "joint_limits"));

// The self-motion is one-dimensional now, and still does what each subtask asks.
TEST(PoseTask, TheSelfMotionFollowsEachSubtask) {
  const auto field = [](const std::string& subtask, const char* name) {
    return pose_summary(subtask)[name].get<double>();
  };
  EXPECT_LT(field("min_motion", "mean_qd_norm"), 0.99 * field("none", "mean_qd_norm"));
  EXPECT_GT(field("manipulability", "mean_manipulability"), field("min_motion", "mean_manipulability") + 5e-7);
  EXPECT_GT(field("manipulability", "min_manipulability"), field("min_motion", "min_manipulability") + 5e-6);
  for (const char* subtask : {"min_motion", "manipulability", "joint_limits"}) {
    EXPECT_LT(field(subtask, "final_eN_norm"), 1e-3 * field(subtask, "max_eN_norm")) << subtask;
  }
  // Left alone (none), the self-motion the trajectory started keeps going.
  EXPECT_GT(field("none", "final_eN_norm"), 1e-3);
}

}  // namespace
}  // namespace subtask
