#include "subtask/dds/topics.hpp"

#include <algorithm>
#include <cmath>

#include "subtask/dds/participant.hpp"

namespace subtask::dds {

using namespace eprosima::fastdds::dds;

namespace {

// Samples a reliable reader may lag behind: then a KEEP_ALL writer waits, a KEEP_LAST one drops
// the oldest. All of them are allocated when the endpoint is made, so a reader that lags does
// not grow the writer's memory (dds_plant_memory_flat).
constexpr int kDepth = 1024;

template <typename Qos>
void deep_reliable(Qos& qos, DurabilityQosPolicyKind durability, HistoryQosPolicyKind history) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = history;
  qos.history().depth = kDepth;
  qos.resource_limits().max_samples = kDepth;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = kDepth;
  qos.resource_limits().allocated_samples = kDepth;
  qos.data_sharing().off();
}

template <typename Qos>
void step_qos(Qos& qos, const DdsConfig& dds) {
  deep_reliable(qos, VOLATILE_DURABILITY_QOS, KEEP_ALL_HISTORY_QOS);
  // Fast DDS 2.9 would turn data sharing on by itself for bounded types; it is a choice here.
  if (dds.data_sharing) qos.data_sharing().automatic();
}

template <typename Qos>
void command_qos(Qos& qos) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 64;
  qos.data_sharing().off();
}

// Fast DDS's default heartbeat of 3 s is how long a lost sample waits for its repair and a
// KEEP_ALL writer's history for its acknowledgements; 30 ms and why: docs/topics.md, "Topics".
void heartbeat_often(DataWriterQos& qos) {
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 30'000'000);
  qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
}

void block_at_most(DataWriterQos& qos, double seconds) {
  const double whole = std::floor(seconds);
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(
      static_cast<int32_t>(whole), static_cast<uint32_t>((seconds - whole) * 1e9));
}

template <typename PubSub>
TopicInfo info(const char* topic, TopicQos qos, std::vector<std::string> publishers,
               std::vector<std::string> subscribers, std::vector<std::string> repaired = {}) {
  PubSub type;
  return {topic, type.getName(), type.m_typeSize, qos, std::move(publishers), std::move(subscribers),
          std::move(repaired)};
}

bool has(const std::vector<std::string>& roles, const std::string& role) {
  return std::find(roles.begin(), roles.end(), role) != roles.end();
}

std::string listed(const std::vector<std::string>& roles) {
  std::string s;
  for (const std::string& r : roles) s += (s.empty() ? "" : ", ") + r;
  return s.empty() ? "none" : s;
}

}  // namespace

const std::vector<TopicInfo>& project_topics() {
  using Q = TopicQos;
  static const std::vector<TopicInfo> topics{
      info<msg::JointStatePubSubType>(topic::kJointState, Q::step, {"plant"}, {"controller", "trajectory"},
                                      {"controller", "trajectory"}),
      info<msg::JointTorquePubSubType>(topic::kJointTorque, Q::step, {"controller"}, {"plant"}, {"plant"}),
      info<msg::TaskSetpointPubSubType>(topic::kTaskSetpoint, Q::step, {"trajectory"}, {"controller"}),
      info<msg::ControllerStatusPubSubType>(topic::kControllerStatus, Q::step, {"controller"}, {"operator"}),
      info<msg::PlantStatusPubSubType>(topic::kPlantStatus, Q::step, {"plant"}, {}),
      info<msg::ControllerCommandPubSubType>(topic::kControllerCommand, Q::command, {"operator"}, {"controller"}),
      info<msg::ControllerCommandPubSubType>(topic::kAppliedCommand, Q::event, {"controller"}, {"operator"}),
      info<msg::NodeAnnouncePubSubType>(topic::kAnnounce, Q::event, {"plant", "controller", "trajectory", "recorder"},
                                        {"plant"}),
      info<msg::RunStartPubSubType>(topic::kRunStart, Q::event, {"plant"}, {"controller", "trajectory"})};
  return topics;
}

const TopicInfo& find_topic(const std::string& topic) {
  std::string known;
  for (const TopicInfo& t : project_topics()) {
    if (t.topic == topic) return t;
    known += (known.empty() ? "" : ", ") + t.topic;
  }
  throw DdsError("unknown topic '" + topic + "' (known: " + known + ")");
}

