// Records DDS topics to an MCAP file: each sample's CDR bytes exactly as received (a raw type
// that matches the topic's type by name and never deserializes), one schema per type (the
// project's IDL text, encoding "omgidl"), message encoding "cdr". Readers use the step topics'
// reliable, deep QoS, so a lockstep run loses nothing; completed chunks reach the disk at least
// every flush period, so a killed recorder leaves them readable.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "subtask/dds/participant.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/recording/cdr_decoder.hpp"
#include "subtask/recording/mcap_writer.hpp"

namespace subtask::dds {

class Recorder {
 public:
  // Records `topics` (names without prefix; all project topics if empty) to `path`.
  Recorder(Participant& participant, const std::vector<std::string>& topics, const std::string& path);
  ~Recorder();

  // Writes the open chunk to disk (call periodically).
  void flush();
  // Finishes the file.
  void close();

  // Whether every recorded step topic has matched a publisher (then it may announce, see
  // handshake.hpp).
  bool writers_matched() const;
  // Whether any recorded step topic still has a publisher (a node that has not left yet).
  bool step_writers_present() const;
  // Whether the final joint_state (last = true) has been recorded.
  bool saw_last_state() const { return saw_last_.load(); }
  // Messages recorded per topic (in project_topics() order of the recorded topics).
  std::vector<std::pair<std::string, std::uint64_t>> counts() const;
  std::uint64_t total() const;

 private:
  class Channel;
  void write(Channel& channel, const std::vector<std::uint8_t>& bytes, std::int64_t source_ns);

  Participant& participant_;
  mutable std::mutex mutex_;
  recording::McapWriter writer_;
  recording::IdlStruct state_type_;  // to read joint_state's `last` flag
  std::size_t state_last_field_ = 0;
  std::vector<std::unique_ptr<Channel>> channels_;
  std::atomic<bool> saw_last_{false};
};

}  // namespace subtask::dds
