// SHA-256 (FIPS 180-4), incremental, by OpenSSL: hashes the exact bytes of a run's state stream
// so that two runs can be compared bit for bit.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace subtask::runtime {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  // Lower-case hex digest; the object is spent afterwards.
  std::string hex_digest();

 private:
  struct Free {
    void operator()(void* context) const;
  };
  std::unique_ptr<void, Free> context_;  // OpenSSL's EVP_MD_CTX (kept out of this header)
};

}  // namespace subtask::runtime
