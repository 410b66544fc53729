#include "subtask/dds/recorder.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "subtask/dds/handshake.hpp"
#include "subtask/dds/node.hpp"
#include "subtask/dds/recorded_arm.hpp"
#include "subtask/dds/raw_type.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/recording/cdr_decoder.hpp"
#include "subtask/recording/frame_transforms.hpp"
#include "subtask_idl_text.hpp"
#include "subtask/msg/subtaskPubSubTypes.h"

namespace subtask::dds {
namespace {

constexpr double kLatestLogTime = 1.8e10;  // [s]: a later t (from a faulty peer) overflows u64 ns

}  // namespace

class Recorder::Channel : public eprosima::fastdds::dds::DataReaderListener {
 public:
  Channel(Recorder& owner, const TopicInfo& t, std::uint16_t channel_id)
      : owner_(owner), name(t.topic), id(channel_id), is_state(t.topic == topic::kJointState),
        is_step(is_step_topic(t.topic)) {
    eprosima::fastdds::dds::TypeSupport type(new RawType(t.type, t.max_size));
    auto* topic = owner.participant_.topic(t.topic, type);
    const auto& dds = owner.participant_.config();
    eprosima::fastdds::dds::DataReaderQos qos = role_reader_qos(t.topic, "recorder", dds);
    if (owner.options_.best_effort && is_step) qos.reliability().kind = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
    reader_ = owner.participant_.subscriber()->create_datareader(topic, qos, this);
    if (!reader_) throw DdsError("could not create a recorder reader on '" + t.topic + "'" + owner.participant_.refusal_hint());
  }
  ~Channel() override { owner_.participant_.subscriber()->delete_datareader(reader_); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    RawSample sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && !repeated(sample, info)) owner_.write(*this, sample.bytes, info.source_timestamp.to_ns());
    }
  }
  // A step sample sent again by the lockstep's repair (lockstep_reader_qos()) is recorded once:
  // a writer's step counters only grow.
  bool repeated(const RawSample& sample, const eprosima::fastdds::dds::SampleInfo& info) {
    if (!is_step) return false;
    const std::optional<std::int64_t> k = step_of(sample);
    if (!k) return false;
    std::array<std::uint8_t, 16> writer;
    for (std::size_t i = 0; i < writer.size(); ++i) writer[i] = info.publication_handle.value[i];
    const auto [it, first] = newest_.try_emplace(writer, *k);
    if (first) return false;
    if (*k <= it->second) return true;
    it->second = *k;
    return false;
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override {
    matched = info.current_count;
  }

  Recorder& owner_;
  const std::string name;
  const std::uint16_t id;
  const bool is_state;
  const bool is_step;
  std::atomic<int> matched{0};  // publishers, set from the middleware's thread
  std::uint64_t count = 0;

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::map<std::array<std::uint8_t, 16>, std::int64_t> newest_;  // per writer: the newest step recorded
};

Recorder::Recorder(Participant& participant, const std::vector<std::string>& topics, const std::string& path,
                   Tap tap, RecorderOptions options)
    : participant_(participant), options_(options), tap_(std::move(tap)),
      state_type_(recording::parse_idl(msg::kIdlText).at(msg::JointStatePubSubType().getName())) {
  const auto& fields = state_type_.fields;
  const auto field = [&](const char* name) {
    return static_cast<std::size_t>(
        std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return f.name == name; }) - fields.begin());
  };
  state_last_field_ = field("last");
  state_q_field_ = field("q");
  for (const std::string& t : topics) find_topic(t);  // DdsError for a name that is none
  if (!path.empty()) writer_.emplace(path);
  RecordingChannels ids;
  for (const TopicInfo& t : project_topics()) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), t.topic) == topics.end()) continue;
    channels_.push_back(std::make_unique<Channel>(*this, t, writer_ ? ids.add(*writer_, participant.config(), t) : 0));
  }
}

std::uint16_t RecordingChannels::add(recording::McapWriter& writer, const DdsConfig& dds, const TopicInfo& t) {
  auto schema = schemas_.find(t.type);
  if (schema == schemas_.end()) schema = schemas_.emplace(t.type, writer.add_schema(t.type, "omgidl", msg::kIdlText)).first;
  return writer.add_channel(schema->second, dds.topic_name(t.topic), "cdr", {{"dds_type", wire_type_name(t.type, dds)}});
}

Recorder::~Recorder() {
  channels_.clear();  // no more callbacks
  close();
}

