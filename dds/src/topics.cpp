#include "subtask/dds/topics.hpp"

#include <cmath>

namespace subtask::dds {

using namespace eprosima::fastdds::dds;

namespace {

constexpr int kDepth = 1024;  // samples a reliable reader may lag behind before it loses one

template <typename Qos>
void step_qos(Qos& qos) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = kDepth;
  qos.resource_limits().max_samples = kDepth;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = kDepth;
  qos.resource_limits().allocated_samples = 256;
  qos.data_sharing().off();
}

template <typename Qos>
void command_qos(Qos& qos) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 64;
  qos.data_sharing().off();
}

}  // namespace

DataWriterQos step_writer_qos(double peer_timeout_s) {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  step_qos(qos);
  const double whole = std::floor(peer_timeout_s);
  qos.reliability().max_blocking_time =
      eprosima::fastrtps::Duration_t(static_cast<int32_t>(whole),
                                     static_cast<uint32_t>((peer_timeout_s - whole) * 1e9));
  return qos;
}

DataReaderQos step_reader_qos() {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  step_qos(qos);
  return qos;
}

DataWriterQos command_writer_qos() {
  DataWriterQos qos = DATAWRITER_QOS_DEFAULT;
  command_qos(qos);
  // Fast DDS's default 3 s heartbeat held a late reader's copy, and the acknowledgements a
  // client waits for before it exits, for up to 3 s; a command is rare, so 50 ms costs nothing.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50'000'000);
  return qos;
}

DataReaderQos command_reader_qos() {
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  command_qos(qos);
  return qos;
}

}  // namespace subtask::dds
