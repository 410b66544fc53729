// A Foxglove WebSocket server (foxglove_protocol.hpp) on websocketpp, in a thread of its own:
// clients connect, get Server Info and the channels, subscribe, and get each published message
// of their channels. Publishing never waits: a message is handed to the server's thread, and a
// client with more than `client_buffer_bytes` not yet sent loses it, for itself alone, so a
// slow or stalled client costs nothing but its own frames. The same port answers plain HTTP
// with ServerOptions::files (the built-in page). docs/live.md.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "subtask/live/foxglove_protocol.hpp"

namespace subtask::live {

// A file served over plain HTTP on the server's port (the built-in page): GET `path`.
struct StaticFile {
  std::string path;          // "/index.html"; "/" serves "/index.html"
  std::string content_type;  // "text/html; charset=utf-8"
  std::string_view body;     // must outlive the server (the page is built into the program)
};

struct ServerOptions {
  std::string address = "127.0.0.1";  // an IP address to listen on; 0.0.0.0 for every interface
  std::uint16_t port = 8765;          // 0: any free port (port() says which)
  std::string name = "subtask";       // Server Info's name
  std::size_t client_buffer_bytes = 8u << 20;  // a client's unsent frames before it loses new ones
  std::vector<StaticFile> files;  // answered to HTTP GET; anything else is 404
};

struct ServerStats {
  std::size_t clients = 0;
  std::uint64_t sent = 0;     // frames handed to a client's socket
  std::uint64_t dropped = 0;  // frames a client lost, its buffer full (or the server's thread behind)
};

class WebSocketServer {
 public:
  // Listens and serves `channels`. Throws std::runtime_error naming the address if it cannot
  // listen there (in use, not an address of this host).
  WebSocketServer(const ServerOptions& options, std::vector<Channel> channels);
  ~WebSocketServer();  // closes every connection and stops the thread
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  std::uint16_t port() const;
  // From any thread: more channels, advertised to the clients connected and to every later one
  // (a session `subtask view` found). Their ids must be new.
  void advertise(std::vector<Channel> channels);
  // From any thread, never waiting: the message on `channel`, stamped `time_ns` [ns], to each
  // client subscribed to it.
  void publish(std::uint32_t channel, std::uint64_t time_ns, std::vector<std::uint8_t> payload);
  // As publish(), and kept: each later subscriber of `channel` gets it first (the robot's URDF).
  void latch(std::uint32_t channel, std::uint64_t time_ns, std::vector<std::uint8_t> payload);
  // The server's time [ns] to every client (a Time frame; the run's simulated time).
  void time(std::uint64_t time_ns);
  ServerStats stats() const;
  // Waits until every message published so far has left for the clients' sockets (a client
  // that stalls loses what is left), or until `deadline`; false at the deadline.
  bool drain(std::chrono::steady_clock::time_point deadline);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace subtask::live
