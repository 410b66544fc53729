#include "subtask/dds/in_process_recorder.hpp"

#include <cmath>

#include "subtask/dds/convert.hpp"
#include "subtask/dds/raw_type.hpp"
#include "subtask/dds/recorded_arm.hpp"
#include "subtask/dds/recorder.hpp"
#include "subtask/dds/topics.hpp"
#include "subtask/msg/subtaskPubSubTypes.h"

namespace subtask::dds {

InProcessRecorder::InProcessRecorder(const runtime::RunConfig& config, const std::string& path)
    : config_(config), writer_(path) {
  RecordingChannels channels;
  const auto add = [&](const char* topic) { return channels.add(writer_, config.dds, find_topic(topic)); };
  state_ = add(topic::kJointState);
  torque_ = add(topic::kJointTorque);
  setpoint_ = add(topic::kTaskSetpoint);
  controller_status_ = add(topic::kControllerStatus);
  plant_status_ = add(topic::kPlantStatus);
  recording::add_robot_description(writer_, robot_description(config));
  frames_ = add_frame_transforms_channel(writer_, config.dds);
}

void InProcessRecorder::write_frames(const runtime::JointState& state) {
  if (!writer_.error().empty()) return;
  const auto ns = static_cast<std::uint64_t>(std::llround(state.t * 1e9));
  const std::vector<std::uint8_t> bytes =
      recording::encode_frame_transforms(link_frames(config_.model, config_.tool_offset, state.q, ns));
  try {
    writer_.write(frames_, ns, ns, bytes.data(), bytes.size());
  } catch (const std::runtime_error&) {  // writer_.error() has it
  }
}

template <typename PubSub, typename Msg>
void InProcessRecorder::write(std::uint16_t channel, Msg& m) {
  if (!writer_.error().empty()) return;  // dropped(): counted by the writer
  const std::vector<std::uint8_t> bytes = serialize_as<PubSub>(m);
  const auto ns = static_cast<std::uint64_t>(std::llround(m.t() * 1e9));  // as Recorder logs it
  try {
    writer_.write(channel, ns, ns, bytes.data(), bytes.size());
  } catch (const std::runtime_error&) {  // writer_.error() has it
  }
}

void InProcessRecorder::step(const runtime::StepRecord& s) {
  msg::JointState state = to_msg(s.state, false);
  write<msg::JointStatePubSubType>(state_, state);
  write_frames(s.state);
  msg::TaskSetpoint setpoint = to_msg(s.setpoint);
  write<msg::TaskSetpointPubSubType>(setpoint_, setpoint);
  msg::JointTorque torque = to_msg(s.torque);
  write<msg::JointTorquePubSubType>(torque_, torque);
  // No controller_command in a sim: the config's subtask throughout, command id 0.
  msg::ControllerStatus status = to_msg(s.state.k, s.state.t, config_.controller.subtask, 0, s.status, false, s.compute_us);
  write<msg::ControllerStatusPubSubType>(controller_status_, status);
  clamped_steps_ += s.plant_status.clamped;
  update_plant_status(s.state.k, static_cast<double>(s.state.k) * config_.plant.dt, s.plant_status, s.safety,
                      clamped_steps_, plant_status_msg_);
  write<msg::PlantStatusPubSubType>(plant_status_, plant_status_msg_);
}

void InProcessRecorder::end(const runtime::JointState& final_state) {
  msg::JointState state = to_msg(final_state, true);
  write<msg::JointStatePubSubType>(state_, state);
  write_frames(final_state);
  try {
    writer_.close();
  } catch (const std::runtime_error&) {  // writer_.error() has it
  }
}

std::string InProcessRecorder::error() const {
  if (writer_.error().empty()) return "";
  return writer_.error() + " (" + std::to_string(writer_.dropped()) +
         " messages not recorded; the file keeps every chunk written before)";
}

}  // namespace subtask::dds
