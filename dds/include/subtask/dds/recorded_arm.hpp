// The arm in a recording: its description (the URDF and chain, recording/robot_description.hpp)
// and its link frames per joint state (recording/frame_transforms.hpp), as Recorder and
// InProcessRecorder write them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "subtask/recording/frame_transforms.hpp"
#include "subtask/recording/mcap_writer.hpp"
#include "subtask/recording/robot_description.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::dds {

// The run's arm as a recording carries it (recording/robot_description.hpp).
recording::RobotDescription robot_description(const runtime::RunConfig& config);

// The arm's link frames at q [rad] as Foxglove's 3-D panel poses the URDF with them (every
// recording with a robot description has them, one message per joint_state, on
// kFrameTransformsTopic): each joint frame Ji (its child link's) in the previous one (the base
// link for the first), then the tip link in the last joint's where it is a fixed child of it.
// From the core's FK; `tool_offset` [m] is E's origin in the tip link.
inline constexpr const char* kFrameTransformsTopic = "frame_transforms";
std::vector<recording::FrameTransform> link_frames(const RobotModel& model, const Vector3& tool_offset, const VectorN& q,
                                                   std::uint64_t time_ns);
// Adds the kFrameTransformsTopic channel (its schema first) to a recording.
std::uint16_t add_frame_transforms_channel(recording::McapWriter& writer, const DdsConfig& dds);

}  // namespace subtask::dds
