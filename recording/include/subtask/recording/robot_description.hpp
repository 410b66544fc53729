// How a recording carries the arm it recorded, so that a reader can rebuild the model (the
// core's FK for `subtask plot`'s arm figure) and a viewer can show it: the URDF text as the
// attachment kRobotAttachment, and the metadata record kRobotMetadata with the URDF again (for
// tools that read metadata only) and the chain the run read it with.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "subtask/recording/mcap_reader.hpp"
#include "subtask/recording/mcap_writer.hpp"

namespace subtask::recording {

inline constexpr const char* kRobotAttachment = "robot.urdf";       // media type application/xml
inline constexpr const char* kRobotMetadata = "robot_description";  // keys below

struct RobotDescription {
  std::string urdf;                            // the URDF text
  std::string base_link, tip_link;             // the chain: frame B, and the link E is fixed to
  std::array<double, 3> tool_offset{0, 0, 0};  // E's origin in the tip link's frame [m]
};

void add_robot_description(McapWriter& writer, const RobotDescription& robot);

// The recording's robot; none if it carries no kRobotMetadata record; McapError if the record
// is malformed or its attachment differs from it.
std::optional<RobotDescription> robot_description(const McapContents& file);

}  // namespace subtask::recording
