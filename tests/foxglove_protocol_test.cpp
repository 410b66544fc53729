// The live view's Foxglove WebSocket protocol without a socket: the server's messages as the
// spec lays them out, one client's subscriptions, and every malformed message refused by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "subtask/live/foxglove_protocol.hpp"

namespace subtask::live {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, ServerMessagesAreTheSpecs) {
  const json info = json::parse(server_info("subtask", "42"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json({"time"}));
  EXPECT_EQ(info["sessionId"], "42");
  const json ad = json::parse(advertise({{7, "p/joint_state", "cdr", "subtask::msg::JointState", "struct X {};", "omgidl"}}));
  EXPECT_EQ(ad["op"], "advertise");
  EXPECT_EQ(ad["channels"][0], json({{"id", 7}, {"topic", "p/joint_state"}, {"encoding", "cdr"},
                                     {"schemaName", "subtask::msg::JointState"}, {"schema", "struct X {};"},
                                     {"schemaEncoding", "omgidl"}}));
  EXPECT_EQ(json::parse(status(2, "no"))["level"], 2);
}

TEST(FoxgloveProtocol, FramesAreLittleEndian) {
  const std::uint8_t payload[] = {0xaa, 0xbb};
  const std::vector<std::uint8_t> m = message_frame(0x01020304u, 0x1122334455667788ull, payload, 2);
  EXPECT_EQ(m, (std::vector<std::uint8_t>{1, 4, 3, 2, 1, 0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11, 0xaa, 0xbb}));
  EXPECT_EQ(time_frame(1), (std::vector<std::uint8_t>{2, 1, 0, 0, 0, 0, 0, 0, 0}));
}

TEST(FoxgloveProtocol, SubscribesAndUnsubscribes) {
  ClientSubscriptions c({1, 2, 3});
  EXPECT_EQ(c.handle(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":1},{"id":11,"channelId":3}]})"), "");
  EXPECT_EQ(c.added(), (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{1, 10}, {3, 11}}));
  EXPECT_EQ(c.subscription(1), 10u);
  EXPECT_EQ(c.subscription(2), std::nullopt);
  EXPECT_EQ(c.handle(R"({"op":"unsubscribe","subscriptionIds":[10]})"), "");
  EXPECT_EQ(c.subscription(1), std::nullopt);
  EXPECT_EQ(c.handle(R"({"op":"subscribe","subscriptions":[{"id":10,"channelId":2}]})"), "");  // an id freed is free
  EXPECT_EQ(c.subscription(2), 10u);
  // A channel advertised later (a session the view found) can be subscribed from then on.
  EXPECT_NE(c.handle(R"({"op":"subscribe","subscriptions":[{"id":12,"channelId":64}]})"), "");
  c.offer({64});
  EXPECT_EQ(c.handle(R"({"op":"subscribe","subscriptions":[{"id":12,"channelId":64}]})"), "");
  EXPECT_EQ(c.subscription(64), 12u);
}

// Each refusal names its cause; the valid parts of a message still apply.
TEST(FoxgloveProtocol, RefusesWhatIsWrongByName) {
  ClientSubscriptions c({1, 2});
  const auto message = [&](const std::string& text) {
    const std::string reply = c.handle(text);
    return reply.empty() ? std::string() : json::parse(reply)["message"].get<std::string>();
  };
  EXPECT_EQ(message("{not json"), "refused a message that is not a JSON object");
  EXPECT_EQ(message("[1]"), "refused a message that is not a JSON object");
  EXPECT_EQ(message(R"({"subscriptions":[]})"), "refused a message without a string 'op'");
  EXPECT_EQ(message(R"({"op":"setParameters"})"), "refused op 'setParameters' (this server knows subscribe and unsubscribe)");
  EXPECT_EQ(message(R"({"op":"subscribe"})"), "subscribe: no 'subscriptions' array");
  EXPECT_EQ(message(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":9},{"id":-1,"channelId":1},)"
                    R"({"id":4294967296,"channelId":1},{"id":5,"channelId":1}]})"),
            "subscribe: channel 9 is not advertised; a subscription without a 32-bit 'id' and 'channelId'; "
            "a subscription without a 32-bit 'id' and 'channelId'");
  EXPECT_EQ(c.subscription(1), 5u);
  EXPECT_EQ(message(R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":2},{"id":6,"channelId":1}]})"),
            "subscribe: subscription id 5 is in use; channel 1 is already subscribed");
  EXPECT_EQ(message(R"({"op":"unsubscribe","subscriptionIds":[7,"x"]})"), "unsubscribe: no subscription 7; no subscription \"x\"");
  EXPECT_EQ(message(std::string(kMaxClientDepth + 1, '[') + std::string(kMaxClientDepth + 1, ']')),
            "refused a message nested deeper than 8");
  EXPECT_EQ(message(R"({"op":"x","s":"[[[[[[[[[[[["})"), "refused op 'x' (this server knows subscribe and unsubscribe)");
  EXPECT_EQ(message(std::string(kMaxClientMessage + 1, ' ')), "refused a message of 65537 bytes (at most 65536)");
  EXPECT_EQ(c.subscription(1), 5u);  // none of it harmed the subscription made
}

}  // namespace
}  // namespace subtask::live
