#include "subtask/dds/recorded_arm.hpp"

#include "subtask/kinematics.hpp"

namespace subtask::dds {

recording::RobotDescription robot_description(const runtime::RunConfig& config) {
  const Vector3& p = config.tool_offset;
  return {config.urdf_text, config.model.base_link, config.model.tip_link, {p.x(), p.y(), p.z()}};
}

std::uint16_t add_frame_transforms_channel(recording::McapWriter& writer, const DdsConfig& dds) {
  const std::uint16_t schema = writer.add_schema(recording::kFrameTransformsSchema, "omgidl", recording::kFrameTransformsIdl);
  return writer.add_channel(schema, dds.topic_name(kFrameTransformsTopic), "cdr");
}

std::vector<recording::FrameTransform> link_frames(const RobotModel& model, const Vector3& tool_offset, const VectorN& q,
                                                   std::uint64_t time_ns) {
  Kinematics kin;
  update_kinematics(model, q, kin);
  std::vector<recording::FrameTransform> frames;
  const auto add = [&](const std::string& parent, const std::string& child, const Matrix3& R_BP, const Vector3& p_BP,
                       const Matrix3& R_BC, const Vector3& p_BC) {
    const Eigen::Quaterniond rotation(R_BP.transpose() * R_BC);
    const Vector3 translation = R_BP.transpose() * (p_BC - p_BP);
    frames.push_back({time_ns, parent, child, {translation.x(), translation.y(), translation.z()},
                      {rotation.x(), rotation.y(), rotation.z(), rotation.w()}});
  };
  Matrix3 R_BP = Matrix3::Identity();
  Vector3 p_BP = Vector3::Zero();
  std::string parent = model.base_link;
  for (int i = 0; i < model.dof; ++i) {
    const auto j = static_cast<std::size_t>(i);
    add(parent, model.joint(i).link, R_BP, p_BP, kin.R_BJ[j], kin.o_B[j]);
    parent = model.joint(i).link;
    R_BP = kin.R_BJ[j];
    p_BP = kin.o_B[j];
  }
  // The tip link, where it is a fixed child of the last joint's: E without the tool offset.
  if (model.tip_link != parent) add(parent, model.tip_link, R_BP, p_BP, kin.R_BE, kin.p_BE - kin.R_BE * tool_offset);
  return frames;
}

}  // namespace subtask::dds
