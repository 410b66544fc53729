// subtask.run_controller_node(): the controller node kit (controller_node/controller_node.hpp)
// around a control law written in Python. The kit runs without the GIL and takes it for each
// call of the law only (on the middleware's thread that brings a step's last input).
#include "bindings.hpp"
#include "subtask/controller_node/controller_node.hpp"
#include "subtask/runtime/exit_codes.hpp"

namespace subtask::python {
namespace {

// The values of `status[key]`, if there, into `out` (size `n`); ValueError naming the key.
template <typename Vector>
void status_field(const py::dict& status, const char* key, py::ssize_t n, Vector& out) {
  if (status.contains(key)) out = vector_arg<Vector>(status[key].cast<Array>(), n, key);
}

// The law: law(state, setpoint) -> tau or (tau, status), and optionally law.command(subtask,
// kp, kv) and law.subtask. Called with the GIL held.
class PythonLaw final : public controller_node::CommandedLaw {
 public:
  // `run` holds what the law may refer to (the model its controller uses).
  PythonLaw(py::object law, py::object run, const runtime::RunConfig& c)
      : CommandedLaw(c), law_(std::move(law)), run_(std::move(run)), dof_(c.model.dof),
        rows_(task_rows(c.controller.params.task).count), pose_(c.controller.params.task == Task::pose) {}
  ~PythonLaw() override {
    py::gil_scoped_acquire gil;
    law_ = py::object();
    run_ = py::object();
  }

  bool compute(const runtime::JointState& state, const runtime::Setpoint& setpoint, runtime::JointTorque& out,
               ControllerStatus& status) override {
    if (!state.q.allFinite() || !state.qd.allFinite()) {  // as the subtask controller answers it
      out.tau = VectorN::Zero(dof_);
      return false;
    }
    KitGil gil;
    try {
      py::dict s, sp;
      s["k"] = state.k;
      s["t"] = state.t;
      s["q"] = to_numpy(state.q, true);
      s["qd"] = to_numpy(state.qd, true);
      sp["k"] = setpoint.k;
      sp["t"] = setpoint.t;
      sp["x"] = to_numpy(setpoint.value.x, true);
      sp["xd"] = to_numpy(setpoint.value.xd, true);
      sp["xdd"] = to_numpy(setpoint.value.xdd, true);
      if (pose_) sp["orientation"] = to_numpy(wxyz(setpoint.value.orientation), true);
      const py::object r = law_(s, sp);
      py::object tau = r;
      if (py::isinstance<py::tuple>(r)) {
        const auto t = r.cast<py::tuple>();
        if (t.size() != 2) throw py::value_error("the law must return tau or (tau, status)");
        tau = t[0];
        const auto d = t[1].cast<py::dict>();
        status_field(d, "e", rows_, status.e);
        status_field(d, "ed", rows_, status.ed);
        status_field(d, "eN_dot", dof_, status.eN_dot);
        if (d.contains("manipulability")) status.manipulability = d["manipulability"].cast<double>();
        if (d.contains("sigma_min")) status.sigma_min = d["sigma_min"].cast<double>();
        if (d.contains("damped")) status.damped = d["damped"].cast<bool>();
      }
      out.tau = vector_arg<VectorN>(tau.cast<Array>(), dof_, "the law's tau");
      return true;
    } catch (py::error_already_set& e) {
      throw runtime::NodeError("step " + std::to_string(state.k) + ": the law raised " + e.what());
    } catch (const py::cast_error&) {
      throw runtime::NodeError("step " + std::to_string(state.k) + ": the law returned what is not tau or (tau, status)");
    } catch (const py::value_error& e) {
      throw runtime::NodeError("step " + std::to_string(state.k) + ": " + e.what());
    }
  }

 private:
  void apply(const std::string& subtask, double kp, double kv) override {
    KitGil gil;
    if (!py::hasattr(law_, "command")) throw std::runtime_error("this controller's law takes no commands");
    try {
      law_.attr("command")(subtask, kp, kv);
    } catch (py::error_already_set& e) {
      throw std::runtime_error(e.what());
    }
  }

  py::object law_, run_;
  py::ssize_t dof_, rows_;
  bool pose_;
};

int run_controller_node(const std::vector<std::string>& args, py::object make_law) {
  if (!PyCallable_Check(make_law.ptr())) throw py::type_error("make_law must be callable");
  Argv argv(args);
  const controller_node::LawFactory factory = [&](const runtime::RunConfig& c) -> std::unique_ptr<controller_node::ControlLaw> {
    py::gil_scoped_acquire gil;
    try {
      py::dict run = run_info(c);
      const py::tuple mc = model_and_controller(c);
      run["model"] = mc[0];
      run["controller"] = mc[1];
      py::object law = make_law(run);
      if (!PyCallable_Check(law.ptr())) throw runtime::NodeError("make_law(run) did not return a callable");
      return std::make_unique<PythonLaw>(std::move(law), std::move(run), c);
    } catch (py::error_already_set& e) {
      throw runtime::NodeError(std::string("make_law(run) raised ") + e.what());
    }
  };
  py::gil_scoped_release released;
  return controller_node::run_controller_node(argv.argc(), argv.argv(), "controller_node",
                                              "A controller in Python on the controller node kit "
                                              "(subtask.run_controller_node).",
                                              factory);
}

}  // namespace

void bind_controller_node(py::module_& m) {
  m.def("run_controller_node", &run_controller_node, py::arg("argv"), py::arg("make_law"),
        R"(Runs the controller node kit as the run's controller and returns the node's exit code (0
done, 1 failed, 2 bad usage or config, 3 held the arm, 4 peers not found, 130 interrupted).
`argv` is the node's command line, the program's name first (sys.argv: --config FILE,
--session NAME, --set key=value). The kit brings what controller_node has besides its law: the
endpoints and their QoS, the start handshake, pairing each joint_state with the task_setpoint
of its step, the lockstep's repair, the realtime hold, commands at their step, and the
messages for a silent or departed peer.

make_law(run) is called once with the loaded config's run (as Participant.run, with `model`
and `controller`: the config's subtask.Model and subtask.Controller, as controller_node makes
them) and returns law(state, setpoint): state has k, t, q [rad] and qd [rad/s]; setpoint has
k, t, x [m], xd, xdd (the task's rows) and for the pose task orientation (w, x, y, z); the law
returns tau [N m], or (tau, status) with any of e, ed, eN_dot, manipulability, sigma_min and
damped for controller_status. A law with a method command(subtask, kp, kv) ("" and < 0:
unchanged; the gains already held to the config's ranges) takes controller_commands (an
exception refuses one, naming why, and must leave the law unchanged); one without refuses
them. An exception in the law ends the run (exit 1) with its message.)");
}

}  // namespace subtask::python
