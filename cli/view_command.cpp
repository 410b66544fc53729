// `subtask view [--config CONFIG] [--set key=value]... [--session NAME] [--listen ADDR:PORT]
// [--until-end] [--as-recorder]`: a live view of a session, or of every session it finds
// (live_feed.hpp, docs/live.md), fed by best-effort readers of every topic: a recorder's that
// never holds up a writer.
#include <chrono>
#include <cstdio>
#include <list>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "arguments.hpp"
#include "live_feed.hpp"
#include "subtask/dds/recorder.hpp"
#include "subtask/dds/stop.hpp"
#include "subtask/dds/topics.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kDescription =
    "Serves a session live over Foxglove's WebSocket protocol (foxglove.websocket.v1), at\n"
    "ws://ADDR:PORT, and the built-in page at http://ADDR:PORT/: Foxglove's 'Foxglove WebSocket'\n"
    "connection shows it as it does a recording. Every topic is a channel with the recording's\n"
    "schema and encoding; the arm's link frames are foxglove.FrameTransforms on frame_transforms,\n"
    "its URDF is on robot_description, and the run's simulated time goes out as Time frames. The\n"
    "readers are best effort: a viewer never slows a run, and a slow client loses only its own\n"
    "frames. Runs until SIGINT/SIGTERM, or with --until-end until the runs' final states have\n"
    "been sent. It joins a run as it finds it; with --as-recorder a run started with one more\n"
    "dds.recorders waits for it before its first step. CONFIG supplies the DDS settings and the\n"
    "arm; --session joins one session, and without it (and no dds.session) the view joins every\n"
    "session it finds on the domain under dds.prefix, up to 16.";

// Sessions joined at most: each takes a DDS participant and a block of channels.
constexpr std::size_t kMaxSessions = 16;

struct ViewOptions {
  std::string config_path, listen = "127.0.0.1:8765";
  std::vector<std::string> overrides;
  std::size_t client_buffer = live::ServerOptions{}.client_buffer_bytes;
  bool until_end = false, as_recorder = false;
};

// The sessions whose nodes' announce writers discovery has shown, as they come (on the
// middleware's discovery thread) and as the view takes them (on its own).
class SessionFinder {
 public:
  explicit SessionFinder(const dds::DdsConfig& dds)
      : participant_(dds, "subtask_view", [this, dds](const std::string& topic_name) {
          const std::optional<std::string> session = dds.session_of(topic_name, dds::topic::kAnnounce);
          std::lock_guard<std::mutex> lock(mutex_);
          if (session && seen_.insert(*session).second) fresh_.push_back(*session);
        }) {}
  std::vector<std::string> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(fresh_, {});
  }

 private:
  std::mutex mutex_;
  std::set<std::string> seen_;
  std::vector<std::string> fresh_;
  dds::Participant participant_;  // last: its listener uses the members above
};

// One session's readers, feeding the server.
struct Joined {
  Joined(const runtime::RunConfig& session_config, LiveFeed& feed)
      : config(session_config),
        participant(config.dds, "subtask_view"),
        readers(
            participant, {}, "",
            [&feed](const std::string& topic, const std::vector<std::uint8_t>& cdr, std::uint64_t time_ns) {
              feed.offer(topic, cdr, time_ns);
            },
            options()) {
    readers.describe_robot(config);
  }
  static dds::RecorderOptions options() {
    dds::RecorderOptions o;  // a view never holds up the run's writers (docs/live.md)
    o.best_effort = o.tap_frames = true;
    return o;
  }
  // With --until-end, a session is over when its final state came or, that state lost (the
  // readers are best effort), when its nodes have all left.
  bool ended() {
    const bool writers = readers.step_writers_present();
    const bool over = readers.saw_last_state() || (writers_seen && !writers);
    writers_seen |= writers;
    return over;
  }

  runtime::RunConfig config;
  dds::Participant participant;
  dds::Recorder readers;
  bool announced = false, writers_seen = false;
};

int view(const ViewOptions& o) {
  runtime::RunConfig config;
  live::ServerOptions listen;
  try {
    config = load_config_or_defaults(o.config_path, o.overrides);
    listen = parse_listen_address(o.listen);
    listen.client_buffer_bytes = o.client_buffer;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask view: %s\n", e.what());
    return runtime::kExitUsage;
  }
  dds::install_stop_handlers();
  const bool finding = config.dds.session.empty();
  try {
    LiveServer server(listen, finding ? "subtask view (every session found)"
                                      : "subtask view (session '" + config.dds.session + "')");
    std::unique_ptr<SessionFinder> finder;
    if (finding) finder = std::make_unique<SessionFinder>(config.dds);
    std::list<Joined> joined;
    std::vector<std::string> sessions{config.dds.session};
    std::fprintf(stderr, "subtask view: ws://%s:%u, the page at http://%s:%u/ (%s)\n", listen.address.c_str(),
                 server.server().port(), listen.address.c_str(), server.server().port(),
                 finding ? "every session it finds" : ("session '" + config.dds.session + "'").c_str());
    while (!dds::stop_requested()) {
      if (finder) sessions = finder->take();
      for (const std::string& session : sessions) {
        if (joined.size() == kMaxSessions) {
          std::fprintf(stderr, "subtask view: session '%s' not joined: at most %zu\n", session.c_str(), kMaxSessions);
          continue;
        }
        runtime::RunConfig session_config = config;
        session_config.dds.session = session;
        joined.emplace_back(session_config, server.add_session(session_config));
        if (finding) std::fprintf(stderr, "subtask view: joined session '%s'\n", session.c_str());
      }
      sessions.clear();
      bool all_ended = !joined.empty();
      for (Joined& j : joined) {
        if (o.as_recorder && !j.announced) j.announced = j.readers.announce_when_matched(j.config);
        all_ended &= j.ended();
      }
      if (o.until_end && all_ended) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const bool drained = server.server().drain(std::chrono::steady_clock::now() + std::chrono::seconds(3));
    const live::ServerStats stats = server.server().stats();
    std::uint64_t read = 0;
    for (const Joined& j : joined) read += j.readers.total();
    std::fprintf(stderr, "subtask view: %llu messages read, %llu frames sent, %llu dropped%s\n",
                 static_cast<unsigned long long>(read), static_cast<unsigned long long>(stats.sent),
                 static_cast<unsigned long long>(stats.dropped), drained ? "" : " (a client had not taken all in 3 s)");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subtask view: %s\n", e.what());
    return runtime::kExitFailure;
  }
  return runtime::kExitOk;
}

}  // namespace

Run view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  app.footer(kDescription);
  app.add_option("--config", o->config_path, "the run's config: its DDS settings, and the arm shown")->type_name("CONFIG");
  runtime::add_config_overrides(app, o->overrides);
  app.add_option("--listen", o->listen, "where the server listens (default: 127.0.0.1:8765; port 0: any)")
      ->type_name("ADDR:PORT");
  app.add_option("--client-buffer", o->client_buffer,
                 "a client's unsent bytes before it loses new frames (default: 8 MiB)")
      ->type_name("BYTES")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 32));
  app.add_flag("--until-end", o->until_end, "end once the run's final state has been sent");
  app.add_flag("--as-recorder", o->as_recorder,
               "announce to the run's plant as one of its dds.recorders: a run started with one more recorder "
               "waits for this view before its first step");
  return [o] { return view(*o); };
}

}  // namespace subtask::cli
