// The paper's claims and the run's machinery, with Simbody as the plant.
#include <cmath>
#include <fstream>
#include <map>

#include "subtask/kinematics.hpp"
#include "subtask/runtime/components.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/sha256.hpp"
#include "test_support.hpp"

namespace subtask::runtime {
namespace {

using test::close;

RunConfig paper_config(int simulation, const std::vector<std::string>& overrides = {}) {
  return load_run_config(test::source_path("configs/paper_sim" + std::to_string(simulation) + ".json"),
                         overrides);
}

// The three paper runs at 1 kHz, run once for all the claims below.
const nlohmann::json& paper_summary(int simulation) {
  static std::map<int, nlohmann::json> cache;
  auto it = cache.find(simulation);
  if (it == cache.end()) it = cache.emplace(simulation, run_in_process(paper_config(simulation), "")).first;
  return it->second;
}

class PaperSimulation : public ::testing::TestWithParam<int> {};

TEST_P(PaperSimulation, TracksWithinHalfAMillimetrePerAxis) {
  const nlohmann::json& s = paper_summary(GetParam());
  EXPECT_EQ(s["steps"], 12000);
  for (int axis = 0; axis < 3; ++axis) EXPECT_LT(s["max_abs_error_mm"][axis].get<double>(), 0.5);
}

TEST_P(PaperSimulation, KeepsJointsInsideTheirSpeedAndPositionLimitsWithoutClamping) {
  const nlohmann::json& s = paper_summary(GetParam());
  EXPECT_LT(s["max_joint_speed_ratio"].get<double>(), 1.0);
  EXPECT_EQ(s["outside_limit_steps"], 0);
  EXPECT_EQ(s["clamped_steps"], 0);
  EXPECT_EQ(s["damped_steps"], 0);
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperSimulation, ::testing::Values(1, 2, 3));

TEST(PaperClaims, MinimisingMotionLowersTheMeanJointSpeed) {
  EXPECT_LT(paper_summary(2)["mean_qd_norm"].get<double>(),
            0.75 * paper_summary(1)["mean_qd_norm"].get<double>());
}

TEST(PaperClaims, TheManipulabilitySubtaskRaisesManipulability) {
  EXPECT_GT(paper_summary(3)["mean_manipulability"].get<double>(),
            paper_summary(1)["mean_manipulability"].get<double>());
  EXPECT_GT(paper_summary(3)["min_manipulability"].get<double>(),
            paper_summary(1)["min_manipulability"].get<double>());
}

TEST(PaperClaims, NullSpaceErrorDecaysInSimulationsTwoAndThree) {
  for (int sim : {2, 3}) {
    const nlohmann::json& s = paper_summary(sim);
    EXPECT_LT(s["final_eN_norm"].get<double>(), 1e-3 * s["max_eN_norm"].get<double>()) << sim;
  }
  // Without a subtask the self-motion is left running: it does not decay.
  EXPECT_GT(paper_summary(1)["final_eN_norm"].get<double>(), 0.1);
}

TEST(InProcessRun, SameConfigTwiceGivesTheSameStateHash) {
  const RunConfig config = paper_config(3, {"duration=2"});
  const std::string a = run_in_process(config, "")["state_sha256"];
  const std::string b = run_in_process(config, "")["state_sha256"];
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 64u);
  const std::string other = run_in_process(paper_config(2, {"duration=2"}), "")["state_sha256"];
  EXPECT_NE(a, other);
}

TEST(InProcessRun, RunsAtThePapersHundredHertz) {
  const nlohmann::json s = run_in_process(paper_config(2, {"plant.dt=0.01"}), "");
  EXPECT_EQ(s["steps"], 1200);
  EXPECT_LT(s["max_abs_error_mm"][0].get<double>(), 50.0);  // it runs and tracks; no paper bar
}

TEST(InProcessRun, WritesTheSummaryAndTimeSeries) {
  const std::string dir = ::testing::TempDir() + "/subtask_run";
  const nlohmann::json s = run_in_process(paper_config(1, {"duration=0.05"}), dir);
  std::ifstream csv(dir + "/timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("k,t,q0,", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 50);
  std::ifstream summary(dir + "/summary.json");
  EXPECT_EQ(nlohmann::json::parse(summary)["state_sha256"], s["state_sha256"]);
}

// Eq. 12: with the model's own dynamics as plant (N = G + C qd) the task error obeys
// e_dd + kv e_d + kp e = 0. Start 1 cm off the path, at rest: e(t) = e0 (s2 e^s1t - s1 e^s2t)/(s2 - s1).
TEST(ClosedLoop, ErrorFollowsEquationTwelve) {
  RunConfig config = paper_config(3, {"plant.dt=0.0001", "controller.coriolis_compensation=true"});
  const TrajectoryComponent trajectory(config);
  ControllerComponent controller(config);
  plant::SimbodyPlant plant(config.model, config.plant);
  VectorN q_start = config.q0;
  q_start[1] += 0.02;
  q_start[3] -= 0.02;
  plant.reset(q_start, VectorN::Zero(7));

  const double kp = config.controller.params.kp, kv = config.controller.params.kv;
  const double root = std::sqrt(kv * kv / 4 - kp);
  const double s1 = -kv / 2 + root, s2 = -kv / 2 - root;
  JointTorque torque;
  ControllerStatus status;
  Vector3 e0 = Vector3::Zero();
  double worst = 0.0;
  for (long k = 0; k <= 10000; ++k) {  // 1 s
    const JointState state{plant.step_index(), plant.time(), plant.q(), plant.qd()};
    ASSERT_TRUE(controller.compute(state, trajectory.at(k), torque, status));
    if (k == 0) e0 = status.e;
    const double t = state.t;
    const Vector3 expected = e0 * (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1);
    worst = std::max(worst, (status.e - expected).norm());
    ASSERT_FALSE(plant.step(torque.tau).fault);
  }
  EXPECT_GT(e0.norm(), 5e-3);
  // The torque is held over each 0.1 ms step; that zero-order hold is the only deviation.
  EXPECT_LT(worst, 5e-3 * e0.norm()) << "worst deviation " << worst << " m of " << e0.norm();
}

TEST(Plant, RefusesANonFiniteTorqueAndKeepsItsState) {
  const RunConfig config = paper_config(1);
  PlantComponent plant(config);
  const JointState before = plant.state();
  JointTorque bad{0, 0.0, VectorN::Zero(7)};
  bad.tau[2] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(plant.apply(bad).fault);
  const JointState after = plant.state();
  EXPECT_EQ(after.k, before.k);
  EXPECT_EQ(after.q, before.q);
}

TEST(Plant, ReportsADivergedStepAndUndoesIt) {
  // Far too stiff for an explicit 1 ms step on the light wrist: b dt / I ~ 100.
  const RunConfig config = paper_config(1, {"plant.viscous=2.0"});
  plant::SimbodyPlant plant(config.model, config.plant);
  plant.reset(config.q0, VectorN::Constant(7, 0.2));
  bool diverged = false;
  for (int k = 0; k < 100 && !diverged; ++k) {
    const VectorN q = plant.q();
    const long steps = plant.step_index();
    diverged = plant.step(VectorN::Zero(7)).diverged;
    if (diverged) {
      EXPECT_EQ(plant.q(), q);
      EXPECT_EQ(plant.step_index(), steps);
    }
  }
  EXPECT_TRUE(diverged);
  EXPECT_TRUE(plant.q().allFinite() && plant.qd().allFinite());
}

TEST(Plant, ClampsTorquesToTheEffortLimits) {
  const RunConfig config = paper_config(1);
  plant::SimbodyPlant plant(config.model, config.plant);
  plant.reset(config.q0, VectorN::Zero(7));
  VectorN tau = VectorN::Zero(7);
  tau[4] = 100.0;  // joint 5 is rated 20.7 N m
  EXPECT_TRUE(plant.step(tau).clamped);
  EXPECT_DOUBLE_EQ(plant.applied_torque()[4], 20.7);
}

TEST(Plant, HoldsStillUnderItsGravityTorques) {
  const RunConfig config = paper_config(1);
  plant::SimbodyPlant plant(config.model, config.plant);
  plant.reset(config.q0, VectorN::Zero(7));
  Kinematics kin;
  update_kinematics(config.model, config.q0, kin);
  update_velocity_kinematics(VectorN::Zero(7), kin);
  Dynamics dyn;
  dyn.update(config.model, kin);
  VectorN G;
  dyn.gravity_torques(kin, config.model.gravity_B, G);
  for (int k = 0; k < 100; ++k) plant.step(G);
  EXPECT_TRUE(close(plant.q(), config.q0, 0, 1e-12));
}

TEST(Plant, FrictionAndDisturbanceAreSeededAndChangeTheMotion) {
  const auto final_q = [](const std::vector<std::string>& overrides) {
    const RunConfig config = paper_config(1, overrides);
    plant::SimbodyPlant plant(config.model, config.plant);
    plant.reset(config.q0, VectorN::Constant(7, 0.2));
    for (int k = 0; k < 200; ++k) plant.step(VectorN::Zero(7));
    return VectorN(plant.q());
  };
  const VectorN plain = final_q({});
  const VectorN viscous =
      final_q({"plant.viscous=[2,2,1,1,0.1,0.01,0.01]", "plant.coulomb=[1,1,0.5,0.5,0.1,0.01,0.01]"});
  const VectorN disturbed = final_q({"plant.disturbance=1.0", "plant.seed=7"});
  EXPECT_GT((plain - viscous).norm(), 1e-4);
  EXPECT_GT((plain - disturbed).norm(), 1e-6);
  EXPECT_EQ(disturbed, final_q({"plant.disturbance=1.0", "plant.seed=7"}));
  EXPECT_NE(disturbed, final_q({"plant.disturbance=1.0", "plant.seed=8"}));
}

TEST(Trajectory, StartsAtTheInitialPoseAtRestAndClosesItsLoop) {
  const RunConfig config = paper_config(1);
  const TrajectoryComponent trajectory(config);
  Kinematics kin;
  update_kinematics(config.model, config.q0, kin);
  const Setpoint start = trajectory.at(0);
  EXPECT_TRUE(close(start.value.x, VectorM(kin.p_BE), 0, 1e-15));
  EXPECT_EQ(start.value.xd.norm(), 0.0);
  EXPECT_EQ(start.value.xdd.norm(), 0.0);
  const Setpoint end = trajectory.at(10000);  // t = T
  EXPECT_TRUE(close(end.value.x, start.value.x, 0, 1e-12));
  EXPECT_LT(end.value.xd.norm() + end.value.xdd.norm(), 1e-12);
  double x_min = 1, x_max = -1;
  for (long k = 0; k <= 10000; k += 10) {
    x_min = std::min(x_min, trajectory.at(k).value.x[0]);
    x_max = std::max(x_max, trajectory.at(k).value.x[0]);
  }
  EXPECT_NEAR(x_max - x_min, 0.1, 1e-6);  // 0.1 m across
}

TEST(Trajectory, VelocityAndAccelerationAreTheDerivativesOfPosition) {
  const ClosedCurveTrajectory curve(Vector3(-0.5, 0, 0.7), ClosedCurveParams{});
  for (double t = 0.3; t < 10.0; t += 0.7) {
    TaskSetpoint a, b, c;
    const double h = 1e-5;
    curve.sample(t - h, a);
    curve.sample(t, b);
    curve.sample(t + h, c);
    EXPECT_TRUE(close(b.xd, ((c.x - a.x) / (2 * h)).eval(), 1e-7, 1e-9)) << t;
    EXPECT_TRUE(close(b.xdd, ((c.xd - a.xd) / (2 * h)).eval(), 1e-7, 1e-9)) << t;
  }
}

TEST(Sha256, MatchesTheStandardsTestVectors) {
  const auto digest = [](const std::string& text) {
    Sha256 h;
    h.update(text.data(), text.size());
    return h.hex_digest();
  };
  EXPECT_EQ(digest(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(digest("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(digest("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 million;
  const std::string a(1000, 'a');
  for (int i = 0; i < 1000; ++i) million.update(a.data(), a.size());
  EXPECT_EQ(million.hex_digest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace subtask::runtime
