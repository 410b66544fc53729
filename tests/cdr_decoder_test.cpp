// The recording's CDR decoder on good and damaged payloads: every length is checked before use.
#include "subtask/recording/cdr_decoder.hpp"

#include <gtest/gtest.h>

namespace subtask::recording {
namespace {

const IdlStruct& command_type() {
  static const auto types = parse_idl("module m { struct C { long long id; string<32> name; double kp; }; };");
  return types.at("m::C");
}

// Plain little-endian CDR: header, id, then a string of `length` (bytes with its NUL), `text`.
std::vector<std::uint8_t> payload(std::uint32_t length, const std::string& text) {
  std::vector<std::uint8_t> p{0x00, 0x01, 0x00, 0x00};
  for (int i = 0; i < 8; ++i) p.push_back(i == 0 ? 7 : 0);  // id = 7
  for (int i = 0; i < 4; ++i) p.push_back(static_cast<std::uint8_t>(length >> (8 * i)));
  p.insert(p.end(), text.begin(), text.end());
  p.push_back(0);
  while (p.size() % 8 != 4) p.push_back(0);  // align the double (offsets count from after the header)
  for (int i = 0; i < 8; ++i) p.push_back(0);
  return p;
}

TEST(CdrDecoder, DecodesAStructWithAString) {
  const std::vector<IdlValue> v = decode_cdr(command_type(), payload(4, "abc"));
  EXPECT_EQ(std::get<std::int64_t>(v[0]), 7);
  EXPECT_EQ(std::get<std::string>(v[1]), "abc");
  EXPECT_EQ(std::get<double>(v[2]), 0.0);
}

TEST(CdrDecoder, RefusesAStringLengthPastThePayload) {
  for (std::uint32_t length : {64u, 0x7fffffffu, 0xffffffffu}) {
    EXPECT_THROW(decode_cdr(command_type(), payload(length, "abc")), DecodeError) << length;
  }
}

TEST(CdrDecoder, RefusesAPayloadCutShort) {
  std::vector<std::uint8_t> p = payload(4, "abc");
  for (std::size_t size : {std::size_t{0}, std::size_t{3}, std::size_t{8}, p.size() - 1}) {
    EXPECT_THROW(decode_cdr(command_type(), std::vector<std::uint8_t>(p.begin(), p.begin() + size)), DecodeError)
        << size;
  }
}

}  // namespace
}  // namespace subtask::recording
