#include "subtask/live/websocket_server.hpp"

#define ASIO_STANDALONE
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace subtask::live {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

// Messages handed to the server's thread and not yet taken: beyond this, new ones are dropped
// for every client (the thread is far behind; its queue must not grow without bound).
constexpr std::size_t kMaxPending = 1u << 16;
// The server's thread takes what was handed to it this often: one wake-up for a batch, not one
// per message (a lockstep run publishes tens of thousands a second, on the run's own cores).
constexpr auto kBatchPeriod = std::chrono::milliseconds(5);

// A message, or a Time frame, handed to the server's thread.
struct Outgoing {
  bool is_time = false;
  std::uint32_t channel = 0;
  std::uint64_t time_ns = 0;
  std::vector<std::uint8_t> payload;
};

}  // namespace

struct WebSocketServer::Impl {
  ServerOptions options;
  std::vector<Channel> channels;
  std::vector<std::uint32_t> channel_ids;
  Server server;
  std::thread thread;
  std::uint16_t port = 0;
  std::atomic<std::size_t> pending{0};  // handed over and not yet delivered
  std::mutex queue_mutex;
  std::vector<Outgoing> queue;  // handed over, not yet taken; under queue_mutex
  std::vector<Outgoing> batch;  // the server thread's: what it took (its storage kept)
  std::unique_ptr<asio::steady_timer> batch_timer;
  std::atomic<std::uint64_t> sent{0}, dropped{0};
  std::atomic<std::size_t> client_count{0};
  // The server thread's alone: the clients and the latched messages.
  std::map<Handle, ClientSubscriptions, std::owner_less<Handle>> clients;
  std::map<std::uint32_t, std::pair<std::uint64_t, std::vector<std::uint8_t>>> latched;
  std::mutex closed_mutex;
  std::condition_variable closed;

  // On the server's thread.
  void send(const Handle& h, const std::vector<std::uint8_t>& frame) {
    websocketpp::lib::error_code ec;
    Server::connection_ptr c = server.get_con_from_hdl(h, ec);
    if (ec || c->get_buffered_amount() > options.client_buffer_bytes) {
      ++dropped;
      return;
    }
    c->send(frame.data(), frame.size(), websocketpp::frame::opcode::binary);
    ++sent;
  }
  void send_text(const Handle& h, const std::string& text) {
    websocketpp::lib::error_code ec;
    server.send(h, text, websocketpp::frame::opcode::text, ec);
  }
  // From any thread: never waits beyond the moment the server's thread swaps the queue.
  void hand_over(Outgoing o) {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (queue.size() >= kMaxPending) {
      dropped += std::max<std::size_t>(client_count.load(), 1);
      return;
    }
    queue.push_back(std::move(o));
    ++pending;
  }
  // On the server's thread, every kBatchPeriod.
  void take_batch() {
    {
      std::lock_guard<std::mutex> lock(queue_mutex);
      batch.swap(queue);
    }
    for (const Outgoing& o : batch) {
      if (o.is_time) {
        const std::vector<std::uint8_t> frame = time_frame(o.time_ns);
        for (auto& [h, subs] : clients) send(h, frame);
      } else {
        deliver(o.channel, o.time_ns, o.payload);
      }
    }
    pending -= batch.size();
    batch.clear();
    batch_timer->expires_after(kBatchPeriod);
    batch_timer->async_wait([this](const std::error_code& ec) {
      if (!ec) take_batch();
    });
  }
  void deliver(std::uint32_t channel, std::uint64_t time_ns, const std::vector<std::uint8_t>& payload) {
    for (auto& [h, subs] : clients) {
      if (const auto id = subs.subscription(channel)) send(h, message_frame(*id, time_ns, payload.data(), payload.size()));
    }
  }
};

