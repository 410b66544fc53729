// Records DDS topics to an MCAP file: each sample's CDR bytes exactly as received (a raw type
// that matches the topic's type by name and never deserializes), one schema per type (the
// project's IDL text, encoding "omgidl"), message encoding "cdr". Readers use the step topics'
// reliable, deep QoS, so a lockstep run loses nothing; completed chunks reach the disk at least
// every flush period, so a killed recorder leaves them readable. A step sample the lockstep's
// repair sent again (lockstep_reader_qos()) is recorded once. Log times are the run's simulated
// time, so a replay runs at the simulation's pace; publish times are the wall clock's.
//
// A tap sees every recorded sample as well: `subtask run` collects its summary from the same
// readers (one set of readers per process: each one more costs every writer a send per sample).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <mutex>
#include <string>
#include <vector>

#include "subtask/dds/endpoint.hpp"
#include "subtask/dds/participant.hpp"
#include "subtask/dds/raw_type.hpp"
#include "subtask/dds/recorded_arm.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/runtime/run_config.hpp"
#include "subtask/recording/cdr_decoder.hpp"
#include "subtask/recording/mcap_writer.hpp"

namespace subtask::dds {

// The channels of a recording, as every recording has them: the topic's DDS name (prefixed),
// one schema per type (the project's IDL text, encoding "omgidl"), message encoding "cdr".
class RecordingChannels {
 public:
  std::uint16_t add(recording::McapWriter& writer, const DdsConfig& dds, const TopicInfo& topic);

 private:
  std::map<std::string, std::uint16_t> schemas_;  // type name -> schema id
};

struct RecorderOptions {
  // The step topics' readers best effort: the recorder never holds up a writer, and what it
  // cannot keep up with it misses (a live view, docs/live.md). Events and commands stay reliable.
  bool best_effort = false;
  // The tap gets each joint_state's link frames too, as topic kFrameTransformsTopic (once
  // describe_robot() has named the arm), as a recording has them.
  bool tap_frames = false;
};

class Recorder {
 public:
  // How often the open chunk is written out (flush()): at most this much is lost to a kill.
  static constexpr std::chrono::milliseconds kFlushPeriod{250};

  // Called for each recorded sample with its log time [ns] (below), from the middleware's
  // threads, one call at a time.
  using Tap = std::function<void(const std::string& topic, const std::vector<std::uint8_t>& cdr, std::uint64_t log_time_ns)>;

  // Records `topics` (names without prefix; all project topics if empty) to `path` (none: only
  // to the tap).
  Recorder(Participant& participant, const std::vector<std::string>& topics, const std::string& path,
           Tap tap = nullptr, RecorderOptions options = {});
  ~Recorder();

  // Announces this recorder to the run's plant (the start handshake, handshake.hpp) once every
  // recorded step topic has matched a publisher; call periodically. True once announced.
  // Through the recorder's own `announce` topic: this participant cannot hold a typed one
  // beside it. Throws NodeError if it cannot publish.
  bool announce_when_matched(const runtime::RunConfig& config);

  // Adds the run's arm to the file (attachment and metadata), so readers can rebuild it, and,
  // if joint_state is recorded, its link frames for each state (link_frames()) to the file and,
  // with RecorderOptions::tap_frames, to the tap.
  void describe_robot(const runtime::RunConfig& config);
  // Writes the open chunk to disk (call periodically).
  void flush();
  // The file's first write error, such as a full disk, and what it cost ("" if none). The
  // recording stops there; finish() still closes a valid file with every chunk written before.
  std::string error() const;
  // Records until no recorded step topic has a publisher left (each node leaves once its
  // samples are acknowledged, so then everything it sent is here) or until `deadline`, and
  // finishes the file.
  void finish(Clock::time_point deadline);
  // Finishes the file (an error is kept for error()).
  void close();

  // Whether the final joint_state (last = true) has been recorded.
  bool saw_last_state() const { return saw_last_.load(); }
  // Whether any recorded step topic has a publisher (the run's nodes are there).
  bool step_writers_present() const;
  // Messages recorded per topic (in project_topics() order of the recorded topics).
  std::vector<std::pair<std::string, std::uint64_t>> counts() const;
  std::uint64_t total() const;

 private:
  class Channel;
  bool writers_matched() const;
  void write(Channel& channel, const std::vector<std::uint8_t>& bytes, std::int64_t source_ns);

  Participant& participant_;
  const RecorderOptions options_;
  mutable std::mutex mutex_;
  std::optional<recording::McapWriter> writer_;
  Tap tap_;
  recording::IdlStruct state_type_;  // to read joint_state's `last` flag
  std::size_t state_last_field_ = 0, state_q_field_ = 0;
  struct Arm {
    RobotModel model;
    Vector3 tool_offset;
    std::uint16_t channel;  // of its link frames in the file
  };
  std::optional<Arm> arm_;  // once describe_robot()
  std::vector<std::unique_ptr<Channel>> channels_;
  std::optional<Writer<RawSample, RawType>> announcement_;  // kept: the plant may match late
  std::atomic<bool> saw_last_{false};
  // Every message's log time [ns]: the simulated time t of the newest step sample recorded (an
  // event gets the run's time when it came; 0 before step 0). The wall time of its sending is
  // its publish time.
  std::uint64_t run_time_ns_ = 0;
};

}  // namespace subtask::dds
