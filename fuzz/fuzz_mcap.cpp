// libFuzzer: any bytes as an MCAP recording, read strictly and in recover mode. McapError is the
// only way out.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "subtask/recording/mcap_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  for (const auto mode : {subtask::recording::ReadMode::strict, subtask::recording::ReadMode::recover}) {
    try {
      subtask::recording::parse_mcap(bytes, "fuzz.mcap", mode);
    } catch (const subtask::recording::McapError&) {
    }
  }
  return 0;
}
