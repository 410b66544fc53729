#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>

#include "subtask/pseudo_inverse.hpp"
#include "subtask/subtask_controller.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

using test::close;
using test::lwa4d;

constexpr int kStates = 100;
constexpr double kStep = 1e-6;
constexpr double kFdAbs = 1e-9;

struct TaskJacobians {
  MatrixMN J, Jdot;
};

// The rows of J_BE and Jdot_BE of a task (the position's 3 unless said).
TaskJacobians task_jacobians(const VectorN& q, const VectorN& qd, Task task = Task::position) {
  Kinematics kin;
  update_kinematics(lwa4d(), q, kin);
  update_velocity_kinematics(qd, kin);
  const int m = task_rows(task).count;
  return {kin.J_BE.topRows(m), kin.Jdot_BE.topRows(m)};
}

MatrixNM pinv(const MatrixMN& J) {
  PseudoInverse p;
  compute_pseudo_inverse(J, DampingParams{}, p);
  return p.J_pinv;
}

// |A B| ~ 0 to roundoff: relative to the size of the factors, which grows like 1/sigma_min.
template <typename A, typename B>
::testing::AssertionResult product_vanishes(const A& a, const B& b, double rel = 1e-12) {
  const auto product = (a * b).eval();
  const double scale = a.cwiseAbs().maxCoeff() * b.cwiseAbs().maxCoeff();
  return close(product, decltype(product)::Zero(product.rows(), product.cols()).eval(), 0,
               rel * std::max(scale, 1.0));
}

TEST(PseudoInverse, SatisfiesThePenroseConditionsAndTheProjectorIdentities) {
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const TaskJacobians t = task_jacobians(states.q(), states.qd());
    const MatrixMN& J = t.J;
    const MatrixNM Jp = pinv(J);
    const MatrixN P = MatrixN::Identity(7, 7) - Jp * J;
    ASSERT_TRUE(close((J * Jp * J).eval(), J, 1e-10, 1e-12));               // Eq. 6
    ASSERT_TRUE(close((Jp * J * Jp).eval(), Jp, 1e-10, 1e-12));
    ASSERT_TRUE(close((Jp * J).transpose().eval(), (Jp * J).eval(), 0, 1e-12));
    // Eq. 7, to roundoff relative to the factors (as product_vanishes(); clang's contractions
    // give 1.1e-12 where g++ gives less)
    const double roundoff = 1e-12 * std::max(1.0, J.cwiseAbs().maxCoeff() * Jp.cwiseAbs().maxCoeff());
    ASSERT_TRUE(close((J * Jp).eval(), MatrixM::Identity(3, 3).eval(), 0, roundoff));
    ASSERT_TRUE(product_vanishes(J, P));                                            // Eq. 15
    ASSERT_TRUE(close(P.transpose().eval(), P, 0, 1e-12));                          // Eq. 23
    ASSERT_TRUE(close((P * P).eval(), P, 0, 1e-12));                                // Eq. 24
    ASSERT_TRUE(product_vanishes(P, Jp));                                           // Eq. 25
  }
}

TEST(PseudoInverse, DerivativeMatchesFiniteDifferencesAndTheControllersIdentity) {
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    const TaskJacobians t = task_jacobians(q, qd);
    MatrixNM Jdot_pinv;
    pseudo_inverse_derivative(t.J, t.Jdot, Jdot_pinv);
    const MatrixNM numeric =
        (pinv(task_jacobians(q + kStep * qd, qd).J) - pinv(task_jacobians(q - kStep * qd, qd).J)) /
        (2 * kStep);
    ASSERT_TRUE(close(Jdot_pinv, numeric, 1e-6, kFdAbs)) << "state " << s;

    const MatrixNM Jp = pinv(t.J);
    const MatrixNM paper = Jp * t.Jdot * Jp + Jdot_pinv;
    // Eq. 16: the term is in the null space.
    ASSERT_TRUE(product_vanishes(t.J, paper, 1e-10));
    // The identity the controller uses: J+ Jdot J+ + Jdot+ = (I - J+ J) Jdot^T (J J^T)^-1.
    const MatrixNM identity = (MatrixN::Identity(7, 7) - Jp * t.J) * t.Jdot.transpose() *
                              (t.J * t.J.transpose()).inverse();
    ASSERT_TRUE(close(identity, paper, 1e-10, 1e-12)) << "state " << s;
  }
}

