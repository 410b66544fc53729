// subtask._core: the C++ core for Python (the package `subtask` re-exports it).
#include "bindings.hpp"
#include "subtask/robot_model.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "The general subtask controller's C++ core: models, kinematics, dynamics, the controller.";
  // A model that cannot be built is bad input.
  pybind11::register_exception<subtask::ModelError>(m, "ModelError", PyExc_ValueError);
  subtask::python::bind_model(m);
  subtask::python::bind_controller(m);
}
