// Private: MCAP's opcodes, its little-endian primitives and CRC-32.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace subtask::recording::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Op : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kMessageIndex = 0x07, kChunkIndex = 0x08, kAttachment = 0x09, kAttachmentIndex = 0x0A, kStatistics = 0x0B,
  kMetadata = 0x0C, kMetadataIndex = 0x0D, kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};

// CRC-32 (IEEE 802.3, as zlib), continued from `crc`.
std::uint32_t crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

// Appends MCAP primitives to a byte buffer.
class Out {
 public:
  std::vector<std::uint8_t> bytes;

  template <typename T>
  void put(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) bytes.push_back(static_cast<std::uint8_t>(static_cast<std::uint64_t>(v) >> (8 * i)));
  }
  void raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes.insert(bytes.end(), p, p + size);
  }
  void string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  // Map<string, string>: its byte length (u32), then each key and value.
  void map(const std::map<std::string, std::string>& entries) {
    Out m;
    for (const auto& [k, v] : entries) {
      m.string(k);
      m.string(v);
    }
    put<std::uint32_t>(static_cast<std::uint32_t>(m.bytes.size()));
    raw(m.bytes.data(), m.bytes.size());
  }
  // A record: opcode, u64 length, content.
  static std::vector<std::uint8_t> record(std::uint8_t op, const Out& content) {
    Out r;
    r.put(op);
    r.put<std::uint64_t>(content.bytes.size());
    r.raw(content.bytes.data(), content.bytes.size());
    return r.bytes;
  }
};

}  // namespace subtask::recording::mcap
