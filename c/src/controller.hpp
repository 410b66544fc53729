// The controller handle of the C ABI (subtask_controller_new(), subtask_controller_from_config(),
// subtask_node_controller()).
#pragma once

#include <memory>
#include <string>

#include "model.hpp"
#include "subtask/runtime/run_config.hpp"
#include "subtask/subtask_controller.hpp"

struct subtask_controller {
  subtask_controller(const subtask::RobotModel& m, const subtask::ControllerParams& params,
                     const subtask::SubtaskGains& g, std::unique_ptr<subtask::Subtask> subtask)
      : model(m), gains(g), controller(model, params, std::move(subtask)) {}

  // The controller a config describes, as controller_node runs it (the reader checked the
  // subtask's name).
  explicit subtask_controller(const subtask::runtime::RunConfig& c)
      : subtask_controller(c.model, c.controller.params, c.controller.gains,
                           subtask::make_subtask(c.controller.subtask, c.controller.gains)) {}

  subtask::RobotModel model;  // its own copy: the controller refers to it
  subtask::SubtaskGains gains;
  subtask::SubtaskController controller;
  subtask::VectorN q, qd, tau;
  subtask::TaskSetpoint setpoint;
  subtask::ControllerStatus status;
  std::string subtask_name;  // what subtask_controller_subtask() returned last
};
