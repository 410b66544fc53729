#include "subtask/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>

#include "subtask/dds/step_filter.hpp"

namespace subtask::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

Participant::Participant(const runtime::DdsConfig& config, const std::string& name)
    : config_(config) {
  DomainParticipantFactory* factory = DomainParticipantFactory::get_instance();
  if (!std::filesystem::exists(config.profiles_file)) {
    throw DdsError(config.profiles_file + ": DDS profiles file not found");
  }
  // Loading twice in one process is harmless; the profiles must be loaded before any use.
  if (factory->load_XML_profiles_file(config.profiles_file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(config.profiles_file + ": Fast DDS could not load this XML profiles file");
  }
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(config.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(config.profiles_file + ": no participant profile named '" + config.profile + "'");
  }
  qos.name(name);
  participant_ = factory->create_participant(static_cast<eprosima::fastdds::dds::DomainId_t>(config.domain), qos);
  if (!participant_) throw DdsError("could not create the DDS participant '" + name + "'");
  if (participant_->register_content_filter_factory(kStepFilterClass, &StepFilterFactory::instance()) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("could not register the step filter on the DDS participant '" + name + "'");
  }
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("could not create a DDS publisher or subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

eprosima::fastdds::dds::Topic* Participant::topic(const std::string& name,
                                                  eprosima::fastdds::dds::TypeSupport& type) {
  const std::string full = config_.topic_name(name);
  if (const auto it = topics_.find(full); it != topics_.end()) return it->second;
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("could not register the type " + type.get_type_name());
  }
  eprosima::fastdds::dds::Topic* t =
      participant_->create_topic(full, type.get_type_name(), eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("could not create the topic '" + full + "'");
  topics_.emplace(full, t);
  return t;
}

eprosima::fastdds::dds::ContentFilteredTopic* Participant::steps_from(const std::string& name,
                                                                     eprosima::fastdds::dds::TypeSupport& type,
                                                                     std::int64_t from) {
  eprosima::fastdds::dds::Topic* related = topic(name, type);
  const std::string view = config_.topic_name(name) + "/from#" + std::to_string(++filtered_topics_);
  auto* t = participant_->create_contentfilteredtopic(view, related, kStepFilterExpression, {std::to_string(from)},
                                                      kStepFilterClass);
  if (!t) throw DdsError("could not create the filtered topic '" + view + "'");
  return t;
}

}  // namespace subtask::dds
