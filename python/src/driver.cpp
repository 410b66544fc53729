// subtask.run_plant_node(): the plant node kit (plant_node/plant_node.hpp) around a device
// written in Python, as a CallbackDevice (plant_node/callback_device.hpp). The kit's loop holds
// the GIL only inside the device's two methods.
#include <cstdio>

#include "bindings.hpp"
#include "subtask/plant_node/callback_device.hpp"
#include "subtask/plant_node/plant_node.hpp"

namespace subtask::python {
namespace {

// Runs `call` under the GIL. A Python exception, or a value of the wrong shape, is printed and
// makes the device silent for good: false, which the kit turns into its safe state.
template <typename Call>
bool guarded(bool& failed, const char* what, const Call& call) {
  if (failed) return false;
  KitGil gil;
  try {
    return call();
  } catch (py::error_already_set& e) {
    std::fprintf(stderr, "run_plant_node: the device's %s raised:\n", what);
    e.restore();
    PyErr_Print();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "run_plant_node: the device's %s: %s\n", what, e.what());
  }
  failed = true;
  return false;
}

int run_plant_node(const std::vector<std::string>& args, py::object device, const std::string& name) {
  for (const char* method : {"wait_cycle", "command"}) {
    if (!py::hasattr(device, method)) throw py::type_error(std::string("the device has no method ") + method);
  }
  Argv argv(args);
  bool failed = false;
  const plant_node::DeviceFactory factory = [&](const runtime::RunConfig& c) -> std::unique_ptr<plant_node::Device> {
    const py::ssize_t dof = c.model.dof;
    return std::make_unique<plant_node::CallbackDevice>(
        name,
        [&, dof](double timeout_s, VectorN& q, VectorN& qd) {
          return guarded(failed, "wait_cycle", [&] {
            const py::object r = device.attr("wait_cycle")(timeout_s);
            if (r.is_none()) return false;
            const auto state = r.cast<py::tuple>();
            if (state.size() != 2) throw py::value_error("wait_cycle must return (q, qd) or None");
            q = vector_arg<VectorN>(state[0].cast<Array>(), dof, "wait_cycle's q");
            qd = vector_arg<VectorN>(state[1].cast<Array>(), dof, "wait_cycle's qd");
            return true;
          });
        },
        [&](const VectorN* tau) {
          guarded(failed, "command", [&] {
            device.attr("command")(tau ? py::object(to_numpy(*tau, true)) : py::object(py::none()));
            return true;
          });
        },
        c);
  };
  py::gil_scoped_release released;  // the kit's threads and its loop run without the GIL
  return plant_node::run_plant_node(argv.argc(), argv.argv(), name.c_str(),
                                    "A driver in Python on the plant node kit (subtask.run_plant_node).", factory);
}

}  // namespace

void bind_driver(py::module_& m) {
  m.def("run_plant_node", &run_plant_node, py::arg("argv"), py::arg("device"), py::arg("name") = "the device",
        R"(Runs the plant node kit around `device` as the run's plant, realtime only, and returns
the node's exit code (0 done, 1 failed, 2 bad usage or config, 3 ended in the safe state, 4
peers not found, 130 interrupted). `argv` is the node's command line, the program's name first
(sys.argv: --config FILE, --session NAME, --set key=value). The kit brings the DDS endpoints, the start
handshake, the realtime protocol, the safety supervisor, the command watchdog, telemetry and
shutdown; `subtask run --plant PROGRAM` starts such a program as the run's plant.

The device has two methods, called once a cycle from the kit's loop:
  wait_cycle(timeout_s) -> (q, qd) or None: block at most timeout_s [s] for the arm's next
      cycle; its measured q [rad] and qd [rad/s], one value per joint; None if it was silent
      (the kit then ends the run in its safe state, naming the device).
  command(tau): this cycle's command through the safety supervisor, tau [N m] as a numpy
      array, or None to brake every joint; must not block.
An exception in either is printed and ends the run in the safe state, as a silent arm does.)");
}

}  // namespace subtask::python
