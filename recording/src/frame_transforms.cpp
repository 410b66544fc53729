#include "subtask/recording/frame_transforms.hpp"

#include "cdr_stream.hpp"

namespace subtask::recording {

const char* const kFrameTransformsIdl = R"(module foxglove {
struct Time {
  uint32 sec;
  uint32 nsec;
};
struct Vector3 {
  double x;
  double y;
  double z;
};
struct Quaternion {
  double x;
  double y;
  double z;
  double w;
};
struct FrameTransform {
  Time timestamp;
  string parent_frame_id;
  string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
};
struct FrameTransforms {
  sequence<FrameTransform> transforms;
};
};
)";


std::vector<std::uint8_t> encode_frame_transforms(const std::vector<FrameTransform>& transforms) {
  cdr::Writer w;
  w.put<std::uint32_t>(static_cast<std::uint32_t>(transforms.size()));
  for (const FrameTransform& t : transforms) {
    w.put<std::uint32_t>(static_cast<std::uint32_t>(t.time_ns / 1000000000U));
    w.put<std::uint32_t>(static_cast<std::uint32_t>(t.time_ns % 1000000000U));
    w.string(t.parent);
    w.string(t.child);
    for (double v : t.translation) w.put(v);
    for (double v : t.rotation) w.put(v);
  }
  return w.take();
}

std::vector<FrameTransform> decode_frame_transforms(const std::vector<std::uint8_t>& payload) {
  cdr::Reader r(payload);
  const auto count = r.get<std::uint32_t>();
  constexpr std::size_t kLeast = 8 + 2 * 5 + 7 * 8;  // bytes of a transform with empty names, padding aside
  r.need(std::size_t{count} * kLeast);                // before a count from the file sizes anything
  std::vector<FrameTransform> out(count);
  for (FrameTransform& t : out) {
    const std::uint64_t sec = r.get<std::uint32_t>();
    t.time_ns = sec * 1000000000U + r.get<std::uint32_t>();
    t.parent = r.string();
    t.child = r.string();
    for (double& v : t.translation) v = r.get<double>();
    for (double& v : t.rotation) v = r.get<double>();
  }
  return out;
}

}  // namespace subtask::recording
