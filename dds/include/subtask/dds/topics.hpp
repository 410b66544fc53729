// The run's topics, their types and their QoS. Names get the run's prefix (DdsConfig::prefix).
//
// QoS, chosen per topic:
// - Step data (joint_state, joint_torque, task_setpoint, controller_status, plant_status):
//   RELIABLE, KEEP_LAST 1024, TRANSIENT_LOCAL, data sharing off.
//   Reliable and deep: the lockstep peers are never more than a step or two behind, and a
//   recorder may fall up to 1024 samples (a third of a second at full speed) behind before it
//   would lose one. Every consumer checks the step counters, so a loss ends the run with a
//   message instead of passing silently. KEEP_ALL (the writer blocks instead) was measured:
//   the loop ran 25 to 35 % slower (2500 against 3500 steps/s).
//   TRANSIENT_LOCAL: writers wait for their expected readers before the first sample, but a
//   reader may match the writer a moment later than the writer matched it, and a VOLATILE
//   reader then ignores what was written before (runs hung at step 0); TRANSIENT_LOCAL hands
//   it the history. Data sharing, which Fast DDS 2.9 turns on by itself for bounded types on
//   one host, intermittently lost a node's first samples (1 run in 3 hung at step 0 with it,
//   none in 30 without).
// - controller_command: RELIABLE, KEEP_LAST 64, TRANSIENT_LOCAL, data sharing off. A client
//   cannot tell the controller's reader from a recorder's among its matches, so it writes at
//   once and keeps its history until controller_status echoes the command's id: a reader that
//   matches late still gets it. Each command is applied once (the controller remembers ids).
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "subtaskPubSubTypes.h"

namespace subtask::dds {

namespace topic {
inline constexpr const char* kJointState = "joint_state";
inline constexpr const char* kJointTorque = "joint_torque";
inline constexpr const char* kTaskSetpoint = "task_setpoint";
inline constexpr const char* kControllerStatus = "controller_status";
inline constexpr const char* kPlantStatus = "plant_status";
inline constexpr const char* kControllerCommand = "controller_command";
// Each command the controller applied, with apply_at_k set to the step it took effect at;
// step-data QoS: the controller's writer lives the whole run, so a recorder that matches it
// late still gets every one from its history.
inline constexpr const char* kAppliedCommand = "applied_command";
// The start handshake (handshake.hpp), step-data QoS so that late nodes see it.
inline constexpr const char* kAnnounce = "announce";
inline constexpr const char* kRunStart = "run_start";
}  // namespace topic

eprosima::fastdds::dds::DataWriterQos step_writer_qos(double peer_timeout_s);
eprosima::fastdds::dds::DataReaderQos step_reader_qos();
eprosima::fastdds::dds::DataWriterQos command_writer_qos();
eprosima::fastdds::dds::DataReaderQos command_reader_qos();

}  // namespace subtask::dds
