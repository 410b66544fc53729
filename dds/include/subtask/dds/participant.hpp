// One DDS participant of a subtask process, made from a named profile of the project's XML
// profiles file (never Fast DDS's built-in transports), with one publisher, one subscriber and
// the run's topics.
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "subtask/dds/config.hpp"

namespace subtask::dds {

// Could not set up DDS (bad profile file or name, a refused entity); the message says which.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Participant {
 public:
  // Called on the middleware's discovery thread with the DDS topic name of each remote writer
  // as it is discovered (subtask view finds sessions with it).
  using WriterSeen = std::function<void(const std::string& topic_name)>;
  // `name` names the participant in discovery (e.g. "plant_node").
  Participant(const DdsConfig& config, const std::string& name, WriterSeen writer_seen = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic `prefix + name` of `type` (registered on first use; the first type support given
  // for a topic is the one it keeps).
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TypeSupport& type);
  // A new view of step topic `name` passing the samples from step `from` on (step_filter.hpp).
  eprosima::fastdds::dds::ContentFilteredTopic* steps_from(const std::string& name,
                                                           eprosima::fastdds::dds::TypeSupport& type,
                                                           std::int64_t from);

  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  const DdsConfig& config() const { return config_; }
  // Why an endpoint may not be made, for its error message: under DDS Security, the identity's
  // permissions (" (DDS Security: not permitted to identity 'trajectory')"); else "".
  std::string refusal_hint() const;

 private:
  DdsConfig config_;
  std::string identity_;  // its DDS Security identity ("" without security)
  std::unique_ptr<eprosima::fastdds::dds::DomainParticipantListener> listener_;  // security's report, writer_seen
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  int filtered_topics_ = 0;  // each needs a name of its own
};

}  // namespace subtask::dds
