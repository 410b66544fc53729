// IDL samples <-> the runtime's plain samples. Bounded sequences carry exactly the used size.
#pragma once

#include "ros2/joint_states.h"
#include "subtask/msg/subtask.h"
#include "subtask/runtime/components.hpp"

namespace subtask::dds {

msg::JointState to_msg(const runtime::JointState& s, bool last);
msg::JointTorque to_msg(const runtime::JointTorque& t);
msg::TaskSetpoint to_msg(const runtime::Setpoint& s);
msg::ControllerStatus to_msg(std::int64_t k, double t, const std::string& subtask, std::int64_t command_id,
                             const ControllerStatus& s, bool fault, double compute_us);
// Makes `status` step k's plant_status: what the step did, the supervisor after it, the steps
// clamped so far. Keep one status across steps: the safe state and its message, once set, stay
// (the realtime fields are the caller's). True if the safe state tripped at this step.
bool update_plant_status(std::int64_t k, double t, const PlantStepStatus& ps, const SafetySupervisor& safety,
                         std::uint64_t clamped_steps, msg::PlantStatus& status);

// ROS 2's sensor_msgs/msg/JointState of `s` (dds.ros2): the stamp the simulated time, the
// model's joint names, q, qd and `effort` [N m].
sensor_msgs::msg::JointState to_ros2(const runtime::JointState& s, const RobotModel& model, const VectorN& effort);

runtime::JointState from_msg(const msg::JointState& m);
runtime::JointTorque from_msg(const msg::JointTorque& m);
runtime::Setpoint from_msg(const msg::TaskSetpoint& m);
ControllerStatus from_msg(const msg::ControllerStatus& m);

}  // namespace subtask::dds
