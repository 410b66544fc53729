// Foxglove's FrameTransforms (https://docs.foxglove.dev/docs/sdk/schemas/frame-transforms), the
// message its 3-D panel poses a robot description with: a recording's channel of the arm's link
// frames, one message per recorded joint state. Encoded as plain little-endian CDR (XCDR1) under
// an OMG IDL schema of the published definition, so Foxglove decodes it as its own.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace subtask::recording {

inline constexpr const char* kFrameTransformsSchema = "foxglove::FrameTransforms";  // the name Foxglove looks for
// The schema: Foxglove's Time, Vector3, Quaternion, FrameTransform and FrameTransforms in one text.
extern const char* const kFrameTransformsIdl;

// The pose of frame `child` in frame `parent`.
struct FrameTransform {
  std::uint64_t time_ns = 0;                  // timestamp [ns]
  std::string parent, child;                  // frame names (URDF link names)
  std::array<double, 3> translation{};        // child's origin in parent [m]
  std::array<double, 4> rotation{0, 0, 0, 1};  // child's orientation in parent: quaternion x, y, z, w
};

std::vector<std::uint8_t> encode_frame_transforms(const std::vector<FrameTransform>& transforms);
// DecodeError (cdr_decoder.hpp) if the bytes are not such a message.
std::vector<FrameTransform> decode_frame_transforms(const std::vector<std::uint8_t>& payload);

}  // namespace subtask::recording
