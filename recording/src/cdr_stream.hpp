// Private: plain little-endian CDR (XCDR1) as Fast DDS writes it: a 4-byte encapsulation header
// (CDR_LE, no options), then each primitive aligned to its size relative to the body; a string
// is its length counting the NUL, the characters and the NUL.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "subtask/recording/cdr_decoder.hpp"

namespace subtask::recording::cdr {

inline constexpr std::size_t kHeader = 4;

class Writer {
 public:
  template <typename T>
  void put(T v) {
    bytes_.resize(kHeader + ((bytes_.size() - kHeader + sizeof(T) - 1) / sizeof(T)) * sizeof(T), 0);  // align
    const auto at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));  // a little-endian host, as Fast DDS's here
  }
  void string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_{0x00, 0x01, 0x00, 0x00};
};

// Every read is checked against the payload's end (DecodeError).
class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& payload) : data_(payload) {
    if (payload.size() < kHeader) {
      throw DecodeError("a CDR payload of " + std::to_string(payload.size()) + " bytes has no header");
    }
    if (payload[0] != 0x00 || payload[1] != 0x01) throw DecodeError("not little-endian plain CDR");
  }
  template <typename T>
  T get() {
    pos_ = kHeader + ((pos_ - kHeader + sizeof(T) - 1) / sizeof(T)) * sizeof(T);  // align
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n == 0 ? 0 : n - 1);
    pos_ += n;
    return s;
  }
  // At least n more bytes (a count read from the payload is checked so before it sizes anything).
  void need(std::size_t n) const {
    if (pos_ > data_.size() || data_.size() - pos_ < n) throw DecodeError("the CDR payload is too short");
  }

 private:
  const std::vector<std::uint8_t>& data_;
  std::size_t pos_ = kHeader;
};

}  // namespace subtask::recording::cdr
