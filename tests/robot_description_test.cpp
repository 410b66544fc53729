// MCAP attachments and metadata records, and the robot description a recording carries in them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "subtask/recording/mcap_reader.hpp"
#include "subtask/recording/mcap_writer.hpp"
#include "subtask/recording/robot_description.hpp"
#include "temp_path.hpp"

namespace subtask::recording {
namespace {

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class RobotDescriptionTest : public ::testing::Test {
 protected:
  // A recording with one message, `robot` and, if not empty, an extra metadata record.
  std::vector<std::uint8_t> record(const RobotDescription& robot, const McapMetadata& extra = {}) {
    {
      McapWriter writer(path_);
      const std::uint16_t schema = writer.add_schema("t", "omgidl", "struct t { long long k; };");
      const std::uint16_t channel = writer.add_channel(schema, "topic", "cdr");
      const std::uint8_t payload[12] = {0, 1, 0, 0, 7};
      writer.write(channel, 1, 1, payload, sizeof payload);
      add_robot_description(writer, robot);  // after a message: the open chunk goes first
      if (!extra.name.empty()) writer.add_metadata(extra);
      writer.write(channel, 2, 2, payload, sizeof payload);
      writer.close();
    }
    return file_bytes(path_);
  }
  void TearDown() override { std::remove(path_.c_str()); }

  const std::string path_ = test::temp_path("recording.mcap");
  const RobotDescription robot_{"<robot name=\"r\">\n  <link name=\"base\"/>\n</robot>\n", "base", "flange",
                                {0.0, -0.0125, 0.1 + 1e-17}};
};

TEST_F(RobotDescriptionTest, RoundTripsThroughAFileAndItsSummary) {
  const McapContents file = parse_mcap(record(robot_, {"extra", {{"a", "1"}, {"b", ""}}}), "test", ReadMode::strict);
  EXPECT_TRUE(file.complete);
  EXPECT_EQ(file.messages.size(), 2U);
  EXPECT_EQ(file.chunks, 2U);  // the description split the chunks
  ASSERT_EQ(file.attachments.size(), 1U);
  EXPECT_EQ(file.attachments[0].name, kRobotAttachment);
  EXPECT_EQ(file.attachments[0].media_type, "application/xml");
  EXPECT_EQ(file.attachments[0].data, robot_.urdf);
  ASSERT_EQ(file.metadata.size(), 2U);
  EXPECT_EQ(file.metadata[1].name, "extra");
  EXPECT_EQ(file.metadata[1].entries, (std::map<std::string, std::string>{{"a", "1"}, {"b", ""}}));
  const std::optional<RobotDescription> got = robot_description(file);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->urdf, robot_.urdf);
  EXPECT_EQ(got->base_link, "base");
  EXPECT_EQ(got->tip_link, "flange");
  EXPECT_EQ(got->tool_offset, robot_.tool_offset);  // %.17g: every bit
}

TEST_F(RobotDescriptionTest, AFileWithoutOneHasNone) {
  {
    McapWriter writer(path_);
    writer.close();
  }
  EXPECT_FALSE(robot_description(read_mcap(path_)));
}

TEST_F(RobotDescriptionTest, ADamagedAttachmentFailsItsCrc) {
  std::vector<std::uint8_t> bytes = record(robot_);
  const std::string needle = "<robot name";
  const auto at = std::search(bytes.begin(), bytes.end(), needle.begin(), needle.end());  // the attachment's copy
  ASSERT_NE(at, bytes.end());
  *at = '[';
  EXPECT_THROW(parse_mcap(bytes, "test", ReadMode::strict), McapError);
  const McapContents recovered = parse_mcap(bytes, "test", ReadMode::recover);
  ASSERT_FALSE(recovered.damaged.empty());
  EXPECT_NE(recovered.damaged.front().find("attachment 'robot.urdf'"), std::string::npos) << recovered.damaged.front();
  EXPECT_TRUE(recovered.attachments.empty());
  EXPECT_EQ(recovered.messages.size(), 2U);  // nothing else is lost
}

TEST_F(RobotDescriptionTest, AMalformedDescriptionIsNamed) {
  McapContents file = parse_mcap(record(robot_), "test", ReadMode::strict);
  const McapContents good = file;
  file.metadata[0].entries["tool_offset"] = "0 0";
  EXPECT_THROW(robot_description(file), McapError);
  file.metadata[0].entries["tool_offset"] = "0 0 0 1";
  EXPECT_THROW(robot_description(file), McapError);
  file.metadata[0].entries["tool_offset"] = "0 nan 0";
  EXPECT_THROW(robot_description(file), McapError);
  file = good;
  file.metadata[0].entries.erase("tip_link");
  try {
    robot_description(file);
    ADD_FAILURE() << "no error for a missing key";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("no 'tip_link'"), std::string::npos) << e.what();
  }
  file = good;
  file.attachments[0].data += " ";
  EXPECT_THROW(robot_description(file), McapError);
}

}  // namespace
}  // namespace subtask::recording
