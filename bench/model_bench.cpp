// Kinematics and dynamics of the LWA 4D: the core against Orocos KDL and Simbody, in one run.
// Prints Google Benchmark's table, then one JSON line with the medians [ns] and the ratios.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "kdl_chain.hpp"
#include "median_reporter.hpp"
#include "subtask/dynamics.hpp"
#include "subtask/simbody/simbody_arm.hpp"
#include "subtask/urdf_loader.hpp"

namespace subtask::bench {
namespace {

const RobotModel& model() {
  static const RobotModel m = load_urdf(SUBTASK_SOURCE_DIR "/robots/lwa4d.urdf");
  return m;
}

struct State {
  VectorN q, qd;
};

State sample_state() {
  std::mt19937 rng(1);
  State s{VectorN(model().dof), VectorN(model().dof)};
  for (int i = 0; i < model().dof; ++i) {
    s.q[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    s.qd[i] = std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
  }
  return s;
}

// --- the core -------------------------------------------------------------------------------

struct Core {
  State s = sample_state();
  Kinematics kin;
  Dynamics dyn;
  MatrixN M;
  VectorN G, Cqd;
};

void core_fk_jacobian(benchmark::State& st) {
  Core c;
  for (auto _ : st) {
    update_kinematics(model(), c.s.q, c.kin);
    benchmark::DoNotOptimize(c.kin.J_BE.data());
  }
}
void core_jdot(benchmark::State& st) {
  Core c;
  update_kinematics(model(), c.s.q, c.kin);
  for (auto _ : st) {
    update_velocity_kinematics(c.s.qd, c.kin);
    benchmark::DoNotOptimize(c.kin.Jdot_BE.data());
  }
}
void core_mass(benchmark::State& st) {
  Core c;
  update_kinematics(model(), c.s.q, c.kin);
  for (auto _ : st) {
    c.dyn.update(model(), c.kin);
    c.dyn.mass_matrix(c.kin, c.M);
    benchmark::DoNotOptimize(c.M.data());
  }
}
void core_gravity(benchmark::State& st) {
  Core c;
  update_kinematics(model(), c.s.q, c.kin);
  for (auto _ : st) {
    c.dyn.update(model(), c.kin);
    c.dyn.gravity_torques(c.kin, model().gravity_B, c.G);
    benchmark::DoNotOptimize(c.G.data());
  }
}
void core_coriolis(benchmark::State& st) {
  Core c;
  update_kinematics(model(), c.s.q, c.kin);
  update_velocity_kinematics(c.s.qd, c.kin);
  for (auto _ : st) {
    c.dyn.update(model(), c.kin);
    c.dyn.coriolis_torques(c.kin, c.Cqd);
    benchmark::DoNotOptimize(c.Cqd.data());
  }
}
// M + G + J from q alone: what the controller needs every step.
void core_mgj(benchmark::State& st) {
  Core c;
  for (auto _ : st) {
    update_kinematics(model(), c.s.q, c.kin);
    c.dyn.update(model(), c.kin);
    c.dyn.mass_matrix(c.kin, c.M);
    c.dyn.gravity_torques(c.kin, model().gravity_B, c.G);
    benchmark::DoNotOptimize(c.M.data());
    benchmark::DoNotOptimize(c.G.data());
  }
}

// --- Orocos KDL -----------------------------------------------------------------------------

struct Kdl {
  KDL::Chain chain = to_kdl_chain(model());
  KDL::ChainFkSolverPos_recursive fk{chain};
  KDL::ChainJntToJacSolver jac{chain};
  KDL::ChainJntToJacDotSolver jacdot{chain};
  KDL::ChainDynParam dyn{chain, KDL::Vector(0, 0, -9.81)};
  KDL::JntArray q{chain.getNrOfJoints()}, qd{chain.getNrOfJoints()}, out{chain.getNrOfJoints()};
  KDL::Frame frame;
  KDL::Jacobian J{chain.getNrOfJoints()}, Jdot{chain.getNrOfJoints()};
  KDL::JntSpaceInertiaMatrix M{static_cast<int>(chain.getNrOfJoints())};

  Kdl() {
    const State s = sample_state();
    for (int i = 0; i < model().dof; ++i) {
      q(static_cast<unsigned>(i)) = s.q[i];
      qd(static_cast<unsigned>(i)) = s.qd[i];
    }
  }
};

void kdl_fk_jacobian(benchmark::State& st) {
  Kdl k;
  for (auto _ : st) {
    k.fk.JntToCart(k.q, k.frame);
    k.jac.JntToJac(k.q, k.J);
    benchmark::DoNotOptimize(k.J.data.data());
  }
}
void kdl_jdot(benchmark::State& st) {
  Kdl k;
  const KDL::JntArrayVel qv(k.q, k.qd);
  for (auto _ : st) {
    k.jacdot.JntToJacDot(qv, k.Jdot);
    benchmark::DoNotOptimize(k.Jdot.data.data());
  }
}
void kdl_mass(benchmark::State& st) {
  Kdl k;
  for (auto _ : st) {
    k.dyn.JntToMass(k.q, k.M);
    benchmark::DoNotOptimize(k.M.data.data());
  }
}
void kdl_gravity(benchmark::State& st) {
  Kdl k;
  for (auto _ : st) {
    k.dyn.JntToGravity(k.q, k.out);
    benchmark::DoNotOptimize(k.out.data.data());
  }
}
void kdl_coriolis(benchmark::State& st) {
  Kdl k;
  for (auto _ : st) {
    k.dyn.JntToCoriolis(k.q, k.qd, k.out);
    benchmark::DoNotOptimize(k.out.data.data());
  }
}
void kdl_mgj(benchmark::State& st) {
  Kdl k;
  for (auto _ : st) {
    k.fk.JntToCart(k.q, k.frame);
    k.jac.JntToJac(k.q, k.J);
    k.dyn.JntToMass(k.q, k.M);
    k.dyn.JntToGravity(k.q, k.out);
    benchmark::DoNotOptimize(k.M.data.data());
  }
}

// --- Simbody --------------------------------------------------------------------------------

struct Sim {
  simbody::SimbodyArm arm{model()};
  State s = sample_state();
};

void simbody_fk_jacobian(benchmark::State& st) {
  Sim s;
  for (auto _ : st) benchmark::DoNotOptimize(s.arm.end_effector_jacobian(s.s.q).data());
}
void simbody_jdot(benchmark::State& st) {
  Sim s;
  for (auto _ : st) benchmark::DoNotOptimize(s.arm.end_effector_bias(s.s.q, s.s.qd).data());
}
void simbody_mass(benchmark::State& st) {
  Sim s;
  for (auto _ : st) benchmark::DoNotOptimize(s.arm.mass_matrix(s.s.q).data());
}
void simbody_gravity(benchmark::State& st) {
  Sim s;
  for (auto _ : st) benchmark::DoNotOptimize(s.arm.gravity_torques(s.s.q).data());
}
void simbody_coriolis(benchmark::State& st) {
  Sim s;
  for (auto _ : st) benchmark::DoNotOptimize(s.arm.coriolis_torques(s.s.q, s.s.qd).data());
}
void simbody_mgj(benchmark::State& st) {
  Sim s;
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.arm.mass_matrix(s.s.q).data());
    benchmark::DoNotOptimize(s.arm.gravity_torques(s.s.q).data());
    benchmark::DoNotOptimize(s.arm.end_effector_jacobian(s.s.q).data());
  }
}

// The three must compute the same thing for the timings to mean anything.
void check_kdl_agrees() {
  Core c;
  update_kinematics(model(), c.s.q, c.kin);
  update_velocity_kinematics(c.s.qd, c.kin);
  c.dyn.update(model(), c.kin);
  c.dyn.mass_matrix(c.kin, c.M);
  c.dyn.gravity_torques(c.kin, model().gravity_B, c.G);
  c.dyn.coriolis_torques(c.kin, c.Cqd);
  Kdl k;
  k.jac.JntToJac(k.q, k.J);
  k.jacdot.JntToJacDot(KDL::JntArrayVel(k.q, k.qd), k.Jdot);
  k.dyn.JntToMass(k.q, k.M);
  KDL::JntArray g(k.chain.getNrOfJoints()), cor(k.chain.getNrOfJoints());
  k.dyn.JntToGravity(k.q, g);
  k.dyn.JntToCoriolis(k.q, k.qd, cor);
  const double err = std::max({(c.kin.J_BE - k.J.data).cwiseAbs().maxCoeff(),
                               (c.kin.Jdot_BE - k.Jdot.data).cwiseAbs().maxCoeff(),
                               (c.M - k.M.data).cwiseAbs().maxCoeff(),
                               (c.G - g.data).cwiseAbs().maxCoeff(),
                               (c.Cqd - cor.data).cwiseAbs().maxCoeff()});
  std::fprintf(stderr, "core vs KDL: max abs difference %.3g\n", err);
  if (!(err < 1e-9)) {
    std::fprintf(stderr, "KDL and the core disagree: the comparison is invalid\n");
    std::exit(1);
  }
}


}  // namespace
}  // namespace subtask::bench

