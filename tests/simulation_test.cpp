// The paper's claims and the run's machinery, with Simbody as the plant.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "subtask/kinematics.hpp"
#include "subtask/plant_engine.hpp"
#include "subtask/runtime/components.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/sha256.hpp"
#include "subtask/simbody/simbody_plant.hpp"
#include "test_support.hpp"

namespace subtask::runtime {
namespace {

using test::close;

RunConfig paper_config(int simulation, const std::vector<std::string>& overrides = {}) {
  return load_run_config(test::source_path("configs/paper_sim" + std::to_string(simulation) + ".json"),
                         overrides);
}

// An in-process run on the config's plant engine.
nlohmann::json simulate(const RunConfig& config, const std::string& out_dir = "") {
  return run_in_process(config, out_dir);
}

// The three paper runs at 1 kHz, run once for all the claims below.
const nlohmann::json& paper_summary(int simulation) {
  static std::map<int, nlohmann::json> cache;
  auto it = cache.find(simulation);
  if (it == cache.end()) it = cache.emplace(simulation, simulate(paper_config(simulation), "")).first;
  return it->second;
}

class PaperSimulation : public ::testing::TestWithParam<int> {};

// The paper's three simulations on the second arm (configs/panda_sim*.json: the Franka Emika
// Panda from Franka's "ready" pose, the same curve, gains and subtasks), run once.
const nlohmann::json& panda_summary(int simulation) {
  static std::map<int, nlohmann::json> cache;
  auto it = cache.find(simulation);
  if (it == cache.end()) {
    const RunConfig config =
        load_run_config(test::source_path("configs/panda_sim" + std::to_string(simulation) + ".json"));
    it = cache.emplace(simulation, simulate(config, "")).first;
  }
  return it->second;
}

TEST_P(PaperSimulation, TracksWithinHalfAMillimetrePerAxis) {
  const nlohmann::json& s = paper_summary(GetParam());
  EXPECT_EQ(s["steps"], 12000);
  for (int axis = 0; axis < 3; ++axis) EXPECT_LT(s["max_abs_error_mm"][axis].get<double>(), 0.5);
}

// The paper's bar is loose; these are the measured errors [mm] per axis (x, y, z) at 1 kHz with
// a 1.5x margin either way, so that a controller bug that still passes 0.5 mm shows (and a
// summary that under-reports).
TEST_P(PaperSimulation, TracksAsWellAsMeasuredOnEveryAxis) {
  const std::map<int, Vector3> measured{{1, {0.074, 0.108, 0.103}},
                                        {2, {0.024, 0.026, 0.106}},
                                        {3, {0.023, 0.022, 0.103}}};
  const nlohmann::json& s = paper_summary(GetParam());
  for (int axis = 0; axis < 3; ++axis) {
    const double e = s["max_abs_error_mm"][axis].get<double>(), m = measured.at(GetParam())[axis];
    EXPECT_LT(e, 1.5 * m) << "axis " << axis;
    EXPECT_GT(e, m / 1.5) << "axis " << axis << ": better than measured, is the error still reported right?";
  }
}

TEST_P(PaperSimulation, KeepsJointsInsideTheirSpeedAndPositionLimitsWithoutClamping) {
  const nlohmann::json& s = paper_summary(GetParam());
  EXPECT_LT(s["max_joint_speed_ratio"].get<double>(), 1.0);
  EXPECT_EQ(s["outside_limit_steps"], 0);
  EXPECT_EQ(s["clamped_steps"], 0);
  EXPECT_EQ(s["damped_steps"], 0);
}

// The reproduction, bit for bit: each paper run's state stream (x86-64 doubles, no fused
// multiply-add, as Debian 12's compilers build by default; GCC -O2 and the sanitizers' clang -O1
// give the same). A change to any number a run produces shows here; a deliberate one updates
// these and says why.
TEST_P(PaperSimulation, StateStreamHasTheReproductionsDigest) {
  const std::map<int, std::string> pinned{
      {1, "6e5c3d9af46fa3277cbc123d3a4b7d8bd680e362158415f8ff5e0f23a0c7987c"},
      {2, "20b428d9203dfcc15879b08dc712263087c44e99f0e315999171c934122ac1ad"},
      {3, "cf4d85924d8688e04b255a6cfe3c0128df8a685317c86e348ef28f1358956bb3"}};
  EXPECT_EQ(paper_summary(GetParam())["state_sha256"], pinned.at(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperSimulation, ::testing::Values(1, 2, 3));

// Measured: mean |qd| 0.238 rad/s without a subtask, 0.125 with min_motion (ratio 0.53).
TEST(PaperClaims, MinimisingMotionLowersTheMeanJointSpeed) {
  EXPECT_LT(paper_summary(2)["mean_qd_norm"].get<double>(),
            0.6 * paper_summary(1)["mean_qd_norm"].get<double>());
}

// Measured: mean sqrt(det J J^T) 0.04803 (manipulability) against 0.04785 (min_motion) and
// 0.04479 (none); min 0.03605 against 0.03588. The margin over min_motion is half the measured one.
TEST(PaperClaims, TheManipulabilitySubtaskRaisesManipulabilityAboveMinimisingMotion) {
  const auto mean = [](const nlohmann::json& s) { return s["mean_manipulability"].get<double>(); };
  const auto min = [](const nlohmann::json& s) { return s["min_manipulability"].get<double>(); };
  EXPECT_GT(mean(paper_summary(3)), mean(paper_summary(2)) + 0.9e-4);
  EXPECT_GT(min(paper_summary(3)), min(paper_summary(2)) + 0.8e-4);
  EXPECT_GT(mean(paper_summary(3)), mean(paper_summary(1)) + 1.5e-3);
}

TEST(PaperClaims, ALargerManipulabilityGainRaisesItFurther) {
  // Measured with k = 500: 1.5x the paper's margin over min_motion (2.79e-4 against 1.85e-4).
  const nlohmann::json k500 = simulate(paper_config(3, {"controller.k=500"}), "");
  const double paper = paper_summary(3)["mean_manipulability"].get<double>();
  const double min_motion = paper_summary(2)["mean_manipulability"].get<double>();
  EXPECT_GT(k500["mean_manipulability"].get<double>() - min_motion, 1.25 * (paper - min_motion));
  for (int axis = 0; axis < 3; ++axis) EXPECT_LT(k500["max_abs_error_mm"][axis].get<double>(), 0.5);
}

TEST(PaperClaims, NullSpaceErrorDecaysInSimulationsTwoAndThree) {
  for (int sim : {2, 3}) {
    const nlohmann::json& s = paper_summary(sim);
    EXPECT_LT(s["final_eN_norm"].get<double>(), 1e-3 * s["max_eN_norm"].get<double>()) << sim;
  }
  // Without a subtask the self-motion is left running: it does not decay.
  EXPECT_GT(paper_summary(1)["final_eN_norm"].get<double>(), 0.1);
}

// Measured on the Panda: max error 0.068 / 0.063 / 0.065 mm; mean |qd| 0.0931 (none) against
// 0.0797 (min_motion); mean manipulability 0.08425 (none), 0.08416 (min_motion), 0.08435
// (manipulability); final |eN_dot| 5.1e-10 and 7.0e-7.
TEST(SecondArm, ThePapersClaimsHoldOnThePanda) {
  for (int sim = 1; sim <= 3; ++sim) {
    const nlohmann::json& s = panda_summary(sim);
    EXPECT_TRUE(s["safety"]["ok"].get<bool>()) << sim << ": " << s["safety"];
    EXPECT_EQ(s["clamped_steps"], 0) << sim;
    for (int axis = 0; axis < 3; ++axis) EXPECT_LT(s["max_abs_error_mm"][axis].get<double>(), 0.5) << sim;
  }
  EXPECT_LT(panda_summary(2)["mean_qd_norm"].get<double>(), 0.9 * panda_summary(1)["mean_qd_norm"].get<double>());
  const auto mean_w = [](int sim) { return panda_summary(sim)["mean_manipulability"].get<double>(); };
  EXPECT_GT(mean_w(3), mean_w(2) + 1e-4);
  EXPECT_GT(mean_w(3), mean_w(1) + 5e-5);
  for (int sim : {2, 3}) {
    const nlohmann::json& s = panda_summary(sim);
    EXPECT_LT(s["final_eN_norm"].get<double>(), 1e-3 * s["max_eN_norm"].get<double>()) << sim;
  }
}

TEST(InProcessRun, SameConfigTwiceGivesTheSameStateHash) {
  const RunConfig config = paper_config(3, {"duration=2"});
  const std::string a = simulate(config, "")["state_sha256"];
  const std::string b = simulate(config, "")["state_sha256"];
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 64u);
  const std::string other = simulate(paper_config(2, {"duration=2"}), "")["state_sha256"];
  EXPECT_NE(a, other);
}

// The paper's own rate. Measured per axis [mm]: sim 1 0.221 / 0.297 / 0.247, sim 2 0.064 / 0.028 /
// 0.071; bounds 1.5x, and the paper's 0.5 mm. The paper does not model velocity limits: at
// 100 Hz simulation 1 takes joint 4 to 1.42x its limit from step 1073 on (at 1 kHz 0.93x), so the
// limits are reported here, not enforced.
TEST(InProcessRun, TracksAtThePapersHundredHertz) {
  const std::map<int, Vector3> measured{{1, {0.221, 0.297, 0.247}}, {2, {0.064, 0.028, 0.071}}};
  for (const auto& [sim, bound] : measured) {
    const nlohmann::json s = simulate(paper_config(sim, {"plant.dt=0.01", "plant.enforce_limits=false"}), "");
    EXPECT_EQ(s["steps"], 1200);
    EXPECT_EQ(s["safety"]["ok"], sim != 1) << s["safety"];
    for (int axis = 0; axis < 3; ++axis) {
      const double e = s["max_abs_error_mm"][axis].get<double>();
      EXPECT_LT(e, std::min(0.5, 1.5 * bound[axis])) << "sim " << sim << " axis " << axis;
    }
  }
}

TEST(InProcessRun, WritesTheSummaryAndTimeSeries) {
  const std::string dir = test::temp_path("run");
  const RunConfig config = paper_config(1, {"duration=0.05"});
  simulate(config, dir);
  std::ifstream csv(dir + "/timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("k,t,q_0,q_1,q_2,q_3,q_4,q_5,q_6,qd_0,", 0), 0u) << header;
  long k = 0;
  for (std::string line; std::getline(csv, line); ++k) {
    std::istringstream row(line);
    long k_row;
    char comma;
    double t, q0;
    row >> k_row >> comma >> t >> comma >> q0;
    ASSERT_EQ(k_row, k);
    ASSERT_NEAR(t, 1e-3 * static_cast<double>(k), 1e-12);
    if (k == 0) {
      EXPECT_NEAR(q0, config.q0[0], 1e-12);
    }
  }
  EXPECT_EQ(k, 50);
  // The file's summary is the run's, and the state stream is the one a run without files gives.
  std::ifstream summary_file(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary["steps"], 50);
  EXPECT_EQ(summary["state_sha256"], simulate(config, "")["state_sha256"]);
  std::filesystem::remove_all(dir);
}

// e(t) of e_dd + kv e_d + kp e = 0 from e(0) = e0, e_d(0) = 0, for either kind of root.
double second_order_response(double kp, double kv, double t) {
  const double a = -kv / 2, disc = kv * kv / 4 - kp;
  if (disc > 0) {
    const double s1 = a + std::sqrt(disc), s2 = a - std::sqrt(disc);
    return (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1);
  }
  const double w = std::sqrt(-disc);
  return std::exp(a * t) * (std::cos(w * t) - a / w * std::sin(w * t));
}

// Eq. 12: with the model's dynamics compensated (N = G + C qd; Simbody agrees with the model to
// 1e-9) the task error obeys e_dd + kv e_d + kp e = 0 while the arm follows the curve. kp != kv,
// underdamped, started 1 cm off the path at rest. The torque is held over each 0.1 ms step;
// that zero-order hold is the only deviation (measured: 2.4, 3.6, 0.9 um per axis of a 2 cm e0;
// bound 8 um, about 2x).
TEST(ClosedLoop, TaskErrorFollowsEquationTwelve) {
  const double kp = 225.0, kv = 20.0;
  RunConfig config = paper_config(3, {"plant.dt=0.0001", "controller.coriolis_compensation=true",
                                      "controller.kp=225", "controller.kv=20"});
  const TrajectoryComponent trajectory(config);
  ControllerComponent controller(config);
  simbody::SimbodyPlant plant(config.model, config.plant);
  VectorN q_start = config.q0;
  q_start[0] += 0.02;
  q_start[1] += 0.02;
  q_start[3] -= 0.02;
  plant.reset(q_start, VectorN::Zero(7));

  JointTorque torque;
  ControllerStatus status;
  Vector3 e0 = Vector3::Zero(), worst = Vector3::Zero();
  for (long k = 0; k <= 10000; ++k) {  // 1 s
    const JointState state{plant.step_index(), plant.time(), plant.q(), plant.qd()};
    ASSERT_TRUE(controller.compute(state, trajectory.at(k), torque, status));
    if (k == 0) e0 = status.e;
    const Vector3 expected = e0 * second_order_response(kp, kv, state.t);
    worst = worst.cwiseMax((status.e - expected).cwiseAbs());
    ASSERT_FALSE(plant.step(torque.tau).fault);
  }
  EXPECT_GT(e0.norm(), 5e-3);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_GT(std::abs(e0[axis]), 1e-4) << "axis " << axis << " starts on the path";
    EXPECT_LT(worst[axis], 8e-6) << "axis " << axis << ": worst deviation " << worst[axis];
  }
}

// Eq. 14 with the task at rest (end-effector on a fixed target, J qd = 0): the null-space error
// obeys d/dt eN_dot = -K_N eN_dot in the null space, so |eN_dot(t)| = |eN_dot(0)| e^(-K_N t).
// The arm starts with a pure self-motion velocity; dt = 0.1 ms, full dynamics compensation.
// (During motion the paper's law leaves a residual, P Jdot+ J qd: docs/null_space_law.md and the
// ExactNullSpaceLaw tests below.)
class NullSpaceDecay : public ::testing::TestWithParam<std::string> {};

TEST_P(NullSpaceDecay, NullSpaceErrorDecaysAtTheRateKNWithTheTaskAtRest) {
  const double K_N = 8.0;
  RunConfig config = paper_config(1, {"plant.dt=0.0001", "controller.coriolis_compensation=true",
                                      "controller.K_N=8", "controller.subtask=" + GetParam()});
  ControllerComponent controller(config);
  simbody::SimbodyPlant plant(config.model, config.plant);
  Kinematics kin;
  update_kinematics(config.model, config.q0, kin);
  const Setpoint target{0, 0.0, TaskSetpoint{kin.p_BE, Vector3::Zero(), Vector3::Zero()}};
  // A self-motion velocity: a joint-space vector projected onto the null space of J.
  const MatrixMN J = kin.J_BE.topRows(3);
  const MatrixN P = MatrixN::Identity(7, 7) - J.transpose() * (J * J.transpose()).inverse() * J;
  const VectorN qd0 = P * VectorN::Constant(7, 0.2);
  plant.reset(config.q0, qd0);

  JointTorque torque;
  ControllerStatus status;
  double eN0 = 0.0, worst_relative = 0.0, worst_task = 0.0;
  for (long k = 0; k <= 5000; ++k) {  // 0.5 s, four time constants
    const JointState state{plant.step_index(), plant.time(), plant.q(), plant.qd()};
    ASSERT_TRUE(controller.compute(state, target, torque, status));
    if (k == 0) eN0 = status.eN_dot.norm();
    const double expected = eN0 * std::exp(-K_N * state.t);
    worst_relative = std::max(worst_relative, std::abs(status.eN_dot.norm() - expected) / expected);
    worst_task = std::max(worst_task, status.e.norm());
    ASSERT_FALSE(plant.step(torque.tau).fault);
  }
  EXPECT_GT(eN0, 0.1);
  // Measured: 2.5e-8 m and 1.6e-3, both halving with dt (the zero-order hold); bounds 2x.
  EXPECT_LT(worst_task, 5e-8) << "the task did not stay at rest";
  EXPECT_LT(worst_relative, 3e-3) << "|eN_dot| left its designed decay by " << worst_relative;
}

INSTANTIATE_TEST_SUITE_P(Subtasks, NullSpaceDecay, ::testing::Values("min_motion", "manipulability"));

// A paper simulation in closed loop at `dt` with full dynamics compensation (N = G + C qd),
// started with a self-motion velocity of `perturbation` rad/s per joint (projected onto the null
// space of J, so the task starts at rest on the curve) and run for `duration`: |eN_dot| at each
// step, and its worst deviation from the designed decay |eN_dot(0)| e^(-K_N t), relative to
// |eN_dot(0)|; with `predict`, the paper's residual as well.
struct NullSpaceRun {
  std::vector<double> eN;       // |eN_dot| [rad/s], per step
  std::vector<double> dropped;  // |P Jdot+ J qd| / K_N [rad/s], per step (predict)
  double worst = 0.0;           // max | |eN_dot| - |eN_dot(0)| e^(-K_N t) | / |eN_dot(0)|
  double worst_task_m = 0.0;    // max |e| [m]
};

NullSpaceRun null_space_run(int simulation, const std::string& law, double K_N, double perturbation,
                            double duration, double dt = 1e-4, bool predict = false) {
  RunConfig config = paper_config(simulation, {"plant.dt=" + std::to_string(dt), "controller.coriolis_compensation=true",
                                               "controller.K_N=" + std::to_string(K_N),
                                               "controller.null_space_law=" + law});
  const TrajectoryComponent trajectory(config);
  ControllerComponent controller(config);
  simbody::SimbodyPlant plant(config.model, config.plant);
  Kinematics kin;
  update_kinematics(config.model, config.q0, kin);
  const auto projector = [](const Kinematics& k) {
    const MatrixMN J = k.J_BE.topRows(3);
    return (MatrixN::Identity(7, 7) - J.transpose() * (J * J.transpose()).inverse() * J).eval();
  };
  plant.reset(config.q0, projector(kin) * VectorN::Constant(7, perturbation));
  NullSpaceRun run;
  JointTorque torque;
  ControllerStatus status;
  double eN0 = 0.0;
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    const JointState state{plant.step_index(), plant.time(), plant.q(), plant.qd()};
    EXPECT_TRUE(controller.compute(state, trajectory.at(k), torque, status));
    if (k == 0) eN0 = status.eN_dot.norm();
    run.eN.push_back(status.eN_dot.norm());
    if (eN0 > 0.0) run.worst = std::max(run.worst, std::abs(run.eN.back() - eN0 * std::exp(-K_N * state.t)) / eN0);
    run.worst_task_m = std::max(run.worst_task_m, status.e.norm());
    if (predict) {  // P Jdot+ J qd = P Jdot^T (J J^T)^-1 J qd (the identity controller_test checks)
      update_kinematics(config.model, state.q, kin);
      update_velocity_kinematics(state.qd, kin);
      const MatrixMN J = kin.J_BE.topRows(3), Jdot = kin.Jdot_BE.topRows(3);
      run.dropped.push_back((projector(kin) * Jdot.transpose() * (J * J.transpose()).inverse() * J * state.qd).norm() /
                            K_N);
    }
    if (plant.step(torque.tau).fault) {
      ADD_FAILURE() << "the plant faulted at step " << k;
      break;
    }
  }
  return run;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

class ExactNullSpaceLaw : public ::testing::TestWithParam<int> {};

// docs/null_space_law.md: with the exact law P d/dt eN_dot = -K_N eN_dot during motion, and as
// eN_dot stays in the null space, d/dt |eN_dot| = -K_N |eN_dot|: from a perturbed start, |eN_dot|
// follows the closed form while the arm tracks the curve (2 s, 16 time constants at K_N = 8).
// Measured at 0.1 ms: 1.5e-3 and 8.5e-4 of |eN_dot(0)| for the exact law, halving at 0.05 ms
// (the zero-order hold); 1.0e-2 and 5.2e-3 for the paper's (its residual, which does not halve).
TEST_P(ExactNullSpaceLaw, NullSpaceErrorFollowsItsDesignedDecayDuringMotion) {
  const NullSpaceRun exact = null_space_run(GetParam(), "exact", 8.0, 0.01, 2.0);
  const NullSpaceRun paper = null_space_run(GetParam(), "paper", 8.0, 0.01, 2.0);
  const NullSpaceRun finer = null_space_run(GetParam(), "exact", 8.0, 0.01, 2.0, 5e-5);
  EXPECT_GT(exact.eN.front(), 0.01);
  EXPECT_LT(exact.worst, 0.01) << "|eN_dot| left its designed decay by this much of |eN_dot(0)|";
  EXPECT_NEAR(finer.worst / exact.worst, 0.5, 0.1) << "the exact law's deviation is not the zero-order hold's";
  EXPECT_GT(paper.worst, 3 * exact.worst) << "the paper's law shows no residual";
  EXPECT_LT(exact.worst_task_m, 5e-7);  // the main task is the same with either law
  EXPECT_NEAR(paper.worst_task_m, exact.worst_task_m, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Paper, ExactNullSpaceLaw, ::testing::Values(2, 3));

// Simulation 2 (min_motion, g = 0) from rest, 6 s at 0.1 ms, K_N = 100: the designed eN_dot is 0
// throughout. The paper's law leaves the dropped term's residual, |eN_dot| ~ |P Jdot+ J qd| / K_N
// (measured: max 1.86e-4 rad/s, predicted 1.78e-4); the exact law only the zero-order hold's
// (8.4e-6).
TEST(NullSpaceResidual, ThePapersLawLeavesTheDroppedTermTheExactLawNone) {
  const NullSpaceRun exact = null_space_run(2, "exact", 100.0, 0.0, 6.0);
  const NullSpaceRun paper = null_space_run(2, "paper", 100.0, 0.0, 6.0, 1e-4, true);
  EXPECT_NEAR(max_of(paper.eN), max_of(paper.dropped), 0.1 * max_of(paper.dropped));
  EXPECT_LT(max_of(exact.eN), 0.1 * max_of(paper.eN));
}

// The plant interface's three engines: the core's own forward dynamics, Simbody's, and MuJoCo's
// (which compiles the URDF itself), stepped by the same loop, closed around the same controller.
class PlantEngines : public ::testing::TestWithParam<std::string> {};

TEST_P(PlantEngines, CoreAndMujocoAgreeWithSimbodyOnThePapersRunsWithin1e8Rad) {
  const std::string file = test::source_path("configs/" + GetParam() + ".json");
  const RunConfig simbody_config = load_run_config(file);
  const RunConfig core_config = load_run_config(file, {"plant.engine=core"});
  const RunConfig mujoco_config = load_run_config(file, {"plant.engine=mujoco"});
  EXPECT_EQ(simbody_config.plant.engine, "simbody");  // the default
  struct Loop {
    const RunConfig& config;
    TrajectoryComponent trajectory{config};
    ControllerComponent controller{config};
    PlantComponent plant{config};
    JointState step() {
      const JointState state = plant.state();
      JointTorque torque;
      ControllerStatus status;
      EXPECT_TRUE(controller.compute(state, trajectory.at(state.k), torque, status));
      EXPECT_FALSE(plant.apply(torque).fault);
      return state;
    }
  };
  Loop simbody{simbody_config}, core{core_config}, mujoco{mujoco_config};
  double core_worst = 0.0, mujoco_worst = 0.0;
  const long steps = test::kSanitized ? 2000 : simbody_config.steps();  // 2 s there, 12 s here
  for (long k = 0; k < steps; ++k) {
    const VectorN q = simbody.step().q;
    core_worst = std::max(core_worst, (q - core.step().q).cwiseAbs().maxCoeff());
    mujoco_worst = std::max(mujoco_worst, (q - mujoco.step().q).cwiseAbs().maxCoeff());
  }
  // Measured, simulations 1, 2, 3: core 2.0e-12, 2.9e-15, 1.4e-15 rad and MuJoCo 4.4e-12,
  // 2.7e-15, 1.4e-15 rad on the LWA 4D (roundoff); core 2.1e-12, 4.2e-15, 1.7e-15 rad and MuJoCo
  // 1.3e-8, 9.6e-11, 1.2e-10 rad on the Panda, whose inertias MuJoCo diagonalises to 3.5e-8 of
  // themselves (mujoco_plant_test; docs/controller.md).
  std::cout << GetParam() << ": core " << core_worst << " rad, mujoco " << mujoco_worst << " rad\n";
  EXPECT_LT(core_worst, 1e-8) << "core: largest joint difference [rad] over " << steps << " steps";
  const double mujoco_bound = GetParam().rfind("panda", 0) == 0 ? 1e-7 : 1e-8;
  EXPECT_LT(mujoco_worst, mujoco_bound) << "mujoco: largest joint difference [rad] over " << steps << " steps";
}

INSTANTIATE_TEST_SUITE_P(BothArms, PlantEngines,
                         ::testing::Values("paper_sim1", "paper_sim2", "paper_sim3", "panda_sim1", "panda_sim2",
                                           "panda_sim3", "pose_sim3"));

// Each engine registered itself (subtask/plant_engine.hpp): this program links them all.
TEST(PlantEngineRegistry, HoldsEveryLinkedEngineAndNamesThemForAnother) {
  EXPECT_EQ(plant_engine_names(), (std::vector<std::string>{"core", "mujoco", "simbody"}));
  // The config reader's names, which it knows without linking the engines, are the registry's.
  std::vector<std::string> configurable = runtime::config_key("plant.engine").allowed;
  std::sort(configurable.begin(), configurable.end());
  EXPECT_EQ(configurable, plant_engine_names());
  PlantParams params;
  params.engine = "drake";
  try {
    make_plant(test::lwa4d(), params);
    FAIL() << "an engine this program lacks was made";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "plant engine 'drake' is not in this program (it has core, mujoco, simbody)");
  }
  params.engine = "core";
  EXPECT_NE(dynamic_cast<CorePlant*>(make_plant(test::lwa4d(), params).get()), nullptr);
}

// The torque is never integrated: the safe state (hold) takes the step instead.
TEST(Plant, RefusesANonFiniteTorqueAndHoldsTheArm) {
  const RunConfig config = paper_config(1);
  PlantComponent plant(config);
  const JointState before = plant.state();
  JointTorque bad{0, 0.0, VectorN::Zero(7)};
  bad.tau[2] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(plant.apply(bad).fault);
  const JointState after = plant.state();
  EXPECT_EQ(after.k, before.k + 1);
  EXPECT_LT((after.q - before.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(plant.safety().state(), SafeState::hold);
  EXPECT_EQ(plant.safety().reason(), "step 0: refused a torque that was not finite");
}

TEST(Plant, ReportsADivergedStepAndUndoesIt) {
  // Far too stiff for an explicit 1 ms step on the light wrist: b dt / I ~ 100.
  const RunConfig config = paper_config(1, {"plant.viscous=2.0"});
  simbody::SimbodyPlant plant(config.model, config.plant);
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

TEST(Plant, RungeKuttaConvergesAtFourthOrder) {
  // Free motion under gravity for 0.2 s: halving the step must cut the error about 16 times.
  const auto final_q = [](double dt) {
    const RunConfig config = paper_config(1, {"plant.dt=" + std::to_string(dt)});
    simbody::SimbodyPlant plant(config.model, config.plant);
    plant.reset(config.q0, VectorN::Constant(7, 0.3));
    for (long k = 0; k < std::lround(0.2 / dt); ++k) plant.step(VectorN::Zero(7));
    return VectorN(plant.q());
  };
  const VectorN reference = final_q(1.25e-4);
  const double coarse = (final_q(4e-3) - reference).norm(), fine = (final_q(2e-3) - reference).norm();
  EXPECT_GT(coarse / fine, 12.0) << "errors " << coarse << " and " << fine << " rad";
  EXPECT_LT(fine, 1e-6);
}

TEST(Plant, ReportsAJointOutsideEitherLimit) {
  const RunConfig config = paper_config(1);
  const JointLimits& l = config.model.joint(6).limits;
  for (const auto& [q, qd] : {std::pair{l.upper - 1e-4, 1.0}, std::pair{l.lower + 1e-4, -1.0}}) {
    simbody::SimbodyPlant plant(config.model, config.plant);
    VectorN q0 = config.q0, qd0 = VectorN::Zero(7);
    q0[6] = q;
    qd0[6] = qd;
    plant.reset(q0, qd0);
    EXPECT_TRUE(plant.step(VectorN::Zero(7)).outside_limits) << "joint 7 moving towards " << q;
  }
}

TEST(Plant, ClampsTorquesToTheEffortLimits) {
  const RunConfig config = paper_config(1);
  simbody::SimbodyPlant plant(config.model, config.plant);
  plant.reset(config.q0, VectorN::Zero(7));
  VectorN tau = VectorN::Zero(7);
  tau[4] = 100.0;  // joint 5 is rated 20.7 N m
  EXPECT_TRUE(plant.step(tau).clamped);
  EXPECT_DOUBLE_EQ(plant.applied_torque()[4], 20.7);
}

TEST(Plant, HoldsStillUnderItsGravityTorques) {
  const RunConfig config = paper_config(1);
  simbody::SimbodyPlant plant(config.model, config.plant);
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
    simbody::SimbodyPlant plant(config.model, config.plant);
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

TEST(Trajectory, VelocityAndAccelerationAreTheDerivativesOfThePose) {
  const Eigen::Quaterniond R0(Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized()));
  ClosedCurveParams params;
  params.tilt_axis = Vector3(0.3, -1, 0.5);  // the trajectory makes it unit
  const Vector3 u = params.tilt_axis.normalized();
  const ClosedCurveTrajectory curve(Vector3(-0.5, 0, 0.7), R0.toRotationMatrix(), params, Task::pose);
  double largest_tilt = 0;
  for (double t = 0.3; t < 10.0; t += 0.7) {
    TaskSetpoint a, b, c;
    const double h = 1e-5;
    curve.sample(t - h, a);
    curve.sample(t, b);
    curve.sample(t + h, c);
    // omega_d: the rotation from a's orientation to c's, in B, over 2h.
    const Eigen::AngleAxisd turn(c.orientation * a.orientation.conjugate());
    Vector6 rate;
    rate << (c.x - a.x) / (2 * h), turn.axis() * turn.angle() / (2 * h);
    EXPECT_TRUE(close(b.xd, VectorM(rate), 1e-7, 1e-9)) << t;
    EXPECT_TRUE(close(b.xdd, ((c.xd - a.xd) / (2 * h)).eval(), 1e-7, 1e-9)) << t;
    // A swing about u, bounded by the tilt.
    const Eigen::AngleAxisd swing(b.orientation * R0.conjugate());
    EXPECT_LT((swing.axis().cross(u)).norm() * swing.angle(), 1e-12) << t;
    largest_tilt = std::max(largest_tilt, swing.angle());
  }
  EXPECT_LE(largest_tilt, params.tilt + 1e-12);
  EXPECT_GT(largest_tilt, 0.9 * params.tilt);
  TaskSetpoint end;
  curve.sample(params.duration, end);
  EXPECT_LT(end.orientation.angularDistance(R0) + end.xd.norm() + end.xdd.norm(), 1e-12);
}

TEST(Trajectory, APositionSetPointIsThePosesPositionRowsBitForBit) {
  const Eigen::Quaterniond R0(Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized()));
  const Vector3 p0(-0.5, 0, 0.7);
  const ClosedCurveTrajectory pose(p0, R0.toRotationMatrix(), ClosedCurveParams{}, Task::pose);
  const ClosedCurveTrajectory position(p0, R0.toRotationMatrix(), ClosedCurveParams{}, Task::position);
  for (double t = 0; t <= 11.0; t += 0.37) {
    TaskSetpoint a, b;
    pose.sample(t, a);
    position.sample(t, b);
    ASSERT_EQ(b.xd.size(), 3);
    ASSERT_EQ(b.xdd.size(), 3);
    EXPECT_EQ(VectorM(a.x), VectorM(b.x)) << t;
    EXPECT_EQ(VectorM(a.xd.head<3>()), b.xd) << t;
    EXPECT_EQ(VectorM(a.xdd.head<3>()), b.xdd) << t;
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
