#include "subtask/recording/robot_description.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace subtask::recording {
namespace {

// Metadata keys of kRobotMetadata.
constexpr const char* kUrdf = "urdf";
constexpr const char* kBaseLink = "base_link";
constexpr const char* kTipLink = "tip_link";
constexpr const char* kToolOffset = "tool_offset";  // "x y z" [m], each %.17g

}  // namespace

void add_robot_description(McapWriter& writer, const RobotDescription& robot) {
  char offset[96];
  std::snprintf(offset, sizeof offset, "%.17g %.17g %.17g", robot.tool_offset[0], robot.tool_offset[1],
                robot.tool_offset[2]);
  writer.add_attachment({kRobotAttachment, "application/xml", robot.urdf});
  writer.add_metadata(
      {kRobotMetadata, {{kUrdf, robot.urdf}, {kBaseLink, robot.base_link}, {kTipLink, robot.tip_link}, {kToolOffset, offset}}});
}

std::optional<RobotDescription> robot_description(const McapContents& file) {
  const auto record = std::find_if(file.metadata.begin(), file.metadata.end(),
                                   [](const McapMetadata& m) { return m.name == kRobotMetadata; });
  if (record == file.metadata.end()) return std::nullopt;
  const auto value = [&](const char* key) {
    const auto it = record->entries.find(key);
    if (it == record->entries.end()) {
      throw McapError(std::string("the recording's ") + kRobotMetadata + " metadata has no '" + key + "'");
    }
    return it->second;
  };
  RobotDescription robot{value(kUrdf), value(kBaseLink), value(kTipLink), {}};
  const std::string offset = value(kToolOffset);
  const char* p = offset.c_str();
  for (double& x : robot.tool_offset) {
    char* end = nullptr;
    x = std::strtod(p, &end);
    if (end == p || !std::isfinite(x)) {
      throw McapError(std::string("the recording's ") + kRobotMetadata + " tool_offset '" + offset +
                      "' is not three numbers");
    }
    p = end;
  }
  if (std::string(p).find_first_not_of(' ') != std::string::npos) {
    throw McapError(std::string("the recording's ") + kRobotMetadata + " tool_offset '" + offset +
                    "' is not three numbers");
  }
  for (const McapAttachment& a : file.attachments) {
    if (a.name == kRobotAttachment && a.data != robot.urdf) {
      throw McapError(std::string("the recording's ") + kRobotAttachment + " differs from its " + kRobotMetadata);
    }
  }
  return robot;
}

}  // namespace subtask::recording
