#include "arm_frames.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "subtask/kinematics.hpp"
#include "subtask/recording/csv_export.hpp"
#include "subtask/recording/robot_description.hpp"
#include "subtask/urdf_loader.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kJointStateType = "subtask::msg::JointState";

std::size_t field(const recording::IdlStruct& type, const std::string& name) {
  const auto it = std::find_if(type.fields.begin(), type.fields.end(), [&](const auto& f) { return f.name == name; });
  if (it == type.fields.end()) throw recording::DecodeError(type.name + " has no field '" + name + "'");
  return static_cast<std::size_t>(it - type.fields.begin());
}

}  // namespace

bool write_arm_frames(const recording::McapContents& file, const std::string& csv_path, int instants) {
  const std::optional<recording::RobotDescription> robot = recording::robot_description(file);
  if (!robot) return false;
  UrdfChainOptions chain;
  chain.base_link = robot->base_link;
  chain.tip_link = robot->tip_link;
  chain.p_TE = Vector3(robot->tool_offset[0], robot->tool_offset[1], robot->tool_offset[2]);
  const RobotModel model = parse_urdf(robot->urdf, "the recording's robot description", chain);

  const recording::ChannelTypes types(file);
  std::vector<const recording::McapMessage*> states;
  const recording::IdlStruct* state_type = nullptr;
  for (const recording::McapMessage& m : file.messages) {
    const recording::IdlStruct* type = types.of(m.channel_id);
    if (!type || type->name != kJointStateType) continue;
    state_type = type;
    states.push_back(&m);
  }
  if (states.empty()) return false;
  const std::size_t k_at = field(*state_type, "k"), t_at = field(*state_type, "t"), q_at = field(*state_type, "q");

  std::ofstream out(csv_path);
  if (!out) throw std::runtime_error(csv_path + ": cannot write");
  out.precision(17);
  out << "k,t,point,x,y,z\n";
  Kinematics kin;
  const std::size_t count = static_cast<std::size_t>(std::max(instants, 2));
  for (std::size_t i = 0; i < count; ++i) {
    const recording::McapMessage& m = *states[i * (states.size() - 1) / (count - 1)];
    const std::vector<recording::IdlValue> values = recording::decode_cdr(*state_type, m.data);
    const auto& q = std::get<std::vector<double>>(values[q_at]);
    if (static_cast<int>(q.size()) != model.dof) {
      throw recording::DecodeError("a joint_state has " + std::to_string(q.size()) + " joint positions, the robot " +
                                   std::to_string(model.dof) + " joints");
    }
    update_kinematics(model, Eigen::Map<const Eigen::VectorXd>(q.data(), model.dof), kin);
    std::vector<Vector3> points{Vector3::Zero()};
    for (int j = 0; j < model.dof; ++j) points.push_back(kin.o_B[static_cast<std::size_t>(j)]);
    points.push_back(kin.p_BE);
    for (std::size_t p = 0; p < points.size(); ++p) {
      out << std::get<std::int64_t>(values[k_at]) << ',' << std::get<double>(values[t_at]) << ',' << p << ','
          << points[p].x() << ',' << points[p].y() << ',' << points[p].z() << '\n';
    }
  }
  if (!out) throw std::runtime_error(csv_path + ": write failed");
  return true;
}

}  // namespace subtask::cli
