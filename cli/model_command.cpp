// `subtask model URDF [--q a,b,...] [--deg] [--base LINK] [--tip LINK]`
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "subtask/kinematics.hpp"
#include "subtask/manipulability.hpp"
#include "subtask/urdf_loader.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kUsage =
    "usage: subtask model URDF [--q a,b,c,...] [--deg] [--base LINK] [--tip LINK]\n"
    "Prints the chain's joints, limits, end-effector pose (base frame, metres) and position\n"
    "manipulability sqrt(det(Jp Jp^T)) at q (default zeros; radians, or degrees with --deg).\n";

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !std::isfinite(v)) {
      throw std::invalid_argument("--q: '" + item + "' is not a number");
    }
    values.push_back(v);
  }
  return values;
}

}  // namespace

int model_command(const Args& args) {
  std::string path;
  std::string q_text;
  bool degrees = false;
  UrdfChainOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--q") {
      q_text = value();
    } else if (a == "--deg") {
      degrees = true;
    } else if (a == "--base") {
      options.base_link = value();
    } else if (a == "--tip") {
      options.tip_link = value();
    } else if (path.empty() && a.rfind("--", 0) != 0) {
      path = a;
    } else {
      std::fprintf(stderr, "subtask model: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (path.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }

  RobotModel model;
  VectorN q;
  try {
    model = load_urdf(path, options);
    q.setZero(model.dof);
    if (!q_text.empty()) {
      const std::vector<double> values = parse_list(q_text);
      if (static_cast<int>(values.size()) != model.dof) {
        throw std::invalid_argument("--q has " + std::to_string(values.size()) +
                                    " values; the chain has " + std::to_string(model.dof) +
                                    " joints");
      }
      for (int i = 0; i < model.dof; ++i) {
        q[i] = degrees ? values[static_cast<std::size_t>(i)] * M_PI / 180.0
                       : values[static_cast<std::size_t>(i)];
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask model: %s\n", e.what());
    return 2;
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
  out["manipulability"] = manip.measure;
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace subtask::cli
