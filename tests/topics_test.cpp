// The topic table (dds::project_topics()) is the one the docs state: the topic contract's
// publishers and subscribers, and the security page's roles, cell for cell; and the counts and
// classes made from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "subtask/dds/participant.hpp"
#include "subtask/dds/topics.hpp"
#include "test_support.hpp"

namespace subtask::dds {
namespace {

using Roles = std::set<std::string>;

// The rows of the table in `page` whose header starts with `header`: first cell -> the others.
std::map<std::string, std::vector<std::string>> table(const std::string& page, const std::string& header) {
  std::ifstream in(test::source_path(page));
  std::map<std::string, std::vector<std::string>> rows;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind(header, 0) == 0) {
      inside = true;
      continue;
    }
    if (!inside || line.rfind("|---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|') {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    const std::string key = std::regex_replace(cells.at(0), std::regex("[` ]|\\(.*\\)"), "");
    rows[key] = std::vector<std::string>(cells.begin() + 1, cells.end());
  }
  return rows;
}

// The role or topic names in a cell, without what parentheses add.
Roles words(const std::string& cell) {
  const std::string bare = std::regex_replace(cell, std::regex("\\(.*?\\)"), "");
  Roles out;
  const std::regex word("[a-z_]+");
  for (auto it = std::sregex_iterator(bare.begin(), bare.end(), word); it != std::sregex_iterator(); ++it) {
    out.insert(it->str());
  }
  return out;
}

TEST(TopicTable, IsTheTopicContractsTable) {
  const auto rows = table("docs/topics.md", "| topic | type | publisher | subscribers | QoS |");
  ASSERT_EQ(rows.size(), project_topics().size());
  for (const TopicInfo& t : project_topics()) {
    const auto row = rows.find(t.topic);
    ASSERT_NE(row, rows.end()) << t.topic << " is missing from docs/topics.md";
    EXPECT_EQ(words(row->second.at(1)), Roles(t.publishers.begin(), t.publishers.end())) << t.topic;
    EXPECT_EQ(words(row->second.at(2)), Roles(t.subscribers.begin(), t.subscribers.end())) << t.topic;
    const char* qos = t.qos == TopicQos::step ? "step" : t.qos == TopicQos::command ? "command" : "event";
    EXPECT_EQ(words(row->second.at(3)), Roles{qos}) << t.topic;
  }
}

TEST(TopicTable, IsTheSecurityPagesRoles) {
  const auto rows = table("docs/security.md", "| role | publishes | subscribes |");
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& [role, cells] : rows) {
    Roles publishes, subscribes;
    for (const TopicInfo& t : project_topics()) {
      if (std::count(t.publishers.begin(), t.publishers.end(), role)) publishes.insert(t.topic);
      if (std::count(t.subscribers.begin(), t.subscribers.end(), role)) subscribes.insert(t.topic);
    }
    if (role == "recorder") subscribes = {"everything"};
    EXPECT_EQ(words(cells.at(0)), publishes) << role;
    EXPECT_EQ(words(cells.at(1)), subscribes) << role;
  }
}

TEST(TopicTable, StepCountsAndClassesComeFromIt) {
  dds::DdsConfig dds;
  dds.recorders = 2;
  EXPECT_EQ(step_subscribers(topic::kJointState, dds), 4);  // controller, trajectory and the recorders
  EXPECT_EQ(step_subscribers(topic::kJointTorque, dds), 3);
  EXPECT_EQ(step_subscribers(topic::kTaskSetpoint, dds), 3);
  EXPECT_EQ(step_subscribers(topic::kControllerStatus, dds), 2);  // the operator is no node
  EXPECT_EQ(step_subscribers(topic::kPlantStatus, dds), 2);
  for (const char* t : {topic::kJointState, topic::kJointTorque, topic::kTaskSetpoint, topic::kControllerStatus,
                        topic::kPlantStatus}) {
    EXPECT_TRUE(is_step_topic(t)) << t;
  }
  for (const char* t : {topic::kControllerCommand, topic::kAppliedCommand, topic::kAnnounce, topic::kRunStart, "nope"}) {
    EXPECT_FALSE(is_step_topic(t)) << t;
  }
}

TEST(TopicTable, GivesEachRolesEndpointItsQos) {
  using namespace eprosima::fastdds::dds;
  dds::DdsConfig dds;
  const auto lockstep = dds::Mode::lockstep;
  const auto realtime = dds::Mode::realtime;
  // The lockstep loops' own readers are best effort (they repair); everyone else reads reliably.
  EXPECT_EQ(role_reader_qos(topic::kJointState, "controller", dds).reliability().kind, BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(role_reader_qos(topic::kJointState, "trajectory", dds).reliability().kind, BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(role_reader_qos(topic::kJointTorque, "plant", dds).reliability().kind, BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(role_reader_qos(topic::kJointState, "controller", dds, false).reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(role_reader_qos(topic::kTaskSetpoint, "controller", dds).reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(role_reader_qos(topic::kJointState, "recorder", dds).reliability().kind, RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(role_reader_qos(topic::kControllerCommand, "controller", dds).durability().kind,
            TRANSIENT_LOCAL_DURABILITY_QOS);
  // Step writers wait for a lagging reader in lockstep only.
  EXPECT_EQ(role_writer_qos(topic::kJointState, "plant", lockstep, dds).history().kind, KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(role_writer_qos(topic::kJointState, "plant", realtime, dds).history().kind, KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(role_writer_qos(topic::kTaskSetpoint, "trajectory", realtime, dds).history().kind, KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(role_writer_qos(topic::kAnnounce, "recorder", realtime, dds).durability().kind,
            TRANSIENT_LOCAL_DURABILITY_QOS);
  // A role that has no such endpoint is refused, naming the topic's roles.
  EXPECT_THROW(
      {
        try {
          role_writer_qos(topic::kJointTorque, "trajectory", lockstep, dds);
        } catch (const subtask::dds::DdsError& e) {
          EXPECT_STREQ(e.what(), "a trajectory does not publish joint_torque (its publishers: controller)");
          throw;
        }
      },
      subtask::dds::DdsError);
  EXPECT_THROW(role_reader_qos(topic::kJointTorque, "trajectory", dds), subtask::dds::DdsError);
  EXPECT_THROW(role_reader_qos("nope", "recorder", dds), subtask::dds::DdsError);
}

}  // namespace
}  // namespace subtask::dds
