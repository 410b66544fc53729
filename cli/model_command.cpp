// `subtask model URDF [--q a,b,...] [--deg] [--base LINK] [--tip LINK] [--tool-offset x,y,z]`
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "subtask/kinematics.hpp"
#include "subtask/manipulability.hpp"
#include "subtask/task.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/urdf_loader.hpp"

namespace subtask::cli {
namespace {

struct ModelOptions {
  std::string path;
  std::vector<double> q;  // [rad], or [deg] with `degrees`
  bool degrees = false;
  std::vector<double> tool_offset;  // [m], in the tip link's frame
  UrdfChainOptions chain;
};

int print_model(const ModelOptions& o) {
  RobotModel model;
  VectorN q;
  try {
    UrdfChainOptions chain = o.chain;
    if (!o.tool_offset.empty()) {
      if (o.tool_offset.size() != 3) throw std::invalid_argument("--tool-offset takes 3 values, x,y,z [m]");
      chain.p_TE = Vector3(o.tool_offset[0], o.tool_offset[1], o.tool_offset[2]);
      if (!chain.p_TE.allFinite()) throw std::invalid_argument("--tool-offset is not finite");
    }
    model = load_urdf(o.path, chain);
    q.setZero(model.dof);
    if (!o.q.empty() && static_cast<int>(o.q.size()) != model.dof) {
      throw std::invalid_argument("--q has " + std::to_string(o.q.size()) + " values; the chain has " +
                                  std::to_string(model.dof) + " joints");
    }
    for (std::size_t i = 0; i < o.q.size(); ++i) {
      if (!std::isfinite(o.q[i])) throw std::invalid_argument("--q: value " + std::to_string(i + 1) + " is not finite");
      q[static_cast<int>(i)] = o.degrees ? o.q[i] * (M_PI / 180.0) : o.q[i];  // as the config's initial_q_deg
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask model: %s\n", e.what());
    return runtime::kExitUsage;
  }

  Kinematics kin;
  update_kinematics(model, q, kin);
  JacobianHessian hessian;
  update_jacobian_hessian(kin, false, hessian);
  Manipulability manip;
  compute_manipulability(kin, hessian, TaskRows{0, 3}, false, manip);

  nlohmann::json out;
  out["robot"] = model.name;
  out["base_link"] = model.base_link;
  out["tip_link"] = model.tip_link;
  out["dof"] = model.dof;
  for (int i = 0; i < model.dof; ++i) {
    const JointModel& j = model.joint(i);
    out["joints"].push_back(j.name);
    out["lower"].push_back(j.limits.lower);
    out["upper"].push_back(j.limits.upper);
    out["velocity"].push_back(j.limits.velocity);
    out["effort"].push_back(j.limits.effort);
    out["q"].push_back(q[i]);
  }
  out["ee_position"] = {kin.p_BE.x(), kin.p_BE.y(), kin.p_BE.z()};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out["ee_rotation"].push_back(kin.R_BE(r, c));
  // R_BE as the trajectory's start orientation R0 (docs/topics.md, "The trajectory's arithmetic").
  const Eigen::Vector4d quaternion = wxyz(Eigen::Quaterniond(kin.R_BE).normalized());
  out["ee_quaternion_wxyz"] = {quaternion[0], quaternion[1], quaternion[2], quaternion[3]};
  out["manipulability"] = manip.measure;
  std::cout << out.dump(2) << "\n";
  return runtime::kExitOk;
}

}  // namespace

Run model_command(CLI::App& app) {
  auto o = std::make_shared<ModelOptions>();
  app.footer("Prints the chain's joints, limits, end-effector pose (base frame, metres) and position\n"
                  "manipulability sqrt(det(Jp Jp^T)) at q (default zeros; radians, or degrees with --deg).");
  app.add_option("URDF", o->path, "the robot description")->required();
  app.add_option("--q", o->q, "joint positions, one per joint")->delimiter(',')->type_name("Q1,Q2,...");
  app.add_flag("--deg", o->degrees, "--q is in degrees");
  app.add_option("--base", o->chain.base_link, "the chain's first link (default: the URDF's root)")->type_name("LINK");
  app.add_option("--tip", o->chain.tip_link, "the chain's last link (default: its only leaf)")->type_name("LINK");
  app.add_option("--tool-offset", o->tool_offset, "E in the tip link's frame, as the config's robot.tool_offset [m]")
      ->delimiter(',')
      ->type_name("X,Y,Z");
  return [o] { return print_model(*o); };
}

}  // namespace subtask::cli