TEST(PseudoInverse, IsDampedAndFiniteAtASingularity) {
  // q = 0: the stretched arm cannot move its flange vertically.
  const TaskJacobians t = task_jacobians(VectorN::Zero(7), VectorN::Zero(7));
  PseudoInverse p;
  compute_pseudo_inverse(t.J, DampingParams{}, p);
  EXPECT_TRUE(p.damped);
  EXPECT_LT(p.sigma_min, 1e-12);
  EXPECT_NEAR(p.lambda, DampingParams{}.lambda_max, 1e-12);
  EXPECT_TRUE(p.J_pinv.allFinite());
}

TEST(PseudoInverse, DampingIsContinuousAtTheThreshold) {
  const TaskJacobians t = task_jacobians(test::RandomStates(lwa4d()).q(), VectorN::Zero(7));
  PseudoInverse undamped;
  compute_pseudo_inverse(t.J, DampingParams{}, undamped);
  ASSERT_FALSE(undamped.damped);
  // At the threshold itself J# is still J+ (damped only strictly below it).
  PseudoInverse at;
  compute_pseudo_inverse(t.J, DampingParams{undamped.sigma_min, 1e-2}, at);
  EXPECT_FALSE(at.damped);
  EXPECT_EQ(at.lambda, 0.0);
  EXPECT_EQ(at.J_pinv, undamped.J_pinv);
  // Just above it, the damped inverse differs from J+ by O(lambda^2) only.
  PseudoInverse damped;
  compute_pseudo_inverse(t.J, DampingParams{undamped.sigma_min * (1 + 1e-9), 1e-2}, damped);
  EXPECT_TRUE(damped.damped);
  EXPECT_LT(damped.lambda, 1e-2 * std::sqrt(2.1e-9));
  EXPECT_TRUE(close(damped.J_pinv, undamped.J_pinv, 1e-9));
}

TEST(PseudoInverse, DampedLeastSquaresFollowsItsFormulaBetweenTheEnds) {
  // lambda^2 = (1 - (sigma_min / threshold)^2) lambda_max^2, and J# = V diag(s / (s^2 + lambda^2)) U^T.
  test::RandomStates states(lwa4d(), 9);
  int checked = 0;
  for (int s = 0; s < 20; ++s) {
    const TaskJacobians t = task_jacobians(states.q(), VectorN::Zero(7));
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(t.J), Eigen::ComputeThinU | Eigen::ComputeThinV);
    const double sigma_min = svd.singularValues()[2];
    for (double ratio : {0.05, 0.3, 0.5, 0.7, 0.9, 0.99}) {
      const DampingParams params{sigma_min / ratio, 0.03};
      PseudoInverse p;
      compute_pseudo_inverse(t.J, params, p);
      const double lambda = 0.03 * std::sqrt(1 - ratio * ratio);
      ASSERT_TRUE(p.damped) << ratio;
      ASSERT_NEAR(p.sigma_min, sigma_min, 1e-12);
      ASSERT_NEAR(p.lambda, lambda, 1e-12) << "sigma_min / threshold = " << ratio;
      const Eigen::ArrayXd sv = svd.singularValues().array();
      const Eigen::MatrixXd expected =
          svd.matrixV() * (sv / (sv.square() + lambda * lambda)).matrix().asDiagonal() * svd.matrixU().transpose();
      ASSERT_TRUE(close(Eigen::MatrixXd(p.J_pinv), expected, 1e-10)) << "ratio " << ratio;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 120);
}

// f for each subtask, to difference: g = grad f.
double objective(const std::string& name, const VectorN& q, const SubtaskGains& gains) {
  if (name == "manipulability") {
    const MatrixMN J = task_jacobians(q, VectorN::Zero(7)).J;
    return gains.manipulability * (J * J.transpose()).determinant();
  }
  double f = 0.0;  // joint_limits
  for (int i = 0; i < 7; ++i) {
    const JointLimits& l = lwa4d().joint(i).limits;
    const double d = (q[i] - 0.5 * (l.lower + l.upper)) / (l.upper - l.lower);
    f -= gains.joint_limits / 14.0 * d * d;
  }
  return f;
}

