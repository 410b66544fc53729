// The run's topics, their types and their QoS. Names get the run's prefix (DdsConfig::prefix).
// The QoS of each topic, and why, is written once, for the authors of other nodes too:
// docs/topics.md, "Topics". Step data is reliable KEEP_ALL within 1024 samples and VOLATILE (the
// start handshake orders the matches); events and commands are TRANSIENT_LOCAL for late joiners.
#pragma once

#include <cstdint>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>
#include <vector>

#include "subtask/dds/config.hpp"
#include "subtask/msg/subtaskPubSubTypes.h"

namespace subtask::dds {

namespace topic {
inline constexpr const char* kJointState = "joint_state";
inline constexpr const char* kJointTorque = "joint_torque";
inline constexpr const char* kTaskSetpoint = "task_setpoint";
inline constexpr const char* kControllerStatus = "controller_status";
inline constexpr const char* kPlantStatus = "plant_status";
inline constexpr const char* kControllerCommand = "controller_command";
// Each command the controller applied, with apply_at_k set to the step it took effect at.
inline constexpr const char* kAppliedCommand = "applied_command";
// The start handshake (handshake.hpp).
inline constexpr const char* kAnnounce = "announce";
inline constexpr const char* kRunStart = "run_start";
}  // namespace topic

// A topic's QoS class (docs/topics.md, "Topics"): step data; commands, kept for late joiners;
// events (the handshake, the applied commands), kept too.
enum class TopicQos { step, command, event };

// A project topic: its name (without prefix), its IDL type's name and size bound, its QoS class,
// and who publishes and subscribes it by role: "plant", "controller", "trajectory", "recorder"
// (`subtask run`, `subtask record`) and "operator" (`subtask set-subtask`, other tools).
// Recorders subscribe every topic and are not listed. The topic contract's table, the DDS
// Security permissions, the step writers' subscriber counts and every endpoint's QoS
// (role_writer_qos(), role_reader_qos()) are made from this one table.
struct TopicInfo {
  std::string topic;
  std::string type;            // "subtask::msg::JointState"
  std::uint32_t max_size = 0;  // largest serialized sample [bytes] (every type is bounded)
  TopicQos qos = TopicQos::step;
  std::vector<std::string> publishers;
  std::vector<std::string> subscribers;  // besides the recorders
  // The subscribers whose lockstep loop repairs a lost sample itself (lockstep_reader_qos()).
  std::vector<std::string> repaired;
};
const std::vector<TopicInfo>& project_topics();
// The project topic named `topic`; DdsError naming the known ones otherwise.
const TopicInfo& find_topic(const std::string& topic);

// The type name on the wire: the IDL name, or with dds.ros2 ROS 2's "subtask::msg::dds_::T_"
// (a name already in that form stays).
std::string wire_type_name(const std::string& type, const DdsConfig& dds);

// dds.ros2: the plant's sensor_msgs/msg/JointState (idl/ros2/joint_states.idl), one per state.
inline constexpr const char* kRos2JointStates = "joint_states";
// RELIABLE as ROS 2's default subscriptions, TRANSIENT_LOCAL (served to volatile subscribers
// too), KEEP_LAST 4096: the plant never waits for a ROS 2 subscriber, one that falls 4096
// states behind loses the oldest, and one that asks for transient local gets the states
// written before its match.
eprosima::fastdds::dds::DataWriterQos ros2_joint_states_qos();

// Whether `topic` carries step data (VOLATILE: its readers must be matched before step 0).
bool is_step_topic(const std::string& topic);
// How many readers a writer of step topic `topic` waits for before announcing: the nodes among
// its subscribers (project_topics()) plus dds.recorders. A step topic's reader waits for 1.
int step_subscribers(const std::string& topic, const DdsConfig& dds);

// A writer blocks at most dds.peer_timeout on a full history.
eprosima::fastdds::dds::DataWriterQos step_writer_qos(const DdsConfig& dds);
// The step QoS for every node's writers in realtime (the plant's, the controller's answers,
// the trajectory's setpoints), but KEEP_LAST: the writer never waits on a reader. A reliable
// reader 1024 samples behind (a recorder stalled for a second at 1 kHz) loses the oldest, for
// itself alone, and its recording names the steps it lacks; in lockstep nothing may be lost,
// and the KEEP_ALL writers wait instead.
eprosima::fastdds::dds::DataWriterQos realtime_writer_qos(const DdsConfig& dds);
// A node's step writer in `mode`: realtime_writer_qos in realtime, `lockstep` otherwise.
eprosima::fastdds::dds::DataWriterQos mode_writer_qos(Mode mode, const DdsConfig& dds,
                                                      const eprosima::fastdds::dds::DataWriterQos& lockstep);
// `qos` (a step writer's) for a writer that answers on the middleware's listener thread (the
// controller's joint_torque and controller_status): one write blocks at most 1 ms, because the
// acknowledgements that free a full history arrive on that same thread. Its owner writes again
// from a thread of its own, up to dds.peer_timeout (Writer's patience). (Twice as deep, so
// that a lagging reader would hold up the plant first, made recorded runs slower: that reader
// then lagged further and spent its time in repairs.)
eprosima::fastdds::dds::DataWriterQos answer_writer_qos(eprosima::fastdds::dds::DataWriterQos qos,
                                                        const DdsConfig& dds);
eprosima::fastdds::dds::DataReaderQos step_reader_qos(const DdsConfig& dds);
// The lockstep loop's own readers (the controller's and the trajectory's joint_state, the
// plant's joint_torque): step QoS but BEST_EFFORT, as the reliable protocol is slower (the
// measurements: docs/topics.md, "Lockstep readers"); the step counters do its work instead: the
// plant sends state k again when torque k is late (dds.resend_period), the controller answers
// a repeated state with the same torque, and every reader passes over repeated steps.
// Recorders keep reliable readers of the same (reliable) writers, so they still miss nothing
// and slow the writers down rather than fall behind.
eprosima::fastdds::dds::DataReaderQos lockstep_reader_qos(const DdsConfig& dds);
eprosima::fastdds::dds::DataWriterQos event_writer_qos(const DdsConfig& dds);
eprosima::fastdds::dds::DataReaderQos event_reader_qos();
eprosima::fastdds::dds::DataWriterQos command_writer_qos();
eprosima::fastdds::dds::DataReaderQos command_reader_qos();
// The QoS of `role`'s writer of `topic` in `mode`, from project_topics(): a step topic's
// mode_writer_qos(step_writer_qos()), command_writer_qos() or event_writer_qos(). DdsError if
// `role` is not among the topic's publishers.
eprosima::fastdds::dds::DataWriterQos role_writer_qos(const std::string& topic, const std::string& role,
                                                      Mode mode, const DdsConfig& dds);
// The QoS of `role`'s reader of `topic`: lockstep_reader_qos() for the topic's repaired
// subscribers, else step_reader_qos(), command_reader_qos() or event_reader_qos(). `repairs`:
// the reader's loop repairs lost samples as the node kits' loops do; a loop that does not (the
// C ABI's and Python's endpoints) reads reliably. A "recorder" reads every topic; DdsError for
// a role that is not among the topic's subscribers.
eprosima::fastdds::dds::DataReaderQos role_reader_qos(const std::string& topic, const std::string& role,
                                                      const DdsConfig& dds, bool repairs = true);

}  // namespace subtask::dds
