// IDL samples <-> the runtime's plain samples. Bounded sequences carry exactly the used size.
#pragma once

#include "subtask/msg/subtask.h"
#include "subtask/runtime/components.hpp"

namespace subtask::dds {

msg::JointState to_msg(const runtime::JointState& s, bool last);
msg::JointTorque to_msg(const runtime::JointTorque& t);
msg::TaskSetpoint to_msg(const runtime::Setpoint& s);
msg::ControllerStatus to_msg(std::int64_t k, double t, const std::string& subtask, std::int64_t command_id,
                             const ControllerStatus& s, bool fault, double compute_us);

runtime::JointState from_msg(const msg::JointState& m);
runtime::JointTorque from_msg(const msg::JointTorque& m);
runtime::Setpoint from_msg(const msg::TaskSetpoint& m);
ControllerStatus from_msg(const msg::ControllerStatus& m);

}  // namespace subtask::dds
