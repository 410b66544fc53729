// A session's samples served live (docs/live.md): a Foxglove WebSocket server with a channel per
// project topic (the recording's schema and encoding), the link frames as
// foxglove.FrameTransforms, the URDF latched on robot_description, and the simulated time;
// its port also serves the built-in page (web/).
// `subtask view` feeds it from readers of its own, `subtask run --live` from its recorder's.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "subtask/live/websocket_server.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::cli {

class LiveFeed {
 public:
  // Serves `config`'s session and arm. Throws std::runtime_error if it cannot listen.
  LiveFeed(const runtime::RunConfig& config, const live::ServerOptions& options);

  // A recorder's tap (dds::Recorder::Tap, with RecorderOptions::tap_frames): never waits.
  void offer(const std::string& topic, const std::vector<std::uint8_t>& cdr, std::uint64_t log_time_ns);
  live::WebSocketServer& server() { return server_; }

 private:
  const std::map<std::string, std::uint32_t> channel_of_;  // topic (unprefixed) -> channel id; before server_
  live::WebSocketServer server_;
};

// "ADDR:PORT" as ServerOptions; std::invalid_argument naming `text` otherwise.
live::ServerOptions parse_listen_address(const std::string& text);

}  // namespace subtask::cli