int step_subscribers(const std::string& t, const DdsConfig& dds) {
  const std::vector<std::string>& readers = find_topic(t).subscribers;
  const auto nodes = std::count_if(readers.begin(), readers.end(), [](const std::string& role) {
    return role == "plant" || role == "controller" || role == "trajectory";
  });
  return static_cast<int>(nodes) + dds.recorders;
}

bool is_step_topic(const std::string& t) {
  for (const TopicInfo& info : project_topics()) {
    if (info.topic == t) return info.qos == TopicQos::step;
  }
  return false;
}

DataWriterQos step_writer_qos(const DdsConfig& dds) {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  step_qos(qos, dds);
  block_at_most(qos, dds.peer_timeout);
  heartbeat_often(qos);
  return qos;
}

DataWriterQos realtime_writer_qos(const DdsConfig& dds) {
  DataWriterQos qos = step_writer_qos(dds);
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  return qos;
}

DataWriterQos mode_writer_qos(Mode mode, const DdsConfig& dds, const DataWriterQos& lockstep) {
  return mode == Mode::realtime ? realtime_writer_qos(dds) : lockstep;
}

DataWriterQos answer_writer_qos(DataWriterQos qos, const DdsConfig& dds) {
  block_at_most(qos, std::min(dds.peer_timeout, 1e-3));
  return qos;
}

DataReaderQos step_reader_qos(const DdsConfig& dds) {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  step_qos(qos, dds);
  return qos;
}

DataReaderQos lockstep_reader_qos(const DdsConfig& dds) {
  DataReaderQos qos = step_reader_qos(dds);
  qos.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
  return qos;
}

std::string wire_type_name(const std::string& type, const DdsConfig& dds) {
  const auto last = type.rfind("::");
  if (!dds.ros2 || last == std::string::npos || type.find("::dds_::") != std::string::npos) return type;
  return type.substr(0, last) + "::dds_::" + type.substr(last + 2) + "_";
}

DataWriterQos ros2_joint_states_qos() {
  constexpr int kRos2Depth = 4096;  // states a ROS 2 subscriber may fall behind
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kRos2Depth;
  qos.resource_limits().max_samples = kRos2Depth;
  qos.resource_limits().max_samples_per_instance = kRos2Depth;
  qos.data_sharing().off();
  heartbeat_often(qos);
  return qos;
}

DataWriterQos event_writer_qos(const DdsConfig& dds) {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  deep_reliable(qos, TRANSIENT_LOCAL_DURABILITY_QOS, KEEP_LAST_HISTORY_QOS);
  block_at_most(qos, dds.peer_timeout);
  heartbeat_often(qos);
  return qos;
}

DataReaderQos event_reader_qos() {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  deep_reliable(qos, TRANSIENT_LOCAL_DURABILITY_QOS, KEEP_LAST_HISTORY_QOS);
  return qos;
}

DataWriterQos command_writer_qos() {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  command_qos(qos);
  heartbeat_often(qos);
  return qos;
}

DataReaderQos command_reader_qos() {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  command_qos(qos);
  return qos;
}

DataWriterQos role_writer_qos(const std::string& t, const std::string& role, Mode mode,
                              const DdsConfig& dds) {
  const TopicInfo& info = find_topic(t);
  if (!has(info.publishers, role)) {
    throw DdsError("a " + role + " does not publish " + t + " (its publishers: " + listed(info.publishers) + ")");
  }
  switch (info.qos) {
    case TopicQos::step: return mode_writer_qos(mode, dds, step_writer_qos(dds));
    case TopicQos::command: return command_writer_qos();
    case TopicQos::event: break;
  }
  return event_writer_qos(dds);
}

DataReaderQos role_reader_qos(const std::string& t, const std::string& role, const DdsConfig& dds,
                              bool repairs) {
  const TopicInfo& info = find_topic(t);
  if (role != "recorder" && !has(info.subscribers, role)) {
    throw DdsError("a " + role + " does not subscribe " + t + " (its subscribers: " + listed(info.subscribers) +
                   ", recorder)");
  }
  switch (info.qos) {
    case TopicQos::step: return repairs && has(info.repaired, role) ? lockstep_reader_qos(dds) : step_reader_qos(dds);
    case TopicQos::command: return command_reader_qos();
    case TopicQos::event: break;
  }
  return event_reader_qos();
}

}  // namespace subtask::dds
