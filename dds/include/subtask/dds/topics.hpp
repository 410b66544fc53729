// The run's topics, their types and their QoS. Names get the run's prefix (DdsConfig::prefix).
//
// QoS, chosen per topic:
// - Step data (joint_state, joint_torque, task_setpoint, controller_status, plant_status):
//   RELIABLE, KEEP_ALL, VOLATILE. Lockstep must lose nothing and a recorder must see every
//   step: a reliable KEEP_ALL writer keeps each sample until every matched reader has
//   acknowledged it and blocks (up to peer_timeout) when one lags by max_samples, so a slow
//   reader slows the run instead of losing samples. VOLATILE, not Fast DDS's default
//   TRANSIENT_LOCAL: nothing is replayed to a late joiner, because the plant waits until every
//   expected reader has matched before step 0.
// - controller_command: RELIABLE, KEEP_LAST 16, VOLATILE: a command means "from now on".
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
}  // namespace topic

eprosima::fastdds::dds::DataWriterQos step_writer_qos(double peer_timeout_s);
eprosima::fastdds::dds::DataReaderQos step_reader_qos();
eprosima::fastdds::dds::DataWriterQos command_writer_qos();
eprosima::fastdds::dds::DataReaderQos command_reader_qos();

}  // namespace subtask::dds
