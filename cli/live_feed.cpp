#include "live_feed.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "subtask/dds/recorded_arm.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/recording/frame_transforms.hpp"
#include "subtask/web/page.hpp"
#include "subtask_idl_text.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kRobotTopic = "robot_description";
// Each session's block of channel ids: its project topics in project_topics() order, then the
// link frames and the URDF.
constexpr std::uint32_t kChannelsPerSession = 64;

std::map<std::string, std::uint32_t> fed_channels(std::uint32_t first) {
  std::map<std::string, std::uint32_t> out;
  for (const dds::TopicInfo& t : dds::project_topics()) {
    const auto id = static_cast<std::uint32_t>(first + out.size());
    out[t.topic] = id;
  }
  out[dds::kFrameTransformsTopic] = static_cast<std::uint32_t>(first + out.size());
  if (out.size() + 1 > kChannelsPerSession) throw std::logic_error("live view: more topics than a session has channel ids");
  return out;
}

std::uint32_t robot_channel(const std::map<std::string, std::uint32_t>& fed) {
  return static_cast<std::uint32_t>(fed.at(dds::kFrameTransformsTopic) + 1);
}

// The channels of `fed`, named as on the wire, and the URDF's.
std::vector<live::Channel> channels(const dds::DdsConfig& dds, const std::map<std::string, std::uint32_t>& fed) {
  std::vector<live::Channel> out;
  for (const auto& [topic, id] : fed) {
    if (topic == dds::kFrameTransformsTopic) {
      out.push_back({id, dds.topic_name(topic), "cdr", recording::kFrameTransformsSchema, recording::kFrameTransformsIdl,
                     "omgidl"});
    } else {
      out.push_back({id, dds.topic_name(topic), "cdr", dds::find_topic(topic).type, msg::kIdlText, "omgidl"});
    }
  }
  // As ROS 2's std_msgs/String, the form Foxglove's 3-D panel takes a URDF from a topic in.
  out.push_back({robot_channel(fed), dds.topic_name(kRobotTopic), "json", "std_msgs/msg/String",
                 R"({"type":"object","properties":{"data":{"type":"string"}}})", "jsonschema"});
  return out;
}

live::ServerOptions with_page(live::ServerOptions options, const std::string& name) {
  options.name = name;
  options.files = web::page_files();
  return options;
}

}  // namespace

LiveFeed::LiveFeed(const runtime::RunConfig& config, live::WebSocketServer& server, std::uint32_t first_channel)
    : server_(server), channel_of_(fed_channels(first_channel)) {
  server_.advertise(channels(config.dds, channel_of_));
  const std::string robot = nlohmann::json{{"data", dds::robot_description(config).urdf}}.dump();
  server_.latch(robot_channel(channel_of_), 0, std::vector<std::uint8_t>(robot.begin(), robot.end()));
}

void LiveFeed::offer(const std::string& topic, const std::vector<std::uint8_t>& cdr, std::uint64_t log_time_ns) {
  const auto channel = channel_of_.find(topic);
  if (channel == channel_of_.end()) return;
  server_.publish(channel->second, log_time_ns, cdr);
  if (topic == dds::topic::kJointState) server_.time(log_time_ns);
}

LiveServer::LiveServer(live::ServerOptions options, const std::string& name)
    : server_(with_page(std::move(options), name), {}) {}

LiveFeed& LiveServer::add_session(const runtime::RunConfig& config) {
  return feeds_.emplace_back(config, server_, static_cast<std::uint32_t>(feeds_.size() * kChannelsPerSession));
}

live::ServerOptions parse_listen_address(const std::string& text) {
  live::ServerOptions o;
  const std::size_t colon = text.rfind(':');
  const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (colon == 0 || port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoul(port) > 65535) {
    throw std::invalid_argument(text + ": expected ADDR:PORT, such as 127.0.0.1:8765 (port 0: any free one)");
  }
  o.address = text.substr(0, colon);
  o.port = static_cast<std::uint16_t>(std::stoul(port));
  return o;
}

}  // namespace subtask::cli
