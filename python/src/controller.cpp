// subtask.Controller: the general subtask controller (Eq. 9 with Eq. 14) on a Model.
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "model.hpp"
#include "subtask/subtask_controller.hpp"

namespace subtask::python {

TaskSetpoint setpoint_arg(const Array& x_d, const Array& xd_d, const Array& xdd_d, const std::optional<Array>& orientation,
                          Task task) {
  const int m = task_rows(task).count;
  TaskSetpoint sp{vector_arg<VectorM>(x_d, 3, "x_d"), vector_arg<VectorM>(xd_d, m, "xd_d"),
                  vector_arg<VectorM>(xdd_d, m, "xdd_d")};
  if (task == Task::pose) {
    if (!orientation) throw py::value_error("the pose task needs orientation (R_d as a quaternion w, x, y, z)");
    const Eigen::Vector4d o = vector_arg<Eigen::Vector4d>(*orientation, 4, "orientation");
    if (o.norm() == 0.0) throw py::value_error("orientation must not be zero");
    sp.orientation = Eigen::Quaterniond(o[0], o[1], o[2], o[3]);
  } else if (orientation) {
    throw py::value_error(std::string("orientation is for the pose task; this task is '") + task_name(task) + "'");
  }
  return sp;
}

namespace {

std::unique_ptr<Subtask> subtask_named(const std::string& name, const SubtaskGains& gains) {
  std::unique_ptr<Subtask> s = make_subtask(name, gains);
  if (!s) throw py::value_error("unknown subtask '" + name + "' (known: " + subtask_name_list() + ")");
  return s;
}

class Controller {
 public:
  Controller(Model& model, const std::string& subtask, double kp, double kv, const py::object& K_N, double k,
             double joint_limit_gain, bool coriolis_compensation, const std::string& null_space_law,
             const std::string& task)
      : Controller(model, configured(model, subtask, kp, kv, K_N, k, joint_limit_gain, coriolis_compensation,
                                     null_space_law, task)) {}
  explicit Controller(Model& model, const runtime::ControllerConfig& c)
      : Controller(model, c.subtask, c.params, c.gains) {}
  // Everything as given (a run config's controller section).
  Controller(Model& model, const std::string& subtask, const ControllerParams& params, const SubtaskGains& gains)
      : model_(model), gains_(gains), controller_(model.model(), params, subtask_named(subtask, gains_)),
        subtask_(subtask) {}

  py::tuple update(const Array& q, const Array& qd, const Array& x_d, const Array& xd_d, const Array& xdd_d,
                   const std::optional<Array>& orientation) {
    const VectorN q_v = model_.joints(q, "q"), qd_v = model_.joints(qd, "qd");
    const TaskSetpoint sp = setpoint_arg(x_d, xd_d, xdd_d, orientation, controller_.params().task);
    VectorN tau;
    ControllerStatus s;
    controller_.update(q_v, qd_v, sp, tau, s);  // inputs are finite: checked above
    py::dict status;
    status["e"] = to_numpy(s.e, true);
    status["ed"] = to_numpy(s.ed, true);
    status["eN_dot"] = to_numpy(s.eN_dot, true);
    status["thetaN_dd"] = to_numpy(s.thetaN_dd, true);
    status["manipulability"] = s.manipulability;
    status["sigma_min"] = s.sigma_min;
    status["damped"] = s.damped;
    return py::make_tuple(to_numpy(tau, true), status);
  }

  void set_subtask(const std::string& name) {
    controller_.set_subtask(subtask_named(name, gains_));
    subtask_ = name;
  }
  // A gain by its config key, held to the config's range (ConfigError, a ValueError).
  void set_gain(const std::string& name, const py::object& value) {
    runtime::ControllerConfig c{subtask_, controller_.params(), gains_};
    const bool subtask_gain = runtime::set_controller_gain(c, name, gain_values(model_, value, name), model_.model().dof);
    controller_.params() = c.params;
    gains_ = c.gains;
    if (subtask_gain) controller_.set_subtask(subtask_named(subtask_, gains_));
  }
  const std::string& subtask() const { return subtask_; }
  std::string task() { return task_name(controller_.params().task); }
  ControllerParams& params() { return controller_.params(); }

 private:
  // A float: one value (every joint for K_N); else one per joint.
  static VectorN gain_values(const Model& model, const py::object& value, const std::string& name) {
    if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) {
      return VectorN::Constant(1, value.cast<double>());
    }
    return model.joints(value.cast<Array>(), name.c_str());
  }

  // The keywords as a config's controller section, each gain held to the config's range.
  static runtime::ControllerConfig configured(const Model& model, const std::string& subtask, double kp, double kv,
                                              const py::object& K_N, double k, double joint_limit_gain, bool coriolis,
                                              const std::string& law, const std::string& task) {
    runtime::ControllerConfig c;
    c.subtask = subtask;
    if (!task_named(task, c.params.task)) throw py::value_error("task must be 'position' or 'pose', got '" + task + "'");
    c.params.coriolis_compensation = coriolis;
    if (!null_space_law_named(law, c.params.null_space_law)) {
      throw py::value_error("null_space_law must be 'paper' or 'exact', got '" + law + "'");
    }
    const int n = model.model().dof;
    for (const auto& [name, v] : {std::pair<const char*, double>{"kp", kp}, {"kv", kv}, {"k", k},
                                  {"joint_limit_gain", joint_limit_gain}}) {
      runtime::set_controller_gain(c, name, VectorN::Constant(1, v), n);
    }
    runtime::set_controller_gain(c, "K_N", gain_values(model, K_N, "K_N"), n);
    return c;
  }