void Recorder::write(Channel& channel, const std::vector<std::uint8_t>& bytes, std::int64_t source_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (channel.is_step) {
    const std::optional<double> t = time_of(bytes.data(), bytes.size());
    if (t && *t >= 0.0 && *t < kLatestLogTime) run_time_ns_ = static_cast<std::uint64_t>(std::llround(*t * 1e9));
  }
  if (writer_) {
    try {  // in the middleware's thread: an error is kept for error(), never thrown here
      writer_->write(channel.id, run_time_ns_, static_cast<std::uint64_t>(std::max<std::int64_t>(source_ns, 0)),
                     bytes.data(), bytes.size());
    } catch (const std::runtime_error&) {  // writer_->error() has it
    }
  }
  if (tap_) tap_(channel.name, bytes, run_time_ns_);
  ++channel.count;
  if (!channel.is_state) return;
  std::vector<recording::IdlValue> values;
  try {
    values = recording::decode_cdr(state_type_, bytes);
  } catch (const recording::DecodeError&) {  // a malformed sample (recorded as it came): nothing to read in it
    return;
  }
  if (std::get<bool>(values[state_last_field_])) saw_last_ = true;
  const auto& q = std::get<std::vector<double>>(values[state_q_field_]);
  if (!arm_ || static_cast<int>(q.size()) != arm_->model.dof) return;
  const std::vector<std::uint8_t> frames = recording::encode_frame_transforms(
      link_frames(arm_->model, arm_->tool_offset, Eigen::Map<const Eigen::VectorXd>(q.data(), arm_->model.dof), run_time_ns_));
  if (tap_ && options_.tap_frames) tap_(kFrameTransformsTopic, frames, run_time_ns_);
  if (!writer_) return;
  try {
    writer_->write(arm_->channel, run_time_ns_, static_cast<std::uint64_t>(std::max<std::int64_t>(source_ns, 0)),
                   frames.data(), frames.size());
  } catch (const std::runtime_error&) {  // writer_->error() has it
  }
}

bool Recorder::announce_when_matched(const runtime::RunConfig& config) {
  if (announcement_) return true;
  if (!writers_matched()) return false;
  msg::NodeAnnounce a = announcement(config, Role::recorder, node_name(Role::recorder));
  RawSample sample{serialize_as<msg::NodeAnnouncePubSubType>(a)};
  const TopicInfo& t = find_topic(topic::kAnnounce);
  announcement_.emplace(participant_, t.topic, eprosima::fastdds::dds::TypeSupport(new RawType(t.type, t.max_size)),
                        event_writer_qos(participant_.config()));
  if (!announcement_->write(sample)) throw NodeError("could not publish the recorder's announcement");
  return true;
}

void Recorder::describe_robot(const runtime::RunConfig& config) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (writer_) recording::add_robot_description(*writer_, robot_description(config));
  const bool states = std::any_of(channels_.begin(), channels_.end(), [](const auto& c) { return c->is_state; });
  if (!states || (!writer_ && !options_.tap_frames)) return;
  arm_.emplace(Arm{config.model, config.tool_offset, writer_ ? add_frame_transforms_channel(*writer_, config.dds) : std::uint16_t{0}});
}

void Recorder::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_) return;
  try {
    writer_->flush_chunk();
  } catch (const std::runtime_error&) {  // writer_->error() has it
  }
}

std::string Recorder::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_ || writer_->error().empty()) return "";
  return writer_->error() + " (" + std::to_string(writer_->dropped()) +
         " messages not recorded; the file keeps every chunk written before)";
}

void Recorder::finish(Clock::time_point deadline) {
  while (step_writers_present() && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    flush();
  }
  close();
}

void Recorder::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!writer_) return;
  try {
    writer_->close();
  } catch (const std::runtime_error&) {  // writer_->error() has it
  }
}

bool Recorder::writers_matched() const {
  return std::all_of(channels_.begin(), channels_.end(), [](const auto& c) { return !c->is_step || c->matched > 0; });
}

bool Recorder::step_writers_present() const {
  return std::any_of(channels_.begin(), channels_.end(), [](const auto& c) { return c->is_step && c->matched > 0; });
}

std::vector<std::pair<std::string, std::uint64_t>> Recorder::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::pair<std::string, std::uint64_t>> out;
  for (const auto& c : channels_) out.emplace_back(c->name, c->count);
  return out;
}

std::uint64_t Recorder::total() const {
  std::uint64_t n = 0;
  for (const auto& [topic, count] : counts()) n += count;
  return n;
}

}  // namespace subtask::dds
