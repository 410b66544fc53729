#include "mcap_format.hpp"

#include <zlib.h>

namespace subtask::recording::mcap {

std::uint32_t crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  return static_cast<std::uint32_t>(::crc32_z(crc, data, size));  // zlib's: CRC-32 (ISO-HDLC), as MCAP's
}

}  // namespace subtask::recording::mcap
