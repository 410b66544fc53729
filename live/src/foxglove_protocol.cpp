#include "subtask/live/foxglove_protocol.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace subtask::live {
namespace {

using nlohmann::json;

void put_le(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// The deepest nesting of objects and arrays in `text`, outside strings, read before parsing so
// that a hostile client's nesting never reaches the parser's recursion.
int nesting(const std::string& text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return deepest;
}

// A JSON number that is a 32-bit unsigned integer.
std::optional<std::uint32_t> id_of(const json& v) {
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > 0xffffffffu) return std::nullopt;
  return static_cast<std::uint32_t>(v.get<std::uint64_t>());
}

}  // namespace

std::string server_info(const std::string& name, const std::string& session_id) {
  return json{{"op", "serverInfo"}, {"name", name}, {"capabilities", {"time"}}, {"supportedEncodings", json::array()},
              {"metadata", json::object()}, {"sessionId", session_id}}
      .dump();
}

std::string advertise(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id}, {"topic", c.topic}, {"encoding", c.encoding}, {"schemaName", c.schema_name},
                    {"schema", c.schema}, {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string status(int level, const std::string& message) {
  return json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

std::vector<std::uint8_t> message_frame(std::uint32_t subscription, std::uint64_t time_ns, const std::uint8_t* payload,
                                        std::size_t size) {
  std::vector<std::uint8_t> out;
  out.reserve(13 + size);
  out.push_back(1);
  put_le(out, subscription, 4);
  put_le(out, time_ns, 8);
  out.insert(out.end(), payload, payload + size);
  return out;
}

std::vector<std::uint8_t> time_frame(std::uint64_t time_ns) {
  std::vector<std::uint8_t> out{2};
  put_le(out, time_ns, 8);
  return out;
}

std::optional<std::uint32_t> ClientSubscriptions::subscription(std::uint32_t channel) const {
  const auto it = by_channel_.find(channel);
  if (it == by_channel_.end()) return std::nullopt;
  return it->second;
}

std::string ClientSubscriptions::handle(const std::string& text) {
  added_.clear();
  if (text.size() > kMaxClientMessage) {
    return status(2, "refused a message of " + std::to_string(text.size()) + " bytes (at most " +
                         std::to_string(kMaxClientMessage) + ")");
  }
  if (nesting(text) > kMaxClientDepth) {
    return status(2, "refused a message nested deeper than " + std::to_string(kMaxClientDepth));
  }
  const json m = json::parse(text, nullptr, false);
  if (m.is_discarded() || !m.is_object()) return status(2, "refused a message that is not a JSON object");
  const auto op = m.find("op");
  if (op == m.end() || !op->is_string()) return status(2, "refused a message without a string 'op'");
  std::vector<std::string> errors;
  if (*op == "subscribe") {
    const auto subs = m.find("subscriptions");
    if (subs == m.end() || !subs->is_array()) return status(2, "subscribe: no 'subscriptions' array");
    for (const json& s : *subs) {
      const std::optional<std::uint32_t> id = s.is_object() && s.contains("id") ? id_of(s["id"]) : std::nullopt;
      const std::optional<std::uint32_t> channel =
          s.is_object() && s.contains("channelId") ? id_of(s["channelId"]) : std::nullopt;
      if (!id || !channel) {
        errors.push_back("a subscription without a 32-bit 'id' and 'channelId'");
      } else if (std::find(channels_.begin(), channels_.end(), *channel) == channels_.end()) {
        errors.push_back("channel " + std::to_string(*channel) + " is not advertised");
      } else if (by_subscription_.count(*id)) {
        errors.push_back("subscription id " + std::to_string(*id) + " is in use");
      } else if (by_channel_.count(*channel)) {
        errors.push_back("channel " + std::to_string(*channel) + " is already subscribed");
      } else {
        by_channel_[*channel] = *id;
        by_subscription_[*id] = *channel;
        added_.emplace_back(*channel, *id);
      }
    }
  } else if (*op == "unsubscribe") {
    const auto ids = m.find("subscriptionIds");
    if (ids == m.end() || !ids->is_array()) return status(2, "unsubscribe: no 'subscriptionIds' array");
    for (const json& v : *ids) {
      const std::optional<std::uint32_t> id = id_of(v);
      const auto it = id ? by_subscription_.find(*id) : by_subscription_.end();
      if (it == by_subscription_.end()) {
        errors.push_back("no subscription " + v.dump());
        continue;
      }
      by_channel_.erase(it->second);
      by_subscription_.erase(it);
    }
  } else {
    return status(2, "refused op '" + op->get<std::string>() + "' (this server knows subscribe and unsubscribe)");
  }
  if (errors.empty()) return "";
  std::string message = op->get<std::string>() + ":";
  for (const std::string& e : errors) message += (message.back() == ':' ? " " : "; ") + e;
  return status(2, message);
}

}  // namespace subtask::live
