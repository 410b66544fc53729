#include "subtask/dds/step_filter.hpp"

#include <atomic>
#include <charconv>
#include <cstring>

#include "subtask/dds/raw_type.hpp"

namespace subtask::dds {
namespace {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastrtps::types::ReturnCode_t;

class StepFilter final : public IContentFilter {
 public:
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override {
    const std::optional<std::int64_t> k = step_of(payload.data, payload.length);
    return !k || *k >= from.load();  // what is not a step sample is the reader's to judge
  }
  std::atomic<std::int64_t> from{0};
};

}  // namespace

StepFilterFactory& StepFilterFactory::instance() {
  static StepFilterFactory factory;
  return factory;
}

ReturnCode_t StepFilterFactory::create_content_filter(const char* filter_class_name, const char*,
                                                      const eprosima::fastdds::dds::TopicDataType*,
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
  static_cast<StepFilter*>(filter_instance)->from = from;
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t StepFilterFactory::delete_content_filter(const char*, IContentFilter* filter_instance) {
  delete static_cast<StepFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace subtask::dds
