// The recording's CDR decoder on good and damaged payloads: every length is checked before use.
#include "subtask/recording/cdr_decoder.hpp"
#include "subtask/recording/frame_transforms.hpp"

#include <gtest/gtest.h>

#include <cstring>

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

TEST(FrameTransforms, RoundTripsWithFoxglovesLayout) {
  const std::vector<FrameTransform> frames{{12'000'000'001, "base", "link_1", {0.1, -0.2, 0.3}, {0, 0, 0.6, 0.8}},
                                           {5, "link_1", "", {1e-300, 0, -0.0}, {0.5, 0.5, 0.5, 0.5}}};
  const std::vector<std::uint8_t> bytes = encode_frame_transforms(frames);
  // Body: count 2 (0..3); sec 12, nsec 1 (4..11); "base" (its length at 12, 5 bytes with the NUL
  // from 16), padding to 24; "link_1" (its length at 24, 7 bytes from 28), padding to 8: the
  // first translation starts at body offset 40.
  ASSERT_GT(bytes.size(), 4U + 40U + 8U);
  EXPECT_EQ(bytes[4 + 4], 12);
  EXPECT_EQ(bytes[4 + 8], 1);
  double x = 0;
  std::memcpy(&x, bytes.data() + 4 + 40, sizeof x);
  EXPECT_EQ(x, 0.1);
  const std::vector<FrameTransform> back = decode_frame_transforms(bytes);
  ASSERT_EQ(back.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].time_ns, frames[i].time_ns);
    EXPECT_EQ(back[i].parent, frames[i].parent);
    EXPECT_EQ(back[i].child, frames[i].child);
    EXPECT_EQ(back[i].translation, frames[i].translation);
    EXPECT_EQ(back[i].rotation, frames[i].rotation);
  }
  EXPECT_EQ(encode_frame_transforms(back), bytes);
  // Cut anywhere, or a count past the payload: refused before anything is sized by it.
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    EXPECT_THROW(decode_frame_transforms(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + size)), DecodeError)
        << size;
  }
  std::vector<std::uint8_t> lying = bytes;
  lying[4 + 3] = 0xff;  // 4 billion transforms
  EXPECT_THROW(decode_frame_transforms(lying), DecodeError);
}

}  // namespace
}  // namespace subtask::recording
