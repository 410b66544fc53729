#include "subtask/dds/step_filter.hpp"

#include <atomic>
#include <charconv>
#include <cstring>

#include "subtask/dds/raw_type.hpp"
#include "subtask/msg/subtaskPubSubTypes.h"

namespace subtask::dds {
namespace {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastrtps::types::ReturnCode_t;

class StepFilter final : public IContentFilter {
 public:
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override {
    const std::optional<std::int64_t> k = step_of(payload.data, payload.length);
    // What is not a step sample is the reader's to judge; a run may end before step `from`.
    return !k || *k >= from.load() || (joint_state && is_final_state(payload.data, payload.length));
  }
  std::atomic<std::int64_t> from{0};
  bool joint_state = false;
};

}  // namespace

StepFilterFactory& StepFilterFactory::instance() {
  static StepFilterFactory factory;
  return factory;
}

ReturnCode_t StepFilterFactory::create_content_filter(const char* filter_class_name, const char*,
                                                      const eprosima::fastdds::dds::TopicDataType* data_type,
                                                      const char* filter_expression,
                                                      const ParameterSeq& filter_parameters,
                                                      IContentFilter*& filter_instance) {
  // A filter made elsewhere is untrusted input: anything but this class's one form is refused.
  if (std::strcmp(filter_class_name, kStepFilterClass) != 0 ||
      (filter_expression && std::strcmp(filter_expression, kStepFilterExpression) != 0) ||
      filter_parameters.length() != 1 || !filter_parameters[0]) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  const char* text = filter_parameters[0];
  const char* end = text + std::strlen(text);
  std::int64_t from = 0;
  const auto [last, error] = std::from_chars(text, end, from);
  if (error != std::errc() || last != end) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  if (!filter_instance) filter_instance = new StepFilter();
  auto* filter = static_cast<StepFilter*>(filter_instance);
  filter->from = from;
  static const std::string joint_state = msg::JointStatePubSubType().getName();
  filter->joint_state = data_type && joint_state == data_type->getName();
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t StepFilterFactory::delete_content_filter(const char*, IContentFilter* filter_instance) {
  delete static_cast<StepFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace subtask::dds
