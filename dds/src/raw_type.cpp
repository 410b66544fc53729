#include "subtask/dds/raw_type.hpp"

#include <algorithm>
#include <cstring>

namespace subtask::dds {

using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

// The 8 bytes at `offset` in the body (after the 4-byte encapsulation header) as an unsigned
// integer; none if the bytes are not plain CDR or too short.
std::optional<std::uint64_t> word_at(const std::uint8_t* b, std::size_t size, std::size_t offset) {
  constexpr std::size_t kHeader = 4;
  if (!b || size < kHeader + offset + 8 || b[0] != 0 || b[1] > 1) return std::nullopt;  // CDR_BE 0x0000, CDR_LE 0x0001
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    const std::size_t byte = kHeader + offset + (b[1] == 1 ? 7 - i : i);  // most significant first
    u = (u << 8) | b[byte];
  }
  return u;
}

}  // namespace

std::optional<std::int64_t> step_of(const std::uint8_t* b, std::size_t size) {
  const auto k = word_at(b, size, 0);
  if (!k) return std::nullopt;
  return static_cast<std::int64_t>(*k);
}

std::optional<double> time_of(const std::uint8_t* b, std::size_t size) {
  const auto bits = word_at(b, size, 8);
  if (!bits) return std::nullopt;
  double t = 0.0;
  std::memcpy(&t, &*bits, sizeof t);
  return t;
}

bool is_final_state(const std::uint8_t* b, std::size_t size) {
  constexpr std::size_t kLast = 4 + 8 + 8;  // header, k, t
  return step_of(b, size) && size > kLast && b[kLast] != 0;
}

RawType::RawType(const std::string& name, std::uint32_t max_size) {
  setName(name.c_str());
  m_typeSize = max_size;
  m_isGetKeyDefined = false;
}

bool RawType::serialize(void* data, SerializedPayload_t* payload) {
  const auto& bytes = static_cast<RawSample*>(data)->bytes;
  if (bytes.size() > payload->max_size) return false;
  std::copy(bytes.begin(), bytes.end(), payload->data);
  payload->length = static_cast<std::uint32_t>(bytes.size());
  return true;
}

bool RawType::deserialize(SerializedPayload_t* payload, void* data) {
  static_cast<RawSample*>(data)->bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->bytes.size()); };
}

void* RawType::createData() { return new RawSample(); }

void RawType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

}  // namespace subtask::dds
