#include "subtask/mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "subtask/plant_engine.hpp"

namespace subtask::mujoco {
namespace {

constexpr const char* kFile = "robot.urdf";  // the description's name in MuJoCo's virtual files

// MuJoCo's default warning handler prints and writes MUJOCO_LOG.TXT into the working folder; a
// bad state is refused before MuJoCo sees it, and a bad acceleration is read from mjData.
void quiet(const char*) {}

// The URDF with the compiler options that make MuJoCo's model the URDF's (the header says why).
std::string with_compiler_options(const std::string& urdf) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdf.data(), urdf.size()) != tinyxml2::XML_SUCCESS)
    throw ModelError(std::string("mujoco: the robot description is not XML: ") + doc.ErrorStr());
  tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::strcmp(robot->Name(), "robot") != 0)
    throw ModelError("mujoco: the robot description is not a URDF (its root element is not <robot>)");
  tinyxml2::XMLElement* extension = robot->FirstChildElement("mujoco");
  if (extension == nullptr) extension = robot->InsertNewChildElement("mujoco");
  tinyxml2::XMLElement* compiler = extension->FirstChildElement("compiler");
  if (compiler == nullptr) compiler = extension->InsertNewChildElement("compiler");
  compiler->SetAttribute("balanceinertia", "false");
  compiler->SetAttribute("inertiafromgeom", "false");
  compiler->SetAttribute("fusestatic", "false");
  compiler->SetAttribute("discardvisual", "true");
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

mjModel* compile(const std::string& urdf) {
  const std::string text = with_compiler_options(urdf);
  auto files = std::make_unique<mjVFS>();  // about 2 MB of file names: not on the stack
  mj_defaultVFS(files.get());
  if (mj_makeEmptyFileVFS(files.get(), kFile, static_cast<int>(text.size())) != 0)
    throw ModelError("mujoco: MuJoCo cannot hold the robot description in memory");
  std::memcpy(files->filedata[mj_findFileVFS(files.get(), kFile)], text.data(), text.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(kFile, files.get(), error, sizeof error);
  mj_deleteVFS(files.get());
  if (m == nullptr) throw ModelError(std::string("mujoco: MuJoCo cannot compile the robot description: ") + error);
  return m;
}

}  // namespace

struct MujocoPlant::Impl {
  Impl(const RobotModel& model, const std::string& urdf) {
    if (urdf.empty())
      throw ModelError("mujoco: the engine compiles the URDF itself and was given none (PlantParams::robot_description)");
    mju_user_warning = quiet;
    m = compile(urdf);
    d = mj_makeData(m);
    for (int i = 0; i < model.dof; ++i) {
      const std::string& name = model.joint(i).name;
      const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (j < 0) throw ModelError("mujoco: joint '" + name + "' of the chain is not in MuJoCo's model");
      if (m->jnt_type[j] != mjJNT_HINGE) throw ModelError("mujoco: joint '" + name + "' is not a hinge in MuJoCo's model");
      qpos[static_cast<std::size_t>(i)] = m->jnt_qposadr[j];
      dof[static_cast<std::size_t>(i)] = m->jnt_dofadr[j];
    }
    if (m->nv != model.dof) {
      std::string extra;
      for (int j = 0; j < m->njnt; ++j) {
        const char* name = mj_id2name(m, mjOBJ_JOINT, j);
        bool in_chain = false;
        for (int i = 0; i < model.dof; ++i) in_chain = in_chain || (name != nullptr && model.joint(i).name == name);
        if (!in_chain) extra += std::string(extra.empty() ? "" : ", ") + "'" + (name != nullptr ? name : "?") + "'";
      }
      throw ModelError("mujoco: the URDF moves joints the chain " + model.base_link + " to " + model.tip_link +
                       " lacks: " + extra);
    }
    m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_CONTACT | mjDSBL_PASSIVE;
    // The model's gravity is in its base frame; MuJoCo's in its world, where the base may sit
    // turned (welded under the URDF's root).
    const int base = mj_name2id(m, mjOBJ_BODY, model.base_link.c_str());
    if (base < 0) throw ModelError("mujoco: the base link '" + model.base_link + "' is not a body of MuJoCo's model");
    mj_kinematics(m, d);
    const double* R = d->xmat + 9 * base;  // row-major, base axes in world
    for (int r = 0; r < 3; ++r)
      m->opt.gravity[r] = R[3 * r] * model.gravity_B[0] + R[3 * r + 1] * model.gravity_B[1] + R[3 * r + 2] * model.gravity_B[2];
  }
  ~Impl() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::array<int, kMaxJoints> qpos{}, dof{};  // joint i's addresses in qpos and in qvel, qacc
};

MujocoPlant::MujocoPlant(const RobotModel& model, PlantParams params)
    : FixedStepPlant(model, params), impl_(std::make_unique<Impl>(model, params.robot_description)) {}

MujocoPlant::~MujocoPlant() = default;

void MujocoPlant::forward_dynamics(const VectorN& q, const VectorN& qd, const VectorN& tau, VectorN& qdd) {
  Impl& p = *impl_;
  const int n = model_.dof;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(q[i]) || !std::isfinite(qd[i]) || !std::isfinite(tau[i]))
      throw std::domain_error("mujoco: a non-finite state or torque");
    const auto s = static_cast<std::size_t>(i);
    p.d->qpos[p.qpos[s]] = q[i];
    p.d->qvel[p.dof[s]] = qd[i];
    p.d->qfrc_applied[p.dof[s]] = tau[i];
  }
  mj_forward(p.m, p.d);
  qdd.resize(n);
  for (int i = 0; i < n; ++i) {
    qdd[i] = p.d->qacc[p.dof[static_cast<std::size_t>(i)]];
    if (!std::isfinite(qdd[i])) throw std::domain_error("mujoco: a non-finite acceleration");
  }
}

namespace {
const PlantEngineRegistration mujoco_engine{
    "mujoco", [](const RobotModel& m, const PlantParams& p) { return std::make_unique<MujocoPlant>(m, p); }};
}  // namespace

}  // namespace subtask::mujoco
