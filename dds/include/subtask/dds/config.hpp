// How the DDS nodes talk and how a run over DDS is paced: the config's "dds" section and its
// "mode", all the transport needs of a run config (no Fast DDS here, so runtime's RunConfig can
// hold them).
#pragma once

#include <optional>
#include <string>

namespace subtask::dds {

// How a run is paced (docs/topics.md): in lockstep the plant waits for each torque, so a run is
// bit for bit the in-process one; in realtime it steps on the wall clock and holds the last
// torque when an answer is late.
enum class Mode { lockstep, realtime };

// "lockstep" or "realtime", the config's names.
const char* mode_name(Mode mode);
bool mode_named(const std::string& name, Mode& mode);

// How the DDS nodes talk (see configs/dds_profiles.xml for the transports).
struct DdsConfig {
  std::string profiles_file;     // Fast DDS XML profiles; default: the project's configs/
  std::string profile = "loopback";  // participant profile: UDP on 127.0.0.1 plus shared memory
  int domain = 0;
  std::string prefix = "subtask/";   // topic names start with it (several runs per domain)
  std::string session;               // a run's own topics: "" for hand-started nodes (and tools
                                     // that join them); `subtask run` picks one per run
  bool ros2 = false;                 // ROS 2's wire conventions: topics "rt/" + the name below,
                                     // types "subtask::msg::dds_::T_", and the plant's
                                     // sensor_msgs/JointState on joint_states (docs/topics.md)
  // The DDS topic name of `topic`: prefix, then "session/" unless the session is "" (ROS 2: the
  // namespace), "rt/" first with ros2.
  std::string topic_name(const std::string& topic) const {
    return (ros2 ? "rt/" : "") + prefix + (session.empty() ? "" : session + "/") + topic;
  }
  // The session whose `topic` is the DDS topic `name` under this config's prefix (topic_name()'s
  // inverse, whatever this config's own session): "" for hand-started nodes, nothing if `name`
  // is not `topic` of a session (another prefix or topic, or not a session name).
  std::optional<std::string> session_of(const std::string& name, const std::string& topic) const;
  double peer_timeout = 10.0;        // [s] a peer silent this long ends the run
  double resend_period = 0.02;       // [s] lockstep: the plant sends joint_state k again when
                                     // joint_torque k is this late (a best-effort sample lost)
  int recorders = 0;                 // extra subscribers the plant waits for before step 0
  int realtime_priority = 0;         // 1-99: a node's threads (the middleware's receive, event
                                     // and discovery threads among them) run SCHED_FIFO at it;
                                     // 0 the default scheduler (docs/safety.md)
  bool data_sharing = false;         // step topics through Fast DDS data sharing on one host
                                     // (off: no faster here, and its segments are world-readable)
  std::string security;              // DDS Security: the folder `subtask security init` made
                                     // ("" off); relative to the config file's folder
  std::string identity;              // whose identity a participant takes there: "" = its role's
                                     // (plant_node: plant, ...; recorders: recorder; tools: operator)
};

// What is wrong with `session` as a session name ("" if nothing): at most 64 letters, digits,
// '_' or '-'; with ROS 2's conventions, a ROS 2 name. Every way of naming a session (the config,
// --session, the front ends' arguments) is held to it.
std::string session_problem(const std::string& session, bool ros2);

}  // namespace subtask::dds
