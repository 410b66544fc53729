// Reads MCAP files written by McapWriter (and any uncompressed MCAP file): schemas, channels,
// every message, attachment and metadata record, in file order.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "subtask/recording/mcap_writer.hpp"

namespace subtask::recording {

// A file that is not MCAP, is damaged or is cut short; the message says where and what.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct McapMessage {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;  // [ns]
  std::vector<std::uint8_t> data;
};

struct McapContents {
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, McapChannel> channels;
  std::vector<McapMessage> messages;
  std::vector<McapAttachment> attachments;  // in file order
  std::vector<McapMetadata> metadata;       // in file order
  std::size_t chunks = 0;          // complete chunks read
  bool complete = false;           // summary and footer present and consistent, nothing damaged
  std::string truncation;          // recover mode: where the readable part ends, if early
  std::vector<std::string> damaged;  // recover mode: chunks skipped (failed CRC), summary faults
};

enum class ReadMode {
  strict,   // anything short of a complete, consistent file throws McapError
  recover,  // keeps every intact chunk: up to the end of a file cut short, past a damaged one
};

McapContents read_mcap(const std::string& path, ReadMode mode = ReadMode::strict);
// The same from the file's bytes; `source` names it in messages.
McapContents parse_mcap(const std::vector<std::uint8_t>& bytes, const std::string& source,
                        ReadMode mode = ReadMode::strict);

}  // namespace subtask::recording
