// The plant's safety supervisor (core/include/subtask/safety.hpp): the limits it checks, the
// safe states it goes to, on the core's and on Simbody's dynamics.
#include "subtask/safety.hpp"

#include <cmath>
#include <limits>

#include "subtask/plant_engine.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

using test::lwa4d;

constexpr double kDt = 1e-3;

std::unique_ptr<Plant> simbody_plant() {
  PlantParams params;
  params.dt = kDt;
  return make_plant(lwa4d(), params);
}

// A pose well inside the limits (the paper's initial pose, in rad).
VectorN start_pose() {
  VectorN q(7);
  q << 0.0, -25.0, 0.0, -35.0, 0.0, 0.0, 0.0;
  return q * (M_PI / 180.0);
}

TEST(HoldTorque, IsTheGravityTorqueAtRest) {
  HoldTorque hold(lwa4d(), kDt);
  Kinematics kin;
  Dynamics dyn;
  VectorN G;
  test::RandomStates states(lwa4d(), 3);
  for (int i = 0; i < 20; ++i) {
    const VectorN q = states.q();
    update_kinematics(lwa4d(), q, kin);
    dyn.update(lwa4d(), kin);
    dyn.gravity_torques(kin, lwa4d().gravity_B, G);
    EXPECT_LT((hold(q, VectorN::Zero(7)) - G).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(HoldTorque, TimeConstantStaysStableForLongSteps) {
  EXPECT_EQ(HoldTorque(lwa4d(), 1e-3).time_constant(), kHoldTimeConstant);
  EXPECT_EQ(HoldTorque(lwa4d(), 0.05).time_constant(), 0.25);
}

// On Simbody's dynamics (not the model the torque comes from): the arm at rest stays put, and
// a moving arm comes to rest as exp(-t / T_hold) does, within the supervisor's safe phase.
TEST(SafetySupervisor, HoldKeepsTheArmStillAndStopsItWhenMoving) {
  const SafetyParams params;
  for (const double speed : {0.0, 0.4}) {
    auto plant = simbody_plant();
    const VectorN qd0 = VectorN::Constant(7, speed);
    plant->reset(start_pose(), qd0);
    SafetySupervisor safety(lwa4d(), params, kDt);
    safety.trip(0, "test");
    const double T = kHoldTimeConstant;
    long steps = 0;
    for (; !safety.safe_phase_over(*plant); ++steps) {
      safety.step(*plant, VectorN::Zero(7));
      const double t = static_cast<double>(plant->step_index()) * kDt;
      if (speed > 0.0 && std::abs(t - 3.0 * T) < kDt / 2) {
        EXPECT_LT(plant->qd().norm(), 0.1 * qd0.norm()) << "after 3 T_hold";  // exp(-3) = 0.05
      }
    }
    EXPECT_LE(plant->qd().cwiseAbs().maxCoeff(), kRestSpeed) << "speed " << speed;
    EXPECT_LT(static_cast<double>(steps) * kDt, kSafeStopTime) << "speed " << speed;
    if (speed == 0.0) {
      EXPECT_EQ(steps, 0);  // at rest already
      for (int i = 0; i < 1000; ++i) safety.step(*plant, VectorN::Zero(7));
      EXPECT_LT((plant->q() - start_pose()).cwiseAbs().maxCoeff(), 1e-9);
    } else {
      // It stops within about speed * T_hold of where it was.
      EXPECT_LT((plant->q() - start_pose()).cwiseAbs().maxCoeff(), 2.0 * speed * T);
    }
  }
}

TEST(SafetySupervisor, BrakeLocksEveryJointAtOnce) {
  auto plant = simbody_plant();
  plant->reset(start_pose(), VectorN::Constant(7, 0.3));
  SafetyParams params;
  params.on_command_loss = SafeState::brake;
  SafetySupervisor safety(lwa4d(), params, kDt);
  safety.trip(0, "test");
  EXPECT_EQ(safety.state(), SafeState::brake);
  safety.step(*plant, VectorN::Constant(7, 100.0));  // the command is not used any more
  EXPECT_EQ(plant->q(), start_pose());
  EXPECT_EQ(plant->qd(), VectorN::Zero(7));
  EXPECT_EQ(plant->step_index(), 1);
  EXPECT_TRUE(safety.safe_phase_over(*plant));
}

TEST(SafetySupervisor, AJointOverItsVelocityLimitTripsIt) {
  const double limit = lwa4d().joint(3).limits.velocity;
  for (const bool enforce : {true, false}) {
    auto plant = simbody_plant();
    VectorN qd0 = VectorN::Zero(7);
    qd0[3] = 1.01 * limit;
    plant->reset(start_pose(), qd0);
    SafetyParams params;
    params.enforce_limits = enforce;
    SafetySupervisor safety(lwa4d(), params, kDt);
    HoldTorque gravity(lwa4d(), kDt);
    const PlantStepStatus s = safety.step(*plant, gravity(plant->q(), VectorN::Zero(7)));
    EXPECT_TRUE(s.over_speed);
    EXPECT_NE(safety.first_violation().find("step 0: joint 4 'arm_4_joint': speed"), std::string::npos)
        << safety.first_violation();
    EXPECT_EQ(safety.state(), enforce ? SafeState::hold : SafeState::none);
    EXPECT_EQ(safety.tripped_at(), enforce ? 0 : -1);
  }
}

TEST(SafetySupervisor, ATorqueOverItsEffortLimitTripsItAfterTheClampedStep) {
  auto plant = simbody_plant();
  plant->reset(start_pose(), VectorN::Zero(7));
  SafetySupervisor safety(lwa4d(), SafetyParams{}, kDt);
  VectorN tau = HoldTorque(lwa4d(), kDt)(start_pose(), VectorN::Zero(7));
  tau[0] = 1.5 * lwa4d().joint(0).limits.effort;
  const PlantStepStatus s = safety.step(*plant, tau);
  EXPECT_TRUE(s.clamped);
  EXPECT_EQ(plant->applied_torque()[0], lwa4d().joint(0).limits.effort);
  EXPECT_EQ(safety.state(), SafeState::hold);
  EXPECT_NE(safety.reason().find("joint 1 'arm_1_joint': commanded torque 324 N m beyond its limit 216 N m"),
            std::string::npos)
      << safety.reason();
}

TEST(SafetySupervisor, AJointOutsideItsRangeTripsIt) {
  auto plant = simbody_plant();
  VectorN q = start_pose();
  q[6] = lwa4d().joint(6).limits.upper + 1e-3;
  plant->reset(q, VectorN::Zero(7));
  SafetySupervisor safety(lwa4d(), SafetyParams{}, kDt);
  EXPECT_TRUE(safety.step(*plant, HoldTorque(lwa4d(), kDt)(q, VectorN::Zero(7))).outside_limits);
  EXPECT_NE(safety.reason().find("joint 7 'arm_7_joint': position"), std::string::npos) << safety.reason();
}

TEST(SafetySupervisor, TheFirstFaultIsKept) {
  auto plant = simbody_plant();
  plant->reset(start_pose(), VectorN::Zero(7));
  SafetySupervisor safety(lwa4d(), SafetyParams{}, kDt);
  EXPECT_EQ(safety.state(), SafeState::none);
  EXPECT_FALSE(safety.safe_phase_over(*plant));
  safety.trip(5, "first");
  safety.trip(6, "second");
  EXPECT_EQ(safety.reason(), "first");
  EXPECT_EQ(safety.tripped_at(), 5);
  VectorN nan = VectorN::Zero(7);
  nan[1] = std::numeric_limits<double>::quiet_NaN();
  safety.step(*plant, nan);  // in the safe state already: the command is not even looked at
  EXPECT_EQ(safety.reason(), "first");
}

TEST(SafetySupervisor, ANonFiniteTorqueIsRefusedAndTheSafeStateTakesTheStep) {
  auto plant = simbody_plant();
  plant->reset(start_pose(), VectorN::Zero(7));
  SafetySupervisor safety(lwa4d(), SafetyParams{}, kDt);
  VectorN nan = VectorN::Zero(7);
  nan[4] = std::numeric_limits<double>::quiet_NaN();
  const PlantStepStatus s = safety.step(*plant, nan);
  EXPECT_TRUE(s.fault);
  EXPECT_EQ(plant->step_index(), 1);
  EXPECT_TRUE(plant->q().allFinite());
  EXPECT_EQ(safety.reason(), "step 0: refused a torque that was not finite");
}

TEST(LimitReport, IsEmptyInsideEveryLimit) {
  EXPECT_EQ(limit_report(lwa4d(), start_pose(), VectorN::Zero(7), VectorN::Zero(7)), "");
  EXPECT_EQ(limit_report(lwa4d(), start_pose(), VectorN::Zero(7), VectorN()), "");  // no torque to check
  VectorN tau = VectorN::Zero(7);
  tau[5] = std::numeric_limits<double>::infinity();
  EXPECT_NE(limit_report(lwa4d(), start_pose(), VectorN::Zero(7), tau).find("joint 6"), std::string::npos);
}

}  // namespace
}  // namespace subtask
