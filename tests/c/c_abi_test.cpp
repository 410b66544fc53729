// The C ABI against the C++ core it wraps: every query and the controller bit for bit, on
// seeded random states and every subtask; the error paths (NULL, NaN, missing URDF, unknown
// subtask, bad gains) with their codes and messages.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "subtask.h"
#include "subtask/runtime/run_config.hpp"
#include "subtask/subtask_controller.hpp"
#include "../test_support.hpp"

namespace subtask {
namespace {

using test::lwa4d;

struct Handles {
  Handles() {
    EXPECT_EQ(subtask_model_load(test::source_path("robots/lwa4d.urdf").c_str(), nullptr, nullptr, &model), SUBTASK_OK)
        << subtask_last_error();
  }
  ~Handles() {
    subtask_controller_free(controller);
    subtask_model_free(model);
  }
  subtask_model* model = nullptr;
  subtask_controller* controller = nullptr;
};

// Seeded random states (q inside the limits, |qd| up to 1 rad/s).
std::vector<std::pair<VectorN, VectorN>> states(int count) {
  test::RandomStates random(lwa4d(), 11);
  std::vector<std::pair<VectorN, VectorN>> out;
  for (int s = 0; s < count; ++s) {
    VectorN q = random.q();
    out.emplace_back(q, random.qd());
  }
  return out;
}

template <typename Matrix>
bool equal_row_major(const Matrix& a, const std::vector<double>& b) {
  for (int r = 0; r < a.rows(); ++r) {
    for (int c = 0; c < a.cols(); ++c) {
      if (a(r, c) != b[static_cast<std::size_t>(r * a.cols() + c)]) return false;
    }
  }
  return true;
}

TEST(CAbi, ModelQueriesEqualTheCore) {
  Handles h;
  ASSERT_EQ(subtask_model_dof(h.model), 7);
  EXPECT_STREQ(subtask_model_joint_name(h.model, 0), lwa4d().joint(0).name.c_str());
  EXPECT_EQ(subtask_model_joint_name(h.model, 7), nullptr);
  std::vector<double> lower(7), upper(7), velocity(7), effort(7);
  ASSERT_EQ(subtask_model_limits(h.model, lower.data(), upper.data(), velocity.data(), effort.data()), SUBTASK_OK);
  EXPECT_EQ(effort[3], lwa4d().joint(3).limits.effort);
  Kinematics kin;
  Dynamics dyn;
  for (const auto& [q, qd] : states(20)) {
    update_kinematics(lwa4d(), q, kin);
    update_velocity_kinematics(qd, kin);
    dyn.update(lwa4d(), kin);
    MatrixN M;
    VectorN G, Cqd;
    dyn.mass_matrix(kin, M);
    dyn.gravity_torques(kin, lwa4d().gravity_B, G);
    dyn.coriolis_torques(kin, Cqd);
    std::vector<double> p(3), R(9), J(42), Mc(49), Gc(7), Cc(7);
    double w = 0.0;
    ASSERT_EQ(subtask_model_ee_position(h.model, q.data(), p.data()), SUBTASK_OK);
    ASSERT_EQ(subtask_model_ee_rotation(h.model, q.data(), R.data()), SUBTASK_OK);
    ASSERT_EQ(subtask_model_jacobian(h.model, q.data(), J.data()), SUBTASK_OK);
    ASSERT_EQ(subtask_model_mass_matrix(h.model, q.data(), Mc.data()), SUBTASK_OK);
    ASSERT_EQ(subtask_model_gravity(h.model, q.data(), Gc.data()), SUBTASK_OK);
    ASSERT_EQ(subtask_model_coriolis(h.model, q.data(), qd.data(), Cc.data()), SUBTASK_OK);
    ASSERT_EQ(subtask_model_manipulability(h.model, q.data(), &w), SUBTASK_OK);
    EXPECT_TRUE(equal_row_major(kin.p_BE, p));
    EXPECT_TRUE(equal_row_major(kin.R_BE, R));
    EXPECT_TRUE(equal_row_major(kin.J_BE, J));
    EXPECT_TRUE(equal_row_major(M, Mc));
    EXPECT_TRUE(equal_row_major(G, Gc));
    EXPECT_TRUE(equal_row_major(Cqd, Cc));
    const auto Jp = kin.J_BE.topRows(3);
    EXPECT_NEAR(w, std::sqrt((Jp * Jp.transpose()).determinant()), 1e-12);
  }
}

TEST(CAbi, ControllerEqualsTheCoreBitForBit) {
  Handles h;
  for (const char* name : {"none", "min_motion", "manipulability", "joint_limits"}) {
    for (const int law : {SUBTASK_NULL_SPACE_LAW_PAPER, SUBTASK_NULL_SPACE_LAW_EXACT}) {
      subtask_controller_params params;
      subtask_controller_params_default(&params);
      EXPECT_EQ(params.null_space_law, SUBTASK_NULL_SPACE_LAW_PAPER);
      params.subtask = name;
      params.coriolis_compensation = 1;
      params.null_space_law = law;
      subtask_controller* c = nullptr;
      ASSERT_EQ(subtask_controller_new(h.model, &params, &c), SUBTASK_OK) << subtask_last_error();
      ControllerParams core;
      core.kp = params.kp;
      core.kv = params.kv;
      core.K_N = VectorN::Constant(7, params.K_N);
      core.coriolis_compensation = true;
      core.null_space_law = law == SUBTASK_NULL_SPACE_LAW_EXACT ? NullSpaceLaw::exact : NullSpaceLaw::paper;
      SubtaskGains gains;
      SubtaskController reference(lwa4d(), core, make_subtask(name, gains));
      for (const auto& [q, qd] : states(100)) {
        Kinematics kin;
        update_kinematics(lwa4d(), q, kin);
        const Vector3 x_d = kin.p_BE + Vector3(0.01, -0.02, 0.005), xd_d(0.1, 0.0, -0.1), xdd_d(0.0, 0.5, 0.0);
        VectorN tau_ref;
        ControllerStatus s_ref;
        ASSERT_TRUE(reference.update(q, qd, TaskSetpoint{x_d, xd_d, xdd_d}, tau_ref, s_ref));
        std::vector<double> tau(7);
        subtask_controller_status s;
        ASSERT_EQ(subtask_controller_update(c, q.data(), qd.data(), x_d.data(), xd_d.data(), xdd_d.data(), tau.data(), &s),
                  SUBTASK_OK);
        ASSERT_TRUE(equal_row_major(tau_ref, tau)) << name << ", law " << law;
        EXPECT_EQ(s.e[2], s_ref.e[2]);
        EXPECT_EQ(s.eN_dot[6], s_ref.eN_dot[6]);
        EXPECT_EQ(s.manipulability, s_ref.manipulability);
        EXPECT_EQ(s.damped != 0, s_ref.damped);
      }
      subtask_controller_free(c);
    }
  }
}

// Runs `c` and the C++ controller a config describes side by side on seeded states: the same
// torques and status, bit for bit. Returns how many steps were damped.
int expect_equal_to_configs(subtask_controller* c, const runtime::RunConfig& config, const std::string& what) {
  const runtime::ControllerConfig& cc = config.controller;
  SubtaskController reference(config.model, cc.params, make_subtask(cc.subtask, cc.gains));
  int damped = 0;
  for (const auto& [q, qd] : states(100)) {
    Kinematics kin;
    update_kinematics(config.model, q, kin);
    const Vector3 x_d = kin.p_BE + Vector3(0.01, -0.02, 0.005), xd_d(0.1, 0.0, -0.1), xdd_d(0.0, 0.5, 0.0);
    VectorN tau_ref;
    ControllerStatus s_ref;
    EXPECT_TRUE(reference.update(q, qd, TaskSetpoint{x_d, xd_d, xdd_d}, tau_ref, s_ref));
    std::vector<double> tau(7);
    subtask_controller_status s;
    EXPECT_EQ(subtask_controller_update(c, q.data(), qd.data(), x_d.data(), xd_d.data(), xdd_d.data(), tau.data(), &s),
              SUBTASK_OK);
    EXPECT_TRUE(equal_row_major(tau_ref, tau)) << what;
    EXPECT_EQ(s.eN_dot[6], s_ref.eN_dot[6]) << what;
    damped += s.damped;
  }
  return damped;
}

// Settings the C ABI's params struct cannot hold, each away from its default.
const std::vector<std::vector<const char*>> kUnusualConfigs{
    {"controller.subtask=joint_limits", "controller.joint_limit_gain=3", "controller.sigma_threshold=0.3",
     "controller.lambda_max=0.05", "controller.K_N=[10,20,30,40,50,60,70]", "robot.tool_offset=[0,0,0.12]",
     "controller.null_space_law=exact"},
    {"controller.subtask=manipulability", "controller.k=500", "controller.kp=300", "controller.kv=40",
     "controller.coriolis_compensation=true"}};

TEST(CAbi, AConfigsControllerIsTheOneControllerNodeRunsBitForBit) {
  const std::string path = test::source_path("configs/paper_sim1.json");
  for (const auto& sets : kUnusualConfigs) {
    const runtime::RunConfig config = runtime::load_run_config(path, {sets.begin(), sets.end()});
    subtask_controller* c = nullptr;
    ASSERT_EQ(subtask_controller_from_config(path.c_str(), sets.data(), static_cast<int>(sets.size()), &c), SUBTASK_OK)
        << subtask_last_error();
    const int damped = expect_equal_to_configs(c, config, sets[0]);
    subtask_controller_free(c);
    if (config.controller.params.damping.sigma_threshold == 0.3) {
      EXPECT_GT(damped, 0);  // the damping is exercised
    }

    subtask_model* model = nullptr;
    ASSERT_EQ(subtask_model_from_config(path.c_str(), sets.data(), static_cast<int>(sets.size()), &model), SUBTASK_OK);
    const VectorN q = states(1)[0].first;
    Kinematics kin;
    update_kinematics(config.model, q, kin);
    std::vector<double> p(3);
    ASSERT_EQ(subtask_model_ee_position(model, q.data(), p.data()), SUBTASK_OK);
    EXPECT_TRUE(equal_row_major(kin.p_BE, p));  // the tool offset included
    subtask_model_free(model);
  }
}

TEST(CAbi, SetGainReachesEveryGainOfTheConfig) {
  const std::string path = test::source_path("configs/paper_sim1.json");
  const auto& sets = kUnusualConfigs[0];
  subtask_controller* c = nullptr;
  const char* tool[] = {"robot.tool_offset=[0,0,0.12]", "controller.null_space_law=exact"};
  ASSERT_EQ(subtask_controller_from_config(path.c_str(), tool, 2, &c), SUBTASK_OK) << subtask_last_error();
  const double K_N[7] = {10, 20, 30, 40, 50, 60, 70}, three = 3, threshold = 0.3, lambda = 0.05;
  EXPECT_EQ(subtask_controller_set_gain(c, "joint_limit_gain", &three, 1), SUBTASK_OK) << subtask_last_error();
  EXPECT_EQ(subtask_controller_set_gain(c, "sigma_threshold", &threshold, 1), SUBTASK_OK);
  EXPECT_EQ(subtask_controller_set_gain(c, "lambda_max", &lambda, 1), SUBTASK_OK);
  EXPECT_EQ(subtask_controller_set_gain(c, "K_N", K_N, 7), SUBTASK_OK);
  EXPECT_EQ(subtask_controller_set_subtask(c, "joint_limits"), SUBTASK_OK);
  expect_equal_to_configs(c, runtime::load_run_config(path, {sets.begin(), sets.end()}), "set one by one");

  // Refused, naming the key and the range, and nothing changes.
  const double big = 2e6, two[2] = {1, 2}, nan = std::nan("");
  EXPECT_EQ(subtask_controller_set_gain(c, "kp", &big, 1), SUBTASK_E_ARGUMENT);
  EXPECT_STREQ(subtask_last_error(), "subtask_controller_set_gain: controller.kp: 2e+06 is outside the allowed range [0, 1e+06]");
  EXPECT_EQ(subtask_controller_set_gain(c, "K_N", &nan, 1), SUBTASK_E_ARGUMENT);
  EXPECT_EQ(subtask_controller_set_gain(c, "kv", two, 2), SUBTASK_E_ARGUMENT);
  EXPECT_STREQ(subtask_last_error(), "subtask_controller_set_gain: controller.kv: takes 1 value, got 2");
  EXPECT_EQ(subtask_controller_set_gain(c, "K_N", two, 2), SUBTASK_E_ARGUMENT);
  EXPECT_EQ(subtask_controller_set_gain(c, "kq", &three, 1), SUBTASK_E_ARGUMENT);
  EXPECT_STREQ(subtask_last_error(), "subtask_controller_set_gain: controller.kq: not a config key");
  EXPECT_EQ(subtask_controller_set_gain(c, "subtask", &three, 1), SUBTASK_E_ARGUMENT);
  EXPECT_EQ(subtask_controller_set_gain(c, "kp", nullptr, 1), SUBTASK_E_ARGUMENT);
  EXPECT_EQ(subtask_controller_set_gain(c, "kp", &three, 0), SUBTASK_E_ARGUMENT);
  expect_equal_to_configs(c, runtime::load_run_config(path, {sets.begin(), sets.end()}), "after the refusals");
  subtask_controller_free(c);

  subtask_controller* none = reinterpret_cast<subtask_controller*>(1);
  EXPECT_EQ(subtask_controller_from_config("/nonexistent/run.json", nullptr, 0, &none), SUBTASK_E_FILE);
  EXPECT_EQ(none, nullptr);
  EXPECT_NE(std::string(subtask_last_error()).find("/nonexistent/run.json"), std::string::npos) << subtask_last_error();
  const char* bad[] = {"controller.kp=-1"};
  EXPECT_EQ(subtask_controller_from_config(path.c_str(), bad, 1, &none), SUBTASK_E_FILE);
  EXPECT_NE(std::string(subtask_last_error()).find("controller.kp"), std::string::npos) << subtask_last_error();
  EXPECT_EQ(subtask_controller_from_config(path.c_str(), nullptr, 1, &none), SUBTASK_E_ARGUMENT);
  EXPECT_EQ(subtask_controller_from_config(nullptr, nullptr, 0, &none), SUBTASK_E_ARGUMENT);
}

// The pose task through subtask_controller_update_setpoint(): the C++ controller's torques and
// errors, bit for bit; a position-task controller takes the same struct's position rows.
TEST(CAbi, PoseTaskControllerEqualsTheCore) {
  Handles h;
  for (const int task : {SUBTASK_TASK_POSITION, SUBTASK_TASK_POSE}) {
    subtask_controller_params params;
    subtask_controller_params_default(&params);
    EXPECT_EQ(params.task, SUBTASK_TASK_POSITION);
    params.task = task;
    params.subtask = "manipulability";
    subtask_controller* c = nullptr;
    ASSERT_EQ(subtask_controller_new(h.model, &params, &c), SUBTASK_OK) << subtask_last_error();
    ControllerParams core;
    core.task = task == SUBTASK_TASK_POSE ? Task::pose : Task::position;
    SubtaskController reference(lwa4d(), core, make_subtask("manipulability", SubtaskGains{}));
    for (const auto& [q, qd] : states(50)) {
      Kinematics kin;
      update_kinematics(lwa4d(), q, kin);
      subtask_task_setpoint sp{};
      sp.pose = 1;
      const Eigen::Quaterniond R_d = Eigen::Quaterniond(kin.R_BE) * Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Vector3::UnitY()));
      const double x[3] = {kin.p_BE.x() + 0.01, kin.p_BE.y(), kin.p_BE.z() - 0.01}, xd[3] = {0.1, 0, 0},
                   xdd[3] = {0, 0.5, 0}, omega[3] = {0, 0.2, -0.1}, alpha[3] = {0.3, 0, 0},
                   orientation[4] = {R_d.w(), R_d.x(), R_d.y(), R_d.z()};
      std::copy(x, x + 3, sp.x);
      std::copy(xd, xd + 3, sp.xd);
      std::copy(xdd, xdd + 3, sp.xdd);
      std::copy(omega, omega + 3, sp.omega);
      std::copy(alpha, alpha + 3, sp.alpha);
      std::copy(orientation, orientation + 4, sp.orientation);
      TaskSetpoint ref_sp{Vector3(x), VectorM(6), VectorM(6), R_d};
      ref_sp.xd << xd[0], xd[1], xd[2], omega[0], omega[1], omega[2];
      ref_sp.xdd << xdd[0], xdd[1], xdd[2], alpha[0], alpha[1], alpha[2];
      VectorN tau_ref;
      ControllerStatus s_ref;
      ASSERT_TRUE(reference.update(q, qd, ref_sp, tau_ref, s_ref));
      std::vector<double> tau(7);
      subtask_controller_status s;
      ASSERT_EQ(subtask_controller_update_setpoint(c, q.data(), qd.data(), &sp, tau.data(), &s), SUBTASK_OK)
          << subtask_last_error();
      ASSERT_TRUE(equal_row_major(tau_ref, tau)) << task;
      EXPECT_EQ(s.e[0], s_ref.e[0]);
      if (task == SUBTASK_TASK_POSE) {
        EXPECT_EQ(s.e_o[1], s_ref.e[4]);
        EXPECT_EQ(s.ed_o[2], s_ref.ed[5]);
      } else {
        EXPECT_EQ(s.e_o[1], 0.0);
      }
    }
    // A pose controller: not through the position-only update, nor without the pose part.
    if (task == SUBTASK_TASK_POSE) {
      double tau[7], zero[7] = {0, 0, 0, 0, 0, 0, 0};
      EXPECT_EQ(subtask_controller_update(c, zero, zero, zero, zero, zero, tau, nullptr), SUBTASK_E_ARGUMENT);
      EXPECT_NE(std::string(subtask_last_error()).find("subtask_controller_update_setpoint()"), std::string::npos);
      subtask_task_setpoint sp{};
      sp.orientation[0] = 1;
      EXPECT_EQ(subtask_controller_update_setpoint(c, zero, zero, &sp, tau, nullptr), SUBTASK_E_ARGUMENT);
      EXPECT_NE(std::string(subtask_last_error()).find("pose part"), std::string::npos) << subtask_last_error();
      sp.pose = 1;
      EXPECT_EQ(subtask_controller_update_setpoint(c, zero, zero, &sp, tau, nullptr), SUBTASK_OK);
      sp.orientation[0] = 0;
      EXPECT_EQ(subtask_controller_update_setpoint(c, zero, zero, &sp, tau, nullptr), SUBTASK_E_ARGUMENT);
      sp.orientation[0] = std::nan("");
      EXPECT_EQ(subtask_controller_update_setpoint(c, zero, zero, &sp, tau, nullptr), SUBTASK_E_NOT_FINITE);
      for (double t : tau) EXPECT_EQ(t, 0.0);
    }
    subtask_controller_free(c);
  }
  subtask_controller_params params;
  subtask_controller_params_default(&params);
  params.task = 2;
  subtask_controller* c = nullptr;
  EXPECT_EQ(subtask_controller_new(h.model, &params, &c), SUBTASK_E_ARGUMENT);
  EXPECT_NE(std::string(subtask_last_error()).find("task must be"), std::string::npos);
}

