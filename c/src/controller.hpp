// The controller handle of the C ABI (subtask_controller_new(), subtask_node_controller()).
#pragma once

#include <memory>
#include <string>

#include "model.hpp"
#include "subtask/subtask_controller.hpp"

struct subtask_controller {
  subtask_controller(const subtask::RobotModel& m, const subtask::ControllerParams& params,
                     const subtask::SubtaskGains& g, std::unique_ptr<subtask::Subtask> subtask)
      : model(m), gains(g), controller(model, params, std::move(subtask)) {}

  subtask::RobotModel model;  // its own copy: the controller refers to it
  subtask::SubtaskGains gains;
  subtask::SubtaskController controller;
  subtask::VectorN q, qd, tau;
  subtask::TaskSetpoint setpoint;
  subtask::ControllerStatus status;
};
