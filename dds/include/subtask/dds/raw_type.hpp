// A topic type that carries serialized samples as opaque bytes: it matches the project's type of
// the same name and never deserializes. The recorder stores what it receives; the Python front
// end encodes and decodes with the IDL text (recording/cdr_*.hpp).
#pragma once

#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace subtask::dds {

struct RawSample {
  std::vector<std::uint8_t> bytes;  // the CDR payload, encapsulation header included
};

// The step counter of a step topic's sample: every step type starts with `long long k`, the
// first 8 bytes after the CDR encapsulation header. None if the bytes are not plain CDR.
std::optional<std::int64_t> step_of(const std::uint8_t* cdr, std::size_t size);
inline std::optional<std::int64_t> step_of(const RawSample& sample) {
  return step_of(sample.bytes.data(), sample.bytes.size());
}
// The simulated time t [s] of a step topic's sample: every step type has `double t` after k.
// None if the bytes are not plain CDR or too short.
std::optional<double> time_of(const std::uint8_t* cdr, std::size_t size);
// Whether a joint_state sample is the run's final state: JointState's `last`, the byte after k
// and t. False if the bytes are too short.
bool is_final_state(const std::uint8_t* cdr, std::size_t size);

// The CDR bytes of `m` as the IDL's generated type support (Fast DDS's serializer) writes
// them: what a DDS reader receives.
template <typename PubSub, typename Msg>
std::vector<std::uint8_t> serialize_as(Msg& m) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  if (!type.serialize(&m, &payload)) throw std::runtime_error(std::string("could not encode a ") + type.getName());
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

class RawType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // `name`: the IDL type's fully qualified name; `max_size` [bytes]: its serialized bound.
  RawType(const std::string& name, std::uint32_t max_size);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace subtask::dds
