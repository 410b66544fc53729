// Sessions' samples served live (docs/live.md): a Foxglove WebSocket server with, for each
// session, a channel per project topic (the recording's schema and encoding), the link frames
// as foxglove.FrameTransforms, the URDF latched on robot_description, and the simulated time;
// its port also serves the built-in page (web/). `subtask view` feeds it from readers of its
// own, `subtask run --live` from its recorder's.
#pragma once

#include <cstdint>
#include <list>
#include <map>
#include <string>
#include <vector>

#include "subtask/live/websocket_server.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::cli {

// One session's channels on a LiveServer.
class LiveFeed {
 public:
  // Advertises `config`'s session on `server`, its channels numbered from `first_channel`, and
  // latches its URDF.
  LiveFeed(const runtime::RunConfig& config, live::WebSocketServer& server, std::uint32_t first_channel);

  // A recorder's tap (dds::Recorder::Tap, with RecorderOptions::tap_frames): never waits.
  void offer(const std::string& topic, const std::vector<std::uint8_t>& cdr, std::uint64_t log_time_ns);

 private:
  live::WebSocketServer& server_;
  const std::map<std::string, std::uint32_t> channel_of_;  // topic (unprefixed) -> channel id
};

class LiveServer {
 public:
  // Listens (std::runtime_error if it cannot) with the built-in page; `name` is Server Info's.
  LiveServer(live::ServerOptions options, const std::string& name);
  // Serves `config`'s session from now on; the feed lives as long as the server.
  LiveFeed& add_session(const runtime::RunConfig& config);
  live::WebSocketServer& server() { return server_; }

 private:
  live::WebSocketServer server_;
  std::list<LiveFeed> feeds_;
};

// "ADDR:PORT" as ServerOptions; std::invalid_argument naming `text` otherwise.
live::ServerOptions parse_listen_address(const std::string& text);

}  // namespace subtask::cli
