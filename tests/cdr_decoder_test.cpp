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

TEST(CdrDecoder, DecodesASequenceOfStrings) {
  const auto types = parse_idl("module m { struct S { sequence<string<8>, 4> names; }; };");
  // header; count 2; "ab" (3 bytes with its NUL), padding to 4; "c" (2 bytes).
  const std::vector<std::uint8_t> p{0, 1, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 'a', 'b', 0, 0, 2, 0, 0, 0, 'c', 0};
  const std::vector<IdlValue> v = decode_cdr(types.at("m::S"), p);
  EXPECT_EQ(std::get<std::vector<std::string>>(v[0]), std::vector<std::string>({"ab", "c"}));
  // A count past the payload is refused at the first string that is not there.
  std::vector<std::uint8_t> lying = p;
  lying[4] = 0xff;
  EXPECT_THROW(decode_cdr(types.at("m::S"), lying), DecodeError);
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
