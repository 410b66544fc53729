// libFuzzer: any bytes as an MCAP recording, read strictly and in recover mode. McapError is the
// only way out. Each input is read a second time with every CRC the reader checks set to 0 ("not
// computed", as MCAP allows), so that a mutation behind a CRC reaches the parsing it guards.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "subtask/recording/mcap_reader.hpp"

namespace {

// The CRC fields of the top-level records (chunk, data end, footer, attachment) set to 0.
std::vector<std::uint8_t> without_crcs(std::vector<std::uint8_t> bytes) {
  const auto zero = [&](std::size_t at) {
    if (at + 4 <= bytes.size()) std::memset(&bytes[at], 0, 4);
  };
  for (std::size_t at = 8; at + 9 <= bytes.size();) {
    const std::uint8_t op = bytes[at];
    std::uint64_t length = 0;
    std::memcpy(&length, &bytes[at + 1], 8);  // little-endian, as the host
    const std::size_t body = at + 9;
    if (length > bytes.size() - body) break;
    switch (op) {
      case 0x06: if (length >= 28) zero(body + 24); break;  // chunk: start, end, size, CRC
      case 0x0F: if (length >= 4) zero(body); break;        // data end
      case 0x02: if (length >= 20) zero(body + 16); break;  // footer: summary start, offsets, CRC
      case 0x09: if (length >= 4) zero(body + length - 4); break;  // attachment: CRC last
      default: break;
    }
    at = body + static_cast<std::size_t>(length);
  }
  return bytes;
}

void read(const std::vector<std::uint8_t>& bytes) {
  for (const auto mode : {subtask::recording::ReadMode::strict, subtask::recording::ReadMode::recover}) {
    try {
      subtask::recording::parse_mcap(bytes, "fuzz.mcap", mode);
    } catch (const subtask::recording::McapError&) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  read(bytes);
  read(without_crcs(bytes));
  return 0;
}
