// SHA-256 (FIPS 180-4), incremental: hashes the exact bytes of a run's state stream so that two
// runs can be compared bit for bit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace subtask::runtime {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  // Lower-case hex digest; the object is spent afterwards.
  std::string hex_digest();

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes hashed
};

}  // namespace subtask::runtime
