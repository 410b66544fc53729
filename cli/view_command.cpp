// `subtask view [--config CONFIG] [--set key=value]... [--session NAME] [--listen ADDR:PORT]
// [--until-end] [--as-recorder]`: a live view of a session (live_feed.hpp, docs/live.md), fed by
// best-effort readers of every topic: a recorder's that never holds up a writer.
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "arguments.hpp"
#include "live_feed.hpp"
#include "subtask/dds/recorder.hpp"
#include "subtask/dds/stop.hpp"

namespace subtask::cli {
namespace {

constexpr const char* kDescription =
    "Serves a session live over Foxglove's WebSocket protocol (foxglove.websocket.v1), at\n"
    "ws://ADDR:PORT: Foxglove's 'Foxglove WebSocket' connection shows it as it does a recording.\n"
    "Every topic is a channel with the recording's schema and encoding; the arm's link frames are\n"
    "foxglove.FrameTransforms on frame_transforms, its URDF is on robot_description, and the\n"
    "run's simulated time goes out as Time frames. The readers are best effort: a viewer never\n"
    "slows a run, and a slow client loses only its own frames. Runs until SIGINT/SIGTERM, or with\n"
    "--until-end until the run's final state has been sent. It joins a run as it finds it; with\n"
    "--as-recorder a run started with one more dds.recorders waits for it before its first step.\n"
    "CONFIG supplies the DDS settings and the arm; --session joins a run's session.";

struct ViewOptions {
  std::string config_path, listen = "127.0.0.1:8765";
  std::vector<std::string> overrides;
  std::size_t client_buffer = live::ServerOptions{}.client_buffer_bytes;
  bool until_end = false, as_recorder = false;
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
  try {
    LiveFeed feed(config, listen);
    dds::Participant participant(config.dds, "subtask_view");
    dds::RecorderOptions options;  // a view never holds up the run's writers (docs/live.md)
    options.best_effort = options.tap_frames = true;
    dds::Recorder readers(
        participant, {}, "",
        [&](const std::string& topic, const std::vector<std::uint8_t>& cdr, std::uint64_t time_ns) {
          feed.offer(topic, cdr, time_ns);
        },
        options);
    readers.describe_robot(config);
    std::fprintf(stderr, "subtask view: ws://%s:%u (session '%s')\n", listen.address.c_str(), feed.server().port(),
                 config.dds.session.c_str());
    // With --until-end, the run is over when its final state came or, that state lost (the
    // readers are best effort), when its nodes have all left.
    bool announced = false, writers_seen = false;
    while (!dds::stop_requested()) {
      if (o.as_recorder && !announced) announced = readers.announce_when_matched(config);
      const bool writers = readers.step_writers_present();
      if (o.until_end && (readers.saw_last_state() || (writers_seen && !writers))) break;
      writers_seen |= writers;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const bool drained = feed.server().drain(std::chrono::steady_clock::now() + std::chrono::seconds(3));
    const live::ServerStats stats = feed.server().stats();
    std::fprintf(stderr, "subtask view: %llu messages read, %llu frames sent, %llu dropped%s\n",
                 static_cast<unsigned long long>(readers.total()), static_cast<unsigned long long>(stats.sent),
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