void evaluate(Subtask& subtask, const VectorN& q, const VectorN& qd, VectorN& g, VectorN& gdot) {
  Kinematics kin;
  update_kinematics(lwa4d(), q, kin);
  update_velocity_kinematics(qd, kin);
  subtask.evaluate(SubtaskInput{lwa4d(), kin, q, qd, TaskRows{0, 3}}, g, gdot);
}

class GradientSubtasks : public ::testing::TestWithParam<std::string> {};

TEST_P(GradientSubtasks, GradientAndRateMatchFiniteDifferencesOfTheObjective) {
  const SubtaskGains gains;
  const std::unique_ptr<Subtask> subtask = make_subtask(GetParam(), gains);
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    VectorN g, gdot, g_plus, g_minus, unused;
    evaluate(*subtask, q, qd, g, gdot);
    VectorN numeric(7);
    for (int k = 0; k < 7; ++k) {
      VectorN dq = VectorN::Zero(7);
      dq[k] = kStep;
      numeric[k] = (objective(GetParam(), q + dq, gains) - objective(GetParam(), q - dq, gains)) /
                   (2 * kStep);
    }
    ASSERT_TRUE(close(g, numeric, 1e-6, kFdAbs)) << "state " << s;
    evaluate(*subtask, q + kStep * qd, qd, g_plus, unused);
    evaluate(*subtask, q - kStep * qd, qd, g_minus, unused);
    ASSERT_TRUE(close(gdot, ((g_plus - g_minus) / (2 * kStep)).eval(), 1e-6, kFdAbs))
        << "state " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Subtasks, GradientSubtasks,
                         ::testing::Values("manipulability", "joint_limits"));

class EverySubtask : public ::testing::TestWithParam<std::string> {};

// One update towards a fixed moving setpoint; the status, or a failure if the update refused.
// A set point for either task: the position task takes the first three rows of xd and xdd.
TaskSetpoint setpoint() {
  TaskSetpoint sp{Vector3(-0.4, 0.1, 0.6), VectorM(6), VectorM(6),
                  Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Vector3(1, -2, 0.5).normalized()))};
  sp.xd << 0.01, 0, 0, 0.1, -0.2, 0.05;
  sp.xdd << 0, 0.1, 0, -0.3, 0.2, 0.4;
  return sp;
}
const TaskSetpoint kSetpoint = setpoint();
constexpr Task kTasks[] = {Task::position, Task::pose};

ControllerStatus update(SubtaskController& controller, const VectorN& q, const VectorN& qd, VectorN& tau) {
  ControllerStatus status;
  EXPECT_TRUE(controller.update(q, qd, kSetpoint, tau, status));
  return status;
}

// With either law (the exact one changes only the null-space acceleration, so the main task's
// closed loop, Eq. 12, is the paper's), and either task.
TEST_P(EverySubtask, NullSpaceAccelerationLiesInTheNullSpace) {
  for (const auto& [law, task] : {std::pair{NullSpaceLaw::paper, Task::position}, {NullSpaceLaw::exact, Task::position},
                                  {NullSpaceLaw::paper, Task::pose}, {NullSpaceLaw::exact, Task::pose}}) {
    ControllerParams params;
    params.null_space_law = law;
    params.task = task;
    const int m = task_rows(task).count;
    SubtaskController controller(lwa4d(), params, make_subtask(GetParam(), {}));
    test::RandomStates states(lwa4d());
    int checked = 0;
    for (int s = 0; s < kStates; ++s) {
      const VectorN q = states.q();
      const VectorN qd = states.qd();
      VectorN tau;
      const ControllerStatus status = update(controller, q, qd, tau);
      if (status.damped) continue;
      ++checked;
      const MatrixMN J = task_jacobians(q, qd, task).J;
      ASSERT_TRUE(close((J * status.thetaN_dd).eval(), VectorM::Zero(m).eval(), 0, 1e-10))
          << "state " << s;                                                        // Eq. 15-17
      ASSERT_TRUE(close((J * status.eN_dot).eval(), VectorM::Zero(m).eval(), 0, 1e-10));
    }
    EXPECT_GT(checked, 90);
  }
}