using namespace subtask::bench;  // NOLINT: registration macros below

#define SUBTASK_BENCH(fn) BENCHMARK(fn)->Unit(benchmark::kNanosecond)
SUBTASK_BENCH(core_fk_jacobian);
SUBTASK_BENCH(kdl_fk_jacobian);
SUBTASK_BENCH(simbody_fk_jacobian);
SUBTASK_BENCH(core_jdot);
SUBTASK_BENCH(kdl_jdot);
SUBTASK_BENCH(simbody_jdot);
SUBTASK_BENCH(core_mass);
SUBTASK_BENCH(kdl_mass);
SUBTASK_BENCH(simbody_mass);
SUBTASK_BENCH(core_gravity);
SUBTASK_BENCH(kdl_gravity);
SUBTASK_BENCH(simbody_gravity);
SUBTASK_BENCH(core_coriolis);
SUBTASK_BENCH(kdl_coriolis);
SUBTASK_BENCH(simbody_coriolis);
SUBTASK_BENCH(core_mgj);
SUBTASK_BENCH(kdl_mgj);
SUBTASK_BENCH(simbody_mgj);

int main(int argc, char** argv) {
  check_kdl_agrees();
  benchmark::Initialize(&argc, argv);
  MedianReporter collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  nlohmann::json line;
  const nlohmann::json& r = collector.results;
  for (const auto& [name, entry] : r.items()) line["median_ns"][name] = entry["ns"];
  for (const char* q : {"fk_jacobian", "jdot", "mass", "gravity", "coriolis", "mgj"}) {
    const std::string core = std::string("core_") + q;
    if (!r.contains(core)) continue;
    for (const char* other : {"kdl", "simbody"}) {
      const std::string name = std::string(other) + "_" + q;
      if (r.contains(name)) {
        line["speedup"][std::string(q) + "_vs_" + other] = r[name]["ns"].get<double>() / r[core]["ns"].get<double>();
      }
    }
  }
  std::printf("%s\n", line.dump().c_str());
  benchmark::Shutdown();
}
