// A content filter for step topics: a reader on it gets the samples from step `from` on (and
// joint_state's final state, whatever its step), and can move `from` while it runs. Every Participant registers it, so a writer of this project
// evaluates it and never sends a sample the reader would drop: the trajectory needs the
// plant's progress once per refill, not once per step (a wake-up of its process per state).
// A writer without it (another DDS, another front end) sends every sample; the reader then
// filters them itself.
#pragma once

#include <cstdint>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <string>

namespace subtask::dds {

// The DDS filter class name and expression (its one parameter: `from`, a decimal step).
inline constexpr const char* kStepFilterClass = "subtask_step_from";
inline constexpr const char* kStepFilterExpression = "k >= %0";

class StepFilterFactory : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  static StepFilterFactory& instance();
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression, const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

}  // namespace subtask::dds
