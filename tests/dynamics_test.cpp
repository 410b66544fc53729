#include <Eigen/Cholesky>

#include "subtask/dynamics.hpp"
#include "subtask/simbody/simbody_arm.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

using test::close;
using test::lwa4d;

constexpr int kStates = 100;

struct CoreDynamics {
  Kinematics kin;
  Dynamics dyn;
  MatrixN M;
  VectorN G, Cqd;

  CoreDynamics(const VectorN& q, const VectorN& qd, const RobotModel& model = lwa4d()) {
    update_kinematics(model, q, kin);
    update_velocity_kinematics(qd, kin);
    dyn.update(model, kin);
    dyn.mass_matrix(kin, M);
    dyn.gravity_torques(kin, model.gravity_B, G);
    dyn.coriolis_torques(kin, Cqd);
  }
};

TEST(MassMatrix, IsSymmetricPositiveDefinite) {
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const CoreDynamics d(states.q(), states.qd());
    ASSERT_TRUE(close(d.M, d.M.transpose().eval(), 1e-14));
    ASSERT_EQ(Eigen::LLT<MatrixN>(d.M).info(), Eigen::Success) << "state " << s;
  }
}

TEST(CoriolisTorques, AreQuadraticInVelocity) {
  test::RandomStates states(lwa4d());
  const VectorN q = states.q();
  const VectorN qd = states.qd();
  EXPECT_TRUE(close(CoreDynamics(q, 2.0 * qd).Cqd, (4.0 * CoreDynamics(q, qd).Cqd).eval(), 1e-12));
  EXPECT_TRUE(close(CoreDynamics(q, VectorN::Zero(7)).Cqd, VectorN::Zero(7).eval(), 0, 1e-15));
}

TEST(GravityTorques, AreTheGradientOfPotentialEnergy) {
  // V(q) = -sum m_i g . p_C,i; G = dV/dq.
  const auto potential = [](const VectorN& q) {
    Kinematics kin;
    update_kinematics(lwa4d(), q, kin);
    double V = 0.0;
    for (int i = 0; i < 7; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const BodyInertia& b = lwa4d().joint(i).body;
      V -= b.mass * lwa4d().gravity_B.dot(kin.o_B[k] + kin.R_BJ[k] * b.p_JC);
    }
    return V;
  };
  test::RandomStates states(lwa4d());
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    VectorN numeric(7);
    for (int k = 0; k < 7; ++k) {
      VectorN dq = VectorN::Zero(7);
      dq[k] = 1e-6;
      numeric[k] = (potential(q + dq) - potential(q - dq)) / 2e-6;
    }
    ASSERT_TRUE(close(CoreDynamics(q, VectorN::Zero(7)).G, numeric, 1e-7, 1e-8)) << "state " << s;
  }
}

// The core against Simbody's own multibody model of the same arm, for each arm.
class AgainstSimbody : public ::testing::TestWithParam<std::string> {
 protected:
  const RobotModel& model = test::arm(GetParam());
  simbody::SimbodyArm simbody{model};
  test::RandomStates states{model, 7};
};

TEST_P(AgainstSimbody, MassMatrixAgrees) {
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    ASSERT_TRUE(close(CoreDynamics(q, VectorN::Zero(7), model).M, simbody.mass_matrix(q), 1e-9))
        << "state " << s;
  }
}

TEST_P(AgainstSimbody, GravityTorquesAgree) {
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    ASSERT_TRUE(close(CoreDynamics(q, VectorN::Zero(7), model).G, simbody.gravity_torques(q), 1e-9, 1e-12))
        << "state " << s;
  }
}

TEST_P(AgainstSimbody, CoriolisTorquesAgree) {
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    ASSERT_TRUE(close(CoreDynamics(q, qd, model).Cqd, simbody.coriolis_torques(q, qd), 1e-9, 1e-12))
        << "state " << s;
  }
}

TEST_P(AgainstSimbody, InverseDynamicsEqualsSimbodysMassMatrixCoriolisAndGravity) {
  // The core's Newton-Euler pass against tau = M qdd + C qd + G, each from Simbody.
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    const VectorN qdd = states.qd(5.0);
    CoreDynamics d(q, qd, model);
    VectorN tau;
    d.dyn.inverse_dynamics(d.kin, qdd, model.gravity_B, tau);
    const VectorN expected =
        simbody.mass_matrix(q) * qdd + simbody.coriolis_torques(q, qd) + simbody.gravity_torques(q);
    ASSERT_TRUE(close(tau, expected, 1e-9)) << "state " << s;
  }
}

TEST_P(AgainstSimbody, EndEffectorPositionJacobianAndBiasAgree) {
  for (int s = 0; s < kStates; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    const CoreDynamics d(q, qd, model);
    ASSERT_TRUE(close(d.kin.p_BE, simbody.end_effector_position(q), 1e-9, 1e-12));
    ASSERT_TRUE(close(d.kin.J_BE.topRows<3>().eval(), simbody.end_effector_jacobian(q), 1e-9, 1e-12))
        << "state " << s;
    ASSERT_TRUE(close(d.kin.Jdot_qd.head<3>().eval(), simbody.end_effector_bias(q, qd), 1e-9, 1e-12))
        << "state " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, AgainstSimbody, ::testing::Values("lwa4d", "panda"));

}  // namespace
}  // namespace subtask
