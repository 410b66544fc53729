// A ROS 2-style subscriber of the plant's joint states (dds.ros2), written only against Fast DDS
// and the types of idl/ros2/joint_states.idl (ROS 2's own message definitions): it subscribes to
// a ROS 2 topic name ("rt/...") with ROS 2's type name and a ROS 2 QoS (reliable, transient
// local, keep last 4096: a state written before the plant's writer had matched this reader
// still comes), and writes every sample it receives as one CSV row.
//   usage: ros2_subscriber PROFILES_XML PROFILE DOMAIN TOPIC COUNT OUT_CSV TIMEOUT_S
// Prints "matched" once the plant's writer has matched; exits 0 once COUNT samples arrived, 1 at
// the timeout.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "ros2/joint_statesPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

class Listener : public fdds::DataReaderListener {
 public:
  explicit Listener(const std::string& path) : csv_(path) { csv_.precision(17); }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    if (s.current_count > 0 && !matched_.exchange(true)) {
      std::printf("matched\n");
      std::fflush(stdout);
    }
  }
  void on_data_available(fdds::DataReader* reader) override {
    sensor_msgs::msg::JointState m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      csv_ << m.header().stamp().sec() << ',' << m.header().stamp().nanosec() << ',' << m.header().frame_id();
      for (const std::string& name : m.name()) csv_ << ',' << name;
      for (const auto* field : {&m.position(), &m.velocity(), &m.effort()}) {
        for (double v : *field) csv_ << ',' << v;
      }
      csv_ << '\n';
      const double t = m.header().stamp().sec() + 1e-9 * m.header().stamp().nanosec();
      if (count_.fetch_add(1) == 0) first_t_ = t;
      last_t_ = t;
    }
  }
  int count() const { return count_.load(); }
  // The stamps of the first and the last sample received [s]: which end a shortfall is at.
  double first_t() const { return first_t_.load(); }
  double last_t() const { return last_t_.load(); }
  void flush() { csv_.flush(); }

 private:
  std::ofstream csv_;
  std::atomic<bool> matched_{false};
  std::atomic<int> count_{0};
  std::atomic<double> first_t_{-1}, last_t_{-1};
};

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: ros2_subscriber PROFILES_XML PROFILE DOMAIN TOPIC COUNT OUT_CSV TIMEOUT_S\n");
    return 2;
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(argv[1]) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return 2;
  // The project's participant profile: its transports only (never Fast DDS's defaults here).
  fdds::DomainParticipant* participant = factory->create_participant_with_profile(std::stoi(argv[3]), argv[2]);
  if (!participant) return 2;
  fdds::TypeSupport type(new sensor_msgs::msg::JointStatePubSubType());
  type.register_type(participant);
  fdds::Topic* topic = participant->create_topic(argv[4], type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 4096;
  qos.data_sharing().off();
  Listener listener(argv[6]);
  fdds::DataReader* reader = topic && subscriber ? subscriber->create_datareader(topic, qos, &listener) : nullptr;
  if (!reader) return 2;
  const int wanted = std::stoi(argv[5]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::stod(argv[7]));
  while (listener.count() < wanted && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  subscriber->delete_datareader(reader);
  listener.flush();
  std::fprintf(stderr, "ros2_subscriber: %d of %d joint states (stamps %.4f to %.4f s)\n", listener.count(), wanted,
               listener.first_t(), listener.last_t());
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return listener.count() >= wanted ? 0 : 1;
}
