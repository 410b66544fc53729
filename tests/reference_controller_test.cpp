// The controller against an independent implementation of Eq. 9 and Eq. 14
// (tests/reference_controller.hpp), term by term and in total, at seeded random states.
#include <iostream>

#include "reference_controller.hpp"
#include "subtask/subtask_controller.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

using test::close;
using test::lwa4d;

constexpr int kStates = 200;

// Not the paper's values on purpose: kp != kv and a K_N that is no multiple of I, so that a
// swapped gain or an unprojected K_N shows.
reference::Gains test_gains(const DampingParams& damping) {
  reference::Gains g;
  g.kp = 400.0;
  g.kv = 30.0;
  g.K_N = VectorN(7);
  g.K_N << 30, 60, 90, 120, 150, 45, 75;
  g.k_manipulability = 50.0;
  g.k_joint_limits = 2.0;
  g.coriolis = true;
  g.damping = damping;
  return g;
}

ControllerParams controller_params(const reference::Gains& g) {
  ControllerParams p;
  p.kp = g.kp;
  p.kv = g.kv;
  p.K_N = g.K_N;
  p.coriolis_compensation = g.coriolis;
  p.damping = g.damping;
  return p;
}

struct Counts {
  int damped = 0, undamped = 0;
};

// Runs kStates seeded states through both implementations; returns how many were damped.
Counts compare(const std::string& name, const reference::Gains& gains, unsigned seed) {
  reference::ReferenceController ref(lwa4d());
  const SubtaskGains subtask_gains{gains.k_manipulability, gains.k_joint_limits};
  SubtaskController controller(lwa4d(), controller_params(gains), make_subtask(name, subtask_gains));
  const std::unique_ptr<Subtask> subtask = make_subtask(name, subtask_gains);
  test::RandomStates states(lwa4d(), seed);
  Counts counts;
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd(0.5);
    const Vector3 x_d = ref.position(q) + 0.02 * Vector3(states.qd().head<3>());
    const Vector3 xd_d = 0.1 * Vector3(states.qd().head<3>());
    const Vector3 xdd_d = 0.5 * Vector3(states.qd().head<3>());

    const reference::Terms r = ref.update(name, gains, q, qd, x_d, xd_d, xdd_d);
    VectorN tau;
    ControllerStatus c;
    EXPECT_TRUE(controller.update(q, qd, TaskSetpoint{x_d, xd_d, xdd_d}, tau, c));
    (r.damped ? counts.damped : counts.undamped)++;
    const std::string where = name + " state " + std::to_string(s) + (r.damped ? " (damped)" : "");

    EXPECT_EQ(c.damped, r.damped) << where << ": sigma_min " << r.sigma_min;
    EXPECT_NEAR(c.sigma_min, r.sigma_min, 1e-12) << where;
    EXPECT_NEAR(c.manipulability, r.manipulability, 1e-12) << where;
    EXPECT_TRUE(close(c.e, VectorM(r.e), 1e-12, 1e-15)) << where << ": e";
    EXPECT_TRUE(close(c.ed, VectorM(r.ed), 1e-12, 1e-15)) << where << ": ed";

    // The subtask's own field, term by term.
    Kinematics kin;
    update_kinematics(lwa4d(), q, kin);
    update_velocity_kinematics(qd, kin);
    VectorN g, gdot;
    subtask->evaluate(SubtaskInput{lwa4d(), kin, q, qd, TaskRows{0, 3}}, g, gdot);
    if (name != "none") {
      EXPECT_TRUE(close(g, r.g, 1e-9, 1e-14)) << where << ": g";
      EXPECT_TRUE(close(gdot, r.gdot, 1e-7, 1e-12)) << where << ": gdot";
    }

    // Eq. 13 and 14: the null-space error and acceleration (the terms are printed on failure).
    EXPECT_TRUE(close(c.eN_dot, r.eN_dot, 1e-10, 1e-13)) << where << ": eN_dot";
    EXPECT_TRUE(close(c.thetaN_dd, r.thetaN_dd, 1e-8, 1e-11))
        << where << ": thetaN_dd\nP gdot " << r.P_gdot.transpose() << "\nJdot term "
        << r.jdot_term.transpose() << "\nK_N term " << r.kn_term.transpose();

    // Eq. 9 in torque: the main task's share, then the total.
    const VectorN task_torque = tau - r.N - r.M * c.thetaN_dd;
    EXPECT_TRUE(close(task_torque, VectorN(r.M * r.qdd_task), 1e-8, 1e-9)) << where << ": M J+ (...)";
    EXPECT_TRUE(close(tau, r.tau, 1e-8, 1e-9)) << where << ": tau";
    if (::testing::Test::HasFailure()) break;
  }
  return counts;
}

class AgainstTheReference : public ::testing::TestWithParam<std::string> {};

TEST_P(AgainstTheReference, EveryTermAgreesAtUndampedStates) {
  const Counts n = compare(GetParam(), test_gains(DampingParams{}), 11);
  std::cout << GetParam() << ": " << n.undamped << " undamped, " << n.damped << " damped states\n";
  EXPECT_GE(n.undamped, kStates - 2);
}

TEST_P(AgainstTheReference, EveryTermAgreesAtDampedAndUndampedStates) {
  // A threshold inside the random states' range of sigma_min, so that both kinds occur.
  const Counts n = compare(GetParam(), test_gains(DampingParams{0.12, 0.05}), 12);
  std::cout << GetParam() << ": " << n.undamped << " undamped, " << n.damped << " damped states\n";
  EXPECT_GE(n.damped, 40);
  EXPECT_GE(n.undamped, 40);
}

INSTANTIATE_TEST_SUITE_P(Subtasks, AgainstTheReference,
                         ::testing::Values("none", "min_motion", "manipulability", "joint_limits"));

TEST(TheReference, JacobianAndItsRateMatchFiniteDifferences) {
  // The reference's own kinematics, checked the same way the core's are.
  reference::ReferenceController ref(lwa4d());
  test::RandomStates states(lwa4d(), 5);
  const double h = 1e-6;
  for (int s = 0; s < 20; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    Eigen::MatrixXd numeric(3, 7);
    for (int k = 0; k < 7; ++k) {
      VectorN dq = VectorN::Zero(7);
      dq[k] = h;
      numeric.col(k) = (ref.position(q + dq) - ref.position(q - dq)) / (2 * h);
    }
    ASSERT_TRUE(close(ref.jacobian(q), numeric, 1e-8, 1e-10)) << s;
    const Eigen::MatrixXd Jdot = (ref.jacobian(q + h * qd) - ref.jacobian(q - h * qd)) / (2 * h);
    ASSERT_TRUE(close(ref.jacobian_dot(q, qd), Jdot, 1e-7, 1e-10)) << s;
  }
}

}  // namespace
}  // namespace subtask
