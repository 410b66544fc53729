// The server's side of Foxglove's WebSocket protocol, foxglove.websocket.v1
// (https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md), without a socket: the
// messages it sends, and one client's subscriptions from the messages it receives. The server
// offers channels (advertise) and, with the "time" capability, the run's simulated time; a
// client subscribes to channels and gets each message as a binary frame. docs/live.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace subtask::live {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";
// A client's text message longer than this is refused unread [bytes] (the longest it has reason
// to send, a subscription of every channel, is a few kB).
inline constexpr std::size_t kMaxClientMessage = 64 * 1024;
// A client message nested deeper than this is refused (none of the protocol's is deeper than 3).
inline constexpr int kMaxClientDepth = 8;

// A channel as Advertise names it.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;            // "subtask/joint_state"
  std::string encoding;         // of each message: "cdr", "json"
  std::string schema_name;      // "subtask::msg::JointState"
  std::string schema;           // its text (OMG IDL, JSON Schema)
  std::string schema_encoding;  // "omgidl", "jsonschema"
};

// The JSON messages the server sends: Server Info (capability "time"), Advertise, Status
// (level 0 info, 1 warning, 2 error).
std::string server_info(const std::string& name, const std::string& session_id);
std::string advertise(const std::vector<Channel>& channels);
std::string status(int level, const std::string& message);

// The binary frames: Message Data (opcode 1: subscription, timestamp [ns], payload) and Time
// (opcode 2: the server's time [ns]), integers little-endian.
std::vector<std::uint8_t> message_frame(std::uint32_t subscription, std::uint64_t time_ns, const std::uint8_t* payload,
                                        std::size_t size);
std::vector<std::uint8_t> time_frame(std::uint64_t time_ns);

// One client's subscriptions: at most one per channel, each with the id the client chose.
class ClientSubscriptions {
 public:
  explicit ClientSubscriptions(std::vector<std::uint32_t> channel_ids) : channels_(std::move(channel_ids)) {}
  // Channels advertised later, which the client may subscribe to from now on.
  void offer(const std::vector<std::uint32_t>& channel_ids) {
    channels_.insert(channels_.end(), channel_ids.begin(), channel_ids.end());
  }

  // What the client's text message asked for; never throws. Returns the Status message to send
  // back, naming what was wrong with it ("" if nothing was): not JSON, too long or too deep, an
  // unknown op, a subscription of a channel that is not advertised or already subscribed, an
  // id in use, an unsubscription of an unknown id. The valid parts of a message still apply.
  std::string handle(const std::string& text);
  // Subscriptions made by the last handle(), channel and subscription id (to send a latched
  // message to a new subscriber).
  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& added() const { return added_; }
  // The client's subscription of `channel`, if it has one.
  std::optional<std::uint32_t> subscription(std::uint32_t channel) const;

 private:
  std::vector<std::uint32_t> channels_;
  std::map<std::uint32_t, std::uint32_t> by_channel_;       // channel -> subscription
  std::map<std::uint32_t, std::uint32_t> by_subscription_;  // subscription -> channel
  std::vector<std::pair<std::uint32_t, std::uint32_t>> added_;
};

}  // namespace subtask::live