// qdd [rad/s^2] of an arm whose dynamics are the model's (M qdd + C qd + G = tau).
VectorN model_acceleration(const VectorN& q, const VectorN& qd, const VectorN& tau) {
  Kinematics kin;
  update_kinematics(lwa4d(), q, kin);
  update_velocity_kinematics(qd, kin);
  Dynamics dyn;
  dyn.update(lwa4d(), kin);
  MatrixN M;
  VectorN G, Cqd;
  dyn.mass_matrix(kin, M);
  dyn.gravity_torques(kin, lwa4d().gravity_B, G);
  dyn.coriolis_torques(kin, Cqd);
  return M.lu().solve(tau - G - Cqd);
}

TEST_P(EverySubtask, MainTaskAccelerationIsExactWithTheModelsDynamics) {
  // Eq. 10-12: with N = G + C qd and plant = model, J qdd + Jdot qd = xdd_d + kv ed + kp e, with
  // e and ed as each task defines them.
  for (const Task task : kTasks) {
    ControllerParams params;
    params.kp = 400.0;  // kp != kv, so that a swapped gain shows
    params.kv = 30.0;
    params.coriolis_compensation = true;
    params.task = task;
    const int m = task_rows(task).count;
    SubtaskController controller(lwa4d(), params, make_subtask(GetParam(), {}));
    test::RandomStates states(lwa4d(), 3);
    int checked = 0;
    for (int s = 0; s < kStates; ++s) {
      const VectorN q = states.q();
      const VectorN qd = states.qd();
      VectorN tau;
      const ControllerStatus status = update(controller, q, qd, tau);
      if (status.damped) continue;
      ++checked;
      ASSERT_EQ(status.e.size(), m);
      const TaskJacobians t = task_jacobians(q, qd, task);
      const VectorM xdd = t.J * model_acceleration(q, qd, tau) + t.Jdot * qd;
      const VectorM ed = kSetpoint.xd.head(m) - t.J * qd;
      Kinematics kin;
      update_kinematics(lwa4d(), q, kin);
      VectorM e(m);
      e.head<3>() = kSetpoint.x - kin.p_BE;
      if (task == Task::pose) e.tail<3>() = orientation_error(kSetpoint.orientation, kin.R_BE);
      ASSERT_TRUE(close(status.e, e, 0, 1e-15));
      ASSERT_TRUE(close(status.ed, ed, 0, 1e-15));
      const VectorM commanded = kSetpoint.xdd.head(m) + params.kv * ed + params.kp * e;
      ASSERT_TRUE(close(xdd, commanded, 1e-9, 1e-10)) << "state " << s << ", task " << task_name(task);
    }
    EXPECT_GT(checked, 90) << task_name(task);
  }
}

INSTANTIATE_TEST_SUITE_P(Subtasks, EverySubtask,
                         ::testing::Values("none", "min_motion", "manipulability", "joint_limits"));

// The null-space error's rate along the closed loop (plant = model, N = G + C qd), by central
// differences of the eN_dot the controller reports: d/dt eN_dot at (q, qd) moving with qd and
// the qdd its torque gives. docs/null_space_law.md: P d/dt eN_dot = -K_N eN_dot + r, with the
// residual r = P Jdot+ J qd for the paper's law and r = 0 for the exact law.
class NullSpaceLaws : public ::testing::TestWithParam<std::string> {};

TEST_P(NullSpaceLaws, NullSpaceErrorRateIsTheDesignedOneUpToTheDroppedTerm) {
  for (const auto& [law, task] : {std::pair{NullSpaceLaw::paper, Task::position}, {NullSpaceLaw::exact, Task::position},
                                  {NullSpaceLaw::paper, Task::pose}, {NullSpaceLaw::exact, Task::pose}}) {
    ControllerParams params;
    params.coriolis_compensation = true;
    params.null_space_law = law;
    params.task = task;
    SubtaskController controller(lwa4d(), params, make_subtask(GetParam(), {}));
    test::RandomStates states(lwa4d(), 5);
    int checked = 0;
    double largest_residual = 0.0;
    for (int s = 0; s < kStates; ++s) {
      const VectorN q = states.q();
      const VectorN qd = states.qd();
      VectorN tau;
      const ControllerStatus status = update(controller, q, qd, tau);
      if (status.damped) continue;
      ++checked;
      const VectorN qdd = model_acceleration(q, qd, tau);
      constexpr double h = 1e-6;
      VectorN unused;
      const VectorN rate = (update(controller, q + h * qd, qd + h * qdd, unused).eN_dot -
                            update(controller, q - h * qd, qd - h * qdd, unused).eN_dot) / (2 * h);
      const MatrixMN J = task_jacobians(q, qd, task).J;
      const MatrixNM Jp = pinv(J);
      const MatrixN P = MatrixN::Identity(7, 7) - Jp * J;
      // Jdot+ by differences too, independent of the controller's identity for it.
      const MatrixNM Jdot_pinv =
          (pinv(task_jacobians(q + h * qd, qd, task).J) - pinv(task_jacobians(q - h * qd, qd, task).J)) / (2 * h);
      const VectorN dropped = P * Jdot_pinv * J * qd;
      const VectorN residual = P * rate + kPaperNullSpaceGain * status.eN_dot;
      const VectorN expected = law == NullSpaceLaw::paper ? dropped : VectorN::Zero(7).eval();
      const double scale = std::max({1.0, rate.norm(), kPaperNullSpaceGain * status.eN_dot.norm()});
      ASSERT_TRUE(close(residual, expected, 0, 1e-6 * scale))
          << "state " << s << ", law " << null_space_law_name(law) << ", task " << task_name(task);
      largest_residual = std::max(largest_residual, dropped.norm());
    }
    EXPECT_GT(checked, 90);
    EXPECT_GT(largest_residual, 1e-3) << "the dropped term was never large enough to tell the laws apart";
  }
}

