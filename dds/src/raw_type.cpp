#include "subtask/dds/raw_type.hpp"

#include <algorithm>

namespace subtask::dds {

using eprosima::fastrtps::rtps::SerializedPayload_t;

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
