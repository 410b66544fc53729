// subtask._core: the C++ core for Python (the package `subtask` re-exports it).
#include "bindings.hpp"
#include "subtask/robot_model.hpp"
#include "subtask/runtime/command_line.hpp"
#include "subtask/runtime/config_reader.hpp"

namespace subtask::python {

runtime::RunConfig load_config(const std::string& path, const py::dict& set) {
  const py::object dumps = py::module_::import("json").attr("dumps");
  std::vector<std::string> overrides;
  for (const auto& [key, value] : set) overrides.push_back(py::str(key).cast<std::string>() + "=" + dumps(value).cast<std::string>());
  return runtime::load_run_config(path, overrides);
}

namespace {
PyObject* unknown_topic = nullptr;  // made once, with the module
}  // namespace

void raise_unknown_topic(const std::string& message) {
  PyErr_SetString(unknown_topic, message.c_str());
  throw py::error_already_set();
}

}  // namespace subtask::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "The general subtask controller's C++ core: models, the controller, runs, recordings, DDS.";
  m.attr("__version__") = subtask::runtime::version();
  // A model or config that cannot be built is bad input.
  pybind11::register_exception<subtask::ModelError>(m, "ModelError", PyExc_ValueError);
  pybind11::register_exception<subtask::runtime::ConfigError>(m, "ConfigError", PyExc_ValueError);
  pybind11::object bases = pybind11::make_tuple(pybind11::handle(PyExc_ValueError), pybind11::handle(PyExc_KeyError));
  subtask::python::unknown_topic =
      PyErr_NewExceptionWithDoc("subtask._core.UnknownTopic",
                                "A topic name that is not the project's, or not in a recording.", bases.ptr(), nullptr);
  m.add_object("UnknownTopic", pybind11::handle(subtask::python::unknown_topic));
  subtask::python::bind_model(m);
  subtask::python::bind_controller(m);
  subtask::python::bind_simulation(m);
  subtask::python::bind_sweep(m);
  subtask::python::bind_recording(m);
  subtask::python::bind_participant(m);
  subtask::python::bind_driver(m);
  subtask::python::bind_trajectory_node(m);
  subtask::python::bind_controller_node(m);
}
