#include "subtask/recording/frame_transforms.hpp"

#include <cstring>

#include "subtask/recording/cdr_decoder.hpp"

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

namespace {

constexpr std::size_t kHeader = 4;  // CDR_LE encapsulation; alignment counts from after it

class Writer {
 public:
  std::vector<std::uint8_t> bytes{0x00, 0x01, 0x00, 0x00};
  template <typename T>
  void put(T v) {
    align(sizeof(T));
    const std::size_t at = bytes.size();
    bytes.resize(at + sizeof(T));
    std::memcpy(bytes.data() + at, &v, sizeof(T));  // little-endian host (x86-64, as Fast DDS here)
  }
  void string(const std::string& s) {  // length with the terminating NUL, then the characters
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    bytes.insert(bytes.end(), s.begin(), s.end());
    bytes.push_back(0);
  }

 private:
  void align(std::size_t n) {
    while ((bytes.size() - kHeader) % n != 0) bytes.push_back(0);
  }
};

class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& b) : b_(b) {
    if (b.size() < kHeader || b[0] != 0x00 || b[1] != 0x01) throw DecodeError("FrameTransforms: not little-endian plain CDR");
    at_ = kHeader;
  }
  template <typename T>
  T get() {
    while ((at_ - kHeader) % sizeof(T) != 0) ++at_;
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::string string() {
    const auto n = get<std::uint32_t>();
    if (n == 0) throw DecodeError("FrameTransforms: a string without its terminating NUL");
    need(n);
    std::string s(reinterpret_cast<const char*>(b_.data() + at_), n - 1);
    at_ += n;
    return s;
  }
  void need(std::size_t n) const {
    if (b_.size() - at_ < n) throw DecodeError("FrameTransforms: the message ends early");
  }

 private:
  const std::vector<std::uint8_t>& b_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<std::uint8_t> encode_frame_transforms(const std::vector<FrameTransform>& transforms) {
  Writer w;
  w.put<std::uint32_t>(static_cast<std::uint32_t>(transforms.size()));
  for (const FrameTransform& t : transforms) {
    w.put<std::uint32_t>(static_cast<std::uint32_t>(t.time_ns / 1000000000U));
    w.put<std::uint32_t>(static_cast<std::uint32_t>(t.time_ns % 1000000000U));
    w.string(t.parent);
    w.string(t.child);
    for (double v : t.translation) w.put(v);
    for (double v : t.rotation) w.put(v);
  }
  return w.bytes;
}

std::vector<FrameTransform> decode_frame_transforms(const std::vector<std::uint8_t>& cdr) {
  Reader r(cdr);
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
