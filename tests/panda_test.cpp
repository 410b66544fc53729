// The second arm, robots/panda.urdf, against what was published about it: its forward
// kinematics against Franka's modified Denavit-Hartenberg table, computed here independently of
// the URDF, and its gravity torques against Gaz et al.'s identified model (the URDF carries their
// retrieved feasible parameters, which reproduce that model's gravity closely).
#include <cmath>

#include "subtask/dynamics.hpp"
#include "subtask/kinematics.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

using test::close;
using test::panda;

// Franka's table (Craig's convention): T_(i-1,i) = Rot_x(alpha_(i-1)) Trans_x(a_(i-1)) Rot_z(q_i)
// Trans_z(d_i); i = 8 is the flange (q_8 = 0).
Eigen::Isometry3d franka_dh(const VectorN& q) {
  const double a[8] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0};
  const double d[8] = {0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107};
  const double alpha[8] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2, 0};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 8; ++i) {
    T = T * Eigen::AngleAxisd(alpha[i], Vector3::UnitX()) * Eigen::Translation3d(a[i], 0, 0) *
        Eigen::AngleAxisd(i < 7 ? q[i] : 0.0, Vector3::UnitZ()) * Eigen::Translation3d(0, 0, d[i]);
  }
  return T;
}

TEST(Panda, ForwardKinematicsIsFrankasDenavitHartenbergTable) {
  test::RandomStates states(panda());
  Kinematics kin;
  for (int s = 0; s < 100; ++s) {
    const VectorN q = states.q();
    update_kinematics(panda(), q, kin);
    const Eigen::Isometry3d T = franka_dh(q);
    ASSERT_TRUE(close(kin.p_BE, T.translation().eval(), 0, 1e-12)) << "state " << s;
    ASSERT_TRUE(close(kin.R_BE, T.rotation().eval(), 0, 1e-12)) << "state " << s;
  }
  // The URDF header's check values: q = 0, and Franka's "ready" pose.
  update_kinematics(panda(), VectorN::Zero(7), kin);
  EXPECT_TRUE(close(kin.p_BE, Vector3(0.088, 0, 0.926), 0, 1e-12));
  VectorN ready(7);
  ready << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  update_kinematics(panda(), ready, kin);
  EXPECT_TRUE(close(kin.p_BE, Vector3(0.3069, 0, 0.5903), 0, 1e-4));
}

TEST(Panda, LimitsAreFrankasAndTheMassIsTheIdentifiedOne) {
  const double upper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const double lower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  double mass = 0.0;
  for (int i = 0; i < 7; ++i) {
    const JointLimits& l = panda().joint(i).limits;
    EXPECT_EQ(l.lower, lower[i]);
    EXPECT_EQ(l.upper, upper[i]);
    EXPECT_EQ(l.velocity, i < 4 ? 2.175 : 2.61);
    EXPECT_EQ(l.effort, i < 4 ? 87.0 : 12.0);
    mass += panda().joint(i).body.mass;
  }
  EXPECT_NEAR(mass, 16.062132, 1e-9);  // Gaz et al.'s seven link masses [kg]
}

// G(q) [N m] of Gaz et al.'s identified model (marcocognetti/FrankaEmikaPandaDynModel,
// cpp/panda_dyn_model_example/src/GravityVector.cpp, evaluated at these q) against the core on
// the URDF. Measured: at most 0.080 N m apart (joint 5 at the first q), of up to 30 N m.
TEST(Panda, GravityTorquesAreGazEtAlsModel) {
  const double q[3][7] = {{0.1, -0.4, 0.2, -1.9, 0.3, 1.6, 0.5},
                          {0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398},
                          {-1.0, 0.6, 1.2, -0.8, -2.0, 2.5, -1.5}};
  const double published[3][7] = {
      {0, -11.82721001, -2.404775598, 18.17265731, 0.8248266308, 1.693143517, -0.01461239929},
      {0, -1.738759533, -0.6682578236, 18.52397835, 0.7158143313, 1.671367938, 0},
      {0, -30.41078369, 9.308779158, 11.92871958, 1.029961254, -0.1271429984, 0.02379046139}};
  Kinematics kin;
  Dynamics dyn;
  VectorN G;
  for (int c = 0; c < 3; ++c) {
    update_kinematics(panda(), Eigen::Map<const VectorN>(q[c], 7), kin);
    dyn.update(panda(), kin);
    dyn.gravity_torques(kin, panda().gravity_B, G);
    EXPECT_TRUE(close(G, Eigen::Map<const VectorN>(published[c], 7), 0, 0.1)) << "configuration " << c;
  }
}

}  // namespace
}  // namespace subtask
