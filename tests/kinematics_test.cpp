#include <Eigen/LU>
#include <cmath>

#include "subtask/kinematics.hpp"
#include "subtask/manipulability.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

using test::close;
using test::lwa4d;

constexpr int kStates = 100;
constexpr double kStep = 1e-6;  // central-difference step [rad]
// Central differences carry roundoff of about eps * |value| / kStep ~ 1e-10: the absolute floor.
constexpr double kFdAbs = 1e-9;

VectorN degrees(std::initializer_list<double> values) {
  VectorN q(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) q[i++] = v * M_PI / 180.0;
  return q;
}

Kinematics at(const VectorN& q) {
  Kinematics kin;
  update_kinematics(lwa4d(), q, kin);
  return kin;
}

Kinematics at(const VectorN& q, const VectorN& qd) {
  Kinematics kin = at(q);
  update_velocity_kinematics(qd, kin);
  return kin;
}

TEST(ForwardKinematics, FlangeAtZeroIsStraightUp) {
  EXPECT_TRUE(close(at(VectorN::Zero(7)).p_BE, Vector3(0, 0, 0.9734), 0, 1e-4));
}

TEST(ForwardKinematics, FlangeAtPaperStartPose) {
  EXPECT_TRUE(close(at(degrees({0, -25, 0, -35, 0, 0, 0})).p_BE, Vector3(-0.4897, 0, 0.7400), 0,
                    1e-4));
}

TEST(ForwardKinematics, WristCentreAtPaperStartPose) {
  // The wrist centre is the origin of joint 6's frame.
  EXPECT_TRUE(close(at(degrees({0, -25, 0, -35, 0, 0, 0})).o_B[5], Vector3(-0.4183, 0, 0.6988), 0,
                    1e-4));
}

TEST(Jacobian, MatchesFiniteDifferencesOfForwardKinematics) {
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const Kinematics kin = at(q);
    Matrix6N numeric(6, 7);
    for (int k = 0; k < 7; ++k) {
      VectorN dq = VectorN::Zero(7);
      dq[k] = kStep;
      const Kinematics plus = at(q + dq);
      const Kinematics minus = at(q - dq);
      numeric.col(k).head<3>() = (plus.p_BE - minus.p_BE) / (2 * kStep);
      // Angular velocity from dR R^T (skew-symmetric to first order).
      const Matrix3 W = (plus.R_BE - minus.R_BE) / (2 * kStep) * kin.R_BE.transpose();
      numeric.col(k).tail<3>() << W(2, 1), W(0, 2), W(1, 0);
    }
    ASSERT_TRUE(close(kin.J_BE, numeric, 1e-6, kFdAbs)) << "state " << s;
  }
}

TEST(JacobianDerivative, MatchesFiniteDifferencesOfJacobianAlongQd) {
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    const Kinematics kin = at(q, qd);
    const Matrix6N numeric = (at(q + kStep * qd).J_BE - at(q - kStep * qd).J_BE) / (2 * kStep);
    ASSERT_TRUE(close(kin.Jdot_BE, numeric, 1e-6, kFdAbs)) << "state " << s;
    ASSERT_TRUE(close(kin.Jdot_qd, (numeric * qd).eval(), 1e-6, kFdAbs)) << "state " << s;
  }
}

TEST(JacobianHessian, MatchesFiniteDifferencesOfJacobian) {
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    const Kinematics kin = at(q, qd);
    JacobianHessian hessian;
    update_jacobian_hessian(kin, true, hessian);
    for (int k = 0; k < 7; ++k) {
      VectorN dq = VectorN::Zero(7);
      dq[k] = kStep;
      const Matrix6N numeric = (at(q + dq).J_BE - at(q - dq).J_BE) / (2 * kStep);
      ASSERT_TRUE(close(hessian.dJ_dq[static_cast<std::size_t>(k)], numeric, 1e-6, kFdAbs))
          << "state " << s << " k " << k;
    }
    // Its time derivative: dJ/dq_k differenced along qd.
    JacobianHessian plus;
    JacobianHessian minus;
    update_jacobian_hessian(at(q + kStep * qd), false, plus);
    update_jacobian_hessian(at(q - kStep * qd), false, minus);
    for (std::size_t k = 0; k < 7; ++k) {
      const Matrix6N numeric = (plus.dJ_dq[k] - minus.dJ_dq[k]) / (2 * kStep);
      ASSERT_TRUE(close(hessian.dJ_dq_dot[k], numeric, 1e-6, kFdAbs)) << "state " << s << " k " << k;
    }
  }
}

