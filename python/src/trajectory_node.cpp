// subtask.run_trajectory_node(): the trajectory node kit (trajectory_node/trajectory_node.hpp)
// around a set point function written in Python. The kit runs without the GIL and takes it for
// each call of the function only.
#include "bindings.hpp"
#include "subtask/runtime/exit_codes.hpp"
#include "subtask/trajectory_node/trajectory_node.hpp"

namespace subtask::python {
namespace {

// Runs `call` under the GIL; a Python exception ends the run with its message (exit 1).
template <typename Call>
auto with_gil(const char* what, const Call& call) {
  KitGil gil;
  try {
    return call();
  } catch (py::error_already_set& e) {
    throw runtime::NodeError(std::string(what) + " raised " + e.what());
  }
}

int run_trajectory_node(const std::vector<std::string>& args, py::object make_setpoint) {
  if (!PyCallable_Check(make_setpoint.ptr())) throw py::type_error("make_setpoint must be callable");
  Argv argv(args);
  py::object setpoint;  // made by make_setpoint, released under the GIL below
  const trajectory_node::SourceFactory factory = [&](const runtime::RunConfig& c) -> trajectory_node::SetpointSource {
    const Task task = c.controller.params.task;
    setpoint = with_gil("make_setpoint(run)", [&] {
      py::dict run = run_info(c);
      run["model"] = model_and_controller(c)[0];
      py::object f = make_setpoint(run);
      if (!PyCallable_Check(f.ptr())) throw runtime::NodeError("make_setpoint(run) did not return a callable");
      return f;
    });
    return [&setpoint, task](std::int64_t k, double t) {
      return with_gil("setpoint(k, t)", [&] {
        const py::tuple r = setpoint(k, t).cast<py::tuple>();
        if (r.size() != 3 && r.size() != 4) {
          throw py::value_error("setpoint(k, t) must return (x, xd, xdd) or, for the pose task, (x, xd, xdd, orientation)");
        }
        const std::optional<Array> orientation = r.size() == 4 ? std::optional<Array>(r[3].cast<Array>()) : std::nullopt;
        try {
          return setpoint_arg(r[0].cast<Array>(), r[1].cast<Array>(), r[2].cast<Array>(), orientation, task);
        } catch (const py::value_error& e) {
          throw runtime::NodeError("setpoint(" + std::to_string(k) + ", t) returned " + e.what());
        }
      });
    };
  };
  int code;
  {
    py::gil_scoped_release released;
    code = trajectory_node::run_trajectory_node(argv.argc(), argv.argv(), "trajectory_node",
                                                "A trajectory in Python on the trajectory node kit "
                                                "(subtask.run_trajectory_node).",
                                                factory);
  }
  setpoint = py::object();
  return code;
}

}  // namespace

void bind_trajectory_node(py::module_& m) {
  m.def("run_trajectory_node", &run_trajectory_node, py::arg("argv"), py::arg("make_setpoint"),
        R"(Runs the trajectory node kit as the run's trajectory and returns the node's exit code (0
done, 1 failed, 2 bad usage or config, 4 peers not found, 130 interrupted). `argv` is the
node's command line, the program's name first (sys.argv: --config FILE, --session NAME,
--set key=value). The kit brings what trajectory_node has besides its curve: the endpoints and their QoS, the start
handshake, the window of set points ahead of the plant and its flow control, and shutdown.

make_setpoint(run) is called once with the loaded config's run (as Participant.run: dt,
duration, steps, task, q0, ..., and `model`, the config's subtask.Model) and returns
setpoint(k, t): the desired motion of step k at t = k dt [s], in B, as (x [m], xd [m/s],
xdd [m/s^2]) for the position task, or (x, xd, xdd, orientation) for the pose task (xd and xdd then 6 values with omega and alpha, orientation a
unit quaternion w, x, y, z). It is called in step order, each step once, ahead of the plant;
an exception or a value of the wrong shape ends the run (exit 1) with its message.)");
}

}  // namespace subtask::python
