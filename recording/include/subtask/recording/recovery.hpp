// `subtask recover`: the readable part of a recording cut short or damaged, as a new file that
// every reader of a recording accepts (the strict reader, the decoder `info` and `export` use).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace subtask::recording {

struct Recovery {
  std::size_t messages = 0;         // written to the new file
  std::size_t chunks = 0;           // complete chunks they came from
  bool was_complete = false;        // the file needed no recovery
  std::vector<std::string> notes;   // what was skipped or dropped, and where the file ended early
};

// Writes the messages of `in_path` that decode under their channel's schema (with their
// schemas, channels, attachments and metadata) to `out_path`, then reads it back as `info` does.
// McapError, and `out_path` untouched, when `in_path` is no MCAP file, holds no message that
// can be kept, or the new file would not read back.
Recovery recover_mcap(const std::string& in_path, const std::string& out_path);

}  // namespace subtask::recording