  Model& model_;
  SubtaskGains gains_;
  SubtaskController controller_;
  std::string subtask_;
};

}  // namespace

py::tuple model_and_controller(const runtime::RunConfig& c) {
  auto model = std::make_unique<Model>(c.model);
  auto controller = std::make_unique<Controller>(*model, c.controller);
  return py::make_tuple(py::cast(std::move(model)), py::cast(std::move(controller)));
}

void bind_controller(py::module_& m) {
  py::class_<Controller>(m, "Controller", R"(The general subtask controller (Eq. 9 with Eq. 14).

Controller(model, subtask="none", kp=100, kv=100, K_N=100, k=50,
           joint_limit_gain=1, coriolis_compensation=False, null_space_law="paper", task="position")
    kp [1/s^2] and kv [1/s]: task gains (Kp = kp I, Kv = kv I); K_N [1/s]: null-space gain, a
    number or one per joint; k: gain of the manipulability subtask f = k det(J J^T);
    joint_limit_gain: gain of the joint-limit subtask; coriolis_compensation: N = G + C qd
    instead of G; null_space_law: "paper" (Eq. 14 as published) or "exact" (with the term
    P Jdot+ J qd its proof drops); task: "position" (E's position, m = 3) or "pose" (position
    and orientation, m = 6). The defaults are a run config's: the paper's gains, no subtask
    (simulation 1). Keeps `model` alive and uses its chain.)")
      .def(py::init<Model&, const std::string&, double, double, const py::object&, double, double, bool,
                    const std::string&, const std::string&>(),
           py::arg("model"), py::arg("subtask") = runtime::ControllerConfig{}.subtask, py::arg("kp") = 100.0,
           py::arg("kv") = 100.0,
           py::arg("K_N") = kPaperNullSpaceGain, py::arg("k") = SubtaskGains{}.manipulability,
           py::arg("joint_limit_gain") = SubtaskGains{}.joint_limits, py::arg("coriolis_compensation") = false,
           py::arg("null_space_law") = "paper", py::arg("task") = "position", py::keep_alive<1, 2>())
      .def_static(
          "from_config",
          [](const std::string& config, const py::dict& set) { return model_and_controller(load_config(config, set)); },
          py::arg("config"), py::arg("set") = py::dict(),
          R"((model, controller) exactly as a run config's controller_node makes them: its chain,
subtask, gains, null-space gain, damping, Coriolis compensation and task.)")
      .def("update", &Controller::update, py::arg("q"), py::arg("qd"), py::arg("x_d"), py::arg("xd_d"),
           py::arg("xdd_d"), py::arg("orientation") = py::none(), R"(One control step: (tau, status).

q [rad], qd [rad/s]: (n,); x_d [m]: the desired end-effector position in B, (3,); xd_d, xdd_d:
its velocity [m/s] and acceleration [m/s^2], (3,), and for the pose task (6,) with the angular
velocity [rad/s] and acceleration [rad/s^2] in B; orientation: the pose task's desired R_d (E to
B) as a quaternion (w, x, y, z), (4,). tau [N m], (n,). status: e = (x_d - x [m], pose task: the
orientation error e_o [rad]), ed = xd_d - J qd, eN_dot = P (g - qd) [rad/s], thetaN_dd
[rad/s^2], manipulability sqrt(det(J J^T)), sigma_min (smallest singular value of J), damped
(J# was damped).)")
      .def("set_subtask", &Controller::set_subtask, py::arg("name"), "switch the subtask (a name of subtask.subtasks())")
      .def_property_readonly("subtask", &Controller::subtask, "the subtask in force")
      .def_property_readonly("task", &Controller::task, "'position' or 'pose'")
      .def_property(
          "kp", [](Controller& c) { return c.params().kp; },
          [](Controller& c, double v) { c.set_gain("kp", py::float_(v)); }, "task stiffness [1/s^2]")
      .def_property(
          "kv", [](Controller& c) { return c.params().kv; },
          [](Controller& c, double v) { c.set_gain("kv", py::float_(v)); }, "task damping [1/s]")
      .def("set_gain", &Controller::set_gain, py::arg("name"), py::arg("value"),
           R"(Set a gain by its key in a config's "controller" section, within that key's range
(docs/configuration.md), from the next update: kp [1/s^2], kv [1/s], k, joint_limit_gain,
sigma_threshold, lambda_max take a float; K_N [1/s] a float (every joint) or (n,). A value out of
range raises ConfigError (a ValueError) naming the key, and no gain changes.)")
      .def("__repr__", [](Controller& c) {
        std::ostringstream text;
        text << "<subtask.Controller subtask='" << c.subtask() << "', task='" << c.task() << "', kp=" << c.params().kp
             << ", kv=" << c.params().kv << ">";
        return text.str();
      });
  m.def("subtasks", &subtask_names, "the subtasks a Controller takes, by name");
}

}  // namespace subtask::python
