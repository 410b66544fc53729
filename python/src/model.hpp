// subtask.Model: a serial chain loaded from URDF, with the core's kinematics and dynamics.
#pragma once

#include <optional>

#include "bindings.hpp"
#include "subtask/dynamics.hpp"
#include "subtask/kinematics.hpp"
#include "subtask/manipulability.hpp"
#include "subtask/robot_model.hpp"

namespace subtask::python {

class Model {
 public:
  // tool_offset: E in the tip link's frame, a (3,) translation [m] or a (4, 4) transform.
  Model(const std::string& urdf, const std::optional<std::string>& base_link,
        const std::optional<std::string>& tip_link, const std::optional<Array>& tool_offset);
  explicit Model(RobotModel model) : model_(std::move(model)) {}  // a run config's chain

  const RobotModel& model() const { return model_; }
  // The joint vector of size dof in `a`, checked (ValueError naming `what`).
  VectorN joints(const Array& a, const char* what) const { return vector_arg<VectorN>(a, model_.dof, what); }

  // Each updates the workspace at (q[, qd]) and returns a new array, in B.
  py::array_t<double> ee_position(const Array& q);
  py::array_t<double> ee_rotation(const Array& q);
  py::array_t<double> jacobian(const Array& q);
  py::array_t<double> jacobian_dot(const Array& q, const Array& qd);
  py::array_t<double> mass_matrix(const Array& q);
  py::array_t<double> gravity(const Array& q);
  py::array_t<double> coriolis(const Array& q, const Array& qd);
  double manipulability(const Array& q);

 private:
  void at(const Array& q);
  void at(const Array& q, const Array& qd);

  RobotModel model_;
  Kinematics kin_;  // workspace: a Model is used by one thread at a time
  Dynamics dyn_;
  JacobianHessian hessian_;
  Manipulability manipulability_;
};

}  // namespace subtask::python