TEST(CAbi, ErrorsComeBackAsCodesWithMessages) {
  Handles h;
  subtask_model* missing = reinterpret_cast<subtask_model*>(1);
  EXPECT_EQ(subtask_model_load("/nonexistent/arm.urdf", nullptr, nullptr, &missing), SUBTASK_E_FILE);
  EXPECT_EQ(missing, nullptr);
  EXPECT_NE(std::string(subtask_last_error()).find("/nonexistent/arm.urdf"), std::string::npos) << subtask_last_error();
  EXPECT_EQ(subtask_model_load(test::source_path("robots/lwa4d.urdf").c_str(), "no_such_link", nullptr, &missing),
            SUBTASK_E_FILE);
  EXPECT_EQ(subtask_model_load(nullptr, nullptr, nullptr, &missing), SUBTASK_E_ARGUMENT);
  EXPECT_STREQ(subtask_last_error(), "subtask_model_load: urdf_path is NULL");
  EXPECT_EQ(subtask_model_dof(nullptr), SUBTASK_E_ARGUMENT);

  double q[7] = {0, 0, 0, 0, 0, 0, 0}, p[3];
  q[4] = std::nan("");
  EXPECT_EQ(subtask_model_ee_position(h.model, q, p), SUBTASK_E_NOT_FINITE);
  EXPECT_STREQ(subtask_last_error(), "subtask_model_ee_position: q is not finite");
  EXPECT_EQ(subtask_model_jacobian(h.model, nullptr, p), SUBTASK_E_ARGUMENT);

  subtask_controller_params params;
  subtask_controller_params_default(&params);
  EXPECT_STREQ(params.subtask, "none");  // the config's default
  EXPECT_EQ(params.kp, 100.0);
  EXPECT_EQ(params.K_N, 100.0);
  EXPECT_EQ(params.k, 50.0);
  params.subtask = "fastest";
  EXPECT_EQ(subtask_controller_new(h.model, &params, &h.controller), SUBTASK_E_ARGUMENT);
  EXPECT_NE(std::string(subtask_last_error()).find("unknown subtask 'fastest' (known: "), std::string::npos);
  params.subtask = "none";
  params.kv = -1.0;
  EXPECT_EQ(subtask_controller_new(h.model, &params, &h.controller), SUBTASK_E_ARGUMENT);
  EXPECT_STREQ(subtask_last_error(), "subtask_controller_new: kv must be finite and >= 0");
  params.kv = 100.0;
  ASSERT_EQ(subtask_controller_new(h.model, &params, &h.controller), SUBTASK_OK);
  double tau[7] = {1, 1, 1, 1, 1, 1, 1}, zero[3] = {0, 0, 0};
  EXPECT_EQ(subtask_controller_update(h.controller, q, zero, zero, zero, zero, tau, nullptr), SUBTASK_E_NOT_FINITE);
  EXPECT_STREQ(subtask_last_error(), "subtask_controller_update: q is not finite");
  for (double t : tau) EXPECT_EQ(t, 0.0);  // zero torque on a refused input
  EXPECT_EQ(subtask_controller_set_subtask(h.controller, "min_motion"), SUBTASK_OK);
  EXPECT_EQ(subtask_controller_set_subtask(h.controller, "bogus"), SUBTASK_E_ARGUMENT);
  subtask_model_free(nullptr);
  subtask_controller_free(nullptr);
}

}  // namespace
}  // namespace subtask
