// Proves the 1 kHz hot path makes no heap allocation: every malloc (which operator new and
// Eigen's allocator both use) is counted while the kinematics and dynamics run.
#include <atomic>
#include <cstddef>

#include "subtask/dynamics.hpp"
#include "subtask/manipulability.hpp"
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

TEST(HotPath, TheCounterSeesAllocations) {
  const long before = g_allocations.load();
  Eigen::VectorXd heap(64);  // dynamic size: must allocate
  heap.setZero();
  EXPECT_GT(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace subtask
