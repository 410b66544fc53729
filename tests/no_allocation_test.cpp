// Proves the 1 kHz hot path makes no heap allocation: every malloc (which operator new and
// Eigen's allocator both use) is counted while the kinematics and dynamics run.
#include <atomic>
#include <cstddef>

#include "subtask/dynamics.hpp"
#include "subtask/manipulability.hpp"
#include "subtask/plant_node/realtime_loop.hpp"
#include "subtask/plant_node/simulated_arm.hpp"
#include "subtask/subtask_controller.hpp"
#include "subtask.h"
#include "test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// glibc's own entry points, wrapped so that the whole process's allocations are counted.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);

void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
}

namespace subtask {
namespace {

TEST(HotPath, KinematicsAndDynamicsDoNotAllocate) {
  test::RandomStates states(test::lwa4d());
  const VectorN q = states.q();
  const VectorN qd = states.qd();
  const VectorN qdd = states.qd();
  Kinematics kin;
  JacobianHessian hessian;
  Manipulability manip;
  Dynamics dyn;
  MatrixN M;
  VectorN G, Cqd, tau;

  const long before = g_allocations.load();
  update_kinematics(test::lwa4d(), q, kin);
  update_velocity_kinematics(qd, kin);
  update_jacobian_hessian(kin, true, hessian);
  compute_manipulability(kin, hessian, TaskRows{0, 3}, true, manip);
  compute_manipulability(kin, hessian, TaskRows{0, 6}, true, manip);
  dyn.update(test::lwa4d(), kin);
  dyn.mass_matrix(kin, M);
  dyn.gravity_torques(kin, test::lwa4d().gravity_B, G);
  dyn.coriolis_torques(kin, Cqd);
  dyn.inverse_dynamics(kin, qdd, test::lwa4d().gravity_B, tau);
  const long during = g_allocations.load() - before;

  EXPECT_EQ(during, 0);
  EXPECT_TRUE(tau.allFinite() && manip.gradient_dot.allFinite());
}

class EverySubtask : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySubtask, ControllerUpdateAndPseudoInverseDoNotAllocate) {
  ControllerParams params;
  params.coriolis_compensation = true;
  SubtaskController controller(test::lwa4d(), params, make_subtask(GetParam(), SubtaskGains{}));
  ControllerParams exact_params = params;
  exact_params.null_space_law = NullSpaceLaw::exact;
  SubtaskController exact(test::lwa4d(), exact_params, make_subtask(GetParam(), SubtaskGains{}));
  test::RandomStates states(test::lwa4d());
  const TaskSetpoint setpoint{Vector3(-0.4, 0.1, 0.6), Vector3(0.01, 0, 0), Vector3(0, 0.1, 0)};
  VectorN tau;
  ControllerStatus status;
  PseudoInverse pinv;
  Kinematics kin;
  const DampingParams damped{0.5, 0.05};  // every state damped: the other branch
  bool ok = true;

  const long before = g_allocations.load();
  for (int s = 0; s < 20; ++s) {
    const VectorN q = states.q();
    const VectorN qd = states.qd();
    ok = controller.update(q, qd, setpoint, tau, status) && ok;
    ok = exact.update(q, qd, setpoint, tau, status) && ok;
    update_kinematics(test::lwa4d(), q, kin);
    compute_pseudo_inverse(kin.J_BE.topRows(3), damped, pinv);
  }
  const long during = g_allocations.load() - before;

  EXPECT_EQ(during, 0);
  EXPECT_TRUE(ok && tau.allFinite() && pinv.damped);
}

INSTANTIATE_TEST_SUITE_P(Subtasks, EverySubtask,
                         ::testing::Values("none", "min_motion", "manipulability", "joint_limits"));

TEST(HotPath, TheCAbiControllerUpdateDoesNotAllocate) {
  subtask_model* model = nullptr;
  subtask_controller* controller = nullptr;
  ASSERT_EQ(subtask_model_load(test::source_path("robots/lwa4d.urdf").c_str(), nullptr, nullptr, &model), SUBTASK_OK);
  subtask_controller_params params;
  subtask_controller_params_default(&params);
  ASSERT_EQ(subtask_controller_new(model, &params, &controller), SUBTASK_OK);
  test::RandomStates states(test::lwa4d());
  const double x_d[3] = {-0.4, 0.1, 0.6}, xd_d[3] = {0.01, 0, 0}, xdd_d[3] = {0, 0.1, 0};
  double tau[7];
  subtask_controller_status status;
  int failures = 0;

  const long before = g_allocations.load();
  for (int s = 0; s < 20; ++s) {
    const VectorN q = states.q();  // fixed capacity: on the stack
    const VectorN qd = states.qd();
    failures += subtask_controller_update(controller, q.data(), qd.data(), x_d, xd_d, xdd_d, tau, &status) != SUBTASK_OK;
  }
  const long during = g_allocations.load() - before;

  EXPECT_EQ(during, 0);
  EXPECT_EQ(failures, 0);
  subtask_controller_free(controller);
  subtask_model_free(model);
}

// The realtime plant loop's ticks: the newest command from its LatestValue, the watchdog, the
// supervisor, the simulated arm (the core's engine) and the tick into its SampleQueue.
TEST(HotPath, TheRealtimePlantLoopDoesNotAllocate) {
  const runtime::RunConfig c = runtime::load_run_config(
      test::source_path("configs/paper_sim1.json"),
      {"mode=realtime", "plant.engine=core", "plant.command_timeout=60", "duration=0.5"});
  plant_node::SimulatedArm arm(c, false);  // paced by nothing: as fast as it steps
  SafetySupervisor safety(c.model, c.safety, c.plant.dt);
  runtime::LatestValue<runtime::JointTorque> commands;
  runtime::SampleQueue<plant_node::PlantTick> ticks(1024);
  plant_node::RealtimeLoop loop(arm, safety, c, commands, ticks, "controller_node");
  HoldTorque hold(c.model, c.plant.dt);
  const runtime::JointTorque first{0, 0.0, hold(c.q0, VectorN::Zero(c.model.dof))};  // the arm at rest
  const runtime::JointState state0{0, 0.0, c.q0, VectorN::Zero(c.model.dof)};
  long polls = 0;
  const std::function<bool()> stop = [&] {
    if (++polls % 10 == 0) commands.write(runtime::JointTorque{polls, 0.0, first.tau});  // a controller
    return false;
  };

  const long before = g_allocations.load();
  const plant_node::RealtimeReport r = loop.run(first, state0, stop);
  const long during = g_allocations.load() - before;

  EXPECT_EQ(during, 0);
  EXPECT_EQ(r.ticks, 500);
  EXPECT_EQ(r.unpublished, 0u);
  EXPECT_FALSE(safety.tripped()) << safety.reason();
}

TEST(HotPath, TheCounterSeesAllocations) {
  const long before = g_allocations.load();
  Eigen::VectorXd heap(64);  // dynamic size: must allocate
  heap.setZero();
  EXPECT_GT(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace subtask
