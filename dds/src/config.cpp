#include "subtask/dds/config.hpp"

#include <algorithm>
#include <cctype>
#include <regex>

#include "subtask/named.hpp"

namespace subtask::dds {

const char* mode_name(Mode mode) { return mode == Mode::realtime ? "realtime" : "lockstep"; }

bool mode_named(const std::string& name, Mode& mode) {
  return value_named(name, {Mode::lockstep, Mode::realtime}, mode_name, mode);
}

std::optional<std::string> DdsConfig::session_of(const std::string& name, const std::string& topic) const {
  const std::string head = (ros2 ? "rt/" : "") + prefix;
  if (name.size() < head.size() + topic.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - topic.size(), topic.size(), topic) != 0) {
    return std::nullopt;
  }
  const std::string middle = name.substr(head.size(), name.size() - head.size() - topic.size());
  if (middle.empty()) return "";
  const std::string found = middle.substr(0, middle.size() - 1);
  if (middle.back() != '/' || found.empty() || !session_problem(found, ros2).empty()) return std::nullopt;
  return found;
}

std::string session_problem(const std::string& session, bool ros2) {
  const bool plain = session.size() <= 64 && std::all_of(session.begin(), session.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
  if (!plain) return "'" + session + "' must be at most 64 letters, digits, '_' or '-'";
  if (ros2 && !std::regex_match(session, std::regex(R"(([A-Za-z_]\w*)?)"))) {
    return "'" + session + "' is not a ROS 2 name (dds.ros2): letters, digits and '_', not starting with a digit";
  }
  return "";
}

}  // namespace subtask::dds
