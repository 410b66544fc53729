// `subtask recover` (recovery.hpp): whatever it writes reads back strictly and decodes; what it
// cannot keep it names; with nothing to keep it writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "subtask/recording/mcap_reader.hpp"
#include "subtask/recording/mcap_writer.hpp"
#include "subtask/recording/recovery.hpp"
#include "temp_path.hpp"

namespace subtask::recording {
namespace {

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<std::streamsize>(bytes.size()));
}

bool contains(const std::vector<std::string>& notes, const std::string& part) {
  for (const std::string& n : notes) {
    if (n.find(part) != std::string::npos) return true;
  }
  return false;
}

class RecoveryTest : public ::testing::Test {
 protected:
  static constexpr const char* kSchema = "struct Step { long long k; };";
  // Three messages of `k` (8 bytes of CDR after the 4-byte header) in chunks of their own; the
  // second's payload is `second` bytes long (12 decodes, fewer does not).
  void record(std::size_t second = 12) {
    McapWriter writer(in_, 1);
    const std::uint16_t schema = writer.add_schema("Step", "omgidl", kSchema);
    const std::uint16_t channel = writer.add_channel(schema, "step", "cdr");
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint8_t payload[12] = {0, 1, 0, 0, k};
      writer.write(channel, k, k, payload, k == 1 ? second : sizeof payload);
    }
    writer.close();
  }
  void TearDown() override {
    for (const std::string& p : {in_, out_}) std::remove(p.c_str());
  }

  const std::string in_ = test::temp_path("damaged.mcap"), out_ = test::temp_path("recovered.mcap");
};

TEST_F(RecoveryTest, KeepsTheDataSectionsSchemaWhereTheSummarysCopyIsDamaged) {
  record();
  std::vector<std::uint8_t> bytes = file_bytes(in_);
  // The schema's name is in the file twice: before the chunks and in the summary; damage the last.
  const std::string name("\4\0\0\0Step", 8);  // as MCAP writes a string: its length, its bytes
  const auto at = std::find_end(bytes.begin(), bytes.end(), name.begin(), name.end());
  ASSERT_NE(at, bytes.end());
  at[4] = 'X';
  write_bytes(in_, bytes);
  EXPECT_THROW(read_mcap(in_), McapError);

  const Recovery r = recover_mcap(in_, out_);
  EXPECT_EQ(r.messages, 3u);
  EXPECT_FALSE(r.was_complete);
  EXPECT_TRUE(contains(r.notes, "schema 1 at byte")) << r.notes.size();
  EXPECT_TRUE(contains(r.notes, "differs from its first record"));
  const McapContents back = read_mcap(out_);
  ASSERT_EQ(back.schemas.size(), 1u);
  EXPECT_EQ(back.schemas.begin()->second.name, "Step");
  EXPECT_EQ(back.messages.size(), 3u);
}

TEST_F(RecoveryTest, DropsTheMessagesThatDoNotDecodeAndSaysSo) {
  record(6);  // the second message is too short for its long long
  const Recovery r = recover_mcap(in_, out_);
  EXPECT_EQ(r.messages, 2u);
  EXPECT_TRUE(contains(r.notes, "1 messages on step do not decode: dropped"));
  EXPECT_EQ(read_mcap(out_).messages.size(), 2u);
}

TEST_F(RecoveryTest, WithNothingToKeepWritesNothingAndLeavesAnEarlierFile) {
  record();
  std::vector<std::uint8_t> bytes = file_bytes(in_);
  bytes.resize(40);  // the magic and the header only
  write_bytes(in_, bytes);
  write_bytes(out_, {1, 2, 3});
  try {
    recover_mcap(in_, out_);
    FAIL();
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("no message can be recovered"), std::string::npos) << e.what();
  }
  EXPECT_EQ(file_bytes(out_), (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_FALSE(std::ifstream(out_ + ".part").good());
}

TEST_F(RecoveryTest, ACompleteFileComesBackWhole) {
  record();
  const Recovery r = recover_mcap(in_, out_);
  EXPECT_TRUE(r.was_complete);
  EXPECT_TRUE(r.notes.empty());
  EXPECT_EQ(read_mcap(out_).messages.size(), 3u);
}

}  // namespace
}  // namespace subtask::recording