INSTANTIATE_TEST_SUITE_P(Subtasks, NullSpaceLaws, ::testing::Values("min_motion", "manipulability", "joint_limits"));

TEST(SubtaskController, StaysFiniteAtASingularityAndSaysItDamped) {
  SubtaskController controller(lwa4d(), ControllerParams{}, make_subtask("manipulability", {}));
  VectorN tau;
  ControllerStatus status;
  ASSERT_TRUE(controller.update(VectorN::Zero(7), VectorN::Zero(7),
                                TaskSetpoint{Vector3(0.01, 0, 0.96), Vector3::Zero(), Vector3::Zero()},
                                tau, status));
  EXPECT_TRUE(status.damped);
  EXPECT_LT(status.sigma_min, 1e-9);
  EXPECT_TRUE(tau.allFinite());
}

TEST(SubtaskController, RefusesNonFiniteInputWithZeroTorque) {
  SubtaskController controller(lwa4d(), ControllerParams{}, make_subtask("none", {}));
  VectorN q = VectorN::Zero(7);
  q[3] = std::numeric_limits<double>::quiet_NaN();
  VectorN tau;
  ControllerStatus status;
  EXPECT_FALSE(controller.update(q, VectorN::Zero(7),
                                 TaskSetpoint{Vector3::Zero(), Vector3::Zero(), Vector3::Zero()}, tau,
                                 status));
  EXPECT_EQ(tau, VectorN::Zero(7));
  // The pose task refuses a set point without its angular rows, or without an orientation.
  ControllerParams pose;
  pose.task = Task::pose;
  SubtaskController pose_controller(lwa4d(), pose, make_subtask("none", {}));
  TaskSetpoint sp = kSetpoint;
  EXPECT_TRUE(pose_controller.update(VectorN::Zero(7), VectorN::Zero(7), sp, tau, status));
  sp.xd.conservativeResize(3);
  EXPECT_FALSE(pose_controller.update(VectorN::Zero(7), VectorN::Zero(7), sp, tau, status));
  sp = kSetpoint;
  sp.orientation.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(pose_controller.update(VectorN::Zero(7), VectorN::Zero(7), sp, tau, status));
  sp.orientation.coeffs().setZero();
  EXPECT_FALSE(pose_controller.update(VectorN::Zero(7), VectorN::Zero(7), sp, tau, status));
  EXPECT_EQ(tau, VectorN::Zero(7));
}

TEST(SubtaskFactory, KnowsItsNamesAndRefusesOthers) {
  EXPECT_EQ(subtask_names(), std::vector<std::string>({"none", "min_motion", "manipulability", "joint_limits"}));
  for (const SubtaskEntry& e : subtask_registry()) {
    EXPECT_EQ(make_subtask(e.name, {})->name(), e.name);
    EXPECT_GT(std::string(e.description).size(), 10u) << e.name;
  }
  EXPECT_EQ(subtask_name_list(), "none, min_motion, manipulability, joint_limits");
  EXPECT_EQ(make_subtask("obstacles", {}), nullptr);
}

}  // namespace
}  // namespace subtask
