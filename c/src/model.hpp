// The model handle of the C ABI and what the other handles share with it.
#pragma once

#include <utility>

#include "subtask.h"
#include "subtask/dynamics.hpp"
#include "subtask/kinematics.hpp"
#include "subtask/manipulability.hpp"
#include "subtask/robot_model.hpp"

struct subtask_model {
  explicit subtask_model(subtask::RobotModel m) : model(std::move(m)) {}

  subtask::RobotModel model;
  // Workspace of the query functions, reused call after call.
  subtask::Kinematics kin;
  subtask::Dynamics dyn;
  subtask::JacobianHessian hessian;
  subtask::Manipulability manipulability;
  subtask::VectorN q, qd, v;
  subtask::MatrixN M;
};