WebSocketServer::WebSocketServer(const ServerOptions& options, std::vector<Channel> channels)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = options;
  s.channels = std::move(channels);
  for (const Channel& c : s.channels) s.channel_ids.push_back(c.id);
  s.server.clear_access_channels(websocketpp::log::alevel::all);
  s.server.clear_error_channels(websocketpp::log::elevel::all);
  s.server.init_asio();
  s.server.set_reuse_addr(true);
  s.server.set_max_message_size(kMaxClientMessage);  // a larger frame closes its connection (1009)
  s.server.set_validate_handler([&s](Handle h) {
    Server::connection_ptr c = s.server.get_con_from_hdl(h);
    const auto& asked = c->get_requested_subprotocols();
    if (std::find(asked.begin(), asked.end(), kSubprotocol) == asked.end()) {
      c->set_status(websocketpp::http::status_code::bad_request);
      c->set_body(std::string("this server speaks the subprotocol ") + kSubprotocol + "\n");
      return false;
    }
    c->select_subprotocol(kSubprotocol);
    return true;
  });
  s.server.set_http_handler([&s](Handle h) {
    Server::connection_ptr c = s.server.get_con_from_hdl(h);
    std::string path = c->get_resource().substr(0, c->get_resource().find('?'));
    if (path == "/") path = "/index.html";
    const auto file = std::find_if(s.options.files.begin(), s.options.files.end(),
                                   [&path](const StaticFile& f) { return f.path == path; });
    if (c->get_request().get_method() != "GET" || file == s.options.files.end()) {
      c->set_status(websocketpp::http::status_code::not_found);
      c->set_body("not found\n");
      return;
    }
    c->set_status(websocketpp::http::status_code::ok);
    c->append_header("Content-Type", file->content_type);
    c->append_header("Cache-Control", "no-cache");
    c->set_body(std::string(file->body));
  });
  s.server.set_open_handler([&s](Handle h) {
    s.clients.emplace(h, ClientSubscriptions(s.channel_ids));
    s.client_count = s.clients.size();
    s.send_text(h, server_info(s.options.name, std::to_string(std::chrono::system_clock::now().time_since_epoch().count())));
    s.send_text(h, live::advertise(s.channels));
  });
  const auto gone = [&s](Handle h) {
    s.clients.erase(h);
    s.client_count = s.clients.size();
    std::lock_guard<std::mutex> lock(s.closed_mutex);
    s.closed.notify_all();
  };
  s.server.set_close_handler(gone);
  s.server.set_fail_handler(gone);
  s.server.set_message_handler([&s](Handle h, Server::message_ptr m) {
    const auto it = s.clients.find(h);
    if (it == s.clients.end()) return;
    if (m->get_opcode() != websocketpp::frame::opcode::text) {
      s.send_text(h, status(2, "refused a binary message (this server takes no client data)"));
      return;
    }
    const std::string reply = it->second.handle(m->get_payload());
    if (!reply.empty()) s.send_text(h, reply);
    for (const auto& [channel, id] : it->second.added()) {
      const auto l = s.latched.find(channel);
      if (l != s.latched.end()) s.send(h, message_frame(id, l->second.first, l->second.second.data(), l->second.second.size()));
    }
  });
  websocketpp::lib::error_code ec;
  const asio::ip::address address = asio::ip::make_address(options.address, ec);
  if (ec) throw std::runtime_error("live view: '" + options.address + "' is not an IP address");
  s.server.listen(asio::ip::tcp::endpoint(address, options.port), ec);
  if (ec) {
    throw std::runtime_error("live view: cannot listen on " + options.address + ":" + std::to_string(options.port) +
                             " (" + ec.message() + ")");
  }
  s.server.start_accept(ec);
  if (ec) throw std::runtime_error("live view: cannot accept connections (" + ec.message() + ")");
  s.port = s.server.get_local_endpoint(ec).port();
  s.batch_timer = std::make_unique<asio::steady_timer>(s.server.get_io_service());
  asio::post(s.server.get_io_service(), [&s] { s.take_batch(); });
  s.thread = std::thread([&s] { s.server.run(); });
}

WebSocketServer::~WebSocketServer() {
  Impl& s = *impl_;
  asio::post(s.server.get_io_service(), [&s] {
    websocketpp::lib::error_code ec;
    s.batch_timer->cancel();
    s.server.stop_listening(ec);
    for (auto& [h, subs] : s.clients) s.server.close(h, websocketpp::close::status::going_away, "server stopped", ec);
  });
  {  // A client answers the close once it has read what came before it; one that does not
     // (stalled) is cut off after 2 s.
    std::unique_lock<std::mutex> lock(s.closed_mutex);
    s.closed.wait_for(lock, std::chrono::seconds(2), [&s] { return s.client_count.load() == 0; });
  }
  s.server.stop();
  s.thread.join();
}

std::uint16_t WebSocketServer::port() const { return impl_->port; }

void WebSocketServer::advertise(std::vector<Channel> channels) {
  Impl& s = *impl_;
  asio::post(s.server.get_io_service(), [&s, channels = std::move(channels)] {
    std::vector<std::uint32_t> ids;
    for (const Channel& c : channels) ids.push_back(c.id);
    s.channels.insert(s.channels.end(), channels.begin(), channels.end());
    s.channel_ids.insert(s.channel_ids.end(), ids.begin(), ids.end());
    const std::string message = live::advertise(channels);
    for (auto& [h, subs] : s.clients) {
      subs.offer(ids);
      s.send_text(h, message);
    }
  });
}

void WebSocketServer::publish(std::uint32_t channel, std::uint64_t time_ns, std::vector<std::uint8_t> payload) {
  Impl& s = *impl_;
  if (s.client_count.load() == 0) return;
  s.hand_over({false, channel, time_ns, std::move(payload)});
}

void WebSocketServer::latch(std::uint32_t channel, std::uint64_t time_ns, std::vector<std::uint8_t> payload) {
  Impl& s = *impl_;
  asio::post(s.server.get_io_service(), [&s, channel, time_ns, payload = std::move(payload)]() mutable {
    s.deliver(channel, time_ns, payload);
    s.latched[channel] = {time_ns, std::move(payload)};
  });
}

void WebSocketServer::time(std::uint64_t time_ns) {
  Impl& s = *impl_;
  if (s.client_count.load() == 0) return;
  s.hand_over({true, 0, time_ns, {}});
}

bool WebSocketServer::drain(std::chrono::steady_clock::time_point deadline) {
  Impl& s = *impl_;
  while (std::chrono::steady_clock::now() < deadline) {
    auto unsent = std::make_shared<std::promise<std::size_t>>();
    std::future<std::size_t> answer = unsent->get_future();
    asio::post(s.server.get_io_service(), [&s, unsent] {
      std::size_t bytes = 0;
      for (auto& [h, subs] : s.clients) {
        websocketpp::lib::error_code ec;
        if (Server::connection_ptr c = s.server.get_con_from_hdl(h, ec); !ec) bytes += c->get_buffered_amount();
      }
      unsent->set_value(bytes);
    });
    if (answer.wait_until(deadline) != std::future_status::ready) return false;
    if (answer.get() == 0 && s.pending.load() == 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

ServerStats WebSocketServer::stats() const {
  return {impl_->client_count.load(), impl_->sent.load(), impl_->dropped.load()};
}

}  // namespace subtask::live
