// The plant engine "mujoco": MuJoCo compiles the URDF itself, and its model is the URDF's and
// nothing more (the compiler options and flags of subtask/mujoco/mujoco_plant.hpp). Its
// agreement with Simbody and the core over the paper's runs is in simulation_test.
#include "subtask/mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <regex>

#include "subtask/plant_engine.hpp"
#include "subtask/runtime/run_config.hpp"
#include "test_support.hpp"

namespace subtask {
namespace {

PlantParams params_for(const std::string& urdf, const std::string& engine = "mujoco") {
  PlantParams p;
  p.engine = engine;
  p.robot_description = urdf;
  return p;
}

std::string lwa4d_urdf() { return read_urdf_file(test::source_path("robots/lwa4d.urdf")); }

// The message of the ModelError that making a MuJoCo plant of (model, urdf) throws; "" if none.
std::string refusal(const RobotModel& model, const std::string& urdf) {
  try {
    mujoco::MujocoPlant plant(model, params_for(urdf));
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

// The largest joint difference [rad] between the engines "mujoco" and "core" over `steps` steps
// from (q0, qd0) under zero torque, and whether the MuJoCo arm left a position limit.
struct Comparison {
  double worst = 0.0;
  bool left_a_limit = false;
};
Comparison free_motion(const RobotModel& model, const std::string& urdf, const VectorN& q0, const VectorN& qd0,
                       int steps) {
  auto mj = make_plant(model, params_for(urdf));
  auto core = make_plant(model, params_for(urdf, "core"));
  mj->reset(q0, qd0);
  core->reset(q0, qd0);
  Comparison c;
  const VectorN zero = VectorN::Zero(model.dof);
  for (int k = 0; k < steps; ++k) {
    c.left_a_limit |= mj->step(zero).outside_limits;
    core->step(zero);
    c.worst = std::max(c.worst, (mj->q() - core->q()).cwiseAbs().maxCoeff());
  }
  return c;
}

TEST(MujocoPlant, RefusesADescriptionItCannotUseAndSaysWhy) {
  const RobotModel& arm = test::lwa4d();
  EXPECT_EQ(refusal(arm, ""),
            "mujoco: the engine compiles the URDF itself and was given none (PlantParams::robot_description)");
  EXPECT_EQ(refusal(arm, "<robot").rfind("mujoco: the robot description is not XML: ", 0), 0u) << refusal(arm, "<robot");
  EXPECT_EQ(refusal(arm, "<sdf version='1.7'/>"),
            "mujoco: the robot description is not a URDF (its root element is not <robot>)");
  // A chain that ends before the URDF does: MuJoCo would move a joint the controller never sees.
  UrdfChainOptions short_chain;
  short_chain.tip_link = "arm_6_link";
  const RobotModel six = parse_urdf(lwa4d_urdf(), "lwa4d.urdf", short_chain);
  EXPECT_EQ(refusal(six, lwa4d_urdf()), "mujoco: the URDF moves joints the chain arm_base_link to arm_6_link lacks: 'arm_7_joint'");
  // A joint MuJoCo does not know by the model's name: another robot's description.
  EXPECT_EQ(refusal(test::panda(), lwa4d_urdf()), "mujoco: joint 'panda_joint1' of the chain is not in MuJoCo's model");
  // What MuJoCo's compiler refuses comes with its own words.
  const std::string zero_mass = std::regex_replace(lwa4d_urdf(), std::regex(R"(<mass value="3.6"/>)"), R"(<mass value="0"/>)");
  EXPECT_NE(refusal(arm, zero_mass).rfind("mujoco: MuJoCo cannot compile the robot description: ", 0), std::string::npos)
      << refusal(arm, zero_mass);
}

// The URDF's <dynamics> damping and friction and its position limits act in MuJoCo by default;
// here they do not (the plant's own friction and its supervisor's limit check are the system's).
TEST(MujocoPlant, LetsTheArmPassItsLimitsUndampedAsTheCoreDoes) {
  const RobotModel& arm = test::lwa4d();
  const std::string damped = std::regex_replace(lwa4d_urdf(), std::regex(R"((<joint name="arm_[1-7]_joint" type="revolute">))"),
                                                R"($1<dynamics damping="3" friction="1"/>)");
  ASSERT_NE(damped, lwa4d_urdf());
  VectorN q0 = VectorN::Zero(arm.dof), qd0 = VectorN::Zero(arm.dof);
  q0[0] = arm.joint(0).limits.upper - 0.005;  // joint 1 at 0.4 rad/s reaches its limit in 12.5 ms
  qd0[0] = 0.4;
  q0[3] = -0.6;
  const Comparison c = free_motion(arm, damped, q0, qd0, 200);
  EXPECT_TRUE(c.left_a_limit);
  EXPECT_LT(c.worst, 1e-12);
}

// MuJoCo's gravity is in its world; the model's in the base frame, which the URDF may turn.
TEST(MujocoPlant, TakesGravityInTheBaseFrameOfATurnedBase) {
  const std::string turned = std::regex_replace(
      lwa4d_urdf(), std::regex(R"(<link name="arm_base_link"/>)"),
      R"(<link name="world"/><link name="stand"/>
         <joint name="stand_joint" type="fixed"><parent link="world"/><child link="stand"/><origin xyz="0.1 0 0.5" rpy="0.4 -0.7 0.2"/></joint>
         <joint name="base_joint" type="fixed"><parent link="stand"/><child link="arm_base_link"/><origin xyz="0 0 0" rpy="0 0.3 1.1"/></joint>
         <link name="arm_base_link"/>)");
  UrdfChainOptions from_base;
  from_base.base_link = "arm_base_link";
  const RobotModel arm = parse_urdf(turned, "turned.urdf", from_base);
  test::RandomStates states(arm, 7);
  for (int trial = 0; trial < 5; ++trial) {
    EXPECT_LT(free_motion(arm, turned, states.q(), states.qd(0.3), 100).worst, 1e-12) << "trial " << trial;
  }
}

// The one difference from the other engines larger than roundoff: MuJoCo keeps each inertia in
// its principal axes, found by an iterative eigensolver with a tolerance (mju_eig3), and the
// Panda's inertias, which have products of inertia, come back changed by up to 3.5e-8 of
// themselves (the LWA 4D's are diagonal and come back exact). With the products removed the
// Panda agrees to roundoff too.
TEST(MujocoPlant, DiffersFromTheCoreOnlyByItsDiagonalisedInertias) {
  const std::string urdf = read_urdf_file(test::source_path("robots/panda.urdf"));
  const std::string diagonal = std::regex_replace(urdf, std::regex(R"(i(xy|xz|yz)="[^"]*")"), R"(i$1="0")");
  ASSERT_NE(diagonal, urdf);
  const RobotModel arm = parse_urdf(urdf, "panda.urdf"), diagonal_arm = parse_urdf(diagonal, "diagonal.urdf");
  test::RandomStates states(arm, 11);
  const VectorN q0 = states.q(), qd0 = states.qd(0.5);
  const double as_published = free_motion(arm, urdf, q0, qd0, 1000).worst;
  const double without_products = free_motion(diagonal_arm, diagonal, q0, qd0, 1000).worst;
  std::cout << "Panda falling 1 s: " << as_published << " rad apart, " << without_products
            << " rad without products of inertia\n";
  EXPECT_LT(without_products, 1e-11);
  EXPECT_GT(as_published, 100 * without_products);  // else the docs' explanation is stale
}

// The plant steps MuJoCo's accelerations with the shared RK4 (friction at every stage, as on
// every engine). MuJoCo's own RK4 (mj_step, mjINT_RK4) on the same model takes the same step but
// for the order of its sums: q to the last bit, qd to a few ulp. An arm under a constant torque
// and no controller amplifies that: 3e-14 rad after 0.1 s, 1.3e-11 rad after 1 s.
TEST(MujocoPlant, StepsAsMujocosOwnRungeKuttaDoesButForRounding) {
  const RobotModel& arm = test::lwa4d();
  mujoco::MujocoPlant plant(arm, params_for(lwa4d_urdf()));
  const std::string file = test::temp_path("arm.urdf");
  {
    std::ofstream out(file);
    out << std::regex_replace(lwa4d_urdf(), std::regex("</robot>"),
                              R"(<mujoco><compiler balanceinertia="false" inertiafromgeom="false" fusestatic="false" discardvisual="true"/></mujoco></robot>)");
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  std::remove(file.c_str());
  ASSERT_NE(m, nullptr) << error;
  m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_CONTACT | mjDSBL_PASSIVE;
  m->opt.integrator = mjINT_RK4;
  m->opt.timestep = 1e-3;
  mjData* d = mj_makeData(m);
  ASSERT_EQ(m->nv, arm.dof);  // the LWA 4D's joints are MuJoCo's, in order
  test::RandomStates states(arm, 3);
  const VectorN q0 = states.q(), qd0 = states.qd(0.3);
  VectorN tau(arm.dof);
  for (int i = 0; i < arm.dof; ++i) tau[i] = 0.01 * arm.joint(i).limits.effort * std::sin(1.0 + i);
  plant.reset(q0, qd0);
  for (int i = 0; i < arm.dof; ++i) {
    d->qpos[i] = q0[i];
    d->qvel[i] = qd0[i];
    d->qfrc_applied[i] = tau[i];
  }
  double worst_q = 0.0, worst_qd = 0.0;
  for (int k = 0; k < 100; ++k) {
    plant.step(tau);
    mj_step(m, d);
    for (int i = 0; i < arm.dof; ++i) {
      if (k == 0) {
        EXPECT_EQ(plant.q()[i], d->qpos[i]) << "joint " << i + 1;
        EXPECT_DOUBLE_EQ(plant.qd()[i], d->qvel[i]) << "joint " << i + 1;  // within 4 ulp
      }
      worst_q = std::max(worst_q, std::abs(plant.q()[i] - d->qpos[i]));
      worst_qd = std::max(worst_qd, std::abs(plant.qd()[i] - d->qvel[i]));
    }
  }
  std::cout << "0.1 s under a constant torque: " << worst_q << " rad, " << worst_qd << " rad/s from mj_step's RK4\n";
  EXPECT_LT(worst_q, 1e-11);
  mj_deleteData(d);
  mj_deleteModel(m);
}

// A plant unlike the controller's model (plant.robot) is the edited URDF for MuJoCo too: its
// payload link and scaled inertials move the arm as they move the core's.
TEST(MujocoPlant, CarriesThePayloadAndScaledLinksOfPlantRobot) {
  const runtime::RunConfig c = runtime::load_run_config(
      test::source_path("configs/paper_sim1.json"),
      {"plant.robot.payload.mass=1.5", "plant.robot.payload.com=[0,0.02,0.04]",
       "plant.robot.payload.inertia=[0.002,0.002,0.001,0,0,0]", "plant.robot.mass_scale=[1.2,1,1,0.8,1,1,1.1]"});
  test::RandomStates states(c.plant_model, 5);
  const Comparison edited = free_motion(c.plant_model, c.plant.robot_description, states.q(), states.qd(0.3), 200);
  EXPECT_LT(edited.worst, 1e-12);
  // And it is another arm: the controller's model falls otherwise.
  test::RandomStates again(c.plant_model, 5);
  const VectorN q0 = again.q(), qd0 = again.qd(0.3);
  auto plant = make_plant(c.plant_model, params_for(c.plant.robot_description));
  auto model = make_plant(c.model, params_for(c.urdf_text));
  plant->reset(q0, qd0);
  model->reset(q0, qd0);
  for (int k = 0; k < 200; ++k) {
    plant->step(VectorN::Zero(7));
    model->step(VectorN::Zero(7));
  }
  EXPECT_GT((plant->q() - model->q()).cwiseAbs().maxCoeff(), 1e-4);
}

// A state MuJoCo would reset without a word is refused: the step is undone and reported.
TEST(MujocoPlant, UndoesAStepFromANonFiniteState) {
  const RobotModel& arm = test::lwa4d();
  mujoco::MujocoPlant plant(arm, params_for(lwa4d_urdf()));
  VectorN q = VectorN::Zero(arm.dof);
  q[2] = std::numeric_limits<double>::quiet_NaN();
  plant.reset(q, VectorN::Zero(arm.dof));
  EXPECT_TRUE(plant.step(VectorN::Zero(arm.dof)).diverged);
  EXPECT_EQ(plant.step_index(), 0);
}

}  // namespace
}  // namespace subtask