// det(J J^T) of the given rows, evaluated directly.
double manipulability_det(const VectorN& q, TaskRows rows) {
  const Kinematics kin = at(q);
  const auto J = kin.J_BE.middleRows(rows.first, rows.count);
  return (J * J.transpose()).determinant();
}

Manipulability manipulability(const VectorN& q, const VectorN& qd, TaskRows rows) {
  const Kinematics kin = at(q, qd);
  JacobianHessian hessian;
  update_jacobian_hessian(kin, true, hessian);
  Manipulability out;
  compute_manipulability(kin, hessian, rows, true, out);
  return out;
}

class ManipulabilityRows : public ::testing::TestWithParam<TaskRows> {};

TEST_P(ManipulabilityRows, GradientMatchesFiniteDifferencesOfDeterminant) {
  const TaskRows rows = GetParam();
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const Manipulability m = manipulability(q, states.qd(), rows);
    ASSERT_TRUE(m.valid);
    ASSERT_NEAR(m.det, manipulability_det(q, rows), 1e-12 * std::abs(m.det) + 1e-18);
    ASSERT_NEAR(m.measure * m.measure, m.det, 1e-12 * m.det + 1e-18);
    VectorN numeric(7);
    for (int k = 0; k < 7; ++k) {
      VectorN dq = VectorN::Zero(7);
      dq[k] = kStep;
      numeric[k] =
          (manipulability_det(q + dq, rows) - manipulability_det(q - dq, rows)) / (2 * kStep);
    }
    ASSERT_TRUE(close(m.gradient, numeric, 1e-6, 1e-14)) << "state " << s;
  }
}

TEST_P(ManipulabilityRows, GradientRateMatchesFiniteDifferencesAlongQd) {
  const TaskRows rows = GetParam();
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    const Manipulability m = manipulability(q, qd, rows);
    const VectorN numeric = (manipulability(q + kStep * qd, qd, rows).gradient -
                             manipulability(q - kStep * qd, qd, rows).gradient) /
                            (2 * kStep);
    ASSERT_TRUE(close(m.gradient_dot, numeric, 1e-6, 1e-14)) << "state " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(PositionAndPose, ManipulabilityRows,
                         ::testing::Values(TaskRows{0, 3}, TaskRows{0, 6}));

TEST(Manipulability, VanishesWithItsGradientAtTheStretchedArm) {
  // q = 0: the arm points straight up and J_p loses rank (no vertical motion); roundoff leaves
  // J J^T barely positive, so the value and gradient are tiny but finite.
  const Manipulability m = manipulability(VectorN::Zero(7), VectorN::Zero(7), TaskRows{0, 3});
  EXPECT_LT(m.det, 1e-20);
  EXPECT_TRUE(m.gradient.allFinite() && m.gradient_dot.allFinite());
  EXPECT_LT(m.gradient.norm(), 1e-20);
}

TEST(Manipulability, ExactlySingularRowsAreReportedInvalidWithZeroGradient) {
  // The full pose at q = 0: joints 1, 3, 5 and 7 share one axis, J J^T (6 x 6) is singular.
  const Manipulability m = manipulability(VectorN::Zero(7), VectorN::Constant(7, 0.3), TaskRows{0, 6});
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(m.det, 0.0);
  EXPECT_EQ(m.gradient, VectorN::Zero(7));
  EXPECT_EQ(m.gradient_dot, VectorN::Zero(7));
}

}  // namespace
}  // namespace subtask
